"""Exceedance: input checks, the Monte Carlo against the analytic normal, shares, sensitivity by re-harvest."""

import dataclasses
import math
import shutil

import numpy as np
import pandas as pd
import pytest
from scipy.stats import norm

from sbeh_yield.budgets import exceedance as ex
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.axles import harvest
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.paths import data_dir

from assessment_fixtures import CAMPUS, WINDOW_S, campus_window_run


def zero_uncertainty(**kw):
    base = dict(demand_pct=0.0, vehicle_mix_pct=0.0, vehicle_mass_pct=0.0, speed_pct=0.0,
                interannual_pct=0.0, traffic_randomness_pct=None, model_pct={}, samples=20000, seed=7)
    base.update(kw)
    return ex.Uncertainty(**base)


def daily_table(values_by_bump, seeds=(1, 2, 3)):
    rows = []
    for bump, values in values_by_bump.items():
        for seed, v in zip(seeds, values):
            rows.append({"seed": seed, "bump_id": bump, "day": 0, "duration_s": 86400.0,
                         "energy_delivered_wh": v, "energy_wh": v, "energy_load_wh": v})
    return pd.DataFrame(rows)


def sens_table(bumps, **elasticities):
    el = {"demand": 1.0, "heavy_vehicle_share": 0.5, "axle_load_kg": 0.7, "speed_mps": 0.6,
          "mechanical_damping_ratio": -0.8, **elasticities}
    rows = [{"bump_id": b, "parameter": p, "kind": "x", "elasticity_energy": e, "elasticity_load": e,
             "elasticity_delivered": e} for b in bumps for p, e in el.items()]
    return pd.DataFrame(rows)


# --- inputs ----------------------------------------------------------------------------------

def test_default_budget_loads_with_a_source_for_every_value():
    u = ex.load_uncertainty()
    assert u.traffic_randomness_pct is None  # measured from the seeds by default
    assert 0 < u.demand_pct < 100 and u.samples >= 1000
    assert set(u.model_pct) <= {f.name for f in dataclasses.fields(load_design())}
    assert all(k.startswith("uncertainty.") for k in u.origin)


@pytest.mark.parametrize("table, field", [
    ({"demand_pct": 120.0}, "uncertainty.demand_pct"),
    ({"speed_pct": -1}, "uncertainty.speed_pct"),
    ({"speed_pct": "10"}, "uncertainty.speed_pct"),
    ({"speeed_pct": 10}, "uncertainty.speeed_pct"),
    ({"model": {"mechanical_damping_ratio": 101}}, "uncertainty.model.mechanical_damping_ratio"),
    ({"model": {"no_such_parameter": 5}}, "uncertainty.model.no_such_parameter"),
])
def test_bad_uncertainty_is_one_line_naming_file_and_field(table, field):
    with pytest.raises(InputError) as err:
        ex.parse_uncertainty(table, file="site/scenario.toml", base=ex.load_uncertainty())
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(f"site/scenario.toml: {field}:")


def test_scenario_table_overrides_the_defaults(tmp_path):
    folder = tmp_path / "campus"
    shutil.copytree(CAMPUS, folder)
    with (folder / "scenario.toml").open("a") as fh:
        fh.write("\n[uncertainty]\ndemand_pct = 25.0\n[uncertainty.model]\nmechanical_damping_ratio = 12.5\n")
    u = load_scenario(folder).uncertainty
    base = ex.load_uncertainty()
    assert u.demand_pct == 25.0 and u.model_pct["mechanical_damping_ratio"] == 12.5
    assert u.speed_pct == base.speed_pct  # not overridden
    assert u.origin["uncertainty.demand_pct"].endswith("scenario.toml")
    assert u.origin["uncertainty.speed_pct"].endswith("uncertainty.toml")


def test_bad_value_in_a_scenario_names_its_file(tmp_path):
    with pytest.raises(InputError, match=r"scenario\.toml: uncertainty\.interannual_pct: must be a percentage"):
        ex.parse_uncertainty({"interannual_pct": 250}, file=tmp_path / "scenario.toml", base=ex.load_uncertainty())


# --- budget and Monte Carlo ------------------------------------------------------------------

