"""Roadside devices, battery storage and the verdict: can this bump run that device?

Storage model (hourly, energies in Wh)
--------------------------------------
The harvest arrives as sub-second pulses at each axle while a device draws continuously, so
all energy passes through the battery. One hour with delivered harvest ``h`` (after the power
electronics: ``energy_delivered_wh`` of :mod:`sbeh_yield.budgets.energy`) and device load ``l``:

    e = E * r + eta_c * h - l / eta_d

with ``E`` the usable energy stored at the start of the hour (0 = battery at its depth-of-
discharge floor), ``r = (1 - s_month) ** (1 / 730.5)`` the hourly retention from the monthly
self-discharge (applied to the usable energy), ``eta_c``/``eta_d`` the charge and discharge
efficiencies. Limits apply at the end of the hour (hourly resolution): above the usable
capacity ``U = depth_of_discharge * capacity_wh`` the excess is spilled (``(e - U) / eta_c``
of harvest wasted); below zero the load is short by ``-e * eta_d`` [Wh at the device] and the
hour is a loss-of-load hour. See :func:`sbeh_yield.budgets.storage.storage_step`; the model runs
on numpy arrays, every (seed, bump, device) series of a run side by side (no numba: a run or an
API call that only sizes does not pay numba's start).

Steady state (the simulated days repeated day after day)
--------------------------------------------------------
The simulated hours (one day or several) are taken to repeat indefinitely. The verdict and the
loss-of-load figures refer to the periodic steady state of that repetition: the stored energy
``E*`` at the start of a period that returns to itself after the period. Each hour is a
clipped affine map of ``E`` with slope ``r``, and so is one period's map ``F(E0) = E(end of
period) = min(max(r^n E0 + B, lo), hi)`` (:mod:`sbeh_yield.budgets.storage` composes it in one
pass), so ``E*`` is in closed form: ``clip(B / (1 - r^n), lo, hi)`` with self-discharge, and
without it the largest fixed point, ``hi`` if ``B >= 0`` else ``lo`` (before, a bisection on
``[0, U]`` to 1e-12 U found the same point; ``tests/test_storage.py`` keeps it as the reference).
This is what an N-day warm-up converges to, without choosing N: a marginal device may need
months to drain a full battery. For the plots, :func:`trace_storage` also runs the battery from
full over ``repeat_days`` days of repetitions (an installation with a charged battery), and the
sizing reports ``days_to_first_loss_of_load`` on that trace.

Smallest battery
----------------
The steady-state loss-of-load hours do not increase with the capacity (``F`` grows with the
capacity, so does its largest fixed point, and the orbit from a higher start stays higher
hour by hour), so the smallest nominal capacity with no loss of load is found by bisection to
``rel_tol`` (the bisections of all series run side by side: :func:`minimum_capacities_wh`);
the value returned is the upper end of the final bracket, a capacity that was simulated and
gave zero loss of load. A device whose need exceeds what storage can return of
the harvest (``eta_c * eta_d * harvest <= load``) cannot run on any battery (``inf``). Without
self-discharge the result equals the closed form: the largest drop of the cumulative net
energy ``eta_c h - l / eta_d`` over two periods back to back, divided by the depth of
discharge (a test checks this).

Verdict per (seed, bump, device): ``runs`` (the battery of ``data/devices.toml`` is enough),
``runs with battery >= X Wh`` (a bigger one is), ``cannot run``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np
import pandas as pd

from sbeh_yield.budgets import storage
from sbeh_yield.budgets.storage import simulate_storage, steady_start_wh, storage_step  # noqa: F401 (re-exported)
from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir
from sbeh_yield import bounds
from sbeh_yield.inputs.tomlio import check_keys, load_toml, need_source, number, table, text

HOURS_PER_MONTH = 730.5  # 365.25 d * 24 h / 12

@dataclass(frozen=True)
class Device:
    """A roadside load.

    Attributes
    ----------
    key, name : str
        Identifier and description.
    active_power_w, standby_power_w : float
        Power while active and otherwise [W].
    duty_cycle : float
        Fraction of the active hours spent active [-].
    active_hours : tuple of int
        ``(start, end)`` hours of the day [h]; ``start > end`` wraps over midnight, (0, 24) is
        all day.
    """

    key: str
    name: str
    active_power_w: float
    standby_power_w: float
    duty_cycle: float
    active_hours: tuple[int, int] = (0, 24)

    def is_active_hour(self, hour: np.ndarray) -> np.ndarray:
        """True where the hour of the day [h] lies in the active window."""
        start, end = self.active_hours
        hour = np.asarray(hour)
        return (hour >= start) & (hour < end) if start < end else (hour >= start) | (hour < end)

    def load_wh(self, hour: np.ndarray, duration_s: np.ndarray) -> np.ndarray:
        """Energy [Wh] drawn in bins of ``duration_s`` [s] starting at hour of the day ``hour``."""
        active = self.standby_power_w + self.duty_cycle * (self.active_power_w - self.standby_power_w)
        power = np.where(self.is_active_hour(hour), active, self.standby_power_w)
        return power * np.asarray(duration_s, dtype=float) / 3600.0

    @property
    def energy_wh_per_day(self) -> float:
        """Energy drawn over a full day [Wh/d]."""
        return float(self.load_wh(np.arange(24), np.full(24, 3600.0)).sum())


@dataclass(frozen=True)
class Battery:
    """A storage battery.

    Attributes
    ----------
    name : str
    capacity_wh : float
        Nominal capacity [Wh].
    charge_efficiency, discharge_efficiency : float
        Energy efficiencies into and out of storage [-].
    depth_of_discharge : float
        Usable fraction of the nominal capacity [-].
    self_discharge_per_month : float
        Fraction of the stored energy lost per month (730.5 h) [-].
    """

    name: str
    capacity_wh: float
    charge_efficiency: float
    discharge_efficiency: float
    depth_of_discharge: float
    self_discharge_per_month: float

    @property
    def usable_wh(self) -> float:
        """Usable energy of a full battery [Wh]."""
        return self.capacity_wh * self.depth_of_discharge

    @property
    def hourly_retention(self) -> float:
        """Fraction of the stored energy kept over one hour [-]."""
        return (1.0 - self.self_discharge_per_month) ** (1.0 / HOURS_PER_MONTH)

    def with_capacity(self, capacity_wh: float) -> "Battery":
        """The same battery with another nominal capacity [Wh]."""
        return dataclasses.replace(self, capacity_wh=float(capacity_wh))


# --- reading data/devices.toml ---------------------------------------------------------------

#: The numbers of the battery and of each device; their limits are ``bounds.BOUNDS["devices.battery.<key>"]``
#: and ``bounds.BOUNDS["devices.<key>"]``.
_BATTERY_NUMBERS = ("capacity_wh", "charge_efficiency", "discharge_efficiency", "depth_of_discharge",
                    "self_discharge_per_month")
_DEVICE_NUMBERS = ("active_power_w", "standby_power_w", "duty_cycle")


def load_devices(path: str | Path | None = None) -> tuple[dict[str, Device], Battery]:
    """Read devices and the default battery from ``path`` (default ``data/devices.toml``).

    Every number needs a ``[sources]`` entry ``"<table>.<key>"``; unknown keys, missing values
    and values out of range are :class:`InputError` naming the file and the field.
    """
    path = Path(path) if path is not None else data_dir() / "devices.toml"
    doc = load_toml(path)
    check_keys(doc, ["battery", "devices", "sources"], file=path)
    sources = table(doc, "sources", file=path)
    battery_t = table(doc, "battery", file=path)
    check_keys(battery_t, ["name", *_BATTERY_NUMBERS], file=path, where="battery")
    battery = Battery(name=text(battery_t, "name", file=path, where="battery"),
                      **{k: _bounded(battery_t, k, path, "battery", "devices.battery", sources=sources)
                         for k in _BATTERY_NUMBERS})
    devices_t = table(doc, "devices", file=path)
    if not devices_t:
        raise InputError("no devices", file=path, field="devices")
    devices = {}
    for key, t in devices_t.items():
        where = f"devices.{key}"
        if not isinstance(t, dict):
            raise InputError("expected a table", file=path, field=where)
        check_keys(t, ["name", "active_hours", *_DEVICE_NUMBERS], file=path, where=where)
        values = {k: _bounded(t, k, path, where, "devices", sources=sources) for k in _DEVICE_NUMBERS}
        if values["standby_power_w"] > values["active_power_w"]:
            raise InputError("standby power exceeds active power", file=path,
                             field=f"{where}.standby_power_w")
        devices[key] = Device(key=key, name=text(t, "name", file=path, where=where),
                              active_hours=_hours(t, path, where, sources), **values)
    return devices, battery


def _bounded(t: dict, key: str, path: Path, where: str, bound: str, *, sources: dict) -> float:
    """``t[key]`` inside ``bounds.BOUNDS[f"{bound}.{key}"]``, with its source."""
    v = bounds.check(f"{bound}.{key}", number(t, key, file=path, where=where), file=path, field=f"{where}.{key}")
    need_source(sources, f"{where}.{key}", file=path)
    return v


def _hours(t: dict, path: Path, where: str, sources: dict) -> tuple[int, int]:
    field = f"{where}.active_hours"
    v = t.get("active_hours", None)
    if v is None:
        raise InputError("missing value", file=path, field=field)
    ok = (isinstance(v, list) and len(v) == 2 and all(isinstance(x, int) and not isinstance(x, bool)
                                                     for x in v))
    if not ok or not (0 <= v[0] <= 23 and 1 <= v[1] <= 24) or v[0] == v[1]:
        raise InputError(f"expected [start, end) hours with 0 <= start <= 23, 1 <= end <= 24, "
                         f"start != end; got {v!r}", file=path, field=field)
    need_source(sources, field, file=path)
    return int(v[0]), int(v[1])


# --- the storage model (arrays: sbeh_yield.budgets.storage) ---------------------------------

@dataclass(frozen=True)
class StorageRun:
    """Hourly stored energy, shortfall and spill [Wh] of one storage simulation."""

    stored_wh: np.ndarray
    shortfall_wh: np.ndarray
    spilled_wh: np.ndarray
    initial_wh: float

    @property
    def loss_of_load_hours(self) -> int:
        """Hours with unserved load."""
        return int(np.count_nonzero(self.shortfall_wh > 0.0))


def _terms(harvest_wh, load_wh, battery: Battery) -> tuple[np.ndarray, np.ndarray]:
    """``eta_c h`` and ``l / eta_d`` [Wh] as ``(B, n)`` arrays."""
    h = np.atleast_2d(np.asarray(harvest_wh, dtype=float))
    l = np.atleast_2d(np.asarray(load_wh, dtype=float))
    return battery.charge_efficiency * h, l / battery.discharge_efficiency


def steady_runs(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                usable_wh=None) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """One period of each series' periodic steady state: ``initial_wh (B,)`` and ``(stored_wh,
    shortfall_wh, spilled_wh)``, each ``(B, n)`` [Wh]; ``usable_wh`` (scalar or ``(B,)``)
    defaults to the battery's."""
    charge, draw = _terms(harvest_wh, load_wh, battery)
    return _steady(charge, draw, battery.usable_wh if usable_wh is None else usable_wh, battery)


