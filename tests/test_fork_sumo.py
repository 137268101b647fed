"""libsumo stepping in a forked copy of the process (traffic/driver.py ``fork``): the same
traffic as stepping in this process, the waiting work really overlaps, a SUMO error is still
one InputError line, and a child that dies is a clear error, with no child left behind."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time

import pandas as pd
import pytest

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.traffic import driver, layer
from traffic_fixtures import make_road


@pytest.fixture()
def road(tmp_path, monkeypatch):
    monkeypatch.setenv("SBEH_YIELD_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("SBEH_YIELD_COLLECTOR", raising=False)
    # earlier tests (Dask, thread pools) may leave an idle thread in this process, which makes
    # _fork_is_safe say no; these tests are about the forked run itself
    monkeypatch.setattr(layer, "_fork_is_safe", lambda: True)
    return load_scenario(make_road(tmp_path / "road", vph=900, end_s=500, sim_end_s=600))


def _forks(monkeypatch) -> list[bool]:
    """Record the ``fork`` argument of every run_sumo call."""
    seen, real = [], driver.run_sumo

    def spy(*a, **kw):
        seen.append(kw.get("fork", False))
        return real(*a, **kw)

    monkeypatch.setattr(driver, "run_sumo", spy)
    return seen


def test_forked_sumo_gives_the_same_traffic_as_in_process(road, monkeypatch):
    seen = _forks(monkeypatch)
    forked = layer.run_traffic(road, 3, while_waiting=lambda: None)
    plain = layer.run_traffic(road, 3)  # nothing to overlap: SUMO steps here
    monkeypatch.setattr(layer, "FORK_SUMO", False)
    inline = layer.run_traffic(road, 3, while_waiting=lambda: None)
    assert seen == [True, False, False]
    pd.testing.assert_frame_equal(plain.axles, inline.axles)
    assert len(forked.crossings) > 20
    pd.testing.assert_frame_equal(forked.crossings, inline.crossings)
    pd.testing.assert_frame_equal(forked.axles, inline.axles)
    keep = ("vehicles_loaded", "vehicles_inserted", "vehicles_running_at_end", "teleports",
            "vehicles_on_bump_lanes_at_end", "end_s_reached")
    assert {k: forked.stats[k] for k in keep} == {k: inline.stats[k] for k in keep}
    assert forked.sumo_log.counts == inline.sumo_log.counts


def test_waiting_work_runs_while_sumo_steps_and_its_errors_are_ignored(road):
    calls = []

    def wait():
        kids = multiprocessing.active_children()
        calls.append([k.name for k in kids])
        raise ValueError("only a head start")

    res = layer.run_traffic(road, 1, while_waiting=wait)
    assert calls == [["sbeh-yield-sumo"]]  # SUMO was running in its child meanwhile
    assert len(res.crossings) > 0
    assert multiprocessing.active_children() == []


def test_sumo_error_in_the_child_is_one_input_error(road, tmp_path):
    # as after Dask has run in this process: its tblib pickles exceptions with their chain,
    # which holds libsumo's unpicklable exception (this failed on CI in the suite's order)
    pytest.importorskip("tblib.pickling_support").install()
    (road.dir / "late.rou.xml").write_text(
        '<routes><vehicle id="late" type="nosuch" depart="300"><route edges="ab bc"/>'
        '</vehicle></routes>')
    toml = road.toml_path.read_text().replace('routes = ["road.rou.xml"]',
                                              'routes = ["road.rou.xml", "late.rou.xml"]')
    road.toml_path.write_text(toml)
    with pytest.raises(InputError) as err:
        layer.run_traffic(load_scenario(road.dir), 1, while_waiting=lambda: None)
    text = str(err.value)
    assert len(text.splitlines()) == 1 and "late.rou.xml" in text and "'nosuch'" in text, text
    assert multiprocessing.active_children() == []


def test_a_child_that_dies_is_a_clear_error(road):
    def kill_sumo():
        for kid in multiprocessing.active_children():
            os.kill(kid.pid, signal.SIGKILL)
        time.sleep(0.2)

    with pytest.raises(RuntimeError, match=r"SUMO process ended without a result \(exit code -9\)"):
        layer.run_traffic(road, 1, while_waiting=kill_sumo)
    assert multiprocessing.active_children() == []


def test_no_fork_beside_another_thread():
    import threading

    stop = threading.Event()
    t = threading.Thread(target=stop.wait)
    t.start()
    try:
        assert not layer._fork_sumo()
    finally:
        stop.set()
        t.join()


def test_no_fork_inside_a_pool_worker(monkeypatch):
    monkeypatch.setenv("SBEH_YIELD_COLLECTOR", "inline")  # what the pool initializer sets
    assert not layer._fork_sumo()
    monkeypatch.delenv("SBEH_YIELD_COLLECTOR")
    monkeypatch.setattr(layer, "FORK_SUMO", False)
    assert not layer._fork_sumo()


def test_sumo_starts_before_numba_is_loaded(tmp_path):
    """The run forks SUMO before anything imports numba (0.3 s of import, 0.5-1 s of first use):
    the harvest's kernels load in the parent while the child steps (``ModelChain.warm_up``)."""
    import subprocess
    import sys

    code = f"""
import sys
from sbeh_yield.traffic import driver
real = driver._run_forked
def spy(*a, **kw):
    print("numba at fork:", "numba" in sys.modules, flush=True)
    return real(*a, **kw)
driver._run_forked = spy
from sbeh_yield.batch.run import run_scenario
run_scenario({str(make_road(tmp_path / "road", vph=300, end_s=120, sim_end_s=120))!r}, seeds=1,
             store={str(tmp_path / "store")!r}, workers=1)
print("numba after:", "numba" in sys.modules)
"""
    env = dict(os.environ, SBEH_YIELD_CACHE=str(tmp_path / "cache"))
    env.pop("SBEH_YIELD_COLLECTOR", None)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "numba at fork: False" in out.stdout and "numba after: True" in out.stdout, out.stdout


class _Child:
    """A stand-in for the SUMO child's process: alive or already ended."""

    exitcode = 0

    def __init__(self, alive: bool):
        self.alive = alive

    def is_alive(self) -> bool:
        return self.alive

    def join(self):
        pass

    def kill(self):
        self.alive = False


@pytest.mark.parametrize("alive, period_s, warmed", [(True, 600.0, True), (False, 600.0, False),
                                                     (True, 1.0, False), (True, 60.0, True)])
def test_the_waiting_work_runs_only_while_sumo_still_runs(tmp_path, alive, period_s, warmed):
    """A prelaunched SUMO that has already ended leaves nothing to overlap: no warm-up (a period
    without crossings then loads no harvest kernel); one still running gets it, unless its period
    is under driver.WARM_UP_MIN_PERIOD_S (an empty period: the warm-up would be all cost)."""
    import types

    from sbeh_yield.traffic import prelaunch

    recv, send = multiprocessing.Pipe(duplex=False)
    send.send(("done", ({}, {}, {"vehicles_inserted": 0})))
    send.close()
    called = []
    reader = types.SimpleNamespace(poll=lambda **kw: None, count=0)
    session = types.SimpleNamespace(begin_s=3600.0, end_s=3600.0 + period_s)
    started = prelaunch.Started(_Child(alive), recv, tmp_path, {})
    out = driver._run_forked(session, reader, 0, None, lambda: called.append(True), started)
    assert out == ({}, {}, {"vehicles_inserted": 0})
    assert called == ([True] if warmed else [])
