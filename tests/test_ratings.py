"""The rated chain (docs/physics.md, Rated chain): the brake chopper that holds the bus at the first
of the generator's speed limit and the converter's voltage limit, the converter that takes up to
its current and power ratings above its start-up voltage; the kernel against the reference, the
ledger, the per-limit split, the budgets and bad input."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

import reference as ref
from sbeh_yield.budgets.energy import daily_budget, hourly_budget
from sbeh_yield.errors import InputError
from sbeh_yield.harvest import kernel as K
from sbeh_yield.harvest.axles import AXLE_PARAM_COLUMNS, CLIPPED_COLUMNS, harvest, ledger_residual, model_params
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.vehicles import load_axle_model
from sbeh_yield.paths import data_dir
from sbeh_yield.harvest.layout import design_params
from test_kernel_physics import axle_row

DEPLOYED = load_design("deployed-urban")
UNRATED = replace(DEPLOYED, generator_max_speed_rpm=math.inf, generator_max_current_a=math.inf,
                  converter_max_voltage_v=math.inf, converter_min_voltage_v=0.0, converter_max_current_a=math.inf,
                  converter_max_power_w=math.inf, clamp_voltage_v=math.inf)
#: the same chain with the bus clamped by the converter's voltage (the speed limit lifted), and a
#: converter whose input current binds before its power
VOLTAGE_CLAMP = replace(DEPLOYED, clamp_voltage_v=40.0, generator_max_speed_rpm=math.inf)
CURRENT_CAP = replace(DEPLOYED, converter_max_current_a=8.0, converter_max_power_w=math.inf)
CHAINS = {"deployed": DEPLOYED, "voltage-clamp": VOLTAGE_CLAMP, "current-cap": CURRENT_CAP}
COMPARED = ("energy_j", "bus_energy_j", "energy_load_j", "chopper_energy_j", "clipped_power_j", "clipped_cutin_j",
            "tire_work_j", "peak_generator_speed_mps")


def _axle(model: str, load_kg: float, tire: str) -> dict:
    params = model_params(load_axle_model(model), [load_kg], tire)[0]
    axle = {c: float(params[j]) for j, c in enumerate(AXLE_PARAM_COLUMNS)}
    axle["contact_length_m"] = float(params[-1])
    return axle


def _kernel(design, drive, arrivals) -> list[dict]:
    out = K.simulate_streams(np.array([0, len(arrivals)]), design_params(design)[None, :], np.array([drive == "mmr"]),
                             np.array([a[0] for a in arrivals]), np.array([a[1] for a in arrivals]),
                             np.array([axle_row(a[2]) for a in arrivals]), 0.3)
    return [dict(zip(K.OUTPUT_NAMES, row)) for row in out]


def _cases():
    cases = {}
    for name in CHAINS:
        for drive in ("mmr", "rigid"):
            for tire in ("point", "enveloping"):
                for model, load in (("car-front", 800.0), ("truck-drive", 9000.0)):
                    for kmh in (5.0, 20.0):
                        cases[f"{name}-{drive}-{tire}-{model}-{kmh:g}"] = (name, drive, [(0.0, kmh / 3.6,
                                                                                          _axle(model, load, tire))])
                # a tandem 1.3 m apart: the generator still spinning and the bus still clamped
                v = 10.0 / 3.6
                truck = _axle("truck-drive", 9000.0, tire)
                cases[f"{name}-{drive}-{tire}-tandem"] = (name, drive, [(0.0, v, truck), (1.3 / v, v, truck)])
    return cases


CASES = _cases()


@pytest.mark.parametrize("case", list(CASES))
def test_kernel_matches_reference_on_rated_chains(case):
    """Every energy of the chain within 0.5 % (of itself, or 0.1 % of the tire work), the same peak speed."""
    name, drive, arrivals = CASES[case]
    design = CHAINS[name]
    kernel = _kernel(design, drive, arrivals)
    for i, (k, r) in enumerate(zip(kernel, ref.reference_stream(design, drive, arrivals))):
        scale = 1e-3 * max(r["tire_work_j"], 1.0)
        for col in COMPARED:
            assert abs(k[col] - r[col]) <= 0.005 * abs(r[col]) + scale, (case, i, col, k[col], r[col])
        assert abs(ledger_residual(k)) <= 0.005 * max(abs(k["tire_work_j"]) + k["stored_start_j"], 1e-3), (case, i)


def test_the_grid_exercises_every_limit():
    """The cases above really reach the clamp (both causes), the current and power caps and the cut-in."""
    seen = {"power": 0.0, "cutin": 0.0, "current": 0.0, "clamp": 0}
    for case, (name, drive, arrivals) in CASES.items():
        design = CHAINS[name]
        for k in _kernel(design, drive, arrivals):
            seen["power"] += k["clipped_power_j"]
            seen["cutin"] += k["clipped_cutin_j"]
            seen["current"] += k["chopper_energy_j"] - k["clipped_power_j"] - k["clipped_cutin_j"]
            seen["clamp"] += k["peak_generator_speed_mps"] > design.brake_speed_mps
    assert all(v > 0 for v in seen.values()), seen
    assert DEPLOYED.brake_limit == "speed" and VOLTAGE_CLAMP.brake_limit == "voltage"


def test_below_the_clamp_the_dynamics_are_the_load_lines():
    """An axle that never spins the generator up to the clamp's speed moves exactly as on a plain
    resistor: the chain changes only where the energy goes (the cut-in and the caps)."""
    axles = pd.DataFrame({"bump_id": ["a", "b"], "time_s": 0.0, "speed_mps": [1.0, 1.4],
                          "axle_model": "motorcycle-front", "axle_load_kg": 90.0})
    rated, plain = harvest(axles, DEPLOYED), harvest(axles, UNRATED)
    assert (rated["peak_generator_speed_mps"] < DEPLOYED.brake_speed_mps).all()
    for col in ("energy_j", "tire_work_j", "mechanical_loss_j", "impact_loss_j", "peak_power_w"):
        np.testing.assert_array_equal(rated[col].to_numpy(), plain[col].to_numpy())
    np.testing.assert_allclose(rated["bus_energy_j"], plain["energy_j"] * DEPLOYED.load_share, rtol=1e-12)
    np.testing.assert_allclose(rated["energy_load_j"] + rated["clipped_energy_j"], rated["bus_energy_j"], rtol=1e-9)


def test_both_limits_are_treated_alike():
    """A clamp set by the converter's voltage and one set by the generator's speed at the same
    speed brake the generator the same way; only the limit the loss is booked to differs."""
    by_speed = DEPLOYED
    held = by_speed.held_bus_voltage_v
    by_voltage = replace(by_speed, generator_max_speed_rpm=math.inf, clamp_voltage_v=held)
    assert by_voltage.brake_speed_mps == pytest.approx(by_speed.brake_speed_mps, rel=1e-12)
    axles = pd.DataFrame({"bump_id": ["a", "b", "c"], "time_s": 0.0, "speed_mps": np.array([5.0, 10.0, 20.0]) / 3.6,
                          "axle_model": "bus-rear", "axle_load_kg": 9000.0})
    s, v = harvest(axles, by_speed), harvest(axles, by_voltage)
    for col in ("energy_j", "bus_energy_j", "energy_load_j", "clipped_energy_j", "clipped_power_j"):
        np.testing.assert_allclose(s[col], v[col], rtol=1e-9, atol=1e-9)
    assert (s["clipped_speed_j"] > 0).all() and (v["clipped_speed_j"] == 0).all()
    # the clamp's cost moves from the speed to the voltage column
    np.testing.assert_allclose(v["clipped_voltage_j"], s["clipped_speed_j"], rtol=1e-9)
    np.testing.assert_allclose(v["clipped_cutin_j"], s["clipped_cutin_j"], rtol=1e-9, atol=1e-9)


def test_a_heavy_axle_delivers_more_with_its_load_until_the_converter_holds_it():
    """Issue 22: the converter's energy grows with the axle's load while the converter is below
    its rating (a bus axle at 5 km/h, up to 4 t); once its power rating holds the pulse (20 km/h)
    it is set by the rating, not by a cut-off: a larger converter takes more of every axle."""
    loads = np.array([1100.0, 1800.0, 2500.0, 4000.0, 6500.0, 9000.0])

    def converter_energy(kmh, p_max):
        axles = pd.DataFrame({"bump_id": [f"b{i}" for i in range(len(loads))], "time_s": 0.0, "speed_mps": kmh / 3.6,
                              "axle_model": "bus-rear", "axle_load_kg": loads})
        return harvest(axles, replace(DEPLOYED, converter_max_power_w=p_max))

    slow = converter_energy(5.0, math.inf)
    assert (slow["clipped_power_j"] == 0).all()
    assert (np.diff(slow["energy_load_j"].to_numpy()[:4]) > 0).all(), slow["energy_load_j"].tolist()
    held = converter_energy(20.0, 700.0)
    assert (held["clipped_power_j"] > 0.5 * held["bus_energy_j"]).all()          # the rating holds every pulse
    larger = converter_energy(20.0, 2800.0)
    ratio = larger["energy_load_j"].to_numpy() / held["energy_load_j"].to_numpy()
    assert (ratio > 2.0).all(), ratio


def test_the_waterfall_closes():
    """Generator energy = winding loss on the load line + what the limits cost + the converter's
    energy, axle by axle (the per-limit columns sum to clipped_energy_j)."""
    axles = pd.DataFrame({"bump_id": "b", "time_s": np.arange(12) * 0.9, "speed_mps": np.linspace(1.0, 7.0, 12),
                          "axle_model": ["car-front", "truck-drive", "bus-front", "motorcycle-front"] * 3,
                          "axle_load_kg": [800.0, 9000.0, 6000.0, 130.0] * 3})
    for design in CHAINS.values():
        out = harvest(axles, design)
        s = design.load_share
        winding_line = out["bus_energy_j"] * (1.0 - s) / s
        np.testing.assert_allclose(winding_line + out["clipped_energy_j"] + out["energy_load_j"], out["energy_j"],
                                   rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(out[list(CLIPPED_COLUMNS)].sum(axis=1), out["clipped_energy_j"], rtol=1e-12,
                                   atol=1e-12)
        assert (out[list(CLIPPED_COLUMNS)] >= 0).all().all()


def test_over_rating_flags_speed_and_current_past_the_brake():
    axles = pd.DataFrame({"bump_id": ["slow", "fast"], "time_s": 0.0, "speed_mps": [1.0, 20.0 / 3.6],
                          "axle_model": ["motorcycle-front", "truck-drive"], "axle_load_kg": [90.0, 9000.0]})
    out = harvest(axles, DEPLOYED)
    assert out["over_rating"].tolist() == [False, True]
    g = out["peak_generator_speed_mps"].to_numpy()
    assert g[1] > DEPLOYED.rated_speed_mps
    # the current: the load line's below the clamp, the held bus's above it
    assert DEPLOYED.generator_current_a(0.5) == pytest.approx(0.5 * DEPLOYED.current_per_speed_a_s_per_m)
    i_fast = DEPLOYED.generator_current_a(g[1])
    emf = DEPLOYED.voltage_constant_v_s_per_rad * DEPLOYED.gear_ratio / DEPLOYED.pinion_radius_m * g[1]
    assert i_fast == pytest.approx((emf - DEPLOYED.held_bus_voltage_v) / DEPLOYED.internal_resistance_ohm)


@pytest.mark.parametrize("w1,dt", [(0.95, math.inf), (0.9, 0.3), (0.6, 2.0), (0.35, 0.01)])
def test_closed_form_coasting_chain_equals_quadrature(w1, dt):
    """The kernel's piecewise closed form of the coasting generator's chain against the
    reference's quadrature over time, across the cut-in, current and power kinks."""
    for design in (DEPLOYED, replace(DEPLOYED, converter_max_current_a=6.0, converter_max_power_w=300.0)):
        hv = ref.Harvester.from_design(design, "mmr")
        run = ref.AxleRun(hv, None, 1.0, 0.0)
        c = np.zeros(K.N_CONST)
        K._constants(design_params(design), np.array([1000.0, 100.0, 1e5, 1e4, 1e6, 0.0]), 1.0, c)
        tau = design.equivalent_mass_kg / hv.Cb
        w2 = 0.0 if math.isinf(dt) else w1 * math.exp(-dt / tau)
        clip, power, cutin = K._coast_chain(w1, w2, tau, c)
        bus = 0.5 * design.equivalent_mass_kg * (w1 ** 2 - w2 ** 2) * hv.Ce / hv.Cb * hv.load_share
        conv = run.converter_energy_coasting(w1, dt)
        assert clip == pytest.approx(bus - conv, rel=1e-7, abs=1e-9)
        assert power == pytest.approx(run.converter_energy_coasting(w1, dt, of=lambda g: hv.clipped_at_power(g, False)),
                                      rel=1e-7, abs=1e-9)
        assert cutin == pytest.approx(run.converter_energy_coasting(w1, dt, of=lambda g: hv.clipped_at_cutin(g, False)),
                                      rel=1e-7, abs=1e-9)


