"""Seasons and lifetime: month-by-hour energy and the yearly energy over the device's life.

Traffic factors (``data/traffic_factors.toml``, overridable by a scenario's
``[traffic_factors]`` table, parsed when the scenario loads: ``Scenario.traffic_factors``):

- ``month_factors``: MADT / AADT of January..December (12 values, plain mean 1 within
  :data:`FACTOR_MEAN_TOLERANCE`), the inverse of the FHWA TMG's seasonal expansion factor;
- ``day_of_week_factors``: MADW / AADT of Monday..Sunday (7 values, mean 1 within the same);
- ``growth_pct_per_year`` [%/a], ``availability_pct`` [%], ``degradation_pct_per_year`` [%/a],
  ``life_years`` [a].

Energy of an hour is taken proportional to traffic (the elasticity to demand is 1,
:mod:`sbeh_yield.budgets.exceedance`): an average day of month ``m`` yields ``M_m`` times the
average day, hour by hour with the simulated day's hourly shape.

Lifetime: year ``y`` = 1..life yields ``E_1 (1 + g)^(y-1) (1 - d)^(y-1) a`` with traffic growth
``g``, degradation ``d`` and availability ``a``; ``E_1`` is the annual exceedance of
:func:`sbeh_yield.budgets.exceedance.exceedance` (every Pxx scaled alike: the relative
uncertainty is taken the same in each year, which is conservative for the lifetime sum since
the demand and model errors then add up year after year rather than averaging out).
"""

from __future__ import annotations

from typing import Iterable, Mapping

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.traffic_factors import (DAYS_IN_MONTH, FACTOR_MEAN_TOLERANCE,  # noqa: F401 (the
                                              TrafficFactors, load_traffic_factors, parse_traffic_factors)  # inputs)

def average_day_hours(hourly: pd.DataFrame, *, energy: str = "energy_delivered_wh",
                      day_weights: Mapping | None = None,
                      represents_days: Iterable[int] | None = None,
                      factors: TrafficFactors | None = None) -> pd.DataFrame:
    """Energy per hour of the year's average day per bump [Wh], from full simulated days.

    Rows are averaged over seeds and days per (day type, bump, hour); several day types are
    weighted by ``day_weights`` (name -> DayType or days a year). If the simulated day stands
    for some days of the week only (``represents_days``: 0 = Monday .. 6 = Sunday, e.g.
    ``range(5)`` for a weekday), it is divided by the mean day-of-week factor of those days.

    Returns
    -------
    DataFrame
        ``bump_id, hour, <energy>`` [Wh in that hour of the average day].
    """
    for col in ("seed", "bump_id", "day", "hour", "duration_s", energy):
        if col not in hourly.columns:
            raise InputError("missing column", field=f"hourly.{col}")
    if not np.allclose(hourly["duration_s"].to_numpy(dtype=float), 3600.0) or \
            hourly.groupby(["seed", "bump_id", "day"] + (["day_type"] if "day_type" in hourly else []))[
                "hour"].nunique().min() != 24:
        raise InputError("not full simulated days: expand a window with "
                         "sbeh_yield.budgets.profiles.expand_window first", field="hourly.duration_s")
    df = hourly.copy()
    if "day_type" not in df.columns:
        df["day_type"] = "day"
    per = df.groupby(["day_type", "bump_id", "hour"])[energy].mean().reset_index()
    types = per["day_type"].unique()
    if day_weights is None:
        if len(types) > 1:
            raise InputError("several day types: pass day_weights (their days_per_year)",
                             field="hourly.day_type")
        w = {types[0]: 1.0}
    else:
        w = {str(k): float(getattr(v, "days_per_year", v)) for k, v in day_weights.items()}
        missing = [t for t in types if t not in w]
        if missing:
            raise InputError(f"day type {missing[0]!r} has no weight", field="hourly.day_type")
    per["w"] = per["day_type"].map(w)
    per["we"] = per["w"] * per[energy]
    g = per.groupby(["bump_id", "hour"])
    out = (g["we"].sum() / g["w"].sum()).rename(energy).reset_index()
    if represents_days is not None:
        days = sorted(set(int(d) for d in represents_days))
        if not days or days[0] < 0 or days[-1] > 6:
            raise InputError(f"days of the week are 0 (Monday) .. 6 (Sunday), got {days!r}",
                             field="represents_days")
        f = load_traffic_factors() if factors is None else factors
        out[energy] = out[energy] / float(np.mean([f.day_of_week_factors[d] for d in days]))
    return out


