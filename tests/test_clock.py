"""The clock: [clock] and --start, the calendar's day types and holidays, windows at their real hours,
timestamps in the tables, the year's 8760 hours, and the refusals of bad clocks and implausible days."""

from __future__ import annotations

import datetime as dt
import shutil
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.budgets import profiles
from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.inputs import calendar
from sbeh_yield.inputs.clock import assumed_clock, make_clock, override, parse_clock, zone_country
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.paths import repo_dir

CAMPUS = repo_dir() / "scenarios" / "campus"
HEAD = '''name = "peak"
[sumo]
config = "campus.sumocfg"
begin_s = 0
end_s = {end}
[bumps]
file = "bumps.csv"
[run]
seeds = [1]
'''


def scenario_dir(tmp: Path, body: str = "", end: int = 3600) -> Path:
    """A copy of the campus with its own scenario.toml: ``end`` seconds from 0 (a one-hour peak by default)."""
    folder = tmp / "sc"
    shutil.copytree(CAMPUS, folder)
    (folder / "scenario.toml").write_text(HEAD.format(end=end) + body)
    return folder


# --- the clock and its bad input --------------------------------------------------------------------

def test_a_stated_clock_is_local_time_with_its_zones_country():
    c = parse_clock({"start": "2026-03-10T08:00", "timezone": "Europe/Rome"}, file="s.toml")
    assert c.start == pd.Timestamp("2026-03-10 08:00", tz="Europe/Rome") and c.offset_s == 8 * 3600
    assert c.country == "IT" and zone_country("America/New_York") == "US" and zone_country("UTC") is None
    t = c.timestamps([0.0, 3600.0 * 24 * 20])  # 30 March: summer time, the instants kept
    assert t[0].hour == 8 and t[1].hour == 9 and str(t.tz) == "Europe/Rome"
    # a TOML datetime, an explicit country, an offset that agrees
    assert parse_clock({"start": dt.datetime(2026, 7, 1, 6)}, file="s.toml").timezone == "UTC"
    assert make_clock("2026-07-01T06:00+02:00", "Europe/Rome", origin="x").start.hour == 6


@pytest.mark.parametrize("table, field, words", [
    ({"start": "10/03/2026 08:00"}, "clock.start", "not an ISO 8601"),
    ({"start": "2026-03-10T08:00", "timezone": "Europe/Roma"}, "clock.timezone", "unknown time zone"),
    ({"start": "2026-03-29T02:30", "timezone": "Europe/Rome"}, "clock.start", "daylight-saving"),
    ({"start": "2026-03-10T08:00+05:00", "timezone": "Europe/Rome"}, "clock.start", "offset"),
    ({"start": "2026-03-10T08:00", "country": "XX"}, "clock.country", "no public-holiday calendar"),
    ({"timezone": "UTC"}, "clock.start", "missing"),
    ({"start": "2026-03-10T08:00", "zone": "UTC"}, "clock.zone", "unknown key"),
])
def test_a_bad_clock_is_one_line_naming_file_and_field(table, field, words):
    with pytest.raises(InputError, match=words) as err:
        parse_clock(table, file="scenario.toml")
    assert err.value.field == field and err.value.file == "scenario.toml" and "\n" not in str(err.value)


@pytest.mark.parametrize("args, words", [
    (["--start", "yesterday"], "--start: not an ISO 8601"),
    (["--start", "2026-03-10T08:00", "--timezone", "Mars/Olympus"], "--timezone: unknown time zone"),
    (["--timezone", "Europe/Rome"], "--start"),
])
def test_a_bad_start_on_the_command_line_exits_2_and_writes_nothing(tmp_path, capsys, args, words):
    out = tmp_path / "out"
    assert main(["run", str(CAMPUS), "--out", str(out), "--no-plots", "-q", *args]) == 2
    err = capsys.readouterr().err
    assert words in err and err.count("\n") == 1
    assert not out.exists() or not any(p.suffix == ".parquet" for p in out.rglob("*"))


def test_a_whole_day_scenario_assumes_midnight_of_the_reference_date_and_a_window_none():
    c = assumed_clock(0.0, 86400.0)
    assert c.assumed and c.start == pd.Timestamp("2026-01-05", tz="UTC") and c.start.day_name() == "Monday"
    assert "assumed" in c.describe() and assumed_clock(0.0, 3600.0) is None
    assert load_scenario(CAMPUS).run_clock().assumed
    stated = override(None, "2026-03-10T08:00", "Europe/Rome")
    assert not stated.assumed and stated.country == "IT" and "command line" in stated.origin


