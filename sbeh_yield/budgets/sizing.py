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
hour is a loss-of-load hour. See :func:`storage_step`.

Steady state (the simulated days repeated day after day)
--------------------------------------------------------
The simulated hours (one day or several) are taken to repeat indefinitely. The verdict and the
loss-of-load figures refer to the periodic steady state of that repetition: the stored energy
``E*`` at the start of a period that returns to itself after the period. The period map
``F(E0) = E(end of period)`` is non-decreasing with slope <= 1 (each step is), so
``F(E) - E`` is non-increasing and ``E*`` is found by bisection on ``[0, U]``
(:func:`steady_start_wh`, to 1e-12 U; the largest fixed point if several). This is what an
N-day warm-up converges to, without choosing N: a marginal device may need months to drain a
full battery. For the plots, :func:`trace_storage` also runs the battery from full over
``repeat_days`` days of repetitions (an installation with a charged battery), and the sizing
reports ``days_to_first_loss_of_load`` on that trace.

Smallest battery
----------------
The steady-state loss-of-load hours do not increase with the capacity (``F`` grows with the
capacity, so does its largest fixed point, and the orbit from a higher start stays higher
hour by hour), so the smallest nominal capacity with no loss of load is found by bisection to
``rel_tol``; the value returned is the upper end of the final bracket, a capacity that was
simulated and gave zero loss of load. A device whose need exceeds what storage can return of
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

import numba
import numpy as np
import pandas as pd

from sbeh_yield import startup
from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number

startup.numba_loaded()  # the program: numba's first use without SciPy's import (startup.py)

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

_BATTERY_NUMBERS = {  # key: (minimum, exclusive minimum?, maximum)
    "capacity_wh": (0.0, False, math.inf),
    "charge_efficiency": (0.0, True, 1.0),
    "discharge_efficiency": (0.0, True, 1.0),
    "depth_of_discharge": (0.0, True, 1.0),
    "self_discharge_per_month": (0.0, False, 0.999999),
}
_DEVICE_NUMBERS = {
    "active_power_w": (0.0, True, math.inf),
    "standby_power_w": (0.0, False, math.inf),
    "duty_cycle": (0.0, False, 1.0),
}


def load_devices(path: str | Path | None = None) -> tuple[dict[str, Device], Battery]:
    """Read devices and the default battery from ``path`` (default ``data/devices.toml``).

    Every number needs a ``[sources]`` entry ``"<table>.<key>"``; unknown keys, missing values
    and values out of range are :class:`InputError` naming the file and the field.
    """
    path = Path(path) if path is not None else data_dir() / "devices.toml"
    doc = load_toml(path)
    check_keys(doc, ["battery", "devices", "sources"], file=path)
    sources = _table(doc, "sources", path, "")
    battery_t = _table(doc, "battery", path, "")
    check_keys(battery_t, ["name", *_BATTERY_NUMBERS], file=path, where="battery")
    battery = Battery(name=_text(battery_t, "name", path, "battery"),
                      **{k: _bounded(battery_t, k, path, "battery", *lim, sources=sources)
                         for k, lim in _BATTERY_NUMBERS.items()})
    devices_t = _table(doc, "devices", path, "")
    if not devices_t:
        raise InputError("no devices", file=path, field="devices")
    devices = {}
    for key, t in devices_t.items():
        where = f"devices.{key}"
        if not isinstance(t, dict):
            raise InputError("expected a table", file=path, field=where)
        check_keys(t, ["name", "active_hours", *_DEVICE_NUMBERS], file=path, where=where)
        values = {k: _bounded(t, k, path, where, *lim, sources=sources)
                  for k, lim in _DEVICE_NUMBERS.items()}
        if values["standby_power_w"] > values["active_power_w"]:
            raise InputError("standby power exceeds active power", file=path,
                             field=f"{where}.standby_power_w")
        devices[key] = Device(key=key, name=_text(t, "name", path, where),
                              active_hours=_hours(t, path, where, sources), **values)
    return devices, battery


def _table(doc: dict, key: str, path: Path, where: str) -> dict:
    field = f"{where}.{key}" if where else key
    if key not in doc:
        raise InputError("missing table", file=path, field=field)
    if not isinstance(doc[key], dict):
        raise InputError("expected a table", file=path, field=field)
    return doc[key]


def _text(t: dict, key: str, path: Path, where: str) -> str:
    v = t.get(key)
    if not isinstance(v, str) or not v.strip():
        raise InputError("expected a non-empty string", file=path, field=f"{where}.{key}")
    return v


def _need_source(sources: dict, field: str, path: Path) -> None:
    s = sources.get(field)
    if not isinstance(s, str) or not s.strip():
        raise InputError("value has no source (add it to [sources])", file=path,
                         field=f"sources.{field}")


