"""The one result shape every command returns, and the per-bump and per-year tables printed from it.

A result is its report tables (named as in :mod:`sbeh_yield.columns`, in the order
:attr:`Result.REPORTS`) plus its provenance; :class:`RunResult` (a SUMO scenario) and
:class:`CountsResult` (measured counts) add what is particular to them. The one report writer
(:func:`sbeh_yield.output.reports.write_reports`) and :func:`bump_table` take either.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import pandas as pd

from sbeh_yield import columns

#: A device "runs" at a bump when it runs in at least this share of the seeds.
RUNS_SEED_SHARE = 0.5


@dataclass(kw_only=True)
class Result:
    """Report tables (attributes named as the tables, unit-named columns) and ``provenance``."""

    REPORTS: ClassVar[tuple[str, ...]] = ()

    seeds: tuple[int, ...]
    drive: str
    crossings: pd.DataFrame
    axles: pd.DataFrame
    hourly: pd.DataFrame
    daily: pd.DataFrame
    classes: pd.DataFrame
    summary: pd.DataFrame
    sizing: pd.DataFrame
    soc: pd.DataFrame
    provenance: dict = field(default_factory=dict)
    #: The assessment (:mod:`sbeh_yield.budgets.assessment`): empty tables where it was not computed.
    window: pd.DataFrame = field(default_factory=pd.DataFrame)
    exceedance: pd.DataFrame = field(default_factory=pd.DataFrame)
    uncertainty: pd.DataFrame = field(default_factory=pd.DataFrame)
    sensitivity: pd.DataFrame = field(default_factory=pd.DataFrame)
    month_hour: pd.DataFrame = field(default_factory=pd.DataFrame)
    lifetime: pd.DataFrame = field(default_factory=pd.DataFrame)
    losses: pd.DataFrame = field(default_factory=pd.DataFrame)

    def __post_init__(self):
        for name in self.REPORTS:  # pandas keeps attrs; the units travel with every table
            df = getattr(self, name)
            df.attrs["units"] = columns.units_of(df.columns, name)

    def tables(self) -> dict[str, pd.DataFrame]:
        """``{report name: DataFrame}`` in the order the reports are written (a table that was not
        computed, with no columns at all, e.g. ``window`` for whole days, is left out)."""
        tables = {name: getattr(self, name) for name in self.REPORTS}
        return {name: df for name, df in tables.items() if len(df.columns)}


@dataclass(kw_only=True)
class RunResult(Result):
    """A scenario run: the tables, the year, and the batch of units that made them."""

    REPORTS: ClassVar[tuple[str, ...]] = columns.RUN_REPORTS

    scenario: object
    #: bump -> Design of the first design choice.
    designs: dict
    #: Yearly budget per design and bump over the day types run (:func:`sbeh_yield.budgets.annual.annual_budget`).
    annual: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: Every day type of the scenario, and the names of those this run covers.
    day_types: dict = field(default_factory=dict)
    day_types_run: tuple[str, ...] = ()
    #: The batch: its units, and the keys of those run now and of those found in the store.
    units: list = field(default_factory=list)
    ran: list = field(default_factory=list)
    reused: list = field(default_factory=list)
    #: The combined tables grouped by unit design choice (None: each bump's own) -> bump -> Design.
    design_choices: dict = field(default_factory=dict)
    #: SUMO's warnings and errors by kind over the batch (written as ``sumo.log``).
    sumo_log: str = ""
    #: Counted against simulated per station, hour and class (:mod:`sbeh_yield.budgets.demand_fit`);
    #: no columns without counts in the scenario's ``[demand]``.
    demand_fit: pd.DataFrame = field(default_factory=pd.DataFrame)


@dataclass(kw_only=True)
class CountsResult(Result):
    """A counts run: the same tables as :class:`RunResult` but the year, and the counts read."""

    REPORTS: ClassVar[tuple[str, ...]] = columns.COUNTS_REPORTS

    source: Path
    design: object
    counts: pd.DataFrame


def bump_table(result: Result) -> pd.DataFrame:
    """The per-bump summary printed at the end of a run, per design and day type where several ran.

    Per seed: vehicles and energy per simulated day; then the mean over seeds. A window shorter
    than a day is never scaled to a day by its length: the day is the window expanded by the
    stated hourly profile (the ``window`` table; its name in the ``profile`` column), and the
    window's own energy is shown beside it (``kwh_in_window``). A device is listed under ``runs``
    when it runs in at least :data:`RUNS_SEED_SHARE` of the seeds.
    """
    daily = result.daily
    keys = [k for k in ("design", "day_type") if k in daily.columns] + ["bump_id"]
    clipped = daily["clipped_energy_wh"] if "clipped_energy_wh" in daily else pd.Series(0.0, index=daily.index)
    per_seed = daily.assign(clipped_energy_wh=clipped).groupby(keys + ["seed"], sort=True).agg(
        energy_wh=("energy_wh", "sum"), vehicles=("vehicles", "sum"), duration_s=("duration_s", "sum"),
        energy_load_wh=("energy_load_wh", "sum"), clipped_energy_wh=("clipped_energy_wh", "sum"))
    days = per_seed["duration_s"].to_numpy() / 86400.0
    per_seed["kwh_per_day"] = per_seed["energy_wh"].to_numpy() / 1000.0 / days
    per_seed["vehicles_per_day"] = per_seed["vehicles"].to_numpy() / days
    per_seed["clipped_kwh_per_day"] = per_seed["clipped_energy_wh"].to_numpy() / 1000.0 / days
    per_seed["clipped_share"] = clipped_share(per_seed["energy_load_wh"], per_seed["clipped_energy_wh"])
    window = getattr(result, "window", None)
    if window is not None and len(window):
        w = window.set_index(keys + ["seed"])
        per_seed["kwh_in_window"] = per_seed["energy_wh"].to_numpy() / 1000.0
        per_seed["kwh_per_day"] = w["energy_wh_per_day_estimate"].reindex(per_seed.index).to_numpy() / 1000.0
        per_seed["vehicles_per_day"] = w["vehicles_per_day_estimate"].reindex(per_seed.index).to_numpy()
    cols = ["kwh_per_day", "vehicles_per_day", "clipped_kwh_per_day", "clipped_share"] + (
        ["kwh_in_window"] if "kwh_in_window" in per_seed else [])
    means = per_seed.groupby(level=keys, sort=False)[cols].mean()
    order = daily[keys].drop_duplicates()
    means = means.reindex(pd.MultiIndex.from_frame(order) if len(keys) > 1 else pd.Index(order[keys[0]]))
    classes = result.classes.groupby(keys + ["class_key"])["energy_wh"].sum()
    sz = result.sizing
    runs = sz[sz["verdict_code"] == "runs"].groupby(keys + ["device"]).size() / len(result.seeds)
    can_run = runs[runs >= RUNS_SEED_SHARE].reset_index().groupby(keys)["device"].agg(
        lambda d: ", ".join(sorted(d)))
    rows = []
    for key, row in means.iterrows():
        key = key if isinstance(key, tuple) else (key,)
        out = dict(zip(keys, key))
        out.update(vehicles_per_day=row["vehicles_per_day"], kwh_per_day=row["kwh_per_day"],
                   mean_power_w=row["kwh_per_day"] * 1000.0 / 24.0,
                   clipped_kwh_per_day=row["clipped_kwh_per_day"], clipped_share=row["clipped_share"],
                   **({"kwh_in_window": row["kwh_in_window"],
                       "profile": str(window["profile"].iloc[0])} if "kwh_in_window" in row else {}),
                   share_by_class=_top_classes(classes, key), runs=can_run.get(key if len(key) > 1 else key[0], "-"))
        rows.append(out)
    table = pd.DataFrame(rows)
    for col in ("design", "day_type"):  # show them only where they tell bumps apart
        if col in table and table[col].nunique() <= 1:
            table = table.drop(columns=col)
    return table


#: ``sbeh-yield run`` shows the energy the ratings clip at a bump where it is above this share.
CLIPPED_SHOWN_SHARE = 0.01


def clipped_share(load_wh, clipped_wh):
    """Share of the load-side energy the ratings clip: ``clipped / (converter + clipped)`` (0 where none)."""
    import numpy as np

    load = np.asarray(load_wh, dtype=float)
    clip = np.asarray(clipped_wh, dtype=float)
    total = load + clip
    return np.divide(clip, total, out=np.zeros_like(total), where=total > 0)


def bump_table_json(table: pd.DataFrame) -> str:
    """The per-bump table as a JSON array of objects (``--json``)."""
    return table.to_json(orient="records", double_precision=6)


def _top_classes(classes: pd.Series, key: tuple) -> str:
    """The three classes with the most energy at one bump, with their shares."""
    if not len(classes):
        return ""
    try:
        energy = classes.loc[key]
    except KeyError:
        return ""
    total = energy.sum()
    if not total > 0:
        return ""
    top = (energy / total).sort_values(ascending=False, kind="stable").head(3)
    return ", ".join(f"{k} {v:.0%}" for k, v in top.items())


def year_table(result: RunResult) -> pd.DataFrame | None:
    """Per bump (and design): vehicles and kWh a year, mean and 10th-90th percentile across seeds; None
    unless every day type of the scenario ran (a part of the year is not a year)."""
    annual = getattr(result, "annual", None)
    if not getattr(result, "day_types", None) or set(result.day_types_run) != set(result.day_types) \
            or annual is None or not len(annual):
        return None
    a = annual
    table = pd.DataFrame({
        "design": a["design"], "bump_id": a["bump_id"],
        "vehicles_per_year": a["vehicles_per_year_mean"],
        "kwh_per_year": a["energy_wh_per_year_mean"] / 1000.0,
        "kwh_per_year_seed_p10": a["energy_wh_per_year_seed_p10"] / 1000.0,
        "kwh_per_year_seed_p90": a["energy_wh_per_year_seed_p90"] / 1000.0,
        "delivered_kwh_per_year": a["energy_delivered_wh_per_year_mean"] / 1000.0})
    return table.drop(columns="design") if table["design"].nunique() <= 1 else table


__all__ = ["Result", "RunResult", "CountsResult", "bump_table", "year_table", "RUNS_SEED_SHARE"]
