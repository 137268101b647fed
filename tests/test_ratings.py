"""Generator and converter ratings (docs/physics.md, Ratings): clipping, the flag, the ledger, budgets."""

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
from sbeh_yield.harvest.axles import harvest, ledger_residual
from sbeh_yield.inputs.design import load_design
from sbeh_yield.paths import data_dir
from test_kernel_physics import AXLES, kernel_streams

DESIGN = load_design("paper-prototype")
UNLIMITED = replace(DESIGN, generator_max_speed_rpm=math.inf, converter_max_voltage_v=math.inf,
                    converter_max_current_a=math.inf, converter_max_power_w=math.inf)


def test_paper_design_ratings_as_cover_speeds():
    d = DESIGN
    assert d.generator_max_speed_rpm == 10000.0 and d.converter_max_power_w == 440.0
    # 10,000 rpm through a 50:1 gearbox on a 25.4 mm pinion
    assert d.rated_speed_mps == pytest.approx(10000 * 2 * math.pi / 60 * 0.0254 / 50, rel=1e-12)
    # at the voltage limit the load's voltage R_e I is 75 V
    i = d.current_per_speed_a_s_per_m * d.voltage_limit_speed_mps
    assert d.load_resistance_ohm * i == pytest.approx(75.0, rel=1e-12)
    assert d.current_per_speed_a_s_per_m * d.current_limit_speed_mps == pytest.approx(15.0, rel=1e-12)
    # the load's share of C_e w^2 is R_e I^2
    w = 0.7
    assert d.load_share * d.electrical_damping_ns_per_m * w * w == pytest.approx(
        d.load_resistance_ohm * (d.current_per_speed_a_s_per_m * w) ** 2, rel=1e-12)


def _axles(kmh_list, model="truck-drive", load=11000.0):
    return pd.DataFrame({"bump_id": [f"b{i}" for i in range(len(kmh_list))], "time_s": 0.0,
                         "speed_mps": np.array(kmh_list) / 3.6, "axle_model": model, "axle_load_kg": load})


def test_without_ratings_nothing_is_clipped_and_the_load_gets_its_share():
    out = harvest(_axles([5, 20, 45]), UNLIMITED)
    assert (out["clipped_energy_j"] <= 1e-12 * out["energy_j"]).all() and not out["over_rating"].any()
    np.testing.assert_allclose(out["energy_load_j"], out["energy_j"] * DESIGN.load_share, rtol=1e-9)


def test_a_heavy_fast_axle_is_clipped_and_flagged_and_the_rest_is_unchanged():
    free = harvest(_axles([5, 20, 45]), UNLIMITED)
    rated = harvest(_axles([5, 20, 45]), DESIGN)
    # the ratings do not change the dynamics (the brake resistor keeps the generator loaded)
    np.testing.assert_allclose(rated["energy_j"], free["energy_j"], rtol=1e-12)
    np.testing.assert_allclose(rated["tire_work_j"], free["tire_work_j"], rtol=1e-12)
    assert rated["over_rating"].all()
    assert (rated["clipped_energy_j"] > 0).all()
    share = rated["energy_j"] * DESIGN.load_share
    np.testing.assert_allclose(rated["energy_load_j"] + rated["clipped_energy_j"], share, rtol=1e-9)
    # the converter never takes more than its power rating for as long as the axle is active
    assert (rated["energy_load_j"] <= DESIGN.converter_max_power_w * (rated["active_time_s"] + 60.0)).all()
    for _, row in rated.iterrows():
        assert abs(ledger_residual(row)) < 5e-3 * row["tire_work_j"]


