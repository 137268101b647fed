"""The hourly battery storage model on many series at once (numpy, no JIT).

A *series* is one device's hourly load against one bump's hourly harvest (``n`` hours, Wh); a
*batch* is ``B`` series as ``(B, n)`` arrays that share the battery's efficiencies and hourly
retention and may differ in usable capacity ``U`` [Wh]. One hour (:func:`storage_step`, the
equation of :mod:`sbeh_yield.budgets.sizing`) maps the stored energy ``E`` [Wh] to

    f_k(E) = min(max(r E + eta_c h_k - l_k / eta_d, 0), U),

a clipped affine map with slope ``r >= 0``. Such maps compose into one of the same form
(``g(f(E))`` with ``g = (a2, b2, lo2, hi2)`` after ``f = (a1, b1, lo1, hi1)`` is
``(a2 a1, a2 b1 + b2, clip(a2 lo1 + b2, lo2, hi2), clip(a2 hi1 + b2, lo2, hi2))``), so one
period's map ``F = f_n o ... o f_1`` is ``min(max(A E + B, lo), hi)``, built in one pass over
the hours (:func:`period_map`), and its largest fixed point, the start of the periodic steady
state, follows in closed form (:func:`largest_fixed_point`): with self-discharge (``A < 1``)
``clip(B / (1 - A), lo, hi)``, the only one; without (``A = 1``) ``hi`` if ``B >= 0`` (every
start at or above ``hi`` returns to ``hi``) else ``lo``.

The hour-by-hour run (:func:`simulate_storage`) loops over the hours with numpy operations
across the batch, in the floating-point order of :func:`storage_step`: a series gives the same
bits in a batch as alone. No numba here: a process that sizes devices without harvesting (an
empty period, ``sbeh_yield.api.size`` on stored budgets) does not pay numba's first use, and batching all of a run's series keeps the per-hour numpy overhead shared.
"""

from __future__ import annotations

import numpy as np


def storage_step(stored_wh, harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention):
    """One hour of storage. Returns ``(stored_wh, shortfall_wh, spilled_wh)`` (scalars or arrays).

    ``stored_wh``: usable energy in the battery at the start of the hour [Wh] (0 = at the
    depth-of-discharge floor); ``harvest_wh`` into the charger and ``load_wh`` at the device
    over the hour [Wh]; ``usable_wh`` the usable capacity [Wh]; efficiencies [-];
    ``retention`` the fraction of stored energy kept over the hour [-]. The shortfall is load
    not served [Wh at the device]; the spill is harvest that did not fit [Wh at the charger].
    """
    raw = stored_wh * retention + charge_eff * harvest_wh - load_wh / discharge_eff
    return settle(raw, usable_wh, charge_eff, discharge_eff)


def settle(raw_wh, usable_wh, charge_eff, discharge_eff):
    """``(stored_wh, shortfall_wh, spilled_wh)`` from the unclipped end-of-hour energy [Wh]."""
    stored = np.minimum(np.maximum(raw_wh, 0.0), usable_wh)
    shortfall = np.maximum(-raw_wh, 0.0) * discharge_eff
    spilled = np.maximum(raw_wh - usable_wh, 0.0) / charge_eff
    return stored, shortfall, spilled


def _hours_first(x: np.ndarray) -> np.ndarray:
    """A ``(B, n)`` array as ``(n, B)`` contiguous: one hour of every series per row."""
    return np.ascontiguousarray(np.atleast_2d(x).T)


def _per_series(x, batch: int) -> np.ndarray:
    """A scalar or ``(B,)`` value as a float array of ``batch`` values."""
    return np.broadcast_to(np.asarray(x, dtype=float), (batch,)).astype(float)


def raw_energies(charge_wh: np.ndarray, draw_wh: np.ndarray, usable_wh, retention: float,
                 initial_wh) -> np.ndarray:
    """Unclipped end-of-hour energies ``r E + charge - draw`` [Wh], ``(B, n)``, from ``initial_wh``.

    ``charge_wh = eta_c h`` and ``draw_wh = l / eta_d`` [Wh], ``(B, n)``; ``usable_wh`` and
    ``initial_wh`` scalars or ``(B,)`` [Wh]. The stored energy is the raw one clipped to
    ``[0, U]`` (:func:`settle`).
    """
    charge, draw = _hours_first(charge_wh), _hours_first(draw_wh)
    n, batch = charge.shape
    usable = _per_series(usable_wh, batch)
    e = _per_series(initial_wh, batch)
    raw = np.empty((n, batch))
    x = np.empty(batch)
    for k in range(n):
        np.multiply(e, retention, out=x)
        x += charge[k]
        x -= draw[k]
        raw[k] = x
        np.maximum(x, 0.0, out=e)
        np.minimum(e, usable, out=e)
    return raw.T


def simulate_storage(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention,
                     initial_wh):
    """Run :func:`storage_step` over the hours; returns stored, shortfall, spilled [Wh].

    ``harvest_wh``, ``load_wh``: ``(n,)`` or ``(B, n)`` [Wh]; ``usable_wh``, ``initial_wh``:
    scalars or ``(B,)`` [Wh]. The results have the shape of ``harvest_wh``.
    """
    h = np.asarray(harvest_wh, dtype=float)
    raw = raw_energies(charge_eff * h, np.asarray(load_wh, dtype=float) / discharge_eff,
                       usable_wh, retention, initial_wh)
    usable = _per_series(usable_wh, raw.shape[0])[:, None]
    out = settle(raw, usable, charge_eff, discharge_eff)
    return tuple(o.reshape(h.shape) for o in out)


def period_map(charge_wh: np.ndarray, draw_wh: np.ndarray, usable_wh,
               retention: float) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """One period's map ``F(E) = min(max(A E + B, lo), hi)`` of each series: ``(A, B, lo, hi)``.

    Inputs as :func:`raw_energies`; ``A = r^n`` is shared by the batch, ``B``, ``lo``, ``hi``
    are ``(B,)`` [Wh] with ``0 <= lo <= hi <= U``.
    """
    charge, draw = _hours_first(charge_wh), _hours_first(draw_wh)
    n, batch = charge.shape
    usable = _per_series(usable_wh, batch)
    a, b = 1.0, np.zeros(batch)
    lo, hi = np.full(batch, -np.inf), np.full(batch, np.inf)  # the identity map
    for k in range(n):
        x = charge[k] - draw[k]
        a *= retention
        b = b * retention + x
        lo = np.minimum(np.maximum(lo * retention + x, 0.0), usable)
        hi = np.minimum(np.maximum(hi * retention + x, 0.0), usable)
    return a, b, lo, hi


def largest_fixed_point(a: float, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Largest ``E`` with ``min(max(a E + b, lo), hi) = E`` for ``0 < a <= 1``, per series [Wh]."""
    if a < 1.0:
        return np.minimum(np.maximum(b / (1.0 - a), lo), hi)
    return np.where(b >= 0.0, hi, lo)


def steady_start_wh(harvest_wh, load_wh, usable_wh, charge_eff, discharge_eff, retention):
    """Stored energy [Wh] at the start of the periodic steady state (the largest fixed point of
    one period's map): a float for one ``(n,)`` series, ``(B,)`` for a batch."""
    h = np.asarray(harvest_wh, dtype=float)
    e = largest_fixed_point(*period_map(charge_eff * h, np.asarray(load_wh, dtype=float) / discharge_eff,
                                        usable_wh, retention))
    return float(e[0]) if h.ndim == 1 else e


__all__ = ["largest_fixed_point", "period_map", "raw_energies", "settle", "simulate_storage",
           "steady_start_wh", "storage_step"]
