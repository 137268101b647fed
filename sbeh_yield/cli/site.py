"""``sbeh-yield site``: rank candidate bump sites and re-run the best as real bumps."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from sbeh_yield.cli.options import add_period, check_non_negative
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import DRIVES
from sbeh_yield.inputs.validate import check_seed


def register(sub) -> None:
    p = sub.add_parser(
        "site", help="rank candidate bump sites; re-run the best with real bumps",
        description="Place virtual detectors at candidate positions in one SUMO run, estimate "
                    "each candidate's energy, choose the best under the constraints, re-run them "
                    "as real bumps and report estimate, re-run, traffic cost and comfort side by "
                    "side (site_ranking.parquet, site_candidates.parquet, chosen_bumps.csv, "
                    "site_map.png; site_candidates.geojson where the network has a projection).")
    p.add_argument("scenario", metavar="SCENARIO_DIR", help="scenario folder (or its scenario.toml)")
    p.add_argument("--candidates", default="all", metavar="all|FILE",
                   help="'all' (generated along every drivable edge) or a CSV like bumps.csv "
                        "(design, crossing_speed_kmh, lanes optional)")
    p.add_argument("--top", type=int, default=5, metavar="N", help="bumps to choose (default 5)")
    p.add_argument("--max-speed-kmh", type=float, default=50.0,
                   help="highest road speed limit for a bump [km/h] (default 50)")
    p.add_argument("--min-spacing-m", type=float, default=100.0, metavar="M",
                   help="least driving distance between chosen bumps [m] (default 100)")
    p.add_argument("--junction-margin-m", type=float, default=10.0,
                   help="least distance from either end of the edge [m] (default 10)")
    p.add_argument("--spacing-m", type=float, default=25.0,
                   help="spacing of generated candidates along an edge [m] (default 25)")
    p.add_argument("--max-lanes", type=int, default=None, help="most drivable lanes on the edge")
    p.add_argument("--score", choices=("energy", "ratio"), default="energy",
                   help="rank by estimated energy, or by energy per kinetic cost (see sbeh_yield.studies.siting)")
    p.add_argument("--crossing-speed-kmh", type=float, default=10.0,
                   help="crossing speed of generated candidates [km/h] (default 10)")
    p.add_argument("--design", default="paper-prototype", help="design of generated candidates")
    p.add_argument("--drive", choices=DRIVES, default="mmr")
    p.add_argument("--seed", type=int, default=None, help="SUMO and draw seed (default: the "
                                                          "scenario's first)")
    add_period(p)
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--json", action="store_true", help="print the ranking as JSON on stdout")
    p.set_defaults(func=run)


def _check(args) -> None:
    check_non_negative(args, ("max_speed_kmh", "min_spacing_m", "junction_margin_m", "spacing_m",
                              "crossing_speed_kmh", "begin_s", "end_s"))
    for name in ("spacing_m", "crossing_speed_kmh", "max_speed_kmh"):
        if getattr(args, name) <= 0:
            raise InputError(f"must be > 0, got {getattr(args, name)}",
                             field="--" + name.replace("_", "-"))
    if args.top < 1:
        raise InputError(f"must be >= 1, got {args.top}", field="--top")
    if args.max_lanes is not None and args.max_lanes < 1:
        raise InputError(f"must be >= 1, got {args.max_lanes}", field="--max-lanes")
    if args.seed is not None:
        check_seed(args.seed, "--seed")
    if args.candidates != "all" and not Path(args.candidates).is_file():
        raise InputError("file not found", file=args.candidates, field="--candidates")


def run(args) -> int:
    from sbeh_yield.output.reports import check_out
    from sbeh_yield.studies.siting import site_scenario, write_site_reports

    _check(args)
    check_out(args.out, ["site_ranking.parquet", "site_candidates.parquet", "chosen_bumps.csv", "site_map.png",
                         "report.html", "site_candidates.geojson"], source=args.scenario)

    def progress(stage: str, t: float, n: int) -> None:
        if not args.quiet:
            print(f"\r{stage}: simulated {t / 3600:6.2f} h, {n} crossings", end="",
                  file=sys.stderr, flush=True)

    res = site_scenario(args.scenario, candidates=args.candidates, top=args.top,
                        max_speed_kmh=args.max_speed_kmh, min_spacing_m=args.min_spacing_m,
                        junction_margin_m=args.junction_margin_m, spacing_m=args.spacing_m,
                        max_lanes=args.max_lanes, score=args.score,
                        crossing_speed_kmh=args.crossing_speed_kmh, design=args.design,
                        drive=args.drive, seed=args.seed, begin_s=args.begin_s,
                        end_s=args.end_s, progress=progress)
    if not args.quiet:
        print(file=sys.stderr)
    paths = write_site_reports(res, args.out)
    cols = ["rank", "bump_id", "est_energy_delivered_wh_per_day", "rerun_energy_delivered_wh_per_day",
            "time_loss_per_vehicle_s", "extra_energy_kwh", "harvest_to_extra_energy",
            "body_peak_accel_mps2_p95", "fixed_body_peak_accel_mps2_p95"]
    table = res.ranking[cols]
    if args.json:
        print(json.dumps({"ranking": json.loads(table.to_json(orient="records")),
                          "candidates": len(res.candidates),
                          "files": {k: str(v) for k, v in paths.items()}}))
    elif not args.quiet:
        print(f"{len(res.candidates)} candidates, {len(table)} chosen -> {args.out}",
              file=sys.stderr)
        print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    return 0
