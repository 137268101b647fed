"""One headline: the terminal table, --json and report.html show the same numbers under the same
names (a short campus run through the command line); files follow the umask; provenance names
the software; results have short reprs."""

from __future__ import annotations

import json
import os
import stat
from html.parser import HTMLParser

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.output.headline import LABELS, headline, num, records, round_value
from sbeh_yield.paths import repo_dir

CAMPUS = repo_dir() / "scenarios" / "campus"
WINDOW = ("25200", "26100")  # 7:00-7:15, one seed: a small SUMO run


class _Tables(HTMLParser):
    """The tables of report.html by section: ``{anchor: [(headers, rows), ...]}``."""

    def __init__(self):
        super().__init__()
        self.tables, self.section, self.cell, self.row = {}, None, None, None

    def handle_starttag(self, tag, attrs):
        if tag == "section":
            self.section = dict(attrs).get("id")
        elif tag == "table":
            self.tables.setdefault(self.section, []).append(([], []))
        elif tag == "tr":
            self.row = []
        elif tag in ("td", "th"):
            self.cell = ""

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self.row is not None:
            self.row.append(self.cell)
            self.cell = None
        elif tag == "tr" and self.row is not None:
            headers, rows = self.tables[self.section][-1]
            (rows if headers else headers).extend([self.row] if headers else self.row)
            self.row = None


@pytest.fixture(scope="module")
def campus(tmp_path_factory):
    """The campus through `sbeh-yield run` (terminal table) and `--json` on the same store."""
    import contextlib
    import io

    out = tmp_path_factory.mktemp("campus")
    args = ["run", str(CAMPUS), "--seeds", "1", "--begin-s", WINDOW[0], "--end-s", WINDOW[1], "--out", str(out), "-q"]
    terminal, as_json = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(terminal):
        assert main(args) == 0
    with contextlib.redirect_stdout(as_json):
        assert main(args + ["--json", "--no-plots"]) == 0  # the units come from the store
    return out, terminal.getvalue(), json.loads(as_json.getvalue())


def test_terminal_and_report_give_the_same_delivered_p50_per_bump(campus):
    out, terminal, rows = campus
    lines = terminal.splitlines()
    header = lines[0]
    assert header.split("delivered P50")[0].strip() == "bump"
    assert header.index("delivered P50 [kWh/day]") < header.index("delivered P90 [kWh/day]") \
        < header.index("generator energy [kWh/day]")
    shown = {}
    for line in lines[1:]:
        if line.startswith("("):
            break
        parts = line.split()
        shown[parts[0]] = (parts[1], parts[2])
    page = _Tables()
    page.feed((out / "report.html").read_text(encoding="utf-8"))
    headers, body = page.tables["answer"][0]
    assert headers[:3] == ["bump", LABELS["energy_delivered_kwh_per_day_p50"], LABELS["energy_delivered_kwh_per_day_p90"]]
    assert "generator energy [kWh/day]" in headers
    in_page = {r[0]: (r[1], r[2]) for r in body}
    assert set(shown) == set(in_page) == {"b1", "b2", "b3", "b4", "b5"}
    assert shown == in_page  # P50 and P90, digit for digit
    # --json: the same numbers, rounded the same way, under the registered names
    by_bump = {r["bump_id"]: r for r in rows}
    for bump, (p50, p90) in shown.items():
        assert num(by_bump[bump]["energy_delivered_kwh_per_day_p50"]) == p50
        assert num(by_bump[bump]["energy_delivered_kwh_per_day_p90"]) == p90
    assert all(r["energy_delivered_kwh_per_day_p50"] > 0 for r in rows)


def test_json_is_numbers_and_arrays_rounded(campus):
    _, _, rows = campus
    for r in rows:
        assert isinstance(r["devices_run"], list) and all(isinstance(d, str) for d in r["devices_run"])
        assert isinstance(r["delivered_share_by_class"], dict)
        shares = list(r["delivered_share_by_class"].values())
        assert shares and all(isinstance(v, float) for v in shares) and abs(sum(shares) - 1.0) < 0.01
        for key, v in r.items():
            if isinstance(v, float):
                assert v == 0 or abs(v) >= 1e-6, (key, v)  # no float noise
                assert float(f"{v:.3g}") == v, (key, v)


