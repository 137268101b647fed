"""The headline per bump: the one table the terminal, ``--json``, ``report.html`` and ``bumps.geojson`` show.

:func:`headline` makes it from a run's report tables as the page reads them
(:func:`sbeh_yield.output.report_inputs.page_tables`: a window shorter than a day already
expanded to a day by its stated profile), so every place that shows a bump's energy shows the
same numbers under the same names (:data:`LABELS`, units in brackets; the columns are
registered in :mod:`sbeh_yield.columns` as the ``headline`` table):

- delivered energy per day [kWh/d], P50 and P90 first (exceeded with 50 % and 90 %
  probability): over every uncertainty source where the run's ``exceedance`` table covers the
  row (one day type), else over the simulated seed-days; then the mean;
- vehicles per day, the generator's energy per day (labelled as such: before the rated chain's
  limits and the power electronics) and what the ratings clip;
- the devices the bump runs with the default battery and those it runs with a larger one (the
  worst traffic seed decides), and the delivered energy's share by vehicle class.

Numbers are shown to :data:`SIGNIFICANT_DIGITS` (:func:`num` for reading, :func:`rounded` for
``--json``).
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield.columns import VARIABLES, require

#: Digits a headline number is shown with. The default model's error against the public
#: measurements is 27 % (docs/validation.md) and P50/P90 spread by tens of percent: a fourth
#: digit would be noise.
SIGNIFICANT_DIGITS = 3
#: Smallest magnitude shown as other than 0, per unit [that unit]: 1 mWh/d is about a thousandth
#: of one car's crossing (campus: ~0.5 Wh of delivered energy per vehicle); a tenth of a
#: vehicle a day; a thousandth of a share. Below it a value is float noise (1.6e-20).
RESOLUTION = {"kWh/d": 1e-6, "kWh": 1e-6, "1/d": 0.1, "1": 1e-3, "Wh": 1e-3, "W": 1e-4}

#: Column -> label, in the order every view shows them (the report's headers, the terminal's).
LABELS = {
    "energy_delivered_kwh_per_day_p50": "delivered P50 [kWh/day]",
    "energy_delivered_kwh_per_day_p90": "delivered P90 [kWh/day]",
    "energy_delivered_kwh_per_day_mean": "delivered mean [kWh/day]",
    "vehicles_per_day": "vehicles per day",
    "generator_energy_kwh_per_day": "generator energy [kWh/day]",
    "clipped_energy_kwh_per_day": "clipped by the ratings [kWh/day]",
    "clipped_share": "clipped share",
    "energy_delivered_kwh_in_window": "delivered in the simulated window [kWh]",
    "vehicles_in_window": "vehicles in the simulated window",
    "devices_run": "devices it runs",
    "devices_need_battery_wh": "devices it runs with a larger battery [Wh]",
    "delivered_share_by_class": "delivered share by vehicle class",
}
#: Columns shown as text (lists and mappings), not as numbers.
TEXT_COLUMNS = ("devices_run", "devices_need_battery_wh", "delivered_share_by_class")
#: Keys that tell rows apart besides the bump (shown where several ran).
KEYS = ("design", "day_type")
#: The clipped energy is shown where it is above this share of the converter's energy plus it at a bump.
CLIPPED_SHOWN_SHARE = 0.01


def num(v, digits: int = SIGNIFICANT_DIGITS, *, inf: str = "never") -> str:
    """A number for reading: ``digits`` significant digits, thousands separators, no exponent."""
    if v is None:
        return "–"
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(x):
        return "–"
    if math.isinf(x):
        return inf
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    decimals = max(0, digits - 1 - mag)
    return f"{x:,.{decimals}f}"


def round_value(x: float, unit: str | None) -> float:
    """``x`` to :data:`SIGNIFICANT_DIGITS` and 0 below the unit's :data:`RESOLUTION` (NaN, inf kept)."""
    x = float(x)
    if not math.isfinite(x) or x == 0:
        return x
    if abs(x) < RESOLUTION.get(unit or "", 0.0):
        return 0.0
    return float(f"{x:.{SIGNIFICANT_DIGITS}g}")