def _steady(charge: np.ndarray, draw: np.ndarray, usable_wh, battery: Battery):
    """:func:`steady_runs` from the terms of :func:`_terms`."""
    usable = np.asarray(usable_wh, dtype=float)
    r = battery.hourly_retention
    e0 = storage.largest_fixed_point(*storage.period_map(charge, draw, usable, r))
    raw = storage.raw_energies(charge, draw, usable, r, e0)
    return e0, storage.settle(raw, np.reshape(usable, (-1, 1)), battery.charge_efficiency,
                              battery.discharge_efficiency)


def _simulate(harvest_wh, load_wh, battery: Battery, initial_wh: float) -> StorageRun:
    stored, short, spill = simulate_storage(harvest_wh, load_wh, battery.usable_wh,
                                            battery.charge_efficiency, battery.discharge_efficiency,
                                            battery.hourly_retention, float(initial_wh))
    return StorageRun(stored, short, spill, float(initial_wh))


def run_storage(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery) -> StorageRun:
    """One period of the periodic steady state of ``battery`` under the hourly series."""
    e0, (stored, short, spill) = steady_runs(harvest_wh, load_wh, battery)
    return StorageRun(stored[0], short[0], spill[0], float(e0[0]))


def repetitions_for(hours: int, repeat_days: float) -> int:
    """How many copies of a ``hours``-long series cover ``repeat_days`` days (at least 1)."""
    return max(1, int(math.ceil(repeat_days * 24.0 / hours)))


