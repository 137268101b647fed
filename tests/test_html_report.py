"""report.html: self-contained, escaped, every section present or plainly not computed; loads in Chromium.

The browser tests need Debian's ``chromium`` package; without it they are skipped, except under
``CI=true``, where a missing browser fails.
"""

import math
import os
import re
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import browser
from sbeh_yield.budgets.energy import class_budget, daily_budget, hourly_budget
from sbeh_yield.budgets.sizing import Battery, Device, size_devices
from sbeh_yield.output.html import SECTIONS, num, render_report
from sbeh_yield.budgets import economics as ec

REPO = Path(__file__).resolve().parents[1]
ODD = '<b>&"gate"#1'            # an id with markup, an ampersand, quotes and a hash
LIB = "bibliothèque $x$ ü"       # non-ASCII, and dollars that matplotlib would read as mathtext


def need_chromium():
    if browser.chromium() is None:
        if os.environ.get("CI") == "true":
            pytest.fail("CI=true but no chromium: install Debian's 'chromium' package (.ci/run does)")
        pytest.skip("no chromium (apt-get install -y chromium)")


@pytest.fixture(scope="module")
def synthetic():
    rng = np.random.default_rng(11)
    n = 900
    axles = pd.DataFrame(dict(
        seed=rng.integers(1, 4, n), bump_id=rng.choice([ODD, LIB], n), vehicle_id=[f"v{i}" for i in range(n)],
        class_key=rng.choice(["passenger_car", "bus", "rigid_truck"], n), time_s=rng.uniform(0.0, 86400.0, n),
        energy_j=rng.uniform(50.0, 400.0, n)))
    axles["energy_load_j"] = 0.9 * axles["energy_j"]
    hourly = hourly_budget(axles, 0.0, 86400.0, 0.9)
    daily = daily_budget(axles, 0.0, 86400.0, 0.9)
    classes = class_budget(axles, 0.0, 86400.0, 0.9)
    devices = [Device("sensor <node>", "sensor", 0.4, 0.001, 0.01, (0, 24)),
               Device("camera", "camera", 6.0, 6.0, 1.0, (0, 24))]
    battery = Battery("b", 50.0, 0.95, 0.95, 0.8, 0.03)
    sizing, _ = size_devices(hourly, devices, battery, repeat_days=2)
    monthly = pd.DataFrame([{"bump_id": b, "month": m, "energy_delivered_kwh_per_day": 0.02 + 0.001 * m}
                            for b in (ODD, LIB) for m in range(1, 13)])
    losses = pd.DataFrame({"stage": ["tire work on the covers", "after mechanical damping", "after end stops",
                                     "at the generator", "to the load", "delivered"],
                           "energy_wh": [100.0, 80.0, 70.0, 60.0, 50.0, 45.0]})
    locations = pd.DataFrame({"bump_id": [ODD, LIB], "x_m": [10.0, 250.0], "y_m": [20.0, 90.0]})
    roads = pd.DataFrame({"road_id": ["r", "r"], "point": [0, 1], "x_m": [0.0, 300.0], "y_m": [0.0, 100.0]})
    irradiation = pd.DataFrame({"month": range(1, 13), "irradiation_kwh_per_m2_day": np.linspace(2, 5, 12)})
    assessment = ec.assess(daily, sizing, battery=battery, irradiation=irradiation)
    tables = {"daily": daily, "hourly": hourly, "classes": classes, "sizing": sizing, "monthly": monthly,
              "losses": losses, "bump_locations": locations, "roads": roads, **assessment.tables()}
    provenance = {"scenario": "synthetic & <test>", "seeds": [1, 2, 3], "begin_s": 0.0, "end_s": 86400.0,
                  "design": ["paper-prototype"], "drive": "mmr", "config_hash": "ab" * 32, "currency": "USD"}
    return tables, provenance


class Page(HTMLParser):
    """Tags, attributes and the text of each section of a page."""

    def __init__(self):
        super().__init__()
        self.tags, self.attrs, self.section, self.text = [], [], None, {}

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self.attrs += [(tag, k, v or "") for k, v in attrs]
        if tag == "section":
            self.section = dict(attrs)["id"]
            self.text[self.section] = ""

    def handle_data(self, data):
        if self.section:
            self.text[self.section] += data


