"""A trace that ``sbeh-yield crossing --trace`` writes is a calibration input as it is, and a
noise-free one gives back the design that made it: every fittable parameter, alone and in
combinations, within 1 % and inside its 95 % interval (issue 22)."""

import contextlib
import io

import numpy as np
import pandas as pd
import pytest
import tomli_w

from sbeh_yield.cli.main import main
from sbeh_yield.harvest.axles import crossing_trace
from sbeh_yield.inputs.design import design_path, load_design
from sbeh_yield.inputs.measured_trace import SIGNAL_UNITS, read_trace
from sbeh_yield.inputs.tomlio import load_toml
from sbeh_yield.paths import data_dir
from sbeh_yield.studies import calibrate as cal
from sbeh_yield.inputs.measured_trace import model_signals

#: A truth per parameter, away from the paper prototype's value (the fit starts there).
TRUTH = {"mechanical_damping_ratio": 0.15, "load_resistance_ohm": 7.0, "internal_resistance_ohm": 1.5,
         "preload_n": 1800.0, "spring_stiffness_n_per_m": 100000.0, "cover_mass_kg": 120.0, "stroke_m": 0.045,
         "gear_ratio": 40.0, "generator_inertia_kg_m2": 1.2e-4, "flywheel_inertia_kg_m2": 2e-5,
         "torque_constant_nm_per_a": 0.03, "voltage_constant_v_s_per_rad": 0.03, "generator_constant": 0.03}
COMBINATIONS = [("mechanical_damping_ratio", "load_resistance_ohm"), ("preload_n", "spring_stiffness_n_per_m"),
                ("internal_resistance_ohm", "load_resistance_ohm"), ("cover_mass_kg", "generator_inertia_kg_m2"),
                ("gear_ratio", "mechanical_damping_ratio"),
                ("mechanical_damping_ratio", "load_resistance_ohm", "preload_n", "spring_stiffness_n_per_m")]


def design_file(tmp_path, values: dict, base: str = "paper-prototype") -> str:
    """A copy of a design file (default the paper prototype's) with ``values`` changed (parameter names)."""
    raw = load_toml(design_path(base))
    for name, value in values.items():
        for key in cal.PARAMETERS[name].toml_keys:
            section, item = key.split(".")
            raw[section][item] = value
    path = tmp_path / "truth.toml"
    path.write_text(tomli_w.dumps(raw))
    return str(path)


def crossing_file(tmp_path, design: str, speed_kmh=5, load_kg=1727, drive="mmr", tire=None) -> str:
    """``sbeh-yield crossing --trace`` of ``design``, as the product writes it."""
    path = tmp_path / "crossing.parquet"
    argv = ["crossing", "--speed-kmh", str(speed_kmh), "--axle-load-kg", str(load_kg), "--design", design,
            "--drive", drive, "--trace", str(path)] + (["--tire", tire] if tire else [])
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(argv) == 0
    return str(path)


def assert_recovered(result, truth: dict):
    fit = result.fit.set_index("parameter")
    for name, value in truth.items():
        row = fit.loc[name]
        assert row["value"] == pytest.approx(value, rel=0.01), (name, row["value"], value)
        assert row["ci_low"] <= value <= row["ci_high"], (name, row["ci_low"], value, row["ci_high"])


@pytest.mark.parametrize("names", [(n,) for n in TRUTH] + COMBINATIONS, ids=lambda n: "+".join(n))
def test_noise_free_crossing_trace_gives_back_the_design(tmp_path, names):
    truth = {n: TRUTH[n] for n in names}
    trace = read_trace(crossing_file(tmp_path, design_file(tmp_path, truth)))
    result = cal.calibrate(trace, "paper-prototype", list(names), 5 / 3.6, cal.axle_for_load("paper-sedan", 1727.0),
                           starts=1)
    assert_recovered(result, truth)


@pytest.mark.parametrize("speed_kmh,load_kg,tire", [(2, 1727, None), (10, 1727, None), (20, 1000, None),
                                                    (5, 1727, "enveloping")])
def test_other_crossings_give_back_the_design(tmp_path, speed_kmh, load_kg, tire):
    truth = {"load_resistance_ohm": 7.0, "preload_n": 1800.0}
    path = crossing_file(tmp_path, design_file(tmp_path, truth), speed_kmh=speed_kmh, load_kg=load_kg, tire=tire)
    result = cal.calibrate(read_trace(path), "paper-prototype", list(truth), speed_kmh / 3.6,
                           cal.axle_for_load("paper-sedan", float(load_kg), tire=tire), starts=1)
    assert_recovered(result, truth)


@pytest.mark.parametrize("as_csv", [False, True])
def test_the_issue_case_power_alone_returns_the_damping_that_made_it(tmp_path, capsys, as_csv):
    """Issue 22: damping ratio 0.15 at 5 km/h, axle load 1727 kg, fitted from power_w alone
    (it came back 0.134, 0.124-0.145, with the load's power read as the generator's)."""
    design = design_file(tmp_path, {"mechanical_damping_ratio": 0.15})
    trace = crossing_file(tmp_path, design)
    argv = ["calibrate", trace, "--signals", "power_w"]
    if as_csv:  # the generator's power copied out of the crossing trace, as the issue did
        argv[1] = str(tmp_path / "power.csv")
        pd.read_parquet(trace)[["time_s", "power_w"]].to_csv(argv[1], index=False)
        argv = argv[:2]
    out = tmp_path / "out"
    assert main(argv + ["--design", design, "--fit", "mechanical_damping_ratio", "--speed-kmh", "5",
                        "--axle-load-kg", "1727", "--out", str(out)]) == 0
    capsys.readouterr()
    row = pd.read_csv(out / "calibration.csv").set_index("parameter").loc["mechanical_damping_ratio"]
    assert row["value"] == pytest.approx(0.15, rel=0.01)
    assert row["ci_low"] <= 0.15 <= row["ci_high"]


