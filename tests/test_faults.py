"""Fault injection: bad or awkward input, a damaged cache, symlink loops, unusable cache folders.

Every bad input must end in one line on stderr, exit status 2 and nothing written; every
damaged cache entry must be repaired with one warning and give the results of a clean run.
SUMO runs are short (07:00-07:10 of the bundled campus scenario).
"""

from __future__ import annotations

import math
import shutil
import warnings
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sbeh_yield import bounds
from sbeh_yield.batch import units as engine  # plan_units, unit_key, prepared_digest
from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.inputs.validate import MAX_SEED, check_seed

SEED_LIMIT = MAX_SEED + 1
from sbeh_yield.paths import data_dir, repo_dir
from sbeh_yield import cache
from sbeh_yield.traffic import netprep

CAMPUS = repo_dir() / "scenarios" / "campus"
BEGIN_S, END_S = 25200.0, 25800.0  # 07:00-07:10
PROTOTYPE = data_dir() / "designs" / "paper-prototype.toml"


# --- helpers -------------------------------------------------------------------------------------

@pytest.fixture(autouse=True)
def own_cache(tmp_path, monkeypatch):
    """Each test its own cache root (and a fresh memo of which roots are usable)."""
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    cache._usable_root.cache_clear()
    yield tmp_path / "cache"
    cache._usable_root.cache_clear()


@pytest.fixture
def campus(tmp_path) -> Path:
    folder = tmp_path / "campus"
    shutil.copytree(CAMPUS, folder)
    return folder


def refused(argv, capsys, *words, out: Path | None = None) -> str:
    """Run the CLI in process: exit 2, one line naming ``words``, no traceback, nothing at ``out``."""
    rc = main([str(a) for a in argv])
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("sbeh-yield: error: ")
    for w in words:
        assert w in err, (w, err)
    if out is not None:
        assert not out.exists(), f"{out} was written"
    return err


def design_file(tmp_path, section: str, key: str, value) -> Path:
    text = PROTOTYPE.read_text()
    lines, inside = [], False
    for line in text.splitlines():
        if line.startswith("["):
            inside = line.strip() == f"[{section}]"
        if inside and line.split("=")[0].strip() == key:
            line = f"{key} = {value}"
        lines.append(line)
    path = tmp_path / f"bad-{key}.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def set_bump(folder: Path, row: str) -> None:
    (folder / "bumps.csv").write_text("bump_id,edge,pos_m,lanes,design,crossing_speed_kmh\n" + row + "\n")


def traffic(folder, seed=1):
    from sbeh_yield.traffic.layer import run_traffic

    return run_traffic(load_scenario(folder), seed, begin_s=BEGIN_S, end_s=END_S)


def entries(root: Path, kind: str, name: str) -> list[Path]:
    return sorted(p for p in (root / kind).glob(f"*/{name}"))


# --- the cache cannot lie ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def clean_run(tmp_path_factory):
    """Crossings of a run on a fresh cache (the reference of every repair)."""
    import os

    root = tmp_path_factory.mktemp("clean-cache")
    old = os.environ.get(cache.ENV)
    os.environ[cache.ENV] = str(root)
    cache._usable_root.cache_clear()
    try:
        res = traffic(CAMPUS)
    finally:
        if old is None:
            del os.environ[cache.ENV]
        else:
            os.environ[cache.ENV] = old
        cache._usable_root.cache_clear()
    assert len(res.crossings) > 20
    return res


def _cut_routes(path: Path, keep: int = 100) -> None:
    """Keep the first ``keep`` vehicles: still valid XML, fewer crossings."""
    tree = ET.parse(path)
    root = tree.getroot()
    for el in [e for e in root if e.tag in ("vehicle", "trip", "flow")][keep:]:
        root.remove(el)
    tree.write(path, encoding="UTF-8", xml_declaration=True)


def _same_crossings(a, b) -> None:
    cols = ["bump_id", "vehicle_id", "time_s", "speed_mps"]
    pd.testing.assert_frame_equal(a.crossings[cols].reset_index(drop=True), b.crossings[cols].reset_index(drop=True))


@pytest.mark.parametrize("damage", ["cut routes", "truncated net", "no prepared.json", "truncated prepared.json",
                                    "no digests.json", "edited digests.json"])
