"""Window profiles: a simulated window shorter than a day, reported as simulated and expanded by a stated profile.

Most public SUMO scenarios simulate a 1-2 h peak. Such a window's energy is reported as it was
simulated (energy per window, per hour of the window); a day is estimated from it only through
an hourly share of daily traffic (``data/hourly_profiles.toml``, or a scenario's
``[hourly_profile]`` table), whose name is written into the result. Energy is taken
proportional to traffic (elasticity to demand 1, :mod:`sbeh_yield.budgets.exceedance`).

The window's share of the day is ``sum over the hours of the window of share[hour] x (part of
the hour inside the window)``; the daily estimate is ``window energy / share``. A window of
several full days has a share equal to its number of days (the estimate is then the mean day).

The hours are the wall clock's: the window ``[begin_s, end_s)`` of the simulation clock is
``[offset_s + begin_s, offset_s + end_s)`` of the day, with ``offset_s`` the clock's start after
local midnight (:class:`sbeh_yield.inputs.clock.Clock`; a one-hour peak simulated as 0-3600 s that
starts at 08:00 takes the 08:00 share). A window without a clock is not expanded
(:func:`window_as_simulated`): it is reported as simulated, never placed at 00:00 by assumption.
The expanded day is checked against what a lane can carry (:func:`check_expanded_day`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.columns import table as column_table
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.hourly_profile import (SHARE_SUM_TOLERANCE_PCT, HourlyProfile,  # noqa: F401 (the inputs)
                                             load_hourly_profiles, parse_hourly_profile)

_ENERGIES = ("energy_wh", "energy_load_wh", "energy_delivered_wh")

def window_share_of_day(begin_s: float, end_s: float, profile: HourlyProfile) -> float:
    """Share of a day's traffic [days] in ``[begin_s, end_s)`` (simulation clock, 0 = midnight)."""
    if not (math.isfinite(begin_s) and math.isfinite(end_s) and end_s > begin_s):
        raise InputError(f"need finite begin_s < end_s, got {begin_s!r}, {end_s!r}", field="window")
    first, last = int(math.floor(begin_s / 3600.0)), int(math.ceil(end_s / 3600.0))
    k = np.arange(first, last)
    overlap = (np.minimum((k + 1) * 3600.0, end_s) - np.maximum(k * 3600.0, begin_s)) / 3600.0
    shares = np.asarray(profile.shares)[k % 24]
    return float(np.sum(shares * overlap))


def expand_window(hourly_budget_df: pd.DataFrame, begin_s: float, end_s: float,
                  profile: HourlyProfile, offset_s: float = 0.0) -> pd.DataFrame:
    """The simulated window per bump as simulated, and a daily estimate by the stated profile.

    Parameters
    ----------
    hourly_budget_df : DataFrame
        :func:`sbeh_yield.budgets.energy.hourly_budget` of the window (``seed, bump_id,
        hour_start_s, duration_s``, energies [Wh], ``vehicles``; ``day_type``/``design`` kept
        as keys where present).
    begin_s, end_s : float
        The simulated window [s] on the simulation clock.
    profile : HourlyProfile
    offset_s : float
        Wall-clock time of simulation time 0 after local midnight [s] (the clock's
        :attr:`~sbeh_yield.inputs.clock.Clock.offset_s`; 0: the simulation clock starts at midnight).

    Returns
    -------
    DataFrame
        Per (seed[, day_type, design], bump_id): ``window_begin_s, window_end_s,
        window_duration_s`` [s], ``profile`` (name), ``window_share_of_day`` [days of traffic
        in the window], ``expansion_factor`` (1 / share) [-]; for each energy ``E`` present:
        ``window_E`` [Wh in the window], ``window_E_per_hour`` [Wh/h over the window],
        ``E_per_day_estimate`` [Wh/d]; ``window_vehicles``, ``vehicles_per_day_estimate``;
        ``expanded`` (True).
    """
    share = window_share_of_day(begin_s + offset_s, end_s + offset_s, profile)
    if share <= 0:
        raise InputError(f"profile {profile.name!r} puts no traffic in the window "
                         f"[{begin_s:g}, {end_s:g}) s: no day can be estimated from it", field="profile")
    out, sums = _window_sums(hourly_budget_df, begin_s, end_s)
    out["profile"] = profile.name
    out["window_share_of_day"] = share
    out["expansion_factor"] = 1.0 / share
    for e in [e for e in _ENERGIES if e in sums]:
        out[f"{e[:-len('_wh')]}_wh_per_day_estimate"] = sums[e].to_numpy(dtype=float) / share
    if "vehicles" in sums:
        out["vehicles_per_day_estimate"] = sums["vehicles"].to_numpy(dtype=float) / share
    out["expanded"] = True
    return _ordered(out)


