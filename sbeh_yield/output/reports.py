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
from typing import Callable, Iterable

import pyarrow.parquet as pq

from sbeh_yield.budgets.calendar_year import year_hours_csv
from sbeh_yield.errors import InputError
from sbeh_yield.io import atomic_path
from sbeh_yield.output.geojson import write_bumps
from sbeh_yield.output.headline import headline
from sbeh_yield.output.parquet import write_parquet
from sbeh_yield.output.report_inputs import report_inputs, result_tables

MANIFEST = "sbeh-yield-reports.json"
#: The bumps for a GIS (written where the network has a projection).
GEOJSON = "bumps.geojson"
JOURNAL = ".sbeh-yield-commit.json"
STAGING_PREFIX = ".staging-"
#: Room asked of the output folder before a run [bytes]: the reports of a day of a 24-bump
#: district take ~15 MB; a full disk must be found before the simulation, not after it.
MIN_FREE_BYTES = 64 * 2**20
#: The plots (and the page that shows them) a result gets unless plots are off.
PLOTS = ("daily_profile.png", "energy_by_class.png", "state_of_charge.png", "loss_waterfall.png", "month_hour.png",
         "network_map.png", "report.html")


# --- before the work ---------------------------------------------------------------------------

def check_target(out: str | Path, *, source: str | Path | None = None, field: str = "out") -> Path:
    """Refuse an output folder no report belongs in: ``""`` (it would be the current folder),
    the file system's root, the home folder, or the input folder ``source`` itself (a scenario
    folder: its reports would mix with its inputs). Returns ``Path(out)``."""
    if str(out).strip() == "":
        raise InputError("empty; name the output folder", field=field)
    try:
        where = Path(out).expanduser().resolve()
        home = Path.home().resolve()
    except (RuntimeError, OSError, KeyError):
        where, home = Path(out).absolute(), None
    if where == Path(where.anchor):
        raise InputError(f"{out} is the file system's root; name a folder for the reports", field=field)
    if home is not None and where == home:
        raise InputError(f"{out} is your home folder; name a folder for the reports", field=field)
    if source is not None:
        try:
            same = where == Path(source).resolve()
        except (RuntimeError, OSError):
            same = False
        if same:
            raise InputError(f"{out} is the input folder itself; name another folder for the reports", field=field)
    return Path(out)


def check_out(out: str | Path, names: Iterable[str], *, store: str | Path | None = None,
              min_free_bytes: int = MIN_FREE_BYTES, source: str | Path | None = None) -> Path:
    """Check that ``out`` (and ``store``) can take the reports ``names`` (and is not a folder
    :func:`check_target` refuses); raise a one-line InputError if not."""
    out = check_target(out, source=source)
    _check_folder(out, "out")
    if store is not None:
        _check_folder(Path(store), "store")
    recover(out)
    mine = set(_manifest(out).get("files", []))
    for name in names:
        path = out / name
        if path.is_dir():
            raise InputError(f"{path} is a folder where the report {name} goes", field="out")
        if path.exists() and name not in mine and not _ours(path):
            raise InputError(f"{path} exists and was not written by sbeh-yield; move it or choose another "
                             f"output folder", field="out")
    base = out if out.exists() else _existing_parent(out)
    free = shutil.disk_usage(base).free
    if free < min_free_bytes:
        raise InputError(f"{base} has {free / 2**20:.0f} MiB free; the reports need at least "
                         f"{min_free_bytes / 2**20:.0f} MiB", field="out")
    return out


def _check_folder(path: Path, what: str) -> None:
    if path.exists() and not path.is_dir():
        raise InputError(f"{path} is a file, not a folder", field=what)
    parent = path if path.exists() else _existing_parent(path)
    if not parent.is_dir():
        raise InputError(f"{parent} is a file, not a folder", field=what)
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{parent} is not writable", field=what)


def _existing_parent(path: Path) -> Path:
    p = path.absolute()
    while not p.exists():
        p = p.parent
    return p