def parse(path: Path) -> Page:
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


def assert_self_contained(path: Path) -> None:
    raw = path.read_text(encoding="utf-8")
    page = parse(path)
    assert not {"script", "link", "iframe", "object", "embed", "base"} & set(page.tags)
    for tag, key, value in page.attrs:
        if key == "src":
            assert value.startswith("data:image/png;base64,"), (tag, value[:60])
        if key == "href":
            assert value.startswith("#"), value
    styles = re.findall(r"<style>(.*?)</style>", raw, flags=re.S)
    assert styles and not any(re.search(r"url\(|@import|@font-face", s) for s in styles)
    assert not re.search(r"https?://", raw)


def test_report_is_self_contained_escaped_and_complete(tmp_path, synthetic):
    tables, prov = synthetic
    path = render_report(tables, tmp_path / "report.html", provenance=prov)
    assert_self_contained(path)
    raw = path.read_text(encoding="utf-8")
    assert ODD not in raw and "&lt;b&gt;&amp;&#34;gate&#34;#1" in raw  # escaped, in text and in attributes
    assert "sensor <node>" not in raw and "sensor &lt;node&gt;" in raw
    assert "synthetic &amp; &lt;test&gt;" in raw and "<test>" not in raw
    assert "bibliothèque" in raw  # non-ASCII kept (UTF-8 page)
    page = parse(path)
    assert list(page.text) == [anchor for anchor, _ in SECTIONS]
    assert not any("Not computed" in text for text in page.text.values())
    assert raw.count("data:image/png;base64,") == 6  # map, daily, monthly, classes, waterfall, costs
    assert oct(path.stat().st_mode & 0o777) != "0o600"


def test_answer_shows_p50_and_p90_of_the_daily_table(tmp_path, synthetic):
    tables, prov = synthetic
    page = parse(render_report(tables, tmp_path / "r.html", provenance=prov))
    daily = tables["daily"]
    for bump in (ODD, LIB):
        v = daily.loc[daily["bump_id"] == bump, "energy_delivered_wh"].to_numpy() / 1000.0
        assert num(np.percentile(v, 50)) in page.text["answer"]
        assert num(np.percentile(v, 10)) in page.text["answer"]  # P90 = exceeded on 90 % of seed-days
    lcoe = tables["economics_bumps"].set_index("bump_id")["lcoe_p50"]
    assert num(lcoe[ODD]) in page.text["answer"] and num(lcoe[ODD]) in page.text["cost"]
    assert "P90" in page.text["answer"]


def test_each_missing_table_is_named_in_its_section(tmp_path, synthetic):
    tables, prov = synthetic
    page = parse(render_report({"daily": tables["daily"]}, tmp_path / "r.html", provenance=prov))
    expect = {"map": "bump_locations", "daily-profile": "hourly", "monthly-profile": "monthly",
              "classes": "classes", "losses": "losses", "sizing": "sizing", "cost": "economics_bumps"}
    for anchor, name in expect.items():
        assert "Not computed" in page.text[anchor] and f"'{name}'" in page.text[anchor], anchor
    assert "Not computed" not in page.text["answer"]
    empty = parse(render_report({}, tmp_path / "empty.html"))
    assert "Not computed" in empty.text["answer"] and "No provenance" in empty.text["provenance"]
    lacking = parse(render_report({"daily": tables["daily"], "monthly": tables["monthly"].drop(columns="month")},
                                  tmp_path / "lack.html"))
    assert "lacks the column(s) month" in lacking.text["monthly-profile"]


