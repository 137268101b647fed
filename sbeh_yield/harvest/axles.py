"""API over the kernel: a table of axle arrivals in, one row of harvest results per axle out.

A *harvester unit* is one cover: by default one per (``bump_id``, ``lane_index``) when the
table has a lane column, else one per ``bump_id``. Within a unit the axles are simulated in
arrival order and the cover and generator state carries from one to the next.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.harvest import compiling, layout  # the kernel (numba) is imported where axles are harvested
from sbeh_yield.inputs.design import Design, load_design
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import DEFAULT_STEP_PER_OMEGA, DRIVES, MIN_SPEED_MPS, TIRES  # noqa: F401 (re-exported)
from sbeh_yield.harvest.layout import design_params
from sbeh_yield.harvest.suspension import suspension_at_load
from sbeh_yield.harvest.tire import contact_length_m
from sbeh_yield.inputs.vehicles import load_axle_model

AXLE_PARAM_COLUMNS = ("sprung_mass_kg", "unsprung_mass_kg", "suspension_stiffness_n_per_m",
                      "suspension_damping_ns_per_m", "tire_stiffness_n_per_m")
CONTACT_LENGTH_COLUMN = "contact_length_m"
"""Optional explicit column: the tire's contact length [m]; 0 or absent is the point follower."""


def axle_for_load(name: str, axle_load_kg: float | None, *, field: str = "axle_load_kg",
                  tire: str | None = None) -> dict[str, float]:
    """The axle parameters of axle model ``name`` at the static load [kg] (default: its reference
    load): the sprung mass set by the load, the suspension following it by its spring type, and
    the tire ``tire`` (default: the model's own; ``contact_length_m``, 0 for the point follower).
    ``sbeh-yield crossing``, ``calibrate`` and ``validate`` all take an axle from here."""

    m = load_axle_model(name)
    if axle_load_kg is None:
        axle_load_kg = m.sprung_mass_kg + m.unsprung_mass_kg
    elif not (isinstance(axle_load_kg, (int, float)) and math.isfinite(axle_load_kg)) \
            or axle_load_kg <= m.unsprung_mass_kg:
        raise InputError(f"must exceed the unsprung mass {m.unsprung_mass_kg:g} kg of {name}, got {axle_load_kg!r}",
                         field=field)
    if tire is not None and tire not in TIRES:
        raise InputError(f"unknown tire {tire!r} (known: {', '.join(TIRES)})", field="tire")
    row = model_params(m, [float(axle_load_kg)], tire, source=field)[0]
    axle = {c: float(row[j]) for j, c in enumerate(AXLE_PARAM_COLUMNS)}
    axle[CONTACT_LENGTH_COLUMN] = float(row[layout.A_PATCH])
    return axle


def model_params(model, load_kg, tire: str | None = None, source: str = "axles") -> np.ndarray:
    """Kernel axle parameters (float64[n, N_AXLE]) of an axle model at static loads ``load_kg`` [kg].

    The sprung mass is the load less the unsprung mass; the suspension follows the load by the
    model's spring type (:mod:`sbeh_yield.harvest.suspension`); the tire is the model's own
    (``tire=None``) or the one named, the enveloping tire's contact length from
    :func:`sbeh_yield.harvest.tire.contact_length_m` at the load.
    """

    load = np.atleast_1d(np.asarray(load_kg, dtype=float))
    params = np.zeros((len(load), layout.N_AXLE))
    params[:, layout.A_MS] = load - model.unsprung_mass_kg
    params[:, layout.A_MU] = model.unsprung_mass_kg
    ms = np.maximum(params[:, layout.A_MS], 1e-9)
    ks, cs = suspension_at_load(model.suspension, ms, model.sprung_mass_kg, model.suspension_stiffness_n_per_m,
                                model.suspension_damping_ns_per_m)
    params[:, layout.A_KS] = ks
    params[:, layout.A_CS] = cs
    params[:, layout.A_KU] = model.tire_stiffness_n_per_m
    if (tire or model.tire) == "enveloping":
        params[:, layout.A_PATCH] = contact_length_m(load, model.tire_stiffness_n_per_m, model.tire_unloaded_radius_m,
                                                     source=source)
    return params