@pytest.mark.parametrize("drive", ["mmr", "rigid"])
def test_crossing_trace_signals_are_the_calibration_model(tmp_path, drive):
    """The crossing trace's signal columns are what the calibration's model computes, column by column."""
    written = pd.read_parquet(crossing_file(tmp_path, "paper-prototype", drive=drive))
    model = cal.model_trace(load_design(), cal.axle_for_load("paper-sedan", 1727.0), 5 / 3.6, drive,
                            list(SIGNAL_UNITS))
    assert set(SIGNAL_UNITS) <= set(written.columns)
    for signal in SIGNAL_UNITS:
        np.testing.assert_allclose(written[signal], model[signal], rtol=1e-12, atol=1e-12, err_msg=signal)
    # and the generator's electrical power is the kernel's own power_w, whose peak (inside a step,
    # or just before an impact halts the rigid generator) is peak_power_w
    results, trace = crossing_trace(load_design(), cal.axle_for_load("paper-sedan", 1727.0), 5 / 3.6, drive)
    np.testing.assert_array_equal(written["power_w"], trace["power_w"])
    assert 0.95 * results["peak_power_w"] < written["power_w"].max() <= results["peak_power_w"]


@pytest.mark.parametrize("tire", [None, "point", "enveloping"])
def test_both_commands_build_the_same_axle(tire):
    from sbeh_yield.cli import crossing
    from sbeh_yield.studies import validation

    # one builder for crossing, calibrate and validate (harvest.axles.axle_for_load)
    import inspect

    assert "axle_for_load(args.axle, args.axle_load_kg" in inspect.getsource(crossing.run)
    assert validation.axle_for_load is cal.axle_for_load
    for name in sorted(p.stem for p in (data_dir() / "vehicles").glob("*.toml")):
        axle = cal.axle_for_load(name, None, tire=tire)
        assert (axle["contact_length_m"] == 0.0) == (tire == "point" or (tire is None and axle["contact_length_m"] == 0.0))


@pytest.mark.parametrize("name,tire", [("generator_inertia_kg_m2", None), ("generator_inertia_kg_m2", "enveloping"),
                                       ("mechanical_damping_ratio", None)])
def test_rigid_drive_jumps_do_not_stall_the_fit(tmp_path, name, tire):
    """The rigid drive's power and current drop to 0 when the cover hits a stop: point samples of
    the model move in steps with the parameters there. The fit explores on each sample's mean
    over its step and polishes through shrinking windows; from the prototype's inertia the fit
    stalled 22 % off with point samples throughout. The interval carries the sampling resolution
    at the jumps (the last window's shift)."""
    truth = {name: TRUTH[name]}
    path = crossing_file(tmp_path, design_file(tmp_path, truth), drive="rigid", tire=tire)
    result = cal.calibrate(read_trace(path), "paper-prototype", list(truth), 5 / 3.6,
                           cal.axle_for_load("paper-sedan", 1727.0, tire=tire), "rigid", starts=1)
    assert_recovered(result, truth)


@pytest.mark.parametrize("speed_kmh", [5, 20])
def test_signals_of_a_rated_chain_follow_the_clamp(speed_kmh):
    """deployed-urban's brake chopper holds the bus above 0.98 m/s of generator speed: there the
    load voltage stays at the held voltage, the current is (E - U) / R_i, and still P = E I and
    the load's power integrates to the kernel's bus energy."""
    from scipy.integrate import trapezoid

    design = load_design("deployed-urban")
    results, trace = crossing_trace(design, cal.axle_for_load("paper-sedan", 1727.0), speed_kmh / 3.6, "mmr",
                                    tail_s=4.0)
    signals = model_signals(trace, design, "mmr")
    g = trace["generator_speed_mps"].to_numpy()
    assert g.max() > 1.2 * design.brake_speed_mps  # the clamp is reached
    emf = design.voltage_constant_v_s_per_rad * design.gear_ratio / design.pinion_radius_m * g
    np.testing.assert_allclose(signals["power_w"], emf * signals["current_a"], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(signals["voltage_v"], emf - signals["current_a"] * design.internal_resistance_ohm,
                               rtol=1e-9, atol=1e-9)
    assert signals["voltage_v"].max() == pytest.approx(design.held_bus_voltage_v)
    t = trace["time_s"].to_numpy()
    assert trapezoid(signals["load_power_w"], t) == pytest.approx(results["bus_energy_j"], rel=5e-3)


@pytest.mark.parametrize("truth", [{"mechanical_damping_ratio": 0.15}, {"internal_resistance_ohm": 0.25},
                                   {"generator_constant": 0.09}], ids=lambda t: next(iter(t)))
def test_a_rated_chain_gives_back_the_design(tmp_path, truth):
    """deployed-urban at 10 km/h: the bus is clamped for much of the crossing."""
    path = crossing_file(tmp_path, design_file(tmp_path, truth, "deployed-urban"), speed_kmh=10)
    result = cal.calibrate(read_trace(path), "deployed-urban", list(truth), 10 / 3.6,
                           cal.axle_for_load("paper-sedan", 1727.0), starts=1)
    assert_recovered(result, truth)