# --- the calendar ---------------------------------------------------------------------------------------

def test_day_types_take_the_weekdays_and_holidays_of_the_stated_year():
    days = {"weekday": calendar.NAMED_DAYS["weekday"], "saturday": ("saturday",), "sunday": ("sunday",),
            "holiday": ("holiday",)}
    cal = calendar.year_calendar(2026, days, "IT")
    hol = calendar.public_holidays(2026, "IT")
    assert dt.date(2026, 4, 25) in hol and dt.date(2026, 12, 8) in hol  # Liberation Day, Immaculate Conception
    counts = cal.counts
    assert sum(counts.values()) == 365 and counts["holiday"] == len(hol)
    weekdays_2026 = int(np.sum(pd.date_range("2026-01-01", "2026-12-31").day_of_week < 5))
    assert counts["weekday"] == weekdays_2026 - sum(d.weekday() < 5 for d in hol)
    assert cal.first_date("saturday", dt.date(2026, 3, 10)) == dt.date(2026, 3, 14)
    assert cal.first_date("holiday", dt.date(2026, 3, 10)) == dt.date(2026, 4, 5)  # Easter Sunday
    leap = calendar.year_calendar(2028, {"day": calendar.NAMED_DAYS["day"]})
    assert leap.counts == {"day": 366}


def test_a_stated_clock_counts_the_unstated_days_a_year_and_needs_named_days(tmp_path):
    body = '''[clock]
start = "2026-03-10T00:00"
timezone = "Europe/Rome"
[day_types.weekday]
[day_types.saturday]
scale = 0.6
[day_types.sundays_and_holidays]
scale = 0.4
days = ["sunday", "holiday"]
'''
    sc = load_scenario(scenario_dir(tmp_path, body, end=86400))
    cal = calendar.year_calendar(2026, {"w": calendar.NAMED_DAYS["weekday"], "s": ("saturday",),
                                        "h": ("sunday", "holiday")}, "IT")
    assert [d.days_per_year for d in sc.day_types.values()] == [cal.counts["w"], cal.counts["s"], cal.counts["h"]]
    (tmp_path / "sc" / "scenario.toml").write_text(HEAD.format(end=86400) + body.replace(
        "[day_types.saturday]", "[day_types.market_day]"))
    with pytest.raises(InputError, match="say which days") as err:
        load_scenario(tmp_path / "sc")
    assert err.value.field == "day_types.market_day.days"


# --- windows at their real hours ---------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _peak(tmp: str, start: str | None):
    from sbeh_yield.batch.run import run_scenario

    body = f'[clock]\nstart = "{start}"\ntimezone = "Europe/Rome"\n' if start else ""
    folder = scenario_dir(Path(tmp) / (start or "none").replace(":", ""), body)
    return run_scenario(folder, workers=1, store=Path(tmp) / (start or "none").replace(":", "") / "units")


@pytest.fixture(scope="module")
def peak_tmp(tmp_path_factory):
    return str(tmp_path_factory.mktemp("peak"))


def test_a_one_hour_peak_starting_at_eight_is_expanded_with_the_eight_oclock_share(peak_tmp):
    run = _peak(peak_tmp, "2026-03-10T08:00")
    profile = load_scenario(CAMPUS).hourly_profile
    w = run.window
    assert w["expanded"].all() and w["window_share_of_day"].to_numpy() == pytest.approx(profile.shares[8])
    assert w["vehicles_per_day_estimate"].to_numpy() == pytest.approx(w["window_vehicles"].to_numpy() / profile.shares[8])
    assert w["window_begin_local"].iloc[0] == pd.Timestamp("2026-03-10 08:00", tz="Europe/Rome")
    assert any("08:00-09:00" in n for n in run.provenance["assessment_notes"])
    assert len(run.exceedance) and len(run.month_hour)
    h = run.hourly
    assert (h["hour_start_local"] == pd.Timestamp("2026-03-10 08:00", tz="Europe/Rome")).all()


