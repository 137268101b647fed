"""The yield assessment of a batch: window expansion, exceedance, seasons, lifetime and losses.

Runs after the model chain over all seeds of a run (it needs the spread across them): the
axles are re-harvested for the sensitivities (no new SUMO run). A window shorter than a day is
expanded to a day only by the scenario's stated hourly profile (:mod:`.profiles`), named in
the ``window`` table; whole days are used as they are. One design at a time (the exceedance is
per bump and design); a year needs every day type that has days in it, else the yearly figures
assume the days that ran stand for the year, and the provenance says so.

:func:`assess` does it all in one process. A batch fans its two costly parts out instead, with
the same results to the bit: the loss waterfall with its units (:func:`unit_losses`, joined by
:func:`batch_losses`) and the sensitivity's re-harvest a bump at a time (:func:`sensitivity_tasks`,
:func:`bump_sensitivity`, joined by :func:`join_sensitivities`); :func:`assess` takes both.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from sbeh_yield import columns
from sbeh_yield.inputs.clock import HOW_TO_STATE
from sbeh_yield.budgets import exceedance as ex
from sbeh_yield.budgets import losses as lo
from sbeh_yield.budgets import profiles as pr
from sbeh_yield.budgets import seasons as se
from sbeh_yield.budgets.sizing import load_devices

log = logging.getLogger(__name__)

#: The tables :func:`assess` returns, in the order the reports are written.
TABLES = columns.ASSESSMENT_REPORTS


def is_whole_days(begin_s: float, end_s: float) -> bool:
    """The window is a whole number of days starting at midnight."""
    return begin_s % 86400.0 == 0.0 and (end_s - begin_s) % 86400.0 == 0.0 and end_s > begin_s


def assess(axles: pd.DataFrame, hourly: pd.DataFrame, daily: pd.DataFrame, *, begin_s: float, end_s: float,
           drive: str, designs: dict | None = None, uncertainty: ex.Uncertainty | None = None,
           traffic_factors: se.TrafficFactors | None = None, hourly_profile: pr.HourlyProfile | None = None,
           day_types: dict | None = None, devices=None, battery=None, sensitivity: dict | None = None,
           losses: pd.DataFrame | None = None, clock_offset_s: float | None = 0.0, lanes: dict | None = None,
           scenario_file=None) -> tuple[dict[str, pd.DataFrame], list[str]]:
    """All assessment tables of a batch (see :data:`TABLES`) and notes on what they assume.

    Parameters
    ----------
    axles, hourly, daily : the batch's tables (every seed, each with ``design`` where several ran).
    begin_s, end_s : the simulated window on the simulation clock [s].
    drive : the drive the axles were harvested with.
    designs : ``{design name: Design}`` of the designs in the tables (None: loaded by name).
    uncertainty, traffic_factors, hourly_profile : the scenario's (``Scenario.uncertainty``...),
        or None for the bundled defaults (counts mode).
    day_types : ``{name: DayType}`` of the scenario (None: one day type of 365 days).
    devices, battery : sizing inputs for the loss waterfall (None: ``data/devices.toml``).
    sensitivity : ``{design name: sensitivity table}`` made elsewhere (:func:`join_sensitivities`);
        a design it lacks is re-harvested here.
    losses : the ``losses`` table made elsewhere (:func:`batch_losses`); None: made here.
    clock_offset_s : wall-clock time of simulation time 0 after local midnight [s]
        (:attr:`sbeh_yield.inputs.clock.Clock.offset_s`; 0: the simulation clock is the day's). None:
        the run has no clock, and a window shorter than a day is reported as simulated, not expanded.
    lanes : ``{bump_id: lanes}`` for the plausibility of an expanded day (default 1 lane each).
    scenario_file : named in the one-line refusal of an implausible expanded day.
    """

    notes: list[str] = []
    if not has_yield(axles, daily):
        notes.append("No vehicle crossed a bump in the simulated period: there is no yield to assess.")
        return {name: pd.DataFrame() for name in TABLES}, notes
    uncertainty = ex.load_uncertainty() if uncertainty is None else uncertainty
    factors = se.load_traffic_factors() if traffic_factors is None else traffic_factors
    profile = next(iter(pr.load_hourly_profiles().values())) if hourly_profile is None else hourly_profile
    if devices is None or battery is None:
        dev0, bat0 = load_devices()
        devices = dev0 if devices is None else devices
        battery = bat0 if battery is None else battery
    parts: dict[str, list[pd.DataFrame]] = {name: [] for name in TABLES}
    labelled = "design" in daily.columns and "design" in axles.columns
    names = sorted(daily["design"].unique()) if labelled and len(daily) else [None]
    for design in names:
        pick = (lambda df: df[df["design"] == design]) if design is not None else (lambda df: df)
        tables = _one_design(pick(axles), pick(hourly), pick(daily), begin_s, end_s, drive, designs, profile,
                             day_types, uncertainty, factors, devices, battery, notes,
                             (sensitivity or {}).get(design), losses is None,
                             _Clock(clock_offset_s, lanes or {}, scenario_file))
        for name, df in tables.items():
            if design is not None and "design" not in df.columns and len(df):
                df.insert(0, "design", design)
            parts[name].append(df)
    out = {name: pd.concat(dfs, ignore_index=True) if dfs else pd.DataFrame() for name, dfs in parts.items()}
    if losses is not None:
        out["losses"] = losses
    return out, list(dict.fromkeys(notes))


def has_yield(axles: pd.DataFrame, daily: pd.DataFrame) -> bool:
    """Whether a vehicle crossed a bump in the tables (else there is nothing to assess)."""
    return bool(len(axles)) and (daily["vehicles"].sum() if "vehicles" in daily.columns else 0) > 0


@dataclass(frozen=True)
class _Clock:
    """What the assessment needs of the run's clock: its offset (None: no clock), the bumps' lanes
    and the file a refusal names."""

    offset_s: float | None
    lanes: dict
    file: object = None


def _hhmm(seconds: float) -> str:
    s = int(round(seconds)) % 86400
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}"


def _one_design(axles, hourly, daily, begin_s, end_s, drive, designs, profile, day_types, uncertainty, factors,
                devices, battery, notes, sens=None, with_losses=True, clock: _Clock = _Clock(0.0, {})
                ) -> dict[str, pd.DataFrame]:
    out: dict[str, pd.DataFrame] = {}
    if is_whole_days(begin_s, end_s):
        day_table, hour_table = daily, _local_hours(hourly, clock.offset_s or 0.0)
        out["window"] = pd.DataFrame()
    elif clock.offset_s is None:
        out["window"] = pr.window_as_simulated(hourly, begin_s, end_s)
        notes.append(f"The simulated window {begin_s / 3600:g}-{end_s / 3600:g} h of the simulation clock has no "
                     "clock: it is reported as simulated (window.parquet), not expanded to a day, and there is no "
                     f"exceedance, month-by-hour table or lifetime; {HOW_TO_STATE}, to expand it by the hourly profile "
                     f"'{profile.name}' at its real hours.")
        for name in ("exceedance", "uncertainty", "sensitivity", "month_hour", "lifetime"):
            out[name] = pd.DataFrame()
        if with_losses:
            out["losses"] = _losses(axles, hourly, devices, battery)
        return out
    else:
        expanded = pr.expand_window(hourly, begin_s, end_s, profile, clock.offset_s)
        hours = f"{_hhmm(clock.offset_s + begin_s)}-{_hhmm(clock.offset_s + end_s)}"
        pr.check_expanded_day(expanded, clock.lanes, profile, file=clock.file, window=hours)
        out["window"] = expanded
        day_table, hour_table = pr.daily_from_window(expanded), pr.hourly_from_window(expanded, profile)
        share = float(expanded["window_share_of_day"].iloc[0]) if len(expanded) else math.nan
        notes.append(f"The simulated window {hours} ({begin_s / 3600:g}-{end_s / 3600:g} h of the simulation clock) "
                     f"is {share:.1%} of a day by the hourly profile '{profile.name}'; days and years are that window "
                     "expanded by the profile (window.parquet), not simulated.")
    present = set(day_table["day_type"]) if "day_type" in day_table.columns else set()
    weights = None
    if day_types:
        weights = {n: d.days_per_year for n, d in day_types.items() if n in present}
        missing = [n for n, d in day_types.items() if n not in present and d.days_per_year > 0]
        if missing:
            notes.append(f"Day type(s) {', '.join(missing)} did not run: the yearly figures take the "
                         f"{sum(weights.values()):g} days of those that ran as they are (run --day-types all "
                         "for the year).")
    a = ex.assess(axles, day_table, uncertainty, designs=designs, drive=drive, day_types=weights, sens=sens)
    out.update(a)
    month_hour = se.month_hour_energy(hour_table, factors, day_weights=weights)
    out["month_hour"] = month_hour
    out["lifetime"] = se.lifetime(a["exceedance"], factors)
    if with_losses:
        out["losses"] = _losses(axles, hourly, devices, battery)
    return out


def _local_hours(hourly: pd.DataFrame, offset_s: float) -> pd.DataFrame:
    """The hourly table with ``hour`` the wall clock's (the simulation clock's shifted by ``offset_s``)."""
    if not offset_s or "hour_start_s" not in hourly.columns:
        return hourly
    return hourly.assign(hour=((hourly["hour_start_s"].to_numpy(dtype=float) + offset_s) // 3600.0 % 24).astype("int64"))


def _losses(axles: pd.DataFrame, hourly: pd.DataFrame, devices, battery) -> pd.DataFrame:
    """The loss waterfall of each day type on its own (each is its own storage series)."""
    if "day_type" not in hourly.columns or hourly["day_type"].nunique() <= 1:
        return lo.loss_waterfall(axles, hourly, devices, battery)
    parts = []
    for day_type, h in hourly.groupby("day_type", sort=False):
        part = lo.loss_waterfall(axles[axles["day_type"] == day_type], h, devices, battery)
        part.insert(1, "day_type", day_type)
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


# --- the costly parts, fanned out -------------------------------------------------------------

def unit_losses(axles: pd.DataFrame, hourly: pd.DataFrame, devices=None, battery=None) -> pd.DataFrame:
    """The loss waterfall of one unit of a batch (one seed, day type and design choice; tables with
    ``seed``, ``day_type`` and ``design``), its rows labelled ``design, seed, day_type``."""

    if devices is None or battery is None:
        dev0, bat0 = load_devices()
        devices = dev0 if devices is None else devices
        battery = bat0 if battery is None else battery
    out = lo.loss_waterfall(axles, hourly, devices, battery)
    design_of = dict(zip(hourly["bump_id"].astype(str), hourly["design"]))
    out.insert(0, "design", out["bump_id"].map(design_of))
    out.insert(2, "day_type", hourly["day_type"].iloc[0] if len(hourly) else "")
    return out


def batch_losses(units: pd.DataFrame) -> pd.DataFrame:
    """The ``losses`` table of a batch from its units' (:func:`unit_losses`, concatenated in batch
    order) as :func:`assess` makes it: design by design (sorted), day types in batch order, seeds
    ascending; ``day_type`` only where a design has several."""
    parts = []
    for _, g in units.groupby("design", sort=True):
        order = np.lexsort((g["seed"].to_numpy(), pd.factorize(g["day_type"])[0]))  # stable
        g = g.iloc[order]
        parts.append(g if g["day_type"].nunique() > 1 else g.drop(columns="day_type"))
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


@dataclass(frozen=True, eq=False)
class SensitivityTask:
    """The sensitivity of some bumps of one design: their axles (every seed and day type) and
    their ranks among the design's bumps with axles (each seeds that bump's sample); with a
    ``chunk`` ``(j, k)`` the j-th of k shares of the design's re-harvest (its variants)."""

    design: str | None
    ranks: dict  #: bump_id -> rank
    axles: pd.DataFrame
    designs: dict | None
    drive: str
    uncertainty: ex.Uncertainty
    max_vehicles_per_bump: int | None = 100
    chunk: tuple[int, int] | None = None