def _axle_params(axles: pd.DataFrame, source: str, tire: str | None = None) -> np.ndarray:
    """Kernel axle parameters per row, from explicit columns or from axle_model + axle_load_kg."""
    if all(c in axles.columns for c in AXLE_PARAM_COLUMNS):
        params = np.zeros((len(axles), layout.N_AXLE))
        params[:, :len(AXLE_PARAM_COLUMNS)] = axles[list(AXLE_PARAM_COLUMNS)].to_numpy(dtype=float)
        if CONTACT_LENGTH_COLUMN in axles.columns:
            patch = _finite_column(axles, CONTACT_LENGTH_COLUMN, source)
            b = bounds.BOUNDS["axle.contact_length_m"]
            bad = (patch < b.low) | (patch > b.high)
            if bad.any():
                row = int(np.argmax(bad))
                raise InputError(f"contact length {patch[row]:g} m in row {row} is outside {b.describe()} ({b.source})",
                                 file=source, field=CONTACT_LENGTH_COLUMN)
            params[:, layout.A_PATCH] = patch
    else:
        for col in ("axle_model", "axle_load_kg"):
            if col not in axles.columns:
                raise InputError(f"missing column (need axle_model and axle_load_kg, or {', '.join(AXLE_PARAM_COLUMNS)})",
                                 file=source, field=col)

        load = _finite_column(axles, "axle_load_kg", source, positive=True)
        codes, names = pd.factorize(axles["axle_model"])
        models = [load_axle_model(str(name)) for name in names]
        unsprung = np.array([m.unsprung_mass_kg for m in models])[codes]
        bad = load <= unsprung
        if bad.any():
            row = int(np.argmax(bad))
            raise InputError(f"axle load {load[row]:g} kg is not above the unsprung mass {unsprung[row]:g} kg "
                             f"of axle model {names[codes[row]]!r}", file=source, field="axle_load_kg")
        params = np.zeros((len(axles), layout.N_AXLE))
        for k, model in enumerate(models):
            rows = codes == k
            params[rows] = model_params(model, load[rows], tire, source)
        return params
    if tire == "enveloping" and CONTACT_LENGTH_COLUMN not in axles.columns:
        raise InputError("the enveloping tire needs a contact length with explicit axle parameters",
                         file=source, field=CONTACT_LENGTH_COLUMN)
    if tire == "point":
        params[:, layout.A_PATCH] = 0.0
    for j, col in enumerate(AXLE_PARAM_COLUMNS):
        _check_values(params[:, j], col, source, positive=True)
    return params


def _check_axle_rates(params: np.ndarray, source: str) -> None:
    """Refuse axles whose stiffest mode or damping rate would make the kernel's step absurdly
    small (the bound ``axle.fastest_rate_per_s`` of :mod:`sbeh_yield.bounds`)."""
    ms, mu = params[:, layout.A_MS], params[:, layout.A_MU]
    ks, cs, ku = params[:, layout.A_KS], params[:, layout.A_CS], params[:, layout.A_KU]
    rate = np.maximum(np.sqrt((ks + ku) / mu + ks / ms), cs * (1.0 / mu + 1.0 / ms))
    b = bounds.BOUNDS["axle.fastest_rate_per_s"]
    bad = ~(rate <= b.high)
    if bad.any():
        row = int(np.argmax(bad))
        raise InputError(f"row {row}: the axle's fastest rate {rate[row]:.3g} 1/s is outside {b.describe()} "
                         f"(sprung {ms[row]:g} kg, unsprung {mu[row]:g} kg; {b.source})", file=source,
                         field="axle parameters")


def _check_values(values: np.ndarray, column: str, source: str, positive: bool) -> None:
    bad = ~np.isfinite(values)
    if bad.any():
        raise InputError(f"not a finite number in row {int(np.argmax(bad))}", file=source, field=column)
    if positive and np.any(values <= 0):
        row = int(np.argmax(values <= 0))
        raise InputError(f"must be > 0, got {values[row]:g} in row {row}", file=source, field=column)