def test_damaged_cache_is_rebuilt_with_one_warning(own_cache, clean_run, damage):
    traffic(CAMPUS)  # fills this test's cache
    (net_dir,) = [p.parent for p in entries(own_cache, "net", "net.xml")]
    routes = [p for p in entries(own_cache, "routes", "traffic.rou.xml")]
    assert routes and (net_dir / cache.DIGESTS).is_file()
    if damage == "cut routes":
        _cut_routes(routes[0])
    elif damage == "truncated net":
        data = (net_dir / "net.xml").read_bytes()
        (net_dir / "net.xml").write_bytes(data[: len(data) // 2])
    elif damage == "no prepared.json":
        (net_dir / "prepared.json").unlink()
    elif damage == "truncated prepared.json":
        (net_dir / "prepared.json").write_text('{"pieces": {')
    elif damage == "no digests.json":
        (net_dir / cache.DIGESTS).unlink()
    else:
        (net_dir / cache.DIGESTS).write_text("{not json")
    with pytest.warns(cache.CacheWarning) as caught:
        again = traffic(CAMPUS)
    msgs = [str(w.message) for w in caught if issubclass(w.category, cache.CacheWarning)]
    assert len(msgs) == 1 and "\n" not in msgs[0] and "rebuilt" in msgs[0]
    _same_crossings(again, clean_run)
    assert cache.damage(net_dir) is None and all(cache.damage(r.parent) is None for r in routes)
    with warnings.catch_warnings():  # repaired: the next run is silent
        warnings.simplefilter("error", cache.CacheWarning)
        traffic(CAMPUS)


def test_cut_routes_would_have_changed_the_result(own_cache, clean_run):
    """The damage the cache check catches is real: SUMO on the cut file gives other crossings."""
    from sbeh_yield.traffic import layer

    traffic(CAMPUS)
    (routes,) = entries(own_cache, "routes", "traffic.rou.xml")
    _cut_routes(routes)
    sc = load_scenario(CAMPUS)
    with pytest.warns(cache.CacheWarning):
        prepared = netprep.prepare(sc)  # repaired here: run SUMO on a cut copy directly instead
    cut = routes.parent.parent / "cut.rou.xml"
    shutil.copy(next(p for p in prepared.route_files if p.name == "traffic.rou.xml"), cut)
    _cut_routes(cut)
    lying = replace(prepared, route_files=tuple(cut if p.name == "traffic.rou.xml" else p
                                                for p in prepared.route_files))
    real_prepare = netprep.prepare
    try:
        netprep.prepare = lambda *a, **k: lying
        res = layer.run_traffic(sc, 1, begin_s=BEGIN_S, end_s=END_S)
    finally:
        netprep.prepare = real_prepare
    assert len(res.crossings) < len(clean_run.crossings)


def test_prepared_digest_is_stable_and_names_the_content(own_cache, tmp_path):
    sc = load_scenario(CAMPUS)
    first = netprep.prepare(sc)
    assert netprep.prepare(sc, tmp_path / "other-cache").digest == first.digest  # rebuilt: same bytes
    assert "generated on" not in first.net_file.read_text()[:2000]
    moved = load_scenario(CAMPUS)
    b = moved.bumps.copy()
    b.loc[0, "pos_m"] += 5.0
    assert netprep.prepare(replace(moved, bumps=b)).digest != first.digest


def test_unit_key_covers_the_prepared_files(own_cache):
    sc = load_scenario(CAMPUS)
    types = sc.day_types
    args = dict(day_types=[types["weekday"]], seeds=[1], designs=[None], drive="mmr", begin_s=BEGIN_S, end_s=END_S)
    (unit,) = engine.plan_units(sc, **args)
    assert unit.prepared == engine.prepared_digest(sc, types["weekday"])
    assert engine.unit_key(replace(unit, prepared="something else"), sc, types["weekday"]) != unit.key
    cache.clear()
    cache._usable_root.cache_clear()
    (again,) = engine.plan_units(sc, **args)
    assert again.key == unit.key  # a rebuilt cache holds the same content: the same key


def test_store_is_not_fooled_by_a_damaged_cache(own_cache, tmp_path, campus):
    from sbeh_yield.batch.run import run_scenario

    store = tmp_path / "store"
    kw = dict(seeds=1, begin_s=BEGIN_S, end_s=END_S, store=store)
    first = run_scenario(campus, **kw)
    for r in entries(own_cache, "routes", "traffic.rou.xml"):
        _cut_routes(r)
    with pytest.warns(cache.CacheWarning):
        second = run_scenario(campus, **kw)
    assert second.ran == [] and second.reused == first.ran  # same content, same key: found
    pd.testing.assert_frame_equal(first.axles, second.axles)
    # a lying store folder is not found for the true content: a unit's key names its prepared files
    (unit,) = first.units
    assert engine.unit_key(replace(unit, prepared="0" * 64), load_scenario(campus),
                           load_scenario(campus).day_types[unit.day_type]) != unit.key


def test_unusable_cache_folder_falls_back_with_one_warning(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv(cache.ENV, str(blocker / "cache"))
    monkeypatch.setattr(cache, "fallback_root", lambda: tmp_path / "fallback")
    with pytest.warns(cache.CacheWarning, match="cannot use the cache folder") as caught:
        where = netprep.cache_root()
        again = netprep.cache_root()
    assert len(caught) == 1 and where == again == tmp_path / "fallback"
    assert (where / cache.TAG_NAME).is_file() and oct(where.stat().st_mode & 0o777) == "0o700"


def test_unusable_home_falls_back(tmp_path, monkeypatch, clean_run):
    blocker = tmp_path / "home-is-a-file"
    blocker.write_text("")
    monkeypatch.delenv(cache.ENV)
    monkeypatch.setenv("HOME", str(blocker))
    fallback = tmp_path / "tmp"
    monkeypatch.setattr(cache, "fallback_root", lambda: fallback)
    with pytest.warns(cache.CacheWarning, match="cannot use the cache folder"):
        res = traffic(CAMPUS)
    _same_crossings(res, clean_run)
    assert list((fallback / "net").glob("*/net.xml"))


def test_cache_root_that_is_a_symlink_loop_falls_back(tmp_path, monkeypatch):
    (tmp_path / "l1").symlink_to(tmp_path / "l2")
    (tmp_path / "l2").symlink_to(tmp_path / "l1")
    monkeypatch.setenv(cache.ENV, str(tmp_path / "l1"))
    monkeypatch.setattr(cache, "fallback_root", lambda: tmp_path / "fallback")
    with pytest.warns(cache.CacheWarning):
        where = cache.root()
    assert cache.writable_reason(where) is None


def test_cache_command_info_and_clear(own_cache, capsys):
    traffic(CAMPUS)
    assert main(["cache", "--json"]) == 0
    import json

    info = json.loads(capsys.readouterr().out)
    assert info["root"] == str(own_cache) and info["kinds"]["net"]["entries"] == 1
    assert info["kinds"]["routes"]["entries"] >= 1 and not info["kinds"]["net"]["damaged"]
    (own_cache / "keep.txt").write_text("not ours")
    assert main(["cache", "--clear"]) == 0
    assert "removed" in capsys.readouterr().out
    assert not (own_cache / "net").exists() and (own_cache / "keep.txt").exists()
    assert main(["cache", "--info"]) == 0 and "0 entries" in capsys.readouterr().out


# --- symlink loops --------------------------------------------------------------------------------

def test_symlink_loops_are_one_line_errors(tmp_path, campus, capsys):
    (tmp_path / "l1").symlink_to(tmp_path / "l2")
    (tmp_path / "l2").symlink_to(tmp_path / "l1")
    out = tmp_path / "out"
    refused(["traffic", tmp_path / "l1", "--out", out], capsys, "l1", out=out)
    (campus / "bumps.csv").unlink()
    (campus / "bumps.csv").symlink_to(tmp_path / "l1")
    refused(["traffic", campus, "--out", out], capsys, "bumps.file", "symlink loop", out=out)


# --- physical plausibility ----------------------------------------------------------------------------

@pytest.mark.parametrize("section, key, value, words", [
    ("profile", "height_m", 88.9, ["profile.height_m", "88.9", "[0.01, 0.15] m"]),
    ("harvester", "mechanical_damping_ratio", 1e6, ["mechanical_damping_ratio", "1e+06", "[0, 2]"]),
    ("cover", "mass_kg", 1.5e5, ["cover.mass_kg", "150000"]),
    ("cover", "stroke_m", 0.5, ["cover.stroke_m"]),
    ("harvester", "gear_ratio", 5000, ["harvester.gear_ratio", "5000"]),
    ("electronics", "power_electronics_efficiency", 0.01, ["power_electronics_efficiency"]),
])
def test_absurd_design_refused(tmp_path, capsys, section, key, value, words):
    path = design_file(tmp_path, section, key, value)
    out = tmp_path / "trace.parquet"
    refused(["crossing", "--speed-kmh", 10, "--design", path, "--trace", out], capsys, str(path), *words, out=out)


def test_design_kernel_work_is_capped(tmp_path):
    # inside every field's range, but a generator damping so strong that the cover's rate explodes
    path = design_file(tmp_path, "harvester", "load_resistance_ohm", 0.001)
    path.write_text(path.read_text().replace("internal_resistance_ohm = 1.0", "internal_resistance_ohm = 0.0")
                    .replace("torque_constant_nm_per_a = 0.034454", "torque_constant_nm_per_a = 1.0")
                    .replace("voltage_constant_v_s_per_rad = 0.034454", "voltage_constant_v_s_per_rad = 1.0")
                    .replace("gear_ratio = 50.0", "gear_ratio = 900.0"))
    with pytest.warns(bounds.PlausibilityWarning), pytest.raises(InputError, match="fastest rate"):
        load_design(path)


def test_unusual_design_warns_once_and_can_be_silenced(tmp_path, monkeypatch):
    path = design_file(tmp_path, "harvester", "mechanical_damping_ratio", 0.8)
    with pytest.warns(bounds.PlausibilityWarning) as caught:
        load_design(path)
    assert len(caught) == 1 and "\n" not in str(caught[0].message) and "0.8" in str(caught[0].message)
    monkeypatch.setenv(bounds.QUIET_ENV, "harvester.mechanical_damping_ratio")
    with warnings.catch_warnings():
        warnings.simplefilter("error", bounds.PlausibilityWarning)
        load_design(path)


def test_absurd_axle_model_refused(tmp_path, capsys):
    src = (data_dir() / "vehicles" / "car-front.toml").read_text()
    bad = tmp_path / "heavy.toml"
    import re

    bad.write_text(re.sub(r"(?m)^tire_stiffness_n_per_m = [0-9.e+]+$", "tire_stiffness_n_per_m = 1e9", src))
    refused(["crossing", "--speed-kmh", 10, "--axle", bad], capsys, str(bad), "axle.tire_stiffness_n_per_m", "1e+09")


def test_absurd_vehicle_class_refused(tmp_path):
    from sbeh_yield.inputs.vehicles import load_vehicle_classes

    text = (data_dir() / "vehicle_classes.toml").read_text()
    path = tmp_path / "classes.toml"
    path.write_text(text.replace("mass_range_kg = [1050.0, 2100.0]", "mass_range_kg = [1050.0, 2100000.0]", 1))
    with pytest.raises(InputError, match=r"passenger_car.mass_range_kg.*2\.1e\+06"):
        load_vehicle_classes(path)


def test_absurd_vtype_params_refused():
    from sbeh_yield.inputs import vehicles

    classes = vehicles.load_vehicle_classes()
    for params, words in (({"sbeh.mass_kg": "3e6"}, "sbeh.mass_kg"),
                          ({"sbeh.mass_range_kg": "1000 5e6"}, "sbeh.mass_range_kg"),
                          ({"sbeh.axle_offsets_m": "1 90", "sbeh.axle_load_shares": "0.5 0.5",
                            "sbeh.axle_models": "car-front car-rear"}, "sbeh.axle_offsets_m")):
        with pytest.raises(InputError, match=words) as err:
            vehicles.vehicle_axles(classes, "passenger_car", vehicle_id="v", seed=1, params=params,
                                   length_m=100.0 if "sbeh.axle_offsets_m" in params else None,
                                   vtype_id="t", source="r.rou.xml")
        assert "r.rou.xml" in str(err.value) and "plausible range" in str(err.value)


def test_period_longer_than_a_year_refused(campus, tmp_path, capsys):
    out = tmp_path / "out"
    refused(["traffic", campus, "--out", out, "--end-s", 1e12], capsys, "end_s - begin_s", "3.16224e+07", out=out)
    refused(["run", campus, "--out", out, "--end-s", 1e12, "--seeds", 1], capsys, "end_s - begin_s", out=out)
    toml = campus / "scenario.toml"
    toml.write_text(toml.read_text().replace("end_s = 86400", "end_s = 1e12"))
    refused(["traffic", campus, "--out", out], capsys, "scenario.toml", "end_s - begin_s", out=out)


def test_crossing_speed_bounds(campus, tmp_path, capsys):
    out = tmp_path / "out"
    set_bump(campus, "b1,B1C1,67.8,all,paper-prototype,200")
    refused(["traffic", campus, "--out", out], capsys, "bumps.csv", "line 2", "crossing_speed_kmh", "200", out=out)
    set_bump(campus, "b1,B1C1,67.8,all,paper-prototype,40")  # plausible, but the campus streets are 30 km/h
    refused(["traffic", campus, "--out", out], capsys, "bumps.csv", "line 2", "speed limit", "30.0 km/h", out=out)
    set_bump(campus, "b1,B1C1,67.8,all,paper-prototype,30")  # the limit itself (stored as 8.33 m/s) is fine
    assert load_scenario(campus).bumps["crossing_speed_kmh"].iloc[0] == 30


def test_counts_capacity_checked_before_expanding(tmp_path, capsys):
    import time

    out = tmp_path / "out"
    rows = ["hour,class,count,speed_mean_kmh,speed_sd_kmh"]
    rows += [f"{h},passenger_car,{10_000_000 if h == 7 else 10},20,3" for h in range(24)]
    path = tmp_path / "huge.csv"
    path.write_text("\n".join(rows) + "\n")
    t0 = time.perf_counter()
    refused(["counts", path, "--out", out], capsys, str(path), "line 9", "count", "3600", out=out)
    assert time.perf_counter() - t0 < 20  # refused from the numbers, not after drawing 10^7 vehicles
    rows = ["hour,class,count,speed_mean_kmh,speed_sd_kmh"]
    for h in range(24):
        rows += [f"{h},passenger_car,{2000 if h == 7 else 10},20,3", f"{h},van,{2000 if h == 7 else 1},20,3"]
    path.write_text("\n".join(rows) + "\n")
    refused(["counts", path, "--out", out], capsys, "hour 7, all classes", "4000", out=out)


def test_counts_speed_bounds(tmp_path, capsys):
    rows = ["hour,class,count,speed_mean_kmh,speed_sd_kmh"] + [f"{h},passenger_car,5,{900 if h == 3 else 20},3"
                                                               for h in range(24)]
    path = tmp_path / "fast.csv"
    path.write_text("\n".join(rows) + "\n")
    refused(["counts", path, "--out", tmp_path / "out"], capsys, "line 5", "speed_mean_kmh", "900",
            out=tmp_path / "out")


# --- consistency ------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", [-1, SEED_LIMIT, 2 ** 40])
def test_one_seed_rule_everywhere(campus, tmp_path, capsys, seed):
    out = tmp_path / "out"
    refused(["traffic", campus, "--out", out, "--seed", seed], capsys, "--seed", str(seed), out=out)
    counts = data_dir() / "counts" / "sample_counts.csv"
    refused(["counts", counts, "--out", out, "--seed", seed], capsys, "seed", str(seed), out=out)
    refused(["costs", campus, "--out", out, "--seed", seed], capsys, "--seed", out=out)
    toml = campus / "scenario.toml"
    toml.write_text(toml.read_text().replace("seeds = [1, 2, 3]", f"seeds = [1, {seed}]"))
    if seed >= 0:
        refused(["traffic", campus, "--out", out], capsys, "run.seeds[1]", str(seed), out=out)
    for bad in (seed, 1.5, True, "3"):
        with pytest.raises(InputError):
            check_seed(bad)
    assert check_seed(SEED_LIMIT - 1) == SEED_LIMIT - 1 and check_seed(np.int64(0)) == 0


def test_bump_design_file_resolved_against_scenario_folder(campus, tmp_path, monkeypatch):
    shutil.copy(PROTOTYPE, campus / "mine.toml")
    set_bump(campus, "b1,B1C1,67.8,all,mine.toml,10")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    sc = load_scenario(campus)
    assert sc.bumps["design"].iloc[0] == str((campus / "mine.toml").resolve())
    assert load_design(sc.bumps["design"].iloc[0]).name == "mine"


def test_unknown_bump_design_names_the_bumps_line(campus, tmp_path, capsys):
    out = tmp_path / "out"
    set_bump(campus, "b1,B1C1,67.8,all,paper-prototype,10\nb2,C1B1,67.8,all,no-such-design,10")
    err = refused(["traffic", campus, "--out", out], capsys, "bumps.csv", "line 3", "no-such-design", out=out)
    assert "data/designs" not in err.split("error: ")[1].split(":")[0]
    set_bump(campus, "b1,B1C1,67.8,all,missing.toml,10")
    refused(["traffic", campus, "--out", out], capsys, "bumps.csv", "line 2", str(campus / "missing.toml"), out=out)


def _geo_road(tmp_path) -> Path:
    """The test road of tests/traffic_fixtures.py on a UTM-projected network (lon/lat usable)."""
    import subprocess
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from traffic_fixtures import make_road

    folder = make_road(tmp_path / "geo")
    (folder / "n.nod.xml").write_text('<nodes><node id="a" x="13.4000" y="52.5000"/>'
                                      '<node id="b" x="13.4040" y="52.5000"/></nodes>')
    (folder / "e.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>'
                                      '<edge id="ba" from="b" to="a" numLanes="1" speed="13.89"/></edges>')
    subprocess.run([netprep.sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "e.edg.xml", "--proj.utm", "true",
                    "-o", "road.net.xml"], cwd=folder, check=True, capture_output=True)
    return folder


def test_edge_and_lonlat_must_agree(tmp_path):
    folder = _geo_road(tmp_path)
    head = "bump_id,edge,pos_m,lon,lat,lanes,design,crossing_speed_kmh\n"
    # where lon,lat alone puts the bump: the same place given both ways is accepted
    (folder / "bumps.csv").write_text(head + "g1,,,13.402,52.49999,all,paper-prototype,10\n")
    alone = load_scenario(folder).bumps.iloc[0]
    (folder / "bumps.csv").write_text(head + f"g1,{alone['edge']},{alone['pos_m']:.3f},13.402,52.49999,all,"
                                             "paper-prototype,10\n")
    both = load_scenario(folder).bumps.iloc[0]
    assert both["edge"] == alone["edge"] and math.isclose(both["pos_m"], alone["pos_m"], abs_tol=1e-3)
    # 700 km away (Paris): refused, naming both places and the tolerance
    (folder / "bumps.csv").write_text(head + f"g1,{alone['edge']},{alone['pos_m']:.3f},2.35,48.85,all,"
                                             "paper-prototype,10\n")
    with pytest.raises(InputError, match=r"bumps.csv: line 2 \(bump 'g1'\).*m apart.*match_radius_m = 30 m"):
        load_scenario(folder)


# --- output checks ------------------------------------------------------------------------------------

def _harvested():
    from sbeh_yield.harvest import axles as hv

    ax = pd.DataFrame({"bump_id": "b", "vehicle_id": ["v1", "v1", "v2", "v2"], "time_s": [0.0, 0.9, 30.0, 31.1],
                       "speed_mps": 3.0, "axle_model": ["car-front", "car-rear"] * 2,
                       "axle_load_kg": [800.0, 600.0, 850.0, 650.0]})
    return hv.harvest(ax, load_design())


def test_axle_results_pass_on_real_results():
    out = _harvested()
    assert bounds.check_axle_results(out, stroke_m=0.0508) is out


@pytest.mark.parametrize("column, value, words", [
    ("energy_j", 1e6, "above the tire work"),
    ("energy_load_j", 1e5, "energy to the load"),
    ("body_peak_accel_mps2", 17910.0, "body acceleration"),
    ("tire_work_j", 1e9, "m g stroke"),
])
def test_axle_results_defects_listed(column, value, words):
    out = _harvested().copy()
    out.loc[2, column] = value
    if column == "tire_work_j":  # keep check 1 quiet: only the vehicle ledger breaks
        out.loc[2, "energy_j"] = 1.0
    with pytest.raises(bounds.ResultDefect, match=words) as err:
        bounds.check_axle_results(out, stroke_m=0.0508)
    assert not isinstance(err.value, InputError)
    rows = err.value.rows
    assert 2 in rows.index and ("vehicle_id" not in rows or set(rows["vehicle_id"]) <= {"v2"})


def test_harvest_refuses_to_return_a_defect(monkeypatch):
    from sbeh_yield.harvest import kernel

    real = kernel.unsort_columns

    def broken(out, order):
        cols = real(out, order)
        cols[kernel.O_ENERGY] *= 1e3  # a kernel that creates energy
        return cols

    monkeypatch.setattr(kernel, "unsort_columns", broken)
    with pytest.raises(bounds.ResultDefect, match="above the tire work"):
        _harvested()


def test_bounds_table_is_complete():
    for b in bounds.BOUNDS.values():
        assert b.low <= b.high and b.source.strip()
        lo = b.low if b.warn_low is None else b.warn_low
        hi = b.high if b.warn_high is None else b.warn_high
        assert b.low <= lo <= hi <= b.high, b.key
    # every design field has a bound
    import tomllib

    raw = tomllib.loads(PROTOTYPE.read_text())
    for section in ("cover", "profile", "harvester", "electronics"):
        for key, value in raw[section].items():
            if not isinstance(value, str):
                assert f"{section}.{key}" in bounds.BOUNDS
    assert "| `profile.height_m` |" in bounds.table_markdown()


def test_crossing_command_speed_and_load_bounds(tmp_path, capsys):
    out = tmp_path / "trace.parquet"
    refused(["crossing", "--speed-kmh", 500, "--trace", out], capsys, "--speed-kmh", "500", out=out)
    refused(["crossing", "--speed-kmh", 10, "--axle-load-kg", 2e5, "--trace", out], capsys, "--axle-load-kg",
            out=out)


def test_counts_crossing_speed_bound(tmp_path, capsys):
    counts = data_dir() / "counts" / "sample_counts.csv"
    out = tmp_path / "out"
    refused(["counts", counts, "--out", out, "--crossing-speed-kmh", 300], capsys, "--crossing-speed-kmh", "300",
            out=out)


def test_explicit_axle_parameters_kernel_work_capped():
    from sbeh_yield.harvest import axles as hv

    row = dict(bump_id="b", time_s=0.0, speed_mps=3.0, sprung_mass_kg=300.0, unsprung_mass_kg=0.01,
               suspension_stiffness_n_per_m=1.6e4, suspension_damping_ns_per_m=1e3, tire_stiffness_n_per_m=1.9e5)
    with pytest.raises(InputError, match="fastest rate"):
        hv.harvest(pd.DataFrame([row]), load_design())
    # an axle load barely above a truck axle's unsprung mass: a 0.1 kg body on truck springs
    with pytest.raises(InputError, match="fastest rate"):
        hv.harvest(pd.DataFrame([dict(bump_id="b", time_s=0.0, speed_mps=3.0, axle_model="truck-steer",
                                      axle_load_kg=550.1)]), load_design())


def test_read_only_cache_folder_falls_back(own_cache, monkeypatch, clean_run):
    """A cache folder that exists but refuses new files (root ignores chmod: the refusal is simulated)."""
    own_cache.mkdir(parents=True)
    real = cache.tempfile.mkstemp

    def read_only(*args, dir=None, **kw):
        if dir is not None and Path(dir) == own_cache:
            raise PermissionError(13, "Permission denied")
        return real(*args, dir=dir, **kw)

    monkeypatch.setattr(cache.tempfile, "mkstemp", read_only)
    monkeypatch.setattr(cache, "fallback_root", lambda: own_cache.parent / "fallback")
    with pytest.warns(cache.CacheWarning, match="Permission denied"):
        res = traffic(CAMPUS)
    _same_crossings(res, clean_run)
    assert not (own_cache / "net").exists()


def test_entry_replaced_by_a_file_is_rebuilt(own_cache, clean_run):
    traffic(CAMPUS)
    (net_dir,) = [p.parent for p in entries(own_cache, "net", "net.xml")]
    shutil.rmtree(net_dir)
    net_dir.write_text("not a folder")
    with pytest.warns(cache.CacheWarning, match="unreadable"):
        res = traffic(CAMPUS)
    _same_crossings(res, clean_run)
    assert net_dir.is_dir() and cache.damage(net_dir) is None


def test_budget_results_checked():
    from sbeh_yield.budgets import energy as budget

    ax = _harvested()
    ax.insert(0, "seed", 1)
    ax["class_key"] = "passenger_car"
    hourly = budget.hourly_budget(ax, 0.0, 3600.0, {"b": 0.9}, bumps=["b"], seeds=[1])
    assert bounds.check_budget_results(hourly) is hourly and hourly["energy_wh"].sum() > 0
    for column, value, words in (("energy_delivered_wh", 1e3, "energy_delivered_wh above energy_load_wh"),
                                 ("energy_wh", -1.0, "negative or non-finite energy_wh"),
                                 ("vehicles", 5000, "vehicles an hour")):
        bad = hourly.copy()
        bad.loc[bad.index[0], column] = value
        with pytest.raises(bounds.ResultDefect, match=words) as err:
            bounds.check_budget_results(bad)
        assert list(err.value.rows.index) == [bad.index[0]]
