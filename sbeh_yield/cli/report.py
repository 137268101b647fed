"""``sbeh-yield report OUT_DIR``: a self-contained ``report.html`` from a run's Parquet reports."""

from __future__ import annotations

from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser("report", help="write report.html (answer per bump, sizing, cost of energy) from a run's reports",
                       description="Render a self-contained report.html from the Parquet reports in a run's --out "
                                   "folder (units and provenance read from their metadata).")
    p.add_argument("out_dir", help="the --out folder of a run (with daily.parquet)")
    p.add_argument("--output", default=None, help="where to write the page (default: OUT_DIR/report.html)")
    p.add_argument("--scenario", default=None, metavar="DIR",
                   help="scenario folder for the map (default: the one in the reports' provenance)")
    p.add_argument("--latitude", type=float, default=None, help="site latitude [deg] (networks without projection)")
    p.add_argument("--longitude", type=float, default=None, help="site longitude [deg]")
    p.add_argument("--costs", default=None, metavar="FILE.toml", help="cost inputs (default: data/costs.toml)")
    p.add_argument("--irradiation", default=None, metavar="FILE",
                   help="weather for the solar comparison: a PVGIS TMY (CSV/JSON), EPW or SAM/NSRDB CSV file (read "
                        "offline by pvlib.iotools), or a monthly table month,irradiation_kwh_per_m2_day "
                        "(default: the scenario's [weather] file, else pvlib clear sky at the site)")
    p.add_argument("--days-per-year", type=float, default=None,
                   help="days a year like the simulated one(s), for yearly energy and LCOE (default: the day types' "
                        "days a year from the run, the rest of the year like them)")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield.errors import InputError
    from sbeh_yield.output.html import render_report
    from sbeh_yield.output.report_inputs import folder_tables, report_inputs

    if args.days_per_year is not None and not 0 < args.days_per_year <= 366:
        raise InputError(f"must be in (0, 366], got {args.days_per_year:g}", field="--days-per-year")
    tables, provenance = folder_tables(args.out_dir)
    scenario = _scenario(args.scenario, provenance)
    irradiation = args.irradiation or (getattr(scenario, "weather_file", None) if scenario is not None else None)
    tables, provenance, notes = report_inputs(
        tables, provenance, scenario=scenario, latitude_deg=args.latitude,
        longitude_deg=args.longitude,
        costs_path=args.costs, irradiation_path=irradiation, days_per_year=args.days_per_year)
    path = render_report(tables, Path(args.output) if args.output else Path(args.out_dir) / "report.html",
                         provenance=provenance, notes=notes)
    print(f"report: {path}")
    return 0


def _scenario(named: str | None, provenance: dict):
    """The scenario for the map: the folder the user names (it must load), else the run's if it
    is found from here, else None."""
    from sbeh_yield.inputs.scenario import load_scenario

    folder = named or provenance.get("scenario_dir")
    if folder and (named is not None or Path(folder).is_dir()):
        return load_scenario(folder)
    return None
