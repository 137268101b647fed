"""``sbeh-yield run``: a SUMO scenario in, daily energy budgets, device sizing and reports out."""

from __future__ import annotations

import sys
import time
from pathlib import Path

from sbeh_yield.batch.engine import ENGINES
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import DRIVES


def register(sub) -> None:
    p = sub.add_parser("run", help="run a scenario end to end: traffic, harvest, budgets, sizing, reports",
                       description="Run a SUMO scenario end to end and write Parquet reports and PNG plots. Every "
                                   "axle takes its axle model's tire: the project default, the point follower "
                                   "(data/tires.toml; the one the public measurements support, docs/validation.md), "
                                   "unless the model's file names another.")
    p.add_argument("scenario", help="scenario folder (with scenario.toml)")
    p.add_argument("--out", default="out", help="output folder (default: ./out)")
    p.add_argument("--seeds", type=int, default=None, help="number of seeds (default: the scenario's list)")
    p.add_argument("--design", action="append", default=None,
                   help="design for every bump (default: each bump's own); repeat for several designs")
    p.add_argument("--drive", choices=DRIVES, default="mmr")
    p.add_argument("--begin-s", type=float, default=None, help="override the simulated period start [s]")
    p.add_argument("--end-s", type=float, default=None, help="override the simulated period end [s]")
    p.add_argument("--day-types", default=None, metavar="NAMES",
                   help="day types to run: 'all' or names like weekday,sunday (default: the scenario's first)")
    p.add_argument("--engine", choices=ENGINES, default="local",
                   help="local: a process pool on this machine (default); dask: Dask distributed")
    p.add_argument("--workers", type=int, default=None,
                   help="local pool size, or LocalCluster workers with --engine dask and no --scheduler "
                        "(default: one per core)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler address, e.g. tcp://head:8786 (with --engine dask)")
    p.add_argument("--store", default=None, metavar="DIR",
                   help="folder of the per-unit partitions (default: OUT/units); finished units are not run again")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots and report.html")
    p.add_argument("--json", action="store_true", help="print the per-bump table as JSON on stdout (nothing else)")
    p.set_defaults(func=run)


class Progress:
    """Simulated time and crossings on stderr, at most every half second."""

    def __init__(self, quiet: bool):
        self.quiet, self.last = quiet, 0.0
        self.tty = sys.stderr.isatty()

    def __call__(self, seed: int, sim_s: float, crossings: int) -> None:
        now = time.monotonic()
        if self.quiet or now - self.last < (0.5 if self.tty else 5.0):
            return
        self.last = now
        h, rem = divmod(int(sim_s), 3600)
        text = f"seed {seed}: simulated {h:02d}:{rem // 60:02d}, {crossings:,} crossings"
        print(f"\r{text}" if self.tty else text, end="" if self.tty else "\n", file=sys.stderr, flush=True)

    def unit(self, done: int, total: int, unit, stats: dict | None) -> None:
        """One line per finished unit (or found in the store)."""
        if self.quiet:
            return
        what = "found in the store" if stats is None else (
            f"{stats['crossings']:,} crossings in {stats['wall_s']:.1f} s (pid {stats['pid']})")
        print(f"\r[{done}/{total}] {unit.label()}: {what}".ljust(70 if self.tty else 0), file=sys.stderr, flush=True)
        self.last = 0.0

    def done(self, text: str) -> None:
        if not self.quiet:
            print(f"\r{text}".ljust(70) if self.tty else text, file=sys.stderr, flush=True)


