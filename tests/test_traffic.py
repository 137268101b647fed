"""The traffic layer: SUMO runs with bumps, crossing capture, per-axle times, the CLI."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

sys.path.insert(0, str(Path(__file__).parent))
from traffic_fixtures import make_road  # noqa: E402

from sbeh_yield.cli import main as cli
from sbeh_yield.traffic import netprep
from sbeh_yield.traffic import layer as traffic  # noqa: E402
from sbeh_yield.errors import InputError  # noqa: E402
from sbeh_yield.paths import repo_dir  # noqa: E402
from sbeh_yield.inputs.scenario import load_scenario  # noqa: E402

CAMPUS = repo_dir() / "scenarios" / "campus"


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("cache")


@pytest.fixture(scope="module")
def road(tmp_path_factory, cache):
    """The two-lane road run once with E1 loops beside the instant loops."""
    folder = make_road(tmp_path_factory.mktemp("road"))
    sc = load_scenario(folder)
    e1 = folder / "e1.xml"
    res = traffic.run_traffic(sc, 1, e1_file=e1, cache_dir=cache)
    return sc, res, traffic.count_e1(e1)


@pytest.fixture(scope="module")
def campus(cache, tmp_path_factory):
    """Fifteen minutes of the campus morning peak, with E1 loops."""
    sc = load_scenario(CAMPUS)
    e1 = tmp_path_factory.mktemp("campus") / "e1.xml"
    res = traffic.run_traffic(sc, 1, begin_s=7 * 3600, end_s=7 * 3600 + 900, e1_file=e1,
                              cache_dir=cache)
    return sc, res, traffic.count_e1(e1)


def _ours(res) -> dict[str, int]:
    g = res.crossings.groupby(["bump_id", "lane_index"]).size()
    return {f"e1_sbeh_{b}_{lane}": int(n) for (b, lane), n in g.items()}


def test_counts_match_e1_on_two_lane_road(road):
    sc, res, e1 = road
    ours = _ours(res)
    assert set(e1) == {"e1_sbeh_k1_0", "e1_sbeh_k1_1", "e1_sbeh_k2_0"}
    assert all(n > 20 for n in e1.values())
    assert ours == e1


def test_counts_match_e1_on_campus(campus):
    _, res, e1 = campus
    assert len(e1) == 5 and sum(e1.values()) > 30
    ours = _ours(res)
    assert {k: ours.get(k, 0) for k in e1} == e1 and set(ours) <= set(e1)


def test_speeds_follow_crossing_speed_with_spread(road):
    sc, res, _ = road
    free = 13.89  # the road's limit; vehicles' speed factor averages 1
    means = {}
    for b in sc.bumps.itertuples():
        v = res.crossings.loc[res.crossings["bump_id"] == b.bump_id, "speed_mps"]
        set_v = b.crossing_speed_mps
        means[b.bump_id] = v.mean()
        # SUMO's Krauss drivers dawdle (sigma), so the mean sits somewhat below the limit
        assert 0.7 * set_v < v.mean() < 1.1 * set_v, (b.bump_id, v.mean(), set_v)
        assert v.std() > 0.08 * set_v  # spread: speedDev and dawdling
        assert v.quantile(0.95) < 1.6 * set_v
        assert v.mean() < 0.35 * free
    assert means["k2"] > means["k1"] + 0.5  # 15 km/h bump crossed faster than the 10 km/h one


def test_record_reconstruction_closes_at_vehicle_length(road, cache):
    """The per-step records integrate to the vehicle length at the rear-bumper leave time."""
    sc, _, _ = road
    prepared = netprep.prepare(sc, cache)
    work = sc.dir / "closure"
    work.mkdir(exist_ok=True)
    out = work / "instant.xml"
    det = traffic.write_detectors(prepared.detectors, work / "det.add.xml", out)
    import libsumo

    libsumo.start(traffic.sumo_args(sc, prepared, 3, 0, 900, (det,)))
    try:
        libsumo.simulationStep(900)
    finally:
        libsumo.close()
    reader = traffic.InstantReader(out, prepared.detectors)
    reader.poll(final=True)
    rec = reader.result()
    travel = traffic.front_travel(rec)
    assert len(travel) > 100
    np.testing.assert_allclose(travel, rec["length_m"], atol=2e-5)


def test_axle_arrivals_piecewise_linear():
    # one crossing: enter at t=10.6 at 2 m/s (step ends at 11), 1 m/s in (11, 12], 4 m/s after
    start = np.array([0, 4])
    t = np.array([10.6, 11.0, 12.0, 13.0])
    v = np.array([2.0, 2.0, 1.0, 4.0])
    # position: 0 at 10.6, 0.8 at 11, 1.8 at 12, 5.8 at 13
    off = np.array([0.5, 0.8, 1.0, 3.8, 7.0])
    ta, va = traffic.axle_arrivals(start, t, v, np.zeros(5, dtype=np.int64), off, 0.1)
    np.testing.assert_allclose(ta, [10.85, 11.0, 11.2, 12.5, 13.3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(va, [2.0, 2.0, 1.0, 4.0, 4.0])


def test_axle_arrivals_waits_while_stopped():
    start = np.array([0, 4])
    t = np.array([0.5, 1.0, 2.0, 3.0])
    v = np.array([1.0, 1.0, 0.0, 1.0])  # stands still in (1, 2]
    ta, va = traffic.axle_arrivals(start, t, v, np.zeros(2, dtype=np.int64),
                                   np.array([0.5, 0.7]), 0.1)
    np.testing.assert_allclose(ta, [1.0, 2.2], atol=1e-12)
    np.testing.assert_allclose(va, [1.0, 1.0])


def test_tables_shape_and_axle_order(road):
    sc, res, _ = road
    cr, ax = res.crossings, res.axles
    need_c = {"bump_id", "lane_index", "vehicle_id", "vtype_id", "vclass", "class_key",
              "time_s", "speed_mps", "length_m", "mass_kg", "axle_count"}
    need_a = {"bump_id", "lane_index", "vehicle_id", "axle_index", "time_s", "speed_mps",
              "axle_load_kg", "axle_model"}
    assert need_c <= set(cr.columns) and need_a <= set(ax.columns)
    assert len(ax) == cr["axle_count"].sum()
    key = ["bump_id", "lane_index", "time_s"]
    assert ax[key].equals(ax.sort_values(key, kind="stable")[key])
    # the crossing time is the front axle's arrival, after the front bumper's
    front = ax[ax["axle_index"] == 0].set_index("crossing_index").sort_index()
    np.testing.assert_array_equal(front["time_s"].to_numpy(), cr["time_s"].to_numpy())
    assert (cr["time_s"] > cr["front_bumper_time_s"]).all()
    assert (cr["time_s"] % 1.0 != 0).mean() > 0.9  # sub-step times, not rounded to the step
    # axles of one crossing arrive in index order and their loads sum to the mass
    g = ax.sort_values(["crossing_index", "axle_index"]).groupby("crossing_index")
    assert (g["time_s"].diff().dropna() > 0).all()
    np.testing.assert_allclose(g["axle_load_kg"].sum().to_numpy(), cr["mass_kg"].to_numpy(),
                               rtol=1e-9)
    # a vType's explicit mass overrides the class; trailers get more than two axles
    semi = cr[cr["vtype_id"] == "semi"]
    assert len(semi) and (semi["mass_kg"] == 30000.0).all() and (semi["axle_count"] >= 3).all()
    assert set(cr["class_key"]) >= {"passenger_car", "rigid_truck", "articulated_truck"}
    # a vehicle keeps its mass from bump to bump
    assert (cr.groupby("vehicle_id")["mass_kg"].nunique() == 1).all()


def test_axle_times_differ_from_constant_speed(road):
    """Vehicles accelerate off the bump, so rear axles arrive earlier than at entry speed."""
    _, res, _ = road
    ax = res.axles
    cr = res.crossings.set_index("crossing_index")
    rear = ax[ax["axle_index"] > 0]
    c = cr.loc[rear["crossing_index"]]
    const = c["front_bumper_time_s"].to_numpy() + rear["offset_m"].to_numpy() / c[
        "front_bumper_speed_mps"].to_numpy()
    diff = const - rear["time_s"].to_numpy()
    assert np.median(np.abs(diff)) > 0.01


def test_same_seed_same_result_other_seed_differs(road, cache):
    sc, res, _ = road
    again = traffic.run_traffic(sc, 1, cache_dir=cache)
    pd.testing.assert_frame_equal(res.crossings, again.crossings)
    pd.testing.assert_frame_equal(res.axles, again.axles)
    other = traffic.run_traffic(sc, 2, cache_dir=cache)
    assert not other.crossings["time_s"].equals(res.crossings["time_s"])


def test_campus_mix_and_stats(campus):
    _, res, _ = campus
    assert res.vehicles_inserted > 50 and res.teleports == 0
    assert res.crossings["class_key"].nunique() >= 3
    assert (res.crossings["speed_mps"] < 5.0).mean() > 0.95


def test_cli_writes_parquet_with_units(tmp_path, cache, monkeypatch, capsys):
    monkeypatch.setenv("SBEH_YIELD_CACHE", str(cache))
    folder = make_road(tmp_path / "road", vph=600, end_s=200, sim_end_s=300)
    out = tmp_path / "out"
    assert cli.main(["traffic", str(folder), "--out", str(out), "--seed", "4", "--quiet",
                     "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    cr = pd.read_parquet(out / "crossings.parquet")
    ax = pd.read_parquet(out / "axles.parquet")
    assert summary["crossings"] == len(cr) > 0 and summary["axles"] == len(ax)
    units = {f.name: f.metadata.get(b"unit") for f in pq.read_schema(out / "axles.parquet")
             if f.metadata}
    assert units["time_s"] == b"s" and units["axle_load_kg"] == b"kg"
    prov = json.loads(pq.read_schema(out / "crossings.parquet").metadata[b"sbeh_yield"])
    assert prov["seed"] == 4


def test_cli_bad_input_one_line_nothing_written(tmp_path, capsys):
    folder = make_road(tmp_path / "road", bumps="bump_id,edge,pos_m,lanes,design,"
                       "crossing_speed_kmh\nx1,nowhere,10,all,paper-prototype,10\n")
    out = tmp_path / "out"
    assert cli.main(["traffic", str(folder), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bumps.csv" in err and "nowhere" in err
    assert not out.exists()


def _arrival_reference(t, v, d, min_speed):
    """Walk the segments of one crossing (slow, obvious)."""
    x = 0.0
    for k in range(1, len(t)):
        dx = v[k] * (t[k] - t[k - 1])
        if x + dx >= d and dx > 0:
            return t[k - 1] + (d - x) / v[k], v[k]
        x += dx
    return t[-1] + (d - x) / max(v[-1], min_speed), v[-1]


def test_axle_arrivals_match_reference_on_random_crossings():
    rng = np.random.default_rng(5)
    counts = rng.integers(1, 9, size=300)
    start = np.concatenate([[0], np.cumsum(counts)])
    t = np.concatenate([np.sort(rng.uniform(0, 4, n)) + 10 * i for i, n in enumerate(counts)])
    v = rng.choice([0.0, 0.5, 2.0, 3.3], size=len(t))
    crossing = np.repeat(np.arange(300), 3)
    offset = rng.uniform(0.01, 9.0, size=900)
    ta, va = traffic.axle_arrivals(start, t, v, crossing, offset, 0.1)
    for i in range(900):
        c = crossing[i]
        rt, rv = _arrival_reference(t[start[c]:start[c + 1]], v[start[c]:start[c + 1]],
                                    offset[i], 0.1)
        assert ta[i] == pytest.approx(rt, abs=1e-9) and va[i] == rv


def _det_table():
    return pd.DataFrame({"det_id": ["d_0", "d_1"], "bump_id": ["B", "B"], "lane_index": [0, 1],
                         "lane_id": ["e_0", "e_1"], "pos_m": [1.0, 1.0]})


def _line(det, t, state, veh, v, length=4.0, vtype="car"):
    return (f'    <instantOut id="{det}" time="{t:.6f}" state="{state}" vehID="{veh}" '
            f'speed="{v:.6f}" length="{length:.6f}" type="{vtype}"/>\n')


def test_reader_lane_change_insertion_and_repeat_crossings(tmp_path):
    lines = [
        # a lane change over the bump (leave lane 0 and enter lane 1 at one instant): one crossing
        _line("d_0", 10.5, "enter", "a", 2.0), _line("d_0", 11.0, "stay", "a", 2.0),
        _line("d_0", 12.0, "leave", "a", 2.0), _line("d_1", 12.0, "enter", "a", 2.0),
        _line("d_1", 12.5, "leave", "a", 2.0),
        # inserted on the detector (no entry): not a crossing
        _line("d_0", 20.0, "stay", "b", 1.0), _line("d_0", 20.4, "leave", "b", 1.0),
        # the same vehicle crossing the bump twice (a loop route): two crossings
        _line("d_0", 30.2, "enter", "c", 4.0), _line("d_0", 31.0, "leave", "c", 4.0),
        _line("d_0", 90.2, "enter", "c", 4.0), _line("d_0", 91.0, "leave", "c", 4.0),
    ]
    path = tmp_path / "i.xml"
    path.write_text("<instantE1>\n" + "".join(lines) + "</instantE1>\n")
    r = traffic.InstantReader(path, _det_table())
    r.poll(final=True)
    rec = r.result()
    assert list(rec["vehicle_id"]) == ["a", "c", "c"]
    assert list(rec["lane_index"]) == [0, 0, 0]
    np.testing.assert_allclose(traffic.front_travel(rec), [4.0, 3.2, 3.2])


def test_reader_result_independent_of_flush_points(road, tmp_path, cache):
    """Feeding SUMO's output in arbitrary pieces gives the same crossings as one read."""
    sc, _, _ = road
    prepared = netprep.prepare(sc, cache)
    src = sc.dir / "closure" / "instant.xml"  # written by the closure test's run
    if not src.exists():
        pytest.skip("needs test_record_reconstruction_closes_at_vehicle_length")
    data = src.read_bytes()
    whole = traffic.InstantReader(src, prepared.detectors)
    whole.poll(final=True)
    piece_file = tmp_path / "pieces.xml"
    piece_file.write_bytes(b"")
    pieces = traffic.InstantReader(piece_file, prepared.detectors, spill=tmp_path / "s.pkl")
    rng = np.random.default_rng(1)
    cuts = np.sort(rng.integers(0, len(data), 40))
    prev = 0
    for c in [*cuts, len(data)]:
        with open(piece_file, "ab") as fh:
            fh.write(data[prev:c])
        prev = c
        pieces.poll()
    pieces.poll(final=True)
    assert not pieces.parts and (tmp_path / "s.pkl").stat().st_size > 0  # all spilled
    a, b = whole.result(), pieces.result()
    ka = np.lexsort((a["bp_time"][a["bp_start"][:-1]], a["vehicle_id"].astype(str)))
    kb = np.lexsort((b["bp_time"][b["bp_start"][:-1]], b["vehicle_id"].astype(str)))
    assert len(ka) == len(kb) > 100
    for key in ("bump_id", "lane_index", "vehicle_id", "length_m"):
        assert list(a[key][ka]) == list(b[key][kb])
    np.testing.assert_array_equal(traffic.front_travel(a)[ka], traffic.front_travel(b)[kb])