def test_several_day_types_and_counts_provenance(tmp_path, synthetic):
    tables, prov = synthetic
    two = {name: pd.concat([df.assign(day_type="weekday"), df.assign(day_type="sunday")], ignore_index=True)
           for name, df in tables.items() if name in ("daily", "hourly", "classes", "sizing")}
    assessment = ec.assess(two["daily"], two["sizing"], battery=Battery("b", 50.0, 0.95, 0.95, 0.8, 0.03),
                           days_per_year={"weekday": 313, "sunday": 52})
    page = parse(render_report({**tables, **two, **assessment.tables()}, tmp_path / "r.html",
                               provenance={"counts_file": "counts.csv"}))
    assert f"{LIB} (weekday)" in page.text["answer"] and f"{LIB} (sunday)" in page.text["answer"]
    assert len(assessment.bumps) == 2  # one year per bump, the day types weighted into it
    assert "measured hourly counts" in page.text["question"] and "SUMO" not in page.text["question"]


def test_same_tables_same_bytes(tmp_path, synthetic):
    tables, prov = synthetic
    a = render_report(tables, tmp_path / "a.html", provenance=prov).read_bytes()
    b = render_report(tables, tmp_path / "b.html", provenance=prov).read_bytes()
    assert a == b
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.html", "b.html"]  # no temporary left behind


