"""Maps and GIS: bumps.geojson at the bumps' lon/lat on a real projected network (Bad Hersfeld,
OpenStreetMap), none without a projection (campus) and the report says so, map labels that do
not overlap."""

from __future__ import annotations

import gzip
import json
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.paths import repo_dir

HERSFELD = repo_dir().parent / "shared" / "real" / "osm" / "bad-hersfeld.osm.xml.gz"
CAMPUS = repo_dir() / "scenarios" / "campus"
M_PER_DEG_LAT = 111_195.0  # mean metres per degree of latitude (spherical Earth)


def _need_hersfeld():
    if not HERSFELD.exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"{HERSFELD} is missing on CI")
        pytest.skip(f"{HERSFELD} is not on this machine")


@pytest.fixture(scope="module")
def hersfeld(tmp_path_factory):
    """The real extract as a scenario (`sbeh-yield osm`) run for 3 simulated minutes, no plots."""
    _need_hersfeld()
    tmp = tmp_path_factory.mktemp("hersfeld")
    scenario, reports = tmp / "scenario", tmp / "reports"
    assert main(["osm", str(HERSFELD), "--out", str(scenario), "--hours", "0.05", "--vehicles-per-hour", "600",
                 "--seed", "1", "-q"]) == 0
    assert main(["run", str(scenario), "--out", str(reports), "--no-plots", "-q"]) == 0
    return scenario, reports


def _osm_nodes(ids: set[str]) -> dict[str, tuple[float, float]]:
    """(lon, lat) [deg] of OSM nodes (``node/<id>``) as the extract gives them."""
    out = {}
    with gzip.open(HERSFELD) as fh:
        for _, el in ET.iterparse(fh):
            if el.tag == "node" and f"node/{el.get('id')}" in ids:
                out[f"node/{el.get('id')}"] = (float(el.get("lon")), float(el.get("lat")))
            el.clear()
    return out


def _metres(a: tuple[float, float], b: tuple[float, float]) -> float:
    dx = (a[0] - b[0]) * M_PER_DEG_LAT * math.cos(math.radians(b[1]))
    return math.hypot(dx, (a[1] - b[1]) * M_PER_DEG_LAT)


def test_bumps_geojson_opens_in_geopandas_at_the_bumps_lon_lat(hersfeld):
    import geopandas

    from sbeh_yield.columns import VARIABLES
    from sbeh_yield.output.headline import round_value
    from sbeh_yield.inputs.location import network_geometry
    from sbeh_yield.inputs.scenario import load_scenario

    scenario, reports = hersfeld
    gdf = geopandas.read_file(reports / "bumps.geojson")
    assert gdf.crs is not None and gdf.crs.to_epsg() == 4326
    bumps = pd.read_csv(scenario / "bumps.csv", dtype={"bump_id": str, "osm_id": str})
    assert sorted(gdf["bump_id"]) == sorted(bumps["bump_id"]) and (gdf.geometry.geom_type == "Point").all()
    # at the network's lon/lat of each bump (sumolib convertXY2LonLat) ...
    sc = load_scenario(scenario)
    loc = network_geometry(sc.net_file, sc.bumps)[0].set_index("bump_id")
    got = gdf.set_index("bump_id")
    np.testing.assert_allclose(got.geometry.x, loc.loc[got.index, "lon_deg"], atol=2e-7)
    np.testing.assert_allclose(got.geometry.y, loc.loc[got.index, "lat_deg"], atol=2e-7)
    # ... which is where OpenStreetMap has the traffic-calming node (the bump sits on a lane beside it)
    nodes = _osm_nodes(set(bumps["osm_id"]))
    assert {"node/1719188132", "node/1767317105", "node/1767317106", "node/1767317107"} <= set(nodes)
    for row in bumps[bumps["osm_id"].isin(set(nodes))].itertuples():
        point = got.loc[row.bump_id].geometry
        assert _metres((point.x, point.y), nodes[row.osm_id]) < 15.0, row.bump_id
    # the headline's numbers, as the terminal and report.html give them
    from sbeh_yield.output.headline import headline
    from sbeh_yield.output.report_inputs import folder_tables

    tables, _ = folder_tables(reports)
    tables["classes"] = pd.read_parquet(reports / "classes.parquet")
    head = headline(tables).set_index("bump_id")
    for col in ("energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90", "vehicles_per_day"):
        expected = [round_value(v, VARIABLES[col].unit) for v in head.loc[got.index, col]]
        np.testing.assert_allclose(got[col].to_numpy(dtype=float), expected, rtol=1e-12)
    assert (got["energy_delivered_kwh_per_day_p50"] >= got["energy_delivered_kwh_per_day_p90"]).all()
    assert got["vehicles_per_day"].sum() > 0
    raw = json.loads((reports / "bumps.geojson").read_text())
    runs = {f["properties"]["bump_id"]: f["properties"]["devices_run"] for f in raw["features"]}
    assert all(isinstance(v, list) for v in runs.values())
    assert runs == {b: head.loc[b, "devices_run"] for b in runs}


