"""The enveloping tire (docs/physics.md): kernel against the reference, ledger, limits, properties."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import reference as ref
from sbeh_yield.harvest import kernel as K
from sbeh_yield.harvest.axles import model_params
from sbeh_yield.harvest.tire import contact_length_m
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.vehicles import load_axle_model
from sbeh_yield.harvest.layout import design_params
from test_kernel_physics import (AXLES, DRIVES, SPEEDS_KMH, _check_physical, _Design, bump_stream, kernel_streams,
                                 ledger_residual)

DESIGN = load_design("paper-prototype")
# real-world tire radii for the kernel-physics axles (car sizes, a motorcycle, a truck)
RADII_M = {"motorcycle": 0.30, "paper-sedan": 0.316, "car": 0.316, "truck": 0.538}


def enveloping(a: dict, radius_m: float) -> dict:
    """The axle with the contact length of a tire of ``radius_m`` at its static load."""
    load = a["sprung_mass_kg"] + a["unsprung_mass_kg"]
    return dict(a, contact_length_m=float(contact_length_m(load, a["tire_stiffness_n_per_m"], radius_m)))


ENV = {name: enveloping(a, RADII_M[name]) for name, a in AXLES.items()}


def _cases() -> dict:
    cases = {}
    for drive in DRIVES:
        for name, a in ENV.items():
            for kmh in SPEEDS_KMH:
                cases[f"{drive}-{name}-{kmh:g}kmh"] = (drive, [(0.0, kmh / 3.6, a)])
        for kmh in (5.0, 20.0):  # a truck tandem 1.3 m apart: state carried over
            v = kmh / 3.6
            cases[f"{drive}-tandem-{kmh:g}kmh"] = (drive, [(0.0, v, ENV["truck"]), (1.3 / v, v, ENV["truck"])])
        v = 10.0 / 3.6   # two cars 0.5 s apart: the generator still spinning
        rear = 2.7 / v
        cases[f"{drive}-two-cars-10kmh"] = (drive, [(0.0, v, ENV["car"]), (rear, v, ENV["car"]),
                                                    (rear + 0.5, v, ENV["car"]), (2 * rear + 0.5, v, ENV["car"])])
    return cases


CASES = _cases()


@lru_cache(maxsize=None)
def kernel_results() -> dict:
    names = list(CASES)
    return dict(zip(names, kernel_streams([(design_params(DESIGN), *CASES[n]) for n in names])))


@lru_cache(maxsize=None)
def reference_results(name: str) -> list:
    drive, arrivals = CASES[name]
    return ref.reference_stream(DESIGN, drive, arrivals)


@pytest.mark.parametrize("name", list(CASES))
def test_kernel_matches_reference(name):
    """Electrical and converter energy and tire work within 1 %, peak power within 3 %."""
    for i, (k, r) in enumerate(zip(kernel_results()[name], reference_results(name))):
        scale = max(abs(r["tire_work_j"]), 1.0)
        where = f"{name} axle {i}: kernel {k} vs reference {r}"
        assert abs(k["energy_j"] - r["energy_j"]) <= 0.01 * r["energy_j"] + 1e-6 * scale, where
        assert abs(k["energy_load_j"] - r["energy_load_j"]) <= 0.01 * r["energy_load_j"] + 1e-6 * scale, where
        assert abs(k["tire_work_j"] - r["tire_work_j"]) <= 0.01 * abs(r["tire_work_j"]) + 1e-6, where
        assert k["peak_power_w"] == pytest.approx(r["peak_power_w"], rel=0.03, abs=1e-3), where
        assert bool(k["bottomed_out"]) == r["bottomed_out"], where
        assert k["body_peak_accel_mps2"] == pytest.approx(r["body_peak_accel_mps2"], rel=0.03), where


@pytest.mark.parametrize("name", list(CASES))
def test_ledger_closes(name):
    """tire work + stored start = electrical + mechanical + impact + stored end (0.5 % of the
    tire work) in both implementations."""
    for i, (k, r) in enumerate(zip(kernel_results()[name], reference_results(name))):
        for who, row in (("kernel", k), ("reference", r)):
            assert abs(ledger_residual(row)) <= 0.005 * max(abs(row["tire_work_j"]), 1e-3), (who, name, i, row)


def _kernel_patch_forces(t, xb, yu, a: dict, v: float):
    c = np.zeros(K.N_CONST)
    ap = np.array([a["sprung_mass_kg"], a["unsprung_mass_kg"], a["suspension_stiffness_n_per_m"],
                   a["suspension_damping_ns_per_m"], a["tire_stiffness_n_per_m"], a["contact_length_m"]])
    K._constants(design_params(DESIGN), ap, v, c)
    return K._patch_forces(t, xb, yu, c)


def test_kernel_closed_form_patch_force_equals_the_reference_integral():
    """The kernel's closed form and the reference's trapezoid on the kinks, over random states
    (patch on the road, on the ramps, the top, the cover pushed down, the wheel lifted)."""
    rng = np.random.default_rng(3)
    for name in ("car", "truck", "motorcycle"):
        a = ENV[name]
        run = ref.AxleRun(ref.Harvester.from_design(DESIGN, "mmr"), ref.Axle.from_dict(a), 2.0, 0.0)
        d0 = run.ax.d0
        for _ in range(400):
            t = rng.uniform(-0.2, 0.3)
            y = np.zeros(11)
            y[ref.XB] = rng.uniform(0.0, DESIGN.stroke_m)
            y[ref.YU] = rng.uniform(-d0, d0 + 0.1)
            expect = run.patch_forces(t, y)
            got = _kernel_patch_forces(t, y[ref.XB], y[ref.YU], a, 2.0)
            weight = (a["sprung_mass_kg"] + a["unsprung_mass_kg"]) * ref.G
            assert got[0] == pytest.approx(expect[0], abs=1e-9 * weight), (name, t, y)
            assert got[1] == pytest.approx(expect[1], abs=1e-9 * weight), (name, t, y)


def test_patch_on_the_flat_road_carries_the_weight_and_nothing_on_the_cover():
    a = ENV["car"]
    weight = (a["sprung_mass_kg"] + a["unsprung_mass_kg"]) * ref.G
    total, on_cover = _kernel_patch_forces(-1.0, 0.0, 0.0, a, 2.0)   # wheel 2 m before the bump
    assert total == pytest.approx(weight, rel=1e-12) and on_cover == 0.0


def test_patch_force_is_the_moving_average_of_the_surface():
    """All springs compressed: F = K_u (d0 - y_u + mean surface height over the patch) (the
    moving-average filter the IRI's 250 mm tire smoothing uses, ASTM E1926)."""
    a = ENV["truck"]
    run = ref.AxleRun(ref.Harvester.from_design(DESIGN, "mmr"), ref.Axle.from_dict(a), 1.0, 0.0)
    half = 0.5 * a["contact_length_m"]
    for xc, xb in ((0.0, 0.0), (0.12, 0.02), (0.2, 0.05), (0.33, 0.01)):
        u = np.linspace(xc - half, xc + half, 200001)
        surf = np.array([run.surface(x, xb)[0] for x in u])
        mean = np.trapezoid(surf, u) / (2 * half)
        total, _ = _kernel_patch_forces(xc, xb, 0.0, a, 1.0)
        assert total == pytest.approx(a["tire_stiffness_n_per_m"] * (run.ax.d0 + mean), rel=1e-6)


@pytest.mark.parametrize("drive", DRIVES)
@pytest.mark.parametrize("kmh", [5.0, 20.0])
def test_short_patch_tends_to_the_point_follower(drive, kmh):
    """The limit holds: a 2 mm patch harvests what the point follower does (within 1 %)."""
    a = AXLES["paper-sedan"]
    v = kmh / 3.6
    (point, short), = [kernel_streams([(design_params(DESIGN), drive, [(0.0, v, a)]),
                                       (design_params(DESIGN), drive, [(0.0, v, dict(a, contact_length_m=0.002))])])]
    assert short[0]["energy_j"] == pytest.approx(point[0]["energy_j"], rel=0.01)
    assert short[0]["tire_work_j"] == pytest.approx(point[0]["tire_work_j"], rel=0.01)


def test_enveloping_tire_softens_the_paper_sedan_at_low_speed():
    """What the patch changes on the paper's axle: less energy and a lower peak at 2 km/h."""
    v = 2.0 / 3.6
    (point, env), = [kernel_streams([(design_params(DESIGN), "mmr", [(0.0, v, AXLES["paper-sedan"])]),
                                     (design_params(DESIGN), "mmr", [(0.0, v, ENV["paper-sedan"])])])]
    assert 0.15 < ENV["paper-sedan"]["contact_length_m"] < 0.25
    assert env[0]["energy_j"] < 0.6 * point[0]["energy_j"]
    assert env[0]["peak_power_w"] < 0.5 * point[0]["peak_power_w"]


def test_bundled_models_take_the_default_tire_and_keep_their_contact_length():
    """Every bundled axle model, the paper's sedan included, takes the project's default tire (the
    point follower, chosen by docs/validation.md): crossing and run use the same one; with the
    enveloping tire each gets a plausible contact length at its reference load."""
    from sbeh_yield.inputs.vehicles import default_tire

    assert default_tire() == "point"
    for name in ("paper-sedan", "car-front", "bus-rear", "truck-drive", "motorcycle-front"):
        m = load_axle_model(name)
        assert m.tire == default_tire()
        length = model_params(m, [m.sprung_mass_kg + m.unsprung_mass_kg], tire="enveloping")[0, K.A_PATCH]
        assert 0.05 < length < 0.3, (name, length)
    assert model_params(load_axle_model("car-front"), [720.0], tire="point")[0, K.A_PATCH] == 0.0


@st.composite
def enveloping_stream(draw):
    """A random design and 1-3 random axles on it with random contact lengths (5-30 cm)."""
    p, drive, arrivals = draw(bump_stream())
    arrivals = [(t, v, dict(a, contact_length_m=draw(st.floats(0.05, 0.3)))) for t, v, a in arrivals]
    return p, drive, arrivals


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(enveloping_stream())
def test_kernel_physical_for_any_valid_parameters(case):
    p, drive, arrivals = case
    (rows,) = kernel_streams([(p, drive, arrivals)])
    _check_physical(rows, (drive, p.tolist(), arrivals))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
@given(enveloping_stream())
def test_kernel_matches_reference_for_random_parameters(case):
    p, drive, arrivals = case
    (rows,) = kernel_streams([(p, drive, arrivals)])
    refs = ref.reference_stream(_Design(p), drive, arrivals)
    _check_physical(refs, ("reference", drive, p.tolist(), arrivals))
    for i, (k, r) in enumerate(zip(rows, refs)):
        scale = max(abs(r["tire_work_j"]) + r["stored_start_j"], 1.0)
        assert abs(k["energy_j"] - r["energy_j"]) <= 0.01 * r["energy_j"] + 1e-6 * scale, (i, k, r, p.tolist(), drive,
                                                                                           arrivals)


def test_harvest_tire_override():
    """harvest(tire=...) overrides the axle models' own tire; explicit columns need a length."""
    import pandas as pd

    from sbeh_yield.errors import InputError
    from sbeh_yield.harvest.axles import harvest

    axles = pd.DataFrame({"bump_id": ["a", "b"], "time_s": 0.0, "speed_mps": 2.0, "axle_model": "car-front",
                          "axle_load_kg": 720.0})
    own = harvest(axles, DESIGN)
    env = harvest(axles, DESIGN, tire="enveloping")
    point = harvest(axles, DESIGN, tire="point")
    np.testing.assert_allclose(own["energy_j"], point["energy_j"], rtol=1e-12)   # the default tire
    assert (point["energy_j"] > env["energy_j"]).all()
    explicit = pd.DataFrame([dict(bump_id="a", time_s=0.0, speed_mps=2.0, **AXLES["car"])])
    with pytest.raises(InputError, match="contact_length_m"):
        harvest(explicit, DESIGN, tire="enveloping")
    with pytest.raises(InputError, match="tire"):
        harvest(axles, DESIGN, tire="brush")
