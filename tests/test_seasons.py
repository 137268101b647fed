"""Seasons, lifetime and window profiles: input checks, hand-computed tables, the campus window."""

import dataclasses
import math
import shutil

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.budgets import profiles, seasons
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.scenario import load_scenario

from assessment_fixtures import CAMPUS, WINDOW_S, campus_window_run


def hourly_table(per_hour, bumps=("a",), seeds=(1, 2), days=1):
    rows = []
    for seed in seeds:
        for bump in bumps:
            for k in range(24 * days):
                rows.append({"seed": seed, "bump_id": bump, "day": k // 24, "hour": k % 24,
                             "hour_start_s": k * 3600.0, "duration_s": 3600.0,
                             "energy_wh": per_hour[k % 24], "energy_load_wh": per_hour[k % 24],
                             "energy_delivered_wh": per_hour[k % 24], "vehicles": 10 * (k % 24)})
    return pd.DataFrame(rows)


# --- traffic factors --------------------------------------------------------------------------

def test_defaults_load_and_average_one():
    f = seasons.load_traffic_factors()
    assert len(f.month_factors) == 12 and abs(np.mean(f.month_factors) - 1) <= seasons.FACTOR_MEAN_TOLERANCE
    assert len(f.day_of_week_factors) == 7 and f.life_years >= 1


@pytest.mark.parametrize("table, field, text", [
    ({"month_factors": [1.0] * 11}, "traffic_factors.month_factors", "expected 12 numbers"),
    ({"month_factors": [1.1] * 12}, "traffic_factors.month_factors", "must average 1"),
    ({"month_factors": [1.0] * 11 + ["x"]}, "traffic_factors.month_factors", "expected 12 numbers"),
    ({"day_of_week_factors": [1, 1, 1, 1, 1, 1, 1.5]}, "traffic_factors.day_of_week_factors", "must average 1"),
    ({"availability_pct": 101}, "traffic_factors.availability_pct", "between 0 and 100"),
    ({"life_years": 2.5}, "traffic_factors.life_years", "whole number"),
    ({"growth_pct_per_yr": 1}, "traffic_factors.growth_pct_per_yr", "unknown key"),
])
def test_bad_factors_are_one_line_naming_file_and_field(table, field, text):
    with pytest.raises(InputError) as err:
        _scenario_factors(table, "city/scenario.toml")
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(f"city/scenario.toml: {field}:") and text in msg


def _scenario_factors(table, file):
    """A scenario's ``[traffic_factors]`` over the defaults, as the scenario's loader parses it."""
    return seasons.parse_traffic_factors(table, file=file, base=seasons.load_traffic_factors(), where="traffic_factors")


def test_month_factors_within_tolerance_are_accepted():
    ok = [1.0] * 11 + [1.0 + 12 * 0.004]  # mean 1.004
    f = _scenario_factors({"month_factors": ok}, "s.toml")
    assert f.month_factors[-1] == pytest.approx(1.048)
    assert f.growth_pct_per_year == seasons.load_traffic_factors().growth_pct_per_year


def test_scenario_file_with_all_three_tables_loads(tmp_path):
    folder = tmp_path / "campus"
    shutil.copytree(CAMPUS, folder)
    with (folder / "scenario.toml").open("a") as fh:
        fh.write('\n[traffic_factors]\nlife_years = 15\n[hourly_profile]\nname = "urban-weekend"\n'
                 '[uncertainty]\ndemand_pct = 20\n')
    sc = load_scenario(folder)
    assert sc.traffic_factors.life_years == 15
    assert sc.hourly_profile.name == "urban-weekend"


# --- month by hour and lifetime -----------------------------------------------------------------

def test_month_hour_table_scales_the_average_day():
    shape = np.arange(24, dtype=float)
    f = seasons.load_traffic_factors()
    mh = seasons.month_hour_energy(hourly_table(shape), f)
    assert mh.shape == (12 * 24, 7)
    jan = mh[mh["month"] == 1].set_index("hour")["energy_delivered_wh"]
    assert jan.to_numpy() == pytest.approx(shape * f.month_factors[0])
    year = float((mh["energy_delivered_wh"] * mh["days_in_month"]).sum())
    assert year == pytest.approx(shape.sum() * sum(d * m for d, m in zip(seasons.DAYS_IN_MONTH, f.month_factors)))
    # a simulated weekday stands for Monday-Friday: divided by their mean factor
    wk = seasons.month_hour_energy(hourly_table(shape), f, represents_days=range(5))
    ratio = wk["energy_delivered_wh"].sum() / mh["energy_delivered_wh"].sum()
    assert ratio == pytest.approx(1.0 / np.mean(f.day_of_week_factors[:5]))


def test_month_hour_refuses_partial_days():
    h = hourly_table(np.ones(24))
    with pytest.raises(InputError, match="expand_window"):
        seasons.month_hour_energy(h[h["hour"] < 12], seasons.load_traffic_factors())