def test_one_normal_source_gives_the_analytic_percentiles():
    # equal seeds: no traffic randomness; demand 10 % with elasticity 1 is the only source
    daily = daily_table({"a": [100.0, 100.0, 100.0]})
    u = zero_uncertainty(demand_pct=10.0)
    budget = ex.uncertainty_budget(daily, sens_table(["a"]), u)
    out = ex.exceedance(daily, budget, u).iloc[0]
    for level in ex.EXCEEDANCE_LEVELS:
        exact = 100.0 * (1.0 - norm.ppf(level / 100.0) * 0.10)
        assert out[f"energy_delivered_wh_per_day_p{level}"] == pytest.approx(exact, rel=0.01)
        assert out[f"energy_delivered_wh_per_year_p{level}"] == pytest.approx(365 * exact, rel=0.01)
    assert out["uncertainty_day_pct"] == pytest.approx(10.0)


def test_exceedance_is_ordered_deterministic_and_seeded():
    daily = daily_table({"a": [90.0, 100.0, 110.0], "b": [10.0, 12.0, 11.0]})
    u = dataclasses.replace(ex.load_uncertainty(), model_pct={"mechanical_damping_ratio": 29.0}, samples=5000)
    sens = sens_table(["a", "b"])
    budget = ex.uncertainty_budget(daily, sens, u)
    first = ex.exceedance(daily, budget, u)
    again = ex.exceedance(daily, budget, u)
    pd.testing.assert_frame_equal(first, again)
    other = ex.exceedance(daily, budget, dataclasses.replace(u, seed=u.seed + 1))
    assert not np.allclose(first["energy_delivered_wh_per_day_p90"], other["energy_delivered_wh_per_day_p90"])
    for h in ("day", "year"):
        p = first[[f"energy_delivered_wh_per_{h}_p{x}" for x in ex.EXCEEDANCE_LEVELS]].to_numpy()
        assert np.all(np.diff(p, axis=1) < 0)  # P50 > P75 > P90 > P99
    # the opposite of the seed summary's _p90: P90 lies below the mean
    assert np.all(first["energy_delivered_wh_per_day_p90"] < first["energy_delivered_wh_per_day_mean"])


def test_shares_add_up_and_randomness_averages_out_over_a_year():
    daily = daily_table({"a": [90.0, 100.0, 110.0]})
    u = dataclasses.replace(ex.load_uncertainty(), model_pct={"mechanical_damping_ratio": 29.0})
    b = ex.uncertainty_budget(daily, sens_table(["a"]), u)
    assert b.groupby(["bump_id", "horizon"])["variance_share"].sum().to_numpy() == pytest.approx(1.0)
    assert set(b["source"]) == set(ex.SOURCES)
    assert "interannual" not in set(b.loc[b["horizon"] == "day", "source"])
    rand = b[b["source"] == "traffic_randomness"].set_index("horizon")["input_uncertainty_pct"]
    cv = np.std([90.0, 100.0, 110.0], ddof=1) / 100.0 * 100.0
    assert rand["day"] == pytest.approx(cv)
    assert rand["year"] == pytest.approx(cv / math.sqrt(365.0))
    row = b[(b["horizon"] == "day") & (b["source"] == "speed")].iloc[0]
    assert row["energy_uncertainty_pct"] == pytest.approx(0.6 * u.speed_pct)


def test_day_types_weight_the_year():
    daily = pd.concat([daily_table({"a": [100.0, 100.0, 100.0]}).assign(day_type="weekday"),
                       daily_table({"a": [40.0, 40.0, 40.0]}).assign(day_type="sunday")])
    u = zero_uncertainty(demand_pct=1.0)
    types = {"weekday": 300.0, "sunday": 65.0}
    b = ex.uncertainty_budget(daily, sens_table(["a"]), u, day_types=types)
    out = ex.exceedance(daily, b, u, day_types=types).iloc[0]
    assert out["energy_delivered_wh_per_year_mean"] == pytest.approx(300 * 100 + 65 * 40)
    assert out["energy_delivered_wh_per_day_mean"] == pytest.approx((300 * 100 + 65 * 40) / 365)
    with pytest.raises(InputError, match="day_types"):
        ex.uncertainty_budget(daily, sens_table(["a"]), u)


