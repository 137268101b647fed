"""Regressions found by sweeping the kernel densely: grazing re-impacts and a tire that never left.

Each case once gave an isolated spike in energy against speed (a cover that passed through its
lower stop after a release and immediate re-impact inside one step; an event that ended a step
exactly on the bump's end so the tire was never let go).
"""

import numpy as np
import pytest

from sbeh_yield.harvest import kernel as k
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.vehicles import load_axle_model
from sbeh_yield.harvest.layout import design_params

DESIGN = load_design("paper-prototype")


def _axle(model, sprung_kg):
    m = load_axle_model(model)
    return np.array([sprung_kg, m.unsprung_mass_kg, m.suspension_stiffness_n_per_m,
                     m.suspension_damping_ns_per_m, m.tire_stiffness_n_per_m, 0.0])  # point follower


@pytest.mark.parametrize("sprung_kg", [303.0, 800.0, 1058.0])
@pytest.mark.parametrize("mmr", [True, False])
def test_energy_is_smooth_in_speed(sprung_kg, mmr):
    speeds = np.linspace(2.0, 8.0, 61) / 3.6
    ap = np.tile(_axle("car-front", sprung_kg), (len(speeds), 1))
    out = k.fresh_crossings(design_params(DESIGN), mmr, speeds, ap, np.zeros(len(speeds)), 0.3)
    e = out[:, k.O_ENERGY]
    bumpiness = np.abs(e[1:-1] - 0.5 * (e[:-2] + e[2:])) / e[1:-1]
    assert bumpiness.max() < 0.05, (speeds[1:-1][np.argmax(bumpiness)] * 3.6, e)
    assert (out[:, k.O_ACTIVE_TIME] < 2.0).all()  # every crossing ends: no axle stuck on the bump


@pytest.mark.parametrize("kmh", [3.9, 4.875, 5.0, 12.0, 30.0])
def test_cover_stays_between_its_stops(kmh):
    for sprung in (303.0, 1058.0):
        _, tr = k.trace_stream(design_params(DESIGN), True, np.zeros(1), np.array([kmh / 3.6]),
                               _axle("car-front", sprung)[None, :], 0.3, 20000)
        assert tr[:, k.T_XB].min() >= -1e-9
        assert tr[:, k.T_XB].max() <= DESIGN.stroke_m + 1e-9


def test_cover_grazing_its_stop_as_the_tire_lifts_off():
    """A car's rear axle from a real campus stream: the cover reaches its lower stop (with no
    speed to spare) just as the tire lifts off. The step's interpolant put the lift-off first,
    and the cover went 29 um through its stop without an impact (1.2 % energy error); the redo
    to the lift-off now sees the stop come first."""
    times = np.array([0.0, 1.5293514278091583])
    speeds = np.array([2.526319, 1.520093])
    ap = np.array([[794.5335442224546, 120.0, 32000.0, 2000.0, 380000.0, 0.0],     # point followers
                   [580.7936396082841, 100.0, 30000.0, 2000.0, 380000.0, 0.0]])
    coarse, tr = k.trace_stream(design_params(DESIGN), True, times, speeds, ap, 0.3, 20000)
    fine, _ = k.trace_stream(design_params(DESIGN), True, times, speeds, ap, 0.02, 200000)
    assert fine[1, k.O_BOTTOMED] == 1.0 and coarse[1, k.O_BOTTOMED] == 1.0
    assert tr[:, k.T_XB].max() <= DESIGN.stroke_m + 1e-12
    assert coarse[1, k.O_ENERGY] == pytest.approx(fine[1, k.O_ENERGY], rel=1e-3)
