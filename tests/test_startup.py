"""The program's start-up (sbeh_yield/startup.py): numba's first use without SciPy's import,
the same harvest to the last bit, and numba's BLAS-backed functions still working after."""

from __future__ import annotations

import json
import subprocess
import sys

CODE = """
import json, sys
from sbeh_yield import startup
if {program}:
    startup.as_program()
import numpy as np
import pandas as pd
from sbeh_yield.harvest.axles import harvest
axles = pd.DataFrame({{"bump_id": ["b"] * 4, "time_s": [0.0, 1.2, 2.5, 2.9], "speed_mps": [3.0, 4.5, 6.0, 2.0],
                      "axle_load_kg": [600.0, 650.0, 3000.0, 700.0],
                      "axle_model": ["car-front", "car-rear", "truck-steer", "car-front"]}})
out = harvest(axles)
scipy_after_harvest = "scipy.linalg" in sys.modules
import numba

@numba.njit
def dot(a, b):
    return np.dot(a, b)

d = float(dot(np.arange(3.0), np.arange(3.0)))
print(json.dumps({{"energy": out["energy_j"].tolist(), "scipy": scipy_after_harvest, "dot": d}}))
"""


def _run(program: bool) -> dict:
    out = subprocess.run([sys.executable, "-c", CODE.format(program=program)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_the_program_loads_numba_without_scipy_and_harvests_the_same():
    program, library = _run(True), _run(False)
    assert not program["scipy"], "numba's first use imported scipy.linalg in the program"
    assert library["scipy"], "library users keep numba as it is (its probe imports scipy.linalg)"
    assert program["energy"] == library["energy"] and all(e > 0 for e in program["energy"])
    assert program["dot"] == library["dot"] == 5.0  # np.dot still compiles (SciPy's BLAS, imported then)


def test_an_empty_period_runs_without_numba(tmp_path):
    """No axle, no harvest kernel; the sizing's storage model is numpy: the program never imports
    numba (SUMO in process, so no kernel warm-up while it runs)."""
    import os

    from traffic_fixtures import make_road

    road = make_road(tmp_path / "road", vph=600, end_s=240, sim_end_s=300)
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"), SBEH_YIELD_COLLECTOR="inline")
    out = subprocess.run([sys.executable, "-X", "importtime", "-m", "sbeh_yield", "run", str(road),
                          "--out", str(tmp_path / "out"), "--no-plots", "--quiet", "--seeds", "1",
                          "--end-s", "1"], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in out.stderr.splitlines() if line.startswith("import time:")}
    assert "pandas" in imported  # the import log is there
    assert not {m for m in imported if m == "numba" or m.startswith("numba.")}, "an empty period imported numba"
    assert (tmp_path / "out" / "sizing.parquet").exists()