def _ours(path: Path) -> bool:
    """A Parquet file with this product's provenance metadata."""
    if path.suffix != ".parquet":
        return False
    try:
        return b"sbeh_yield" in (pq.read_schema(path).metadata or {})
    except Exception:  # not Parquet at all
        return False


def _manifest(out: Path) -> dict:
    try:
        return json.loads((out / MANIFEST).read_text())
    except (OSError, ValueError):
        return {}


# --- the leftovers of earlier runs --------------------------------------------------------------

def _pid_alive(pid: int) -> bool:
    from sbeh_yield.lifeline import alive

    return alive(pid)


def recover(out: Path) -> None:
    """Finish a commit that a dead run left half done, and remove dead runs' staging folders and ``.part`` files."""
    if not out.is_dir():
        return
    journal = out / JOURNAL
    plan = _journal(out)
    if plan is not None and not _pid_alive(plan["pid"]) and (out / plan["staging"]).is_dir():
        _move_all(out, out / plan["staging"], plan["files"], plan.get("manifest", {}))
        journal.unlink(missing_ok=True)
    for p in out.iterdir():
        if p.name.startswith(STAGING_PREFIX):
            pid = _pid_of(p.name[len(STAGING_PREFIX):])
            if pid is not None and not _pid_alive(pid):
                shutil.rmtree(p, ignore_errors=True)
        elif p.name.startswith(".") and p.name.endswith(".part"):
            pid = _pid_of(p.name.rsplit(".", 3)[-3] if p.name.count(".") >= 3 else "")
            if pid is None or not _pid_alive(pid):
                if p.is_dir():
                    shutil.rmtree(p, ignore_errors=True)
                else:
                    p.unlink(missing_ok=True)


def _journal(out: Path) -> dict | None:
    """The pending commit of ``out`` (``pid``, ``staging``, ``files``, ``manifest``), or None:
    no journal, or one that cannot be read (left for :func:`settle` to refuse)."""
    try:
        plan = json.loads((out / JOURNAL).read_text())
        plan["pid"] = int(plan.get("pid", 0))
        if not (isinstance(plan["staging"], str) and isinstance(plan["files"], list)
                and Path(plan["staging"]).name == plan["staging"] and plan["staging"].startswith(STAGING_PREFIX)):
            return None
        return plan
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def settle(out: str | Path) -> Path:
    """Make ``out`` safe to read: a commit its writer left half done is finished (the writer is
    dead and its staging folder is there), else refused: one :class:`InputError` line (a writer
    still moving files, a journal that cannot be read or finished). Every reader of a run's
    ``--out`` calls this first, so it never reads two runs' reports mixed."""
    out = Path(out)
    if not (out / JOURNAL).exists():
        return out
    plan = _journal(out)
    if plan is not None and _pid_alive(plan["pid"]) and plan["pid"] != os.getpid():
        raise InputError(f"a run (pid {plan['pid']}) is moving its reports into place; read them when it "
                         "has finished", file=out / JOURNAL)
    try:
        recover(out)
    except OSError as err:
        raise InputError(f"the reports are half moved and cannot be completed here ({err.strerror}); "
                         "run the command that wrote them again", file=out / JOURNAL) from None
    if (out / JOURNAL).exists():
        raise InputError("the reports are half moved and the rest of them is gone (the journal cannot be "
                         "read or its staging folder is missing): they would mix two runs; run the command "
                         "that wrote them again", file=out / JOURNAL)
    return out


def _pid_of(text: str) -> int | None:
    head = text.split("-", 1)[0]
    return int(head) if head.isdigit() else None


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


def _move_all(out: Path, staging: Path, names: list[str], manifest: dict) -> None:
    for name in names:
        src = staging / name
        if src.exists():
            os.replace(src, out / name)
    with atomic_path(out / MANIFEST) as tmp:
        tmp.write_text(json.dumps(manifest, indent=1, sort_keys=True, default=str))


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