def test_bicycles_dropped_and_a_run_without_crossings(tmp_path, cache):
    folder = make_road(tmp_path / "road", vph=300, end_s=200, sim_end_s=400)
    add = folder / "vtypes.add.xml"
    add.write_text(add.read_text().replace(
        "</vTypeDistribution>",
        '<vType id="bike" vClass="bicycle" length="1.8" probability="0.4"/>'
        "</vTypeDistribution>"))
    res = traffic.run_traffic(load_scenario(folder), 1, cache_dir=cache)
    assert res.stats["dropped_unclassified"] > 0
    assert len(res.crossings) > 0 and "bicycle" not in set(res.crossings["vclass"])
    assert len(res.axles) == res.crossings["axle_count"].sum()
    # a period before any vehicle reaches the bumps: empty tables with the right columns
    empty = traffic.run_traffic(load_scenario(folder), 1, begin_s=0, end_s=5, cache_dir=cache)
    assert len(empty.crossings) == 0 and len(empty.axles) == 0
    assert {"time_s", "lane_index", "mass_kg"} <= set(empty.crossings.columns)
    assert {"time_s", "axle_load_kg"} <= set(empty.axles.columns)


def test_ballistic_update_read_exactly(tmp_path, cache):
    """With --step-method.ballistic the records are read as linear-in-time speed per step."""
    folder = make_road(tmp_path / "road", vph=900, end_s=300, sim_end_s=500)
    (folder / "b.sumocfg").write_text(
        '<configuration><input><net-file value="road.net.xml"/>'
        '<route-files value="road.rou.xml"/><additional-files value="vtypes.add.xml"/>'
        '</input><processing><step-method.ballistic value="true"/></processing>'
        '<time><step-length value="0.5"/></time></configuration>')
    toml = folder / "scenario.toml"
    toml.write_text(toml.read_text().replace(
        'net = "road.net.xml"\nroutes = ["road.rou.xml"]\nadditional = ["vtypes.add.xml"]',
        'config = "b.sumocfg"'))
    sc = load_scenario(folder)
    assert sc.ballistic and sc.step_length_s == 0.5
    prepared = netprep.prepare(sc, cache)
    out = folder / "instant.xml"
    det = traffic.write_detectors(prepared.detectors, folder / "det.add.xml", out)
    import libsumo

    libsumo.start(traffic.sumo_args(sc, prepared, 2, 0, 500, (det,)))
    try:
        libsumo.simulationStep(500)
    finally:
        libsumo.close()
    reader = traffic.InstantReader(out, prepared.detectors)
    reader.poll(final=True)
    rec = reader.result()
    assert len(rec["length_m"]) > 50
    np.testing.assert_allclose(traffic.front_travel(rec, 0.5), rec["length_m"], atol=2e-4)
    assert np.abs(traffic.front_travel(rec) - rec["length_m"]).max() > 0.05  # Euler reading is off
    # inverse check: the distance travelled at each computed arrival time is the axle offset
    n = len(rec["length_m"])
    rng = np.random.default_rng(0)
    crossing = np.arange(n)
    offset = rng.uniform(0.05, 0.95, n) * rec["length_m"]
    t_ax, v_ax = traffic.axle_arrivals(rec["bp_start"], rec["bp_time"], rec["bp_speed"],
                                       crossing, offset, 0.1, 0.5)
    owner, s0, s1, x = traffic._segments(rec["bp_start"], rec["bp_time"], rec["bp_speed"], 0.5)
    for c in range(n):
        a, b = rec["bp_start"][c], rec["bp_start"][c + 1]
        tt = rec["bp_time"][a:b]
        k = a + int(np.searchsorted(tt, t_ax[c], side="left"))
        k = min(max(k, a + 1), b - 1)
        h = rec["bp_time"][k] - rec["bp_time"][k - 1]
        tau = t_ax[c] - rec["bp_time"][k - 1]
        acc = (s1[k] - s0[k]) / h
        assert x[k - 1] + s0[k] * tau + 0.5 * acc * tau**2 == pytest.approx(offset[c], abs=1e-9)
        assert v_ax[c] == pytest.approx(s0[k] + acc * tau, abs=1e-9)
    res = traffic.run_traffic(sc, 2, cache_dir=cache)
    g = res.axles.sort_values(["crossing_index", "axle_index"]).groupby("crossing_index")
    assert (g["time_s"].diff().dropna() > 0).all() and len(res.crossings) > 50


