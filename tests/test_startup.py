"""The program's start-up: a period without axles never loads numba."""

from __future__ import annotations

import subprocess
import sys


def test_an_empty_period_runs_without_numba(tmp_path):
    """No axle, no harvest kernel; the sizing's storage model is numpy: the program never imports
    numba (SUMO in process, so no kernel warm-up while it runs)."""
    import os

    from traffic_fixtures import make_road

    road = make_road(tmp_path / "road", vph=600, end_s=240, sim_end_s=300)
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"))
    out = subprocess.run([sys.executable, "-X", "importtime", "-m", "sbeh_yield", "run", str(road),
                          "--out", str(tmp_path / "out"), "--no-plots", "--quiet", "--seeds", "1",
                          "--end-s", "1"], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in out.stderr.splitlines() if line.startswith("import time:")}
    assert "pandas" in imported  # the import log is there
    assert not {m for m in imported if m == "numba" or m.startswith("numba.")}, "an empty period imported numba"
    assert (tmp_path / "out" / "sizing.parquet").exists()