def _groups(daily: pd.DataFrame) -> list[str]:
    return [c for c in KEYS if c in daily.columns and daily[c].nunique() > 1] + ["bump_id"]


def _per_day(df: pd.DataFrame, column: str) -> pd.Series:
    return df[column] * 86400.0 / df["duration_s"]


def headline(tables: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """One row per bump (per design and day type where several ran); columns in :data:`LABELS` order.

    ``tables``: ``daily`` (required: ``seed, bump_id, day, duration_s, energy_wh,
    energy_delivered_wh, vehicles``), optionally ``daily_simulated`` (the window as simulated,
    where ``daily`` is its expansion), ``exceedance``, ``sizing`` and ``classes``. The ``basis``
    column says where P50/P90 came from (``exceedance`` or ``seed-days``).
    """
    daily = tables["daily"]
    require(daily, ["seed", "bump_id", "day", "duration_s", "energy_delivered_wh"], what="daily")
    d = daily[daily["duration_s"] > 0].copy()
    keys = _groups(d)
    d["delivered_kwh"] = _per_day(d, "energy_delivered_wh") / 1000.0
    d["generator_kwh"] = _per_day(d, "energy_wh") / 1000.0 if "energy_wh" in d else np.nan
    d["vehicles_day"] = _per_day(d, "vehicles") if "vehicles" in d else np.nan
    g = d.groupby(keys, sort=True)
    out = pd.DataFrame({
        "energy_delivered_kwh_per_day_p50": g["delivered_kwh"].quantile(0.5),
        "energy_delivered_kwh_per_day_p90": g["delivered_kwh"].quantile(0.1),  # exceeded on 90 % of seed-days
        "energy_delivered_kwh_per_day_mean": g["delivered_kwh"].mean(),
        "vehicles_per_day": g["vehicles_day"].mean(),
        "generator_energy_kwh_per_day": g["generator_kwh"].mean()})
    basis = _exceedance(out, tables.get("exceedance"), keys)
    sim = tables.get("daily_simulated")
    _clipped(out, d, sim if sim is not None else daily, keys)
    if sim is not None and len(sim):
        s = sim.groupby([*keys, "seed"])["energy_delivered_wh"].sum() / 1000.0
        out["energy_delivered_kwh_in_window"] = s.groupby(level=keys).mean()
    runs, larger = _devices(tables.get("sizing"), keys)
    sized = runs is not None
    runs, larger = runs or {}, larger or {}
    out["devices_run"] = [runs.get(k, []) if sized else None for k in out.index]
    out["devices_need_battery_wh"] = [larger.get(k, {}) for k in out.index]
    shares = _class_shares(tables.get("classes"), keys)
    out["delivered_share_by_class"] = [shares.get(k, {}) for k in out.index]
    if _unexpanded(tables.get("window")):  # a window without a clock: as simulated, never scaled to a day
        sums = d.groupby([*keys, "seed"])[["energy_delivered_wh", "vehicles"]].sum()
        out["energy_delivered_kwh_in_window"] = sums["energy_delivered_wh"].groupby(level=keys).mean() / 1000.0
        out["vehicles_in_window"] = sums["vehicles"].groupby(level=keys).mean()
        for c in ("energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90",
                  "energy_delivered_kwh_per_day_mean", "vehicles_per_day", "generator_energy_kwh_per_day",
                  "clipped_energy_kwh_per_day"):
            out[c] = np.nan
        basis = "window"
    out = out.reset_index()
    out["basis"] = basis
    return out[[*keys, *(c for c in LABELS if c in out.columns), "basis"]]


def _unexpanded(window: pd.DataFrame | None) -> bool:
    """The run's ``window`` table is of a window without a clock, reported as simulated."""
    return bool(window is not None and len(window) and "expanded" in window and not window["expanded"].all())


def _exceedance(out: pd.DataFrame, exc: pd.DataFrame | None, keys: list[str]) -> str:
    """P50/P90/mean from the exceedance table (every uncertainty source) where it covers the rows:
    one day type (its day is the year's average day), by design where several."""
    cols = ["energy_delivered_wh_per_day_mean", "energy_delivered_wh_per_day_p50", "energy_delivered_wh_per_day_p90"]
    if exc is None or not len(exc) or "day_type" in keys or not all(c in exc for c in cols):
        return "seed-days"
    by = [k for k in keys if k in exc.columns]
    if by != keys:
        return "seed-days"
    x = exc.groupby(by, sort=True)[cols].first() / 1000.0
    x = x.reindex(out.index)
    if x.isna().any().any():
        return "seed-days"
    for stat in ("p50", "p90", "mean"):
        out[f"energy_delivered_kwh_per_day_{stat}"] = x[f"energy_delivered_wh_per_day_{stat}"].to_numpy()
    return "exceedance"


def _clipped(out: pd.DataFrame, d: pd.DataFrame, sim: pd.DataFrame, keys: list[str]) -> None:
    """What the ratings clip a day [kWh/d], and its share of the converter's energy plus it.

    Where ``d`` is a window's expansion it has no clipped energy: the expansion scales every
    energy of a (seed, bump) by one factor, so the simulated window's clipped-to-generator ratio holds."""
    if "clipped_energy_wh" not in sim or "energy_load_wh" not in sim:
        return
    s = sim.groupby(keys)[["energy_wh", "energy_load_wh", "clipped_energy_wh"]].sum()
    if "clipped_energy_wh" in d:
        clipped = d.assign(c=_per_day(d, "clipped_energy_wh") / 1000.0).groupby(keys)["c"].mean()
    else:
        ratio = np.divide(s["clipped_energy_wh"], s["energy_wh"], out=np.zeros(len(s)), where=s["energy_wh"] > 0)
        clipped = out["generator_energy_kwh_per_day"] * pd.Series(ratio, index=s.index).reindex(out.index)
    total = s["energy_load_wh"] + s["clipped_energy_wh"]
    share = np.divide(s["clipped_energy_wh"], total, out=np.zeros(len(s)), where=total > 0)
    out["clipped_energy_kwh_per_day"] = clipped.reindex(out.index)
    out["clipped_share"] = pd.Series(share, index=s.index).reindex(out.index)


def _key(k) -> tuple:
    return k if isinstance(k, tuple) else (k,)


def _devices(sizing: pd.DataFrame | None, keys: list[str]) -> tuple[dict | None, dict | None]:
    """Per row: devices that run with the default battery, and ``{device: battery [Wh]}`` of
    those that run with a larger one, in the seed that needs the largest battery (None, None:
    no sizing)."""
    need = ["bump_id", "device", "verdict_code", "min_battery_wh", "seed"]
    if sizing is None or not len(sizing) or not all(c in sizing for c in need) or \
            not all(k in sizing for k in keys):
        return None, None
    s = sizing.sort_values([*keys, "device", "min_battery_wh", "seed"], kind="stable")
    worst = s.groupby([*keys, "device"], sort=True).tail(1)
    runs, larger = {}, {}
    for k, g in worst.groupby(keys, sort=True):
        k = k if len(keys) > 1 else _key(k)[0]
        g = g.sort_values("device")
        runs[k] = [str(x) for x in g.loc[g["verdict_code"] == "runs", "device"]]
        big = g[g["verdict_code"] == "needs_larger_battery"]
        larger[k] = {str(dev): float(b) for dev, b in zip(big["device"], big["min_battery_wh"])}
    return runs, larger


def _class_shares(classes: pd.DataFrame | None, keys: list[str]) -> dict:
    """Per row: ``{class: share of the delivered energy}``, largest first."""
    if classes is None or not len(classes) or "energy_delivered_wh" not in classes or \
            not all(k in classes for k in keys):
        return {}
    e = classes.groupby([*keys, "class_key"])["energy_delivered_wh"].sum()
    out = {}
    for k, g in e.groupby(level=keys, sort=True):
        k = k if len(keys) > 1 else _key(k)[0]
        total = g.sum()
        if total > 0:
            g = (g / total).droplevel(keys).sort_values(ascending=False, kind="stable")
            out[k] = {str(c): float(v) for c, v in g.items()}
    return out


def units() -> dict[str, str | None]:
    """``{column: unit}`` of the headline (from the column registry)."""
    return {c: VARIABLES[c].unit for c in LABELS}


def rounded(value, unit: str | None):
    """A headline value for JSON: floats rounded (:func:`round_value`), lists and mappings inside."""
    if isinstance(value, dict):
        return {str(k): rounded(v, unit) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [rounded(v, unit) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        x = round_value(value, unit)
        return None if math.isnan(x) else x
    return value


def records(table: pd.DataFrame) -> list[dict]:
    """The headline as JSON-ready records: numbers rounded, lists as arrays, mappings as objects."""
    u = units()
    # the share by class is a share; the larger batteries are Wh
    u.update(delivered_share_by_class="1", devices_need_battery_wh="Wh")
    return [{c: rounded(v, u.get(c)) for c, v in row.items()} for row in table.to_dict(orient="records")]


def cells(row: Mapping, column: str, *, top_classes: int = 3) -> str:
    """One headline value as text (the terminal's and the report's cell)."""
    v = row.get(column)
    if column == "devices_run":
        return "sizing not computed" if v is None else (", ".join(v) if v else "none")
    if column == "devices_need_battery_wh":
        return ", ".join(f"{dev} (≥ {num(b, 2)} Wh)" for dev, b in v.items()) if v else "–"
    if column == "delivered_share_by_class":
        return ", ".join(f"{c} {100.0 * s:.0f} %" for c, s in list(v.items())[:top_classes]) if v else "–"
    if column == "clipped_share":
        return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100.0 * v:.0f} %"
    return num(v)


def shown(table: pd.DataFrame) -> list[str]:
    """The headline columns a view shows: P50, P90, mean, vehicles, generator energy and the devices
    always; the clipped energy where a bump loses more than :data:`CLIPPED_SHOWN_SHARE` to it; the
    window's own energy where a window was expanded; larger batteries where a device needs one."""
    cols = ["energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90", "energy_delivered_kwh_per_day_mean",
            "vehicles_per_day", "generator_energy_kwh_per_day"]
    if "vehicles_in_window" in table:  # a window without a clock: nothing per day
        cols = ["vehicles_in_window"]
    if "clipped_share" in table and (table["clipped_share"] > CLIPPED_SHOWN_SHARE).any():
        cols += ["clipped_energy_kwh_per_day", "clipped_share"]
    if "energy_delivered_kwh_in_window" in table:
        cols.append("energy_delivered_kwh_in_window")
    cols.append("devices_run")
    if "devices_need_battery_wh" in table and table["devices_need_battery_wh"].map(bool).any():
        cols.append("devices_need_battery_wh")
    cols.append("delivered_share_by_class")
    return [c for c in cols if c in table]


def text_table(table: pd.DataFrame) -> tuple[list[str], list[list[str]]]:
    """Headers and rows of text of the headline as every view shows it (:func:`shown`, :func:`cells`);
    the first column is the bump (with its design and day type where several ran)."""
    cols = shown(table)
    rows = []
    for row in table.to_dict(orient="records"):
        parts = [str(row[k]) for k in KEYS if k in row]
        bump = str(row["bump_id"]) + (f" ({', '.join(parts)})" if parts else "")
        rows.append([bump] + [cells(row, c) for c in cols])
    return ["bump"] + [LABELS[c] for c in cols], rows


__all__ = ["headline", "records", "cells", "shown", "text_table", "num", "round_value", "LABELS", "SIGNIFICANT_DIGITS", "RESOLUTION"]