def test_lifetime_compounds_growth_degradation_and_availability():
    f = dataclasses.replace(seasons.load_traffic_factors(), growth_pct_per_year=2.0,
                            degradation_pct_per_year=1.5, availability_pct=95.0, life_years=12)
    exc = pd.DataFrame({"bump_id": ["a", "b"], "energy_delivered_wh_per_year_mean": [1000.0, 10.0],
                        "energy_delivered_wh_per_year_p90": [800.0, 7.0]})
    life = seasons.lifetime(exc, f)
    a = life[life["bump_id"] == "a"]
    assert list(a["year"]) == list(range(1, 13))
    y = np.arange(12)
    expected = 800.0 * 1.02 ** y * 0.985 ** y * 0.95
    assert a["energy_delivered_wh_per_year_p90"].to_numpy() == pytest.approx(expected)
    assert a["cumulative_energy_delivered_wh_p90"].iloc[-1] == pytest.approx(expected.sum())


# --- window profiles ------------------------------------------------------------------------------

def test_profile_files_validate():
    ps = profiles.load_hourly_profiles()
    assert next(iter(ps)) == "urban-weekday"
    for p in ps.values():
        assert sum(p.shares) == pytest.approx(1.0) and p.source
    with pytest.raises(InputError, match=r"s\.toml: hourly_profile\.shares_pct: the 24 shares must add up to 100"):
        profiles.parse_hourly_profile({"shares_pct": [5.0] * 24}, file="s.toml", scenario_name="s")
    with pytest.raises(InputError, match=r"hourly_profile\.name: unknown profile"):
        profiles.parse_hourly_profile({"name": "nope"}, file="s.toml", scenario_name="s")


def test_window_share_sums_the_hours_pro_rata():
    flat = profiles.load_hourly_profiles()["flat"]
    assert profiles.window_share_of_day(0, 7200, flat) == pytest.approx(2 / 24)
    w = profiles.HourlyProfile("w", tuple([0.0] * 7 + [0.5, 0.5] + [0.0] * 15))
    assert profiles.window_share_of_day(7 * 3600 + 1800, 9 * 3600, w) == pytest.approx(0.75)
    assert profiles.window_share_of_day(0, 2 * 86400, w) == pytest.approx(2.0)  # two full days
    with pytest.raises(InputError, match="no traffic in the window"):
        profiles.expand_window(hourly_table(np.ones(24)), 0, 3600, w)


def test_expand_window_names_the_profile_and_divides_by_its_share():
    per_hour = np.arange(24, dtype=float) + 1.0
    h = hourly_table(per_hour)
    window = h[(h["hour"] >= 7) & (h["hour"] < 9)]
    p = profiles.HourlyProfile("truth", tuple(per_hour / per_hour.sum()))
    out = profiles.expand_window(window, 7 * 3600.0, 9 * 3600.0, p)
    assert (out["profile"] == "truth").all()
    assert out["window_energy_delivered_wh"].to_numpy() == pytest.approx(8.0 + 9.0)
    assert out["window_energy_delivered_wh_per_hour"].to_numpy() == pytest.approx(8.5)
    # the profile is the day's own shape: the estimate is the day exactly
    assert out["energy_delivered_wh_per_day_estimate"].to_numpy() == pytest.approx(per_hour.sum())
    assert out["window_share_of_day"].iloc[0] == pytest.approx(17.0 / per_hour.sum())


def test_campus_window_is_reported_as_simulated():
    run = campus_window_run()
    p = profiles.load_hourly_profiles()["urban-weekday"]
    out = profiles.expand_window(run.hourly, *WINDOW_S, p)
    share = p.shares[7] + p.shares[8]
    assert out["window_share_of_day"].to_numpy() == pytest.approx(share)
    sums = run.hourly.groupby(["seed", "bump_id"])[["energy_wh", "vehicles"]].sum().reset_index()
    merged = out.merge(sums, on=["seed", "bump_id"])
    assert merged["window_energy_wh"].to_numpy() == pytest.approx(merged["energy_wh"].to_numpy())
    assert merged["energy_wh_per_day_estimate"].to_numpy() == pytest.approx(merged["energy_wh"].to_numpy() / share)
    assert (merged["window_vehicles"] == merged["vehicles"]).all() and (out["window_duration_s"] == 7200.0).all()
    daily = profiles.daily_from_window(out)
    assert (daily["profile"] == "urban-weekday").all() and (daily["duration_s"] == 86400.0).all()


def test_hourly_from_window_feeds_the_month_hour_table():
    run = campus_window_run()
    p = profiles.load_hourly_profiles()["urban-weekday"]
    expanded = profiles.expand_window(run.hourly, *WINDOW_S, p)
    hourly = profiles.hourly_from_window(expanded, p)
    assert len(hourly) == 24 * len(expanded) and (hourly["profile"] == p.name).all()
    per_day = hourly.groupby(["seed", "bump_id"])["energy_delivered_wh"].sum()
    est = expanded.set_index(["seed", "bump_id"])["energy_delivered_wh_per_day_estimate"]
    assert per_day.to_numpy() == pytest.approx(est.reindex(per_day.index).to_numpy())
    # the window's own hours get back exactly what was simulated in them
    sim = run.hourly.groupby(["seed", "bump_id"])["energy_delivered_wh"].sum()
    win = hourly[hourly["hour"].isin([7, 8])].groupby(["seed", "bump_id"])["energy_delivered_wh"].sum()
    assert win.to_numpy() == pytest.approx(sim.reindex(win.index).to_numpy())
    mh = seasons.month_hour_energy(hourly, seasons.load_traffic_factors())
    assert mh.groupby("bump_id").size().eq(12 * 24).all()
    with pytest.raises(InputError, match="not expanded with profile"):
        profiles.hourly_from_window(expanded, profiles.load_hourly_profiles()["flat"])