def sensitivity_tasks(axles: pd.DataFrame, daily: pd.DataFrame, *, drive: str, designs: dict | None,
                      uncertainty: ex.Uncertainty, chunks: int = 1,
                      max_vehicles_per_bump: int | None = 100) -> list[SensitivityTask]:
    """The sensitivity's re-harvests as tasks: one per design, or ``chunks`` (> 1) per design,
    each a share of its variants (even work for a pool whatever the bumps' traffic); none
    without a yield. Vehicles are sampled per bump as :func:`assess` samples them."""
    if not has_yield(axles, daily):
        return []
    labelled = "design" in daily.columns and "design" in axles.columns
    names = sorted(daily["design"].unique()) if labelled and len(daily) else [None]
    tasks = []
    for design in names:
        picked = axles[axles["design"] == design] if design is not None else axles
        ranks = {b: i for i, b in enumerate(sorted(picked["bump_id"].unique()))}
        tasks += [SensitivityTask(design, ranks, picked, designs, drive, uncertainty, max_vehicles_per_bump,
                                  None if chunks == 1 else (j, chunks)) for j in range(chunks)]
    return tasks


def bump_sensitivity(task: SensitivityTask) -> pd.DataFrame:
    """The sensitivity rows of a task's bumps, as :func:`sbeh_yield.budgets.exceedance.sensitivity`
    gives them for those bumps among their design's (a ``chunk`` task: its share of the re-harvest)."""
    return ex.uncertainty_sensitivity(task.axles, task.uncertainty, designs=task.designs, drive=task.drive,
                                      max_vehicles_per_bump=task.max_vehicles_per_bump, bump_rank=task.ranks,
                                      chunk=task.chunk)