def test_projected_network_gives_lon_lat_and_the_map_says_so(tmp_path, synthetic):
    import sumo

    from sbeh_yield.inputs.location import network_geometry, site_lonlat

    (tmp_path / "n.nod.xml").write_text('<nodes><node id="a" x="-75.970" y="42.090"/>'
                                        '<node id="b" x="-75.966" y="42.090"/></nodes>')
    (tmp_path / "e.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="13.9"/></edges>')
    net = tmp_path / "geo.net.xml"
    subprocess.run([str(Path(sumo.__file__).parent / "bin" / "netconvert"), "-n", "n.nod.xml", "-e", "e.edg.xml",
                    "--proj.utm", "-o", net.name], cwd=tmp_path, check=True, capture_output=True)
    loc, roads = network_geometry(net, pd.DataFrame({"bump_id": [ODD], "edge": ["ab"], "pos_m": [150.0]}))
    lon, lat = site_lonlat(loc)
    assert -75.970 < lon < -75.966 and lat == pytest.approx(42.090, abs=1e-4)
    # the bump is 150 m along an east-going edge: its longitude follows from the metres per degree
    start = roads.loc[roads["point"] == 0, "lon_deg"].iloc[0]
    metres = (lon - start) * 111_320.0 * math.cos(math.radians(lat))
    assert metres == pytest.approx(150.0 - float(roads.loc[roads["point"] == 0, "x_m"].iloc[0]), abs=2.0)
    tables, prov = synthetic
    page = parse(render_report({**tables, "bump_locations": loc, "roads": roads}, tmp_path / "r.html"))
    assert "network's projection" in page.text["map"]
    campus = network_geometry(REPO / "scenarios/campus/net.xml",
                              pd.DataFrame({"bump_id": ["b1"], "edge": ["B1C1"], "pos_m": [67.8]}))[0]
    assert site_lonlat(campus) is None and campus["lon_deg"].isna().all()


def test_cli_report_reads_units_and_provenance(tmp_path, synthetic):
    from sbeh_yield.cli.main import main
    from sbeh_yield.output.parquet import write_parquet

    tables, prov = synthetic
    out = tmp_path / "out"
    for name in ("daily", "hourly", "classes", "sizing"):
        write_parquet(tables[name], out / f"{name}.parquet", provenance={**prov, "table": name})
    assert main(["report", str(out)]) == 0
    page = parse(out / "report.html")
    assert "location is missing" in page.text["assumptions"] and "Ineichen" not in page.text["cost"]
    assert main(["report", str(out), "--latitude", "52.5", "--longitude", "13.4"]) == 0
    page = parse(out / "report.html")
    assert "synthetic & <test>" in page.text["question"]
    assert "Ineichen" in page.text["cost"] and "52.5" in page.text["provenance"]
    assert "Not computed" in page.text["map"]  # no scenario folder in this provenance
    irr = tmp_path / "pvgis.csv"
    irr.write_text("month,irradiation_kwh_per_m2_day\n" + "".join(f"{m},{1 + m / 3:.3f}\n" for m in range(1, 13)))
    assert main(["report", str(out), "--irradiation", str(irr), "--output", str(tmp_path / "x.html")]) == 0
    page = parse(tmp_path / "x.html")
    assert "user table pvgis.csv" in page.text["cost"] and "1.33" in page.text["cost"]
    moved = tmp_path / "moved"
    write_parquet(tables["daily"], moved / "daily.parquet", provenance={**prov, "scenario_dir": "no/such/folder"})
    assert main(["report", str(moved)]) == 0  # a run whose scenario folder is elsewhere: no map, a note
    assert "no/such/folder is not found" in parse(moved / "report.html").text["assumptions"]
    assert main(["report", str(moved), "--scenario", "no/such/folder"]) == 2  # named by the user: must exist
    write_parquet(tables["daily"], out / "daily.parquet", units={"energy_delivered_wh": "kWh"})
    (out / "report.html").unlink()
    assert main(["report", str(out)]) == 2
    assert not (out / "report.html").exists()
    assert main(["report", str(out / "nowhere")]) == 2
    assert main(["report", str(out), "--latitude", "52.5"]) == 2  # longitude missing


# --- the browser ------------------------------------------------------------------------------

def test_browser_checks_can_fail(tmp_path):
    """The detectors see a console message, an external request and a blank page (so a pass means something)."""
    need_chromium()
    bad = tmp_path / "bad.html"
    bad.write_text('<html><body><img src="https://example.invalid/x.png">'
                   '<script>console.error("boom")</script></body></html>')
    load = browser.load(bad, tmp_path / "bad")
    assert any("boom" in line for line in load.console)
    assert load.requests == ["https://example.invalid/x.png"]
    blank = tmp_path / "blank.html"
    blank.write_text("<html><body></body></html>")
    assert browser.pixel_std(browser.load(blank, tmp_path / "blank").screenshot) < 1.0


def test_synthetic_report_loads_in_chromium(tmp_path, synthetic):
    need_chromium()
    tables, prov = synthetic
    path = render_report(tables, tmp_path / "report.html", provenance=prov)
    load = browser.load(path, tmp_path / "chromium")
    assert load.console == [] and load.requests == []
    assert browser.pixel_std(load.screenshot) > 10.0
    assert "The answer per bump" in load.dom and "&lt;b&gt;&amp;" in load.dom


@pytest.fixture(scope="module")
def campus(tmp_path_factory):
    """A real short campus run (one seed, 07:00-08:00) and its report."""
    from sbeh_yield.batch.run import run_scenario
    from sbeh_yield.output.report_inputs import report_inputs, result_tables

    result = run_scenario(REPO / "scenarios" / "campus", seeds=1, begin_s=25200, end_s=28800)
    tables, prov, notes = report_inputs(result_tables(result), result.provenance, scenario=result.scenario,
                                        latitude_deg=42.09, longitude_deg=-75.97)
    path = render_report(tables, tmp_path_factory.mktemp("campus") / "report.html", provenance=prov, notes=notes)
    return result, tables, path


def test_campus_report_content(campus):
    result, tables, path = campus
    assert_self_contained(path)
    page = parse(path)
    for bump in result.scenario.bumps["bump_id"]:
        assert bump in page.text["answer"] and bump in page.text["map"]
    assert "Only 1 h of each day" in page.text["answer"] and "hourly traffic profile" in page.text["answer"]
    for anchor in ("answer", "map", "daily-profile", "monthly-profile", "classes", "losses", "sizing", "cost"):
        assert "Not computed" not in page.text[anchor], anchor
    # P50 per bump: the exceedance's (every uncertainty source) of the window's profile-expanded day
    e = result.exceedance.set_index("bump_id")["energy_delivered_wh_per_day_p50"] / 1000.0
    assert all(num(v) in page.text["answer"] for v in e)
    assert "Ineichen" in page.text["cost"]  # the PV side from pvlib's clear sky at the given site


def test_campus_report_loads_in_chromium(tmp_path, campus):
    need_chromium()
    _, _, path = campus
    load = browser.load(path, tmp_path / "chromium")
    assert load.console == [], load.console
    assert load.requests == [], load.requests
    assert load.screenshot is not None and browser.pixel_std(load.screenshot) > 10.0
    assert "Cost of energy" in load.dom
