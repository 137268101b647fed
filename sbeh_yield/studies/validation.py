"""The model against every public measurement of a speed-bump harvester (``data/validation.toml``).

Each measurement is set up as its source states (design, axle model and load, speed, drive) and
run under each tire model; the model's figure is computed in the measurement's own terms (peak or
pulse-mean power, one phase or all three) and compared with the measured value as the ratio
measured / model. ``docs/validation.md`` holds the table this module makes
(:func:`validation_table`, :func:`markdown`), kept equal to it by a test per row, and the
default tire (``data/tires.toml``) is the one whose ratios lie closest to 1
(:func:`tire_agreement`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import TIRES
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.paths import data_dir
from sbeh_yield import bounds
from sbeh_yield.harvest.axles import axle_for_load, bus_power_w, crossing_trace
from sbeh_yield.inputs.design import load_design

QUANTITIES = ("peak_power", "pulse_mean_power")
#: One phase of a balanced three-phase machine on a resistive load carries ``2 P cos^2(omega t) / 3``:
#: its peak is 2/3 of the total power ``P``, its mean 1/3.
ONE_PHASE_OF_PEAK = 2.0 / 3.0
ONE_PHASE_OF_MEAN = 1.0 / 3.0
#: The pulse of a crossing: from the first to the last instant its load power is above this share of its peak.
PULSE_THRESHOLD = 0.05
_MEASUREMENT_KEYS = ("id", "source", "quote", "device", "vehicle", "speed_kmh", "quantity", "phases", "value_w",
                     "setup", "assumed", "not_modelled")
_SETUP_KEYS = ("name", "design", "axle", "axle_load_kg", "drive")


@dataclass(frozen=True)
class Setup:
    """The model set up for a measurement."""

    name: str
    design: str
    axle: str
    axle_load_kg: float
    drive: str


@dataclass(frozen=True)
class Measurement:
    """One public measurement (a row of ``data/validation.toml``)."""

    id: str
    source: str
    quote: str
    device: str
    vehicle: str
    speed_kmh: float
    quantity: str
    phases: int
    value_w: float
    setups: tuple[Setup, ...]
    assumed: dict
    not_modelled: str | None


def validation_path() -> Path:
    """The bundled measurements file."""
    return data_dir() / "validation.toml"


def load_measurements(path: str | Path | None = None) -> list[Measurement]:
    """Read and check the measurements; a bad row is an :class:`InputError` naming file and field."""
    path = Path(path) if path is not None else validation_path()
    raw = load_toml(path)
    check_keys(raw, ("description", "measurement"), file=path)
    rows = raw.get("measurement")
    if not isinstance(rows, list) or not rows:
        raise InputError("no [[measurement]] rows", file=path, field="measurement")
    out, seen = [], set()
    for i, row in enumerate(rows):
        where = f"measurement[{i}]"
        check_keys(row, _MEASUREMENT_KEYS, file=path, where=where)
        for key in ("id", "source", "quote", "device", "vehicle"):
            if not isinstance(row.get(key), str) or not row[key].strip():
                raise InputError("missing or empty text (every measurement names its source and quotes it)",
                                 file=path, field=f"{where}.{key}")
        if row["id"] in seen:
            raise InputError(f"duplicate id {row['id']!r}", file=path, field=f"{where}.id")
        seen.add(row["id"])
        if row.get("quantity") not in QUANTITIES:
            raise InputError(f"unknown quantity {row.get('quantity')!r} (known: {', '.join(QUANTITIES)})",
                             file=path, field=f"{where}.quantity")
        phases = row.get("phases")
        if phases not in (1, 3) or isinstance(phases, bool):
            raise InputError(f"must be 1 (one phase) or 3 (all phases or DC), got {phases!r}", file=path,
                             field=f"{where}.phases")
        value = number(row, "value_w", file=path, where=where, positive=True)
        speed = number(row, "speed_kmh", file=path, where=where, minimum=0.0)
        setups = tuple(_setup(s, path, f"{where}.setup[{j}]") for j, s in enumerate(row.get("setup") or []))
        not_modelled = row.get("not_modelled")
        if not setups and not (isinstance(not_modelled, str) and not_modelled.strip()):
            raise InputError("a row without a setup must say why in not_modelled", file=path,
                             field=f"{where}.not_modelled")
        if setups:

            bounds.check("bump.crossing_speed_kmh", speed, file=path, field=f"{where}.speed_kmh")
        out.append(Measurement(id=row["id"], source=row["source"], quote=row["quote"], device=row["device"],
                               vehicle=row["vehicle"], speed_kmh=speed, quantity=row["quantity"], phases=int(phases),
                               value_w=value, setups=setups, assumed=dict(row.get("assumed") or {}),
                               not_modelled=not_modelled))
    return out


def _setup(s: dict, path: Path, where: str) -> Setup:
    check_keys(s, _SETUP_KEYS, file=path, where=where)
    for key in ("name", "design", "axle", "drive"):
        if not isinstance(s.get(key), str) or not s[key].strip():
            raise InputError("missing or empty text", file=path, field=f"{where}.{key}")
    return Setup(name=s["name"], design=s["design"], axle=s["axle"],
                 axle_load_kg=number(s, "axle_load_kg", file=path, where=where, positive=True), drive=s["drive"])


def model_figure(m: Measurement, setup: Setup, tire: str) -> float:
    """The model's figure [W] for measurement ``m`` in the measurement's own terms."""

    design = load_design(setup.design)
    axle = axle_for_load(setup.axle, setup.axle_load_kg, tire=tire)
    results, trace = crossing_trace(design, axle, m.speed_kmh / 3.6, setup.drive)
    bus = bus_power_w(design, trace["generator_speed_mps"].to_numpy())
    if m.quantity == "peak_power":
        total = float(bus_power_w(design, np.array([results["peak_generator_speed_mps"]]))[0])
        return total * (ONE_PHASE_OF_PEAK if m.phases == 1 else 1.0)
    t = trace["time_s"].to_numpy()
    above = np.flatnonzero(bus > PULSE_THRESHOLD * bus.max())
    lo, hi = above[0], above[-1]
    if hi <= lo:
        return 0.0
    mean = float(np.trapezoid(bus[lo:hi + 1], t[lo:hi + 1]) / (t[hi] - t[lo]))
    return mean * (ONE_PHASE_OF_MEAN if m.phases == 1 else 1.0)


def validation_table(measurements: list[Measurement] | None = None, tires=TIRES) -> pd.DataFrame:
    """One row per (measurement, setup): the measured value, the model's figure under each tire
    model and the ratio measured / model (``model_<tire>_w``, ``ratio_<tire>``); a row the model
    cannot be set up for has NaN figures."""
    measurements = load_measurements() if measurements is None else measurements
    rows = []
    for m in measurements:
        for k, setup in enumerate(m.setups or (None,)):
            row = {"id": m.id, "setup": setup.name if setup else "not modelled", "primary": k == 0,
                   "quantity": m.quantity, "phases": m.phases, "speed_kmh": m.speed_kmh, "measured_w": m.value_w}
            for tire in tires:
                figure = model_figure(m, setup, tire) if setup else math.nan
                row[f"model_{tire}_w"] = figure
                row[f"ratio_{tire}"] = m.value_w / figure if figure > 0 else math.nan
            rows.append(row)
    return pd.DataFrame(rows)


def tire_agreement(table: pd.DataFrame, tires=TIRES) -> dict[str, float]:
    """Per tire model, the RMS of ``log(measured / model)`` over the primary setups (natural
    log; 0 is perfect agreement, 0.69 a factor of 2)."""
    primary = table[table["primary"]]
    out = {}
    for tire in tires:
        r = primary[f"ratio_{tire}"].to_numpy(dtype=float)
        r = r[np.isfinite(r)]
        out[tire] = float(np.sqrt(np.mean(np.log(r) ** 2))) if len(r) else math.nan
    return out


def supported_tire(table: pd.DataFrame, tires=TIRES) -> str:
    """The tire model the measurements support: the smallest :func:`tire_agreement`."""
    agreement = tire_agreement(table, tires)
    return min(agreement, key=lambda t: agreement[t])


def markdown(table: pd.DataFrame, measurements: list[Measurement], tires=TIRES) -> str:
    """The generated part of docs/validation.md: the table and each row's source and assumptions."""
    lines = ["| measurement | setup | measured | " + " | ".join(f"model, {t} tire" for t in tires) + " | "
             + " | ".join(f"measured / model, {t}" for t in tires) + " |",
             "|" + "---|" * (3 + 2 * len(tires))]
    for r in table.itertuples(index=False):
        what = f"{'peak' if r.quantity == 'peak_power' else 'pulse mean'}, {'one phase' if r.phases == 1 else 'all phases'}"
        figs = " | ".join(_w(getattr(r, f"model_{t}_w")) for t in tires)
        ratios = " | ".join(_ratio(getattr(r, f"ratio_{t}")) for t in tires)
        speed = f"{r.speed_kmh:g} km/h" if r.speed_kmh > 0 else "lab"
        lines.append(f"| `{r.id}` ({speed}; {what}) | {r.setup} | {_w(r.measured_w)} | {figs} | {ratios} |")
    agreement = tire_agreement(table, tires)
    lines += ["", "RMS of log(measured / model) over the rows' first setups (0: exact; 0.69: a factor of 2): "
              + ", ".join(f"{t} {agreement[t]:.2f}" for t in tires) + f"; supported: **{supported_tire(table, tires)}**.",
              ""]
    for m in measurements:
        lines += [f"### `{m.id}`", "", f"- source: {m.source}", f"- quote: \"{m.quote}\"", f"- device: {m.device}",
                  f"- vehicle: {m.vehicle}"]
        if m.not_modelled:
            lines.append(f"- not modelled: {m.not_modelled}")
        for s in m.setups:
            lines.append(f"- setup \"{s.name}\": design `{s.design}`, axle `{s.axle}` at {s.axle_load_kg:g} kg, "
                         f"{s.drive}, {m.speed_kmh:g} km/h")
        for key, text in m.assumed.items():
            lines.append(f"- not stated, assumed ({key}): {text}")
        lines.append("")
    return "\n".join(lines)


def _w(x: float) -> str:
    if not math.isfinite(x):
        return "-"
    return f"{x:.3g} W" if x < 1 else f"{x:.0f} W"


def _ratio(x: float) -> str:
    return "-" if not math.isfinite(x) else f"{x:.2f}"


__all__ = ["load_measurements", "validation_table", "tire_agreement", "supported_tire", "markdown", "Measurement"]
