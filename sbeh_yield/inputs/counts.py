"""Measured traffic counts instead of a SUMO scenario: the counts CSV read and turned into crossings and axles.

The counts file
---------------
A CSV file (UTF-8; blank lines and lines starting with ``#`` are ignored) with one row per
hour and vehicle class, and a header naming the columns:

``hour``
    ``0``-``23`` (one day), or an ISO 8601 timestamp at the start of the hour
    (``2024-05-14T07:00``; several days allowed, day 0 = the earliest date). Timestamps are
    read as wall-clock hours (no time-zone conversion).
``class``
    one of our class keys (``data/vehicle_classes.toml``): ``passenger_car, suv, van, bus,
    coach, rigid_truck, articulated_truck, motorcycle, emergency``.
``count``
    vehicles of that class crossing the bump in that hour, an integer >= 0.
speed, either ``speed_mean_kmh,speed_sd_kmh`` or ``speed_p15_kmh,speed_p50_kmh,speed_p85_kmh``
    the spot-speed statistics of that class in that hour [km/h] (blank where ``count`` is 0).
``bump_id`` (optional)
    several bumps (or lanes: one harvester cover per bump id) in one file; default ``b1``.

Every (bump, day) needs a row for each hour 0-23 (``count`` 0 for an hour without
traffic); a (bump, hour, class) may appear only once. Any bad value is an
:class:`~sbeh_yield.errors.InputError` naming the file and the line.

Drawing crossings (deterministic from the seed)
-----------------------------------------------
Every draw comes from ``numpy.random.default_rng`` seeded by a blake2b hash of
(seed, bump, day, hour[, class]), so a row's vehicles do not change when another row does.

- Speeds: ``mean, sd`` is a normal distribution; ``p15, p50, p85`` is the two-piece
  (split) normal with median ``p50`` and standard deviations ``(p50 - p15) / z`` below and
  ``(p85 - p50) / z`` above, ``z = Phi^-1(0.85) = 1.0364``, which reproduces all three
  percentiles exactly. Both are truncated to speeds > 0 (inverse-CDF draw on the truncated
  range) and floored at :data:`sbeh_yield.bounds.MIN_SPEED_MPS`.
- ``crossing_speed_kmh``: without it the file's speeds are the speeds over the bump (counts
  taken at the bump). With it they are road speeds and drivers slow for the bump: each
  vehicle's speed is scaled by ``min(1, V / p85)`` of its row's distribution, i.e. the bump's
  crossing speed ``V`` becomes the 85th-percentile crossing speed (the usual design speed of
  traffic calming) and the spread is kept.
- Arrivals: the hour's vehicles (all classes) in random order, each occupying the bump for
  ``h = (length + MIN_GAP_M) / speed`` (class reference length, SUMO's default 2.5 m gap);
  arrival times are a Poisson process conditioned on the count, with these minimum
  headways: ``t_i = start + u_(i) + sum_{j<i} h_j`` with ``u_(i)`` sorted uniforms on
  ``[0, 3600 - sum h)``. So one vehicle's axles never interleave with the next one's, and
  every axle falls inside its hour. An hour whose vehicles cannot fit is an error.
- Masses and axles: :func:`sbeh_yield.inputs.vehicles.axles_table` with vehicle ids
  ``<bump>/d<day>h<hour>/<class>/<index>`` (stable: the same row and seed give the same
  vehicles), class reference lengths, mass drawn in the class range.
"""

from __future__ import annotations

import csv
import hashlib
import math
from datetime import datetime
from pathlib import Path
from statistics import NormalDist
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.bounds import MIN_SPEED_MPS
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.validate import check_seed
from sbeh_yield.inputs.csvtable import first_duplicate, read_text
from sbeh_yield.inputs.vehicles import axles_table, load_vehicle_classes

#: Standstill gap between consecutive vehicles at the bump (SUMO's default ``minGap``) [m].
MIN_GAP_M = 2.5
#: Phi^-1(0.85): the standard normal's 85th percentile.
Z85 = NormalDist().inv_cdf(0.85)
DEFAULT_BUMP = "b1"
SECONDS_PER_HOUR = 3600.0
KMH_PER_MPS = 3.6

MEAN_SD = ("speed_mean_kmh", "speed_sd_kmh")
PERCENTILES = ("speed_p15_kmh", "speed_p50_kmh", "speed_p85_kmh")
COLUMNS = ("hour", "class", "count", "bump_id", *MEAN_SD, *PERCENTILES)