def join_sensitivities(tasks: list[SensitivityTask], tables: list[pd.DataFrame]) -> dict:
    """``{design: sensitivity table}`` from the tables of ``tasks``: a design's one table, or the
    rows made here from the shares of its re-harvest (the one call's rows, exactly)."""
    out: dict = {}
    shares: dict = {}
    for task, table in zip(tasks, tables):
        if task.chunk is None:
            out[task.design] = table
        else:
            shares.setdefault(task.design, (task, []))[1].append(table)
    for design, (task, parts) in shares.items():
        out[design] = ex.uncertainty_sensitivity(task.axles, task.uncertainty, designs=task.designs, drive=task.drive,
                                                 max_vehicles_per_bump=task.max_vehicles_per_bump,
                                                 bump_rank=task.ranks, harvested=_in_variant_order(parts))
    return out


def _in_variant_order(parts: list[pd.DataFrame]) -> pd.DataFrame:
    """The shares of a re-harvest in the one call's row order (variant by variant: pandas sums a
    group's rows with a compensation that depends on the order the groups interleave)."""
    joined = pd.concat(parts, ignore_index=True)
    return joined.sort_values("variant", kind="stable", ignore_index=True)


def monthly(month_hour: pd.DataFrame, energy: str = "energy_delivered_wh") -> pd.DataFrame:
    """Per bump and month the average day [kWh/d] from the month-by-hour table (for the report page)."""
    keys = [c for c in ("design", "bump_id") if c in month_hour.columns]
    g = month_hour.groupby(keys + ["month"], sort=True)[energy].sum().reset_index()
    g[f"{energy[:-3]}_kwh_per_day"] = g.pop(energy) / 1000.0
    return g


__all__ = ["assess", "monthly", "is_whole_days", "has_yield", "unit_losses", "batch_losses", "SensitivityTask",
           "sensitivity_tasks", "bump_sensitivity", "join_sensitivities", "TABLES"]
