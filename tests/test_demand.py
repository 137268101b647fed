"""Traffic a city recognises: station counts mapped to edges, routes sampled with SUMO's
routeSampler to match them, road-class defaults without counts, and the fit (GEH) reported."""

from __future__ import annotations

import json
import math
import os
import warnings
from pathlib import Path


import pandas as pd
import pytest

from sbeh_yield.budgets.demand_fit import demand_fit, fit_line, fit_summary
from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.inputs import osm, road_demand as rd, stations as st
from test_osm import HERSFELD, _lonlat, write_extract

#: A street closed to cars but open to buses east of node 3 (way 40), and a one-way street (way 41).
BUS_ONLY = {"highway": "residential", "access": "no", "bus": "yes"}


def _extract(path: Path) -> Path:
    nodes = "".join(f'<node id="{n}" lat="{lat:.7f}" lon="{lon:.7f}" version="1"/>'
                    for n, (lon, lat) in ((201, _lonlat(600, 0)), (202, _lonlat(900, 0)), (203, _lonlat(900, 300))))
    ways = ('<way id="40" version="1"><nd ref="3"/><nd ref="201"/><nd ref="202"/>'
            + "".join(f'<tag k="{k}" v="{v}"/>' for k, v in BUS_ONLY.items()) + "</way>"
            '<way id="41" version="1"><nd ref="6"/><nd ref="203"/><tag k="highway" v="residential"/>'
            '<tag k="oneway" v="yes"/></way>')
    return write_extract(path, extra_nodes=nodes, extra_ways=ways)


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    import sumolib

    folder = tmp_path_factory.mktemp("net")
    extract = _extract(folder / "grid.osm")
    osm.build_network(extract, folder)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return sumolib.net.readNet(str(folder / "net.xml")), extract


def _counts(path: Path, rows: list[str], header: str = "station,direction,hour,class,count") -> Path:
    path.write_text(header + "\n" + "\n".join(rows) + "\n")
    return path


NO_BUMPS = pd.DataFrame({"bump_id": ["b1"], "edge": ["10#1"], "osm_id": ["node/100"]})


# --- the file -------------------------------------------------------------------------------------

@pytest.mark.parametrize("rows, words", [
    (["way/10,both,7,passenger_car,5", "way/10,both,7,passenger_car,6"], "line 2, hour.*again on line 3"),
    (["way/10,both,7,passenger_car,-1"], "line 2, count.*integer >= 0"),
    (["way/10,both,7,passenger_car,2.5"], "line 2, count.*integer >= 0"),
    (["way/10,both,7,tractor,2"], "line 2, class.*unknown class"),
    (["way/10,up,7,passenger_car,2"], "line 2, direction"),
    (["way/10,both,2024-05-14T07:00,passenger_car,2", "way/10,both,2024-05-15T07:00,passenger_car,2"],
     "line 3, hour.*two dates"),
])
def test_bad_count_files_name_line_and_field(tmp_path, rows, words):
    with pytest.raises(InputError, match=words):
        st.read_station_counts(_counts(tmp_path / "c.csv", rows))


def test_timestamps_give_hours_on_one_date(tmp_path):
    c = st.read_station_counts(_counts(tmp_path / "c.csv", ["way/10,both,2024-05-14T07:00,passenger_car,2",
                                                            "way/10,both,2024-05-14T08:00,passenger_car,3"]))
    assert c.hours == [7, 8] and c.date == "2024-05-14"


def test_whole_day_counts_give_the_profile_and_the_window_is_the_hours_counted(tmp_path):
    from sbeh_yield.inputs.osm_demand import counts_window, profile_from_counts

    day = st.read_station_counts(_counts(tmp_path / "d.csv", [f"way/10,both,{h},passenger_car,{10 + h}"
                                                             for h in range(24)]))
    shares = profile_from_counts(day)
    assert len(shares) == 24 and math.isclose(sum(shares), 100.0, abs_tol=1e-4) and shares[23] > shares[0]
    assert counts_window(day, None, "d.csv") == (0, 24) and counts_window(day, (7, 9), "d.csv") == (7, 9)
    peak = st.read_station_counts(_counts(tmp_path / "p.csv", ["way/10,both,7,passenger_car,5",
                                                               "way/10,both,8,passenger_car,5"]))
    assert profile_from_counts(peak) is None and counts_window(peak, None, "p.csv") == (7, 9)
    with pytest.raises(InputError, match="--window: no count in the hours 10-12"):
        counts_window(peak, (10, 12), "p.csv")


# --- stations to edges ------------------------------------------------------------------------------