def trace_storage(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                  repetitions: int) -> StorageRun:
    """``battery`` starting full over ``repetitions`` back-to-back copies of the series."""
    return _simulate(np.tile(harvest_wh, repetitions), np.tile(load_wh, repetitions), battery,
                     battery.usable_wh)


def _can_balance(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery) -> np.ndarray:
    load = np.sum(load_wh, axis=1)
    return (load == 0.0) | (battery.charge_efficiency * battery.discharge_efficiency *
                            np.sum(harvest_wh, axis=1) > load)


def minimum_capacity_wh(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                        rel_tol: float = 1e-4) -> float:
    """Smallest nominal capacity [Wh] with no steady-state loss of load (bisection).

    ``inf`` if the harvest cannot cover the load on any battery. The result is the upper end
    of the final bracket: a capacity that was simulated and gave zero loss of load.
    """
    return float(minimum_capacities_wh(harvest_wh, load_wh, battery, rel_tol)[0])


def minimum_capacities_wh(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                          rel_tol: float = 1e-4) -> np.ndarray:
    """:func:`minimum_capacity_wh` of each ``(B, n)`` series, ``(B,)`` [Wh]: the bisections
    run side by side (each row's sequence of capacities is the one it would have alone)."""
    h = np.atleast_2d(np.asarray(harvest_wh, dtype=float))
    l = np.atleast_2d(np.asarray(load_wh, dtype=float))
    charge, draw = _terms(h, l, battery)

    def lossless(rows: np.ndarray, capacity_wh: np.ndarray) -> np.ndarray:
        short = _steady(charge[rows], draw[rows], capacity_wh * battery.depth_of_discharge, battery)[1][1]
        return ~np.any(short > 0.0, axis=1)

    out = np.full(len(h), math.inf)
    balance = _can_balance(h, l, battery)
    at_zero = balance & lossless(np.arange(len(h)), np.zeros(len(h)))
    out[at_zero] = 0.0
    # a battery that holds the whole series' load is a natural first upper bound
    hi = np.maximum(np.sum(l, axis=1) / (battery.depth_of_discharge * battery.discharge_efficiency), 1e-9)
    pending = balance & ~at_zero
    found = np.zeros(len(h), dtype=bool)
    for _ in range(60):  # doubling; rows still pending after it: self-discharge eats the surplus
        rows = np.flatnonzero(pending)
        if not len(rows):
            break
        ok = lossless(rows, hi[rows])
        found[rows[ok]] = True
        pending[rows[ok]] = False
        hi[rows[~ok]] *= 2.0
    lo = np.zeros(len(h))
    while True:
        rows = np.flatnonzero(found & (hi - lo > rel_tol * hi))
        if not len(rows):
            break
        mid = 0.5 * (lo[rows] + hi[rows])
        ok = lossless(rows, mid)
        hi[rows[ok]] = mid[ok]
        lo[rows[~ok]] = mid[~ok]
    out[found] = hi[found]
    return out


