"""Kernel throughput on a realistic traffic mix, against the slow reference in the same run.

    python benchmarks/kernel.py [--copies N] [--sample N] [--tires point,enveloping] [--compile] [--json]

Takes a day of real traffic over the campus bumps from the traffic layer (SUMO), copied onto
many bumps, times ``harvest.harvest`` (all cores, numba compiled beforehand) for each tire
model, then runs a random sample of vehicles through both the kernel and ``tests/reference.py``
(scipy ``solve_ivp`` with events) and reports the throughput ratio and the largest energy error.
The top-level keys are the default model's (each axle model's own tire: enveloping for every
bundled vehicle); ``tires`` holds every model's numbers. Wall rates are best of ``--repeat``;
on a shared machine the per-CPU-second rates and the spread (min/median/max) say more.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from pathlib import Path

import numba
import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from sbeh_yield.harvest import axles as hv  # noqa: E402
from sbeh_yield.inputs.design import load_design  # noqa: E402
from sbeh_yield.inputs.vehicles import load_axle_model  # noqa: E402

def traffic_mix(copies: int, seed: int = 1, scenario: str = "campus") -> pd.DataFrame:
    """A day of real traffic from a bundled scenario's SUMO run, on ``copies`` x its bumps.

    Crossing speeds, classes, masses, axle spacings and headways are what the traffic layer
    produces at speed bumps; each copy is shifted in time by a few seconds and gets its own
    bump ids, so the streams are independent.
    """
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.traffic.layer import run_traffic

    axles = run_traffic(load_scenario(ROOT / "scenarios" / scenario), seed).axles
    rng = np.random.default_rng(seed)
    parts = []
    for c in range(copies):
        part = axles.copy()
        part["bump_id"] = part["bump_id"].astype(str) + f"-{c:03d}"
        part["vehicle_id"] = part["vehicle_id"].astype(str) + f"-{c:03d}"
        part["time_s"] = part["time_s"] + rng.uniform(0.0, 30.0)
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


class _Slow(Exception):
    pass


def _alarm(signum, frame):
    raise _Slow


def reference_energies(design, axles: pd.DataFrame, drive: str, tire: str | None = None, limit_s: float = 20.0):
    """Electrical energy per axle from the reference, one fresh bump per vehicle.

    Returns (kernel-row mask of the axles the reference finished, their energies, its wall time
    [s], vehicles skipped). A vehicle the reference cannot finish within ``limit_s`` (its
    event-exact integration can stall in long contact chatter) or gives up on is skipped and
    counted, not hidden.
    """
    from reference import reference_stream

    energies, keep, skipped = [], [], 0
    elapsed = 0.0
    old = signal.signal(signal.SIGALRM, _alarm)
    try:
        for _, veh in axles.groupby("bump_id", sort=False):
            arrivals = []
            for row in veh.itertuples():
                m = load_axle_model(row.axle_model)
                params = hv.model_params(m, [row.axle_load_kg], tire)[0]
                axle = {c: float(params[j]) for j, c in enumerate(hv.AXLE_PARAM_COLUMNS)}
                axle[hv.CONTACT_LENGTH_COLUMN] = float(params[-1])
                arrivals.append((row.time_s, row.speed_mps, axle))
            t0 = time.perf_counter()
            signal.setitimer(signal.ITIMER_REAL, limit_s)
            try:
                res = reference_stream(design, drive, arrivals)
            except (_Slow, RuntimeError):
                skipped += 1
                keep += [False] * len(arrivals)
                continue
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0.0)
                elapsed += time.perf_counter() - t0
            energies += [r["energy_j"] for r in res]
            keep += [True] * len(arrivals)
    finally:
        signal.signal(signal.SIGALRM, old)
    return np.array(keep), np.array(energies), elapsed, skipped


def measure(axles: pd.DataFrame, design, drive: str, tire: str | None, repeat: int, sample: int) -> dict:
    """Throughput and accuracy of the kernel with one tire model (None: each axle model's own)."""
    hv.harvest(axles.head(2000), design, drive, tire=tire)  # compile (or load the cache) outside the timing
    walls, cpus = [], []
    for _ in range(repeat):  # best of N: other processes on a shared machine only slow a run down
        t0, c0 = time.perf_counter(), time.process_time()
        full = hv.harvest(axles, design, drive, tire=tire)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    kernel_s, cpu_s = min(walls), min(cpus)
    rate = len(axles) / kernel_s

    # self-convergence on real streams (state carried axle to axle): the first copy's bumps again
    # at a 15x finer step, where the RK4 and event-location errors are ~1e-5 of this one's
    first = axles[axles["bump_id"].str.endswith("-000")]
    coarse = full.loc[first.index, "energy_j"].to_numpy()
    fine = hv.harvest(first, design, drive, step_per_omega=0.02, tire=tire)["energy_j"].to_numpy()
    rel_fine = np.abs(coarse - fine) / np.maximum(np.abs(fine), 1e-3)

    rng = np.random.default_rng(3)
    picked = rng.choice(axles["vehicle_id"].unique(), size=sample, replace=False)
    sample = axles[axles["vehicle_id"].isin(picked)].copy()
    # each sampled vehicle's crossing of each bump on a fresh bump of its own
    sample["bump_id"] = sample["vehicle_id"] + "@" + sample["bump_id"] + "/" + sample["lane_index"].astype(str)
    sample = sample.drop(columns="lane_index")
    sample = sample.sort_values(["bump_id", "time_s"], kind="stable")
    kern = hv.harvest(sample, design, drive, tire=tire)["energy_j"].to_numpy()
    keep, ref, ref_s, skipped = reference_energies(design, sample, drive, tire)
    kern = kern[keep]
    rel = np.abs(kern - ref) / np.maximum(np.abs(ref), 1e-3)
    ref_rate = len(ref) / ref_s if len(ref) else float("nan")  # nan: the reference finished no sampled vehicle
    return {
        "axle_crossings_per_s": rate,
        "speedup_vs_reference": rate / ref_rate,
        "max_energy_rel_error": float(rel.max()) if len(rel) else float("nan"),
        "mean_energy_rel_error": float(rel.mean()) if len(rel) else float("nan"),
        "max_energy_rel_error_vs_fine_step": float(rel_fine.max()),
        "total_energy_rel_error_vs_fine_step": float(abs(coarse.sum() - fine.sum()) / fine.sum()),
        "fine_step_axles": int(len(first)),
        "axles": int(len(axles)),
        "kernel_wall_s": kernel_s,
        "kernel_wall_s_min_median_max": [min(walls), float(np.median(walls)), max(walls)],
        "axle_crossings_per_cpu_s": len(axles) / cpu_s,
        "kernel_cpu_s_min_median_max": [min(cpus), float(np.median(cpus)), max(cpus)],
        "threads": numba.get_num_threads(),
        "reference_axles": int(len(ref)),
        "reference_vehicles_skipped": int(skipped),
        "reference_axle_crossings_per_s": ref_rate,
        "mean_energy_j": float(full["energy_j"].mean()),
        "drive": drive,
        "step_per_omega": hv.DEFAULT_STEP_PER_OMEGA,
    }


#: A fresh process with an empty numba cache: its first harvest with each tire compiles the kernel.
COMPILE_PROBE = """import json, sys, time
import pandas as pd
from sbeh_yield.harvest import axles as hv
from sbeh_yield.inputs.design import load_design
axles = pd.read_parquet(sys.argv[1])
design = load_design("paper-prototype")
out = {}
for tire in sys.argv[2].split(","):
    t0 = time.perf_counter()
    hv.harvest(axles, design, sys.argv[3], tire=tire)
    out[tire] = round(time.perf_counter() - t0, 2)
print(json.dumps(out))
"""


def first_compile(axles: pd.DataFrame, tires: list[str], drive: str) -> dict:
    """Wall time [s] of the first harvest per tire model on an empty numba cache (the kernel's
    compile, once per machine), and the process's peak memory [MB]."""
    import os
    import subprocess
    import tempfile

    with tempfile.TemporaryDirectory(prefix="sbeh-bench-compile-") as tmp:
        path = Path(tmp) / "axles.parquet"
        axles.head(200).to_parquet(path)
        env = dict(os.environ, NUMBA_CACHE_DIR=str(Path(tmp) / "numba"),
                   PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
        proc = subprocess.Popen([sys.executable, "-c", COMPILE_PROBE, str(path), ",".join(tires), drive],
                                stdout=subprocess.PIPE, env=env)
        out = proc.stdout.read()
        _, status, usage = os.wait4(proc.pid, 0)  # this child's own peak, not earlier children's
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit("the compile probe failed")
    return {"first_harvest_s": json.loads(out), "peak_rss_mb": round(usage.ru_maxrss / 1024)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--copies", type=int, default=60, help="copies of the campus day's bump streams")
    ap.add_argument("--sample", type=int, default=30, help="vehicles checked against the reference")
    ap.add_argument("--drive", choices=hv.DRIVES, default="mmr")
    ap.add_argument("--repeat", type=int, default=3, help="timed kernel runs (the fastest counts)")
    ap.add_argument("--tires", default="point,enveloping", help="tire models measured besides the default")
    ap.add_argument("--compile", action="store_true",
                    help="also time the kernel's first compile per tire model (a fresh process, empty numba cache)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)

    design = load_design("paper-prototype")
    axles = traffic_mix(args.copies)
    axles = axles[["bump_id", "lane_index", "vehicle_id", "time_s", "speed_mps", "axle_model", "axle_load_kg"]]
    tires = {t: measure(axles, design, args.drive, t, args.repeat, args.sample)
             for t in args.tires.split(",") if t}
    # the default: every axle model's own tire (all bundled vehicles: enveloping)
    default = tires.get("enveloping") or measure(axles, design, args.drive, None, args.repeat, args.sample)
    result = dict(default, default_tire="each axle model's own (enveloping for every bundled vehicle)", tires=tires)
    if args.compile:
        result["first_compile"] = first_compile(axles, [t for t in args.tires.split(",") if t], args.drive)
    if args.json:
        print(json.dumps(result))
        return 0
    for name, r in tires.items():
        rate, kernel_s, cpu_s = r["axle_crossings_per_s"], r["kernel_wall_s"], r["kernel_cpu_s_min_median_max"][0]
        n, ref_rate = r["axles"], r["reference_axle_crossings_per_s"]
        print(f"-- {name} tire")
        print(f"kernel:    {rate:12,.0f} axle crossings/s  ({n:,} axles in {kernel_s:.2f} s, "
              f"{r['threads']} threads; {n / cpu_s:,.0f} per CPU second; wall min/median/max "
              f"{'/'.join(f'{x:.2f}' for x in r['kernel_wall_s_min_median_max'])} s)")
        print(f"reference: {ref_rate:12,.1f} axle crossings/s  ({r['reference_axles']} axles; "
              f"{r['reference_vehicles_skipped']} vehicle(s) it could not finish skipped)")
        print(f"speed-up:  {rate / ref_rate:12,.0f} x")
        print(f"energy error vs reference: max {r['max_energy_rel_error']:.2%}, mean {r['mean_energy_rel_error']:.3%}")
        print(f"energy error vs step 0.02 on {r['fine_step_axles']:,} axles in streams: max "
              f"{r['max_energy_rel_error_vs_fine_step']:.2%}, total {r['total_energy_rel_error_vs_fine_step']:.4%}")
    if args.compile:
        fc = result["first_compile"]
        print(f"first compile (empty numba cache): {fc['first_harvest_s']} s, peak {fc['peak_rss_mb']} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