def test_rounding_drops_noise_and_keeps_three_digits():
    assert round_value(1.57898e-20, "kWh/d") == 0.0
    assert round_value(0.0123456, "kWh/d") == 0.0123
    assert round_value(826.6, "1/d") == 827.0 and round_value(0.04, "1/d") == 0.0
    assert round_value(float("nan"), "kWh/d") != round_value(float("nan"), "kWh/d")  # NaN stays NaN
    table = pd.DataFrame({"bump_id": ["b"], "energy_delivered_kwh_per_day_p50": [1.57898e-20],
                          "devices_run": [["a", "b"]], "delivered_share_by_class": [{"car": 0.66666666}]})
    rec = records(table)[0]
    assert rec["energy_delivered_kwh_per_day_p50"] == 0.0 and rec["devices_run"] == ["a", "b"]
    assert rec["delivered_share_by_class"] == {"car": 0.667}


def test_headline_takes_the_exceedance_where_it_covers_the_rows():
    daily = pd.DataFrame({"seed": [1, 2, 1, 2], "bump_id": ["a", "a", "b", "b"], "day": 0, "duration_s": 86400.0,
                          "energy_wh": [4000.0, 4000.0, 2000.0, 2000.0],
                          "energy_delivered_wh": [1000.0, 3000.0, 500.0, 700.0], "vehicles": [10, 30, 5, 7]})
    seed_days = headline({"daily": daily}).set_index("bump_id")
    assert seed_days.loc["a", "energy_delivered_kwh_per_day_p50"] == pytest.approx(2.0)
    assert seed_days.loc["a", "energy_delivered_kwh_per_day_p90"] == pytest.approx(1.2)  # 10th percentile
    assert seed_days.loc["a", "generator_energy_kwh_per_day"] == pytest.approx(4.0)
    assert (seed_days["basis"] == "seed-days").all() and seed_days.loc["a", "devices_run"] is None
    exc = pd.DataFrame({"bump_id": ["a", "b"], "energy_delivered_wh_per_day_mean": [2100.0, 650.0],
                        "energy_delivered_wh_per_day_p50": [2050.0, 640.0],
                        "energy_delivered_wh_per_day_p90": [900.0, 400.0]})
    with_exc = headline({"daily": daily, "exceedance": exc}).set_index("bump_id")
    assert with_exc.loc["a", "energy_delivered_kwh_per_day_p50"] == pytest.approx(2.05)
    assert with_exc.loc["b", "energy_delivered_kwh_per_day_p90"] == pytest.approx(0.4)
    assert (with_exc["basis"] == "exceedance").all()
    # two day types: the exceedance's day is the year's average, not either day type's
    two = pd.concat([daily.assign(day_type="weekday"), daily.assign(day_type="sunday")], ignore_index=True)
    per_type = headline({"daily": two, "exceedance": exc})
    assert (per_type["basis"] == "seed-days").all() and set(per_type["day_type"]) == {"weekday", "sunday"}


def test_files_follow_the_umask(tmp_path):
    """Parquet, PNG, logs and report.html are 0644 under umask 022 (not mkstemp's 0600), 0640 under 027."""
    from sbeh_yield.output.html import render_report
    from sbeh_yield.io import atomic_path, current_umask
    from sbeh_yield.output.parquet import write_parquet
    from sbeh_yield.output.plots import plot_energy_by_class
    from sbeh_yield.output.reports import write_tables

    df = pd.DataFrame({"seed": [1], "bump_id": ["b"], "day": [0], "class_key": ["bus"], "energy_delivered_wh": [1.0]})
    old = os.umask(0o022)
    try:
        assert current_umask() == 0o022
        for mask, mode in ((0o022, 0o644), (0o027, 0o640)):
            os.umask(mask)
            folder = tmp_path / f"m{mask:o}"
            paths = [write_parquet(df, folder / "t.parquet"), plot_energy_by_class(df, folder / "c.png"),
                     render_report({}, folder / "report.html")]
            with atomic_path(folder / "sumo.log") as tmp:
                tmp.write_text("x")
            paths.append(folder / "sumo.log")
            out = folder / "out"
            paths += write_tables({"classes": df.assign(vehicles=1, axles=1, energy_wh=1.0, energy_load_wh=1.0)},
                                  out, provenance={}, logs={"sumo.log": "y"})
            for p in paths:
                assert stat.S_IMODE(p.stat().st_mode) == mode, (p.name, oct(p.stat().st_mode))
    finally:
        os.umask(old)


