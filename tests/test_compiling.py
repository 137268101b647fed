"""The first run says on stderr that the harvest kernel compiles, once; a cache load says nothing."""

from __future__ import annotations

import subprocess
import sys

CODE = """
import numba
from sbeh_yield.harvest import compiling

@numba.njit(cache=True)
def add(a, b):
    return a + b

with compiling.notice("point tire"):
    add(1, 2)
with compiling.notice("point tire"):
    add(1.0, 2.0)      # a second compile in the same process: nothing more said
print("done")
"""


def _run(tmp_path):
    script = tmp_path / "probe.py"
    script.write_text(CODE)
    env = {"NUMBA_CACHE_DIR": str(tmp_path / "numba"), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, cwd=tmp_path)


def test_a_compile_is_said_once_and_a_cache_load_not_at_all(tmp_path):
    first = _run(tmp_path)
    assert first.returncode == 0, first.stderr
    lines = [line for line in first.stderr.splitlines() if "compiling the harvest kernel" in line]
    assert lines == ["sbeh-yield: compiling the harvest kernel for the point tire (once per machine: later runs "
                     "load it from numba's cache)"]
    second = _run(tmp_path)       # the same numba cache: loaded, not compiled
    assert second.returncode == 0 and "compiling" not in second.stderr, second.stderr


def test_the_harvest_speaks_through_the_notice():
    import inspect

    from sbeh_yield.harvest import axles

    assert inspect.getsource(axles.harvest).count("compiling.notice(") == 1
    assert inspect.getsource(axles.crossing_trace).count("compiling.notice(") == 1