def autonomy_days(battery: Battery, device_wh_per_day: float) -> float:
    """Days a full battery runs the device with no harvest [d] (self-discharge neglected)."""
    if device_wh_per_day <= 0:
        return math.inf
    return battery.usable_wh * battery.discharge_efficiency / device_wh_per_day


def verdict(min_battery_wh: float, battery: Battery) -> tuple[str, str]:
    """``(code, text)``: runs / needs_larger_battery / cannot_run."""
    if not math.isfinite(min_battery_wh):
        return "cannot_run", "cannot run"
    if min_battery_wh <= battery.capacity_wh:
        return "runs", "runs"
    return "needs_larger_battery", f"runs with battery >= {_round_up(min_battery_wh)} Wh"


def _round_up(x: float, digits: int = 2) -> str:
    """``x`` rounded up to ``digits`` significant digits, as text."""
    if x <= 0:
        return "0"
    scale = 10.0 ** (math.floor(math.log10(x)) - digits + 1)
    v = math.ceil(x / scale - 1e-9) * scale
    return f"{v:.{max(0, -int(math.floor(math.log10(scale))))}f}"


# --- the table API ---------------------------------------------------------------------------

def size_devices(hourly: pd.DataFrame, devices: Mapping[str, Device] | Iterable[Device],
                 battery: Battery, *, repeat_days: float = 30.0,
                 rel_tol: float = 1e-4) -> tuple[pd.DataFrame, pd.DataFrame]:
    """One verdict per (seed, bump, device) from the hourly budget, and the SoC traces.

    Parameters
    ----------
    hourly : DataFrame
        :func:`sbeh_yield.budgets.energy.hourly_budget` output: ``seed, bump_id, day, hour,
        duration_s, energy_delivered_wh`` (one row per simulated hour, any number of days).
    devices : mapping or iterable of Device
    battery : Battery
        The default battery: loss of load, autonomy and the ``runs`` verdict refer to it.
    repeat_days : float
        Minimum length [d] of the SoC trace from a full battery (the series repeated back to
        back); the verdict and loss-of-load figures come from the steady state, not the trace.
    rel_tol : float
        Relative tolerance of the smallest battery.

    Returns
    -------
    sizing : DataFrame
        ``seed, bump_id, device, verdict, verdict_code, device_energy_wh_per_day,
        harvest_wh_per_day, battery_wh, min_battery_wh, loss_of_load_hours,
        loss_of_load_probability, shortfall_wh_per_day, autonomy_days,
        days_to_first_loss_of_load``. Loss of load and shortfall are those of one steady-state
        period with the default battery (hours of the period, probability = hours / hours of the
        period); energies per day are per simulated day (``sum(duration_s) / 86400``);
        ``days_to_first_loss_of_load`` is counted on the trace from a full default battery
        (``inf`` if none within the trace).
    soc : DataFrame
        ``seed, bump_id, device, verdict, capacity_wh, repetition, day, hour, time_h,
        stored_wh, soc, harvest_wh, load_wh, shortfall_wh, spilled_wh``: the trace from a full
        battery over all repetitions, for the battery the verdict names (the default one for ``runs`` and
        ``cannot run``, the smallest sufficient one otherwise). ``soc`` is the fraction of the
        nominal capacity, the depth-of-discharge floor included.
    """
    need = ["seed", "bump_id", "day", "hour", "duration_s", "energy_delivered_wh"]
    missing = [c for c in need if c not in hourly.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="hourly")
    devs = list(devices.values()) if isinstance(devices, Mapping) else list(devices)
    series = []  # (seed, bump, device, hourly rows of the (seed, bump)), in the tables' order
    for (seed, bump), g in hourly.sort_values(["seed", "bump_id", "day", "hour"]).groupby(
            ["seed", "bump_id"], sort=True):
        series.extend((int(seed), str(bump), dev, g) for dev in devs)
    by_length: dict[int, list[int]] = {}
    for i, (_, _, _, g) in enumerate(series):
        by_length.setdefault(len(g), []).append(i)
    rows, traces = [None] * len(series), []
    for n, members in by_length.items():  # one batch per series length (usually one)
        batch_rows, trace = _size_batch([series[i] for i in members], battery,
                                        repetitions_for(n, repeat_days), rel_tol)
        for i, row in zip(members, batch_rows):
            rows[i] = row
        trace.insert(0, "_series", np.repeat(members, len(trace) // len(members)))
        traces.append(trace)
    sizing = pd.DataFrame(rows)
    if not traces:
        return sizing, pd.DataFrame()
    soc = pd.concat(traces, ignore_index=True)
    if len(traces) > 1:
        soc = soc.sort_values("_series", kind="stable", ignore_index=True)
    return sizing, soc.drop(columns="_series")


def _size_batch(batch: list, battery: Battery, reps: int, rel_tol: float) -> tuple[list, pd.DataFrame]:
    """Verdict rows and the SoC trace table of series of one length, computed side by side."""
    harvest = np.stack([g["energy_delivered_wh"].to_numpy(dtype=float) for _, _, _, g in batch])
    duration = np.stack([g["duration_s"].to_numpy(dtype=float) for _, _, _, g in batch])
    hours = [g["hour"].to_numpy() for _, _, _, g in batch]
    load = np.stack([dev.load_wh(hours[i], duration[i]) for i, (_, _, dev, _) in enumerate(batch)])
    days = duration.sum(axis=1) / 86400.0
    _, (_, steady_short, _) = steady_runs(harvest, load, battery)
    steady_lol = np.count_nonzero(steady_short > 0.0, axis=1)
    min_wh = minimum_capacities_wh(harvest, load, battery, rel_tol)
    verdicts = [verdict(float(m), battery) for m in min_wh]
    time_h = np.cumsum(np.tile(duration, reps), axis=1) / 3600.0
    tiled_h, tiled_l = np.tile(harvest, reps), np.tile(load, reps)
    ce, de, r = battery.charge_efficiency, battery.discharge_efficiency, battery.hourly_retention
    first = simulate_storage(tiled_h, tiled_l, battery.usable_wh, ce, de, r, battery.usable_wh)
    rows = []
    for i, (seed, bump, dev, _) in enumerate(batch):
        lost = np.flatnonzero(first[1][i] > 0.0)
        load_per_day = float(load[i].sum()) / float(days[i])
        code, text = verdicts[i]
        rows.append({
            "seed": seed, "bump_id": bump, "device": dev.key,
            "verdict": text, "verdict_code": code,
            "device_energy_wh_per_day": load_per_day,
            "harvest_wh_per_day": float(harvest[i].sum()) / float(days[i]),
            "battery_wh": battery.capacity_wh,
            "min_battery_wh": float(min_wh[i]),
            "loss_of_load_hours": int(steady_lol[i]),
            "loss_of_load_probability": int(steady_lol[i]) / harvest.shape[1],
            "shortfall_wh_per_day": float(steady_short[i].sum()) / float(days[i]),
            "autonomy_days": autonomy_days(battery, load_per_day),
            "days_to_first_loss_of_load": float(time_h[i, lost[0]]) / 24.0 if len(lost) else math.inf,
        })
    # the trace shown: the default battery, or the smallest sufficient one
    larger = np.array([code == "needs_larger_battery" for code, _ in verdicts])
    cap = np.where(larger, min_wh, battery.capacity_wh)
    shown = [np.array(x) for x in first]
    if larger.any():
        usable = cap[larger] * battery.depth_of_discharge
        for whole, part in zip(shown, simulate_storage(tiled_h[larger], tiled_l[larger], usable,
                                                       ce, de, r, usable)):
            whole[larger] = part
    return rows, _trace_table(batch, verdicts, reps, cap, battery.depth_of_discharge, time_h,
                              tiled_h, tiled_l, shown)


def _trace_table(batch: list, verdicts: list, reps: int, cap: np.ndarray, depth_of_discharge: float,
                 time_h: np.ndarray, harvest: np.ndarray, load: np.ndarray, run: list) -> pd.DataFrame:
    """The SoC trace rows of a batch (the columns of :func:`size_devices`' ``soc``), series after
    series; every array argument is ``(B, reps * n)`` but ``cap`` (``(B,)`` nominal Wh)."""
    stored, short, spill = run
    per, n = stored.shape[1], len(batch[0][3])
    floor = (cap * (1.0 - depth_of_discharge))[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        soc = np.where(cap[:, None] > 0, (floor + stored) / cap[:, None], np.nan)

    def each(values) -> np.ndarray:  # one value per series, repeated over its rows
        return np.repeat(np.array(values, dtype=object if isinstance(values[0], str) else None), per)

    return pd.DataFrame({
        "seed": each([s for s, _, _, _ in batch]), "bump_id": each([b for _, b, _, _ in batch]),
        "device": each([d.key for _, _, d, _ in batch]), "verdict": each([t for _, t in verdicts]),
        "capacity_wh": np.repeat(cap, per),
        "repetition": np.tile(np.repeat(np.arange(reps), n), len(batch)),
        "day": np.concatenate([np.tile(g["day"].to_numpy(), reps) for _, _, _, g in batch]),
        "hour": np.concatenate([np.tile(g["hour"].to_numpy(), reps) for _, _, _, g in batch]),
        "time_h": time_h.ravel(), "stored_wh": stored.ravel(), "soc": soc.ravel(),
        "harvest_wh": harvest.ravel(), "load_wh": load.ravel(),
        "shortfall_wh": short.ravel(), "spilled_wh": spill.ravel(),
    })


def sizing_summary(sizing: pd.DataFrame) -> pd.DataFrame:
    """One row per (bump, device) across seeds: the verdict of the worst seed.

    The worst seed is the one needing the largest battery (``cannot run`` counts as infinite).

    Returns
    -------
    DataFrame
        ``bump_id, device, seeds, verdict, verdict_code, min_battery_wh`` (of the worst seed),
        ``harvest_wh_per_day_mean, harvest_wh_per_day_min, device_energy_wh_per_day,
        loss_of_load_probability_mean, loss_of_load_probability_max``.
    """
    need = ["seed", "bump_id", "device", "verdict", "verdict_code", "min_battery_wh",
            "harvest_wh_per_day", "device_energy_wh_per_day", "loss_of_load_probability"]
    missing = [c for c in need if c not in sizing.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="sizing")
    rows = []
    for (bump, dev), g in sizing.groupby(["bump_id", "device"], sort=True):
        worst = g.sort_values(["min_battery_wh", "seed"], kind="stable").iloc[-1]
        rows.append({
            "bump_id": bump, "device": dev, "seeds": int(g["seed"].nunique()),
            "verdict": worst["verdict"], "verdict_code": worst["verdict_code"],
            "min_battery_wh": float(worst["min_battery_wh"]),
            "harvest_wh_per_day_mean": float(g["harvest_wh_per_day"].mean()),
            "harvest_wh_per_day_min": float(g["harvest_wh_per_day"].min()),
            "device_energy_wh_per_day": float(g["device_energy_wh_per_day"].iloc[0]),
            "loss_of_load_probability_mean": float(g["loss_of_load_probability"].mean()),
            "loss_of_load_probability_max": float(g["loss_of_load_probability"].max()),
        })
    return pd.DataFrame(rows)
