"""The run on the calendar: tz-aware timestamps beside the simulation clock, and the year's 8760 hours.

Each day type's simulated period is placed on its own date: the first date of the clock's year,
on or after the clock's start, that the day type stands for (:mod:`sbeh_yield.inputs.calendar`;
the start's own date for the first day type when it is one of its dates), at the clock's local
time. The tables then get, beside ``time_s``/``hour_start_s``/``day``, the wall-clock time
(:data:`STAMPS`).

The year's hourly series (:func:`year_hours`, ``year_hourly.parquet`` and ``year_hourly.csv``):
one row per hour of the clock's year in its standard time (8760, or 8784 in a leap year: the
fixed UTC offset the zone has outside daylight saving time, as in TMY and SAM weather files),
per bump the mean over seeds of its day type's simulated day at that hour of the local wall
clock (daylight saving time applied: a morning peak at 08:00 in summer is 07:00 standard time).
The sum over the year equals the ``annual`` table's mean year when the day types' days a year are
the calendar's (a stated ``days_per_year`` that differs keeps the series from being laid).
"""

from __future__ import annotations

import datetime as dt
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield.inputs.calendar import YearCalendar

#: The timestamp column each table gets, and the simulation-clock column it is made from (``soc``
#: has none: its days are the sizing's repeats of a simulated day, not dates).
STAMPS = {"crossings": ("time_local", "time_s"), "axles": ("time_local", "time_s"),
          "hourly": ("hour_start_local", "hour_start_s"), "daily": ("day_start_local", "day"),
          "classes": ("day_start_local", "day"), "losses": ("day_start_local", "day"),
          "window": ("window_begin_local", "window_begin_s")}
_ENERGIES = ("energy_wh", "energy_delivered_wh")


def day_type_clocks(clock, cal: YearCalendar | None, names) -> dict:
    """``{day type: Clock}``: the clock moved to each day type's first date on or after its start."""
    out = {}
    for name in names:
        date = cal.first_date(name, clock.start.date()) if cal is not None else None
        out[name] = clock if date is None or date == clock.start.date() else clock.shifted_to(date)
    return out


def add_timestamps(tables: Mapping[str, pd.DataFrame], clocks: Mapping) -> dict[str, pd.DataFrame]:
    """The tables of :data:`STAMPS` with their timestamp column inserted after the clock column
    (``window`` also gets ``window_end_local``); rows of a day type without a clock get NaT."""
    out = dict(tables)
    for name, (col, source) in STAMPS.items():
        df = out.get(name)
        if df is None or not len(df.columns) or source not in df.columns:
            continue
        out[name] = _stamped(df, col, source, clocks)
        if name == "window":
            out[name] = _stamped(out[name], "window_end_local", "window_end_s", clocks)
    return out


def _stamped(df: pd.DataFrame, col: str, source: str, clocks: Mapping) -> pd.DataFrame:
    seconds = df[source].to_numpy(dtype=float) * (86400.0 if source == "day" else 1.0)
    kinds = df["day_type"].astype(str).to_numpy() if "day_type" in df.columns else np.full(len(df), "")
    first = next(iter(clocks.values()))
    ns = np.full(len(df), np.iinfo(np.int64).min, dtype=np.int64)  # NaT
    for kind in pd.unique(kinds):
        clock = clocks.get(kind, first if len(clocks) == 1 or not kind else None)
        if clock is not None:
            pick = kinds == kind
            ns[pick] = clock.timestamps(seconds[pick]).tz_convert("UTC").as_unit("ns").asi8
    stamps = pd.DatetimeIndex(ns.view("M8[ns]")).tz_localize("UTC").tz_convert(first.timezone)
    out = df.drop(columns=col) if col in df.columns else df.copy()
    out.insert(list(out.columns).index(source) + 1, col, stamps)
    return out