def month_hour_energy(hourly: pd.DataFrame, factors: TrafficFactors, *,
                      energy: str = "energy_delivered_wh", day_weights: Mapping | None = None,
                      represents_days: Iterable[int] | None = None) -> pd.DataFrame:
    """The 12 x 24 month-by-hour energy table per bump.

    Parameters
    ----------
    hourly : DataFrame
        Full days of :func:`sbeh_yield.budgets.energy.hourly_budget`.
    factors : TrafficFactors
    energy : str
        Energy column [Wh].
    day_weights, represents_days : see :func:`average_day_hours`.

    Returns
    -------
    DataFrame
        ``bump_id, month`` (1-12), ``hour`` (0-23), ``days_in_month`` [d], ``month_factor`` [-],
        ``<energy>`` [Wh in that hour on an average day of the month], ``mean_power_w`` [W];
        sorted by bump, month, hour. ``sum(<energy> x days_in_month)`` over a bump is its
        year [Wh/a] (365 days x the average day, to the rounding of the month factors).
    """
    avg = average_day_hours(hourly, energy=energy, day_weights=day_weights,
                            represents_days=represents_days, factors=factors)
    months = pd.DataFrame({"month": np.arange(1, 13), "days_in_month": DAYS_IN_MONTH,
                           "month_factor": factors.month_factors})
    out = avg.merge(months, how="cross")
    out[energy] = out[energy] * out["month_factor"]
    out["mean_power_w"] = out[energy]  # Wh in one hour = mean W
    out = out[["bump_id", "month", "hour", "days_in_month", "month_factor", energy, "mean_power_w"]]
    return out.sort_values(["bump_id", "month", "hour"], kind="stable").reset_index(drop=True)


def lifetime(exceedance: pd.DataFrame, factors: TrafficFactors, *,
             energy: str = "energy_delivered_wh") -> pd.DataFrame:
    """Yearly energy over the device's life per bump, with the exceedance levels.

    Parameters
    ----------
    exceedance : DataFrame
        Output of :func:`sbeh_yield.budgets.exceedance.exceedance` (its
        ``<energy>_per_year_mean`` and ``_pXX`` columns [Wh/a] are the first year's).
    factors : TrafficFactors

    Returns
    -------
    DataFrame
        ``bump_id, year`` (1..life), ``traffic_factor`` ((1 + g)^(y-1)), ``degradation_factor``
        ((1 - d)^(y-1)), ``availability`` [-], then for ``mean`` and each ``pXX``:
        ``<energy>_per_year_<stat>`` [Wh/a] and ``cumulative_<energy>_<stat>`` [Wh] (sum of
        the years so far).
    """
    stats = [c[len(f"{energy}_per_year_"):] for c in exceedance.columns
             if c.startswith(f"{energy}_per_year_")]
    if "bump_id" not in exceedance.columns or not stats:
        raise InputError(f"missing columns bump_id, {energy}_per_year_*", field="exceedance")
    years = np.arange(1, factors.life_years + 1)
    traffic = (1.0 + factors.growth_pct_per_year / 100.0) ** (years - 1)
    degradation = (1.0 - factors.degradation_pct_per_year / 100.0) ** (years - 1)
    availability = factors.availability_pct / 100.0
    rows = []
    for r in exceedance.itertuples(index=False):
        r = r._asdict()
        block = pd.DataFrame({"bump_id": r["bump_id"], "year": years, "traffic_factor": traffic,
                              "degradation_factor": degradation, "availability": availability})
        scale = traffic * degradation * availability
        for s in stats:
            e = float(r[f"{energy}_per_year_{s}"]) * scale
            block[f"{energy}_per_year_{s}"] = e
            block[f"cumulative_{energy}_{s}"] = np.cumsum(e)
        rows.append(block)
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()