#: Columns of the validated counts table (:func:`read_counts`).
COUNT_COLUMNS = ("bump_id", "day", "hour", "class_key", "count", "speed_median_kmh", "speed_sd_low_kmh",
                 "speed_sd_high_kmh", "line")


# ----------------------------------------------------------------------------- reading

def _rows(path: Path) -> tuple[list[str], list[tuple[int, list[str]]]]:
    """Header and (line number, cells) of the data rows; comments and blank lines skipped."""

    text = read_text(path)
    header, rows = None, []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = [c.strip() for c in next(csv.reader([line]))]
        if header is None:
            header = [c.lower() for c in cells]
            header_line = number
        else:
            rows.append((number, cells))
    if header is None:
        raise InputError("empty file (no header)", file=path)
    _check_header(header, path, header_line)
    if not rows:
        raise InputError("no data rows", file=path)
    return header, rows


def _check_header(header: list[str], path: Path, line: int) -> None:
    where = f"line {line}"
    for col in header:
        if col not in COLUMNS:
            raise InputError(f"unknown column {col!r} (allowed: {', '.join(COLUMNS)})", file=path, field=where)
    dup = [c for c in set(header) if header.count(c) > 1]
    if dup:
        raise InputError(f"column {dup[0]!r} appears twice", file=path, field=where)
    for col in ("hour", "class", "count"):
        if col not in header:
            raise InputError(f"missing column {col!r}", file=path, field=where)
    has_mean = [c in header for c in MEAN_SD]
    has_pct = [c in header for c in PERCENTILES]
    if any(has_mean) and any(has_pct):
        raise InputError("give either speed_mean_kmh,speed_sd_kmh or speed_p15_kmh,speed_p50_kmh,"
                         "speed_p85_kmh, not both", file=path, field=where)
    if not all(has_mean) and not all(has_pct):
        group = MEAN_SD if any(has_mean) else PERCENTILES
        missing = [c for c in group if c not in header] if any(has_mean) or any(has_pct) else list(group)
        raise InputError(f"missing speed column(s) {', '.join(missing)} (speed statistics are either "
                         f"{','.join(MEAN_SD)} or {','.join(PERCENTILES)})", file=path, field=where)


def _speed(cell: str, path: Path, line: int, col: str, minimum: float, strict: bool) -> float:
    try:
        v = float(cell)
    except ValueError:
        raise InputError(f"expected a number, got {cell!r}", file=path, field=f"line {line}, {col}") from None
    if not math.isfinite(v) or (v <= minimum if strict else v < minimum):
        op = ">" if strict else ">="
        raise InputError(f"must be a finite number {op} {minimum:g}, got {cell!r}", file=path,
                         field=f"line {line}, {col}")
    return bounds.check("counts.speed_sd_kmh" if col == "speed_sd_kmh" else "counts.speed_kmh", v,
                        file=path, field=f"line {line}, {col}")


def _count(cell: str, path: Path, line: int) -> int:
    try:
        v = float(cell)
    except ValueError:
        raise InputError(f"expected an integer >= 0, got {cell!r}", file=path, field=f"line {line}, count") from None
    if not math.isfinite(v) or v < 0 or v != int(v):
        raise InputError(f"must be an integer >= 0, got {cell!r}", file=path, field=f"line {line}, count")
    return int(bounds.check("counts.vehicles_per_hour", v, file=path, field=f"line {line}, count"))


def _hour(cell: str, path: Path, line: int) -> int | datetime:
    """An hour 0-23 or an ISO timestamp on the hour."""
    try:
        h = int(cell)
    except ValueError:
        pass
    else:
        if not 0 <= h <= 23:
            raise InputError(f"hour must be 0-23, got {cell!r}", file=path, field=f"line {line}, hour")
        return h
    try:
        t = datetime.fromisoformat(cell)
    except ValueError:
        raise InputError(f"expected an hour 0-23 or an ISO timestamp like 2024-05-14T07:00, got {cell!r}",
                         file=path, field=f"line {line}, hour") from None
    if (t.minute, t.second, t.microsecond) != (0, 0, 0):
        raise InputError(f"timestamp must be at the start of an hour, got {cell!r}", file=path,
                         field=f"line {line}, hour")
    return t.replace(tzinfo=None)


