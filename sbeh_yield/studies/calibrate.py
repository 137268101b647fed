"""Calibration of a harvester design to a measured trace of one axle crossing one bump, or to
summary observations (peak or RMS power per crossing).

The model is :func:`sbeh_yield.harvest.axles.crossing_trace` (one axle over a cover at rest).
Chosen design parameters and the trace's unknown time origin are fitted by weighted nonlinear
least squares (:func:`scipy.optimize.least_squares`, trust-region reflective, inside the
parameters' physical bounds) to any of the signals of
:data:`sbeh_yield.inputs.measured_trace.SIGNAL_UNITS` (``cover_disp_m``, ``power_w`` at the
generator, ``load_power_w`` into the load, ``current_a``, ``voltage_v``), defined once in
:func:`sbeh_yield.inputs.measured_trace.model_signals` for this model and for the trace that
``sbeh-yield crossing --trace`` writes.

Time origin: the fitted ``arrival_time_s`` is the time, on the trace's clock, at which the tire
reaches the cover's leading edge (the model's time 0). Its starting value is the best shift of
the model at the initial design over the whole trace (the highest cosine similarity of model and
data, so a wrong amplitude does not matter; a coarse scan, then a fine one at one sample step);
it is then fitted with the design parameters.

Starts: the fit is local, so it runs from the base design and from ``starts - 1`` Halton points
spread over a factor of 4 around it (at the harvest's integrator step, each sample compared with
the model's mean over its sample step), and the best end is polished at the finer
:data:`STEP_PER_OMEGA` through shrinking windows (:data:`POLISH_WINDOWS`) to point samples, so
that a jump (the rigid drive's generator halted at a stop) does not stall the fit; starts that
end in a worse minimum are reported.

Weights: each signal's residuals are divided by that signal's noise level, estimated as the
RMS residual of a first fit weighted by the signal's standard deviation (iteratively
reweighted, two passes). Confidence intervals come from the Jacobian at the solution,
``cov = s^2 (J^T J)^+`` in the fitted coordinates (the logarithm for scale parameters), times
``(1 + rho) / (1 - rho)`` when the residuals have a positive lag-one autocorrelation ``rho``
(an AR(1) correction; model error and slow noise make residuals correlated and the plain
intervals too narrow). They are Student-t 95 % intervals, widened by the model's numerical
resolution (:data:`NUMERICAL_STEP_RATIO`), mapped back to physical units (asymmetric for
log-scaled parameters) and clipped to the bounds. Optionally (``bootstrap``) the fit is repeated
on the fitted model plus block-resampled residuals, for percentile intervals.

Refused (:class:`~sbeh_yield.errors.InputError`): traces without a signal or in the wrong units
(:func:`~sbeh_yield.inputs.measured_trace.validate_trace`, :func:`signal_ceilings`) and
parameters the signals do not identify.

The measured trace's format and validation are in :mod:`sbeh_yield.inputs.measured_trace`, the
summary observations' in :mod:`sbeh_yield.inputs.observations` (fitted by
:func:`calibrate_observations`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from sbeh_yield.bounds import GRAVITY_MPS2
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.axles import AXLE_PARAM_COLUMNS, DEFAULT_STEP_PER_OMEGA, DRIVES, TIRES, axle_for_load, crossing_trace
from sbeh_yield.inputs.design import Design, design_path, load_design
from sbeh_yield.inputs.measured_trace import (ALIASES, SIGNAL_UNITS, TIME_COLUMN, model_signals, noise_allowance,
                                             validate_trace)
from sbeh_yield.inputs.tomlio import load_toml
from sbeh_yield.output.reprs import Summary
from sbeh_yield import __version__, bounds

ARRIVAL = "arrival_time_s"
CONFIDENCE = 0.95
#: Two parameters whose estimates correlate more strongly than this are reported as confounded.
STRONG_CORRELATION = 0.95
#: A direction of the (column-scaled) Jacobian with a singular value below this share of the
#: largest is not identifiable from the signals given. An exact degeneracy (damping ratio and
#: load resistance from the displacement alone) leaves ~3e-6 of finite-difference noise; 1e-4
#: is a correlation of 1 - 5e-9 between two parameters.
SINGULAR_SHARE = 1e-4
#: Relative finite-difference step in the fitted coordinates (0.1 % of a log-scaled parameter).
DIFF_STEP = 1e-3
#: RK4 step x stiffest natural frequency of the fit's model runs: a third of the harvest's
#: ``DEFAULT_STEP_PER_OMEGA``, so that the integrator's error stays well below the noise of a
#: measured trace (on the tests' synthetic traces the estimates moved by 0.4 standard errors from
#: 0.3 to 0.1 and by 0.05 from 0.1 to 0.05).
STEP_PER_OMEGA = 0.1
#: The intervals carry the model's numerical resolution: the estimates' shift when the model runs
#: at this many times the fit's step (0.3, the harvest's own step, from the fit's 0.1), plus
#: their shift when each sample is the model's mean over the last of :data:`POLISH_WINDOWS`.
NUMERICAL_STEP_RATIO = 3.0
#: Starting points of the fit by default (the base design and seven more), and how far the others
#: spread: a factor of 4 either way for log-scaled parameters.
DEFAULT_STARTS = 8
START_FACTOR = 4.0
#: The polish's windows (shares of each sample's step) before the point samples.
POLISH_WINDOWS = (0.3, 0.1, 0.03)
#: Model runs allowed per start and pass.
MAX_RUNS_PER_START = 200
#: Starts that end within this relative cost of the best have reached it.
SAME_COST = 1e-3
#: Seed of the bootstrap's resampling (results are the same on every run).
BOOTSTRAP_SEED = 20150301
#: Fewer bootstrap refits than this give rough 95 % percentiles (a warning says so).
MIN_BOOTSTRAP = 50
#: Time scale of the fitted arrival coordinate [s] (its finite-difference step is 1e-3 of this).
ARRIVAL_SCALE_S = 0.01


@dataclass(frozen=True)
class FitParameter:
    """A design parameter that can be fitted, with the physical bounds the fit keeps to.

    ``fields`` are the :class:`Design` attributes it sets (two for ``generator_constant``),
    ``toml_keys`` the matching ``section.key`` of a design file. ``log`` parameters are fitted as
    their logarithm (a scale parameter; the bounds are then > 0); the others linearly in units
    of ``typical``.
    """

    name: str
    fields: tuple[str, ...]
    toml_keys: tuple[str, ...]
    unit: str
    lower: float
    upper: float
    log: bool
    typical: float
    meaning: str


def _p(name, fields, keys, unit, lower, upper, log, typical, meaning):
    return FitParameter(name, tuple(fields), tuple(keys), unit, lower, upper, log, typical, meaning)


#: Fittable parameters by name. Bounds are the physically possible (or plausible for a road
#: harvester) range, not a prior: a damping ratio 0..1 (up to critical), resistances from a
#: short circuit of 1 mohm to an open-ish 1 kohm, springs from a soft 1 kN/m to a rigid 10 MN/m.
PARAMETERS: dict[str, FitParameter] = {p.name: p for p in (
    _p("mechanical_damping_ratio", ["mechanical_damping_ratio"], ["harvester.mechanical_damping_ratio"], "-",
       0.0, 1.0, False, 0.1, "mechanical (structural) damping ratio zeta_m, C_m = 2 zeta_m sqrt(K_b (M_b + M_e))"),
    _p("load_resistance_ohm", ["load_resistance_ohm"], ["harvester.load_resistance_ohm"], "ohm",
       1e-3, 1e3, True, 1.0, "external load resistance R_e"),
    _p("internal_resistance_ohm", ["internal_resistance_ohm"], ["harvester.internal_resistance_ohm"], "ohm",
       1e-3, 1e2, True, 1.0, "generator internal resistance R_i"),
    _p("preload_n", ["preload_n"], ["cover.preload_n"], "N",
       0.0, 5e4, False, 1000.0, "spring preload F_p holding the cover against the upper stop"),
    _p("spring_stiffness_n_per_m", ["spring_stiffness_n_per_m"], ["cover.spring_stiffness_n_per_m"], "N/m",
       1e3, 1e7, True, 1.0, "total stiffness K_b of the cover springs"),
    _p("cover_mass_kg", ["cover_mass_kg"], ["cover.mass_kg"], "kg",
       1.0, 2000.0, True, 1.0, "cover mass M_b"),
    _p("stroke_m", ["stroke_m"], ["cover.stroke_m"], "m",
       1e-3, 0.5, True, 1.0, "cover stroke (lower stop), at most the cover height"),
    _p("gear_ratio", ["gear_ratio"], ["harvester.gear_ratio"], "-",
       1.0, 1000.0, True, 1.0, "gearbox ratio n"),
    _p("generator_inertia_kg_m2", ["generator_inertia_kg_m2"], ["harvester.generator_inertia_kg_m2"], "kg m^2",
       1e-8, 1e-1, True, 1.0, "rotor and gearbox input inertia J_m (sets M_e, paper eq. 4)"),
    _p("flywheel_inertia_kg_m2", ["flywheel_inertia_kg_m2"], ["harvester.flywheel_inertia_kg_m2"], "kg m^2",
       0.0, 10.0, False, 1e-4, "flywheel inertia"),
    _p("torque_constant_nm_per_a", ["torque_constant_nm_per_a"], ["harvester.torque_constant_nm_per_a"], "N m/A",
       1e-4, 10.0, True, 1.0, "generator torque constant K_t"),
    _p("voltage_constant_v_s_per_rad", ["voltage_constant_v_s_per_rad"], ["harvester.voltage_constant_v_s_per_rad"],
       "V s/rad", 1e-4, 10.0, True, 1.0, "generator voltage constant K_g"),
    _p("generator_constant", ["torque_constant_nm_per_a", "voltage_constant_v_s_per_rad"],
       ["harvester.torque_constant_nm_per_a", "harvester.voltage_constant_v_s_per_rad"], "N m/A = V s/rad",
       1e-4, 10.0, True, 1.0, "K_t = K_g together (equal in SI units for a DC machine)"),
)}


@dataclass(repr=False)
class Calibration(Summary):
    """The result of :func:`calibrate` (a short ``repr``: :class:`sbeh_yield.output.reprs.Summary`).

    Attributes
    ----------
    fit : DataFrame
        One row per fitted parameter and (a trace) a last row ``arrival_time_s``: ``parameter,
        unit, initial, value, std_error, numerical_error, ci_low, ci_high, lower_bound,
        upper_bound, at_bound, identifiable`` and one ``corr_<parameter>`` column per row
        (correlations of the estimates, in the fitted coordinates).
    design : Design
        The base design with the fitted values (rounded to 6 significant digits, as in
        :attr:`toml`).
    residuals : DataFrame
        One row per signal: ``signal, unit, samples, rms_residual, range, rms_share_of_range,
        noise_sigma, lag1_autocorrelation``; for summary observations one row per observation
        (its fields, ``model_w``, ``residual_w``, ``z``).
    traces : DataFrame
        ``time_s`` (the trace's clock) and, per signal, ``<signal>`` (measured) and
        ``<signal>_fitted`` (empty for summary observations).
    toml : str
        The calibrated design file (loads with :func:`sbeh_yield.inputs.design.load_design`).
    warnings : list of str
        Confounded or unidentifiable parameters, estimates at a bound, starts that ended in a
        worse local minimum.
    starts : DataFrame
        One row per starting point: ``start, cost, model_runs, reached_best`` and each
        parameter's start (``<name>_start``) and end value of the first pass.
    """

    fit: pd.DataFrame
    design: Design
    residuals: pd.DataFrame
    traces: pd.DataFrame
    toml: str
    warnings: list[str]
    starts: pd.DataFrame
    cost: float

    def _summary_head(self) -> str:
        fitted = ", ".join(f"{p} {v:.4g}" for p, v in zip(self.fit["parameter"], self.fit["value"]))
        return f"design {getattr(self.design, 'name', '')}, cost {self.cost:.4g}; {fitted}" + (
            f"; {len(self.warnings)} warning(s)" if self.warnings else "")
    evaluations: int


# ---------------------------------------------------------------- parameters

def parse_fit(names: str | Sequence[str], *, field: str = "--fit") -> list[FitParameter]:
    """Fit parameters from ``"a,b"`` or ``["a", "b"]`` (names of :data:`PARAMETERS`, or a design
    file's ``section.key``); unknown or repeated names are an :class:`InputError`."""
    if isinstance(names, str):
        names = names.split(",")
    by_key = {key: p for p in PARAMETERS.values() for key in p.toml_keys if len(p.fields) == 1}
    chosen: list[FitParameter] = []
    for raw in names:
        name = str(raw).strip()
        p = PARAMETERS.get(name) or by_key.get(name)
        if p is None:
            raise InputError(f"unknown parameter {name!r} (known: {', '.join(PARAMETERS)})", field=field)
        if p in chosen or any(set(p.fields) & set(q.fields) for q in chosen):
            raise InputError(f"parameter {name!r} given twice (or together with one that sets the same field)",
                             field=field)
        chosen.append(p)
    if not chosen:
        raise InputError("no parameter given", field=field)
    return chosen


def _bounds(p: FitParameter, base: Design) -> tuple[float, float]:
    upper = min(p.upper, base.height_m) if p.name == "stroke_m" else p.upper
    return p.lower, upper


def _start_value(p: FitParameter, base: Design) -> float:
    """The base design's value, moved just inside the bounds if it lies on or outside them."""
    lo, hi = _bounds(p, base)
    x = float(getattr(base, p.fields[0]))
    if p.log:
        return float(np.clip(x, lo * 1.001, hi / 1.001))
    margin = 1e-3 * (hi - lo)
    return float(np.clip(x, lo + margin, hi - margin))


class _Coordinates:
    """Fitted coordinates: ``u = ln(x / x0)`` (log parameters) or ``(x - x0) / scale``; arrival
    time ``(t - t0) / ARRIVAL_SCALE_S``. All start at 0, where the finite-difference step is absolute."""

    def __init__(self, params: list[FitParameter], base: Design, arrival0: float | None, arrival_bounds=None):
        self.params = params
        self.arrival = arrival0 is not None  # summary observations have no time origin
        more = 1 if self.arrival else 0
        self.names = [p.name for p in params] + [ARRIVAL] * more
        self.units = [p.unit for p in params] + ["s"] * more
        self.x0 = np.array([_start_value(p, base) for p in params] + [arrival0] * more, dtype=float)
        self.log = np.array([p.log for p in params] + [False] * more)
        self.scale = np.array([1.0 if p.log else max(abs(x), p.typical) for p, x in zip(params, self.x0)]
                              + [ARRIVAL_SCALE_S] * more)
        arrival_bounds = arrival_bounds if self.arrival else (0.0, 0.0)
        lo = np.array([_bounds(p, base)[0] for p in params] + [arrival_bounds[0]] * more)
        hi = np.array([_bounds(p, base)[1] for p in params] + [arrival_bounds[1]] * more)
        self.lower, self.upper = lo, hi
        self.u_lower, self.u_upper = self.to_u(lo), self.to_u(hi)

    def to_u(self, x):
        x = np.asarray(x, dtype=float)
        with np.errstate(divide="ignore"):
            return np.where(self.log, np.log(np.where(self.log, x, 1.0) / np.where(self.log, self.x0, 1.0)),
                            (x - self.x0) / self.scale)

    def to_x(self, u):
        u = np.asarray(u, dtype=float)
        return np.where(self.log, self.x0 * np.exp(np.where(self.log, u, 0.0)), self.x0 + u * self.scale)


def _with_values(base: Design, params: list[FitParameter], values) -> Design:
    changes = {f: float(v) for p, v in zip(params, values) for f in p.fields}
    return dataclasses.replace(base, **changes)


# ---------------------------------------------------------------- the model's signals

def model_trace(design: Design, axle: Mapping[str, float], speed_mps: float, drive: str,
                signals: Sequence[str], *, tail_s: float = 1.5,
                step_per_omega: float = DEFAULT_STEP_PER_OMEGA) -> pd.DataFrame:
    """The model's signals of one crossing against model time (0 = tire at the leading edge).

    Returns ``time_s`` and one column per requested signal of :data:`SIGNAL_UNITS`, computed by
    :func:`sbeh_yield.inputs.measured_trace.model_signals` (the same function fills the signal
    columns of ``sbeh-yield crossing --trace``).
    """
    _, trace = crossing_trace(design, axle, speed_mps, drive, step_per_omega=step_per_omega, tail_s=tail_s)
    columns = model_signals(trace, design, drive)
    return pd.DataFrame({"time_s": trace["time_s"].to_numpy(), **{s: columns[s] for s in signals}})


def signal_ceilings(design: Design, axle: Mapping[str, float], speed_mps: float,
                    params: Sequence[FitParameter] = ()) -> dict[str, float]:
    """The largest value each signal can physically reach in one crossing [its unit].

    The tire can do no more work on the cover than ``E = m g X + m V^2 / 2`` (the axle's fall
    through the stroke ``X`` plus all its kinetic energy; :func:`sbeh_yield.bounds.check_axle_results`
    holds the kernel to the same bound). The generator gains speed only while the clutch is
    engaged (or the drive is rigid), when cover and generator move together with kinetic energy
    ``(M_b + M_e) w^2 / 2 <= E``; so ``w_max^2 = 2 E / (M_b + M_e)``, and the electrical power is
    at most ``C_e w_max^2`` (the load's ``R_e / (R_i + R_e)`` of it), the current
    ``K_g (n / r) w_max / (R_i + R_e)``, the load voltage ``R_e`` times that (a rated chain's clamp:
    its current and power at ``w_max``, its held voltage). The displacement is at most the stroke. Each fitted parameter is taken at whichever end of its bounds gives the
    highest ceiling (these ceilings are monotonic in each parameter), so a fit is never refused
    for a value it could reach; the load's power, which peaks at ``R_e = R_i``, is then bounded
    by the generator's.
    """
    load_kg = float(axle["sprung_mass_kg"]) + float(axle["unsprung_mass_kg"])

    def ceilings(d: Design) -> dict[str, float]:
        energy = load_kg * (GRAVITY_MPS2 * d.stroke_m + 0.5 * speed_mps ** 2)
        w_max = math.sqrt(2.0 * energy / (d.cover_mass_kg + d.equivalent_mass_kg))
        # current and voltage grow with the generator's speed (above a rated chain's clamp the
        # voltage is held and the current grows faster): their values at w_max bound them
        current = float(d.generator_current_a(w_max))
        voltage = d.load_resistance_ohm * d.current_per_speed_a_s_per_m * min(w_max, d.brake_speed_mps)
        emf = d.voltage_constant_v_s_per_rad * d.gear_ratio / d.pinion_radius_m * w_max
        power = d.torque_constant_nm_per_a / d.voltage_constant_v_s_per_rad * emf * current  # C_e w^2 on the line
        return {"cover_disp_m": d.stroke_m, "power_w": power, "load_power_w": voltage * current,
                "current_a": current, "voltage_v": voltage}

    out = {}
    for signal in SIGNAL_UNITS:
        d = design
        for _ in range(2):  # two sweeps of the coordinate-wise choice
            for p in params:
                options = [_with_values(d, [p], [b]) for b in _bounds(p, design)]
                d = max(options, key=lambda o: ceilings(o)[signal])
        out[signal] = ceilings(d)[signal]
    if any(set(p.fields) & {"load_resistance_ohm", "internal_resistance_ohm"} for p in params):
        out["load_power_w"] = out["power_w"]
    return out


#: A signal may exceed its ceiling by this share (and its noise) before it is refused: the noise
#: estimate does not see slow (correlated) noise, and a unit error is a factor of 1000.
CEILING_MARGIN = 0.1


def check_ceilings(measured: Mapping[str, np.ndarray], ceilings: Mapping[str, float], source: str) -> None:
    """Refuse a trace whose signal rises above its physical ceiling (beyond its noise): a unit
    error (millimetres as metres, milliwatts as watts) or a trace of another machine."""
    for signal, y in measured.items():
        peak = float(np.max(np.abs(y)))
        limit = ceilings[signal] * (1 + CEILING_MARGIN) + noise_allowance(y)
        if peak > limit:
            unit = SIGNAL_UNITS[signal]
            what = "the cover's stroke" if signal == "cover_disp_m" else "what the axle's work can drive"
            hint = {"cover_disp_m": "millimetres given as metres?"}.get(signal, "a unit off by 1000, or another machine?")
            raise InputError(f"reaches {peak:.4g} {unit}, above {what} ({ceilings[signal]:.4g} {unit}): {hint}",
                             file=source, field=signal)


def _sample(model: pd.DataFrame, signal: str, times_s: np.ndarray, window_s=0.0) -> np.ndarray:
    """Model signal at model times (at rest before the trace, the last value after its end).

    ``window_s`` > 0 (a number or one per time): the mean of the model's piecewise-linear signal
    over ``window_s`` around each time (a sampler that integrates over its step) instead of its
    value there. Where the
    signal jumps (the rigid drive's generator halted at a stop), a point sample moves in steps
    with the parameters and the arrival (the jump passing a sample time), the window's mean
    continuously: the fit explores with the window and is polished without it.
    """
    tm, y = model["time_s"].to_numpy(), model[signal].to_numpy()
    right = float(y[-1])
    if np.all(np.asarray(window_s) <= 0):
        return np.interp(times_s, tm, y, left=0.0, right=right)
    area = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(tm))])

    def integral(t):  # of the signal from tm[0] (0 before it, the last value after the end)
        inside = np.interp(t, tm, area)
        # within a model step the integral is quadratic: add the linear interpolation's error
        k = np.clip(np.searchsorted(tm, t) - 1, 0, len(tm) - 2)
        h = tm[k + 1] - tm[k]
        a = np.clip((t - tm[k]) / np.where(h > 0, h, 1.0), 0.0, 1.0)
        inside = inside - 0.5 * a * (1 - a) * h * (y[k + 1] - y[k])
        return np.where(t < tm[0], 0.0, np.where(t > tm[-1], area[-1] + right * (t - tm[-1]), inside))

    half = 0.5 * window_s
    return (integral(times_s + half) - integral(times_s - half)) / window_s


