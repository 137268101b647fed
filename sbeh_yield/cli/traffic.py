"""``sbeh-yield traffic``: run a scenario through SUMO and write its crossings and axles."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from sbeh_yield.cli.options import add_period, check_non_negative
from sbeh_yield.inputs.validate import check_seed


def register(sub) -> None:
    p = sub.add_parser("traffic", help="simulate a scenario's traffic; write crossings and axles",
                       description="Run a scenario folder through SUMO (libsumo) with its speed "
                                   "bumps and write crossings.parquet and axles.parquet.")
    p.add_argument("scenario", metavar="SCENARIO_DIR", help="scenario folder (or its scenario.toml)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--seed", type=int, default=None,
                   help="SUMO and mass-draw seed (default: the scenario's first seed)")
    add_period(p)
    p.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    p.set_defaults(func=run)


def run(args) -> int:

    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.output.reports import check_out, write_tables
    from sbeh_yield.traffic.layer import run_traffic

    sc = load_scenario(args.scenario)
    seed = check_seed(sc.seeds[0] if args.seed is None else args.seed, field="--seed")
    check_out(args.out, ["crossings.parquet", "axles.parquet", "sumo.log"], source=args.scenario)
    check_non_negative(args)
    span = (args.end_s or sc.end_s) - (args.begin_s or sc.begin_s)

    def progress(t: float, n: int) -> None:
        if not args.quiet:
            done = 100.0 * (t - (args.begin_s or sc.begin_s)) / span if span > 0 else 100.0
            print(f"\rsimulated {t / 3600:6.2f} h ({done:5.1f} %), {n} crossings",
                  end="", file=sys.stderr, flush=True)

    res = run_traffic(sc, seed, progress=progress, begin_s=args.begin_s, end_s=args.end_s)
    if not args.quiet:
        print(file=sys.stderr)
    prov = {"scenario": sc.name, "scenario_dir": str(sc.dir), "seed": seed,
            "begin_s": res.begin_s, "end_s": res.end_s, "network_key": res.prepared_key,
            "config_hash": _inputs_hash(sc, seed, res.begin_s, res.end_s), "vehicles_inserted": res.vehicles_inserted}
    out = Path(args.out)
    prov["traffic"] = {k: v for k, v in res.stats.items() if isinstance(v, (int, float))}
    log = getattr(res, "sumo_log", None)
    write_tables({"crossings": res.crossings, "axles": res.axles}, out, provenance=prov, quiet=args.quiet,
                 logs={"sumo.log": log.text if log is not None else ""})
    summary = {"scenario": sc.name, "seed": seed, "crossings": len(res.crossings),
               "axles": len(res.axles), "vehicles_inserted": res.vehicles_inserted,
               "teleports": res.teleports, "wall_s": round(res.wall_s, 3),
               "out": str(out)}
    if args.json:
        print(json.dumps(summary))
    elif not args.quiet:
        print(f"{summary['crossings']} crossings, {summary['axles']} axles of "
              f"{summary['vehicles_inserted']} vehicles in {summary['wall_s']:.1f} s -> {out}",
              file=sys.stderr)
    return 0


def _inputs_hash(scenario, seed: int, begin_s: float, end_s: float) -> str:
    """SHA-256 over every file the traffic run reads (SUMO inputs, bumps, vehicle data) and its settings."""
    from sbeh_yield.hashing import digest
    from sbeh_yield.inputs.daytypes import input_files
    from sbeh_yield.paths import data_dir

    day_type = next(iter(scenario.day_types.values()))
    files = [*input_files(scenario, day_type), *sorted((data_dir() / "vehicles").glob("*.toml")),
             data_dir() / "vehicle_classes.toml"]
    return digest(files, {"seed": seed, "begin_s": begin_s, "end_s": end_s})