def _finite_column(df: pd.DataFrame, column: str, source: str, positive: bool = False) -> np.ndarray:
    if column not in df.columns:
        raise InputError("missing column", file=source, field=column)
    values = pd.to_numeric(df[column], errors="coerce").to_numpy(dtype=float)
    _check_values(values, column, source, positive)
    return values


def _unit_keys(axles: pd.DataFrame, unit_columns: tuple[str, ...] | None) -> list[str]:
    if unit_columns is None:
        unit_columns = tuple(c for c in ("bump_id", "lane_index") if c in axles.columns)
    if not unit_columns:
        raise InputError("missing column (need bump_id to group axles into harvester units)", field="bump_id")
    for c in unit_columns:
        if c not in axles.columns:
            raise InputError("missing column", field=c)
    return list(unit_columns)


def _unit_ids(axles: pd.DataFrame, keys: list[str]) -> tuple[np.ndarray, int]:
    """Dense harvester-unit number per row (mixed radix over each key column's codes)."""
    combined = np.zeros(len(axles), dtype=np.int64)
    for key in keys:
        codes, uniques = pd.factorize(axles[key], sort=False)
        combined = combined * (len(uniques) + 1) + codes
    uniques, unit_id = np.unique(combined, return_inverse=True)
    return unit_id.astype(np.int64), len(uniques)


def _design_rows(designs, units: pd.DataFrame, design_column: str) -> tuple[np.ndarray, list[Design]]:
    """Each unit's design: one Design for all, or a mapping name -> Design used with a design column."""
    if isinstance(designs, Design):
        return np.zeros(len(units), dtype=np.int64), [designs]
    if design_column not in units.columns:
        raise InputError("missing column (designs were given by name)", field=design_column)
    names = list(dict.fromkeys(units[design_column]))
    resolved = []
    for name in names:
        if designs is not None and name in designs:
            resolved.append(designs[name])
        else:
            resolved.append(load_design(name))
    index = {n: i for i, n in enumerate(names)}
    return units[design_column].map(index).to_numpy(dtype=np.int64), resolved


