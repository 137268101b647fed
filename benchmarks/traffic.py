"""Benchmark: the traffic layer against the plain ``sumo`` binary on the same prepared network.

    python benchmarks/traffic.py [--scenario scenarios/district] [--json] [--repeat 7]
                                 [--instructions 1h 24h]

For a one-hour period (the morning peak, 07:00-08:00, from an empty network) and a full
day, it runs (a) ``sumo`` on the prepared network (bumps split in, no detectors, no Python)
(b) the same ``sumo`` writing the instant loops the traffic layer uses (what SUMO's own
detector output costs, ``detector_output_ratio``), (b') libsumo alone writing them (start, one
``simulationStep`` to the end, close: what an in-process layer cannot beat,
``overhead_ratio_vs_libsumo_with_detectors``) and (c) ``sbeh_yield.traffic.layer.run_traffic``
(libsumo in process, the instant loops, parsing, per-axle times, masses), each in a fresh
process, interleaved, and reports the ratio of the fastest wall times and each process's peak
resident memory (``ru_maxrss`` of the child); ``*_median_paired`` is the median, over the rounds, of the ratio within a round (a
check on the fastest-of ratio when the machine's speed drifts). The network preparation is
cached before timing. Target: ``overhead_ratio`` <= 1.10 and the day's peak memory no more
than the hour's. Wall times on a shared machine are noisy; ``cpu_ratio`` compares CPU times
and ``--instructions`` adds the ratio of instructions executed (valgrind callgrind), which
load cannot disturb.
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
PERIODS = {"1h": (7 * 3600.0, 8 * 3600.0), "24h": (0.0, 86400.0)}


def _child_traffic(scenario: str, begin: float, end: float, seed: int, run: bool = True) -> None:
    """Run the traffic layer once and print its wall time (imports excluded) as JSON."""
    import libsumo  # noqa: F401  (imports are a one-off cost of the process, not of a run)

    from sbeh_yield.traffic import netprep
    from sbeh_yield.inputs import vehicles
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.traffic.layer import run_traffic

    sc = load_scenario(scenario)
    if not run:  # the baseline of an instruction count: everything but the run
        netprep.prepare(sc)
        vehicles.load_vehicle_classes()
        print(json.dumps({"wall_s": 0.0}))
        return
    t0, c0 = time.perf_counter(), time.process_time()
    res = run_traffic(sc, seed, begin_s=begin, end_s=end)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(json.dumps({"wall_s": wall, "cpu_s": cpu, "crossings": len(res.crossings), "axles": len(res.axles),
                      "vehicles_inserted": res.vehicles_inserted}))


def _child_libsumo(scenario: str, begin: float, end: float, seed: int, detectors: str) -> None:
    """libsumo alone writing the same instant loops (no sbeh-yield code in the timing): print
    its wall time as JSON. What the traffic layer cannot be faster than."""
    import libsumo

    from sbeh_yield.traffic import netprep
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.traffic.layer import sumo_args

    sc = load_scenario(scenario)
    args = sumo_args(sc, netprep.prepare(sc), seed, begin, end, (Path(detectors),))
    netprep.sumo_home()  # as the traffic layer does
    t0 = time.perf_counter()
    libsumo.start(args)
    libsumo.simulationStep(end)
    libsumo.close()
    print(json.dumps({"wall_s": time.perf_counter() - t0}))


def _run_measured(cmd: list[str]) -> tuple[float, float, str, float]:
    """Wall time [s], peak RSS [MB], stdout and CPU time [s] of one child process."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out = proc.stdout.read()
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"benchmark child failed ({' '.join(cmd[:3])}...):\n{err[-2000:]}")
    return wall, usage.ru_maxrss / 1024.0, out, usage.ru_utime + usage.ru_stime


def _child_json(cmd: list[str]) -> tuple[dict, float]:
    """The JSON object a benchmark child prints last, and the child's peak RSS [MB]."""
    _, rss, out, _ = _run_measured(cmd)
    return json.loads(out.strip().splitlines()[-1]), rss