def _speed_params(get, path: Path, line: int, mode: str) -> tuple[float, float, float]:
    """(median, sd below, sd above) [km/h] of the row's speed distribution."""
    if mode == "mean_sd":
        mean = _speed(get("speed_mean_kmh"), path, line, "speed_mean_kmh", 0.0, strict=True)
        sd = _speed(get("speed_sd_kmh"), path, line, "speed_sd_kmh", 0.0, strict=False)
        return mean, sd, sd
    p15, p50, p85 = (_speed(get(c), path, line, c, 0.0, strict=True) for c in PERCENTILES)
    if not p15 <= p50 <= p85:
        raise InputError(f"percentiles must satisfy p15 <= p50 <= p85, got {p15:g}, {p50:g}, {p85:g}",
                         file=path, field=f"line {line}, speed_p15_kmh..speed_p85_kmh")
    return p50, (p50 - p15) / Z85, (p85 - p50) / Z85


def read_counts(path: str | Path, classes: Mapping | None = None) -> pd.DataFrame:
    """Read and validate a counts CSV (format in the module docstring).

    Parameters
    ----------
    path : the CSV file.
    classes : vehicle classes (default: :func:`sbeh_yield.inputs.vehicles.load_vehicle_classes`).

    Returns
    -------
    DataFrame
        One row per file row, sorted by ``bump_id, day, hour, class_key``: :data:`COUNT_COLUMNS`
        with the speed distribution as ``speed_median_kmh`` (the mean for ``mean,sd`` rows),
        ``speed_sd_low_kmh``, ``speed_sd_high_kmh`` [km/h] (NaN for rows with ``count`` 0 and no
        speeds) and ``line``, the row's line number in the file.
    """

    path = Path(path)
    classes = load_vehicle_classes() if classes is None else classes
    header, rows = _rows(path)
    mode = "mean_sd" if "speed_mean_kmh" in header else "percentiles"
    speed_cols = MEAN_SD if mode == "mean_sd" else PERCENTILES
    records, stamps = [], []
    for line, cells in rows:
        if len(cells) != len(header):
            raise InputError(f"{len(cells)} fields, the header has {len(header)}", file=path, field=f"line {line}")
        row = dict(zip(header, cells))
        hour = _hour(row["hour"], path, line)
        stamps.append(isinstance(hour, datetime))
        if stamps[0] != stamps[-1]:
            raise InputError("mixes hours 0-23 and timestamps", file=path, field=f"line {line}, hour")
        cls = row["class"]
        if cls not in classes:
            raise InputError(f"unknown class {cls!r} (known: {', '.join(classes)})", file=path,
                             field=f"line {line}, class")
        bump = row.get("bump_id", DEFAULT_BUMP) or DEFAULT_BUMP
        n = _count(row["count"], path, line)
        if n == 0 and all(row[c] == "" for c in speed_cols):
            speed = (math.nan, math.nan, math.nan)
        else:
            speed = _speed_params(row.get, path, line, mode)
        records.append((bump, hour, cls, n, *speed, line))
    df = pd.DataFrame(records, columns=["bump_id", "stamp", "class_key", "count", "speed_median_kmh",
                                        "speed_sd_low_kmh", "speed_sd_high_kmh", "line"])
    if stamps[0]:
        first = min(df["stamp"]).date()
        df.insert(1, "day", [(t.date() - first).days for t in df["stamp"]])
        df.insert(2, "hour", [t.hour for t in df["stamp"]])
    else:
        df.insert(1, "day", 0)
        df.insert(2, "hour", df["stamp"].astype(int))
    df = df.drop(columns="stamp")
    _check_complete(df, path)
    _check_hourly_capacity(df, path)
    df = df.sort_values(["bump_id", "day", "hour", "class_key"], kind="stable").reset_index(drop=True)
    return df.astype({"day": np.int64, "hour": np.int64, "count": np.int64, "line": np.int64})


def _check_complete(df: pd.DataFrame, path: Path) -> None:
    """No duplicate (bump, day, hour, class); every hour 0-23 of every day of every bump present."""
    dup = first_duplicate(df, ["bump_id", "day", "hour", "class_key"])
    if dup is not None:
        first, same = dup
        raise InputError(f"class {first['class_key']!r} of hour {first['hour']} (bump {first['bump_id']}, "
                         f"day {first['day']}) appears again on line {same[1]}", file=path,
                         field=f"line {same[0]}")
    days = sorted(df["day"].unique())
    for bump, g in df.groupby("bump_id", sort=True):
        for day in range(days[0], days[-1] + 1):
            have = set(g.loc[g["day"] == day, "hour"])
            missing = [h for h in range(24) if h not in have]
            if not missing:
                continue
            before = g[(g["day"] < day) | ((g["day"] == day) & (g["hour"] < missing[0]))]
            after = f" (after line {before['line'].max()})" if len(before) else ""
            what = "no rows at all" if len(missing) == 24 else \
                f"no row for hour{'s' if len(missing) > 1 else ''} {_ranges(missing)}"
            raise InputError(f"bump {bump}, day {day}: {what}{after}; every hour 0-23 needs a row "
                             "(count 0 for an hour without traffic)", file=path, field="hour")