def _bounded(t: dict, key: str, path: Path, where: str, lo: float, lo_open: bool, hi: float,
             *, sources: dict) -> float:
    v = number(t, key, file=path, where=where, positive=lo_open and lo == 0.0, minimum=lo)
    if v > hi:
        raise InputError(f"must be <= {hi:g}, got {v:g}", file=path, field=f"{where}.{key}")
    _need_source(sources, f"{where}.{key}", path)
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
    _need_source(sources, field, path)
    return int(v[0]), int(v[1])


# --- the storage model -----------------------------------------------------------------------

@numba.njit(cache=True)
def storage_step(stored_wh, harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention):
    """One hour of storage. Returns ``(stored_wh, shortfall_wh, spilled_wh)``.

    ``stored_wh``: usable energy in the battery at the start of the hour [Wh] (0 = at the
    depth-of-discharge floor); ``harvest_wh`` into the charger and ``load_wh`` at the device
    over the hour [Wh]; ``usable_wh`` the usable capacity [Wh]; efficiencies [-];
    ``retention`` the fraction of stored energy kept over the hour [-]. The shortfall is load
    not served [Wh at the device]; the spill is harvest that did not fit [Wh at the charger].
    """
    e = stored_wh * retention + charge_eff * harvest_wh - load_wh / discharge_eff
    if e > usable_wh:
        return usable_wh, 0.0, (e - usable_wh) / charge_eff
    if e < 0.0:
        return 0.0, -e * discharge_eff, 0.0
    return e, 0.0, 0.0


@numba.njit(cache=True)
def simulate_storage(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention,
                     initial_wh):
    """Run :func:`storage_step` over the hours; returns arrays stored, shortfall, spilled [Wh]."""
    n = harvest_wh.shape[0]
    stored = np.empty(n)
    shortfall = np.empty(n)
    spilled = np.empty(n)
    e = initial_wh
    for i in range(n):
        e, s, p = storage_step(e, harvest_wh[i], load_wh[i], usable_wh, charge_eff,
                               discharge_eff, retention)
        stored[i] = e
        shortfall[i] = s
        spilled[i] = p
    return stored, shortfall, spilled


@numba.njit(cache=True)
def _period_end(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention, initial_wh):
    e = initial_wh
    for i in range(harvest_wh.shape[0]):
        e = storage_step(e, harvest_wh[i], load_wh[i], usable_wh, charge_eff, discharge_eff,
                         retention)[0]
    return e


@numba.njit(cache=True)
def steady_start_wh(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention):
    """Stored energy [Wh] at the start of the periodic steady state (bisection, 1e-12 U).

    ``F(E) - E`` (``F`` = stored energy after one period from ``E``) is non-increasing, >= 0 at
    0 and <= 0 at ``usable_wh``; the bisection keeps ``F(lo) >= lo`` and returns ``lo``.
    """
    lo = 0.0
    hi = usable_wh
    while hi - lo > 1e-12 * usable_wh:
        mid = 0.5 * (lo + hi)
        if _period_end(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention,
                       mid) >= mid:
            lo = mid
        else:
            hi = mid
    return lo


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


def _simulate(harvest_wh, load_wh, battery: Battery, initial_wh: float) -> StorageRun:
    h = np.ascontiguousarray(harvest_wh, dtype=float)
    l = np.ascontiguousarray(load_wh, dtype=float)
    stored, short, spill = simulate_storage(h, l, battery.usable_wh, battery.charge_efficiency,
                                            battery.discharge_efficiency,
                                            battery.hourly_retention, float(initial_wh))
    return StorageRun(stored, short, spill, float(initial_wh))


def run_storage(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery) -> StorageRun:
    """One period of the periodic steady state of ``battery`` under the hourly series."""
    h = np.ascontiguousarray(harvest_wh, dtype=float)
    l = np.ascontiguousarray(load_wh, dtype=float)
    e0 = steady_start_wh(h, l, battery.usable_wh, battery.charge_efficiency,
                         battery.discharge_efficiency, battery.hourly_retention)
    return _simulate(h, l, battery, e0)


def repetitions_for(hours: int, repeat_days: float) -> int:
    """How many copies of a ``hours``-long series cover ``repeat_days`` days (at least 1)."""
    return max(1, int(math.ceil(repeat_days * 24.0 / hours)))


def trace_storage(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                  repetitions: int) -> StorageRun:
    """``battery`` starting full over ``repetitions`` back-to-back copies of the series."""
    return _simulate(np.tile(harvest_wh, repetitions), np.tile(load_wh, repetitions), battery,
                     battery.usable_wh)


def can_balance(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery) -> bool:
    """Whether storage can return the load over the series: eta_c eta_d sum(h) > sum(l)."""
    load = float(np.sum(load_wh))
    return load == 0.0 or battery.charge_efficiency * battery.discharge_efficiency * \
        float(np.sum(harvest_wh)) > load


