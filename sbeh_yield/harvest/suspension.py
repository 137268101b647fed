"""How an axle model's suspension follows the axle load (docs/physics.md, Suspension and load).

An axle model gives ``K_s`` and ``C_s`` at its reference sprung mass ``M_s,ref``. In a crossing
the axle load sets ``M_s = load - M_u``, and

- **steel** springs (coil, leaf, torsion bar) keep ``K_s`` and ``C_s``: the body frequency
  ``sqrt(K_s / M_s) / 2 pi`` falls as the load rises;
- **air** springs are levelled to a constant ride height, so their pressure, and with it their
  stiffness, rises in proportion to the load: ``K_s = K_s,ref M_s / M_s,ref`` holds the body
  frequency; the dampers of air-sprung axles are load-dependent too, modelled as holding the
  damping ratio ``C_s / (2 sqrt(K_s M_s))``, i.e. ``C_s = C_s,ref M_s / M_s,ref``.
"""

from __future__ import annotations

import math

import numpy as np

SUSPENSION_TYPES = ("steel", "air")


def suspension_at_load(kind: str, sprung_mass_kg, reference_sprung_mass_kg: float, stiffness_n_per_m: float,
                       damping_ns_per_m: float):
    """Suspension stiffness [N/m] and damping [N s/m] at sprung mass ``sprung_mass_kg`` [kg].

    ``stiffness_n_per_m`` and ``damping_ns_per_m`` hold at ``reference_sprung_mass_kg`` [kg].
    Returns ``(K_s, C_s)`` with the shape of ``sprung_mass_kg``.
    """
    ms = np.asarray(sprung_mass_kg, dtype=float)
    if kind == "steel":
        return np.full_like(ms, stiffness_n_per_m), np.full_like(ms, damping_ns_per_m)
    if kind == "air":
        ratio = ms / reference_sprung_mass_kg
        return stiffness_n_per_m * ratio, damping_ns_per_m * ratio
    raise ValueError(f"unknown suspension type {kind!r} (known: {', '.join(SUSPENSION_TYPES)})")


def body_frequency_hz(stiffness_n_per_m, sprung_mass_kg):
    """Natural frequency of the sprung mass on its suspension spring [Hz]: sqrt(K_s / M_s) / 2 pi."""
    return np.sqrt(np.asarray(stiffness_n_per_m, dtype=float) / np.asarray(sprung_mass_kg, dtype=float)) / (2 * math.pi)


def damping_ratio(stiffness_n_per_m, damping_ns_per_m, sprung_mass_kg):
    """Damping ratio of the sprung mass on its suspension, C_s / (2 sqrt(K_s M_s)) [-]."""
    return np.asarray(damping_ns_per_m) / (2.0 * np.sqrt(np.asarray(stiffness_n_per_m) * np.asarray(sprung_mass_kg)))