def _instructions(cmd: list[str]) -> tuple[int, int]:
    """Instructions executed by ``cmd`` under valgrind's callgrind (deterministic, load-proof):
    by the process itself and by its forked children, summed."""
    import re
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        res = subprocess.run(["valgrind", "--tool=callgrind",
                              f"--callgrind-out-file={tmp}/cg.%p", *cmd],
                             capture_output=True, text=True)
    found = re.findall(r"==(\d+)== Collected : (\d+)", res.stderr)
    first = re.search(r"==(\d+)==", res.stderr)
    if res.returncode != 0 or not found or first is None:
        sys.exit(f"valgrind failed: {res.stderr[-1000:]}")
    own = sum(int(n) for pid, n in found if pid == first.group(1))
    return own, sum(int(n) for pid, n in found if pid != first.group(1))


def instruction_ratio(scenario: str, seed: int, begin: float, end: float, sumo_cmd,
                      det_cmd) -> dict:
    """Instructions of the traffic layer's run (a child minus its import-and-load baseline)
    over those of the plain ``sumo`` binary for the same period, and of the binary writing the
    same instant loops (``detector_instruction_ratio``)."""
    child = [sys.executable, __file__, "--child", scenario, str(begin), str(end), str(seed)]
    ours = _instructions(child)[0]
    ours -= _instructions([*child, "--no-run"])[0]
    plain = _instructions(sumo_cmd)[0]
    with_det = _instructions(det_cmd)[0]
    return {"traffic_instructions": ours, "sumo_instructions": plain,
            "sumo_with_detectors_instructions": with_det,
            "instruction_ratio": round(ours / plain, 3),
            "detector_instruction_ratio": round(with_det / plain, 3)}


def bench(scenario: str, seed: int, repeat: int, instructions: tuple[str, ...] = ()) -> dict:
    from sbeh_yield.traffic import netprep
    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.traffic.layer import write_detectors

    sc = load_scenario(scenario)
    prepared = netprep.prepare(sc)  # warm the cache outside the timings
    result = {"scenario": sc.name, "seed": seed, "repeat": repeat, "periods": {}}
    with tempfile.TemporaryDirectory(prefix="sbeh-bench-") as scratch:
        # the same instant loops the traffic layer puts in, written by the plain binary
        detectors = write_detectors(prepared.detectors, Path(scratch) / "detectors.add.xml",
                                    Path(scratch) / "instant.xml")
        for name, (begin, end) in PERIODS.items():
            result["periods"][name] = _bench_period(sc, prepared, scenario, seed, repeat,
                                                    begin, end, detectors,
                                                    name in instructions)
    result["overhead_ratio"] = {k: v["overhead_ratio"] for k, v in result["periods"].items()}
    result["peak_rss_mb"] = {k: v["peak_rss_mb"] for k, v in result["periods"].items()}
    return result