def test_the_same_peak_without_a_start_is_reported_as_its_window_unexpanded(peak_tmp, capsys):
    run = _peak(peak_tmp, None)
    w = run.window
    assert len(w) and not w["expanded"].any() and w["vehicles_per_day_estimate"].isna().all()
    assert (w["window_vehicles"].to_numpy() == run.daily.groupby("bump_id")["vehicles"].sum().to_numpy()).all()
    notes = [n for n in run.provenance["assessment_notes"] if "not expanded" in n]
    assert len(notes) == 1 and '[clock] start = "2026-03-10T08:00"' in notes[0] and "--start" in notes[0]
    assert not len(run.exceedance) and not len(run.month_hour) and "hour_start_local" not in run.hourly
    from sbeh_yield.cli.run import print_bump_table
    from sbeh_yield.results import bump_table

    table = bump_table(run)
    assert table["energy_delivered_kwh_per_day_p50"].isna().all() and table["vehicles_per_day"].isna().all()
    assert (table["energy_delivered_kwh_in_window"] > 0).all() and (table["basis"] == "window").all()
    assert table["vehicles_in_window"].to_numpy() == pytest.approx(w["window_vehicles"].to_numpy())
    print_bump_table(table)
    text = capsys.readouterr().out
    assert "not expanded to a day" in text and "--start" in text


def test_the_report_of_an_unexpanded_window_says_so_and_scales_nothing(peak_tmp, tmp_path):
    from sbeh_yield.output.reports import write_reports

    run = _peak(peak_tmp, None)
    write_reports(run, tmp_path)
    html = (tmp_path / "report.html").read_text()
    assert "not expanded to a day" in html and "delivered in the simulated window [kWh]" in html
    assert "delivered P50 [kWh/day]" not in html
    window_kwh = run.daily.groupby("bump_id")["energy_delivered_wh"].sum().max() / 1000.0
    assert window_kwh > 0


def test_an_absurd_expanded_day_is_refused_in_one_line(tmp_path):
    """A profile with almost no traffic at the window's hour makes a day no lane carries."""
    from sbeh_yield.batch.run import run_scenario

    shares = [4.35] * 24
    shares[8] = 0.0001
    shares[0] += 100.0 - sum(shares)
    body = (f'[clock]\nstart = "2026-03-10T08:00"\ntimezone = "Europe/Rome"\n'
            f'[hourly_profile]\nname = "wrong"\nshares_pct = {shares}\nsource = "a test"\n')
    with pytest.raises(InputError, match="vehicles a day per lane") as err:
        run_scenario(scenario_dir(tmp_path, body), workers=1, store=tmp_path / "units")
    assert err.value.field == "clock.start" and err.value.file.endswith("scenario.toml")
    assert "08:00-09:00" in str(err.value) and "\n" not in str(err.value)


def test_expanded_day_bounds_by_lane_and_peak_hour():
    p = profiles.HourlyProfile("flat", tuple([1 / 24] * 24))
    ok = pd.DataFrame({"bump_id": ["b1"], "vehicles_per_day_estimate": [40000.0]})
    profiles.check_expanded_day(ok, {"b1": 2}, p)  # 20,000 a lane: a busy road
    with pytest.raises(InputError, match="per lane"):
        profiles.check_expanded_day(ok, {"b1": 1}, profiles.HourlyProfile("peaky", tuple([0.5] + [0.5 / 23] * 23)))
    with pytest.raises(InputError, match="a day per lane"):
        profiles.check_expanded_day(ok.assign(vehicles_per_day_estimate=245000.0), {"b1": 1}, p)


# --- the year on the calendar --------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def day_run(tmp_path_factory):
    """A whole campus day (one seed) on a stated Italian clock, its reports written."""
    from sbeh_yield.batch.run import run_scenario
    from sbeh_yield.output.reports import write_reports

    tmp = tmp_path_factory.mktemp("day")
    body = '[clock]\nstart = "2026-03-10T00:00"\ntimezone = "Europe/Rome"\n'
    run = run_scenario(scenario_dir(tmp, body, end=86400), workers=1, store=tmp / "units")
    write_reports(run, tmp / "out", plots=False)
    return run, tmp / "out"