def harvest(axles: pd.DataFrame, designs: Design | Mapping[str, Design] | None = None, drive: str = "mmr", *,
            unit_columns: tuple[str, ...] | None = None, design_column: str = "design",
            step_per_omega: float = DEFAULT_STEP_PER_OMEGA, source: str = "axles",
            tire: str | None = None) -> pd.DataFrame:
    """Simulate every axle crossing and return the input rows with the harvest results appended.

    Parameters
    ----------
    axles : DataFrame
        One row per axle arrival: unit keys (``bump_id`` [, ``lane_index``]), ``time_s`` (tire
        reaches the cover's leading edge [s]), ``speed_mps`` [m/s], and either ``axle_model`` +
        ``axle_load_kg`` [kg] or the five explicit columns of :data:`AXLE_PARAM_COLUMNS`.
    designs : Design or mapping of name -> Design, optional
        One design for every unit, or designs by the name in ``design_column`` (names not in
        the mapping are loaded from ``data/designs``). Default: the paper's prototype.
    drive : {"mmr", "rigid"}
        Mechanical motion rectifier or rigid rack-pinion drive.
    tire : {None, "point", "enveloping"}
        Tire contact model: None takes each axle model's own (``tire`` in its file; with
        explicit columns, the enveloping tire where ``contact_length_m`` > 0), else the one named.

    Returns
    -------
    DataFrame
        ``axles`` (same index and order) plus ``energy_j`` (electrical, at the generator),
        ``bus_energy_j`` (into the DC bus), ``energy_load_j`` (taken by the converter),
        ``chopper_energy_j`` (burnt in the brake chopper), ``clipped_energy_j`` (what the rated
        chain's limits cost, the sum of ``clipped_speed_j`` and ``clipped_voltage_j``, the extra
        winding loss while the brake chopper holds the bus at the limit that sets it, and
        ``clipped_cutin_j``, ``clipped_current_j`` and ``clipped_power_j``, the chopper's energy
        below the converter's start-up voltage and at its ratings), ``over_rating``
        (bool: the generator passed its speed or current rating despite the brake),
        ``peak_power_w``, ``peak_generator_speed_mps``, ``tire_work_j``, ``mechanical_loss_j``,
        ``impact_loss_j``, ``stored_start_j``, ``stored_end_j``, ``bottomed_out`` (bool),
        ``body_peak_accel_mps2``, ``active_time_s``, ``end_generator_speed_mps``
        (docs/physics.md, Rated chain).

    Raises
    ------
    sbeh_yield.bounds.ResultDefect
        If the results break physics (:func:`sbeh_yield.bounds.check_axle_results`).
    """
    if drive not in DRIVES:
        raise InputError(f"unknown drive {drive!r} (known: {', '.join(DRIVES)})", field="drive")
    if tire is not None and tire not in TIRES:
        raise InputError(f"unknown tire {tire!r} (known: {', '.join(TIRES)})", field="tire")
    if designs is None and design_column not in axles.columns:
        designs = load_design("paper-prototype")
    keys = _unit_keys(axles, unit_columns)
    if len(axles) == 0:
        return _with_results(axles, np.zeros((layout.N_OUT, 0)), [], np.zeros(0, dtype=np.int64))
    time_s = _finite_column(axles, "time_s", source)
    speed = _finite_column(axles, "speed_mps", source)
    if np.any(speed < 0):
        raise InputError(f"negative speed in row {int(np.argmax(speed < 0))}", file=source, field="speed_mps")
    speed = np.maximum(speed, MIN_SPEED_MPS)
    params = _axle_params(axles, source, tire)
    _check_axle_rates(params, source)

    unit_id, n_units = _unit_ids(axles, keys)
    order = np.lexsort((time_s, unit_id))
    counts = np.bincount(unit_id, minlength=n_units)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    first_rows = axles.iloc[order[offsets[:-1]]]
    design_idx, design_list = _design_rows(designs, first_rows, design_column)
    table = np.stack([design_params(d) for d in design_list])
    from sbeh_yield.harvest import kernel

    tire_model = "enveloping tire" if np.any(params[:, layout.A_PATCH] > 0.0) else "point tire"
    with compiling.notice(tire_model):
        out_sorted = kernel.simulate_streams(offsets, np.ascontiguousarray(table[design_idx]),
                                             np.full(len(counts), drive == "mmr"), np.ascontiguousarray(time_s[order]),
                                             np.ascontiguousarray(speed[order]), np.ascontiguousarray(params[order]),
                                             float(step_per_omega))
        columns = kernel.unsort_columns(out_sorted, order)
    result = _with_results(axles, columns, design_list, design_idx[unit_id])
    # the model chain's output check (sbeh_yield.bounds.check_axle_results): a defect raises
    return bounds.check_axle_results(result, stroke_m=table[design_idx, layout.D_X][unit_id])


#: Per-axle columns of the rated chain's limits (docs/physics.md, Rated chain), in waterfall order.
CLIPPED_COLUMNS = ("clipped_speed_j", "clipped_voltage_j", "clipped_cutin_j", "clipped_current_j", "clipped_power_j")


def _with_results(axles: pd.DataFrame, columns: np.ndarray, designs: list[Design], design_of_row: np.ndarray
                  ) -> pd.DataFrame:
    """``axles`` plus the result columns (``columns`` is float64[N_OUT, n_axles]; ``designs[design_of_row]``
    each row's design), with the rated chain's energies split by limit and the rating flag."""
    # pandas keeps a float block as (columns, rows): the transposed view is taken without a copy
    res = pd.DataFrame(columns.T, columns=list(layout.OUTPUT_NAMES), index=axles.index, copy=False)
    res["bottomed_out"] = res["bottomed_out"] > 0.5
    limits = rated_chain_columns(res["energy_j"].to_numpy(), res["bus_energy_j"].to_numpy(),
                                 res["chopper_energy_j"].to_numpy(), res["clipped_power_j"].to_numpy(),
                                 res["clipped_cutin_j"].to_numpy(), res["peak_generator_speed_mps"].to_numpy(),
                                 designs, design_of_row)
    for name, values in limits.items():
        res[name] = values
    return pd.concat([axles, res], axis=1)