def window_as_simulated(hourly_budget_df: pd.DataFrame, begin_s: float, end_s: float) -> pd.DataFrame:
    """The window per bump as simulated, not expanded (a window without a clock): the columns of
    :func:`expand_window` with ``profile`` "", the share, factor and day estimates NaN and
    ``expanded`` False."""
    out, sums = _window_sums(hourly_budget_df, begin_s, end_s)
    out["profile"] = ""
    out["window_share_of_day"] = math.nan
    out["expansion_factor"] = math.nan
    for e in [e for e in _ENERGIES if e in sums]:
        out[f"{e[:-len('_wh')]}_wh_per_day_estimate"] = math.nan
    if "vehicles" in sums:
        out["vehicles_per_day_estimate"] = math.nan
    out["expanded"] = False
    return _ordered(out)


def _ordered(out: pd.DataFrame) -> pd.DataFrame:
    """The ``window`` table's columns in the registry's order."""
    order = [c for c in column_table("window").columns if c in out.columns]
    return out[order + [c for c in out.columns if c not in order]]


def _window_sums(df: pd.DataFrame, begin_s: float, end_s: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The window's columns as simulated per (seed[, day_type, design], bump_id), and the sums."""
    for col in ("seed", "bump_id", "hour_start_s", "duration_s"):
        if col not in df.columns:
            raise InputError("missing column", field=f"hourly.{col}")
    start = df["hour_start_s"].to_numpy(dtype=float)
    inside = (start + df["duration_s"].to_numpy(dtype=float) > begin_s) & (start < end_s)
    df = df[inside]
    keys = [c for c in ("seed", "day_type", "design", "bump_id") if c in df.columns]
    energies = [e for e in _ENERGIES if e in df.columns]
    sums = df.groupby(keys, sort=True)[energies + (["vehicles"] if "vehicles" in df else [])].sum().reset_index()
    hours = (end_s - begin_s) / 3600.0
    out = sums[keys].copy()
    out["window_begin_s"] = float(begin_s)
    out["window_end_s"] = float(end_s)
    out["window_duration_s"] = float(end_s - begin_s)
    for e in energies:
        out[f"window_{e}"] = sums[e].to_numpy(dtype=float)
        out[f"window_{e}_per_hour"] = sums[e].to_numpy(dtype=float) / hours
    if "vehicles" in sums:
        out["window_vehicles"] = sums["vehicles"].to_numpy()
    return out, sums


def check_expanded_day(expanded: pd.DataFrame, lanes: Mapping[str, int], profile: HourlyProfile, *,
                       file=None, field: str = "clock.start", window: str = "") -> None:
    """Refuse an expanded day no road carries: per bump, its vehicles a day over its lanes above
    ``window.vehicles_per_lane_per_day``'s range, or its busiest hour (the day times the profile's
    largest share) over its lanes above ``counts.vehicles_per_hour``'s (:mod:`sbeh_yield.bounds`).
    One line naming the bump, the figures and what to state."""
    if not len(expanded) or "vehicles_per_day_estimate" not in expanded.columns:
        return
    day = expanded.groupby("bump_id", sort=True)["vehicles_per_day_estimate"].max()
    per_day, per_hour = bounds.bound("window.vehicles_per_lane_per_day"), bounds.bound("counts.vehicles_per_hour")
    peak = max(profile.shares)
    for bump, v in day.items():
        n = max(int(lanes.get(str(bump), 1)), 1)
        lane_day, lane_peak = float(v) / n, float(v) * peak / n
        what = None
        if lane_day > per_day.high:
            what = f"{lane_day:,.0f} vehicles a day per lane (at most {per_day.high:,.0f}: {per_day.source})"
        elif lane_peak > per_hour.high:
            what = (f"{lane_peak:,.0f} vehicles in its busiest hour per lane ({peak:.1%} of the day; at most "
                    f"{per_hour.high:,.0f})")
        if what is None:  # possible: a warning line where unusual
            bounds.check("window.vehicles_per_lane_per_day", lane_day, file=file,
                         field=f"bump {bump!r}: the expanded day's vehicles per lane")
        else:
            raise InputError(f"the window{' ' + window if window else ''} expanded by the hourly profile "
                             f"'{profile.name}' gives bump {bump!r} {what}: the window's clock or the profile is "
                             "wrong; state when the simulation clock starts or a profile that fits the window",
                             file=file, field=field)


def daily_from_window(expanded: pd.DataFrame) -> pd.DataFrame:
    """The daily estimates of :func:`expand_window` shaped like a daily budget (for the exceedance).

    Returns ``seed[, day_type, design], bump_id, day`` (0), ``duration_s`` (86400: an estimated
    full day), the energies [Wh/d], ``vehicles`` and ``profile`` (the name, kept visible).
    """
    if "expanded" in expanded.columns and not expanded["expanded"].all():
        raise InputError("the window was not expanded (it has no clock): there is no day to take from it",
                         field="window.expanded")
    keys = [c for c in ("seed", "day_type", "design", "bump_id") if c in expanded.columns]
    out = expanded[keys].copy()
    out["day"] = 0
    out["duration_s"] = 86400.0
    for e in _ENERGIES:
        col = f"{e[:-len('_wh')]}_wh_per_day_estimate"
        if col in expanded.columns:
            out[e] = expanded[col].to_numpy(dtype=float)
    if "vehicles_per_day_estimate" in expanded.columns:
        out["vehicles"] = expanded["vehicles_per_day_estimate"].to_numpy(dtype=float)
    out["profile"] = expanded["profile"].to_numpy()
    return out


def hourly_from_window(expanded: pd.DataFrame, profile: HourlyProfile) -> pd.DataFrame:
    """A full estimated day, hour by hour, from :func:`expand_window`'s daily estimates.

    Hour ``k`` gets ``daily estimate x share[k]`` of the profile (the simulated hours too: the
    whole day is the profile's estimate, consistently). Shaped like an hourly budget (``seed[,
    day_type, design], bump_id, day`` 0, ``hour, hour_start_s, duration_s`` 3600, energies
    [Wh], ``vehicles``, ``profile``) so the month-by-hour table and the sizing can use it.
    """
    if "profile" not in expanded.columns or (expanded["profile"] != profile.name).any():
        raise InputError(f"the table was not expanded with profile {profile.name!r}", field="expanded.profile")
    keys = [c for c in ("seed", "day_type", "design", "bump_id") if c in expanded.columns]
    shares = np.asarray(profile.shares)
    base = expanded.loc[expanded.index.repeat(24), keys].reset_index(drop=True)
    hour = np.tile(np.arange(24), len(expanded))
    out = base.assign(day=0, hour=hour, hour_start_s=hour * 3600.0, duration_s=3600.0)
    k = np.tile(shares, len(expanded))
    for e in _ENERGIES:
        col = f"{e[:-len('_wh')]}_wh_per_day_estimate"
        if col in expanded.columns:
            out[e] = np.repeat(expanded[col].to_numpy(dtype=float), 24) * k
    if "vehicles_per_day_estimate" in expanded.columns:
        out["vehicles"] = np.repeat(expanded["vehicles_per_day_estimate"].to_numpy(dtype=float), 24) * k
    out["profile"] = profile.name
    return out
