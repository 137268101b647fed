"""The model chain: axles in -> harvest -> hourly/daily/class budgets -> device sizing.

In the spirit of pvlib's ``ModelChain``: one object holds the model choices (a design per
bump, the drive, the devices and battery) and runs the steps in the order of :data:`STEPS`,
each a method that can also be called alone. Every command uses it: a SUMO unit
(:mod:`sbeh_yield.batch.run`), the counts mode (:mod:`sbeh_yield.batch.counts`), siting and
traffic costs (:mod:`sbeh_yield.studies`) and the API. Where the axles come from (SUMO, drawn
from counts, a notebook) is not its business.

>>> chain = ModelChain.for_bumps(bumps)                       # doctest: +SKIP
>>> tables = chain.run(axles, crossings, begin_s=0, end_s=86400, seed=1)   # doctest: +SKIP
>>> tables["daily"]                                           # doctest: +SKIP
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Mapping

import pandas as pd

from sbeh_yield import columns
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.design import Design, load_design
from sbeh_yield.bounds import check_budget_results
from sbeh_yield.budgets import energy, sizing
from sbeh_yield.harvest import axles as hv
from sbeh_yield.harvest.constants import DRIVES

#: The steps in order, each a method of :class:`ModelChain`.
STEPS = ("harvest", "budgets", "size")
#: Columns of the per-axle arrivals the harvest needs (besides ``class_key``, which a
#: crossings table can supply).
AXLE_INPUT_COLUMNS = ("bump_id", "lane_index", "vehicle_id", "axle_index", "time_s", "speed_mps",
                      "axle_load_kg", "axle_model")
#: The tables :meth:`ModelChain.run` returns.
TABLES = columns.CHAIN_REPORTS


def check_drive(drive: str) -> str:
    """``drive`` if it is one the kernel has, else a one-line InputError naming the parameter ``drive``."""

    if drive not in DRIVES:
        raise InputError(f"unknown drive {drive!r} (known: {', '.join(DRIVES)})", field="drive")
    return drive


def bump_designs(bumps: pd.DataFrame, override: str | None = None,
                 loaded: Mapping[str, Design] | None = None) -> dict[str, Design]:
    """Design per bump id: the bump table's ``design`` column, or ``override`` for every bump;
    those in ``loaded`` (``Scenario.designs``: by name) are not read again."""
    names = {row.bump_id: (override or row.design) for row in bumps.itertuples()}
    known = dict(loaded or {})
    designs = {name: known.get(name) or load_design(name) for name in sorted(set(names.values()))}
    return {bump: designs[name] for bump, name in names.items()}


@dataclass
class ModelChain:
    """The model choices of a run and its steps (:data:`STEPS`).

    Parameters
    ----------
    designs : mapping bump_id -> Design (each bump's harvester).
    drive : ``"mmr"`` or ``"rigid"``.
    devices, battery : sizing inputs; None: ``data/devices.toml``.
    """

    designs: Mapping[str, Design]
    drive: str = "mmr"
    devices: Mapping | Iterable | None = None
    battery: object | None = None
    #: Labels put after ``seed`` in the budget and sizing tables (e.g. ``{"day_type": "weekday"}``);
    #: ``design`` (the bump's design name) is added when ``label_design``.
    labels: Mapping[str, object] = field(default_factory=dict)
    label_design: bool = False

    def __post_init__(self):
        check_drive(self.drive)

    @classmethod
    def for_bumps(cls, bumps: pd.DataFrame, design: str | Design | None = None, **kw) -> "ModelChain":
        """A chain with each bump's own design (or ``design`` for all of them)."""
        if isinstance(design, Design):
            return cls({b: design for b in bumps["bump_id"]}, **kw)
        return cls(bump_designs(bumps, design), **kw)

    @property
    def bumps(self) -> list[str]:
        return list(self.designs)

    # --- step 1 --------------------------------------------------------------------------------
    def harvest(self, axles: pd.DataFrame, crossings: pd.DataFrame | None = None, *,
                source: str = "traffic axles", tire: str | None = None) -> pd.DataFrame:
        """Per-axle harvest: the arrivals' columns, ``class_key`` (from ``crossings`` if the axles lack
        it), ``design``, and the kernel's results (state carried along each bump lane in time order).
        ``tire``: the tire model (None: the default, :func:`sbeh_yield.inputs.vehicles.default_tire`)."""

        has_class = "class_key" in axles.columns
        keep = list(AXLE_INPUT_COLUMNS)
        if has_class:
            keep.insert(3, "class_key")
        columns.require(axles, keep, what=source)
        table = axles[keep].copy()
        unknown = sorted(set(table["bump_id"]) - set(self.designs))
        if unknown:
            raise InputError(f"bump {unknown[0]!r} has no design in this chain", field=f"{source}.bump_id")
        table["design"] = table["bump_id"].map(lambda b: self.designs[b].name)
        by_name = {d.name: d for d in self.designs.values()}
        out = hv.harvest(table, by_name, self.drive, unit_columns=("bump_id", "lane_index"), source=source,
                         tire=tire)
        if not has_class:
            if crossings is None:
                raise InputError("axles without class_key need the crossings table", field=source)
            cls = crossings.drop_duplicates("vehicle_id").set_index("vehicle_id")["class_key"]
            out.insert(3, "class_key", out["vehicle_id"].map(cls).to_numpy())
        return out

    # --- step 2 --------------------------------------------------------------------------------
    def efficiency(self) -> dict[str, float]:
        """Power-electronics efficiency per bump [-]."""
        return {b: d.power_electronics_efficiency for b, d in self.designs.items()}

    def budgets(self, harvested: pd.DataFrame, begin_s: float, end_s: float, *,
                seeds: Iterable[int]) -> dict[str, pd.DataFrame]:
        """``hourly``, ``daily`` and ``classes`` energy budgets over ``[begin_s, end_s)`` [s]."""

        kw = dict(bumps=self.bumps, seeds=list(seeds))
        eff = self.efficiency()

        return {"hourly": check_budget_results(energy.hourly_budget(harvested, begin_s, end_s, eff, **kw)),
                "daily": check_budget_results(energy.daily_budget(harvested, begin_s, end_s, eff, **kw)),
                "classes": check_budget_results(energy.class_budget(harvested, begin_s, end_s, eff, **kw))}

    # --- step 3 --------------------------------------------------------------------------------
    def size(self, hourly: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
        """Device sizing verdicts and state-of-charge traces from an hourly budget."""

        devices, battery = self.devices, self.battery
        if devices is None or battery is None:
            dev0, bat0 = sizing.load_devices()
            devices = dev0 if devices is None else devices
            battery = bat0 if battery is None else battery
        return sizing.size_devices(hourly, devices, battery)

    # --- all of it ----------------------------------------------------------------------------
    def run(self, axles: pd.DataFrame, crossings: pd.DataFrame | None, *, begin_s: float, end_s: float,
            seed: int, source: str = "traffic axles") -> dict[str, pd.DataFrame]:
        """Every step on one seed's arrivals; returns :data:`TABLES` (each with ``seed`` first)."""
        harvested = self.harvest(axles, crossings, source=source)
        harvested.insert(0, "seed", int(seed))
        for i, (k, v) in enumerate(self.labels.items()):
            harvested.insert(1 + i, k, v)
        tables = {"axles": harvested, **self.budgets(harvested, begin_s, end_s, seeds=[int(seed)])}
        tables["sizing"], tables["soc"] = self.size(tables["hourly"])
        for name in ("hourly", "daily", "classes", "sizing", "soc"):
            self._label(tables[name])
        return tables

    def warm_up(self, other_tires: tuple[str, ...] = ()) -> None:
        """Run every step once on one made-up car axle on the first bump, results discarded:
        numba loads the compiled kernels (or compiles them on a fresh machine) and the steps'
        modules are imported; ``other_tires`` are harvested too (their kernels loaded as well).
        The traffic layer calls it while SUMO runs in a forked child."""
        if not self.designs:
            return
        bump = next(iter(self.designs))
        axle = pd.DataFrame({"bump_id": [bump], "lane_index": [0], "vehicle_id": ["warm-up"],
                             "class_key": ["car"], "axle_index": [0], "time_s": [0.0],
                             "speed_mps": [4.0], "axle_load_kg": [700.0],
                             "axle_model": ["car-front"]})
        harvested = self.harvest(axle, source="warm-up axle")  # the default tire first (a compile says its name)
        for tire in other_tires:
            self.harvest(axle, source="warm-up axle", tire=tire)
        harvested.insert(0, "seed", 0)
        self.size(self.budgets(harvested, 0.0, 3600.0, seeds=[0])["hourly"])

    def _label(self, df: pd.DataFrame) -> None:
        """Put the labels (and ``design``) after ``seed`` (in place)."""
        at = 1 if "seed" in df.columns else 0
        for k, v in self.labels.items():
            df.insert(at, k, v)
            at += 1
        if self.label_design:
            names = df["bump_id"].map({b: d.name for b, d in self.designs.items()}) \
                if "bump_id" in df.columns and len(df) else ""
            df.insert(at, "design", names)


__all__ = ["ModelChain", "STEPS", "TABLES", "bump_designs", "check_drive"]
