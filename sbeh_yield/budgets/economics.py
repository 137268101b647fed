"""Cost of energy of harvesting bumps, and what it costs to power a device by bump, PV or grid.

Money is in the currency of ``data/costs.toml`` (real terms, a real discount rate ``r``).

Levelised cost of energy (the standard discounted form, as in NREL's SAM and IEC 61400-15-style
assessments)::

    LCOE = sum_t (I_t + M_t) / (1 + r)^t  /  sum_t E_t / (1 + r)^t        [currency/kWh]

with investment ``I_t`` (the installed cost at ``t = 0`` and a replacement at the end of each
component's life), maintenance ``M_t`` and delivered energy ``E_t`` in year ``t = 1..N``. With
constant ``M`` and ``E`` and each component replaced at the end of its life ``N_i``, over a
horizon that every life divides (or an unending chain of replacements) this is exactly::

    LCOE = sum_i (C_i * CRF(r, N_i) + M_i) / E,    CRF(r, N) = r (1 + r)^N / ((1 + r)^N - 1)

(``CRF = 1 / N`` at ``r = 0``): the equivalent annual cost of every component over the energy
of a year. ``tests/test_economics.py`` checks the closed form against the explicit sums.

Other figures:

- cost per device-year powered: the equivalent annual cost [currency/yr] of the bump, its
  electronics and the smallest battery that runs that device (the sizing's ``min_battery_wh``,
  worst seed and day type), against a PV panel plus battery sized for the same device, and
  against the grid (the device's energy over 365 days at the tariff plus the connection's
  annual cost);
- the year's energy: each seed's mean day per day type weighted by its days a year
  (:func:`seed_years`); LCOE P50/P90 across the seeds' years;
- payback against the grid tariff: ``(C_bump + C_electronics - C_connection) / (E * tariff - M)``
  [yr] (simple; ``inf`` where the yearly saving is not positive), and the discounted payback
  ``-ln(1 - r P) / ln(1 + r)`` (``inf`` where ``r P >= 1``);
- payback against PV per device: the harvester's extra upfront cost over the PV system's,
  paid back by its lower yearly costs (0 where the harvester costs less upfront and yearly,
  ``inf`` where it costs more in both).

PV sizing (per device, on the darkest month): peak power ``P = E_d / (H_min * PR * eta_c *
eta_d)`` [W] with the device's energy ``E_d`` [Wh/d], the smallest monthly mean daily
irradiation in the panel's plane ``H_min`` [kWh/m^2/d = sun hours at 1 kW/m^2], the
performance ratio ``PR`` and the battery's charge and discharge efficiencies; battery
``B = autonomy_days * E_d / (DoD * eta_d)`` [Wh]. The irradiation is a monthly table the user
gives, or pvlib's Ineichen clear-sky model (its bundled Linke turbidity climatology: offline)
at the site's latitude and longitude on a panel tilted at the latitude facing the equator
(isotropic sky), times ``clear_sky_fraction``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield.inputs.weather import read_monthly_irradiation  # noqa: F401 (a user's monthly table)
from sbeh_yield.errors import InputError
from sbeh_yield import bounds
from sbeh_yield.inputs.tomlio import check_keys, load_toml, need_source, number, table, text
from sbeh_yield.paths import data_dir
from sbeh_yield.budgets.sizing import load_devices

#: The numbers of each table of ``costs.toml``; their hard limits (what is physically or
#: financially meaningful) are ``bounds.BOUNDS["costs.<table>.<key>"]``, their plausible ranges the file's ``[ranges]``.
_NUMBERS = {
    "harvester": ("installed_cost", "maintenance_per_year", "life_years"),
    "electronics": ("installed_cost", "maintenance_per_year", "life_years"),
    "battery": ("cost_per_wh", "life_years"),
    "finance": ("discount_rate",),
    "grid": ("tariff_per_kwh", "connection_cost"),
    "pv": ("module_cost_per_wp", "fixed_cost", "maintenance_per_year", "life_years", "performance_ratio",
           "clear_sky_fraction", "autonomy_days"),
}

@dataclass(frozen=True)
class Costs:
    """The inputs of ``costs.toml``: ``values["table.key"]`` -> number, with ranges and sources."""

    currency: str
    price_year: int
    values: dict[str, float]
    ranges: dict[str, tuple[float, float]]
    sources: dict[str, str]
    path: str = ""

    def __getitem__(self, key: str) -> float:
        return self.values[key]

    def with_value(self, key: str, value: float) -> "Costs":
        """A copy with one number changed (for sensitivities)."""
        if key not in self.values:
            raise KeyError(key)
        return replace(self, values={**self.values, key: float(value)})

    @property
    def rate(self) -> float:
        return self.values["finance.discount_rate"]


def load_costs(path: str | Path | None = None) -> Costs:
    """Read ``costs.toml`` (default ``data/costs.toml``) strictly.

    Every number needs a source and a range ``[low, high]`` with ``low <= value <= high``;
    costs must be >= 0, lives > 0, the discount rate > -100 %. Problems are one-line
    :class:`InputError` naming the file and the field.
    """
    path = Path(path) if path is not None else data_dir() / "costs.toml"
    doc = load_toml(path)
    check_keys(doc, ["currency", "price_year", "ranges", "sources", *_NUMBERS], file=path)
    currency = text(doc, "currency", file=path)
    year = doc.get("price_year")
    if isinstance(year, bool) or not isinstance(year, int) or not 1900 <= year <= 2200:
        raise InputError(f"expected a year, got {year!r}", file=path, field="price_year")
    sources = table(doc, "sources", file=path)
    ranges_t = table(doc, "ranges", file=path)
    need_source(sources, "price_year", file=path)
    values, ranges = {}, {}
    for name_of_table, numbers in _NUMBERS.items():
        t = table(doc, name_of_table, file=path)
        check_keys(t, numbers, file=path, where=name_of_table)
        for key in numbers:
            name = f"{name_of_table}.{key}"
            v = bounds.check(f"costs.{name}", number(t, key, file=path, where=name_of_table), file=path, field=name)
            need_source(sources, name, file=path)
            ranges[name] = _range(ranges_t, name, v, bounds.bound(f"costs.{name}"), path)
            values[name] = v
    for name in ranges_t:
        if name not in values:
            raise InputError("range of an unknown value", file=path, field=f"ranges.{name}")
    return Costs(currency.strip(), year, values, ranges, {k: str(v) for k, v in sources.items()}, str(path))


def _range(ranges: dict, name: str, value: float, limits: bounds.Bound, path: Path) -> tuple[float, float]:
    r = ranges.get(name)
    field = f"ranges.{name}"
    if r is None:
        raise InputError("value has no plausible range (add [low, high] to [ranges])", file=path, field=field)
    ok = isinstance(r, list) and len(r) == 2 and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in r)
    if not ok or not float(r[0]) <= value <= float(r[1]):
        raise InputError(f"expected [low, high] around the value {value:g}, got {r!r}", file=path, field=field)
    a, b = float(r[0]), float(r[1])
    if a < limits.low or (limits.low_open and a == limits.low) or b > limits.high:
        raise InputError(f"range outside the allowed limits, got {r!r}", file=path, field=field)
    return a, b


# --- discounting -----------------------------------------------------------------------------

def capital_recovery_factor(rate: float, years: float) -> float:
    """``CRF(r, N) = r (1 + r)^N / ((1 + r)^N - 1)`` [1/yr]; ``1 / N`` at ``r = 0``.

    Parameters
    ----------
    rate : float
        Real discount rate per year [-], > -1.
    years : float
        Life [yr], > 0.
    """
    if not rate > -1.0:
        raise InputError(f"a discount rate must be > -100 %, got {rate:.1%}", field="finance.discount_rate")
    if not years > 0:
        raise InputError(f"must be > 0, got {years!r}", field="life_years")
    if abs(rate) < 1e-12:
        return 1.0 / years
    g = (1.0 + rate) ** years
    return rate * g / (g - 1.0)


def equivalent_annual_cost(capital: float, rate: float, years: float, maintenance_per_year: float = 0.0) -> float:
    """Capital spread over its life at the discount rate, plus yearly maintenance [currency/yr]."""
    return capital * capital_recovery_factor(rate, years) + maintenance_per_year


def discounted_payback_years(upfront: float, saving_per_year: float, rate: float) -> float:
    """Years ``n`` until ``sum_{t<=n} saving / (1 + r)^t`` reaches ``upfront`` (continuous in ``n``) [yr].

    0 if nothing is to be paid back, ``inf`` if it never is.
    """
    if upfront <= 0:
        return 0.0
    if saving_per_year <= 0:
        return math.inf
    if abs(rate) < 1e-12:
        return upfront / saving_per_year
    x = 1.0 - rate * upfront / saving_per_year
    return -math.log(x) / math.log1p(rate) if x > 0 else math.inf


def bump_annual_cost(costs: Costs, battery_wh: float = 0.0) -> dict[str, float]:
    """Upfront and equivalent annual cost of one bump with its electronics and a battery.

    Returns
    -------
    dict
        ``upfront`` [currency], ``maintenance_per_year``, ``annual_cost`` [currency/yr].
    """
    r = costs.rate
    battery_cost = battery_wh * costs["battery.cost_per_wh"]
    annual = (equivalent_annual_cost(costs["harvester.installed_cost"], r, costs["harvester.life_years"],
                                     costs["harvester.maintenance_per_year"])
              + equivalent_annual_cost(costs["electronics.installed_cost"], r, costs["electronics.life_years"],
                                       costs["electronics.maintenance_per_year"])
              + equivalent_annual_cost(battery_cost, r, costs["battery.life_years"]))
    return {"upfront": costs["harvester.installed_cost"] + costs["electronics.installed_cost"] + battery_cost,
            "maintenance_per_year": costs["harvester.maintenance_per_year"]
            + costs["electronics.maintenance_per_year"],
            "annual_cost": annual}


def lcoe(costs: Costs, energy_kwh_per_year: float) -> float:
    """Levelised cost of the delivered energy of one bump and its electronics [currency/kWh].

    The battery is not included (it belongs to the device, see :func:`device_costs`); ``inf``
    where nothing is delivered.
    """
    annual = bump_annual_cost(costs)["annual_cost"]
    return annual / energy_kwh_per_year if energy_kwh_per_year > 0 else math.inf


# --- energy per bump -------------------------------------------------------------------------

def _groups(df: pd.DataFrame) -> list[str]:
    """Keys that tell rows apart besides the bump: design and day type where several ran."""
    return [c for c in ("design", "day_type") if c in df.columns and df[c].nunique() > 1] + ["bump_id"]


def seed_years(daily: pd.DataFrame, days_per_year: float | Mapping[str, float] = 365.0) -> pd.DataFrame:
    """Delivered energy of a year per (design, bump, seed) [kWh/yr].

    Each seed's days are scaled to 24 h (``duration_s``) and averaged per day type; the year is
    ``sum_dt mean_dt * days_dt`` with ``days_per_year`` a mapping day type -> days a year (day
    types of the table missing from it are an error), scaled to 365 days if the day types run
    cover fewer (the rest of the year taken to be like them); a number takes every day of the
    year like the mean simulated day.

    Returns
    -------
    DataFrame
        ``[design,] bump_id, seed, energy_delivered_kwh_per_year, days_covered``.
    """
    need = ["seed", "bump_id", "duration_s", "energy_delivered_wh"]
    missing = [c for c in need if c not in daily.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="daily")
    df = daily[daily["duration_s"] > 0].copy()
    df["kwh_per_day"] = df["energy_delivered_wh"] / 1000.0 * 86400.0 / df["duration_s"]
    if "day_type" not in df.columns:
        df["day_type"] = ""
    keys = [c for c in ("design",) if c in df.columns and df[c].nunique() > 1] + ["bump_id", "seed"]
    means = df.groupby(keys + ["day_type"], sort=True)["kwh_per_day"].mean().reset_index()
    if isinstance(days_per_year, Mapping):
        unknown = sorted(set(means["day_type"]) - set(days_per_year))
        if unknown:
            raise InputError(f"no days a year for day type(s) {', '.join(map(str, unknown))}", field="days_per_year")
        means["days"] = means["day_type"].map(lambda d: float(days_per_year[d]))
    else:
        if not 0 < float(days_per_year) <= 366:
            raise InputError(f"must be in (0, 366], got {days_per_year!r}", field="days_per_year")
        means["days"] = float(days_per_year) / means.groupby(keys)["day_type"].transform("nunique")
    means["kwh"] = means["kwh_per_day"] * means["days"]
    out = means.groupby(keys, sort=True).agg(kwh=("kwh", "sum"), days=("days", "sum")).reset_index()
    scale = np.where(out["days"] < 365.0, 365.0 / out["days"], 1.0) if isinstance(days_per_year, Mapping) else 1.0
    out["energy_delivered_kwh_per_year"] = out["kwh"] * scale
    out["days_covered"] = out["days"]
    return out.drop(columns=["kwh", "days"])


def bump_economics(daily: pd.DataFrame, costs: Costs,
                   days_per_year: float | Mapping[str, float] = 365.0) -> pd.DataFrame:
    """LCOE and payback against the grid per bump.

    The year's energy is :func:`seed_years`' per seed; its mean, median (P50) and the value
    exceeded by 90 % of the seeds (P90, the 10th percentile) give ``lcoe_mean``, ``lcoe_p50``,
    ``lcoe_p90``. These spread over the traffic's randomness between seeds only (a year averages
    its days, so a day's P90 would overstate the spread of a year).

    Returns
    -------
    DataFrame
        ``[design,] bump_id, seeds, days_covered, energy_delivered_kwh_per_year`` (mean over
        seeds), ``energy_delivered_kwh_per_year_p50``, ``_p90``, ``upfront`` [currency],
        ``annual_cost`` [currency/yr], ``lcoe_mean``, ``lcoe_p50``, ``lcoe_p90``
        [currency/kWh], ``grid_value_per_year`` [currency/yr], ``payback_years``,
        ``discounted_payback_years`` [yr] (``inf``: never).
    """
    years = seed_years(daily, days_per_year)
    keys = [c for c in years.columns if c not in ("seed", "energy_delivered_kwh_per_year", "days_covered")]
    cost = bump_annual_cost(costs)
    tariff = costs["grid.tariff_per_kwh"]
    out = []
    for key, g in years.groupby(keys, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        v = g["energy_delivered_kwh_per_year"].to_numpy(dtype=float)
        year = {"mean": float(v.mean()), "p50": float(np.percentile(v, 50)), "p90": float(np.percentile(v, 10))}
        value = year["mean"] * tariff
        saving = value - cost["maintenance_per_year"]
        upfront = cost["upfront"] - costs["grid.connection_cost"]
        simple = 0.0 if upfront <= 0 else (upfront / saving if saving > 0 else math.inf)
        out.append({**dict(zip(keys, key)), "seeds": len(v), "days_covered": float(g["days_covered"].iloc[0]),
                    "energy_delivered_kwh_per_year": year["mean"],
                    "energy_delivered_kwh_per_year_p50": year["p50"],
                    "energy_delivered_kwh_per_year_p90": year["p90"],
                    "upfront": cost["upfront"], "annual_cost": cost["annual_cost"],
                    **{f"lcoe_{s}": (cost["annual_cost"] / e if e > 0 else math.inf) for s, e in year.items()},
                    "grid_value_per_year": value, "payback_years": simple,
                    "discounted_payback_years": discounted_payback_years(upfront, saving, costs.rate)})
    return pd.DataFrame(out)


# --- PV alternative --------------------------------------------------------------------------

def clearsky_monthly_irradiation(latitude_deg: float, longitude_deg: float, clear_sky_fraction: float = 1.0,
                                 *, tilt_deg: float | None = None, year: int = 2023) -> pd.DataFrame:
    """Mean daily irradiation per month in the plane of a fixed panel, from pvlib's clear sky.

    Ineichen clear sky with pvlib's bundled Linke turbidity climatology (no network), hourly
    over ``year`` (UTC; whole days, so the time zone does not change the sums), transposed to a
    panel tilted at ``tilt_deg`` (default ``|latitude|``) facing the equator (isotropic sky,
    ground albedo 0.25), times ``clear_sky_fraction``.

    Returns
    -------
    DataFrame
        ``month, irradiation_kwh_per_m2_day, source``.
    """
    try:
        import pvlib
    except ImportError:
        raise InputError("the PV comparison needs pvlib (pip install 'sbeh-yield[assessment]'), "
                         "or give a monthly irradiation table", field="pv") from None
    if not (-90 <= latitude_deg <= 90 and -180 <= longitude_deg <= 180):
        raise InputError(f"latitude/longitude out of range: {latitude_deg}, {longitude_deg}", field="location")
    tilt = abs(latitude_deg) if tilt_deg is None else float(tilt_deg)
    azimuth = 180.0 if latitude_deg >= 0 else 0.0
    times = pd.date_range(f"{year}-01-01 00:30", f"{year}-12-31 23:30", freq="1h", tz="UTC")
    loc = pvlib.location.Location(latitude_deg, longitude_deg, tz="UTC", altitude=0.0)
    sky = loc.get_clearsky(times, model="ineichen")
    sun = loc.get_solarposition(times)
    poa = pvlib.irradiance.get_total_irradiance(tilt, azimuth, sun["apparent_zenith"], sun["azimuth"],
                                                sky["dni"], sky["ghi"], sky["dhi"], albedo=0.25,
                                                model="isotropic")["poa_global"].fillna(0.0).clip(lower=0.0)
    by_month = poa.groupby(poa.index.month)
    daily = by_month.sum() / 1000.0 / (by_month.size() / 24.0)  # Wh/m^2 in 1 h bins -> kWh/m^2/d
    return pd.DataFrame({"month": daily.index.astype(np.int64),
                         "irradiation_kwh_per_m2_day": daily.to_numpy() * clear_sky_fraction,
                         "source": f"pvlib {pvlib.__version__} Ineichen clear sky x {clear_sky_fraction:g}, "
                                   f"tilt {tilt:.0f} deg facing the equator"})


def size_pv(device_wh_per_day: float, irradiation: pd.DataFrame, costs: Costs, battery) -> dict[str, float]:
    """PV panel and battery for a device on the darkest month, and their costs.

    Parameters
    ----------
    device_wh_per_day : float
        The device's energy [Wh/d].
    irradiation : DataFrame
        ``month, irradiation_kwh_per_m2_day`` (plane of the panel).
    costs : Costs
    battery : :class:`sbeh_yield.budgets.sizing.Battery`
        Efficiencies and depth of discharge of the storage.

    Returns
    -------
    dict
        ``pv_peak_power_w`` [W], ``pv_battery_wh`` [Wh], ``pv_upfront`` [currency],
        ``pv_annual_cost`` [currency/yr], ``darkest_month``.
    """
    h = irradiation.set_index("month")["irradiation_kwh_per_m2_day"]
    darkest = int(h.idxmin())
    eta = battery.charge_efficiency * battery.discharge_efficiency
    wp = device_wh_per_day / (float(h.min()) * costs["pv.performance_ratio"] * eta)
    batt = costs["pv.autonomy_days"] * device_wh_per_day / (battery.depth_of_discharge * battery.discharge_efficiency)
    r = costs.rate
    panel = costs["pv.fixed_cost"] + wp * costs["pv.module_cost_per_wp"]
    batt_cost = batt * costs["battery.cost_per_wh"]
    annual = (equivalent_annual_cost(panel, r, costs["pv.life_years"], costs["pv.maintenance_per_year"])
              + equivalent_annual_cost(batt_cost, r, costs["battery.life_years"]))
    return {"pv_peak_power_w": wp, "pv_battery_wh": batt, "pv_upfront": panel + batt_cost,
            "pv_annual_cost": annual, "darkest_month": darkest}


# --- per device ------------------------------------------------------------------------------

def device_costs(sizing: pd.DataFrame, costs: Costs, battery,
                 irradiation: pd.DataFrame | None = None) -> pd.DataFrame:
    """Cost per device-year powered by each bump, against PV plus battery and against the grid.

    Parameters
    ----------
    sizing : DataFrame
        :func:`sbeh_yield.budgets.sizing.size_devices` output (``seed, bump_id, device,
        verdict, verdict_code, min_battery_wh, battery_wh, device_energy_wh_per_day``); the
        worst seed (largest battery) decides.
    costs : Costs
    battery : Battery
        The storage's efficiencies and depth of discharge (``data/devices.toml``).
    irradiation : DataFrame or None
        Monthly irradiation for the PV alternative; None leaves the PV columns NaN.

    Returns
    -------
    DataFrame
        ``[design, day_type,] bump_id, device, verdict, verdict_code, battery_wh`` (the smallest
        battery with which the bump runs it, the sizing's ``min_battery_wh``, priced like the PV
        side's battery; NaN if it cannot run), ``device_energy_wh_per_day``,
        ``bump_upfront``, ``bump_cost_per_device_year`` (NaN where it cannot run),
        ``pv_peak_power_w``, ``pv_battery_wh``, ``pv_upfront``, ``pv_cost_per_device_year``,
        ``grid_cost_per_device_year``, ``payback_vs_pv_years`` [yr], ``cheapest``.
    """
    need = ["seed", "bump_id", "device", "verdict", "verdict_code", "min_battery_wh", "battery_wh",
            "device_energy_wh_per_day"]
    missing = [c for c in need if c not in sizing.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="sizing")
    keys = [k for k in _groups(sizing) if k != "day_type"] + ["device"]  # the worst day type decides too
    r = costs.rate
    grid_fixed = equivalent_annual_cost(costs["grid.connection_cost"], r, costs["harvester.life_years"])
    rows = []
    for key, g in sizing.groupby(keys, sort=True):
        worst = g.sort_values(["min_battery_wh", "seed"], kind="stable").iloc[-1]
        code = worst["verdict_code"]
        batt = float(worst["min_battery_wh"]) if code in ("runs", "needs_larger_battery") else math.nan
        e_day = float(worst["device_energy_wh_per_day"])
        bump = bump_annual_cost(costs, 0.0 if math.isnan(batt) else batt)
        runs = not math.isnan(batt)
        pv = size_pv(e_day, irradiation, costs, battery) if irradiation is not None else \
            dict.fromkeys(["pv_peak_power_w", "pv_battery_wh", "pv_upfront", "pv_annual_cost"], math.nan)
        grid = e_day / 1000.0 * 365.0 * costs["grid.tariff_per_kwh"] + grid_fixed  # the device runs all year
        row = {**dict(zip(keys, key)), "verdict": worst["verdict"], "verdict_code": code, "battery_wh": batt,
               "device_energy_wh_per_day": e_day,
               "bump_upfront": bump["upfront"] if runs else math.nan,
               "bump_cost_per_device_year": bump["annual_cost"] if runs else math.nan,
               "pv_peak_power_w": pv["pv_peak_power_w"], "pv_battery_wh": pv["pv_battery_wh"],
               "pv_upfront": pv["pv_upfront"], "pv_cost_per_device_year": pv["pv_annual_cost"],
               "grid_cost_per_device_year": grid}
        row["payback_vs_pv_years"] = _payback_vs(bump, pv, costs) if runs and irradiation is not None else math.nan
        options = {"bump": row["bump_cost_per_device_year"], "pv": row["pv_cost_per_device_year"], "grid": grid}
        options = {k: v for k, v in options.items() if not math.isnan(v)}
        row["cheapest"] = min(options, key=options.get)
        rows.append(row)
    return pd.DataFrame(rows)


def _payback_vs(bump: dict, pv: dict, costs: Costs) -> float:
    """Years for the bump's lower yearly costs to pay back its extra upfront cost over PV."""
    pv_yearly = costs["pv.maintenance_per_year"]
    extra = bump["upfront"] - pv["pv_upfront"]
    saving = pv_yearly - bump["maintenance_per_year"]
    if extra <= 0:
        return 0.0 if saving >= 0 else math.inf
    return extra / saving if saving > 0 else math.inf


# --- sensitivity and the inputs table --------------------------------------------------------

def lcoe_sensitivity(costs: Costs, energy_kwh_per_year: float) -> pd.DataFrame:
    """LCOE with each input of the bump at the low and high end of its range, one at a time.

    Returns
    -------
    DataFrame
        ``input, low, high, lcoe_at_low, lcoe_at_high`` [currency/kWh], the largest swing first;
        the base LCOE is :func:`lcoe` with the file's values.
    """
    rows = []
    for name in costs.values:
        if not name.startswith(("harvester.", "electronics.", "finance.")):
            continue
        lo, hi = costs.ranges[name]
        rows.append({"input": name, "low": lo, "high": hi,
                     "lcoe_at_low": lcoe(costs.with_value(name, lo), energy_kwh_per_year),
                     "lcoe_at_high": lcoe(costs.with_value(name, hi), energy_kwh_per_year)})
    df = pd.DataFrame(rows)
    swing = (df["lcoe_at_high"] - df["lcoe_at_low"]).abs()
    return df.assign(_s=swing).sort_values("_s", ascending=False, kind="stable").drop(columns="_s").reset_index(drop=True)


def cost_inputs(costs: Costs) -> pd.DataFrame:
    """The inputs as a table: ``input, value, low, high, source`` (for the report)."""
    return pd.DataFrame([{"input": k, "value": v, "low": costs.ranges[k][0], "high": costs.ranges[k][1],
                          "source": costs.sources.get(k, "")} for k, v in costs.values.items()])


@dataclass(repr=False)
class Assessment:
    """The economics tables of one run (all DataFrames; money in ``currency``; a short ``repr``)."""


    currency: str
    bumps: pd.DataFrame
    devices: pd.DataFrame
    sensitivity: pd.DataFrame
    inputs: pd.DataFrame
    irradiation: pd.DataFrame | None
    notes: list[str] = field(default_factory=list)

    def __repr__(self) -> str:
        devices = self.devices["device"].nunique() if "device" in self.devices else 0
        sizes = ", ".join(f"{k} ({len(v):,}×{len(v.columns)})" for k, v in self.tables().items())
        return (f"Assessment: cost of energy of {len(self.bumps)} bump(s) and {devices} device(s), in "
                f"{self.currency}\n  tables (rows×columns): {sizes}")

    def tables(self) -> dict[str, pd.DataFrame]:
        """The tables under the names :func:`sbeh_yield.output.html.render_report` reads."""
        out = {"economics_bumps": self.bumps, "economics_devices": self.devices,
               "economics_sensitivity": self.sensitivity, "economics_inputs": self.inputs}
        if self.irradiation is not None:
            out["irradiation"] = self.irradiation
        return out


def assess(daily: pd.DataFrame, sizing: pd.DataFrame | None = None, *, costs: Costs | None = None,
           battery=None, irradiation: pd.DataFrame | None = None, latitude_deg: float | None = None,
           longitude_deg: float | None = None,
           days_per_year: float | Mapping[str, float] = 365.0) -> Assessment:
    """Everything economic about a run: LCOE per bump, costs per device, sensitivity, inputs.

    The PV comparison uses ``irradiation`` if given, else pvlib's clear sky at the location if
    given, else it is left out (and a note says so).
    """
    costs = costs or load_costs()
    if battery is None:
        battery = load_devices()[1]
    notes = []
    if irradiation is None and latitude_deg is not None and longitude_deg is not None:
        import importlib.util

        if importlib.util.find_spec("pvlib") is None:
            notes.append("pvlib is not installed (pip install 'sbeh-yield[assessment]'): the PV alternative was "
                         "not sized; give a monthly irradiation table or install it.")
            latitude_deg = None
        else:
            irradiation = clearsky_monthly_irradiation(latitude_deg, longitude_deg, costs["pv.clear_sky_fraction"])
    if irradiation is None and not notes:
        notes.append("The site's location is missing (a network without projection and no latitude/longitude "
                     "given) and no irradiation table: the PV alternative was not sized.")
    bumps = bump_economics(daily, costs, days_per_year)
    devices = device_costs(sizing, costs, battery, irradiation) \
        if sizing is not None and len(sizing) else pd.DataFrame()
    energy = float(bumps["energy_delivered_kwh_per_year"].median()) if len(bumps) else 0.0
    return Assessment(costs.currency, bumps, devices, lcoe_sensitivity(costs, energy), cost_inputs(costs),
                      irradiation, notes)