def test_time_base_is_sumo_instant_one_step_before_e1(road, cache):
    """Convention: crossing times follow the instant loop (and FCD) time base; SUMO's E1
    reports the same entry one step later (SUMO issues #13659, #10533)."""
    sc, _, _ = road
    prepared = netprep.prepare(sc, cache)
    work = sc.dir / "timebase"
    work.mkdir(exist_ok=True)
    det = traffic.write_detectors(prepared.detectors, work / "det.add.xml", work / "i.xml",
                                  work / "e1.xml")
    import libsumo

    e1_entry = {}
    libsumo.start(traffic.sumo_args(sc, prepared, 1, 0, 400, (det,)))
    try:
        for step in range(400):
            libsumo.simulationStep()
            for d in prepared.detectors["det_id"]:
                for veh, _, entry, _, _ in libsumo.inductionloop.getVehicleData(f"e1_{d}"):
                    e1_entry.setdefault((d, veh), entry)
    finally:
        libsumo.close()
    reader = traffic.InstantReader(work / "i.xml", prepared.detectors)
    reader.poll(final=True)
    rec = reader.result()
    det_of = {(b, lane): d for d, b, lane in prepared.detectors[
        ["det_id", "bump_id", "lane_index"]].itertuples(index=False)}
    ours = {(det_of[(b, lane)], v): t for b, lane, v, t in zip(
        rec["bump_id"], rec["lane_index"], rec["vehicle_id"], rec["bp_time"][rec["bp_start"][:-1]])}
    common = set(ours) & set(e1_entry)
    assert len(common) > 50 and len(common) >= 0.95 * len(ours)
    diffs = np.array([e1_entry[k] - ours[k] for k in common])
    np.testing.assert_allclose(diffs, 1.0, atol=1e-5)  # one step of 1 s


