"""Gather what ``report.html`` shows: the run's tables, the map, the economics, provenance.

Two entry points, both returning the arguments of :func:`sbeh_yield.output.html.render_report`:

- :func:`report_inputs` from tables in memory (a command that has just run can call it);
- :func:`folder_tables` reads the Parquet reports of a run's ``--out`` folder, checking each
  known column's ``unit`` field metadata and taking the provenance from the file metadata.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import pandas as pd

from sbeh_yield.inputs.weather import read_irradiation
from sbeh_yield.errors import InputError
from sbeh_yield.folders import settle
from sbeh_yield.output.parquet import read_provenance, read_units
from sbeh_yield.budgets import economics as ec, losses as lo
from sbeh_yield.budgets.assessment import monthly
from sbeh_yield.budgets.profiles import daily_from_window
from sbeh_yield.inputs.location import check_lonlat, network_geometry, site_lonlat

#: Parquet reports the page uses (``daily`` is required) and the unit each known column must carry.
REPORT_FILES = {
    "daily": {"duration_s": "s", "energy_delivered_wh": "Wh"},
    "hourly": {"duration_s": "s", "energy_delivered_wh": "Wh"},
    "classes": {"energy_delivered_wh": "Wh"},
    "sizing": {"min_battery_wh": "Wh", "battery_wh": "Wh", "device_energy_wh_per_day": "Wh/d"},
    "month_hour": {"energy_delivered_wh": "Wh"},
    "losses": {"used_wh": "Wh"},
    "exceedance": {"energy_delivered_wh_per_day_p90": "Wh/d"},
    "window": {"energy_delivered_wh_per_day_estimate": "Wh/d"},
    "demand_fit": {"geh": "1"},
}


def folder_tables(out_dir: str | Path) -> tuple[dict[str, pd.DataFrame], dict]:
    """The report tables found in a run's output folder, and the run's provenance.

    ``daily.parquet`` must exist; the others are read when present. A column whose ``unit``
    metadata differs from the one expected is an :class:`InputError` naming file and column.
    """
    out = Path(out_dir)
    if not out.is_dir():
        raise InputError("not a folder", file=out)
    settle(out)  # a half-committed --out is finished (or refused) before it is read
    if not (out / "daily.parquet").is_file():
        raise InputError("no daily.parquet here: give the --out folder of a run or counts command", file=out)
    tables, provenance = {}, {}
    for name, expected in REPORT_FILES.items():
        path = out / f"{name}.parquet"
        if not path.is_file():
            continue
        try:
            units = read_units(path)
            df = pd.read_parquet(path)
            prov = read_provenance(path)
        except Exception as err:  # pyarrow raises several types for a damaged file
            raise InputError(f"cannot read as Parquet ({type(err).__name__})", file=path) from None
        for col, unit in expected.items():
            if col in df.columns and units.get(col, unit) != unit:
                raise InputError(f"unit {units[col]!r}, expected {unit!r}", file=path, field=col)
        tables[name] = df
        if name == "daily":
            provenance = {k: v for k, v in prov.items() if k != "table"}
    return page_tables(tables), provenance


def page_tables(tables: Mapping[str, pd.DataFrame]) -> dict[str, pd.DataFrame]:
    """The run's report tables as the page reads them.

    A window shorter than a day (a non-empty ``window`` table) is the day its stated hourly
    profile makes of it (:func:`sbeh_yield.budgets.profiles.daily_from_window`), never the window
    scaled to 24 h; ``month_hour`` becomes ``monthly`` (kWh per average day of each month) and
    ``losses`` the energy left after each stage (the first device of the table, per bump).
    """

    out = {k: v for k, v in tables.items() if isinstance(v, pd.DataFrame)}
    window = out.pop("window", None)
    if window_unexpanded(window):  # a window without a clock: as simulated, never scaled to a day
        out["window"] = window
    elif window is not None and len(window):
        out["daily_simulated"] = out.get("daily")
        out["daily"] = daily_from_window(window)
    month_hour = out.pop("month_hour", None)
    if month_hour is not None and len(month_hour):
        out["monthly"] = monthly(month_hour)
    losses = out.pop("losses", None)
    if losses is not None and len(losses):
        device = sorted(losses["device"].unique())[0]
        steps = []
        for bump in sorted(losses["bump_id"].unique()):
            s = lo.waterfall_steps(losses, bump_id=bump, device=device)
            steps.append(pd.DataFrame({"bump_id": bump, "stage": s["stage"], "energy_wh": s["remaining_wh_per_day"],
                                       "device": device}))
        out["losses"] = pd.concat(steps, ignore_index=True)
    return out


def window_unexpanded(window) -> bool:
    """The ``window`` table is of a window reported as simulated (it has no clock), not expanded."""
    return window is not None and len(window) > 0 and "expanded" in window.columns and not window["expanded"].all()


def report_inputs(tables: Mapping[str, pd.DataFrame], provenance: Mapping, *, scenario=None,
                  latitude_deg: float | None = None, longitude_deg: float | None = None,
                  costs_path: str | Path | None = None, irradiation_path: str | Path | None = None,
                  days_per_year: float | Mapping[str, float] | None = None) -> tuple[dict, dict, list[str]]:
    """Add the map and the economics to a run's tables.

    Parameters
    ----------
    tables : mapping
        At least ``daily``; ``sizing`` for the per-device costs.
    provenance : mapping
        The run's; its ``scenario_dir`` names the scenario in a note when ``scenario`` is None.
    scenario : Scenario, optional
        The run's, loaded (:func:`sbeh_yield.inputs.scenario.load_scenario`): its network and
        bumps draw the map. None: no map.
    latitude_deg, longitude_deg : float, optional
        The site, where the network has no projection (a projection wins over them only if they
        are not given).
    costs_path, irradiation_path : path, optional
        ``costs.toml`` (default ``data/costs.toml``); a weather file for the PV side (PVGIS TMY, EPW,
        SAM/NSRDB CSV or a monthly table: :func:`sbeh_yield.inputs.weather.read_irradiation`).
    days_per_year : number or mapping day type -> days, optional
        How the simulated days make a year (default: the provenance's ``days_per_year`` of the
        day types run, else 365 days like the simulated ones); see
        :func:`sbeh_yield.budgets.economics.seed_years`.

    Returns
    -------
    tables, provenance, notes
        For :func:`sbeh_yield.output.html.render_report`.
    """

    check_lonlat(latitude_deg, longitude_deg)
    costs = ec.load_costs(costs_path)
    irradiation = read_irradiation(irradiation_path) if irradiation_path else None
    out = dict(tables)
    prov = dict(provenance)
    notes: list[str] = list(prov.get("clock_notes") or [])  # what the run's clock is, stated or assumed
    folder = prov.get("scenario_dir")
    site = None
    if scenario is not None:
        out["bump_locations"], out["roads"] = network_geometry(scenario.net_file, scenario.bumps)
        site = site_lonlat(out["bump_locations"])
    elif folder:
        notes.append(f"The run's scenario folder {folder} is not found from here or was not given (give "
                     "--scenario): the map was not drawn.")
    else:
        notes.append("The scenario folder is not known: the map was not drawn.")
    if latitude_deg is not None:
        site, where = (longitude_deg, latitude_deg), "given by the user"
    else:
        where = "from the network's projection (mean of the bumps)"
    if site is not None:
        prov["site_lon_lat_deg"] = [round(site[0], 6), round(site[1], 6)]
        prov["site_location"] = where
    if days_per_year is None:
        days_per_year = prov.get("days_per_year") if isinstance(prov.get("days_per_year"), Mapping) else 365.0
    if isinstance(days_per_year, Mapping) and "day_type" in out["daily"].columns:
        covered = sum(float(days_per_year.get(d, 0.0)) for d in out["daily"]["day_type"].unique())
        if covered < 365.0:
            names = ", ".join(sorted(map(str, out["daily"]["day_type"].unique())))
            notes.append(f"The run covers the day type(s) {names}: {covered:g} days of a year. Yearly energy and the "
                         f"cost of energy take the other {365 - covered:g} days to be like them (run every day "
                         "type, --day-types all, for the year).")
    prov["report_days_per_year"] = days_per_year
    if window_unexpanded(out.get("window")):
        notes.append("The simulated window has no clock, so it has no energy per day: the cost of energy and the "
                     "solar comparison were not computed (state when the simulation clock starts to expand it).")
        return out, prov, notes
    assessment = ec.assess(out["daily"], out.get("sizing"), costs=costs, irradiation=irradiation,
                           latitude_deg=None if site is None else site[1],
                           longitude_deg=None if site is None else site[0], days_per_year=days_per_year)
    out.update(assessment.tables())
    notes += assessment.notes
    if assessment.irradiation is not None and "source" in assessment.irradiation.columns:
        notes.append(f"The solar comparison's weather: {assessment.irradiation['source'].iloc[0]}.")
    prov.update(currency=costs.currency, costs_file=costs.path, cost_price_year=costs.price_year)
    if irradiation_path:
        prov["irradiation_file"] = str(irradiation_path)
    return out, prov, notes


def result_tables(result) -> dict[str, pd.DataFrame]:
    """The report tables of any result object that has them as attributes (``daily``, ``hourly``,
    ``classes``, ``sizing``, ``month_hour``, ``losses``, ``exceedance``, ``window``; those it lacks are
    left out), as :func:`page_tables` makes them."""
    return page_tables({name: getattr(result, name) for name in REPORT_FILES
                        if isinstance(getattr(result, name, None), pd.DataFrame)})
