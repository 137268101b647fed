"""Benchmark: ``sbeh-yield run`` end to end on real SUMO scenarios against plain ``sumo``.

    python benchmarks/real.py [--json] [--repeat 1] [--scenarios tavf-hamburg bs3d cross]

For each real scenario of ``tests/test_real_scenarios.py`` (``tests/real_fixtures.py``: the
SUMO files copied into a scratch folder with the bump file of ``tests/data/real``), one seed:

- ``run_wall_s``: ``sbeh-yield run <scenario> --no-plots --quiet`` in a fresh process (imports,
  scenario loading, the SUMO run with the detectors, parsing, harvest, budgets, sizing, the
  Parquet reports) after one run of the same command beforehand (the network preparation is
  cached, numba's cache filled and the package's bytecode written as Python does by default);
- ``sumo_wall_s``: the ``sumo`` binary on the same prepared network, routes and period (the
  traffic layer's own command line without the detectors);
- ``end_to_end_ratio`` = run / sumo (target <= 1.25), and the same for CPU time
  (``cpu_ratio``: user + system time of the child, which other load on the machine disturbs
  less than wall time);
- ``fixed_s``: the same ``sbeh-yield run`` on an empty period (``--end-s 1``) minus ``sumo``
  on that period (its network and route loading, which plain SUMO pays too): what a run costs
  beyond SUMO whatever the traffic (target <= 1.0 s); ``fixed_raw_s`` without the subtraction;
- ``dependency_floor_s``: a fresh Python importing what every run needs (pandas and pyarrow's
  Parquet writer) and exiting as the program does (without the interpreter's final
  collections), measured in the same rounds; ``fixed_beyond_floor_s`` = ``fixed_s`` - that: the
  fixed cost of sbeh-yield's own code. numba is not in it: only a period with axles loads it
  (the harvest kernel, while SUMO runs), the storage model of the sizing is numpy.

The commands are interleaved ``--repeat`` times (each round alternates which of the pair runs
first). This VM's speed drifts by 10-40 % over minutes, so the ratios are **paired**: each
round's run against the ``sumo`` run beside it, and the median of the rounds' ratios counts
(``end_to_end_ratio``, ``fixed_s``; each round's in ``rounds``); ``end_to_end_ratio_best`` is
the fastest run against the fastest ``sumo`` (the figure before paired rounds).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

#: Simulated period [s] per scenario (from 0; the scenarios start from an empty network):
#: tavf-hamburg over the period of its own run_simulation.sumocfg (0-1200 s); the game
#: scenarios' configurations stop at 180 s (a game round), their demand runs an hour.
PERIODS = {"tavf-hamburg": 1200.0, "bs3d": 3600.0, "cross": 3600.0}
EMPTY_END_S = 1.0


def _measured(cmd: list[str], env: dict) -> tuple[float, float]:
    """Wall and CPU time [s] (user + system) of one child process; exits if it fails."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"benchmark child failed ({' '.join(cmd[:4])}...):\n{err[-2000:].decode()}")
    return wall, usage.ru_utime + usage.ru_stime


#: What every run imports, and the program's exit (no final collections).
FLOOR_MODULE = """import gc

import pandas
import pyarrow.parquet

gc.freeze()  # as the sbeh-yield program does before it exits (no final collections)
"""


def _floor_command(tmp: Path) -> list[str]:
    """The dependency floor: a fresh Python importing pandas and pyarrow.parquet."""
    mod = tmp / "sbeh_floor_probe.py"
    mod.write_text(FLOOR_MODULE)
    cmd = [sys.executable, str(mod)]
    subprocess.run(cmd, check=True)  # once beforehand, as the timed runs are warmed
    return cmd


def _commands(folder: Path, out: Path, end_s: float, seed: int) -> tuple[list, list]:
    """``sbeh-yield run`` and plain ``sumo`` for ``[0, end_s)``."""
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.traffic import netprep
    from sbeh_yield.traffic.layer import sumo_args

    sc = load_scenario(folder)
    prepared = netprep.prepare(sc)  # cached: the timed run finds it
    sumo = [netprep.sumo_binary("sumo"), *sumo_args(sc, prepared, seed, 0.0, end_s)[1:],
            "--log", str(out.parent / "sumo.log")]
    run = [sys.executable, "-m", "sbeh_yield.cli.main", "run", str(folder), "--out", str(out),
           "--no-plots", "--quiet", "--seeds", "1", "--end-s", repr(end_s)]
    return run, sumo


