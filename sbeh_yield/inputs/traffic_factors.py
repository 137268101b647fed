"""Traffic factors: month and day-of-week factors, growth, availability, degradation and life.

``data/traffic_factors.toml`` holds the defaults with their sources; a scenario's
``[traffic_factors]`` table overrides them (parsed when the scenario loads).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.paths import data_dir

#: Allowed deviation of the mean of the month (and day-of-week) factors from 1 [-].
FACTOR_MEAN_TOLERANCE = 0.005
#: Days of the months of a common year, January..December [d].
DAYS_IN_MONTH = (31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31)
_KEYS = ("month_factors", "day_of_week_factors", "growth_pct_per_year", "availability_pct",
         "degradation_pct_per_year", "life_years")


@dataclass(frozen=True)
class TrafficFactors:
    """Month and day-of-week traffic factors, growth, availability, degradation and life.

    Attributes
    ----------
    month_factors : tuple of 12 float
        MADT / AADT, January..December [-].
    day_of_week_factors : tuple of 7 float
        MADW / AADT, Monday..Sunday [-].
    growth_pct_per_year : float
        Traffic growth [%/a] (may be negative, > -100).
    availability_pct : float
        Share of the year in service [%].
    degradation_pct_per_year : float
        Harvester energy lost per year of age [%/a].
    life_years : int
        Device life [a].
    origin : mapping
        Key -> file the value came from.
    """

    month_factors: tuple[float, ...]
    day_of_week_factors: tuple[float, ...]
    growth_pct_per_year: float
    availability_pct: float
    degradation_pct_per_year: float
    life_years: int
    origin: Mapping[str, str] = field(default_factory=dict)


def _factors(table: Mapping, key: str, n: int, file, where: str) -> tuple[float, ...]:
    fld = f"{where}.{key}" if where else key
    v = table.get(key)
    ok = isinstance(v, list) and len(v) == n and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and x >= 0 for x in v)
    if not ok:
        raise InputError(f"expected {n} numbers >= 0, got {v!r}", file=file, field=fld)
    mean = float(np.mean(v))
    if abs(mean - 1.0) > FACTOR_MEAN_TOLERANCE:
        raise InputError(f"the {n} factors must average 1 (within {FACTOR_MEAN_TOLERANCE:g}), "
                         f"their mean is {mean:.4f}", file=file, field=fld)
    return tuple(float(x) for x in v)


def parse_traffic_factors(table: Mapping, *, file: str | Path, base: TrafficFactors | None = None,
                          where: str = "") -> TrafficFactors:
    """:class:`TrafficFactors` from a table (keys of :data:`_KEYS`) over ``base`` for missing keys.

    Bad input (a month table that is not 12 values averaging 1, a percentage outside its
    range, an unknown key) is a one-line :class:`InputError` naming ``file`` and the field.
    """
    if not isinstance(table, Mapping):
        raise InputError("expected a table", file=file, field=where or None)
    check_keys(dict(table), [*_KEYS, "sources"] if not where else _KEYS, file=file, where=where)
    values = {} if base is None else dataclasses.asdict(base)
    origin = dict(values.pop("origin", {}) or {})
    t = dict(table)
    pre = f"{where}." if where else ""
    for key in _KEYS:
        if key not in t:
            if key not in values:
                raise InputError("missing value", file=file, field=pre + key)
            continue
        if key == "month_factors":
            values[key] = _factors(t, key, 12, file, where)
        elif key == "day_of_week_factors":
            values[key] = _factors(t, key, 7, file, where)
        elif key == "life_years":
            v = number(t, key, file=file, where=where, positive=True)
            if v != int(v) or v > 100:
                raise InputError(f"expected a whole number of years 1-100, got {t[key]!r}", file=file,
                                 field=pre + key)
            values[key] = int(v)
        elif key == "growth_pct_per_year":
            v = number(t, key, file=file, where=where)
            if not -100.0 < v <= 100.0:
                raise InputError(f"must be in (-100, 100] %/a, got {t[key]!r}", file=file, field=pre + key)
            values[key] = v
        else:
            v = number(t, key, file=file, where=where, minimum=0.0)
            if v > 100.0:
                raise InputError(f"must be a percentage between 0 and 100, got {t[key]!r}", file=file,
                                 field=pre + key)
            values[key] = v
        origin[pre + key] = str(file)
    return TrafficFactors(**values, origin=origin)


def load_traffic_factors(path: str | Path | None = None) -> TrafficFactors:
    """The defaults of ``data/traffic_factors.toml`` (or ``path``); every value needs a source."""
    path = Path(path) if path is not None else data_dir() / "traffic_factors.toml"
    doc = load_toml(path)
    f = parse_traffic_factors(doc, file=path)
    sources = doc.get("sources", {})
    for key in _KEYS:
        if not str(sources.get(key, "")).strip():
            raise InputError("value has no source (add it to [sources])", file=path, field=f"sources.{key}")
    return f