def test_stations_map_to_edges_and_directions(tmp_path, net):
    net, _ = net
    rows = ["way/10,forward,7,passenger_car,5", "way/10,backward,7,passenger_car,5", "way/13,both,7,passenger_car,5",
            f'"geo:{_lonlat(150, 300)[1]:.7f},{_lonlat(150, 300)[0]:.7f}",both,7,passenger_car,5',
            "edge:-12#0,both,7,passenger_car,5", "b1,both,7,passenger_car,5"]
    s = st.resolve_stations(st.read_station_counts(_counts(tmp_path / "c.csv", rows)), net, NO_BUMPS)
    edges = s.groupby(["station", "direction"])["edge"].apply(list).to_dict()
    assert all(not e.startswith("-") for e in edges[("way/10", "forward")])
    assert all(e.startswith("-") for e in edges[("way/10", "backward")])
    assert len(edges[("way/13", "both")]) == 2  # a two-way road: both directions
    assert {e.lstrip("-").split("#")[0] for e in next(v for k, v in edges.items() if k[0].startswith("geo:"))} == {"11"}
    assert edges[("b1", "both")] == ["10#1"] and s.loc[s["station"] == "b1", "bump_id"].tolist() == ["b1"]


@pytest.mark.parametrize("station, direction, words", [
    ("way/999", "both", "way/999 is not a road"),
    ("way/20", "both", "way/20 is not a road of the network .* a footway"),  # the footway south of the grid
    ("way/41", "backward", "one-way road: counted backward"),
    ("edge:nope", "both", "unknown edge 'nope'"),
    (f'"geo:{_lonlat(150, -200)[1]:.7f},{_lonlat(150, -200)[0]:.7f}"', "both", "no road open to cars within 30 m"),
    ("node/5", "both", "not in the extract"),
    ("somewhere", "both", "unknown station"),
])
def test_stations_that_match_nothing_name_the_line(tmp_path, net, station, direction, words):
    net, _ = net
    c = st.read_station_counts(_counts(tmp_path / "c.csv", [f"{station},{direction},7,passenger_car,5"]))
    with pytest.raises(InputError, match=f"c.csv: line 2, (station|direction): .*{words}"):
        st.resolve_stations(c, net, NO_BUMPS, node_lonlat={})


