"""OpenStreetMap extracts to scenario folders: a small extract written here (every rule) and the
real Bad Hersfeld extract from extract to report through the command line."""

from __future__ import annotations

import gzip
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.inputs import osm
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.paths import data_dir, repo_dir

HERSFELD = repo_dir().parent / "shared" / "real" / "osm" / "bad-hersfeld.osm.xml.gz"
HERSFELD_BUMPS = {"node/1719188132", "node/1767317105", "node/1767317106", "node/1767317107"}

LAT0, LON0 = 50.85, 9.70
M_PER_DEG_LAT = 111_195.0


def _lonlat(x_m: float, y_m: float) -> tuple[float, float]:
    return (LON0 + x_m / (M_PER_DEG_LAT * math.cos(math.radians(LAT0))),
            LAT0 + y_m / M_PER_DEG_LAT)


def write_extract(path: Path, *, roads: bool = True, extra_nodes: str = "", extra_ways: str = "") -> Path:
    """A 3 x 3 grid of residential streets 300 m apart (nodes 1-9), a footway beside it and
    traffic-calming elements: a bump mid-street (node 100), a bump on the footway (101), an
    island (102), a one-direction hump (103), a table tagged on a way (way 30), a bump on a
    parking aisle (108)."""
    nodes, ways = [], []
    for i in range(3):
        for j in range(3):
            nodes.append((1 + 3 * i + j, *_lonlat(300.0 * j, 300.0 * i), {}))
    nodes += [(100, *_lonlat(150.0, 0.0), {"traffic_calming": "bump"}),
              (101, *_lonlat(150.0, -40.0), {"traffic_calming": "bump"}),
              (102, *_lonlat(150.0, 300.0), {"traffic_calming": "island"}),
              (103, *_lonlat(450.0, 600.0), {"traffic_calming": "hump", "direction": "forward"}),
              (104, *_lonlat(0.0, -40.0), {}), (105, *_lonlat(300.0, -40.0), {}),
              (106, *_lonlat(0.0, 120.0), {}), (107, *_lonlat(0.0, 180.0), {})]
    street = {"highway": "residential"}
    if roads:
        ways += [(10, [1, 100, 2, 3], street), (11, [4, 102, 5, 6], street),
                 (12, [7, 8, 103, 9], street), (13, [2, 5, 8], street), (14, [3, 6, 9], street),
                 (15, [1, 106], street), (30, [106, 107], {**street, "traffic_calming": "table"}),
                 (16, [107, 4, 7], street)]
    nodes += [(108, *_lonlat(150.0, 60.0), {"traffic_calming": "bump"}),
              (109, *_lonlat(100.0, 60.0), {}), (110, *_lonlat(200.0, 60.0), {})]
    ways += [(20, [104, 101, 105], {"highway": "footway"}),
             (21, [109, 108, 110], {"highway": "service", "service": "parking_aisle"})]

    def tags(t):
        return "".join(f'<tag k="{k}" v="{v}"/>' for k, v in t.items())

    text = ['<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="test">']
    text += [f'<node id="{n}" lat="{lat:.7f}" lon="{lon:.7f}" version="1">{tags(t)}</node>'
             for n, lon, lat, t in nodes]
    text.append(extra_nodes)
    text += [f'<way id="{w}" version="1">' + "".join(f'<nd ref="{r}"/>' for r in refs)
             + tags(t) + "</way>" for w, refs, t in ways]
    text.append(extra_ways)
    text.append("</osm>\n")
    data = "\n".join(text).encode()
    if path.name.endswith(".gz"):
        with gzip.open(path, "wb") as fh:
            fh.write(data)
    else:
        path.write_bytes(data)
    return path


def test_crossing_speed_table_is_sourced_and_in_range():
    speeds = osm.load_crossing_speeds()
    assert {"bump", "hump", "table", "cushion"} <= set(speeds)
    assert speeds["bump"] < speeds["hump"] <= speeds["table"]
    assert "island" not in speeds and "choker" not in speeds


