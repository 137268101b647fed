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
from sbeh_yield.output.headline import headline, records
from sbeh_yield.output.report_inputs import result_tables
from sbeh_yield.output.reprs import Summary


@dataclass(kw_only=True, repr=False)
class Result(Summary):
    """Report tables (attributes named as the tables, unit-named columns) and ``provenance``; a
    short ``repr`` and ``_repr_html_`` (:class:`sbeh_yield.output.reprs.Summary`) with the headline."""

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

    def _summary_tables(self) -> list[tuple[str, pd.DataFrame]]:
        return list(self.tables().items())

    def _summary_headline(self) -> pd.DataFrame:
        return bump_table(self)

    def _summary_head(self) -> str:
        p = self.provenance
        what = p.get("scenario") or p.get("counts_file") or ""
        seeds = ", ".join(map(str, self.seeds))
        window = ""
        if p.get("begin_s") is not None and p.get("end_s") is not None:
            window = f", {(float(p['end_s']) - float(p['begin_s'])) / 3600.0:g} h simulated"
        bumps = self.daily["bump_id"].nunique() if "bump_id" in self.daily else 0
        return f"{what}, seed(s) {seeds}, drive {self.drive}, {bumps} bump(s){window}"


@dataclass(kw_only=True, repr=False)
class RunResult(Result):
    """A scenario run: the tables, the year, and the batch of units that made them."""

    REPORTS: ClassVar[tuple[str, ...]] = columns.RUN_REPORTS

    scenario: object
    #: bump -> Design of the first design choice.
    designs: dict
    #: Yearly budget per design and bump over the day types run (:func:`sbeh_yield.budgets.annual.annual_budget`).
    annual: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: The clock's year hour by hour per bump (:func:`sbeh_yield.budgets.calendar_year.year_hours`;
    #: empty where the day types' days a year are not the calendar's).
    year_hourly: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: The run's clock (:class:`sbeh_yield.inputs.clock.Clock`; None: a window without one).
    clock: object = None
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


@dataclass(kw_only=True, repr=False)
class CountsResult(Result):
    """A counts run: the same tables as :class:`RunResult` but the year, and the counts read."""

    REPORTS: ClassVar[tuple[str, ...]] = columns.COUNTS_REPORTS

    source: Path
    design: object
    counts: pd.DataFrame


def bump_table(result: Result) -> pd.DataFrame:
    """The per-bump headline of a result (:func:`sbeh_yield.output.headline.headline` of its report
    tables as the page reads them), the table ``run`` and ``counts`` print and ``--json`` gives:
    the same numbers as ``report.html``."""
    return headline(result_tables(result))


def bump_table_json(table: pd.DataFrame) -> str:
    """The per-bump table as a JSON array of objects (``--json``): numbers rounded to what the model
    resolves, device lists as arrays, shares and batteries as objects."""
    import json

    return json.dumps(records(table), ensure_ascii=False, allow_nan=False)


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


__all__ = ["Result", "RunResult", "CountsResult", "bump_table", "bump_table_json", "year_table"]
