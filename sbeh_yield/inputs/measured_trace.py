"""Measured traces of one axle crossing one bump: the signals, the formats and their validation.

A trace is ``time_s`` [s] (strictly increasing, any origin) and one or more of the signals of
:data:`SIGNAL_UNITS`. The signals mean the same thing wherever they appear: in a measured CSV,
in the Parquet trace that ``sbeh-yield crossing --trace`` writes (which :func:`read_trace`
reads as it is) and in the calibration's model (:func:`model_signals` computes them for both):

``cover_disp_m``
    cover displacement [m], positive **down**, 0 at rest against the upper stop
    (``cover_displacement_m`` is read as the same signal).
``power_w``
    electrical power at the generator [W], ``P_e = C_e w^2`` (paper eq. 30; ``w`` the generator
    speed referred to the cover): what the kernel's ``peak_power_w`` and the crossing trace's
    ``power_w`` are. It includes the generator's own copper loss ``I^2 R_i``.
``load_power_w``
    electrical power into the external load ``R_e`` [W], ``U I`` (``P_e R_e / (R_i + R_e)`` with
    ``K_t = K_g``): what a wattmeter across the load reads.
``current_a``
    generator current [A], ``I = K_g (n / r) w / (R_i + R_e)`` (paper eqs. 27-30).
``voltage_v``
    voltage across the external load [V], ``U = I R_e``.

With a rated chain (``[ratings]``, docs/physics.md) the load is the DC bus: above the speed at
which the brake chopper holds it, ``U`` stays at the held voltage and ``I = (E - U) / R_i``
(:meth:`~sbeh_yield.inputs.design.Design.generator_current_a`).

With the rigid drive the generator reverses with the cover: current and voltage are signed,
positive while the cover moves down. With the MMR they are never negative.

A CSV trace (UTF-8; blank lines and lines starting with ``#`` skipped) has a header and one row
per sample, every cell a finite number. A Parquet trace may also carry the kernel's other
trace columns (:data:`KERNEL_COLUMNS`), which are ignored; its ``unit`` metadata must be the
signals' units. :func:`validate_trace` refuses what cannot be a crossing: a sampling step
outside :data:`STEP_RANGE_S` (milliseconds given as seconds), a signal without variance, one
whose range does not rise above its noise, a cover that rises above its upper stop. Any problem
is an :class:`InputError` naming the file, the column and where possible the line.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Sequence

import numpy as np
import pandas as pd

from sbeh_yield import columns
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.csvtable import read_text

#: Measured signals a trace may carry, with their units (from the column registry).
SIGNAL_UNITS = {name: columns.VARIABLES[name].unit
                for name in ("cover_disp_m", "power_w", "load_power_w", "current_a", "voltage_v")}
#: Other names read as a signal (the displacement's name before it took the crossing trace's).
ALIASES = {"cover_displacement_m": "cover_disp_m"}
TIME_COLUMN = "time_s"
#: Kernel trace columns of ``sbeh-yield crossing --trace`` that are not signals: ignored in a
#: Parquet trace (the calibration does not fit them).
KERNEL_COLUMNS = ("cover_vel_mps", "generator_speed_mps", "body_disp_m", "wheel_disp_m", "surface_height_m",
                  "cover_force_n", "contact", "cover_mode", "clutch_engaged")
#: Fewest samples a trace may have.
MIN_SAMPLES = 10
#: The sampling step (the median time step) a trace may have [s]: 10 us (a 100 kHz logger) to
#: 0.1 s (a crossing at 5 km/h lasts about 0.3 s: fewer than three samples in it say nothing).
STEP_RANGE_S = (1e-5, 0.1)


def model_signals(trace: pd.DataFrame, design, drive: str) -> dict[str, np.ndarray]:
    """The measured signals of a kernel trace (:func:`sbeh_yield.harvest.axles.crossing_trace`).

    ``trace`` needs ``cover_disp_m``, ``cover_vel_mps``, ``generator_speed_mps`` (cover-referred,
    >= 0) and ``power_w`` (``C_e w^2``, the kernel's); ``design`` is the
    :class:`~sbeh_yield.inputs.design.Design` it ran with. Returns one array per
    :data:`SIGNAL_UNITS` key (definitions in the module docstring).
    """
    g = np.abs(trace["generator_speed_mps"].to_numpy(dtype=float))
    sign = np.sign(trace["cover_vel_mps"].to_numpy(dtype=float)) if drive == "rigid" else np.ones_like(g)
    # on the load line I = K_g (n / r) w / (R_i + R_e) and U = I R_e; above a rated chain's clamp the
    # bus (the load's voltage) is held and the rest of the EMF drives the current through R_i
    current = np.asarray(design.generator_current_a(g), dtype=float) * sign
    clamp = design.brake_speed_mps
    voltage = design.load_resistance_ohm * design.current_per_speed_a_s_per_m * np.minimum(g, clamp) * sign
    return {"cover_disp_m": trace["cover_disp_m"].to_numpy(dtype=float),
            "power_w": trace["power_w"].to_numpy(dtype=float), "load_power_w": voltage * current,
            "current_a": current, "voltage_v": voltage}


def read_trace(path: str | Path, signals: Sequence[str] | None = None, *, signals_field: str = "signals"
               ) -> pd.DataFrame:
    """Read and validate a measured trace: CSV, or Parquet (``.parquet``, e.g. ``crossing --trace``).

    ``signals``: keep and check only these (names of :data:`SIGNAL_UNITS`; default all). Any
    problem is an :class:`InputError` naming the file and the line or the column.
    """
    path = Path(path)
    if path.suffix.lower() in (".parquet", ".pq"):
        return _read_parquet(path, signals, signals_field)

    text = read_text(path)
    numbered = [(i + 1, line) for i, line in enumerate(text.splitlines())
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        raise InputError("empty file (need a header line with time_s and a signal column)", file=path)
    rows = list(csv.reader(io.StringIO("\n".join(line for _, line in numbered))))
    header = [h.strip() for h in rows[0]]
    columns = _check_header(header, path, numbered[0][0])
    values = np.empty((len(rows) - 1, len(header)))
    for r, (row, (line_no, _)) in enumerate(zip(rows[1:], numbered[1:])):
        if len(row) != len(header):
            raise InputError(f"line {line_no}: {len(row)} fields, the header has {len(header)}", file=path)
        for c, cell in enumerate(row):
            values[r, c] = _cell(cell, path, header[c], line_no)
    frame = pd.DataFrame(values, columns=header)[columns]
    return validate_trace(frame, source=str(path), lines=[n for n, _ in numbered[1:]], signals=signals,
                          signals_field=signals_field)


def _read_parquet(path: Path, signals: Sequence[str] | None = None, signals_field: str = "signals") -> pd.DataFrame:
    """A Parquet trace: ``time_s``, signals (their ``unit`` metadata checked), kernel columns ignored."""
    import pyarrow.parquet as pq

    try:
        schema = pq.read_schema(path)
        frame = pq.read_table(path).to_pandas()
    except FileNotFoundError:
        raise InputError("file not found", file=path) from None
    except Exception as err:  # pyarrow raises several types for a damaged or foreign file
        raise InputError(f"cannot read as Parquet ({' '.join(str(err).split())[:200]})", file=path) from None
    units = {}
    try:
        units = json.loads((schema.metadata or {}).get(b"units", b"{}"))
    except ValueError:
        pass
    for f in schema:
        if f.metadata and b"unit" in f.metadata:
            units[f.name] = f.metadata[b"unit"].decode()
    known = {TIME_COLUMN: "s", **SIGNAL_UNITS, **{a: SIGNAL_UNITS[c] for a, c in ALIASES.items()}}
    keep = []
    for name in map(str, frame.columns):
        if name in KERNEL_COLUMNS:
            continue
        if name not in known:
            raise InputError(f"unknown column (known: {', '.join([TIME_COLUMN, *SIGNAL_UNITS])})", file=path,
                             field=name)
        if name in units and units[name] != known[name]:
            raise InputError(f"unit {units[name]!r}, the signal is in {known[name]!r} (convert it)", file=path,
                             field=name)
        keep.append(name)
    return validate_trace(frame[keep], source=str(path), signals=signals, signals_field=signals_field)


def _check_header(header: list[str], path, line_no: int) -> list[str]:
    known = [TIME_COLUMN, *SIGNAL_UNITS, *ALIASES]
    for name in header:
        if name not in known:
            raise InputError(f"line {line_no}: unknown column (known: {', '.join(known[:-len(ALIASES)])})",
                             file=path, field=name or "(empty header)")
        if header.count(name) > 1:
            raise InputError(f"line {line_no}: column given twice", file=path, field=name)
    return header


def _cell(cell: str, path, column: str, line_no: int) -> float:
    try:
        value = float(cell)
    except ValueError:
        raise InputError(f"line {line_no}: not a number: {cell.strip()!r}", file=path, field=column) from None
    if not math.isfinite(value):
        raise InputError(f"line {line_no}: not a finite number: {cell.strip()!r}", file=path, field=column)
    return value


def noise_sigma(values: np.ndarray) -> float:
    """Robust white-noise level of a sampled signal [its unit], from its second differences
    (``6 sigma^2`` for white noise): their lower quartile in absolute value over ``0.3186
    sqrt(6)`` (the normal quartile), so that a signal's curvature over up to three quarters of
    its samples (a coarse or busy trace) does not count as noise."""
    d2 = np.diff(np.asarray(values, dtype=float), 2)
    return float(np.percentile(np.abs(d2), 25) / (0.31864 * math.sqrt(6.0))) if len(d2) else 0.0


def noise_allowance(values: np.ndarray) -> float:
    """How far pure white noise of :func:`noise_sigma` would reach from its mean over these
    samples: ``sigma (sqrt(2 ln N) + 3)`` (the expected largest of N normal draws, plus 3 sigma)."""
    n = max(len(values), 2)
    return noise_sigma(values) * (math.sqrt(2.0 * math.log(n)) + 3.0)


def validate_trace(trace: pd.DataFrame, *, source: str = "trace", lines: Sequence[int] | None = None,
                   signals: Sequence[str] | None = None, signals_field: str = "signals") -> pd.DataFrame:
    """Check a trace table and return it with canonical signal names (:data:`ALIASES` renamed).

    ``time_s`` strictly increasing with a sampling step inside :data:`STEP_RANGE_S`, known
    signal columns of finite numbers, each with a range above its noise
    (:func:`noise_allowance`), a displacement that never rises above the upper stop. ``lines``
    are the file line numbers of the rows (for messages); by default rows are named by position
    (``row 0`` is the first). ``signals``: only these are kept and checked (the others
    dropped); an unknown name or one the trace lacks is an error naming ``signals_field``.
    """
    if not isinstance(trace, pd.DataFrame):
        raise InputError(f"expected a DataFrame or a CSV path, got {type(trace).__name__}", file=source)
    where = (lambda i: f"line {lines[i]}") if lines is not None else (lambda i: f"row {i}")
    if TIME_COLUMN not in trace.columns:
        raise InputError("missing column", file=source, field=TIME_COLUMN)
    unknown = [str(c) for c in trace.columns if c != TIME_COLUMN and c not in SIGNAL_UNITS and c not in ALIASES]
    if unknown:
        raise InputError(f"unknown column (known: {', '.join([TIME_COLUMN, *SIGNAL_UNITS])})", file=source,
                         field=unknown[0])
    for alias, name in ALIASES.items():
        if alias in trace.columns and name in trace.columns:
            raise InputError(f"the same signal as {name}: give one of them", file=source, field=alias)
    trace = trace.rename(columns=ALIASES)
    present = [c for c in trace.columns if c in SIGNAL_UNITS]
    for name in [] if signals is None else [ALIASES.get(n, n) for n in signals]:
        if name not in SIGNAL_UNITS:
            raise InputError(f"unknown signal {name!r} (known: {', '.join(SIGNAL_UNITS)})", field=signals_field)
        if name not in present:
            raise InputError(f"the trace has no {name} (it has {', '.join(present) or 'no signal'})", file=source,
                             field=signals_field)
    chosen = None if signals is None else {ALIASES.get(n, n) for n in signals}
    signals = [c for c in present if chosen is None or c in chosen]
    if not signals:
        raise InputError(f"missing column: need at least one of {', '.join(SIGNAL_UNITS)}", file=source,
                         field="signal")
    out = pd.DataFrame(index=range(len(trace)))
    for col in [TIME_COLUMN, *signals]:
        values = pd.to_numeric(trace[col], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(values)
        if bad.any():
            raise InputError(f"{where(int(np.argmax(bad)))}: not a finite number", file=source, field=col)
        out[col] = values
    t = out[TIME_COLUMN].to_numpy()
    back = np.diff(t) <= 0
    if back.any():
        i = int(np.argmax(back)) + 1
        raise InputError(f"{where(i)}: time {t[i]:g} s does not increase (previous {t[i - 1]:g} s)",
                         file=source, field=TIME_COLUMN)
    if len(out) < MIN_SAMPLES:
        raise InputError(f"only {len(out)} samples, need at least {MIN_SAMPLES}", file=source, field=TIME_COLUMN)
    step = float(np.median(np.diff(t)))
    lo, hi = STEP_RANGE_S
    if not lo <= step <= hi:
        hint = " (milliseconds given as seconds?)" if step > hi else " (microseconds or a wrong clock?)"
        raise InputError(f"sampling step {step:.3g} s is outside {lo:g} to {hi:g} s{hint}", file=source,
                         field=TIME_COLUMN)
    for col in signals:
        _check_signal(out[col].to_numpy(), col, source)
    return out


def _check_signal(y: np.ndarray, column: str, source: str) -> None:
    """A signal must vary above its noise; a displacement must stay at or below the upper stop."""
    span = float(np.ptp(y))
    if span == 0:
        raise InputError(f"no signal: every sample is {y[0]:g} {SIGNAL_UNITS[column]}", file=source, field=column)
    reach = noise_allowance(y)
    if span <= 2 * reach:
        raise InputError(f"no crossing in it: its range {span:.3g} {SIGNAL_UNITS[column]} does not rise above the "
                         f"noise (sigma {noise_sigma(y):.3g}, pure noise reaches {2 * reach:.3g})",
                         file=source, field=column)
    if column == "cover_disp_m" and float(np.min(y)) < -max(reach, 0.1 * span):
        raise InputError(f"goes to {float(np.min(y)):.4g} m, above the upper stop: the displacement is positive "
                         "down from the cover's rest (sign flipped?)", file=source, field=column)