def test_provenance_names_sumo_and_the_libraries(tmp_path):
    from importlib import metadata

    from sbeh_yield import __version__
    from sbeh_yield.output.parquet import read_provenance, write_parquet

    path = write_parquet(pd.DataFrame({"bump_id": ["b"]}), tmp_path / "t.parquet")
    software = read_provenance(path)["software"]
    assert software["sumo"] == metadata.version("libsumo") and software["sumolib"] == metadata.version("sumolib")
    for key, dist in (("numpy", "numpy"), ("numba", "numba"), ("pandas", "pandas"), ("pyarrow", "pyarrow")):
        assert software[key] == metadata.version(dist)
    assert software["sbeh_yield"] == __version__


def test_the_run_provenance_and_repr(campus):
    from sbeh_yield.output.parquet import read_provenance

    out, _, _ = campus
    prov = read_provenance(out / "daily.parquet")
    assert prov["software"]["sumo"] and prov["software"]["numba"]
    manifest = json.loads((out / "sbeh-yield-reports.json").read_text())
    assert manifest["provenance"]["software"]["pyarrow"]


def test_result_repr_is_short_and_has_the_headline():
    from sbeh_yield.batch.counts import harvest_counts
    from sbeh_yield.paths import data_dir
    from sbeh_yield.results import bump_table

    result = harvest_counts(data_dir() / "counts" / "sample_counts.csv", seed=1)
    text = repr(result)
    assert text.startswith("CountsResult: ") and len(text.splitlines()) <= 4 and len(text) < 1000
    p50 = bump_table(result)["energy_delivered_kwh_per_day_p50"].iloc[0]
    assert f"b1 {num(p50)}" in text and "crossings (" in text
    html = result._repr_html_()
    assert html.startswith("<div>") and "<table>" in html and LABELS["energy_delivered_kwh_per_day_p50"] in html
    assert num(p50) in html and len(html) < 20_000


def test_the_headline_p90_is_the_value_exceeded_on_nine_seed_days_in_ten():
    """P50 the median, P90 the 10th percentile of the seed-days; half a day simulated is scaled to a day."""
    def daily_table(values_wh, duration_s=86400.0):
        return pd.DataFrame({"seed": np.arange(len(values_wh)), "bump_id": "b1", "day": 0, "duration_s": duration_s,
                             "energy_delivered_wh": values_wh, "vehicles": 100})

    v = np.arange(1.0, 11.0) * 100.0  # Wh per day, 10 seed-days
    e = headline({"daily": daily_table(v)}).iloc[0]
    assert e["energy_delivered_kwh_per_day_p50"] == pytest.approx(np.median(v) / 1000)
    assert e["energy_delivered_kwh_per_day_p90"] == pytest.approx(np.percentile(v, 10) / 1000)
    assert (v / 1000 >= e["energy_delivered_kwh_per_day_p90"]).mean() >= 0.9
    half = headline({"daily": daily_table(v / 2, duration_s=43200.0)}).iloc[0]  # half a day simulated: scaled
    assert half["energy_delivered_kwh_per_day_mean"] == pytest.approx(e["energy_delivered_kwh_per_day_mean"])
    assert half["vehicles_per_day"] == 2 * e["vehicles_per_day"]