def test_partial_days_are_refused_and_one_seed_day_takes_the_stated_assumption():
    daily = daily_table({"a": [100.0, 90.0, 80.0]}).assign(duration_s=7200.0)
    with pytest.raises(InputError, match="expand_window"):
        ex.uncertainty_budget(daily, sens_table(["a"]), zero_uncertainty())
    one = daily_table({"a": [100.0]}, seeds=(1,))
    a = ex.uncertainty_budget(one, sens_table(["a"]), zero_uncertainty())
    row = a[(a["source"] == "traffic_randomness") & (a["horizon"] == "day")].iloc[0]
    assert row["input_uncertainty_pct"] == ex.ONE_SAMPLE_RANDOMNESS_PCT and row["origin"].startswith("assumed")
    b = ex.uncertainty_budget(one, sens_table(["a"]), zero_uncertainty(traffic_randomness_pct=8.0))
    assert b.loc[(b["source"] == "traffic_randomness") & (b["horizon"] == "day"), "input_uncertainty_pct"].item() == 8.0


# --- sensitivity ------------------------------------------------------------------------------

def synthetic_axles(n_vehicles=12, seed=3):
    rng = np.random.default_rng(seed)
    rows = []
    for b in ("x", "y"):
        t = 0.0
        for v in range(n_vehicles):
            t += rng.uniform(5.0, 20.0)
            heavy = v % 4 == 0
            speed = rng.uniform(2.0, 3.5)
            for axle, (model, load) in enumerate([("truck-steer", 5000.0), ("truck-drive", 9000.0)] if heavy
                                                 else [("car-front", 800.0), ("car-rear", 650.0)]):
                rows.append({"seed": 1, "bump_id": b, "vehicle_id": f"v{v}", "axle_index": axle,
                             "time_s": t + axle * 3.0 / speed, "speed_mps": speed, "axle_load_kg": load,
                             "axle_model": model, "design": "paper-prototype"})
    axles = pd.DataFrame(rows)
    return harvest(axles, None, "mmr", unit_columns=("seed", "bump_id"))


def test_sensitivity_matches_direct_reharvests_and_known_elasticities():
    axles = synthetic_axles()
    sens = ex.sensitivity(axles, parameters=["mechanical_damping_ratio", "power_electronics_efficiency"],
                          rel_step=0.05, max_vehicles_per_bump=None).set_index(["bump_id", "parameter"])
    # efficiency acts on delivered energy only, linearly
    assert sens.loc[("x", "power_electronics_efficiency"), "elasticity_delivered"] == pytest.approx(1.0, rel=1e-9)
    assert sens.loc[("x", "power_electronics_efficiency"), "elasticity_energy"] == pytest.approx(0.0, abs=1e-12)
    assert sens.loc[("x", "demand"), "elasticity_energy"] == 1.0
    # speed: the same central difference done by hand with the public harvest()
    cols = ["seed", "bump_id", "vehicle_id", "axle_index", "time_s", "speed_mps", "axle_load_kg", "axle_model"]
    x = axles[axles["bump_id"] == "x"][cols]
    e = {}
    for s in (1.05, 0.95):
        y = x.assign(speed_mps=x["speed_mps"] * s)
        e[s] = harvest(y, load_design(), "mmr", unit_columns=("seed", "bump_id"))["energy_j"].sum()
    direct = (e[1.05] - e[0.95]) / (0.1 * x.pipe(harvest, load_design(), "mmr",
                                                unit_columns=("seed", "bump_id"))["energy_j"].sum())
    assert sens.loc[("x", "speed_mps"), "elasticity_energy"] == pytest.approx(direct, rel=1e-9)
    # physics: more damping of the cover (not electrical) takes energy from the generator
    assert sens.loc[("x", "mechanical_damping_ratio"), "elasticity_energy"] < 0
    assert sens.loc[("x", "axle_load_kg"), "elasticity_energy"] > 0


def test_mix_elasticity_is_the_stated_formula():
    axles = synthetic_axles()
    sens = ex.sensitivity(axles, parameters=[], max_vehicles_per_bump=None).set_index(["bump_id", "parameter"])
    g = axles[axles["bump_id"] == "y"].groupby("vehicle_id").agg(m=("axle_load_kg", "sum"), e=("energy_j", "sum"))
    heavy = g["m"] > ex.HEAVY_VEHICLE_MASS_KG
    e_h, e_l, n_h, n_l = g.loc[heavy, "e"].sum(), g.loc[~heavy, "e"].sum(), heavy.sum(), (~heavy).sum()
    expected = (e_h - e_l * n_h / n_l) / (e_h + e_l)
    assert sens.loc[("y", "heavy_vehicle_share"), "elasticity_energy"] == pytest.approx(expected)
    assert sens.loc[("y", "heavy_vehicle_share"), "base_value"] == pytest.approx(n_h / len(g))


