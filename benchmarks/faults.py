"""What the safety checks cost: cache verification per ``prepare`` and the per-axle result check.

    python benchmarks/faults.py [--scenario campus|district] [--rows N] [--repeats N] [--json]

1. ``netprep.prepare`` on a fresh cache (netconvert runs) and then on the warm cache, where
   every use re-hashes each cached file against ``digests.json``; the warm time is what the
   verification adds to every unit (and once per day type when a batch is planned).
2. ``bounds.check_axle_results`` on ``--rows`` harvested axles (a real harvest of campus-like
   axles, tiled with distinct vehicle ids), beside the time ``harvest`` itself took per axle.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from sbeh_yield import bounds  # noqa: E402
from sbeh_yield.harvest import axles as hv  # noqa: E402
from sbeh_yield.inputs.design import load_design  # noqa: E402
from sbeh_yield.inputs.scenario import load_scenario  # noqa: E402
from sbeh_yield import cache
from sbeh_yield.traffic import netprep  # noqa: E402


def time_prepare(scenario: str, repeats: int) -> dict:
    sc = load_scenario(ROOT / "scenarios" / scenario)
    with tempfile.TemporaryDirectory(prefix="bench-faults-") as tmp:
        t0 = time.perf_counter()
        first = netprep.prepare(sc, Path(tmp))
        cold = time.perf_counter() - t0
        warm = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            netprep.prepare(sc, Path(tmp))
            warm.append(time.perf_counter() - t0)
        size = sum(f.stat().st_size for f in Path(tmp).rglob("*") if f.is_file())
        hashed = []
        for entry in (p for kind in cache.KINDS for p in (Path(tmp) / kind).glob("*")):
            t0 = time.perf_counter()
            assert cache.damage(entry) is None
            hashed.append(time.perf_counter() - t0)
    return {"scenario": scenario, "cold_s": cold, "warm_median_s": float(np.median(warm)),
            "verify_s": float(sum(hashed)), "cached_mb": size / 1e6, "digest": first.digest[:12]}


def time_result_check(rows: int, repeats: int) -> dict:
    rng = np.random.default_rng(1)
    n = 2000
    vehicles = np.repeat(np.arange(n // 2), 2)
    base = pd.DataFrame({"bump_id": rng.choice(["b1", "b2", "b3"], n), "vehicle_id": vehicles.astype(str),
                         "time_s": np.sort(rng.uniform(0, 3600, n)), "speed_mps": rng.uniform(1.5, 4.0, n),
                         "axle_model": np.tile(["car-front", "car-rear"], n // 2),
                         "axle_load_kg": rng.uniform(600, 900, n)})
    design = load_design()
    hv.harvest(base.iloc[:10], design)  # compile
    t0 = time.perf_counter()
    out = hv.harvest(base, design)
    harvest_s = time.perf_counter() - t0
    reps = -(-rows // n)
    big = pd.concat([out] * reps, ignore_index=True).iloc[:rows].copy()
    big["vehicle_id"] = big["vehicle_id"] + "/" + (np.arange(len(big)) // n).astype(str)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        bounds.check_axle_results(big, stroke_m=design.stroke_m)
        times.append(time.perf_counter() - t0)
    check_s = float(np.median(times))
    return {"rows": len(big), "check_median_s": check_s, "check_us_per_axle": 1e6 * check_s / len(big),
            "harvest_us_per_axle": 1e6 * harvest_s / n, "check_over_harvest": (check_s / len(big)) / (harvest_s / n)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="campus")
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    res = {"prepare": time_prepare(args.scenario, args.repeats), "result_check": time_result_check(args.rows, args.repeats)}
    if args.json:
        print(json.dumps(res))
        return
    p, c = res["prepare"], res["result_check"]
    print(f"prepare {p['scenario']}: cold {p['cold_s']:.2f} s, warm (verified) {p['warm_median_s'] * 1e3:.1f} ms, "
          f"of which hashing {p['verify_s'] * 1e3:.1f} ms for {p['cached_mb']:.2f} MB cached")
    print(f"check_axle_results: {c['rows']:,} rows in {c['check_median_s']:.3f} s = {c['check_us_per_axle']:.2f} us/axle; "
          f"harvest {c['harvest_us_per_axle']:.1f} us/axle (check = {100 * c['check_over_harvest']:.2f} % of it)")


if __name__ == "__main__":
    main()
