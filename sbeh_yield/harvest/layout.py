"""The harvest kernel's array layout: design, axle and output vectors (no numba here).

The kernel (:mod:`sbeh_yield.harvest.kernel`) and the code that fills its inputs and reads its
outputs share these indices; this module lets the latter (the design's parameter vector, an
empty harvest's result columns) run without importing numba.
"""

import numpy as np

# design parameter vector. The rated chain (docs/physics.md, Rated chain) is given as generator
# speeds referred to the cover [m/s]: D_W_SPEED the generator's maximum shaft speed, D_W_VOLTAGE
# the speed at which the bus voltage on the load line reaches the clamp's set point, D_W_CURRENT
# the speed at which the generator current on the load line reaches the converter's input current
# limit; D_P_MAX the converter's power limit [W]; D_CE_CLAMP the electrical damping [N s/m] while
# the clamp holds the bus (the current then flows through the winding resistance alone); D_W_CUTIN
# the speed below which the bus voltage on the load line is under the converter's start-up voltage.
# Infinite speeds and power (and a zero cut-in): no limit.
(D_MB, D_KB, D_FP, D_X, D_ME, D_CE, D_CM, D_L1, D_L2, D_H, D_LOAD, D_W_SPEED, D_W_VOLTAGE, D_W_CURRENT,
 D_P_MAX, D_CE_CLAMP, D_W_CUTIN) = range(17)
N_DESIGN = 17
# axle parameter vector; A_PATCH is the tire's contact length [m], 0 for the point follower
A_MS, A_MU, A_KS, A_CS, A_KU, A_PATCH = range(6)
N_AXLE = 6
# per-axle outputs
(O_ENERGY, O_ENERGY_LOAD, O_PEAK_POWER, O_TIRE_WORK, O_MECH_LOSS, O_IMPACT_LOSS,
 O_STORED_START, O_STORED_END, O_BOTTOMED, O_BODY_ACCEL, O_ACTIVE_TIME, O_END_GEN_SPEED,
 O_ACTIVE_END_GEN_SPEED, O_CLIPPED, O_PEAK_GEN_SPEED, O_BUS_ENERGY, O_CLIPPED_POWER, O_CLIPPED_CUTIN) = range(18)
N_OUT = 18
OUTPUT_NAMES = ("energy_j", "energy_load_j", "peak_power_w", "tire_work_j", "mechanical_loss_j",
                "impact_loss_j", "stored_start_j", "stored_end_j", "bottomed_out",
                "body_peak_accel_mps2", "active_time_s", "end_generator_speed_mps",
                "active_end_generator_speed_mps", "chopper_energy_j", "peak_generator_speed_mps",
                "bus_energy_j", "clipped_power_j", "clipped_cutin_j")
OUTPUT_UNITS = ("J", "J", "W", "J", "J", "J", "J", "J", "", "m/s^2", "s", "m/s", "m/s", "J", "m/s", "J", "J", "J")


__all__ = [n for n in dir() if n.isupper() and not n.startswith("_")]


def design_params(design) -> np.ndarray:
    """A :class:`~sbeh_yield.inputs.design.Design` as the kernel's parameter vector (the ``D_*`` indices)."""
    p = np.zeros(N_DESIGN)
    p[D_MB] = design.cover_mass_kg
    p[D_KB] = design.spring_stiffness_n_per_m
    p[D_FP] = design.preload_n
    p[D_X] = design.stroke_m
    p[D_ME] = design.equivalent_mass_kg
    p[D_CE] = design.electrical_damping_ns_per_m
    p[D_CM] = design.mechanical_damping_ns_per_m
    p[D_L1] = design.ramp_length_m
    p[D_L2] = design.top_length_m
    p[D_H] = design.height_m
    p[D_LOAD] = design.load_share
    p[D_W_SPEED] = design.rated_speed_mps
    p[D_W_VOLTAGE] = design.voltage_limit_speed_mps
    p[D_W_CURRENT] = design.current_limit_speed_mps
    p[D_P_MAX] = design.converter_max_power_w
    p[D_CE_CLAMP] = design.clamp_damping_ns_per_m
    p[D_W_CUTIN] = design.cut_in_speed_mps
    return p
