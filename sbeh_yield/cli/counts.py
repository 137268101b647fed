"""``sbeh-yield counts``: measured hourly counts (CSV) in, the same budgets, sizing and reports as ``run`` out."""

from __future__ import annotations

from pathlib import Path

from sbeh_yield.harvest.constants import DRIVES


def register(sub) -> None:
    p = sub.add_parser("counts", help="hourly counts by vehicle class (CSV) -> harvest, budgets, sizing, reports",
                       description="Draw crossings from measured hourly counts by vehicle class with speed "
                                   "statistics (format: docs/usage.md, 'Measured counts'), harvest every axle, and "
                                   "write the same budgets, sizing and reports as 'sbeh-yield run'.")
    p.add_argument("file", help="counts CSV: hour,class,count and speed_mean_kmh,speed_sd_kmh or "
                                "speed_p15_kmh,speed_p50_kmh,speed_p85_kmh [,bump_id]")
    p.add_argument("--out", default="out", help="output folder (default: ./out)")
    p.add_argument("--seed", type=int, default=1, help="seed of the crossing draws and vehicle masses (default: 1)")
    p.add_argument("--design", default=None, help="design name or file (default: paper-prototype)")
    p.add_argument("--drive", choices=DRIVES, default="mmr")
    p.add_argument("--crossing-speed-kmh", type=float, default=None,
                   help="the file's speeds are road speeds: drivers slow so that this is the 85th-percentile "
                        "speed over the bump (default: the file's speeds are speeds over the bump)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots and report.html")
    p.add_argument("--json", action="store_true", help="print the per-bump table as JSON on stdout (nothing else)")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield.batch.counts import harvest_counts
    from sbeh_yield.cli.run import print_bump_table
    from sbeh_yield.output.reports import check_out, report_names, write_reports
    from sbeh_yield.output.progress import step
    from sbeh_yield.results import CountsResult, bump_table, bump_table_json

    check_out(args.out, report_names(CountsResult, not args.no_plots))
    with step("counts read, crossings drawn and harvested, budgets, sizing and assessment"):
        result = harvest_counts(args.file, seed=args.seed, design=args.design, drive=args.drive,
                                crossing_speed_kmh=args.crossing_speed_kmh)
    with step("reports written"):
        paths = write_reports(result, args.out, plots=not args.no_plots, quiet=args.quiet)
    if args.json:
        print(bump_table_json(bump_table(result)))
        return 0
    print_bump_table(bump_table(result))
    print(f"reports in {Path(args.out)}: {', '.join(p.name for p in paths)}")
    return 0