@pytest.mark.parametrize("breakit, words", [
    (lambda f: (f / "vtypes.add.xml").write_text(
        (f / "vtypes.add.xml").read_text().replace('mass="30000"', 'mass="-1"')),
     ["vtypes.add.xml", "'semi'", "mass"]),
    (lambda f: (f / "road.net.xml").write_text("<net><edge"), ["road.net.xml", "malformed XML"]),
    (lambda f: (f / "road.rou.xml").write_text(
        (f / "road.rou.xml").read_text().replace('edges="ab bc"', 'edges="ab zz"')),
     ["SUMO could not start", "'zz'"]),
])
def test_cli_more_bad_input(tmp_path, capsys, cache, monkeypatch, breakit, words):
    monkeypatch.setenv("SBEH_YIELD_CACHE", str(cache))
    folder = make_road(tmp_path / "road")
    breakit(folder)
    out = tmp_path / "out"
    assert cli.main(["traffic", str(folder), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and all(w in err for w in words), err
    assert not out.exists()


def test_vehicles_departing_past_a_bump_do_not_cross_it(tmp_path, cache):
    folder = make_road(tmp_path / "road", vph=60, end_s=10, sim_end_s=200)
    rou = folder / "road.rou.xml"
    rou.write_text(rou.read_text().replace("</routes>", (
        '<vehicle id="late" type="car" depart="20" departPos="200"><route edges="ab bc"/>'
        '</vehicle><vehicle id="early" type="car" depart="20" departPos="10">'
        '<route edges="ab bc"/></vehicle></routes>')))
    res = traffic.run_traffic(load_scenario(folder), 1, cache_dir=cache)
    k1 = set(res.crossings.loc[res.crossings["bump_id"] == "k1", "vehicle_id"])
    assert "early" in k1 and "late" not in k1
    assert res.vehicles_inserted == 3  # f.0, early and late all drove


def test_error_while_building_tables_reaches_the_caller(tmp_path, cache):
    folder = make_road(tmp_path / "road", vph=600, end_s=100, sim_end_s=300)
    add = folder / "vtypes.add.xml"
    add.write_text(add.read_text().replace('value="passenger_car"', 'value="spaceship"'))
    with pytest.raises(InputError, match=r"vtypes.add.xml.*'car'.*spaceship"):
        traffic.run_traffic(load_scenario(folder), 1, cache_dir=cache)


def test_parser_reads_escapes_extra_attributes_and_rejects_other_formats(tmp_path):
    lines = [_line("d_0", 10.5, "enter", "a&amp;b", 2.0, vtype="t&lt;1&gt;").replace(
                 '"/>', '" gap="3.000000"/>'),
             _line("d_0", 12.25, "leave", "a&amp;b", 2.5, vtype="t&lt;1&gt;").replace(
                 '"/>', '" occupancy="1.000000"/>')]
    rec = traffic.parse_records(("<instantE1>\n" + "".join(lines) + "</instantE1>\n").encode())
    assert list(rec["veh"]) == ["a&b", "a&b"] and list(rec["type"]) == ["t<1>", "t<1>"]
    assert list(rec["state"]) == [0, 2] and list(rec["time"]) == [10.5, 12.25]
    assert list(rec["speed"]) == [2.0, 2.5] and list(rec["length"]) == [4.0, 4.0]
    assert traffic.parse_records(b"<instantE1>\n</instantE1>\n") is None
    swapped = _line("d_0", 1.0, "enter", "a", 2.0).replace(' speed=', ' sp33d=')
    with pytest.raises(RuntimeError, match="record format"):
        traffic.parse_records(swapped.encode())
    path = tmp_path / "i.xml"
    path.write_text(_line("nope", 1.0, "enter", "a", 2.0))
    with pytest.raises(RuntimeError, match="unknown detector"):
        traffic.InstantReader(path, _det_table()).poll(final=True)
