"""SUMO prelaunched by the program (traffic/prelaunch.py): the second ``sbeh-yield run`` of a
scenario starts SUMO with the first one's command line at once; it is adopted only when the
command line, the detector file and the cache are what the run computes, and the reports are
those of a run without it. Anything else (an edited bump file, a damaged cache entry, bad
input) kills the child: no SUMO and no scratch folder are left behind."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from traffic_fixtures import make_road


def _cli(tmp_path: Path, scenario: Path, out: str, *, prelaunch: bool = True, extra=()) -> subprocess.CompletedProcess:
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"), TMPDIR=str(tmp_path / "tmp"),
               SBEH_YIELD_PRELAUNCH="1" if prelaunch else "0")
    env.pop("SBEH_YIELD_COLLECTOR", None)
    (tmp_path / "tmp").mkdir(exist_ok=True)
    return subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(scenario), "--out", str(tmp_path / out),
                           "--no-plots", "--quiet", "--seeds", "1", *extra],
                          capture_output=True, text=True, env=env)


def _prelaunched(tmp_path: Path, out: str) -> bool:
    (manifest,) = (tmp_path / out / "units").glob("*/manifest.json")
    return json.loads(manifest.read_text())["stats"]["traffic"]["sumo_prelaunched"]


def _same_reports(a: Path, b: Path) -> None:
    for name in ("crossings", "axles", "daily", "sizing", "sensitivity"):
        pd.testing.assert_frame_equal(pd.read_parquet(a / f"{name}.parquet"), pd.read_parquet(b / f"{name}.parquet"))


def _nothing_left(tmp_path: Path) -> None:
    left = [p.name for p in (tmp_path / "tmp").iterdir()]
    assert not left, f"scratch folders left behind: {left}"


@pytest.fixture()
def road(tmp_path):
    return make_road(tmp_path / "road", vph=600, end_s=240, sim_end_s=300)


def test_the_second_run_adopts_the_prelaunched_sumo_with_the_same_reports(tmp_path, road):
    first = _cli(tmp_path, road, "first")
    assert first.returncode == 0, first.stderr[-2000:]
    assert not _prelaunched(tmp_path, "first")  # nothing was kept for this run yet
    assert list((tmp_path / "cache" / "launch").glob("*.json"))
    second = _cli(tmp_path, road, "second")
    assert second.returncode == 0, second.stderr[-2000:]
    assert _prelaunched(tmp_path, "second")
    plain = _cli(tmp_path, road, "plain", prelaunch=False)
    assert plain.returncode == 0 and not _prelaunched(tmp_path, "plain")
    _same_reports(tmp_path / "second", tmp_path / "plain")
    _same_reports(tmp_path / "first", tmp_path / "plain")
    _nothing_left(tmp_path)


def test_another_period_or_seed_is_not_the_kept_launch(tmp_path, road):
    assert _cli(tmp_path, road, "first").returncode == 0
    other = _cli(tmp_path, road, "other", extra=("--end-s", "200"))
    assert other.returncode == 0, other.stderr[-2000:]
    assert not _prelaunched(tmp_path, "other")
    again = _cli(tmp_path, road, "again", extra=("--end-s", "200"))
    assert again.returncode == 0, again.stderr[-2000:]
    assert _prelaunched(tmp_path, "again")
    _same_reports(tmp_path / "other", tmp_path / "again")
    _nothing_left(tmp_path)


def test_an_edited_bump_file_discards_the_prelaunched_sumo(tmp_path, road):
    assert _cli(tmp_path, road, "first").returncode == 0
    bumps = road / "bumps.csv"
    text = bumps.read_text()
    edited = text.replace(",150,", ",120,") if ",150," in text else None
    assert edited is not None and edited != text, text
    bumps.write_text(edited)
    second = _cli(tmp_path, road, "second")
    assert second.returncode == 0, second.stderr[-2000:]
    assert not _prelaunched(tmp_path, "second")
    plain = _cli(tmp_path, road, "plain", prelaunch=False)
    assert plain.returncode == 0, plain.stderr[-2000:]
    _same_reports(tmp_path / "second", tmp_path / "plain")
    _nothing_left(tmp_path)


def test_a_damaged_cache_entry_is_mended_and_the_prelaunched_sumo_not_used(tmp_path, road):
    assert _cli(tmp_path, road, "first").returncode == 0
    (net,) = (tmp_path / "cache" / "net").glob("*/net.xml")
    net.write_text(net.read_text().replace("<net ", "<net damaged=\"1\" ", 1))
    second = _cli(tmp_path, road, "second")
    assert second.returncode == 0, second.stderr[-2000:]
    assert "damaged cache entry" in second.stderr
    assert not _prelaunched(tmp_path, "second")
    _same_reports(tmp_path / "second", tmp_path / "first")
    _nothing_left(tmp_path)


def test_bad_input_with_a_prelaunched_sumo_is_one_line_and_leaves_nothing(tmp_path, road):
    assert _cli(tmp_path, road, "first").returncode == 0
    bumps = road / "bumps.csv"
    bumps.write_text(bumps.read_text().replace(",150,", ",-5,"))
    bad = _cli(tmp_path, road, "bad")
    assert bad.returncode == 2, bad.stderr[-2000:]
    lines = [ln for ln in bad.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "bumps.csv" in lines[0] and "Traceback" not in bad.stderr, bad.stderr
    assert not (tmp_path / "bad").exists() or not any((tmp_path / "bad").iterdir())
    _nothing_left(tmp_path)


def test_the_cache_command_counts_and_clears_the_kept_launches(tmp_path, road):
    assert _cli(tmp_path, road, "first").returncode == 0
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"))
    info = subprocess.run([sys.executable, "-m", "sbeh_yield", "cache", "--json"], capture_output=True, text=True, env=env)
    assert json.loads(info.stdout)["kinds"]["launch"]["entries"] == 1
    cleared = subprocess.run([sys.executable, "-m", "sbeh_yield", "cache", "--clear"], capture_output=True, text=True,
                             env=env)
    assert cleared.returncode == 0 and not list((tmp_path / "cache").glob("launch/*.json"))
    second = _cli(tmp_path, road, "second")  # nothing kept: SUMO starts as usual, and is kept again
    assert second.returncode == 0 and not _prelaunched(tmp_path, "second")
    assert list((tmp_path / "cache").glob("launch/*.json"))


def test_a_pool_run_ends_the_prelaunched_sumo_at_once(tmp_path, road):
    """A launch kept by a one-worker run of two seeds is started again for a pool run of them;
    the pool runs every unit, so the child is ended when the pool starts, not at exit."""
    first = _cli(tmp_path, road, "first", extra=("--seeds", "2", "--workers", "1"))
    assert first.returncode == 0, first.stderr[-2000:]
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"), TMPDIR=str(tmp_path / "tmp"))
    env.pop("SBEH_YIELD_COLLECTOR", None)
    pool = subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(road), "--out", str(tmp_path / "pool"),
                           "--no-plots", "-v", "--seeds", "2", "--workers", "2"], capture_output=True, text=True, env=env)
    assert pool.returncode == 0, pool.stderr[-2000:]
    lines = pool.stderr.splitlines()
    ended = [i for i, ln in enumerate(lines) if "SUMO prelaunched: discarded (a pool runs the units)" in ln]
    units = [i for i, ln in enumerate(lines) if ln.lstrip("\r").startswith("[1/2]")]
    assert ended and units and ended[0] < units[0], pool.stderr[-3000:]
    _same_reports(tmp_path / "pool", tmp_path / "first")
    _nothing_left(tmp_path)