def test_raising_the_power_rating_clips_less():
    no_cutoff = replace(DESIGN, converter_max_voltage_v=math.inf)   # the power rating binds alone
    clipped = [harvest(_axles([20]), replace(no_cutoff, converter_max_power_w=p))["clipped_energy_j"].iloc[0]
               for p in (200.0, 440.0, 1000.0, 5000.0)]
    assert all(a > b for a, b in zip(clipped, clipped[1:]))
    # above the voltage limit (536 W at 75 V on 10.5 ohm) a higher power rating changes nothing
    with_cutoff = [harvest(_axles([20]), replace(DESIGN, converter_max_power_w=p))["clipped_energy_j"].iloc[0]
                   for p in (1000.0, 5000.0)]
    assert with_cutoff[0] == pytest.approx(with_cutoff[1], rel=1e-6) and with_cutoff[0] > clipped[2]


def test_over_rating_is_the_peak_generator_speed_against_the_lowest_limit():
    (slow,), (fast,) = [kernel_streams([(DESIGN.kernel_params(), "mmr", [(0.0, kmh / 3.6, AXLES["car"])])])[0]
                        for kmh in (2.0, 40.0)]
    for row in (slow, fast):
        g_peak = math.sqrt(row["peak_power_w"] / DESIGN.electrical_damping_ns_per_m)
        assert bool(row["over_rating"]) == (g_peak > DESIGN.rated_speed_mps)
    assert not slow["over_rating"] and fast["over_rating"]


@pytest.mark.parametrize("w1,dt", [(2.0, math.inf), (1.15, 0.3), (0.9, 2.0), (1.3, 0.01)])
def test_closed_form_coasting_energy_equals_quadrature(w1, dt):
    """The kernel's piecewise closed form of the coasting converter energy against the
    reference's quadrature over time, across the voltage, power and current kinks."""
    for design in (DESIGN, replace(DESIGN, converter_max_current_a=6.0, converter_max_power_w=300.0)):
        hv = ref.Harvester.from_design(design, "mmr")
        run = ref.AxleRun(hv, None, 1.0, 0.0)
        c = np.zeros(K.N_CONST)
        K._constants(design.kernel_params(), np.array([1000.0, 100.0, 1e5, 1e4, 1e6, 0.0]), 1.0, c)
        tau = design.equivalent_mass_kg / hv.Cb
        w2 = 0.0 if math.isinf(dt) else w1 * math.exp(-dt / tau)
        got = K._converter_energy_coasting(w1, w2, tau, c)
        assert got == pytest.approx(run.converter_energy_coasting(w1, dt), rel=1e-7, abs=1e-9)


def test_budgets_carry_the_clipped_energy():
    axles = pd.DataFrame({"bump_id": "b1", "vehicle_id": ["v1", "v1", "v2"], "class_key": "bus",
                          "time_s": [10.0, 11.0, 4000.0], "energy_j": [3600.0, 7200.0, 3600.0],
                          "energy_load_j": [3000.0, 6000.0, 3000.0], "clipped_energy_j": [0.0, 720.0, 360.0]})
    hourly = hourly_budget(axles, 0.0, 7200.0, 0.9)
    assert hourly["clipped_energy_wh"].tolist() == pytest.approx([0.2, 0.1])
    daily = daily_budget(axles, 0.0, 7200.0, 0.9)
    assert daily["clipped_energy_wh"].iloc[0] == pytest.approx(0.3)
    # a table without the column (results without ratings) clips nothing
    assert (daily_budget(axles.drop(columns="clipped_energy_j"), 0.0, 7200.0, 0.9)["clipped_energy_wh"] == 0).all()


def test_bad_rating_is_a_one_line_error_naming_file_and_field(tmp_path):
    text = (data_dir() / "designs" / "paper-prototype.toml").read_text()
    path = tmp_path / "d.toml"
    path.write_text(text.replace("converter_max_power_w = 440.0", "converter_max_power_w = -1.0"))
    with pytest.raises(InputError) as err:
        load_design(path)
    assert "converter_max_power_w" in str(err.value) and str(path) in str(err.value)
    path.write_text(text.replace("[ratings]", "[ratingz]"))
    with pytest.raises(InputError):
        load_design(path)