def test_crossing_speed_table_errors_name_the_field(tmp_path):
    text = (data_dir() / "traffic_calming.toml").read_text()
    bad = tmp_path / "tc.toml"
    bad.write_text(text.replace("crossing_speed_kmh = 40.0", "crossing_speed_kmh = 400.0"))
    with pytest.raises(InputError, match="types.table.crossing_speed_kmh"):
        osm.load_crossing_speeds(bad)
    bad.write_text(text.replace("\n[sources]\n", "\n[types.rumble_strip]\ncrossing_speed_kmh = 30.0"
                                                  "\n\n[sources]\n"))
    with pytest.raises(InputError, match="sources"):
        osm.load_crossing_speeds(bad)


def test_devices_of_the_extract(tmp_path):
    devices = {d.osm_id: d for d in osm.read_devices(write_extract(tmp_path / "x.osm.gz"))}
    assert set(devices) == {"node/100", "node/101", "node/102", "node/103", "node/108", "way/30"}
    assert devices["node/100"].ways == ("10",) and devices["node/101"].ways == ("20",)
    assert devices["node/103"].direction == "forward"
    lon, lat = _lonlat(0.0, 150.0)  # the table way's middle
    assert devices["way/30"].lon == pytest.approx(lon, abs=1e-7)
    assert devices["way/30"].lat == pytest.approx(lat, abs=1e-7)


@pytest.fixture(scope="module")
def small_build(tmp_path_factory):
    root = tmp_path_factory.mktemp("osm")
    extract = write_extract(root / "grid.osm")
    out = root / "scenario"
    res = osm.build_scenario(extract, out, osm.Demand(hours=0.1, vehicles_per_hour=600, seed=3))
    return extract, out, res


def test_small_extract_to_scenario(small_build):
    extract, out, res = small_build
    bumps = pd.read_csv(out / "bumps.csv", dtype=str)
    by_osm = bumps.groupby("osm_id")["edge"].agg(list)
    assert len(by_osm["node/100"]) == 2  # both directions of a two-way street
    assert len(by_osm["way/30"]) == 2
    assert len(by_osm["node/103"]) == 1  # direction=forward: along way 12 (west to east)
    assert set(by_osm.index) == {"node/100", "node/103", "way/30"}
    skipped = dict(res.skipped)
    assert "footway" in skipped["node/101"] and "island" in skipped["node/102"]
    assert "no road open to cars" in skipped["node/108"]  # a parking aisle
    speeds = osm.load_crossing_speeds()
    kinds = {"node/100": "bump", "node/103": "hump", "way/30": "table"}
    for row in bumps.itertuples():
        assert float(row.crossing_speed_kmh) == speeds[kinds[row.osm_id]]
    sc = load_scenario(out)
    # the window starts at the morning peak (Demand.begin_hour 7), 0.1 h long
    assert sc.seeds == (3,) and (sc.begin_s, sc.end_s) == (7 * 3600.0, 7 * 3600.0 + 360.0)
    b = sc.bumps.set_index("bump_id")
    assert set(b["osm_id"]) == set(kinds)
    # each bump lies where its lon/lat is: within the lane offset of a two-way street
    import sumolib
    from sumolib import geomhelper

    net = sumolib.net.readNet(str(out / "net.xml"))
    devices = {d.osm_id: d for d in osm.read_devices(extract)}
    for row in sc.bumps.itertuples():
        lane = net.getEdge(row.edge).getLanes()[0]
        shape = lane.getShape()
        xy = geomhelper.positionAtShapeOffset(
            shape, row.pos_m * geomhelper.polyLength(shape) / lane.getLength())
        dev = devices[row.osm_id]
        assert math.dist(xy, net.convertLonLat2XY(dev.lon, dev.lat)) < 2.5
    east = [r.edge for r in sc.bumps.itertuples() if r.osm_id == "node/103"][0]
    shape = net.getEdge(east).getLanes()[0].getShape()
    assert shape[-1][0] > shape[0][0]  # the hump's one direction: the way's, eastward
    assert {"car", "truck", "bus"} == set(sc.vtypes["vtype_id"])
    assert res.routes > 0 and sum(res.trips.values()) >= res.routes
    assert res.trips["car"] > res.trips["truck"] >= res.trips["bus"]
    meta = json.loads((out / "osm_build.json").read_text())
    assert {s["osm_id"] for s in meta["skipped"]} == {"node/101", "node/102", "node/108"}
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]


