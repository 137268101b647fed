"""libsumo stepping in a forked copy of the process (traffic/driver.py ``fork``): the same
traffic as stepping in this process, the waiting work really overlaps, a SUMO error is still
one InputError line, and a child that dies is a clear error, with no child left behind; the
batch's one choice of it (batch/run.py ``fork_sumo``)."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time

import pandas as pd
import pytest

from sbeh_yield.batch.engine import DaskEngine, LocalEngine, cores
from sbeh_yield.batch.run import FORK_MIN_PERIOD_S, fork_sumo
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.traffic import driver, layer
from traffic_fixtures import make_road


@pytest.fixture()
def road(tmp_path, monkeypatch):
    monkeypatch.setenv("SBEH_YIELD_CACHE", str(tmp_path / "cache"))
    # these tests ask for the fork themselves (fork_sumo=True), whatever idle thread earlier
    # tests (Dask, thread pools) left in this process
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
    forked = layer.run_traffic(road, 3, fork_sumo=True, while_waiting=lambda: None)
    plain = layer.run_traffic(road, 3)  # the default: SUMO steps here
    inline = layer.run_traffic(road, 3, fork_sumo=False, while_waiting=lambda: None)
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

    res = layer.run_traffic(road, 1, fork_sumo=True, while_waiting=wait)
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
        layer.run_traffic(load_scenario(road.dir), 1, fork_sumo=True, while_waiting=lambda: None)
    text = str(err.value)
    assert len(text.splitlines()) == 1 and "late.rou.xml" in text and "'nosuch'" in text, text
    assert multiprocessing.active_children() == []


def test_a_child_that_dies_is_a_clear_error(road):
    def kill_sumo():
        for kid in multiprocessing.active_children():
            os.kill(kid.pid, signal.SIGKILL)
        time.sleep(0.2)

    with pytest.raises(RuntimeError, match=r"SUMO process ended without a result \(exit code -9\)"):
        layer.run_traffic(road, 1, fork_sumo=True, while_waiting=kill_sumo)
    assert multiprocessing.active_children() == []


def test_no_fork_beside_another_thread():
    import threading

    stop = threading.Event()
    t = threading.Thread(target=stop.wait)
    t.start()
    try:
        assert not driver.fork_is_safe()
        assert not fork_sumo(LocalEngine(1), 1, 600.0)
    finally:
        stop.set()
        t.join()


@pytest.mark.parametrize("engine, units, period_s, forked", [
    (LocalEngine(1), 1, 600.0, True),  # one unit here, with work to overlap
    (LocalEngine(2), 1, 600.0, True),  # a single unit runs here whatever the pool size
    (LocalEngine(2), 4, 600.0, False),  # a pool's workers fill the cores
    (LocalEngine(1, in_process=False), 1, 600.0, False),  # a pool of one is still a pool
    (DaskEngine(), 1, 600.0, False),  # a cluster's workers
    (LocalEngine(1), 1, FORK_MIN_PERIOD_S - 1.0, False),  # mostly the network load: nothing to overlap
    (LocalEngine(1), 1, FORK_MIN_PERIOD_S, True)])
def test_the_batch_forks_sumo_only_where_a_unit_runs_here_with_work_to_overlap(engine, units, period_s, forked):
    assert fork_sumo(engine, units, period_s, fork_safe=lambda: True) is (forked and cores() >= 2)
    assert fork_sumo(engine, units, period_s, fork_safe=lambda: False) is False


def test_the_choice_reaches_every_unit(tmp_path, monkeypatch):
    """A pool's units step SUMO in their worker; a single unit here forks it (the manifests say)."""
    from sbeh_yield.batch.run import run_scenario
    from sbeh_yield.batch.store import UnitStore

    monkeypatch.setenv("SBEH_YIELD_CACHE", str(tmp_path / "cache"))
    folder = make_road(tmp_path / "road", vph=300, end_s=120, sim_end_s=120)

    def forked(store, **kw) -> list[bool]:
        res = run_scenario(folder, store=store, **kw)
        return [UnitStore(store).manifest(u.key)["stats"]["traffic"]["sumo_forked"] for u in res.units]

    assert forked(tmp_path / "pool", seeds=2, workers=2) == [False, False]
    if fork_sumo(LocalEngine(1), 1, 120.0):  # this process may fork (no idle thread left behind)
        assert forked(tmp_path / "here", seeds=1, workers=1) == [True]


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
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "numba at fork: False" in out.stdout and "numba after: True" in out.stdout, out.stdout