def _without_roundoff(part, whole):
    """``part`` (a difference of sums), 0 where it is negative or a round-off of ``whole`` (1e-9)."""
    return np.where(part > 1e-9 * np.abs(whole), part, 0.0)


def rated_chain_columns(energy_j, bus_j, chopper_j, chopper_power_j, chopper_cutin_j, peak_speed_mps,
                        designs: list[Design], design_of_row) -> dict[str, np.ndarray]:
    """The kernel's rated-chain energies as the per-limit columns (:data:`CLIPPED_COLUMNS`, their
    sum ``clipped_energy_j``) and the flag ``over_rating``, each row with its design.

    The clamp's cost is the winding loss above the load line, ``E - bus / s`` (``s`` the load's
    share): booked to the limit that sets the clamp (:attr:`Design.brake_limit`); the chopper's
    energy (``chopper_j``) is booked to the converter's start-up voltage (``clipped_cutin_j``) and
    its current and power ratings."""
    n = len(energy_j)
    share = np.array([d.load_share for d in designs] or [1.0])[design_of_row]
    limit = np.array([d.brake_limit or "" for d in designs] or [""])[design_of_row]
    clamp_loss = np.where(limit != "", np.maximum(energy_j - bus_j / share, 0.0), 0.0) if n else np.zeros(0)
    power = np.minimum(chopper_power_j, chopper_j)
    cutin = np.minimum(chopper_cutin_j, chopper_j - power)
    out = {"clipped_speed_j": np.where(limit == "speed", clamp_loss, 0.0),
           "clipped_voltage_j": np.where(limit == "voltage", clamp_loss, 0.0),
           "clipped_cutin_j": cutin,
           "clipped_current_j": _without_roundoff(chopper_j - power - cutin, chopper_j),
           "clipped_power_j": power}
    out["clipped_energy_j"] = sum(out[c] for c in CLIPPED_COLUMNS)
    over = np.zeros(n, dtype=bool)
    for k, d in enumerate(designs):
        rows = design_of_row == k
        if rows.any():
            g = peak_speed_mps[rows]
            over[rows] = (g > d.rated_speed_mps) | (d.generator_current_a(g) > d.generator_max_current_a)
    out["over_rating"] = over
    return out


def crossing_trace(design: Design, axle: Mapping[str, float], speed_mps: float, drive: str = "mmr", *,
                   step_per_omega: float = DEFAULT_STEP_PER_OMEGA, tail_s: float = 1.5) -> tuple[dict, pd.DataFrame]:
    """One axle crossing a bump at rest: its results and the time trace of every step.

    ``axle`` holds the five :data:`AXLE_PARAM_COLUMNS` values and optionally
    ``contact_length_m`` (the enveloping tire; 0 or absent: point follower). Returns ``(results, trace)``
    where ``trace`` has the columns of ``kernel.TRACE_NAMES`` (SI units): the kernel's steps
    while the tire is on the cover or the cover moves, then ``tail_s`` seconds of closed-form
    coasting generator and ringing axle.
    """
    if drive not in DRIVES:
        raise InputError(f"unknown drive {drive!r} (known: {', '.join(DRIVES)})", field="drive")
    if not np.isfinite(speed_mps) or speed_mps <= 0:
        raise InputError(f"speed must be > 0, got {speed_mps:g} m/s", field="speed")
    from sbeh_yield.harvest import kernel

    params = np.array([[float(axle[c]) for c in AXLE_PARAM_COLUMNS] + [float(axle.get(CONTACT_LENGTH_COLUMN, 0.0))]])
    with compiling.notice("enveloping tire" if params[0, layout.A_PATCH] > 0.0 else "point tire"):
        out, trace = kernel.trace_stream(design_params(design), drive == "mmr", np.zeros(1), np.array([speed_mps]),
                                         params, float(step_per_omega), 200_000)
    results = dict(zip(layout.OUTPUT_NAMES, (float(x) for x in out[0])))
    results["bottomed_out"] = bool(out[0, layout.O_BOTTOMED] > 0.5)
    limits = rated_chain_columns(out[:, layout.O_ENERGY], out[:, layout.O_BUS_ENERGY], out[:, layout.O_CLIPPED],
                                 out[:, layout.O_CLIPPED_POWER], out[:, layout.O_CLIPPED_CUTIN],
                                 out[:, layout.O_PEAK_GEN_SPEED], [design], np.zeros(1, dtype=np.int64))
    results.update({k: (bool(v[0]) if v.dtype == bool else float(v[0])) for k, v in limits.items()})
    results["ledger_residual_j"] = ledger_residual(results)
    frame = pd.DataFrame(trace, columns=list(kernel.TRACE_NAMES))
    return results, pd.concat([frame, _after_crossing(frame, design, params[0], drive, tail_s)], ignore_index=True)