def standard_offset(tz: str, year: int) -> dt.timedelta:
    """The zone's UTC offset outside daylight saving time in ``year`` (on 1 January: its offset less
    the daylight saving time then, for zones of either hemisphere)."""
    from zoneinfo import ZoneInfo

    moment = dt.datetime(year, 1, 1, 12, tzinfo=ZoneInfo(tz))
    return moment.utcoffset() - (moment.dst() or dt.timedelta(0))


def _fixed_zone(offset: dt.timedelta) -> dt.timezone:
    return dt.timezone(offset)


def year_hours(hourly: pd.DataFrame, clock, cal: YearCalendar) -> pd.DataFrame:
    """The year's hourly series per (design, bump): ``design, bump_id, time_local`` (start of the
    hour, the zone's standard time), ``day_type``, ``energy_wh, energy_delivered_wh`` [Wh in the
    hour], ``vehicles_mean`` (mean over seeds).

    ``hourly`` holds whole simulated days (every seed of each day type); the clock must start on
    a full hour (its hour bins are then the wall clock's). A date no day type stands for gets 0.
    """
    keys = [k for k in ("design", "bump_id") if k in hourly.columns]
    h = hourly.copy()
    if "day_type" not in h.columns:
        h["day_type"] = next(iter(cal.counts), "day")
    h["local_hour"] = ((h["hour_start_s"].to_numpy(dtype=float) + clock.offset_s) // 3600.0 % 24).astype(int)
    values = [c for c in (*_ENERGIES, "vehicles") if c in h.columns]
    # the mean day of each (design, bump, day type) by local hour: mean over the days of a seed, then the seeds
    per_seed = h.groupby(keys + ["day_type", "seed", "local_hour"], sort=True)[values].mean()
    profile = per_seed.groupby(level=keys + ["day_type", "local_hour"], sort=True).mean()
    year = cal.year
    zone = _fixed_zone(standard_offset(clock.timezone, year))
    std = pd.date_range(dt.datetime(year, 1, 1, tzinfo=zone), dt.datetime(year + 1, 1, 1, tzinfo=zone),
                        freq="h", inclusive="left")
    wall = std.tz_convert(clock.timezone)
    kind_of = dict(zip(cal.table["date"], cal.table["day_type"]))
    # a standard hour whose wall date is in the next year (31 Dec, 23:00 in summer time never happens
    # in the north; in the south it may): take the year's last date's day type
    last = cal.table["day_type"].iloc[-1]
    kinds = np.array([kind_of.get(d, last) for d in wall.date])
    hours = wall.hour.to_numpy()
    frames = []
    for key, g in profile.groupby(level=keys, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        g = g.droplevel(keys)
        idx = pd.MultiIndex.from_arrays([kinds, hours], names=["day_type", "local_hour"])
        vals = g.reindex(idx).fillna(0.0)
        block = pd.DataFrame({**dict(zip(keys, key)), "time_local": std, "day_type": kinds})
        for c in values:
            block["vehicles_mean" if c == "vehicles" else c] = vals[c].to_numpy(dtype=float)
        frames.append(block)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def year_hours_csv(year: pd.DataFrame, energy: str = "energy_delivered_wh") -> pd.DataFrame:
    """The series wide for SAM and pvlib: ``time_local`` then one column per (design,) bump,
    ``<energy>:<bump_id>`` (``<energy>:<design>:<bump_id>`` with several designs) [Wh in the hour]."""
    several = "design" in year.columns and year["design"].nunique() > 1
    label = (year["design"].astype(str) + ":" + year["bump_id"].astype(str)) if several else year["bump_id"].astype(str)
    wide = year.assign(_c=energy + ":" + label).pivot(index="time_local", columns="_c", values=energy)
    wide.columns.name = None
    order = list(dict.fromkeys(energy + ":" + label))
    return wide[order].reset_index()


__all__ = ["STAMPS", "day_type_clocks", "add_timestamps", "year_hours", "year_hours_csv", "standard_offset"]
