"""``sbeh-yield run``: a SUMO scenario in, daily energy budgets, device sizing and reports out."""

from __future__ import annotations

import sys
import time
from pathlib import Path

from sbeh_yield.batch.engine import ENGINES
from sbeh_yield.cli.options import add_period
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
    add_period(p)
    p.add_argument("--start", default=None, metavar="ISO",
                   help="local date and time of simulation time 0, e.g. 2026-03-10T08:00 (overrides [clock] start; "
                        "a window is expanded to a day at these hours)")
    p.add_argument("--timezone", default=None, metavar="ZONE",
                   help="IANA time zone of --start, e.g. Europe/Rome (default: the scenario's, else UTC)")
    p.add_argument("--country", default=None, metavar="CODE",
                   help="public holidays of this country (ISO 3166-1, e.g. IT; default: the time zone's)")
    p.add_argument("--irradiation", default=None, metavar="FILE",
                   help="weather for the solar comparison in report.html: PVGIS TMY, EPW, SAM/NSRDB CSV, or a monthly "
                        "table month,irradiation_kwh_per_m2_day (overrides [weather] file; default: pvlib clear sky)")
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


def unit_line(quiet: bool):
    """``on_unit(done, total, unit, stats)``: one line per finished unit (or found in the store), above the bar."""
    from sbeh_yield.output.progress import write

    def on_unit(done: int, total: int, unit, stats: dict | None) -> None:
        if quiet:
            return
        what = "found in the store" if stats is None else (
            f"{stats['crossings']:,} crossings in {stats['wall_s']:.1f} s (pid {stats['pid']})")
        write(f"[{done}/{total}] {unit.label()}: {what}")

    return on_unit


def print_bump_table(table) -> None:
    """The per-bump headline on stdout, as report.html shows it (:func:`sbeh_yield.output.headline.text_table`:
    the same columns, labels, units and digits), with a note on what P50/P90 and "per day" rest on."""
    import pandas as pd

    from sbeh_yield.output.headline import text_table

    headers, rows = text_table(table)
    shown = pd.DataFrame(rows, columns=headers)
    with pd.option_context("display.width", 250, "display.max_columns", 30, "display.max_colwidth", 80):
        print(shown.to_string(index=False))
    basis = table["basis"].iloc[0] if "basis" in table and len(table) else "seed-days"
    if basis == "window":
        from sbeh_yield.inputs.clock import HOW_TO_STATE

        print(f"(a window shorter than a day without a clock: as simulated, not expanded to a day; {HOW_TO_STATE})")
        return
    print("(P50, P90: the daily delivered energy exceeded with 50 % and 90 % probability "
          + ("over every uncertainty source, exceedance.parquet" if basis == "exceedance" else
             "over the simulated seed-days") + "; delivered: after the rated chain and the power electronics; "
          "generator energy: before them; devices: the worst seed decides)")
    if "clipped by the ratings [kWh/day]" in headers:
        print("(clipped: what the rated chain's limits cost, not delivered: the winding's extra loss while the brake "
              "chopper holds the bus at the generator's speed or the converter's voltage limit, and the bus energy the "
              "chopper burns below the converter's start-up voltage or above its ratings; share of the converter's "
              "energy plus it; per limit in daily.parquet and report.html; docs/physics.md, Rated chain)")
    if "energy_delivered_kwh_in_window" in table:
        print("(a window shorter than a day: per day is the window expanded by its hourly profile, window.parquet; "
              "'delivered in the simulated window' is as simulated)")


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
    from sbeh_yield.output.progress import step
    from sbeh_yield.results import RunResult, bump_table, bump_table_json

    t0 = time.perf_counter()
    if args.scheduler and args.engine != "dask":
        raise InputError("a scheduler address needs --engine dask", field="--scheduler")
    store = Path(args.store) if args.store else Path(args.out) / "units"
    check_out(args.out, report_names(RunResult, not args.no_plots), store=store, source=args.scenario)
    if args.irradiation and not args.no_plots:  # bad weather is refused before the work, not after it
        from sbeh_yield.inputs.weather import read_irradiation

        read_irradiation(args.irradiation)
    result = run_scenario(args.scenario, seeds=args.seeds, design=args.design, drive=args.drive,
                          progress=not args.quiet, begin_s=args.begin_s, end_s=args.end_s,
                          day_types=args.day_types, engine=args.engine, workers=args.workers,
                          scheduler=args.scheduler, store=store, on_unit=unit_line(args.quiet),
                          start=args.start, timezone=args.timezone, country=args.country)
    done = (f"{len(result.units)} unit(s) ({len(result.ran)} run, {len(result.reused)} found in {store}): "
            f"{len(result.crossings):,} crossings, {len(result.axles):,} axles in {time.perf_counter() - t0:.1f} s")
    if not args.quiet:
        print(done, file=sys.stderr)
        from sbeh_yield.batch.accounting import summary_line

        print(summary_line(result.provenance["traffic"]), file=sys.stderr)
    from sbeh_yield.budgets.demand_fit import fit_line

    fit = fit_line(result.demand_fit)
    with step("reports written"):
        paths = write_reports(result, args.out, plots=not args.no_plots, quiet=args.quiet,
                              logs={"sumo.log": result.sumo_log}, irradiation=args.irradiation)
    if args.json:
        print(bump_table_json(bump_table(result)))
        return 0
    print_bump_table(bump_table(result))
    print_year_table(result)
    if result.provenance.get("demand_routes"):
        print(f"demand: {result.provenance['demand_routes']['note']}")
    if fit is not None:
        print(fit)
    print(f"reports in {Path(args.out)}: {', '.join(p.name for p in paths)}")
    return 0