def test_same_seed_same_scenario(small_build, tmp_path):
    extract, out, _ = small_build
    again = osm.build_scenario(extract, tmp_path / "again",
                               osm.Demand(hours=0.1, vehicles_per_hour=600, seed=3))
    for name in ("bumps.csv", "osm.sumocfg", "scenario.toml", "vtypes.add.xml"):
        assert (again.dir / name).read_bytes() == (out / name).read_bytes(), name
    strip = lambda p: [ln for ln in p.read_text().splitlines() if "generated on" not in ln]  # noqa: E731
    assert strip(again.dir / "routes.rou.xml") == strip(out / "routes.rou.xml")


@pytest.mark.parametrize("kw, words", [
    (dict(roads=False), "no drivable roads"),
])
def test_an_extract_without_roads_is_one_line_and_writes_nothing(tmp_path, kw, words):
    extract = write_extract(tmp_path / "x.osm", **kw)
    out = tmp_path / "scenario"
    res = subprocess.run([sys.executable, "-m", "sbeh_yield.cli.main", "osm", str(extract),
                          "--out", str(out), "--hours", "0.05"], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(repo_dir())})
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and str(extract) in lines[0] and words in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.osm"]


def test_a_device_beyond_the_tolerance_names_it(tmp_path):
    extract = write_extract(tmp_path / "x.osm")
    with pytest.raises(InputError) as err:
        osm.build_scenario(extract, tmp_path / "s", osm.Demand(hours=0.05), tolerance_m=0.2)
    assert err.value.field == "node/100" and err.value.file == str(extract)
    assert "tolerance 0.2 m" in str(err.value) and "\n" not in str(err.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.osm"]


def test_bad_options_and_an_occupied_folder(tmp_path):
    extract = write_extract(tmp_path / "x.osm")
    for demand, field in ((osm.Demand(truck_share=0.7, bus_share=0.5), "--truck-share"),
                          (osm.Demand(hours=0), "--hours"), (osm.Demand(bus_share=-0.1), "--bus-share")):
        with pytest.raises(InputError) as err:
            osm.build_scenario(extract, tmp_path / "s", demand)
        assert err.value.field == field
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "keep.txt").write_text("mine")
    with pytest.raises(InputError, match="not an empty folder"):
        osm.build_scenario(extract, tmp_path / "full")
    assert (tmp_path / "full" / "keep.txt").read_text() == "mine"
    with pytest.raises(InputError, match="malformed OSM XML"):
        (tmp_path / "bad.osm").write_text("<osm><node id='1'")
        osm.build_scenario(tmp_path / "bad.osm", tmp_path / "s2")


def test_bad_hersfeld_from_extract_to_report(tmp_path):
    """The real extract: its 4 traffic_calming=bump nodes (and 1 hump) become bumps; the CLI
    builds the scenario and runs it to reports (15 simulated minutes)."""
    if not HERSFELD.exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"{HERSFELD} is missing on CI")
        pytest.skip(f"{HERSFELD} is not on this machine")
    scenario, reports = tmp_path / "hersfeld", tmp_path / "reports"
    assert main(["osm", str(HERSFELD), "--out", str(scenario), "--hours", "0.25",
                 "--vehicles-per-hour", "600", "--seed", "1"]) == 0
    bumps = pd.read_csv(scenario / "bumps.csv", dtype=str)
    assert HERSFELD_BUMPS <= set(bumps["osm_id"])
    assert set(bumps.loc[bumps["osm_id"].isin(HERSFELD_BUMPS), "crossing_speed_kmh"]) == {"10.0"}
    assert all("#" in e for e in bumps["edge"])  # OSM edge ids, '#' and all
    meta = json.loads((scenario / "osm_build.json").read_text())
    assert len(meta["skipped"]) >= 36  # islands and chokers, named
    assert main(["run", str(scenario), "--out", str(reports), "--quiet"]) == 0
    summary = pd.read_parquet(reports / "summary.parquet")
    assert set(summary["bump_id"]) == set(bumps["bump_id"])
    crossings = pd.read_parquet(reports / "crossings.parquet")
    assert len(crossings) > 0 and set(crossings["bump_id"]) <= set(bumps["bump_id"])
    assert (reports / "network_map.png").read_bytes()[:4] == b"\x89PNG"