def bench_scenario(name: str, repeat: int, seed: int = 1) -> dict:
    from real_fixtures import build

    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    # Python's own bytecode cache, as on a user's machine (and as pip compiles an installed
    # package): some sandboxes set PYTHONDONTWRITEBYTECODE, which makes every timed run
    # compile the package's sources again (~0.1 s of imports on the 2-core VM)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    with tempfile.TemporaryDirectory(prefix="sbeh-bench-real-") as tmp:
        tmp = Path(tmp)
        env["SBEH_YIELD_CACHE"] = str(tmp / "cache")
        folder = build(name, tmp / name, end_s=PERIODS[name])
        runs = {"run": [], "sumo": [], "empty_run": [], "empty_sumo": [], "floor": []}
        floor = _floor_command(tmp)
        for i in range(repeat):
            for key, end_s in (("", PERIODS[name]), ("empty_", EMPTY_END_S)):
                out = tmp / f"out{i}{key}"
                run, sumo = _commands(folder, out, end_s, seed)
                if i == 0:
                    _measured(run, env)  # warm: network preparation, numba's cache
                    subprocess.run(["rm", "-rf", str(out)])
                pair = (("run", run), ("sumo", sumo))
                for what, cmd in (pair if i % 2 == 0 else pair[::-1]):
                    runs[f"{key}{what}"].append(_measured(cmd, env))
            runs["floor"].append(_measured(floor, env))
    best = {k: (min(w for w, _ in v), min(c for _, c in v)) for k, v in runs.items()}
    (rw, rc), (sw, scpu) = best["run"], best["sumo"]
    (ew, ec), (esw, escpu) = best["empty_run"], best["empty_sumo"]
    floor_w = best["floor"][0]
    rounds = [{"run_wall_s": round(r[0], 3), "sumo_wall_s": round(s[0], 3),
               "end_to_end_ratio": round(r[0] / s[0], 3), "cpu_ratio": round(r[1] / s[1], 3),
               "fixed_s": round(er[0] - es[0], 3), "dependency_floor_s": round(f[0], 3)}
              for r, s, er, es, f in zip(runs["run"], runs["sumo"], runs["empty_run"],
                                         runs["empty_sumo"], runs["floor"])]
    fixed = statistics.median(x["fixed_s"] for x in rounds)
    return {"period_s": PERIODS[name], "seed": seed, "run_wall_s": round(rw, 3),
            "sumo_wall_s": round(sw, 3),
            "end_to_end_ratio": round(statistics.median(x["end_to_end_ratio"] for x in rounds), 3),
            "end_to_end_ratio_best": round(rw / sw, 3),
            "run_cpu_s": round(rc, 3), "sumo_cpu_s": round(scpu, 3),
            "cpu_ratio": round(statistics.median(x["cpu_ratio"] for x in rounds), 3),
            "fixed_s": round(fixed, 3),
            "fixed_cpu_s": round(ec - escpu, 3), "fixed_raw_s": round(ew, 3),
            "empty_sumo_wall_s": round(esw, 3), "dependency_floor_s": round(floor_w, 3),
            "fixed_beyond_floor_s": round(fixed - floor_w, 3), "rounds": rounds}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="*", default=list(PERIODS), choices=list(PERIODS))
    ap.add_argument("--repeat", type=int, default=1, help="rounds, interleaved; fastest counts")
    ap.add_argument("--period-s", type=float, default=None,
                    help="simulate [0, PERIOD_S) in every scenario instead of its own period")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args()
    from real_fixtures import SHARED_REAL

    res = {"repeat": args.repeat, "scenarios": {}, "load_average": os.getloadavg()[0]}
    for name in args.scenarios:
        if name == "tavf-hamburg" and not (SHARED_REAL / name).is_dir():
            res["scenarios"][name] = {"skipped": f"{SHARED_REAL / name} not found"}
            continue
        if args.period_s is not None:
            PERIODS[name] = args.period_s
        res["scenarios"][name] = bench_scenario(name, args.repeat)
    res["load_average_after"] = os.getloadavg()[0]
    if args.json:
        print(json.dumps(res))
        return
    for name, r in res["scenarios"].items():
        if "skipped" in r:
            print(f"{name}: skipped ({r['skipped']})")
            continue
        print(f"{name} ({r['period_s']:g} s): sbeh-yield run {r['run_wall_s']:.2f} s, sumo "
              f"{r['sumo_wall_s']:.2f} s, ratio {r['end_to_end_ratio']:.3f} (CPU "
              f"{r['cpu_ratio']:.3f}); fixed cost {r['fixed_s']:.2f} s (CPU "
              f"{r['fixed_cpu_s']:.2f} s; raw {r['fixed_raw_s']:.2f} s; dependency floor "
              f"{r['dependency_floor_s']:.2f} s, beyond it {r['fixed_beyond_floor_s']:.2f} s)")


if __name__ == "__main__":
    main()
