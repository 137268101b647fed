"""The one report writer: a result's tables, plots and logs into ``--out``, all together or not at all.

Before any simulation, :func:`check_out` makes sure the output folder can take the reports
(not a file, writable, with room, no same-named file that this product did not write). The
reports are then written into a staging folder inside ``--out`` and moved into place under a
journal (``.sbeh-yield-commit.json``): a run that dies while moving is completed by the next
run that writes there, so ``--out`` never mixes the reports of two runs. The folder's
``sbeh-yield-reports.json`` lists what the last run wrote (with its provenance); files the
product did not write are left alone, and replacing the reports of another run is said in one
line on stderr. Leftover ``.part`` files and staging folders of runs that no longer exist are
removed.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

from sbeh_yield.budgets.calendar_year import year_hours_csv
from sbeh_yield.folders import (JOURNAL, MANIFEST, STAGING_PREFIX, _journal, _manifest, _move_all,  # noqa: F401
                                check_out, check_target, recover, settle)  # (re-exported: the writer's checks)
from sbeh_yield.io import atomic_path
from sbeh_yield.output.geojson import write_bumps
from sbeh_yield.output.headline import headline
from sbeh_yield.output.parquet import write_parquet
from sbeh_yield.output.report_inputs import report_inputs, result_tables

#: The bumps for a GIS (written where the network has a projection).
GEOJSON = "bumps.geojson"
#: The plots (and the page that shows them) a result gets unless plots are off.
PLOTS = ("daily_profile.png", "energy_by_class.png", "state_of_charge.png", "loss_waterfall.png", "month_hour.png",
         "network_map.png", "report.html")


# --- before the work ---------------------------------------------------------------------------

# --- writing -----------------------------------------------------------------------------------

def write_reports(result, out: str | Path, *, plots: bool = True, logs: dict[str, str] | None = None,
                  quiet: bool = False, irradiation: str | Path | None = None) -> list[Path]:
    """Write every report of ``result`` (its :meth:`~sbeh_yield.results.Result.tables`), the year's hourly
    series as CSV (``year_hourly.csv``, where there is one), ``bumps.geojson``, its plots and ``logs`` (``{file name: text}``)
    into ``out``, all together; returns the final paths. ``irradiation``: the weather file of the solar
    comparison (default: the scenario's ``[weather] file``, else clear sky)."""
    def extra(folder: Path) -> list[Path]:
        paths = _geojson(result, folder) + _year_csv(result, folder)
        return paths + (_plots(result, folder) + [_page(result, folder, irradiation)] if plots else [])

    return write_tables(result.tables(), out, provenance=result.provenance, extra=extra, logs=logs, quiet=quiet)


def _geojson(result, folder: Path) -> list[Path]:
    """``bumps.geojson`` (WGS 84) where the result has a scenario whose network has a projection."""
    scenario = getattr(result, "scenario", None)
    if scenario is None:
        return []
    path = write_bumps(headline(result_tables(result)), scenario.bumps, scenario.net_file, folder / GEOJSON, result.provenance)
    return [] if path is None else [path]


#: The year's hourly series for SAM and pvlib (:func:`sbeh_yield.budgets.calendar_year.year_hours_csv`).
YEAR_CSV = "year_hourly.csv"


def _year_csv(result, folder: Path) -> list[Path]:
    """``year_hourly.csv``: the delivered energy of each hour of the year per bump (none without the series)."""
    year = getattr(result, "year_hourly", None)
    if year is None or not len(year):
        return []
    path = folder / YEAR_CSV
    with atomic_path(path) as tmp:
        year_hours_csv(year).to_csv(tmp, index=False, date_format="%Y-%m-%dT%H:%M:%S%z")
    return [path]


def _page(result, folder: Path, irradiation=None) -> Path:
    """``report.html``: the self-contained page of the result (:mod:`sbeh_yield.output.html`)."""
    from sbeh_yield.output.html import render_report

    scenario = getattr(result, "scenario", None)
    if irradiation is None and scenario is not None:
        irradiation = getattr(scenario, "weather_file", None)
    tables, provenance, notes = report_inputs(result_tables(result), result.provenance, scenario=scenario,
                                              irradiation_path=irradiation)
    return render_report(tables, folder / "report.html", provenance=provenance, notes=notes)


def write_tables(tables: dict, out: str | Path, *, provenance: dict, units: dict | None = None,
                 extra: Callable[[Path], list[Path]] | None = None, logs: dict[str, str] | None = None,
                 quiet: bool = False) -> list[Path]:
    """Write ``tables`` (``{registry table name: DataFrame}``) as Parquet, what ``extra(folder)`` writes
    (plots, CSV) and ``logs`` into ``out`` through one staging folder; returns the final paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    recover(out)
    staging = Path(tempfile.mkdtemp(prefix=f"{STAGING_PREFIX}{os.getpid()}-", dir=out))
    try:
        names = []
        for name, df in tables.items():
            write_parquet(df, staging / f"{name}.parquet", units, {**provenance, "table": name}, table=name)
            names.append(f"{name}.parquet")
        if extra is not None:
            names += [Path(p).name for p in extra(staging)]
        for name, text in (logs or {}).items():
            with atomic_path(staging / name) as tmp:
                tmp.write_text(text)
            names.append(name)
        manifest = {"files": names, "provenance": provenance,
                    "written_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
        _note_replaced(out, manifest, quiet)
        with atomic_path(out / JOURNAL) as tmp:
            tmp.write_text(json.dumps({"pid": os.getpid(), "staging": staging.name, "files": names,
                                       "manifest": manifest}, default=str))
        _move_all(out, staging, names, manifest)
        (out / JOURNAL).unlink(missing_ok=True)
    finally:
        plan = _journal(out)
        mine = plan is not None and plan["pid"] == os.getpid() and plan["staging"] == staging.name
        if mine:
            try:  # interrupted while moving: finish the commit (renames only), never leave it half done
                _move_all(out, staging, plan["files"], plan["manifest"])
                (out / JOURNAL).unlink()
                mine = False
            except OSError:  # the next run (or reader) finishes it from the staging folder kept here
                pass
        if not mine:
            shutil.rmtree(staging, ignore_errors=True)
    return [out / n for n in names]


def _note_replaced(out: Path, manifest: dict, quiet: bool) -> None:
    """One line when the reports of another run (other provenance) are replaced."""
    old = _manifest(out)
    if quiet or not old:
        return
    keys = ("config_hash", "scenario", "counts_file")
    before = {k: old.get("provenance", {}).get(k) for k in keys}
    now = {k: manifest["provenance"].get(k) for k in keys}
    if before != now:
        print(f"sbeh-yield: note: replacing the reports of an earlier run in {out} "
              f"(written {old.get('written_utc', '?')})", file=sys.stderr)


def _plots(result, folder: Path) -> list[Path]:
    """The plots of a run or counts result (the first design and day type of a batch)."""
    from sbeh_yield.output import plots as pl

    sub = {name: getattr(result, name) for name in ("hourly", "classes", "soc", "summary")}
    first = _reference(sub["summary"])
    if first != (None, None):
        sub = {k: v[(v["design"] == first[0]) & (v["day_type"] == first[1])] if len(v) else v
               for k, v in sub.items()}
    paths = [pl.plot_daily_profile(sub["hourly"], folder / "daily_profile.png"),
             pl.plot_energy_by_class(sub["classes"], folder / "energy_by_class.png"),
             pl.plot_soc(sub["soc"], folder / "state_of_charge.png")]
    losses, month_hour = getattr(result, "losses", None), getattr(result, "month_hour", None)
    if losses is not None and len(losses):
        from sbeh_yield.output.plots_assessment import plot_loss_waterfall, plot_month_hour

        first_design = (lambda df: df[df["design"] == first[0]] if first[0] is not None and "design" in df else df)
        paths.append(plot_loss_waterfall(first_design(losses), folder / "loss_waterfall.png"))
        if month_hour is not None and len(month_hour):  # none for a window without a clock
            paths.append(plot_month_hour(first_design(month_hour), folder / "month_hour.png"))
    scenario = getattr(result, "scenario", None)
    if scenario is not None:
        paths.append(_network_map(result, scenario, first, folder))
    return paths


def _network_map(result, scenario, first: tuple, folder: Path) -> Path:
    """``network_map.png``: the headline's delivered P50 per bump [kWh/day] (the terminal's and the
    page's number) of the first design and day type, and what "a day" is in this run."""
    from sbeh_yield.output import plots as pl

    table = headline(result_tables(result))  # the terminal's table (sbeh_yield.results.bump_table)
    for key, value in zip(("design", "day_type"), first):
        if key in table:
            table = table[table[key] == value]
    energy = table.groupby("bump_id")["energy_delivered_kwh_per_day_p50"].first()
    what = "" if first == (None, None) else f" ({first[1]}, {first[0]})"
    return pl.plot_network_map(scenario.net_file, scenario.bumps, energy, folder / "network_map.png",
                               title=f"{scenario.name}: delivered energy per bump, P50{what}\n{_day_basis(result)}",
                               what="delivered energy, P50 [kWh/day]")


def _day_basis(result) -> str:
    """What a day is in this result's per-day figures (one line for a figure's title)."""
    window = getattr(result, "window", None)
    begin, end = result.provenance.get("begin_s"), result.provenance.get("end_s")
    hours = (float(end) - float(begin)) / 3600.0 if begin is not None and end is not None else None
    if window is not None and len(window) and "profile" in window:
        return (f"per day: the simulated {hours:.3g} h window expanded to a day by the hourly profile "
                f"'{window['profile'].iloc[0]}'")
    if hours is not None and hours < 23.999:
        return f"per day: the simulated {hours:.3g} h scaled to 24 h"
    return "per day: the mean of the simulated days"


def _reference(summary) -> tuple:
    """(design, day type) the plots show: the first of the batch (a plot per combination would be too many)."""
    if not len(summary) or "design" not in summary or "day_type" not in summary:
        return (None, None)
    return (summary["design"].iloc[0], summary["day_type"].iloc[0])


def report_names(result_kind: Callable | type, plots: bool) -> list[str]:
    """File names a result kind writes (for :func:`check_out` before the work)."""
    names = [f"{n}.parquet" for n in result_kind.REPORTS] + (["sumo.log"] if hasattr(result_kind, "sumo_log") else [])
    if "scenario" in getattr(result_kind, "__dataclass_fields__", {}):
        names.append(GEOJSON)
    if "year_hourly" in result_kind.REPORTS:
        names.append(YEAR_CSV)
    if plots:
        names += list(PLOTS)
    return names


__all__ = ["check_out", "check_target", "settle", "write_reports", "write_tables", "recover", "report_names", "MANIFEST"]
