"""Day types: demand variants of a scenario (weekday, Saturday, Sunday, holiday) and their days a year.

A scenario may name its day types in ``scenario.toml``::

    [day_types.weekday]
    days_per_year = 251            # the scenario's own route files at their own demand
    [day_types.saturday]
    days_per_year = 52
    scale = 0.6                    # SUMO's --scale: every route file's demand times 0.6
    [day_types.holiday]
    days_per_year = 10
    routes = ["traffic.rou.xml"]   # another set of route files (relative to the folder)
    scale = 0.4
    days = ["holiday"]             # which dates it stands for (default: what its name says,
                                   # sbeh_yield.inputs.calendar.NAMED_DAYS)

With a stated ``[clock]`` (:mod:`sbeh_yield.inputs.clock`) ``days_per_year`` may be left out: it is
then the number of dates of the clock's year that the day type stands for
(:mod:`sbeh_yield.inputs.calendar`, public holidays of the clock's country).

Each day type is a route-file set (default: the scenario's own), a demand scaling factor
(SUMO's ``--scale``, default 1) or both, and a number of days in a year (a number >= 0; they
may add up to at most 366). A scenario without the table has one day type, ``day``, of 365
days, with its own demand. The first day type listed is the reference: a run without
``day_types`` runs only it.

The yearly energy is ``sum over day types of days_per_year x energy per simulated day``, per
seed; a simulated window shorter than a day gives the yearly yield of that window of each day,
not an extrapolation.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.calendar import parse_days
from sbeh_yield.inputs.tomlio import check_keys, number, resolve_path
from sbeh_yield.inputs.sumocfg import read_sumocfg, write_config

#: Name of the only day type of a scenario that names none.
DEFAULT_NAME = "day"
DAYS_PER_YEAR = 365.0
MAX_DAYS_PER_YEAR = 366.0
_KEYS = {"days_per_year", "scale", "routes", "description", "days"}


@dataclass(frozen=True)
class DayType:
    """One demand variant: ``route_files`` (None: the scenario's own), SUMO ``scale`` [1], days a year [d];
    with its own route files, ``vtypes``: their vehicle types (read and checked when the scenario loads)."""

    name: str
    days_per_year: float
    scale: float = 1.0
    route_files: tuple[Path, ...] | None = None
    vtypes: Any = field(default=None, compare=False, repr=False)
    #: Which dates it stands for (weekday names, "holiday"; :mod:`sbeh_yield.inputs.calendar`); None: not said.
    days: tuple[str, ...] | None = field(default=None, compare=False)
    #: Whether ``days_per_year`` was stated (else the default, or the calendar's count).
    days_stated: bool = field(default=True, compare=False)

    def spec(self) -> dict:
        """What changes the traffic (for content hashes): the demand, not the day count."""
        return {"name": self.name, "scale": self.scale,
                "routes": None if self.route_files is None else [p.name for p in self.route_files]}


def parse_day_types(table, *, file: Path, folder: Path, calendar: bool = False) -> dict[str, DayType]:
    """The day types of a ``[day_types]`` table in file order (``{"day": 365 days}`` if None);
    route files are relative to ``folder`` (their vTypes are read by the scenario's loader).

    Raises :class:`InputError` naming ``file`` and the field for an unknown key, a missing or
    negative ``days_per_year``, a ``scale`` <= 0, a missing route file, or days that add up to
    more than 366. With ``calendar`` (a stated clock) ``days_per_year`` may be missing (NaN here:
    :func:`sbeh_yield.inputs.calendar.apply_calendar` counts it).
    """
    if table is None:
        return {DEFAULT_NAME: DayType(DEFAULT_NAME, DAYS_PER_YEAR, days=parse_days(None, DEFAULT_NAME, file=file,
                                                                                     field=""), days_stated=False)}
    if not isinstance(table, dict) or not table:
        raise InputError("expected a table of day types like [day_types.weekday]", file=file,
                         field="day_types")
    out = {}
    for name, spec in table.items():
        where = f"day_types.{name}"
        if not isinstance(spec, dict):
            raise InputError("expected a table (days_per_year, scale, routes)", file=file, field=where)
        check_keys(spec, _KEYS, file=file, where=where)
        stated = "days_per_year" in spec or not calendar
        days = number(spec, "days_per_year", file=file, where=where, minimum=0.0) if stated else math.nan
        scale = number(spec, "scale", file=file, where=where, positive=True, default=1.0)
        routes = None
        if "routes" in spec:
            routes = _route_files(folder, spec["routes"], file, f"{where}.routes")
        out[name] = DayType(str(name), days, scale, routes,
                            days=parse_days(spec.get("days"), str(name), file=file, field=f"{where}.days"),
                            days_stated=stated)
    total = sum(d.days_per_year for d in out.values() if d.days_stated)
    if total > MAX_DAYS_PER_YEAR:
        raise InputError(f"days_per_year add up to {total:g} (at most {MAX_DAYS_PER_YEAR:g})",
                         file=file, field="day_types")
    return out


def _route_files(base: Path, value, file: Path, field: str) -> tuple[Path, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(v, str) and v.strip() for v in value):
        raise InputError(f"expected a non-empty list of file names, got {value!r}", file=file, field=field)
    paths = []
    for i, rel in enumerate(value):
        p = resolve_path(base / rel, file, f"{field}[{i}]")
        if not p.is_file():
            raise InputError(f"file not found: {p}", file=file, field=f"{field}[{i}]")
        paths.append(p)
    return tuple(paths)


def select(day_types: dict[str, DayType], names: str | Sequence[str] | None) -> list[DayType]:
    """Day types to run: None = the first (reference) one, ``"all"`` = every one, else by name."""
    if names is None:
        return [next(iter(day_types.values()))]
    if isinstance(names, str):
        names = list(day_types) if names == "all" else [n.strip() for n in names.split(",") if n.strip()]
    unknown = [n for n in names if n not in day_types]
    if unknown or not names:
        raise InputError(f"unknown day type {unknown[0] if unknown else ''!r} (known: all, "
                         f"{', '.join(day_types)})", field="day_types")
    return [day_types[n] for n in dict.fromkeys(names)]


def input_files(scenario, day_type: DayType) -> list[Path]:
    """Every file the traffic of ``day_type`` reads."""
    routes = scenario.route_files if day_type.route_files is None else day_type.route_files
    files = [scenario.bump_file, scenario.net_file, *routes, *scenario.additional_files]
    if scenario.sumo_config is not None:
        files.append(scenario.sumo_config)
    demand = getattr(scenario, "demand", None)
    return files + (demand.files() if demand is not None else [])


def scenario_for(scenario, day_type: DayType, workdir: Path | None = None):
    """The scenario as SUMO must run it on a day of ``day_type``.

    Other route files replace the scenario's, with the vTypes the scenario's loader read from
    them (:attr:`DayType.vtypes`). A ``scale`` other than 1 multiplies the configuration's own
    (SUMO's ``--scale``, default 1) in the options SUMO gets from the configuration
    (:mod:`sbeh_yield.inputs.sumocfg`); net, routes, additionals, period and seed are set on the
    command line by the traffic layer. ``workdir`` is no longer needed (kept for callers).
    """
    sc = scenario
    if day_type.route_files is not None:
        if day_type.vtypes is None:
            raise ValueError(f"day type {day_type.name!r} has its own route files but no vtypes "
                             "(the scenario's loader reads them)")
        sc = dataclasses.replace(sc, route_files=day_type.route_files, vtypes=day_type.vtypes)
    if day_type.scale != 1.0:
        sc = dataclasses.replace(sc, sumo_options=scaled_options(sc.sumo_options, day_type.scale))
    return sc


def scaled_options(options: dict[str, str], scale: float) -> dict[str, str]:
    """SUMO options with the demand scaled by ``scale`` (times the options' own ``scale``)."""
    own = float(options.get("scale", "1"))
    return {**options, "scale": repr(own * float(scale))}


def write_scaled_config(config: Path | None, scale: float, path: Path) -> Path:
    """A SUMO configuration with ``config``'s options (as SUMO runs them: ignored options left
    out, input files absolute; net, routes, additionals, period and seed are set on the command
    line) and its demand scaled by ``scale``."""

    options = {} if config is None else read_sumocfg(config, warn=False).options
    return write_config(scaled_options(options, scale), path)


__all__ = ["DayType", "parse_day_types", "select", "scenario_for", "input_files", "write_scaled_config", "DEFAULT_NAME"]