def print_bump_table(table) -> None:
    """The per-bump summary on stdout, numbers rounded for reading; the energy the generator's and
    converter's ratings clip is shown where it is above 1 % of the load-side energy."""
    import pandas as pd

    from sbeh_yield.results import CLIPPED_SHOWN_SHARE

    table = table.copy()
    shown = table["clipped_share"] > CLIPPED_SHOWN_SHARE if "clipped_share" in table else None
    if shown is not None and shown.any():
        table["clipped"] = [f"{kwh:.3f} kWh/d ({share:.0%})" if show else "-" for kwh, share, show
                            in zip(table["clipped_kwh_per_day"], table["clipped_share"], shown)]
    table = table.drop(columns=[c for c in ("clipped_kwh_per_day", "clipped_share") if c in table])
    with pd.option_context("display.width", 200, "display.max_columns", 20, "display.max_colwidth", 70):
        print(table.to_string(index=False, formatters={
            "vehicles_per_day": "{:,.0f}".format, "kwh_per_day": "{:.3f}".format, "kwh_in_window": "{:.3f}".format,
            "mean_power_w": "{:.2f}".format}))
    if "clipped" in table:
        print("(clipped: what the rated chain's limits cost, not delivered: the winding's extra loss while the brake "
              "chopper holds the bus at the generator's speed or the converter's voltage limit, and the bus energy the "
              "chopper burns below the converter's start-up voltage or above its ratings; share of the converter's "
              "energy plus it; per limit in daily.parquet and report.html; docs/physics.md, Rated chain)")
    if "profile" in table:
        print(f"(a window shorter than a day: per day is the window expanded by the hourly profile "
              f"'{table['profile'].iloc[0]}', window.parquet; kwh_in_window is as simulated)")


def print_year_table(result) -> None:
    """The year per bump, when every day type of the scenario ran."""
    import pandas as pd

    from sbeh_yield.results import year_table

    year = year_table(result)
    if year is None:
        return
    days = ", ".join(f"{result.day_types[n].days_per_year:g} {n}" for n in result.day_types_run)
    window = result.provenance["end_s"] - result.provenance["begin_s"]
    part = "" if window >= 86400 else f" (the simulated {window / 3600:g} h of each day only)"
    print(f"\nyear = {days}{part}:")
    with pd.option_context("display.width", 200, "display.max_columns", 20, "display.max_colwidth", 70):
        print(year.to_string(index=False, formatters={
            "vehicles_per_year": "{:,.0f}".format, **{c: "{:,.2f}".format for c in year.columns if "kwh" in c}}))


def run(args) -> int:
    from sbeh_yield.batch.run import run_scenario
    from sbeh_yield.output.reports import check_out, report_names, write_reports
    from sbeh_yield.results import RunResult, bump_table, bump_table_json

    progress = Progress(args.quiet)
    t0 = time.perf_counter()
    if args.scheduler and args.engine != "dask":
        raise InputError("a scheduler address needs --engine dask", field="--scheduler")
    store = Path(args.store) if args.store else Path(args.out) / "units"
    check_out(args.out, report_names(RunResult, not args.no_plots), store=store, source=args.scenario)
    result = run_scenario(args.scenario, seeds=args.seeds, design=args.design, drive=args.drive,
                          progress=progress, begin_s=args.begin_s, end_s=args.end_s,
                          day_types=args.day_types, engine=args.engine, workers=args.workers,
                          scheduler=args.scheduler, store=store, on_unit=progress.unit)
    progress.done(f"{len(result.units)} unit(s) ({len(result.ran)} run, {len(result.reused)} found in {store}): "
                  f"{len(result.crossings):,} crossings, {len(result.axles):,} axles in "
                  f"{time.perf_counter() - t0:.1f} s")
    if not args.quiet:
        from sbeh_yield.batch.accounting import summary_line

        print(summary_line(result.provenance["traffic"]), file=sys.stderr)
    from sbeh_yield.budgets.demand_fit import fit_line

    fit = fit_line(result.demand_fit)
    paths = write_reports(result, args.out, plots=not args.no_plots, quiet=args.quiet,
                          logs={"sumo.log": result.sumo_log})
    if args.json:
        print(bump_table_json(bump_table(result)))
        return 0
    print_bump_table(bump_table(result))
    print_year_table(result)
    if fit is not None:
        print(fit)
    print(f"reports in {Path(args.out)}: {', '.join(p.name for p in paths)}")
    return 0