def test_budgets_carry_the_clipped_energy_by_limit():
    axles = pd.DataFrame({"bump_id": "b1", "vehicle_id": ["v1", "v1", "v2"], "class_key": "bus",
                          "time_s": [10.0, 11.0, 4000.0], "energy_j": [3600.0, 7200.0, 3600.0],
                          "energy_load_j": [3000.0, 6000.0, 3000.0], "clipped_energy_j": [0.0, 720.0, 360.0],
                          "clipped_speed_j": [0.0, 360.0, 0.0], "clipped_voltage_j": 0.0, "clipped_cutin_j": 0.0,
                          "clipped_current_j": 0.0, "clipped_power_j": [0.0, 360.0, 360.0]})
    hourly = hourly_budget(axles, 0.0, 7200.0, 0.9)
    assert hourly["clipped_energy_wh"].tolist() == pytest.approx([0.2, 0.1])
    daily = daily_budget(axles, 0.0, 7200.0, 0.9)
    assert daily["clipped_energy_wh"].iloc[0] == pytest.approx(0.3)
    assert daily["clipped_speed_wh"].iloc[0] == pytest.approx(0.1)
    assert daily["clipped_power_wh"].iloc[0] == pytest.approx(0.2)
    # a table without the columns (results without ratings) clips nothing
    plain = daily_budget(axles.drop(columns=["clipped_energy_j", *CLIPPED_COLUMNS]), 0.0, 7200.0, 0.9)
    assert (plain["clipped_energy_wh"] == 0).all() and (plain["clipped_power_wh"] == 0).all()