#: The arrival-time scan evaluates at most about this many (shift, sample) pairs per stage.
SCAN_BUDGET = 4_000_000


def _scan_score(model: pd.DataFrame, t: np.ndarray, measured: dict, grid: np.ndarray,
                keep: np.ndarray) -> np.ndarray:
    """Mean over signals of the cosine similarity between the data and the model shifted to each
    arrival time of ``grid`` (samples ``keep``); blind to a wrong amplitude of the initial design."""
    score = np.zeros(len(grid))
    ts = t[keep]
    for chunk in np.array_split(np.arange(len(grid)), max(1, len(grid) * len(ts) // 500_000)):
        tau = (ts[None, :] - grid[chunk, None]).ravel()
        for signal, y in measured.items():
            pred = _sample(model, signal, tau).reshape(len(chunk), len(ts))
            norm = np.linalg.norm(pred, axis=1) * np.linalg.norm(y[keep])
            score[chunk] += np.divide(pred @ y[keep], norm, out=np.zeros(len(chunk)), where=norm > 0)
    return score / len(measured)


def _scan_arrival(model: pd.DataFrame, t: np.ndarray, measured: dict, bounds) -> float:
    """The arrival time whose shifted model looks most like the trace, to one median sample step.

    A coarse scan over the whole range, then a fine one (one sample step) around its best; each
    stage uses every k-th sample so that it costs at most :data:`SCAN_BUDGET` model samples.
    """
    step = float(np.median(np.diff(t)))
    lo, hi = bounds[0] + step, bounds[1] - step
    if hi <= lo:
        return 0.5 * (bounds[0] + bounds[1])
    n_coarse = int(min(max((hi - lo) / step, 1), math.sqrt(SCAN_BUDGET)))
    coarse = np.linspace(lo, hi, n_coarse + 1)
    keep = np.arange(0, len(t), max(1, len(t) * len(coarse) // SCAN_BUDGET))
    best = float(coarse[int(np.argmax(_scan_score(model, t, measured, coarse, keep)))])
    width = (coarse[1] - coarse[0]) if len(coarse) > 1 else 0.0
    fine = np.arange(max(lo, best - 2 * width), min(hi, best + 2 * width) + step / 2, step)
    if len(fine) < 2:
        return best
    keep = np.arange(0, len(t), max(1, len(t) * len(fine) // SCAN_BUDGET))
    return float(fine[int(np.argmax(_scan_score(model, t, measured, fine, keep)))])


# ---------------------------------------------------------------- the fit

def calibrate(trace: pd.DataFrame, design: str | Path, fit: str | Sequence[str], speed_mps: float,
              axle: Mapping[str, float], drive: str = "mmr", *, starts: int = DEFAULT_STARTS, bootstrap: int = 0,
              source: str = "trace", fit_field: str = "fit", step_per_omega: float = STEP_PER_OMEGA,
              signals: str | Sequence[str] | None = None, signals_field: str = "signals") -> Calibration:
    """Fit design parameters and the time origin to a measured trace of one crossing.

    Parameters
    ----------
    trace : DataFrame
        ``time_s`` [s] (strictly increasing) and any of :data:`SIGNAL_UNITS` (validated with
        :func:`~sbeh_yield.inputs.measured_trace.validate_trace`; ``read_trace`` there reads a CSV).
    design : str or Path
        Base design name (``data/designs``) or TOML path; its values are the starting point and
        everything not fitted stays as it is.
    fit : names of :data:`PARAMETERS` (``"a,b"`` or a list).
    speed_mps : vehicle speed over the bump [m/s].
    axle : the five axle parameters (:data:`sbeh_yield.harvest.axles.AXLE_PARAM_COLUMNS`) and optionally
        ``contact_length_m`` (the enveloping tire; 0 or absent: the point follower).
    drive : ``"mmr"`` or ``"rigid"``.
    starts : number of starting points: the base design and ``starts - 1`` more spread over a
        factor of :data:`START_FACTOR` around it (the fit is local; the best end is kept).
    bootstrap : number of bootstrap refits (0: none). Each refits the fitted model's signals plus
        the residuals resampled in blocks (:func:`_bootstrap_draws`); their 2.5-97.5 percentiles
        are the ``boot_ci_low``/``boot_ci_high`` columns, which capture what the linearised
        intervals miss when the fit is nonlinear at the noise's scale.
    source : name of the trace for messages and the design file's sources.
    fit_field : name of the ``fit`` argument in messages (``--fit`` from the command line).
    step_per_omega : integrator step of the model runs (see :data:`STEP_PER_OMEGA`).
    signals : the trace's signals to fit (``"a,b"`` or a list; default: every signal it has).
    signals_field : name of the ``signals`` argument in messages.

    Returns
    -------
    Calibration

    Raises
    ------
    InputError
        Bad arguments, a trace that :func:`validate_trace` refuses or whose signals rise above
        their physical ceilings (:func:`signal_ceilings`), or a fitted parameter the signals do
        not identify (a direction of the Jacobian at the solution they do not see).
    """
    from scipy.optimize import least_squares
    from scipy.stats import t as student_t

    if drive not in DRIVES:
        raise InputError(f"unknown drive {drive!r} (known: {', '.join(DRIVES)})", field="drive")
    if not (isinstance(speed_mps, (int, float)) and math.isfinite(speed_mps) and speed_mps > 0):
        raise InputError(f"must be > 0, got {speed_mps!r}", field="speed")
    for c in AXLE_PARAM_COLUMNS:
        v = axle.get(c) if isinstance(axle, Mapping) else None
        if v is None or not math.isfinite(float(v)) or float(v) <= 0:
            raise InputError(f"must be a number > 0, got {v!r}", field=f"axle.{c}")
    if isinstance(starts, bool) or not isinstance(starts, int) or not 1 <= starts <= 64:
        raise InputError(f"must be an integer 1-64, got {starts!r}", field="starts")
    if isinstance(bootstrap, bool) or not isinstance(bootstrap, int) or not 0 <= bootstrap <= 1000:
        raise InputError(f"must be an integer 0-1000, got {bootstrap!r}", field="bootstrap")

    bounds.check("bump.crossing_speed_kmh", speed_mps * 3.6, field="speed_kmh")
    params = parse_fit(fit, field=fit_field)
    if not isinstance(trace, pd.DataFrame):
        validate_trace(trace, source=source)  # says what it expected
    present = [ALIASES.get(c, c) for c in map(str, trace.columns) if ALIASES.get(c, c) in SIGNAL_UNITS]
    signals = _chosen_signals(signals, present, source, signals_field)
    data = validate_trace(trace, source=source, signals=signals)  # only the chosen signals are checked
    base = load_design(design)
    t = data[TIME_COLUMN].to_numpy()
    measured = {s: data[s].to_numpy() for s in signals}
    n_total = len(t) * len(signals)
    if n_total <= len(params) + 1:
        raise InputError(f"{n_total} values cannot fit {len(params) + 1} unknowns", file=source, field=TIME_COLUMN)
    check_ceilings(measured, signal_ceilings(base, axle, speed_mps, params), source)
    tail_s = max(1.5, float(t[-1] - t[0]) + 0.5)
    evaluations = 0

    def model_at(x: np.ndarray, step: float = step_per_omega) -> pd.DataFrame:
        nonlocal evaluations
        evaluations += 1
        return model_trace(_with_values(base, params, x[:-1]), axle, speed_mps, drive, signals, tail_s=tail_s,
                           step_per_omega=step)

    # the time origin: scan at the initial design, then fit together with the parameters
    start = np.array([_start_value(p, base) for p in params])
    model0 = model_at(np.append(start, 0.0))
    active_s = float(model0["time_s"].iloc[-1]) - tail_s
    arrival_bounds = (float(t[0]) - max(active_s, 0.1), float(t[-1]))
    sigma = {s: max(float(np.std(measured[s])), 1e-12) for s in signals}
    arrival0 = _scan_arrival(model0, t, measured, arrival_bounds)
    coords = _Coordinates(params, base, arrival0, arrival_bounds)

    # each sample's own step: from the midpoint with the sample before to the one with the next
    sample_step = np.gradient(t) if len(t) > 2 else np.full(len(t), float(np.ptp(t)))

    def residuals(u: np.ndarray, step: float = step_per_omega, data: dict | None = None,
                  window: float = 0.0) -> np.ndarray:
        x = coords.to_x(u)
        model = model_at(x, step)
        data = measured if data is None else data
        return np.concatenate([(_sample(model, s, t - x[-1], window) - data[s]) / sigma[s] for s in signals])

    def solve(u_start: np.ndarray, explore: bool, data: dict | None = None, window: float | None = None):
        """Explore: the harvest's coarser step, each sample the model's mean over its sample step
        (``window`` 1), forward differences, looser tolerances; else the fit's step, the mean over
        ``window`` times the sample step (0 or None: point samples, central differences)."""
        step = max(step_per_omega, DEFAULT_STEP_PER_OMEGA) if explore else step_per_omega
        factor = 1.0 if explore else (window or 0.0)
        tol = 1e-10 if factor == 0 else 1e-8
        return least_squares(residuals, u_start, bounds=(coords.u_lower, coords.u_upper),
                             jac="3-point" if factor == 0 else "2-point", diff_step=DIFF_STEP, x_scale=1.0,
                             method="trf", xtol=tol, ftol=tol, gtol=tol, max_nfev=MAX_RUNS_PER_START,
                             kwargs={"step": step, "data": data, "window": factor * sample_step})

    def polish(u_start: np.ndarray):
        """From the explored point to point samples through shrinking windows (a continuation:
        each optimum starts the next, so that a jump in a signal ends between the same samples as
        in the data)."""
        for factor in POLISH_WINDOWS:
            u_start = solve(u_start, explore=False, window=factor).x
        return solve(u_start, explore=False)

    # first pass from every start, weighted by each signal's spread; the time origin is the data's,
    # so the other starts take the one the base design's start found
    runs = []
    for k, u_start in enumerate(_starts(coords, starts)):
        if k > 0:
            u_start[-1] = runs[0][1].x[-1]
        runs.append((u_start, solve(u_start, explore=True)))
    best = min(runs, key=lambda run: run[1].cost)[1]
    start_table = _start_table(params, coords, runs, best.cost)
    # second pass from the best: each signal weighted by its own noise level (its RMS residual)
    for s, part in zip(signals, np.split(best.fun, len(signals))):
        sigma[s] = max(float(np.sqrt(np.mean((part * sigma[s]) ** 2))), 1e-9 * max(float(np.ptp(measured[s])), 1e-12))
    result = polish(best.x)
    u = result.x
    r = residuals(u)  # at the final weights
    jac = _jacobian(residuals, u, r, coords)
    # the model's numerical resolution, carried to the estimates: what a model run at
    # NUMERICAL_STEP_RATIO times the step (the harvest's own) changes in the residuals, and what
    # the polish's last window does (near a jump of the rigid drive, point samples move the
    # estimates in steps of about that size)
    numerical = [residuals(u, step=NUMERICAL_STEP_RATIO * step_per_omega) - r,
                 residuals(u, window=POLISH_WINDOWS[-1] * sample_step) - r]
    x = coords.to_x(u)
    values = [float(f"{v:.6g}") for v in x[:-1]]
    fitted = _with_values(base, params, values)
    table, warnings = _fit_table(params, coords, u, x, r, jac, result.active_mask, len(signals), student_t,
                                 numerical=numerical)
    _refuse_unidentifiable(table, source, fit_field, f"the signals {', '.join(signals)}")
    reached = int(start_table["reached_best"].sum())
    if reached < len(start_table):
        warnings.append(f"{len(start_table) - reached} of {len(start_table)} starts ended in a worse local minimum "
                        "(see starts); the best is reported")
    table.loc[:len(params) - 1, "value"] = values
    if bootstrap:
        fitted_model = model_at(x)
        clean = {s: _sample(fitted_model, s, t - x[-1]) for s in signals}
        draws = _bootstrap_draws(clean, measured, bootstrap)
        estimates = np.array([coords.to_x(solve(u, explore=False, data=d).x) for d in draws])
        warnings += _with_bootstrap(table, estimates, coords)
    model = model_at(np.append(values, x[-1]))
    traces = pd.DataFrame({TIME_COLUMN: t})
    for s in signals:
        traces[s] = measured[s]
        traces[f"{s}_fitted"] = _sample(model, s, t - x[-1])
    resid = _residual_table(signals, measured, traces, r)
    text = calibrated_toml(design, fitted, table, params, source, drive=drive, speed_mps=speed_mps,
                           axle=axle, signals=signals)
    return Calibration(fit=table, design=fitted, residuals=resid, traces=traces, toml=text, warnings=warnings,
                       starts=start_table, cost=float(0.5 * np.sum(r ** 2)), evaluations=evaluations)


# ---------------------------------------------------------------- summary observations

def observation_model(design: Design, axle: Mapping[str, float], speed_mps: float, drive: str, quantity: str,
                      phase_share: float, window_s: float = math.nan,
                      step_per_omega: float = STEP_PER_OMEGA) -> float:
    """The model's figure for one summary observation [W]: the load's power (``load_power_w``) of
    one crossing, its ``peak`` or its ``rms`` (the mean over ``window_s`` from the first contact:
    ``V_rms^2 / R_e``), times ``phase_share`` (:mod:`sbeh_yield.inputs.observations`)."""
    tail = 0.05 if quantity == "peak" else float(window_s) + 0.05
    _, trace = crossing_trace(design, axle, speed_mps, drive, step_per_omega=step_per_omega, tail_s=tail)
    power = model_signals(trace, design, drive)["load_power_w"]
    if quantity == "peak":
        return float(np.max(power)) * phase_share
    t = trace["time_s"].to_numpy()
    from scipy.integrate import cumulative_trapezoid

    energy = np.interp(t[0] + window_s, t, cumulative_trapezoid(power, t, initial=0.0))
    return float(energy / window_s) * phase_share


def calibrate_observations(observations: pd.DataFrame, design: str | Path, fit: str | Sequence[str],
                           drive: str = "mmr", *, starts: int = DEFAULT_STARTS, source: str = "observations",
                           fit_field: str = "fit", step_per_omega: float = STEP_PER_OMEGA) -> Calibration:
    """Fit design parameters to summary observations (peak or RMS power per crossing, per phase or
    total), as :func:`sbeh_yield.inputs.observations.read_observations` returns them.

    Each observation's residual is ``(model - value) / uncertainty`` when the table gives
    uncertainties (then known: no scale is estimated and the 95 % intervals use normal quantiles;
    the fit needs at least as many observations as parameters), else ``(model - value) / value``
    with one relative scale estimated from the residuals (Student-t intervals; more observations
    than parameters). The intervals and the refusal of unidentifiable parameters are those of
    :func:`calibrate` (no time origin, no autocorrelation). The result's ``residuals`` has one row
    per observation (``model_w``, ``residual_w``, ``z``), ``traces`` is empty.
    """
    from scipy.optimize import least_squares
    from scipy.stats import t as student_t

    if drive not in DRIVES:
        raise InputError(f"unknown drive {drive!r} (known: {', '.join(DRIVES)})", field="drive")
    if isinstance(starts, bool) or not isinstance(starts, int) or not 1 <= starts <= 64:
        raise InputError(f"must be an integer 1-64, got {starts!r}", field="starts")
    params = parse_fit(fit, field=fit_field)
    base = load_design(design)
    obs = observations.reset_index(drop=True)
    known = bool(obs["uncertainty_w"].notna().all())
    need = len(params) if known else len(params) + 1
    if len(obs) < need:
        raise InputError(f"{len(obs)} observations cannot fit {len(params)} parameters "
                         + ("" if known else "without uncertainties (give them, or more observations)"),
                         file=source, field=fit_field)
    axles = []
    for row in obs.itertuples():
        try:
            axle = axle_for_load(row.axle, row.axle_load_kg, tire=row.tire)
        except InputError as err:
            raise InputError(f"{row.where}: {err}", file=source, field="axle") from None
        axles.append(axle)
        ceiling = signal_ceilings(base, axle, row.speed_kmh / 3.6, params)["load_power_w"] * row.phase_share
        low = row.value_w - (3 * row.uncertainty_w if known else 0.0)
        if low > ceiling:
            raise InputError(f"{row.where}: {row.value_w:.4g} W is above what the axle's work can drive into the load "
                             f"({ceiling:.4g} W for {row.phases} phase(s)): a unit off by 1000, or another machine?",
                             file=source, field="value")
    value = obs["value_w"].to_numpy(dtype=float)
    scale = obs["uncertainty_w"].to_numpy(dtype=float) if known else value
    coords = _Coordinates(params, base, None)
    evaluations = 0

    def model_values(x: np.ndarray, step: float = step_per_omega) -> np.ndarray:
        nonlocal evaluations
        evaluations += 1
        d = _with_values(base, params, x)
        return np.array([observation_model(d, a, row.speed_kmh / 3.6, drive, row.quantity, row.phase_share,
                                           row.window_s, step) for a, row in zip(axles, obs.itertuples())])

    def residuals(u: np.ndarray, step: float = step_per_omega) -> np.ndarray:
        return (model_values(coords.to_x(u), step) - value) / scale

    def solve(u_start: np.ndarray, explore: bool):
        step = max(step_per_omega, DEFAULT_STEP_PER_OMEGA) if explore else step_per_omega
        tol = 1e-8 if explore else 1e-10
        return least_squares(residuals, u_start, bounds=(coords.u_lower, coords.u_upper),
                             jac="2-point" if explore else "3-point", diff_step=DIFF_STEP, x_scale=1.0, method="trf",
                             xtol=tol, ftol=tol, gtol=tol, max_nfev=MAX_RUNS_PER_START, kwargs={"step": step})

    runs = [(u_start, solve(u_start, explore=True)) for u_start in _starts(coords, starts)]
    best = min(runs, key=lambda run: run[1].cost)[1]
    start_table = _start_table(params, coords, runs, best.cost)
    result = solve(best.x, explore=False)
    u = result.x
    r = residuals(u)
    jac = _jacobian(residuals, u, r, coords)
    numerical = residuals(u, step=NUMERICAL_STEP_RATIO * step_per_omega) - r
    x = coords.to_x(u)
    table, warnings = _fit_table(params, coords, u, x, r, jac, result.active_mask, 0, student_t,
                                 numerical=numerical, known_sigma=known)
    _refuse_unidentifiable(table, source, fit_field, f"these {len(obs)} observations")
    values = [float(f"{v:.6g}") for v in x]
    fitted = _with_values(base, params, values)
    table["value"] = values
    reached = int(start_table["reached_best"].sum())
    if reached < len(start_table):
        warnings.append(f"{len(start_table) - reached} of {len(start_table)} starts ended in a worse local minimum "
                        "(see starts); the best is reported")
    if known:
        from scipy.stats import chi2

        dof = len(obs) - len(params)
        chi = float(np.dot(r, r))
        if dof > 0 and chi2.sf(chi, dof) < 0.01:
            warnings.append(f"the observations disagree with the model beyond their uncertainties (chi^2 {chi:.3g} "
                            f"for {dof} degrees of freedom): the intervals are too narrow, or the model misses "
                            "something")
    model = model_values(np.array(values))
    resid = obs[["observation", "where", "source", "axle", "axle_load_kg", "speed_kmh", "quantity", "phases",
                 "value_w", "uncertainty_w", "window_s"]].copy()
    resid["model_w"] = model
    resid["residual_w"] = model - value
    resid["z"] = (model - value) / (scale if known else value * math.sqrt(float(np.dot(r, r)) / max(len(obs) - len(params), 1)))
    text = calibrated_toml(design, fitted, table, params, source, drive=drive, observations=len(obs))
    return Calibration(fit=table, design=fitted, residuals=resid, traces=pd.DataFrame(), toml=text,
                       warnings=warnings, starts=start_table, cost=float(0.5 * np.sum(r ** 2)),
                       evaluations=evaluations)


def _chosen_signals(chosen, present: list[str], source: str, field: str) -> list[str]:
    """The signals to fit: ``chosen`` (names, ``"a,b"``) among those the trace has, or all of them."""
    if chosen is None:
        return present
    names = [n.strip() for n in (chosen.split(",") if isinstance(chosen, str) else chosen)]
    names = [ALIASES.get(n, n) for n in names]
    for n in names:
        if n not in SIGNAL_UNITS:
            raise InputError(f"unknown signal {n!r} (known: {', '.join(SIGNAL_UNITS)})", field=field)
        if n not in present:
            raise InputError(f"the trace has no {n} (it has {', '.join(present)})", file=source, field=field)
    if not names or len(set(names)) != len(names):
        raise InputError("name each signal once", field=field)
    return [n for n in present if n in names]


def _refuse_unidentifiable(table: pd.DataFrame, source: str, fit_field: str, what: str) -> None:
    """An unidentifiable parameter is refused (an :class:`InputError`), not reported at whatever
    value (often a bound) the optimiser left it."""
    weak = [row.parameter for row in table.itertuples() if not row.identifiable]
    if weak:
        them = "it" if len(weak) == 1 else "them"
        raise InputError(f"{', '.join(weak)}: not identifiable from {what} (with the other fitted parameters they "
                         f"see {'nothing of it' if len(weak) == 1 else 'only a combination of them'}): fix {them} "
                         "or add a signal that depends on it", file=source, field=fit_field)


def _bootstrap_draws(clean: dict, measured: dict, n: int) -> list[dict]:
    """``n`` synthetic traces: the fitted model's signals plus the fit's residuals resampled in
    circular blocks of ``len ** (1/3)`` samples (the same blocks for every signal, so that
    correlations in time and between signals survive); seeded, so the same every run."""
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    length = len(next(iter(clean.values())))
    block = max(1, int(round(length ** (1 / 3))))
    draws = []
    for _ in range(n):
        starts = rng.integers(0, length, size=-(-length // block))
        index = ((starts[:, None] + np.arange(block)[None, :]) % length).ravel()[:length]
        draws.append({s: clean[s] + (measured[s] - clean[s])[index] for s in clean})
    return draws


def _with_bootstrap(table: pd.DataFrame, estimates: np.ndarray, coords: _Coordinates) -> list[str]:
    """Add ``boot_ci_low``, ``boot_ci_high`` (percentiles), ``boot_std`` and ``boot_bias`` (mean of
    the refits minus the estimate: the estimator's bias at the fitted point) to the fit table."""
    lo, hi = np.percentile(estimates, [50 * (1 - CONFIDENCE), 50 * (1 + CONFIDENCE)], axis=0)
    table["boot_ci_low"], table["boot_ci_high"] = lo, hi
    table["boot_std"] = estimates.std(axis=0, ddof=1) if len(estimates) > 1 else np.nan
    table["boot_bias"] = estimates.mean(axis=0) - table["value"].to_numpy(dtype=float)
    warnings = []
    if len(estimates) < MIN_BOOTSTRAP:
        warnings.append(f"only {len(estimates)} bootstrap refits: their {100 * CONFIDENCE:g} % percentiles are rough "
                        f"(use {MIN_BOOTSTRAP} or more)")
    for i, row in table.iterrows():
        wald = row["ci_high"] - row["ci_low"]
        if np.isfinite(wald) and hi[i] - lo[i] > 1.5 * wald:
            warnings.append(f"{row['parameter']}: the bootstrap interval is {(hi[i] - lo[i]) / wald:.1f}x the "
                            "linearised one (the fit is nonlinear at the noise's scale): use the bootstrap's")
    return warnings


def _inside(value: float, lower: float, upper: float) -> float:
    margin = 1e-6 * (upper - lower)
    return float(np.clip(value, lower + margin, upper - margin))


def _starts(coords: _Coordinates, n: int) -> list[np.ndarray]:
    """Start 0 is the base design; the others a (deterministic) Halton sequence over a factor of
    :data:`START_FACTOR` either way (log parameters) or +-3 ``typical`` (linear), within the bounds."""
    from scipy.stats import qmc

    k = len(coords.params)
    more = [0.0] if coords.arrival else []
    starts = [np.zeros(len(coords.names))]
    if n > 1:
        points = qmc.Halton(d=k, scramble=False).random(n)[1:]  # point 0 is the corner
        span = np.where(coords.log[:k], math.log(START_FACTOR), 3.0)
        for q in points:
            u = np.append((2 * q - 1) * span, more)
            starts.append(np.array([_inside(v, lo, hi) for v, lo, hi in zip(u, coords.u_lower, coords.u_upper)]))
    return starts


def _start_table(params, coords: _Coordinates, runs, best_cost: float) -> pd.DataFrame:
    rows = []
    for k, (u_start, res) in enumerate(runs):
        start, end = coords.to_x(u_start), coords.to_x(res.x)
        row = {"start": k, "cost": float(res.cost), "model_runs": int(res.nfev),
               "reached_best": bool(res.cost <= best_cost * (1 + SAME_COST) + 1e-12)}
        for p, a, b in zip(params, start, end):
            row[f"{p.name}_start"], row[p.name] = float(a), float(b)
        if coords.arrival:
            row[f"{ARRIVAL}_start"], row[ARRIVAL] = float(start[-1]), float(end[-1])
        rows.append(row)
    return pd.DataFrame(rows)


def _jacobian(fun, u: np.ndarray, r0: np.ndarray, coords: _Coordinates) -> np.ndarray:
    """Central-difference Jacobian (one-sided at a bound) of the weighted residuals."""
    jac = np.empty((len(r0), len(u)))
    for j in range(len(u)):
        h = DIFF_STEP
        up, down = u.copy(), u.copy()
        up[j] = min(u[j] + h, coords.u_upper[j])
        down[j] = max(u[j] - h, coords.u_lower[j])
        f_up = fun(up) if up[j] > u[j] else r0
        f_down = fun(down) if down[j] < u[j] else r0
        jac[:, j] = (f_up - f_down) / (up[j] - down[j])
    return jac


def _near_bound(u: np.ndarray, coords: _Coordinates) -> np.ndarray:
    """Estimates within 1e-6 of their range (in the fitted coordinates) from a bound: the trust
    region keeps strictly inside the bounds, so its active mask misses them."""
    span = np.where(np.isfinite(coords.u_upper - coords.u_lower), coords.u_upper - coords.u_lower, 1.0)
    with np.errstate(invalid="ignore"):
        return (np.abs(u - coords.u_lower) < 1e-6 * span) | (np.abs(coords.u_upper - u) < 1e-6 * span)


def _lag1(r: np.ndarray) -> float:
    r = r - r.mean()
    denom = float(np.dot(r, r))
    return float(np.dot(r[1:], r[:-1]) / denom) if denom > 0 else 0.0


def _fit_table(params, coords: _Coordinates, u, x, r, jac, active_mask, n_signals, student_t, numerical=None,
               known_sigma: bool = False):
    """The fit table (see :class:`Calibration`) and its warnings. ``numerical`` is a change of the
    residuals that the model's own numerics make (:data:`NUMERICAL_STEP_RATIO`); the estimate's
    shift under it, ``(J^T J)^+ J^T numerical``, widens each interval by its size (a bias, added
    to the random part), so that a noise-free trace the model made itself is covered.
    ``n_signals`` 0: independent residuals (no AR(1) correction); ``known_sigma``: the residuals
    are divided by known standard uncertainties (no scale estimated, normal quantiles)."""
    n, k = jac.shape
    dof = max(n - k, 1)
    s2 = 1.0 if known_sigma else float(np.dot(r, r)) / dof
    rho = max(np.mean([_lag1(part) for part in np.split(r, n_signals)]), 0.0) if n_signals else 0.0
    inflation = (1 + rho) / (1 - rho) if rho < 0.999 else np.inf
    # scale the columns so that the singular values compare parameters fairly
    norms = np.linalg.norm(jac, axis=0)
    norms[norms == 0] = 1.0
    left, sv, vt = np.linalg.svd(jac / norms, full_matrices=False)
    keep = sv > SINGULAR_SHARE * sv[0] if sv.size and sv[0] > 0 else np.zeros(k, bool)
    inv = (vt[keep].T / sv[keep] ** 2) @ vt[keep]
    cov = s2 * inflation * inv / np.outer(norms, norms)
    # a parameter with a share in a dropped direction is not identifiable
    weak = np.zeros(k, bool)
    for i in np.flatnonzero(~keep):
        weak |= np.abs(vt[i]) > 0.1
    std_u = np.sqrt(np.clip(np.diag(cov), 0, None))
    std_u[weak] = np.inf
    shift_u = np.zeros(k)
    for change in ([] if numerical is None else numerical if isinstance(numerical, list) else [numerical]):
        # the least-squares shift pinv(J) change, in the identifiable directions
        shift_u = shift_u + np.abs((vt[keep].T / sv[keep]) @ (left[:, keep].T @ change) / norms)
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(std_u, std_u)
    corr[weak, :] = np.nan
    corr[:, weak] = np.nan
    np.fill_diagonal(corr, 1.0)
    tq = float(student_t.ppf(0.5 + CONFIDENCE / 2, 1e9 if known_sigma else dof))
    with np.errstate(over="ignore", invalid="ignore"):
        half = tq * std_u + shift_u
        lo = np.clip(coords.to_x(u - half), coords.lower, coords.upper)
        hi = np.clip(coords.to_x(u + half), coords.lower, coords.upper)
        std_x = np.where(coords.log, x * std_u, coords.scale * std_u)
        shift_x = np.where(coords.log, x * shift_u, coords.scale * shift_u)
    names, units, initial = coords.names, coords.units, list(coords.x0)
    table = pd.DataFrame({"parameter": names, "unit": units, "initial": initial, "value": x,
                          "std_error": std_x, "numerical_error": shift_x, "ci_low": lo, "ci_high": hi,
                          "lower_bound": coords.lower,
                          "upper_bound": coords.upper, "at_bound": (np.asarray(active_mask) != 0) | _near_bound(u, coords),
                          "identifiable": ~weak})
    for j, name in enumerate(names):
        table[f"corr_{name}"] = corr[:, j]
    warnings = []
    for i, name in enumerate(names):
        if weak[i]:
            warnings.append(f"{name} is not identifiable from these signals (with the other fitted parameters); "
                            "fix it or add a signal it affects")
        if table["at_bound"].iloc[i]:
            warnings.append(f"{name} ended at its bound {x[i]:.6g} {units[i]}: its interval is not meaningful")
    for i in range(k):
        for j in range(i + 1, k):
            if np.isfinite(corr[i, j]) and abs(corr[i, j]) > STRONG_CORRELATION:
                warnings.append(f"{names[i]} and {names[j]} are confounded (correlation {corr[i, j]:+.3f}): "
                                "the signals constrain a combination of them")
    if inflation > 1.1 ** 2:
        warnings.append(f"residuals are autocorrelated (lag-1 {rho:.2f}): intervals widened by "
                        f"{math.sqrt(inflation):.2f}x; a misfit of the model shows as such")
    return table, warnings


def _residual_table(signals, measured, traces, r) -> pd.DataFrame:
    rows = []
    for s, part in zip(signals, np.split(r, len(signals))):
        err = traces[f"{s}_fitted"].to_numpy() - measured[s]
        rms = float(np.sqrt(np.mean(err ** 2)))
        rng = float(np.ptp(measured[s]))
        rows.append({"signal": s, "unit": SIGNAL_UNITS[s], "samples": len(err), "rms_residual": rms,
                     "range": rng, "rms_share_of_range": rms / rng if rng > 0 else np.nan,
                     "noise_sigma": rms, "lag1_autocorrelation": _lag1(part)})
    return pd.DataFrame(rows)


# ---------------------------------------------------------------- the calibrated design file

def calibrated_toml(design: str | Path, fitted: Design, table: pd.DataFrame, params: list[FitParameter],
                    source: str, *, drive: str, speed_mps: float | None = None, axle: Mapping[str, float] | None = None,
                    signals: Sequence[str] = (), observations: int = 0) -> str:
    """The base design file with the fitted values, their sources saying ``fitted to <trace>``
    (a trace: ``speed_mps``, ``axle``, ``signals``; summary observations: their number)."""
    import tomli_w


    path = design_path(design)
    raw = load_toml(path)
    name = Path(source).name
    if observations:
        how = f"sbeh-yield {__version__} calibrate, {drive} drive, {observations} summary observations"
    else:
        load_kg = float(axle["sprung_mass_kg"]) + float(axle["unsprung_mass_kg"])
        how = (f"sbeh-yield {__version__} calibrate, {drive} drive, {speed_mps * 3.6:g} km/h, axle load {load_kg:g} "
               f"kg, signals {', '.join(signals)}")
    sources = dict(raw.get("sources", {}))
    rows = table.set_index("parameter")
    for p in params:
        row = rows.loc[p.name]
        for field, key in zip(p.fields, p.toml_keys):
            section, item = key.split(".")
            before = float(raw[section][item])
            raw[section][item] = float(getattr(fitted, field))
            was = sources.get(key)
            unit = "" if p.unit == "-" else f" {p.unit}"
            boot = (f", bootstrap {row['boot_ci_low']:.5g} to {row['boot_ci_high']:.5g}"
                    if "boot_ci_low" in row.index else "")
            sources[key] = (f"fitted to {name}: {row['value']:.6g}{unit}, 95 % interval {row['ci_low']:.5g} to "
                            f"{row['ci_high']:.5g}{boot} ({how}); before: {before:g}"
                            + (f" ({was})" if was else ""))
    raw["sources"] = sources
    fitted_names = ", ".join(p.name for p in params)
    raw["description"] = f"{raw.get('description', path.stem)}; calibrated: {fitted_names} fitted to {name}"
    what = (f"the summary observations {name}\n# ({how})" if observations else
            f"the measured trace {name}\n# ({how}; arrival time on the trace's clock {rows.loc[ARRIVAL, 'value']:.6f} s)")
    header = (f"# Calibrated design: {path.name} with {fitted_names} fitted to {what}.\n"
              "# A ready --design file; the fit's intervals and correlations are in calibration.csv.\n")
    return header + tomli_w.dumps(raw)