def test_no_projection_no_geojson_and_the_report_says_so(tmp_path):
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.output.geojson import write_bumps
    from sbeh_yield.output.html import build_sections
    from sbeh_yield.output.report_inputs import report_inputs

    sc = load_scenario(CAMPUS)
    head = pd.DataFrame({"bump_id": sc.bumps["bump_id"], "energy_delivered_kwh_per_day_p50": 0.1})
    assert write_bumps(head, sc.bumps, sc.net_file, tmp_path / "bumps.geojson") is None
    assert not (tmp_path / "bumps.geojson").exists()
    daily = pd.DataFrame({"seed": 1, "bump_id": sc.bumps["bump_id"], "day": 0, "duration_s": 86400.0,
                          "energy_wh": 300.0, "energy_delivered_wh": 100.0, "vehicles": 500})
    tables, prov, notes = report_inputs({"daily": daily}, {"scenario": "campus"}, scenario=sc)
    section = {s["anchor"]: s for s in build_sections(tables, prov, notes=notes)}["map"]
    assert any("no geographic projection" in t and "no bumps.geojson was written" in t for t in section["lead"])


def test_map_labels_do_not_overlap(tmp_path):
    """Crowded bumps (campus b1 and b2 share a point; a cluster of eight more) get labels whose
    boxes overlap neither each other nor the markers; the moved ones have leader lines."""
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.output.plots import network_map

    sc = load_scenario(CAMPUS)
    extra = pd.DataFrame({"bump_id": [f"crowd-{i}" for i in range(8)], "edge": "B1C1",
                          "pos_m": np.linspace(60.0, 75.0, 8)})
    bumps = pd.concat([sc.bumps[["bump_id", "edge", "pos_m"]], extra], ignore_index=True)
    energy = pd.Series(np.linspace(0.01, 0.05, len(bumps)), index=bumps["bump_id"])
    fig = network_map(sc.net_file, bumps, energy, title="t")
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    labels = [t for t in ax.texts if t.get_text() in set(bumps["bump_id"])]
    assert sorted(t.get_text() for t in labels) == sorted(bumps["bump_id"])
    from matplotlib.text import Text

    boxes = [Text.get_window_extent(t, renderer) for t in labels]  # the text, not its leader line
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (labels[i].get_text(), "overlaps another label")
    points = ax.collections[-1].get_offsets()
    centres = ax.transData.transform(points)
    r = 5.5 * fig.dpi / 72.0
    for t, box in zip(labels, boxes):
        for cx, cy in centres:
            assert not (box.x0 < cx + r * 0.7 and box.x1 > cx - r * 0.7 and box.y0 < cy + r * 0.7
                        and box.y1 > cy - r * 0.7), (t.get_text(), "covers a marker")
    assert any(t.arrow_patch is not None for t in labels)  # a leader line to a moved label
    # the same inputs, the same picture
    again = network_map(sc.net_file, bumps, energy, title="t")
    again.canvas.draw()
    assert [t.get_position() for t in again.axes[0].texts] == [t.get_position() for t in ax.texts]
    assert [t.xyann for t in again.axes[0].texts if hasattr(t, "xyann")] == \
        [t.xyann for t in ax.texts if hasattr(t, "xyann")]


def test_network_map_says_what_it_plots(tmp_path):
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.output.plots import network_map

    sc = load_scenario(CAMPUS)
    fig = network_map(sc.net_file, sc.bumps, pd.Series({"b1": 0.05}), title="campus: delivered energy, P50")
    assert fig.axes[1].get_ylabel() == "delivered energy, P50 [kWh/day]"  # the colour bar


def test_the_views_list_only_registered_columns_once():
    from sbeh_yield import columns
    from sbeh_yield.output.headline import LABELS

    for t in columns.VIEWS.values():
        assert len(set(t.columns)) == len(t.columns) and set(t.columns) <= set(columns.VARIABLES), t.name
    assert set(LABELS) <= set(columns.table("headline").columns)
