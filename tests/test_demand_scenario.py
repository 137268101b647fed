"""An existing scenario's ``[demand]`` counts: the run samples routes to them in place of its own
(cached), simulates the hours counted, and the counts' timestamps set the clock."""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

from sbeh_yield import cache
from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.clock import dated_clock, offset_zone
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.paths import repo_dir

CAMPUS = repo_dir() / "scenarios" / "campus"
#: Counts at three of the campus bumps and one street, 08:00-09:00 of a Tuesday, at UTC+1.
COUNTS = ["b1,,2026-03-10T08:00+01:00,passenger_car,60", "b3,,2026-03-10T08:00+01:00,passenger_car,40",
          "b3,,2026-03-10T08:00+01:00,rigid_truck,3", "edge:C0C1,,2026-03-10T08:00+01:00,passenger_car,30",
          "b5,,2026-03-10T08:00+01:00,passenger_car,25"]


def _campus(tmp_path: Path, rows: list[str], extra: str = "") -> Path:
    """The campus scenario with a ``[demand]`` counts file (and ``extra`` TOML)."""
    folder = tmp_path / "campus"
    shutil.copytree(CAMPUS, folder)
    (folder / "counts.csv").write_text("station,direction,hour,class,count\n" + "\n".join(rows) + "\n")
    with open(folder / "scenario.toml", "a") as fh:
        fh.write(f'\n[demand]\ncounts = "counts.csv"\n{extra}')
    return folder


@pytest.fixture()
def own_cache(tmp_path, monkeypatch):
    root = tmp_path / "cache"
    monkeypatch.setenv(cache.ENV, str(root))
    return root


def test_the_run_samples_routes_to_the_counts_in_place_of_the_scenarios_own(tmp_path, own_cache, capsys):
    folder = _campus(tmp_path, COUNTS)
    sc = load_scenario(folder)
    assert sc.demand.needs_routes and (sc.begin_s, sc.end_s) == (8 * 3600.0, 9 * 3600.0)  # the hours counted
    out = tmp_path / "r"
    assert main(["run", str(folder), "--out", str(out), "--seeds", "1", "--no-plots"]) == 0
    printed = capsys.readouterr().out
    assert "they replace the scenario's own routes (bus.rou.xml, traffic.rou.xml)" in printed
    fit = pd.read_parquet(out / "demand_fit.parquet")
    assert len(fit) == len(COUNTS) and set(fit["hour"]) == {8}
    assert (fit["geh"] < 5).mean() >= 0.85, fit.to_string()
    prov = json.loads((out / "sbeh-yield-reports.json").read_text())["provenance"]
    routes = prov["demand_routes"]
    assert routes["replaced"] == ["bus.rou.xml", "traffic.rou.xml"] and routes["seed"] == 1
    assert Path(routes["routes"]).is_relative_to(own_cache / "demand")
    assert any("replace the scenario's own routes" in n for n in prov["demand_notes"])
    # the vehicles driven are the sampled ones (routeSampler's ids: <class key>.<n>), none of the campus's
    crossings = pd.read_parquet(out / "crossings.parquet")
    assert len(crossings) and crossings["vehicle_id"].str.match(r"^(passenger_car|rigid_truck)\.\d+$").all()
    sampled = {v.get("id") for v in ET.parse(routes["routes"]).getroot().iter("vehicle")}
    assert set(crossings["vehicle_id"]) <= sampled
    # a second run finds them in the cache: the same routes, not sampled again
    entry = Path(routes["routes"]).parent
    stamp = entry.stat().st_mtime_ns
    again = tmp_path / "r2"
    assert main(["run", str(folder), "--out", str(again), "--seeds", "1", "--no-plots", "--quiet"]) == 0
    prov2 = json.loads((again / "sbeh-yield-reports.json").read_text())["provenance"]
    assert prov2["demand_routes"]["digest"] == routes["digest"] and entry.stat().st_mtime_ns == stamp
    assert cache.info(own_cache)["kinds"]["demand"]["entries"] == 1


def test_a_day_type_with_its_own_routes_keeps_them_with_a_note(tmp_path, own_cache):
    from sbeh_yield.traffic.counted_routes import sampled_scenario

    sc = sampled_scenario(load_scenario(_campus(tmp_path, COUNTS[:1])))
    assert [p.name for p in sc.route_files] == ["routes.rou.xml"] and sc.demand.routes == sc.route_files[0]
    assert sc.day_types["holiday"].route_files[0].name == "traffic.rou.xml"
    assert any("day type holiday drives its own route files (traffic.rou.xml)" in n for n in sc.demand.notes)
    assert "counted.passenger_car" in set(sc.vtypes["vtype_id"])