def _check_hourly_capacity(df: pd.DataFrame, path: Path) -> None:
    """All classes of one (bump, day, hour) together within a lane's capacity, before any draw."""
    totals = df.groupby(["bump_id", "day", "hour"], sort=True).agg(count=("count", "sum"), line=("line", "min"))
    for (bump, day, hour), row in totals.iterrows():
        bounds.check("counts.vehicles_per_hour", row["count"], file=path,
                     field=f"line {row['line']}: bump {bump}, day {day}, hour {hour}, all classes")


def _ranges(hours: list[int]) -> str:
    out, start = [], hours[0]
    for a, b in zip(hours, hours[1:] + [None]):
        if b != a + 1:
            out.append(f"{start}" if start == a else f"{start}-{a}")
            start = b
    return ", ".join(out)


# ----------------------------------------------------------------------------- drawing

def _rng(seed: int, *key) -> np.random.Generator:
    text = "\x00".join(str(k) for k in (seed, *key))
    digest = hashlib.blake2b(text.encode(), digest_size=8, person=b"sbeh-counts").digest()
    return np.random.default_rng(int.from_bytes(digest, "little"))


def _ppf(u: np.ndarray) -> np.ndarray:
    inv = NormalDist().inv_cdf
    return np.array([inv(float(x)) for x in u], dtype=float)


def _cdf(x: float) -> float:
    return 0.5 * (1.0 + math.erf(x / math.sqrt(2.0)))


def draw_speeds_kmh(rng: np.random.Generator, n: int, median: float, sd_low: float, sd_high: float) -> np.ndarray:
    """``n`` speeds [km/h] from the split normal (median, sd below, sd above), truncated to > 0.

    Inverse-CDF draw: ``u`` uniform on ``(F(0), 1)``, the split normal's CDF being
    ``F(v) = Phi((v - m) / s_low)`` below the median and ``Phi((v - m) / s_high)`` above.
    """
    if n == 0:
        return np.zeros(0)
    lo = _cdf(-median / sd_low) if sd_low > 0 else 0.0
    u = lo + (1.0 - lo) * rng.random(n)
    u = np.clip(u, max(lo, 1e-15) + 1e-15, 1.0 - 1e-15)
    z = _ppf(u)
    v = median + np.where(z < 0, sd_low, sd_high) * z
    return np.maximum(v, 0.0)


def _p85_kmh(median: float, sd_low: float, sd_high: float) -> float:
    """85th percentile of the truncated split normal [km/h] (the truncation below 0 shifts it up a little)."""
    lo = _cdf(-median / sd_low) if sd_low > 0 else 0.0
    z = NormalDist().inv_cdf(lo + 0.85 * (1.0 - lo))
    return median + (sd_low if z < 0 else sd_high) * z