def test_vehicle_sample_keeps_whole_vehicles_and_is_seeded():
    axles = synthetic_axles(n_vehicles=30)
    a = ex.sample_vehicles(axles, 5, seed=1)
    b = ex.sample_vehicles(axles, 5, seed=1)
    pd.testing.assert_frame_equal(a, b)
    assert (a.groupby("bump_id")["vehicle_id"].nunique() == 5).all()
    assert (a.groupby(["bump_id", "vehicle_id"]).size() == 2).all()  # both axles of each vehicle
    assert not a.equals(ex.sample_vehicles(axles, 5, seed=2))


# --- the short campus run ---------------------------------------------------------------------

def test_campus_window_assessment_end_to_end():
    from sbeh_yield.budgets.profiles import daily_from_window, expand_window, load_hourly_profiles

    run = campus_window_run()
    with pytest.raises(InputError, match="expand_window"):  # 2 h are not a day
        ex.assess(run.axles, run.daily, ex.load_uncertainty())
    profile = load_hourly_profiles()["urban-weekday"]
    daily = daily_from_window(expand_window(run.hourly, *WINDOW_S, profile))
    u = ex.load_uncertainty()
    out = ex.assess(run.axles, daily, u, max_vehicles_per_bump=40)
    exc = out["exceedance"]
    assert len(exc) == run.axles["bump_id"].nunique()
    assert (exc["energy_delivered_wh_per_year_p90"] < exc["energy_delivered_wh_per_year_p50"]).all()
    sens = out["sensitivity"]
    assert set(u.model_pct) <= set(sens["parameter"])
    assert (sens.loc[sens["kind"] == "design", "sample_vehicles"] <= 40).all()


def test_curved_response_uses_the_secant_on_each_side():
    # energy rises 1 %/% above the simulated speed and only 0.5 %/% below it
    daily = daily_table({"a": [100.0, 100.0, 100.0]})
    sens = sens_table(["a"], speed_mps=0.75)
    for side, value in (("_up", 1.0), ("_down", 0.5)):
        sens[f"elasticity_delivered{side}"] = sens["elasticity_delivered"]
        sens.loc[sens["parameter"] == "speed_mps", f"elasticity_delivered{side}"] = value
    u = zero_uncertainty(speed_pct=10.0)
    b = ex.uncertainty_budget(daily, sens, u)
    out = ex.exceedance(daily, b, u).iloc[0]
    # one monotone factor: Pxx is the factor at the (100 - xx)th normal quantile, on the low side
    for level in (75, 90, 99):
        exact = 100.0 * (1.0 - norm.ppf(level / 100.0) * 0.10 * 0.5)
        assert out[f"energy_delivered_wh_per_day_p{level}"] == pytest.approx(exact, rel=0.005)
    assert out["uncertainty_day_pct"] == pytest.approx(7.5)  # the linear budget uses the central slope


def test_assess_reharvests_each_input_at_one_sigma():
    axles = synthetic_axles()
    daily = pd.DataFrame({"seed": [1, 2] * 2, "bump_id": ["x", "x", "y", "y"], "day": 0,
                          "duration_s": 86400.0, "energy_delivered_wh": [1.0, 1.1, 2.0, 2.1]})
    u = dataclasses.replace(ex.load_uncertainty(), model_pct={"mechanical_damping_ratio": 29.0, "stroke_m": 1.0},
                            speed_pct=15.0, vehicle_mass_pct=60.0, samples=2000)
    sens = ex.assess(axles, daily, u, max_vehicles_per_bump=None)["sensitivity"].set_index(["bump_id", "parameter"])
    assert sens.loc[("x", "mechanical_damping_ratio"), "rel_step"] == pytest.approx(0.29)
    assert sens.loc[("x", "stroke_m"), "rel_step"] == pytest.approx(ex.MIN_STEP)
    assert sens.loc[("x", "speed_mps"), "rel_step"] == pytest.approx(0.15)
    assert sens.loc[("x", "axle_load_kg"), "rel_step"] == pytest.approx(ex.MAX_STEP)
    # the central elasticity is the mean of the two secants
    r = sens.loc[("x", "speed_mps")]
    assert r["elasticity_energy"] == pytest.approx(0.5 * (r["elasticity_energy_up"] + r["elasticity_energy_down"]))