def test_hourly_and_daily_carry_tz_aware_timestamps(day_run):
    run, out = day_run
    hourly, daily = pd.read_parquet(out / "hourly.parquet"), pd.read_parquet(out / "daily.parquet")
    assert str(hourly["hour_start_local"].dt.tz) == "Europe/Rome" and str(daily["day_start_local"].dt.tz) == "Europe/Rome"
    expect = pd.Timestamp("2026-03-10", tz="Europe/Rome") + pd.to_timedelta(hourly["hour_start_s"], unit="s")
    assert (hourly["hour_start_local"] == expect).all()
    assert (daily["day_start_local"] == pd.Timestamp("2026-03-10", tz="Europe/Rome")).all()
    ax = pd.read_parquet(out / "axles.parquet")
    assert (ax["time_local"] - pd.Timestamp("2026-03-10", tz="Europe/Rome")).dt.total_seconds().to_numpy() == \
        pytest.approx(ax["time_s"].to_numpy(), abs=1e-3)
    from sbeh_yield.output.parquet import read_units

    assert read_units(out / "hourly.parquet")["hour_start_local"] == "datetime[tz]"
    assert run.provenance["clock"]["timezone"] == "Europe/Rome"
    for name in ("classes", "losses"):  # every table with a day has its date
        days = pd.read_parquet(out / f"{name}.parquet")
        assert (days["day_start_local"] == pd.Timestamp("2026-03-10", tz="Europe/Rome")).all(), name


def test_the_year_export_loads_in_pandas_tz_aware_and_sums_to_the_annual_table(day_run):
    run, out = day_run
    year = pd.read_csv(out / "year_hourly.csv", parse_dates=["time_local"], index_col="time_local")
    assert len(year) == 8760 and year.index.tz is not None and year.index[0].utcoffset() == dt.timedelta(hours=1)
    assert year.index.is_monotonic_increasing and (year.index.to_series().diff().dropna() == pd.Timedelta(hours=1)).all()
    annual = run.annual.set_index("bump_id")["energy_delivered_wh_per_year_mean"]
    for bump, wh in annual.items():
        assert year[f"energy_delivered_wh:{bump}"].sum() == pytest.approx(wh, rel=1e-9)
    pq = pd.read_parquet(out / "year_hourly.parquet")
    assert len(pq) == 8760 * run.annual["bump_id"].nunique() and str(pq["time_local"].dt.tz) in ("UTC+01:00", "+01:00")
    # the day's morning peak sits at 08:00 local: 07:00 standard time in summer, 08:00 in winter
    b = annual.index[0]
    summer, winter = year.loc["2026-07-07", f"energy_delivered_wh:{b}"], year.loc["2026-01-13", f"energy_delivered_wh:{b}"]
    assert summer.to_numpy() == pytest.approx(np.roll(winter.to_numpy(), -1))
    # Sundays and holidays have no day type that ran: nothing (the day type 'day' stands for every date here)
    assert (year.loc["2026-03-15"].sum() > 0).all()


def test_stated_days_a_year_that_are_not_the_calendars_keep_the_year_from_being_laid(tmp_path):
    from sbeh_yield.batch.run import on_calendar

    sc = load_scenario(CAMPUS)  # weekday 251 days: the 2026 reference calendar (no holidays) has 261
    tables, notes = on_calendar({"hourly": pd.DataFrame()}, sc, sc.run_clock(), [sc.day_types["weekday"]], 0.0, 86400.0)
    assert "year_hourly" not in tables and any("weekday: 251 stated, 261 in 2026" in n for n in notes)
    assert any("assumed" in n for n in notes)


def test_the_report_states_the_clock_it_used(peak_tmp, tmp_path):
    from sbeh_yield.output.reports import write_reports

    run = _peak(peak_tmp, "2026-03-10T08:00")
    write_reports(run, tmp_path)
    html = (tmp_path / "report.html").read_text()
    assert "simulation time 0 s = 2026-03-10T08:00:00+01:00 (Europe/Rome, public holidays of IT" in html
    assert "stated in scenario.toml [clock]" in html


def test_an_assumed_clock_is_said_in_the_notes():
    from sbeh_yield.batch.run import on_calendar

    sc = load_scenario(CAMPUS)
    _, notes = on_calendar({}, sc, sc.run_clock(), [sc.day_types["weekday"]], 25200.0, 32400.0)
    assert notes[0].startswith("Clock: simulation time 0 s = 2026-01-05T00:00:00+00:00") and "assumed" in notes[0]
    assert "weekday on 2026-01-05 (Monday)" in notes[0]