def _after_crossing(trace: pd.DataFrame, design: Design, axle: np.ndarray, drive: str, tail_s: float) -> pd.DataFrame:
    """The trace after the kernel's active phase, in closed form: the generator coasts
    (paper eq. 10) and the axle rings out on the flat road (linear two-mass model)."""
    from sbeh_yield.harvest import kernel

    last = trace.iloc[-1]
    t = np.arange(1, int(tail_s / 0.002) + 1) * 0.002
    me, cb = design.equivalent_mass_kg, design.electrical_damping_ns_per_m + design.mechanical_damping_ns_per_m
    w = last["generator_speed_mps"] * np.exp(-cb * t / me) if drive == "mmr" else np.zeros_like(t)
    ms, mu, ks, cs, ku = axle[:5]
    a = np.array([[0, 1, 0, 0], [-ks / ms, -cs / ms, ks / ms, cs / ms], [0, 0, 0, 1],
                  [ks / mu, cs / mu, -(ks + ku) / mu, -cs / mu]])
    # velocities of the vehicle at the end of the active phase, from the last two trace rows
    dt = max(float(trace["time_s"].iloc[-1] - trace["time_s"].iloc[-2]), 1e-9) if len(trace) > 1 else 1.0
    prev = trace.iloc[-2] if len(trace) > 1 else last
    x0 = np.array([last["body_disp_m"], (last["body_disp_m"] - prev["body_disp_m"]) / dt,
                   last["wheel_disp_m"], (last["wheel_disp_m"] - prev["wheel_disp_m"]) / dt])
    lam, vec = np.linalg.eig(a)
    coef = np.linalg.solve(vec, x0.astype(complex))
    states = np.real((vec[None, :, :] * (coef[None, :] * np.exp(np.outer(t, lam)))[:, None, :]).sum(axis=2))
    tail = pd.DataFrame({name: np.full(len(t), 0.0) for name in kernel.TRACE_NAMES})
    tail["time_s"] = last["time_s"] + t
    tail["generator_speed_mps"] = w
    tail["power_w"] = design.electrical_damping_ns_per_m * w ** 2
    tail["body_disp_m"] = states[:, 0]
    tail["wheel_disp_m"] = states[:, 2]
    tail["contact"] = kernel.ROAD
    tail["cover_mode"] = kernel.HELD_TOP
    tail["clutch_engaged"] = 0.0
    return tail


def ledger_residual(r: Mapping[str, float]) -> float:
    """Tire work + stored energy at the start - (electrical + mechanical + impact + stored at the end) [J].

    The clipped energy is part of the electrical energy (what the rated chain's limits cost).
    """
    return (r["tire_work_j"] + r["stored_start_j"] - r["energy_j"] - r["mechanical_loss_j"]
            - r["impact_loss_j"] - r["stored_end_j"])


def bus_power_w(design: Design, speed_mps) -> np.ndarray:
    """Power into the bus [W] at generator speeds ``speed_mps`` referred to the cover [m/s]: the
    load's share ``R_e I^2`` on the load line, the held voltage times the current above the clamp
    (docs/physics.md, Rated chain); the load resistor's power without a rated chain."""
    g = np.abs(np.asarray(speed_mps, dtype=float))
    line = design.load_share * design.electrical_damping_ns_per_m * g * g
    wb = design.brake_speed_mps
    if not np.isfinite(wb):
        return line
    s = design.load_share
    held = s * design.clamp_damping_ns_per_m * wb * (g - s * wb)
    return np.where(g > wb, held, line)