@pytest.mark.parametrize("edit,field", [
    ("converter_max_power_w = 1200.0", "converter_max_power_w = 0.0"),
    ("converter_max_power_w = 1200.0", "converter_max_power_w = -1.0"),
    ("converter_max_power_w = 1200.0", "converter_max_power_w = nan"),
    ("generator_max_speed_rpm = 5500.0", "generator_max_speed_rpm = 0"),
    ("converter_max_current_a = 70.0", "converter_max_current_a = inf"),
    ("clamp_voltage_v = 237.5", "clamp_voltage_v = 260.0"),
    ("converter_min_voltage_v = 18.0", "converter_min_voltage_v = 70.0"),
    ("internal_resistance_ohm = 0.365", "internal_resistance_ohm = 0.0"),
])
def test_bad_rating_is_a_one_line_error_naming_file_and_field(tmp_path, edit, field):
    text = (data_dir() / "designs" / "deployed-urban.toml").read_text()
    path = tmp_path / "d.toml"
    assert edit in text
    path.write_text(text.replace(edit, field))
    with pytest.raises(InputError) as err:
        load_design(path)
    msg = str(err.value)
    assert str(path) in msg and "\n" not in msg
    key = field.split(" =")[0]
    assert key in msg, msg


def test_an_unknown_ratings_key_is_refused(tmp_path):
    text = (data_dir() / "designs" / "deployed-urban.toml").read_text()
    path = tmp_path / "d.toml"
    path.write_text(text.replace("[ratings]", "[ratingz]"))
    with pytest.raises(InputError):
        load_design(path)
    path.write_text(text.replace("clamp_voltage_v = 237.5", "clamp_voltage = 237.5"))
    with pytest.raises(InputError, match="clamp_voltage"):
        load_design(path)
