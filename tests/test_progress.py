"""Progress and logs: one bar with total and ETA, simulated time passed back from pool and Dask
workers while units run, -v step lines with their time, warnings one line each and -q silent."""

from __future__ import annotations

import io
import os
import threading

import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.paths import data_dir, repo_dir
from sbeh_yield.output.progress import BatchProgress

CAMPUS = repo_dir() / "scenarios" / "campus"
SAMPLE = data_dir() / "counts" / "sample_counts.csv"
BEGIN, END = 25200.0, 26400.0  # 20 simulated minutes: SUMO reports at 600 s and at the end


class _Unit:
    def __init__(self, key, begin_s=0.0, end_s=3600.0):
        self.key, self.begin_s, self.end_s = key, begin_s, end_s


def test_the_bar_has_a_total_and_an_eta():
    out = io.StringIO()
    a, b = _Unit("a"), _Unit("b", 3600.0, 9000.0)
    bar = BatchProgress([a, b], total_units=3, show=True, file=out)
    bar(a, 1800.0, 10)  # half of a
    bar(b, 5400.0, 3)   # a third of b
    assert bar.simulated_h == pytest.approx(0.5 + 0.5)
    bar(a, 900.0, 5)    # never backwards
    bar.unit_done(a, {"crossings": 12})
    assert bar.simulated_h == pytest.approx(1.5)
    bar(_Unit("other"), 100.0, 1)  # not of this batch: ignored
    bar.close()
    text = out.getvalue().replace("\r", "\n")
    assert "/2.50 simulated h" in text  # the total: 1 h + 1.5 h
    assert "<" in text and "units 2/3, 1 found in the store" in text  # elapsed<remaining, and the count
    assert "15 crossing" in text  # (the line is cut at the bar's width)


def test_no_bar_off_a_terminal():
    out = io.StringIO()
    with BatchProgress([_Unit("a")], file=out) as bar:  # show=None: a StringIO is no terminal
        bar(_Unit("a"), 1800.0, 1)
    assert out.getvalue() == "" and bar.simulated_h == pytest.approx(0.5)


@pytest.mark.parametrize("engine", ["local", "dask"])
def test_workers_pass_simulated_time_back_while_they_run(engine, tmp_path):
    """Pool and Dask workers report each unit's simulated time to this process before the unit ends."""
    pytest.importorskip("distributed") if engine == "dask" else None
    from sbeh_yield.batch.run import run_scenario

    calls = []

    def progress(unit, sim_time_s, crossings):
        calls.append((unit.key, unit.seed, sim_time_s, os.getpid(), threading.current_thread() is
                      threading.main_thread()))

    result = run_scenario(CAMPUS, seeds=2, begin_s=BEGIN, end_s=END, engine=engine, workers=2, progress=progress,
                          store=tmp_path / "store")
    from sbeh_yield.batch.store import UnitStore

    store = UnitStore(tmp_path / "store")
    assert all(store.manifest(u.key)["stats"]["pid"] != os.getpid() for u in result.units)  # ran in workers
    keys = {u.key for u in result.units}
    assert {k for k, *_ in calls} == keys  # every unit reported ...
    assert all(p == os.getpid() for *_, p, _ in calls)  # ... to this process
    assert any(BEGIN < t < END for _, _, t, _, _ in calls)  # ... while it ran (before its end)
    assert not any(main_thread for *_, main_thread in calls)  # from the relay / the client's thread


def test_verbose_logs_each_step_with_its_time(tmp_path, capsys):
    assert main(["counts", str(SAMPLE), "--out", str(tmp_path), "--no-plots", "-v"]) == 0
    err = capsys.readouterr().err.splitlines()
    steps = [line for line in err if line.startswith("sbeh-yield [")]
    assert any("harvested" in line and line.endswith(" s") for line in steps)
    assert any(line.split("] ", 1)[1].startswith("reports written: ") for line in steps)
    assert main(["counts", str(SAMPLE), "--out", str(tmp_path), "--no-plots"]) == 0
    assert not [line for line in capsys.readouterr().err.splitlines() if "reports written" in line]


def test_warnings_are_one_line_and_quiet_silences_them(tmp_path, capsys):
    args = ["counts", str(SAMPLE), "--no-plots", "--crossing-speed-kmh", "60"]  # 60 km/h over a bump: unusual
    assert main(args + ["--out", str(tmp_path / "a")]) == 0
    err = capsys.readouterr().err.splitlines()
    lines = [line for line in err if "PlausibilityWarning" in line]
    assert lines and all(line.startswith("sbeh-yield [") for line in lines)
    assert not any("warnings.warn" in line or line.startswith("  ") for line in err)  # no source lines
    assert main(args + ["--out", str(tmp_path / "b"), "-q"]) == 0
    assert "PlausibilityWarning" not in capsys.readouterr().err
    import warnings

    assert warnings.showwarning.__module__ == "warnings"  # main undid the capture