def draw_crossings(counts: pd.DataFrame, seed: int, *, classes: Mapping | None = None,
                   crossing_speed_kmh: float | None = None, source: str | Path = "counts") -> pd.DataFrame:
    """One crossing per counted vehicle (see the module docstring for the draws).

    Parameters
    ----------
    counts : output of :func:`read_counts`.
    seed : integer seed; the same counts and seed give the same crossings.
    classes : vehicle classes (default: the bundled ones).
    crossing_speed_kmh : the bump's crossing speed [km/h] when the counts' speeds are road speeds.
    source : names the counts in error messages.

    Returns
    -------
    DataFrame
        ``bump_id, lane_index`` (0), ``vehicle_id, class_key, day, hour, time_s`` (front axle at
        the bump [s] on a clock starting at day 0, 00:00), ``road_speed_mps`` (drawn from the
        file's statistics), ``speed_mps`` (over the bump), ``length_m, vtype_mass_kg`` (NaN),
        sorted by bump and time.
    """

    seed = check_seed(seed)
    classes = load_vehicle_classes() if classes is None else classes
    if crossing_speed_kmh is not None and not (math.isfinite(crossing_speed_kmh) and crossing_speed_kmh > 0):
        raise InputError(f"must be > 0, got {crossing_speed_kmh!r}", field="crossing_speed_kmh")
    if crossing_speed_kmh is not None:
        bounds.check("bump.crossing_speed_kmh", crossing_speed_kmh, field="--crossing-speed-kmh")
    parts = []
    for (bump, day, hour), g in counts.groupby(["bump_id", "day", "hour"], sort=True):
        ids, cls, road, lengths = [], [], [], []
        for r in g.itertuples():
            if r.count == 0:
                continue
            v = draw_speeds_kmh(_rng(seed, bump, day, hour, r.class_key), r.count, r.speed_median_kmh,
                                r.speed_sd_low_kmh, r.speed_sd_high_kmh)
            if crossing_speed_kmh is not None:
                p85 = _p85_kmh(r.speed_median_kmh, r.speed_sd_low_kmh, r.speed_sd_high_kmh)
                road.append((v, min(1.0, crossing_speed_kmh / p85) if p85 > 0 else 1.0))
            else:
                road.append((v, 1.0))
            ids += [f"{bump}/d{day}h{hour:02d}/{r.class_key}/{i}" for i in range(r.count)]
            cls += [r.class_key] * r.count
            lengths.append(np.full(r.count, classes[r.class_key].length_m))
        if not ids:
            continue
        road_kmh = np.concatenate([v for v, _ in road])
        bump_kmh = np.concatenate([v * f for v, f in road])
        speed = np.maximum(bump_kmh / KMH_PER_MPS, MIN_SPEED_MPS)
        length = np.concatenate(lengths)
        rng = _rng(seed, bump, day, hour)
        order = rng.permutation(len(ids))
        occupy = (length[order] + MIN_GAP_M) / speed[order]
        free = SECONDS_PER_HOUR - occupy.sum()
        if free <= 0:
            lines = ", ".join(str(x) for x in g["line"])
            raise InputError(f"{len(ids)} vehicles do not fit through one lane in hour {hour} (day {day}, bump "
                             f"{bump}): at these speeds they need {occupy.sum():.0f} s of the hour's 3600 s "
                             f"(length + {MIN_GAP_M:g} m gap each)", file=source, field=f"lines {lines}")
        start = (day * 24 + hour) * SECONDS_PER_HOUR
        t = np.empty(len(ids))
        t[order] = start + np.sort(rng.uniform(0.0, free, len(ids))) + np.cumsum(occupy) - occupy
        parts.append(pd.DataFrame({
            "bump_id": bump, "lane_index": 0, "vehicle_id": ids, "class_key": cls, "day": day, "hour": hour,
            "time_s": t, "road_speed_mps": road_kmh / KMH_PER_MPS, "speed_mps": speed, "length_m": length,
            "vtype_mass_kg": np.nan}))
    if not parts:
        return pd.DataFrame({c: pd.Series(dtype=d) for c, d in (
            ("bump_id", object), ("lane_index", np.int64), ("vehicle_id", object), ("class_key", object),
            ("day", np.int64), ("hour", np.int64), ("time_s", float), ("road_speed_mps", float),
            ("speed_mps", float), ("length_m", float), ("vtype_mass_kg", float))})
    out = pd.concat(parts, ignore_index=True)
    out = out.sort_values(["bump_id", "time_s"], kind="stable").reset_index(drop=True)
    return out.astype({"lane_index": np.int64, "day": np.int64, "hour": np.int64})


def counts_axles(path: str | Path, *, seed: int = 1, crossing_speed_kmh: float | None = None,
                 classes: Mapping | None = None) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """Counts file -> (counts, crossings, axles) without harvesting.

    ``axles`` has the traffic layer's columns (``bump_id, lane_index, vehicle_id, class_key,
    axle_index, offset_m, time_s, speed_mps, axle_load_kg, axle_model``), ready for
    :func:`sbeh_yield.harvest.axles.harvest`; ``crossings`` gains ``mass_kg`` and ``axle_count``.
    """

    classes = load_vehicle_classes() if classes is None else classes
    counts = read_counts(path, classes)
    crossings = draw_crossings(counts, seed, classes=classes, crossing_speed_kmh=crossing_speed_kmh, source=path)
    crossings, axles = axles_table(crossings, classes, seed, source=path)
    axles.insert(1, "lane_index", np.zeros(len(axles), dtype=np.int64))
    cls = crossings.set_index("vehicle_id")["class_key"]
    axles.insert(3, "class_key", axles["vehicle_id"].map(cls).to_numpy())
    axles = axles.sort_values(["bump_id", "time_s"], kind="stable").reset_index(drop=True)
    return counts, crossings, axles
