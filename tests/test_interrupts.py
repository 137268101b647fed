"""Killed and interrupted runs: SIGTERM releases the pool, kill -9 leaves nothing a later run trips on."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from sbeh_yield.paths import repo_dir

CAMPUS = repo_dir() / "scenarios" / "campus"


def _shm() -> set[str]:
    try:
        return set(os.listdir("/dev/shm"))
    except OSError:
        return set()


def _start(out: Path, *extra: str, end_s: str = "28800") -> subprocess.Popen:
    cmd = [sys.executable, "-m", "sbeh_yield", "run", str(CAMPUS), "--out", str(out), "--no-plots", "-q",
           "--begin-s", "0", "--end-s", end_s, *extra]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def _wait_for_units(out: Path, timeout_s: float = 120.0) -> None:
    """Until the pool has started work (a worker process has written into the store or is running)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        if (out / "units").exists():
            return
        time.sleep(0.2)


def test_sigterm_ends_a_pooled_run_cleanly(tmp_path):
    before = _shm()
    out = tmp_path / "out"
    # six whole days on two workers: when the first traffic is kept, four units are still to come
    proc = _start(out, "--seeds", "6", "--workers", "2", end_s="86400")
    _wait_for_units(out)
    assert proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert err.strip().endswith("sbeh-yield: interrupted") and "Traceback" not in err
    time.sleep(0.5)
    assert _shm() - before == set()  # no semaphores or shared memory left behind
    leftovers = [p for p in out.rglob("*") if p.name.endswith(".part") or p.name.startswith(".staging-")]
    assert leftovers == []


def test_kill_9_then_resume_gives_the_reports_of_a_clean_run(tmp_path):
    out, clean = tmp_path / "out", tmp_path / "clean"
    proc = _start(out, "--seeds", "2", "--workers", "1")
    _wait_for_units(out)
    time.sleep(1.0)  # the run goes on ~4 s after its first traffic is kept (4.0 here was a race)
    assert proc.poll() is None
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(CAMPUS), "--out", str(out), "--no-plots",
                           "-q", "--begin-s", "0", "--end-s", "28800", "--seeds", "2"], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    ref = subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(CAMPUS), "--out", str(clean), "--no-plots",
                          "-q", "--begin-s", "0", "--end-s", "28800", "--seeds", "2"], capture_output=True,
                         text=True)
    assert ref.returncode == 0, ref.stderr
    for f in sorted(clean.glob("*.parquet")):
        pd.testing.assert_frame_equal(pd.read_parquet(out / f.name), pd.read_parquet(f), check_exact=True)
    assert [p for p in out.rglob("*") if p.name.endswith(".part")] == []


def _forked_children(pid: int) -> list[int]:
    """Children of ``pid`` that are forks of it (same command line), from /proc."""
    def cmdline(p):
        with open(f"/proc/{p}/cmdline", "rb") as fh:
            return fh.read()

    try:
        with open(f"/proc/{pid}/task/{pid}/children") as fh:
            kids = [int(x) for x in fh.read().split()]
        return [k for k in kids if cmdline(k) == cmdline(pid)]
    except OSError:
        return []


def test_sigterm_during_a_forked_sumo_leaves_no_sumo_behind(tmp_path):
    out = tmp_path / "out"
    proc = _start(out, "--seeds", "1", end_s="86400")  # one unit: SUMO steps in a forked child
    t0, kids = time.monotonic(), []
    while time.monotonic() - t0 < 120 and not kids and proc.poll() is None:
        kids = _forked_children(proc.pid)
        time.sleep(0.1)
    assert kids and proc.poll() is None
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert err.strip().endswith("sbeh-yield: interrupted") and "Traceback" not in err
    time.sleep(0.3)
    assert not any(os.path.exists(f"/proc/{k}") and open(f"/proc/{k}/stat").read().split()[2] != "Z"
                   for k in kids)
    assert not (out / "axles.parquet").exists()