# --- every traffic_calming kind on 20, 30 and 50 km/h roads (issue 25) ------------------------------

def write_calming_extract(path: Path, kinds: list[str], limits_kmh=(20, 30, 50)) -> Path:
    """Three parallel two-way residential streets 200 m apart, ``maxspeed`` 20, 30 and 50 km/h,
    joined at both ends, each with every kind of ``kinds`` 70 m apart along it."""
    nodes, ways, nid = [], [], 1000
    length_m = 70.0 * (len(kinds) + 1)
    ends = []
    for r, limit in enumerate(limits_kmh):
        y = 200.0 * r
        refs = []
        start = nid
        nodes.append((nid, *_lonlat(0.0, y), {}))
        refs.append(nid)
        nid += 1
        for k, kind in enumerate(kinds):
            nodes.append((nid, *_lonlat(70.0 * (k + 1), y), {"traffic_calming": kind}))
            refs.append(nid)
            nid += 1
        nodes.append((nid, *_lonlat(length_m, y), {}))
        refs.append(nid)
        ends.append((start, nid))
        nid += 1
        ways.append((2000 + r, refs, {"highway": "residential", "maxspeed": str(limit)}))
    for side in (0, 1):  # cross streets at both ends (50 km/h, no devices)
        ways.append((2100 + side, [e[side] for e in ends], {"highway": "residential", "maxspeed": "50"}))

    def tags(t):
        return "".join(f'<tag k="{k}" v="{v}"/>' for k, v in t.items())

    text = ['<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="test">']
    text += [f'<node id="{n}" lat="{lat:.7f}" lon="{lon:.7f}" version="1">{tags(t)}</node>'
             for n, lon, lat, t in nodes]
    text += [f'<way id="{w}" version="1">' + "".join(f'<nd ref="{r}"/>' for r in refs) + tags(t) + "</way>"
             for w, refs, t in ways]
    path.write_text("\n".join(text) + "\n</osm>\n", encoding="utf-8")
    return path


def test_every_calming_kind_on_slow_roads_builds_capped(tmp_path):
    """A device's default crossing speed never exceeds its road's limit (a 40 km/h table on a
    20 or 30 km/h street was refused by the product's own loader): every kind on 20, 30 and
    50 km/h streets builds, each bump at min(default, limit)."""
    speeds = osm.load_crossing_speeds()
    extract = write_calming_extract(tmp_path / "calming.osm", sorted(speeds))
    res = osm.build_scenario(extract, tmp_path / "s", osm.Demand(hours=0.05, vehicles_per_hour=300, seed=2))
    sc = load_scenario(res.dir)
    devices = {d.osm_id: d for d in osm.read_devices(extract)}
    import sumolib

    net = sumolib.net.readNet(str(res.dir / "net.xml"))
    seen = set()
    for row in sc.bumps.itertuples():
        kind = devices[row.osm_id].kind
        limit_kmh = max(lane.getSpeed() for lane in net.getEdge(row.edge).getLanes()) * 3.6
        want = min(speeds[kind], limit_kmh)
        assert row.crossing_speed_kmh == pytest.approx(want, abs=0.1), (row.bump_id, limit_kmh)
        assert row.crossing_speed_kmh / 3.6 <= limit_kmh / 3.6 + 0.01
        seen.add((kind, round(limit_kmh)))
    assert seen == {(k, v) for k in speeds for v in (20, 30, 50)}
    assert any(r.crossing_speed_kmh < speeds["table"] for r in sc.bumps.itertuples()
               if devices[r.osm_id].kind == "table")


def test_a_build_error_names_the_final_folder_not_the_temporary_one(tmp_path):
    extract = write_calming_extract(tmp_path / "calming.osm", ["bump", "hump", "table", "bump", "hump", "table"],
                                    limits_kmh=(30, 50))
    out = tmp_path / "s"
    with pytest.raises(InputError) as err:
        osm.build_scenario(extract, out, osm.Demand(hours=0.05, vehicles_per_hour=300),
                           design="no-such-design")
    text = str(err.value)
    assert ".part" not in text and str(out / "bumps.csv") in text and "\n" not in text, text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["calming.osm"]