def _bench_period(sc, prepared, scenario: str, seed: int, repeat: int, begin: float,
                  end: float, detectors: Path, instructions: bool) -> dict:
    """One period: the three commands interleaved ``repeat`` times; the fastest of each."""
    from sbeh_yield.traffic import netprep
    from sbeh_yield.traffic.layer import sumo_args

    # sumo's own wall time includes loading the network and routes, as does ours
    sumo_cmd = [netprep.sumo_binary("sumo"), *sumo_args(sc, prepared, seed, begin, end)[1:]]
    det_cmd = [sumo_cmd[0], *sumo_args(sc, prepared, seed, begin, end, (detectors,))[1:]]
    lib_cmd = [sys.executable, __file__, "--child-libsumo", scenario, str(begin), str(end),
               str(seed), str(detectors)]
    sumo_runs, det_runs, lib_runs, runs = [], [], [], []
    for _ in range(repeat):  # interleaved, so background load hits all alike
        w_s, rss_s, _, cpu_s = _run_measured(sumo_cmd)
        sumo_runs.append((w_s, rss_s, cpu_s))
        det_runs.append(_run_measured(det_cmd)[0])
        lib_runs.append(_child_json(lib_cmd)[0]["wall_s"])
        info, rss = _child_json([sys.executable, __file__, "--child", scenario, str(begin),
                                 str(end), str(seed)])
        runs.append((info["wall_s"], rss, info))
    t_sumo, rss_sumo, cpu_sumo = min(sumo_runs)
    cpu_sumo = min(r[2] for r in sumo_runs)
    cpu_ours = min(r[2]["cpu_s"] for r in runs)
    t_ours, rss_ours, info = min(runs, key=lambda r: r[0])
    t_det, t_lib = min(det_runs), min(lib_runs)
    # the median of the ratios within a round: robust to drift in the machine's speed
    paired = statistics.median(r[0] / s[0] for r, s in zip(runs, sumo_runs))
    paired_det = statistics.median(d / s[0] for d, s in zip(det_runs, sumo_runs))
    period = {
        "begin_s": begin, "end_s": end, "sumo_wall_s": round(t_sumo, 3),
        "traffic_wall_s": round(t_ours, 3), "overhead_ratio": round(t_ours / t_sumo, 3),
        "overhead_ratio_median_paired": round(paired, 3),
        "sumo_cpu_s": round(cpu_sumo, 3), "traffic_cpu_s": round(cpu_ours, 3),
        "cpu_ratio": round(cpu_ours / cpu_sumo, 3),
        "sumo_with_detectors_wall_s": round(t_det, 3),
        "detector_output_ratio": round(t_det / t_sumo, 3),
        "detector_output_ratio_median_paired": round(paired_det, 3),
        "overhead_ratio_vs_sumo_with_detectors": round(t_ours / t_det, 3),
        "libsumo_with_detectors_wall_s": round(t_lib, 3),
        "overhead_ratio_vs_libsumo_with_detectors": round(t_ours / t_lib, 3),
        "peak_rss_mb": round(rss_ours, 1), "sumo_peak_rss_mb": round(rss_sumo, 1),
        "crossings": info["crossings"], "axles": info["axles"],
        "vehicles_inserted": info["vehicles_inserted"]}
    if instructions:
        period.update(instruction_ratio(scenario, seed, begin, end, sumo_cmd, det_cmd))
    return period


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--child-libsumo":
        _child_libsumo(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]),
                       sys.argv[6])
        return
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        _child_traffic(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]),
                       run="--no-run" not in sys.argv)
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "district"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=7,
                    help="runs per case, interleaved; the fastest counts (this VM's wall times "
                    "vary by 20-40 %% from run to run: 2 runs were not enough)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--instructions", nargs="*", choices=list(PERIODS), default=(),
                    metavar="PERIOD", help="also count instructions with valgrind for these "
                    "periods (1h takes about a minute, 24h about 15): a ratio that a busy "
                    "machine cannot disturb")
    args = ap.parse_args()
    res = bench(args.scenario, args.seed, args.repeat, tuple(args.instructions))
    if args.json:
        print(json.dumps(res))
        return
    print(f"scenario {res['scenario']} (seed {res['seed']}, best of {res['repeat']})")
    for name, p in res["periods"].items():
        print(f"  {name:>4}: sumo {p['sumo_wall_s']:7.2f} s, traffic layer "
              f"{p['traffic_wall_s']:7.2f} s, ratio {p['overhead_ratio']:.3f} (median of the "
              f"rounds' ratios {p['overhead_ratio_median_paired']:.3f}; CPU "
              f"{p['cpu_ratio']:.3f}); sumo writing the same instant loops "
              f"{p['sumo_with_detectors_wall_s']:.2f} s (ratio "
              f"{p['detector_output_ratio']:.3f}, median "
              f"{p['detector_output_ratio_median_paired']:.3f}; "
              f"traffic layer over it {p['overhead_ratio_vs_sumo_with_detectors']:.3f}); libsumo "
              f"alone writing them {p['libsumo_with_detectors_wall_s']:.2f} s (traffic layer "
              f"over it {p['overhead_ratio_vs_libsumo_with_detectors']:.3f}); peak RSS "
              f"{p['peak_rss_mb']:.0f} MB (sumo {p['sumo_peak_rss_mb']:.0f} MB); "
              f"{p['crossings']} crossings")
        if "instruction_ratio" in p:
            print(f"        instructions: ratio {p['instruction_ratio']:.3f} (sumo writing the "
                  f"loops {p['detector_instruction_ratio']:.3f}) "
                  f"({p['traffic_instructions']:.3e} vs sumo {p['sumo_instructions']:.3e})")


if __name__ == "__main__":
    main()