def test_part_of_a_year_and_mixed_designs_are_refused():
    daily = daily_table({"a": [100.0, 100.0, 100.0]}).assign(day_type="weekday")
    u = zero_uncertainty(demand_pct=1.0)
    with pytest.raises(InputError, match="sunday not in the table"):
        ex.uncertainty_budget(daily, sens_table(["a"]), u, day_types={"weekday": 300.0, "sunday": 65.0})
    two = pd.concat([daily.assign(design="d1"), daily.assign(design="d2")])
    with pytest.raises(InputError, match="several designs"):
        ex.uncertainty_budget(two, sens_table(["a"]), u, day_types={"weekday": 365.0})


def test_assessment_tables_write_with_units(tmp_path):
    from sbeh_yield.budgets import seasons
    from sbeh_yield.output.parquet import read_units, write_parquet

    daily = daily_table({"a": [90.0, 100.0, 110.0]})
    u = dataclasses.replace(ex.load_uncertainty(), model_pct={"mechanical_damping_ratio": 29.0}, samples=500)
    budget = ex.uncertainty_budget(daily, sens_table(["a"]), u)
    exc = ex.exceedance(daily, budget, u)
    life = seasons.lifetime(exc, seasons.load_traffic_factors())
    for name, df in (("exceedance", exc), ("uncertainty", budget), ("lifetime", life)):
        read = read_units(write_parquet(df, tmp_path / f"{name}.parquet", table=name))
        numeric = [c for c in df.columns if pd.api.types.is_float_dtype(df[c])]
        assert set(numeric) <= set(read), (name, set(numeric) - set(read))
    assert read_units(tmp_path / "exceedance.parquet")["energy_delivered_wh_per_year_p90"] == "Wh/a"


def test_variants_with_the_same_kernel_inputs_are_harvested_once(monkeypatch):
    seen = []
    real = ex.harvest  # the harvest as the sensitivity binds it (sbeh_yield.harvest.axles.harvest)

    def counting(table, *a, **kw):
        seen.append(table["variant"].nunique())
        return real(table, *a, **kw)

    monkeypatch.setattr(ex, "harvest", counting)
    axles = synthetic_axles()
    params = ["torque_constant_nm_per_a", "voltage_constant_v_s_per_rad", "power_electronics_efficiency"]
    sens = ex.sensitivity(axles, parameters=params, max_vehicles_per_bump=None).set_index(["bump_id", "parameter"])
    # base, K_t +-, speed +-, axle load +-: the efficiency repeats the base's kernel inputs, and
    # K_g repeats K_t's (the paper design as tested has no rated chain: both act as K_t K_g)
    assert seen == [7]
    for col in ("elasticity_energy", "elasticity_energy_up", "elasticity_energy_down"):
        assert sens.loc[("x", "voltage_constant_v_s_per_rad"), col] == pytest.approx(
            sens.loc[("x", "torque_constant_nm_per_a"), col], rel=1e-9)
    assert sens.loc[("y", "power_electronics_efficiency"), "elasticity_delivered_up"] == pytest.approx(1.0)


@pytest.mark.parametrize("param, u", [("mechanical_damping_ratio", 0.29), ("spring_stiffness_n_per_m", 0.25)])
def test_secant_response_against_direct_reharvests(param, u):
    axles = synthetic_axles(n_vehicles=30)
    cols = ["seed", "bump_id", "vehicle_id", "axle_index", "time_s", "speed_mps", "axle_load_kg", "axle_model"]
    sens = ex.sensitivity(axles, parameters=[param], rel_step={param: u},
                          max_vehicles_per_bump=None).set_index(["bump_id", "parameter"]).loc[("x", param)]
    base = load_design()
    x = axles.loc[axles["bump_id"] == "x", cols]

    def energy(f):
        d = dataclasses.replace(base, **{param: getattr(base, param) * (1 + f * u)})
        return harvest(x, d, "mmr", unit_columns=("seed", "bump_id"))["energy_j"].sum()

    e0 = energy(0.0)
    for f in (0.5, -0.5, 1.0, -1.0, 2.0, -2.0):
        slope = sens["elasticity_energy_up" if f > 0 else "elasticity_energy_down"]
        predicted, real = e0 * (1 + slope * f * u), energy(f)
        if abs(f) < 1:
            assert predicted == pytest.approx(real, rel=0.02)
        elif abs(f) == 1:
            assert predicted == pytest.approx(real, rel=1e-9)  # the secant passes through the point
        else:
            assert predicted < real  # convex: the secant continued is conservative