def test_a_counted_hour_outside_the_scenarios_period_is_one_line(tmp_path, capsys):
    folder = _campus(tmp_path, ["b1,,7,passenger_car,60"])
    text = (folder / "scenario.toml").read_text().replace("end_s = 86400", "end_s = 3600")
    (folder / "scenario.toml").write_text(text)
    with pytest.raises(InputError, match=r"counts.csv: line 2, hour: hour 7 .* outside the scenario's period 0-3600"):
        load_scenario(folder)
    assert main(["run", str(folder), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "counts.csv: line 2, hour" in err[0] and not (tmp_path / "r").exists()


def test_whole_day_counts_give_the_hourly_profile(tmp_path):
    rows = [f"b1,,{h},passenger_car,{5 + h}" for h in range(24)]
    sc = load_scenario(_campus(tmp_path, rows))
    assert sc.hourly_profile.name == "counts" and sc.hourly_profile.shares[23] > sc.hourly_profile.shares[0]
    assert abs(sum(sc.hourly_profile.shares) - 1.0) < 1e-9 and (sc.begin_s, sc.end_s) == (0.0, 86400.0)
    assert sc.clock is None  # plain hours set no date


def test_routes_already_sampled_are_driven_as_they_are(tmp_path):
    sc = load_scenario(_campus(tmp_path, COUNTS[:1], 'routes = "traffic.rou.xml"\n'))
    assert not sc.demand.needs_routes and (sc.begin_s, sc.end_s) == (0.0, 86400.0)
    with pytest.raises(InputError, match="demand.routes: vtypes.add.xml is not one of the scenario's route files"):
        load_scenario(_campus(tmp_path / "x", COUNTS[:1], 'routes = "vtypes.add.xml"\n'))


# --- the clock ----------------------------------------------------------------------------------------

def test_count_timestamps_set_the_clock_at_their_offset_or_utc(tmp_path):
    sc = load_scenario(_campus(tmp_path, COUNTS))
    assert sc.clock.start == pd.Timestamp("2026-03-10T00:00", tz="Etc/GMT-1") and sc.clock.timezone == "Etc/GMT-1"
    assert "counts.csv" in sc.clock.origin and "UTC offset +01:00" in sc.clock.origin and not sc.clock.assumed
    plain = load_scenario(_campus(tmp_path / "p", [r.replace("+01:00", "") for r in COUNTS]))
    assert plain.clock.start == pd.Timestamp("2026-03-10T00:00", tz="UTC") and "no UTC offset" in plain.clock.origin
    # a stated clock on the counts' date (at their offset) is kept and says the date is theirs too
    folder = _campus(tmp_path / "z", COUNTS, "")
    (folder / "scenario.toml").write_text((folder / "scenario.toml").read_text()
                                          + '\n[clock]\nstart = "2026-03-10T00:00"\ntimezone = "Europe/Berlin"\n')
    berlin = load_scenario(folder)
    assert berlin.clock.timezone == "Europe/Berlin" and "on the date of the timestamps of counts.csv" in berlin.clock.origin
    # --timezone re-zones the counts' clock and keeps saying where it comes from
    from sbeh_yield.inputs.clock import override

    moved = override(plain.clock, None, "Europe/Berlin")
    assert moved.start == pd.Timestamp("2026-03-10T00:00", tz="Europe/Berlin") and "counts.csv" in moved.origin


@pytest.mark.parametrize("clock, words", [
    ('start = "2026-03-11T00:00"', r"clock.start: the clock starts on 2026-03-11, the counts of counts.csv are of 2026-03-10"),
    ('start = "2026-03-10T08:00"', r"clock.start: the clock starts at 08:00, not midnight"),
    ('start = "2026-03-10T00:00"\ntimezone = "America/New_York"', r"clock.timezone: .*offset \+01:00.* -04:00 on 2026-03-10"),
])
def test_a_stated_clock_that_clashes_with_the_counts_is_one_line(tmp_path, capsys, clock, words):
    folder = _campus(tmp_path, COUNTS)
    (folder / "scenario.toml").write_text((folder / "scenario.toml").read_text() + f"\n[clock]\n{clock}\n")
    with pytest.raises(InputError, match=words):
        load_scenario(folder)
    assert main(["run", str(folder), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "scenario.toml: clock." in err[0]


def test_offsets_and_zones():
    assert offset_zone("+02:00") == "Etc/GMT-2" and offset_zone("-05:00") == "Etc/GMT+5"
    assert offset_zone("+00:00") == "UTC" and offset_zone("+05:30") is None
    assert dated_clock("2024-05-14", "Europe/Berlin", "+02:00", what="x").start.utcoffset().seconds == 7200
    with pytest.raises(InputError, match="carry the UTC offset \\+01:00, Europe/Berlin has \\+02:00"):
        dated_clock("2024-05-14", "Europe/Berlin", "+01:00", what="the counts", field="--timezone")
    with pytest.raises(InputError, match="no IANA fixed-offset zone"):
        dated_clock("2024-05-14", None, "+05:30", what="the counts")