def test_a_bad_station_on_the_command_line_exits_2_and_writes_nothing(tmp_path, capsys):
    extract = _extract(tmp_path / "grid.osm")
    counts = _counts(tmp_path / "c.csv", ["way/10,both,7,passenger_car,5", "way/10,both,7,passenger_car,5"])
    assert main(["osm", str(extract), "--counts", str(counts), "--out", str(tmp_path / "s")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "c.csv: line 2, hour" in err[0]
    assert not (tmp_path / "s").exists() and not list(tmp_path.glob(".s.*"))


# --- targets -----------------------------------------------------------------------------------------

def test_counts_over_both_directions_split_evenly():
    counts = pd.DataFrame({"station": ["s", "t"], "direction": ["both", "forward"], "hour": [7, 7],
                           "class_key": ["passenger_car"] * 2, "count": [7, 4], "line": [2, 3]})
    stations = pd.DataFrame({"station": ["s", "s", "t"], "direction": ["both", "both", "forward"],
                             "edge": ["a", "-a", "b"]})
    t = rd.count_targets(counts, stations).set_index("edge")["count"].to_dict()
    assert t == {"-a": 4, "a": 3, "b": 4}


def test_road_class_targets_follow_the_table(net):
    from sbeh_yield.inputs.hourly_profile import load_hourly_profiles

    net, _ = net
    table = rd.load_road_classes()
    profile = next(iter(load_hourly_profiles().values()))
    t = rd.road_class_targets(net, table, profile, [7], lambda e: any(la.allows("passenger") for la in e.getLanes()))
    res = table.classes["residential"]
    per_dir = res.aadt_mid / 2.0 * profile.shares[7]
    cars = t[(t["edge"] == "13#0") & (t["class_key"] == rd.CAR)]["count"].item()
    assert cars == round(per_dir * (1 - res.heavy_share))
    assert "40" not in set(t["edge"])  # closed to cars
    assert 30 < res.uncertainty_pct < 60  # 80-700 veh/d as a uniform range


def test_divided_roads_halve_the_aadt_per_carriageway_and_links_carry_no_target(tmp_path):
    """A primary road north of the grid mapped as two one-way ways 15 m apart, a one-way
    primary_link from it into the grid: the carriageways get half the AADT each, the link none."""
    import sumolib
    from sbeh_yield.inputs.hourly_profile import load_hourly_profiles

    pts = {301: (0, 900), 302: (600, 900), 303: (0, 915), 304: (600, 915)}
    nodes = "".join(f'<node id="{n}" lat="{_lonlat(*xy)[1]:.7f}" lon="{_lonlat(*xy)[0]:.7f}" version="1"/>'
                    for n, xy in pts.items())
    def way(i, refs, **tags):
        return (f'<way id="{i}" version="1">' + "".join(f'<nd ref="{r}"/>' for r in refs)
                + "".join(f'<tag k="{k}" v="{v}"/>' for k, v in tags.items()) + "</way>")

    ways = (way(50, [301, 302], highway="primary", oneway="yes") + way(51, [304, 303], highway="primary", oneway="yes")
            + way(52, [302, 9], highway="primary_link", oneway="yes") + way(53, [7, 301], highway="residential")
            + way(54, [303, 301], highway="residential") + way(55, [302, 304], highway="residential"))
    extract = write_extract(tmp_path / "dual.osm", extra_nodes=nodes, extra_ways=ways)
    osm.build_network(extract, tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        net = sumolib.net.readNet(str(tmp_path / "net.xml"))
    table = rd.load_road_classes()
    profile = next(iter(load_hourly_profiles().values()))
    t = rd.road_class_targets(net, table, profile, [7], lambda e: True)
    hw = {e.getID(): rd.highway_of(e) for e in net.getEdges()}
    primary = t[t["edge"].map(hw) == "primary"].groupby("edge")["count"].sum()
    half = table.classes["primary"].aadt_mid / 2.0 * profile.shares[7]
    assert len(primary) >= 2 and all(abs(n - half) <= 2 for n in primary), primary  # half, not the whole
    assert "primary_link" in set(hw.values()) and not (t["edge"].map(hw) == "primary_link").any()
    assert {"primary_link", "secondary_link", "tertiary_link"} <= set(table.skip)


def test_road_class_table_is_sourced():
    table = rd.load_road_classes()
    assert {"aadt", "heavy_share", "bus_share", "functional_class", "skip"} <= set(table.sources)
    assert all(0 <= c.bus_share <= c.heavy_share <= 1 and c.aadt_low <= c.aadt_high for c in table.classes.values())


# --- the fit -----------------------------------------------------------------------------------------

def test_geh_and_the_fit_table():
    assert st.geh([100], [100])[0] == 0 and math.isclose(st.geh([90], [110])[0], math.sqrt(2 * 400 / 200))
    spec = st.DemandSpec("counts", st.StationCounts(Path("c.csv"), pd.DataFrame(
        {"station": ["b1", "e"], "direction": ["both", "both"], "hour": [7, 7], "class_key": ["passenger_car"] * 2,
         "count": [3, 50], "line": [2, 3]})), pd.DataFrame({"station": ["b1", "e"], "direction": ["both", "both"],
                                                             "edge": ["x", "y"], "bump_id": ["b1", ""]}))
    crossings = pd.DataFrame({"seed": 1, "day_type": "day", "bump_id": "b1", "vehicle_id": ["v1", "v2", "v2", "v3"],
                              "class_key": "passenger_car", "time_s": [25300.0, 25400.0, 25400.0, 29000.0]})
    stats = {(1, "day"): {"station_counts": [{"edge": "y", "begin_s": 25200.0, "class_key": "passenger_car",
                                              "entered": 20}]}}
    fit = demand_fit(spec, crossings, stats, 25200.0, 28800.0).set_index("station")
    assert fit.loc["b1", "simulated_vehicles"] == 2  # v2 once; v3 is in hour 8
    assert fit.loc["e", "simulated_vehicles"] == 20 and fit.loc["e", "geh"] > 5
    s = fit_summary(fit.reset_index())
    assert s["share_ok"] == 0.5 and not s["meets"] and s["worst"][0][0] == "e"
    assert "misses the DMRB criterion" in fit_line(fit.reset_index())
    assert demand_fit(None, crossings, stats, 0, 1).empty


# --- builds ------------------------------------------------------------------------------------------

def test_a_station_the_routes_cannot_reach_gets_a_note(tmp_path):
    """Cars counted on a street open to buses only: no candidate route of the class passes it."""
    extract = _extract(tmp_path / "grid.osm")
    counts = _counts(tmp_path / "c.csv", ["way/13,both,7,passenger_car,20", "way/40,forward,7,passenger_car,10"])
    res = osm.build_scenario(extract, tmp_path / "s", osm.Demand(seed=2), counts=counts)
    assert res.demand_mode == "counts" and len(res.demand_notes) == 1
    assert "way/40" in res.demand_notes[0] and "no candidate route" in res.demand_notes[0]
    toml = (tmp_path / "s" / "scenario.toml").read_text()
    assert '[demand]\nmode = "counts"' in toml and "way/40" in toml
    from sbeh_yield.inputs.scenario import load_scenario

    sc = load_scenario(tmp_path / "s")
    assert sc.demand.mode == "counts" and sc.begin_s == 7 * 3600.0 and sc.end_s == 8 * 3600.0
    assert any("way/40" in n for n in sc.demand.notes)
    # an existing scenario's [demand] without a stations file: resolved against its network
    (tmp_path / "s" / "scenario.toml").write_text(toml.replace('stations = "stations.csv"\n', ""))
    again = load_scenario(tmp_path / "s")
    def rows(spec):
        return sorted(map(tuple, spec.stations[["station", "direction", "edge", "bump_id"]].astype(str).to_numpy()))

    assert rows(again.demand) == rows(sc.demand)
    # the build names its sampled routes; a build from before the key: its routes.rou.xml are they
    assert 'routes = "routes.rou.xml"' in toml and sc.demand.routes.name == "routes.rou.xml"
    (tmp_path / "s" / "scenario.toml").write_text(toml.replace('routes = "routes.rou.xml"\n', ""))
    old = load_scenario(tmp_path / "s")
    assert old.demand.routes == sc.demand.routes and not old.demand.needs_routes


def test_count_timestamps_give_the_built_scenarios_clock(tmp_path, capsys):
    extract = _extract(tmp_path / "grid.osm")
    counts = _counts(tmp_path / "c.csv", ["way/13,both,2024-05-14T07:00+02:00,passenger_car,20"])
    assert main(["osm", str(extract), "--counts", str(counts), "--out", str(tmp_path / "s"),
                 "--timezone", "Europe/Berlin"]) == 0
    toml = (tmp_path / "s" / "scenario.toml").read_text()
    assert 'start = "2024-05-14T00:00"\ntimezone = "Europe/Berlin"' in toml and "# From the timestamps of c.csv" in toml
    from sbeh_yield.inputs.scenario import load_scenario

    clock = load_scenario(tmp_path / "s").clock
    assert clock.start.isoformat() == "2024-05-14T00:00:00+02:00" and "timestamps of counts.csv" in clock.origin
    assert json.loads((tmp_path / "s" / "osm_build.json").read_text())["clock"]["timezone"] == "Europe/Berlin"
    # a zone whose offset that day is not the counts': one line, nothing written
    capsys.readouterr()
    assert main(["osm", str(extract), "--counts", str(counts), "--out", str(tmp_path / "t"),
                 "--timezone", "America/New_York"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--timezone" in err[0] and "+02:00" in err[0] and not (tmp_path / "t").exists()


def test_without_counts_the_demand_follows_road_classes(tmp_path):
    res = osm.build_scenario(_extract(tmp_path / "grid.osm"), tmp_path / "s", osm.Demand(hours=0.5))
    assert res.demand_mode == "road_class" and sum(res.trips.values()) > 0
    toml = (tmp_path / "s" / "scenario.toml").read_text()
    assert 'mode = "road_class"' in toml and "demand_pct" in toml
    from sbeh_yield.inputs.scenario import load_scenario

    sc = load_scenario(tmp_path / "s")
    assert sc.uncertainty.demand_pct > 30  # the residential range's spread, not the 10 % of a counted site
    assert sc.begin_s == 7 * 3600.0


def test_bad_hersfeld_reproduces_its_bump_street_counts(tmp_path):
    """The real extract with counts at its bump streets (one hour): GEH < 5 for >= 85 % of
    station-hours, in demand_fit.parquet, the run's last lines and report.html."""
    if not HERSFELD.exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"{HERSFELD} is missing on CI")
        pytest.skip(f"{HERSFELD} is not on this machine")
    counts = _counts(tmp_path / "c.csv", [
        "bump-1719188132@233824703#0,,2024-05-14T08:00,passenger_car,45",
        "bump-1719188132@-233824703#0,,2024-05-14T08:00,passenger_car,40",
        "node/1767317105,,2024-05-14T08:00,passenger_car,150", "node/1767317105,,2024-05-14T08:00,rigid_truck,8",
        "hump-308904889@178503651#3,,2024-05-14T08:00,passenger_car,240",
        "hump-308904889@178503651#3,,2024-05-14T08:00,bus,4"])
    scenario, reports = tmp_path / "s", tmp_path / "r"
    assert main(["osm", str(HERSFELD), "--counts", str(counts), "--out", str(scenario), "--seed", "1"]) == 0
    assert main(["run", str(scenario), "--out", str(reports), "--quiet"]) == 0
    fit = pd.read_parquet(reports / "demand_fit.parquet")
    assert len(fit) == 6 and set(fit["hour"]) == {8}
    assert (fit["geh"] < 5).mean() >= 0.85, fit.to_string()
    page = (reports / "report.html").read_text()
    assert "routeSampler.py to match the hourly counts" in page and "DMRB" in page
    meta = json.loads((scenario / "osm_build.json").read_text())
    assert meta["demand_mode"] == "counts" and meta["demand_notes"] == []