def minimum_capacity_wh(harvest_wh: np.ndarray, load_wh: np.ndarray, battery: Battery,
                        rel_tol: float = 1e-4) -> float:
    """Smallest nominal capacity [Wh] with no steady-state loss of load (bisection).

    ``inf`` if the harvest cannot cover the load on any battery. The result is the upper end
    of the final bracket: a capacity that was simulated and gave zero loss of load.
    """
    def lol(capacity: float) -> int:
        return run_storage(harvest_wh, load_wh, battery.with_capacity(capacity)).loss_of_load_hours

    if not can_balance(harvest_wh, load_wh, battery):
        return math.inf
    if lol(0.0) == 0:
        return 0.0
    # a battery that holds the whole series' load is a natural first upper bound
    hi = max(float(np.sum(load_wh)) / (battery.depth_of_discharge * battery.discharge_efficiency),
             1e-9)
    for _ in range(60):
        if lol(hi) == 0:
            break
        hi *= 2.0
    else:
        return math.inf  # self-discharge eats the surplus at any size
    lo = 0.0
    while hi - lo > rel_tol * hi:
        mid = 0.5 * (lo + hi)
        if lol(mid) == 0:
            hi = mid
        else:
            lo = mid
    return hi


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
    rows, traces = [], []
    for (seed, bump), g in hourly.sort_values(["seed", "bump_id", "day", "hour"]).groupby(
            ["seed", "bump_id"], sort=True):
        harvest = g["energy_delivered_wh"].to_numpy(dtype=float)
        hours = g["hour"].to_numpy()
        duration = g["duration_s"].to_numpy(dtype=float)
        reps = repetitions_for(len(g), repeat_days)
        for dev in devs:
            load = dev.load_wh(hours, duration)
            row, trace = _size_one(harvest, load, duration, battery, reps, rel_tol)
            rows.append({"seed": int(seed), "bump_id": str(bump), "device": dev.key, **row})
            trace.insert(0, "seed", int(seed))
            trace.insert(1, "bump_id", str(bump))
            trace.insert(2, "device", dev.key)
            trace.insert(3, "verdict", row["verdict"])
            trace.insert(6, "day", np.tile(g["day"].to_numpy(), reps))
            trace.insert(7, "hour", np.tile(hours, reps))
            traces.append(trace)
    sizing = pd.DataFrame(rows)
    soc = pd.concat(traces, ignore_index=True) if traces else pd.DataFrame()
    return sizing, soc


def _size_one(harvest: np.ndarray, load: np.ndarray, duration: np.ndarray, battery: Battery,
              reps: int, rel_tol: float) -> tuple[dict, pd.DataFrame]:
    days = float(duration.sum()) / 86400.0
    steady = run_storage(harvest, load, battery)
    min_wh = minimum_capacity_wh(harvest, load, battery, rel_tol)
    code, text = verdict(min_wh, battery)
    load_per_day = float(load.sum()) / days
    time_h = np.cumsum(np.tile(duration, reps)) / 3600.0
    trace = trace_storage(harvest, load, battery, reps)
    lost = np.flatnonzero(trace.shortfall_wh > 0.0)
    row = {
        "verdict": text, "verdict_code": code,
        "device_energy_wh_per_day": load_per_day,
        "harvest_wh_per_day": float(harvest.sum()) / days,
        "battery_wh": battery.capacity_wh,
        "min_battery_wh": min_wh,
        "loss_of_load_hours": steady.loss_of_load_hours,
        "loss_of_load_probability": steady.loss_of_load_hours / len(harvest),
        "shortfall_wh_per_day": float(steady.shortfall_wh.sum()) / days,
        "autonomy_days": autonomy_days(battery, load_per_day),
        "days_to_first_loss_of_load": float(time_h[lost[0]]) / 24.0 if len(lost) else math.inf,
    }
    shown = battery.with_capacity(min_wh) if code == "needs_larger_battery" else battery
    if shown is not battery:
        trace = trace_storage(harvest, load, shown, reps)
    n = len(trace.stored_wh)
    cap = shown.capacity_wh
    floor = cap * (1.0 - shown.depth_of_discharge)
    soc = (floor + trace.stored_wh) / cap if cap > 0 else np.full(n, np.nan)
    table = pd.DataFrame({
        "capacity_wh": np.full(n, cap),
        "repetition": np.repeat(np.arange(reps), len(harvest)),
        "time_h": time_h,
        "stored_wh": trace.stored_wh, "soc": soc,
        "harvest_wh": np.tile(harvest, reps), "load_wh": np.tile(load, reps),
        "shortfall_wh": trace.shortfall_wh, "spilled_wh": trace.spilled_wh,
    })
    return row, table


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
