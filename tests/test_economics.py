"""Cost of energy: the closed forms against explicit discounted sums, PV sizing balances, strict inputs."""

import math
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.budgets.sizing import Battery
from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir
from sbeh_yield.budgets import economics as ec

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def costs():
    return ec.load_costs()


def explicit_lcoe(components, energy_per_year, rate, horizon):
    """Sum_t (I_t + M_t) / (1+r)^t over Sum_t E_t / (1+r)^t, each component bought at t = 0 and
    again at every multiple of its life before the horizon."""
    cost = energy = 0.0
    for capital, life, maintenance in components:
        for t in range(0, horizon, life):
            cost += capital / (1.0 + rate) ** t
        cost += sum(maintenance / (1.0 + rate) ** t for t in range(1, horizon + 1))
    energy = sum(energy_per_year / (1.0 + rate) ** t for t in range(1, horizon + 1))
    return cost / energy


@pytest.mark.parametrize("rate", [0.0, 0.03, 0.07, 0.15, -0.02])
def test_crf_is_the_annuity_that_repays_the_capital(rate):
    for years in (1, 5, 10, 30):
        crf = ec.capital_recovery_factor(rate, years)
        assert sum(crf / (1.0 + rate) ** t for t in range(1, years + 1)) == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize("rate", [0.0, 0.05, 0.07, 0.12])
def test_closed_form_lcoe_equals_explicit_discounted_sum_with_replacements(costs, rate):
    c = costs.with_value("finance.discount_rate", rate).with_value("harvester.life_years", 10) \
        .with_value("electronics.life_years", 5).with_value("battery.life_years", 8)
    battery_wh, energy = 120.0, 37.5  # kWh/yr
    annual = ec.bump_annual_cost(c, battery_wh)["annual_cost"]
    components = [(c["harvester.installed_cost"], 10, c["harvester.maintenance_per_year"]),
                  (c["electronics.installed_cost"], 5, c["electronics.maintenance_per_year"]),
                  (battery_wh * c["battery.cost_per_wh"], 8, 0.0)]
    assert annual / energy == pytest.approx(explicit_lcoe(components, energy, rate, horizon=40), rel=1e-10)
    no_battery = ec.lcoe(c, energy)
    assert no_battery == pytest.approx(explicit_lcoe(components[:2], energy, rate, horizon=10), rel=1e-10)


def test_lcoe_limits(costs):
    assert ec.lcoe(costs, 0.0) == math.inf
    c0 = costs.with_value("finance.discount_rate", 0.0)
    expect = (c0["harvester.installed_cost"] / c0["harvester.life_years"] + c0["harvester.maintenance_per_year"]
              + c0["electronics.installed_cost"] / c0["electronics.life_years"]
              + c0["electronics.maintenance_per_year"]) / 50.0
    assert ec.lcoe(c0, 50.0) == pytest.approx(expect, rel=1e-12)
    # more energy, cheaper energy; a higher rate, dearer energy
    assert ec.lcoe(costs, 100.0) == pytest.approx(ec.lcoe(costs, 50.0) / 2, rel=1e-12)
    assert ec.lcoe(costs.with_value("finance.discount_rate", 0.1), 50.0) > ec.lcoe(c0, 50.0)


@pytest.mark.parametrize("rate", [0.0, 0.04, 0.07])
def test_discounted_payback_is_where_the_discounted_savings_reach_the_upfront(rate):
    saving, years = 120.0, 7
    upfront = saving * sum(1.0 / (1.0 + rate) ** t for t in range(1, years + 1))
    assert ec.discounted_payback_years(upfront, saving, rate) == pytest.approx(years, rel=1e-10)
    assert ec.discounted_payback_years(upfront, 0.0, rate) == math.inf
    assert ec.discounted_payback_years(0.0, saving, rate) == 0.0
    if rate > 0:  # savings that never cover the interest
        assert ec.discounted_payback_years(saving / rate * 1.01, saving, rate) == math.inf


def daily_table(values_wh, bump="b1", duration_s=86400.0):
    return pd.DataFrame({"seed": np.arange(len(values_wh)), "bump_id": bump, "day": 0, "duration_s": duration_s,
                         "energy_delivered_wh": values_wh, "vehicles": 100})


def test_a_year_weights_the_day_types_and_fills_the_days_not_run():
    rows = [dict(seed=s, bump_id="b1", day=0, day_type=dt, duration_s=86400.0, energy_delivered_wh=wh)
            for s in (1, 2) for dt, wh in (("weekday", 1000.0), ("sunday", 500.0))]
    daily = pd.DataFrame(rows)
    full = ec.seed_years(daily, {"weekday": 313, "sunday": 52})
    assert full["energy_delivered_kwh_per_year"].tolist() == pytest.approx([313 * 1.0 + 52 * 0.5] * 2)
    part = ec.seed_years(daily, {"weekday": 251, "sunday": 52, "holiday": 10})  # holiday not run
    assert part["energy_delivered_kwh_per_year"].iloc[0] == pytest.approx((251 + 26) * 365 / 303)
    assert part["days_covered"].iloc[0] == 303
    flat = ec.seed_years(daily, 365.0)  # no weights: the day types count alike
    assert flat["energy_delivered_kwh_per_year"].iloc[0] == pytest.approx(365 * 0.75)
    with pytest.raises(InputError, match="sunday"):
        ec.seed_years(daily, {"weekday": 313})
    seeds = daily.assign(energy_delivered_wh=daily["energy_delivered_wh"] * daily["seed"])  # seed 2 twice seed 1
    b = ec.bump_economics(seeds, ec.load_costs(), {"weekday": 313, "sunday": 52}).iloc[0]
    year1 = 313 * 1.0 + 52 * 0.5
    assert b["energy_delivered_kwh_per_year"] == pytest.approx(1.5 * year1)
    assert b["energy_delivered_kwh_per_year_p90"] == pytest.approx(year1 * 1.1)  # 10th percentile of 1x, 2x
    assert b["lcoe_p90"] > b["lcoe_p50"] > 0


def test_payback_against_the_grid(costs):
    c = costs.with_value("grid.tariff_per_kwh", 0.20).with_value("harvester.maintenance_per_year", 10.0) \
        .with_value("electronics.maintenance_per_year", 0.0)
    b = ec.bump_economics(daily_table(np.full(3, 2000.0)), c).iloc[0]  # 2 kWh/day
    value = 2.0 * 365 * 0.20
    assert b["grid_value_per_year"] == pytest.approx(value)
    upfront = c["harvester.installed_cost"] + c["electronics.installed_cost"]
    assert b["payback_years"] == pytest.approx(upfront / (value - 10.0))
    assert b["lcoe_p50"] == pytest.approx(b["annual_cost"] / (2.0 * 365))
    poor = ec.bump_economics(daily_table(np.full(3, 10.0)), c).iloc[0]  # saving below maintenance
    assert poor["payback_years"] == math.inf and poor["discounted_payback_years"] == math.inf


BATTERY = Battery("b", 256.0, 0.97, 0.97, 0.8, 0.03)


def test_pv_sizing_balances_the_darkest_month(costs):
    irr = pd.DataFrame({"month": range(1, 13), "irradiation_kwh_per_m2_day": np.linspace(1.5, 5.0, 12)[::-1]})
    pv = ec.size_pv(100.0, irr, costs, BATTERY)
    assert pv["darkest_month"] == 12
    delivered = pv["pv_peak_power_w"] * 1.5 * costs["pv.performance_ratio"] * 0.97 * 0.97
    assert delivered == pytest.approx(100.0, rel=1e-12)  # Wh/day out of the battery in December
    assert pv["pv_battery_wh"] * 0.8 * 0.97 == pytest.approx(costs["pv.autonomy_days"] * 100.0, rel=1e-12)
    bigger = ec.size_pv(200.0, irr, costs, BATTERY)
    assert bigger["pv_peak_power_w"] == pytest.approx(2 * pv["pv_peak_power_w"])
    assert bigger["pv_upfront"] > pv["pv_upfront"]


def test_clear_sky_irradiation_is_offline_and_physical(monkeypatch):
    pytest.importorskip("pvlib")

    def no_network(*args, **kwargs):
        raise AssertionError("pvlib tried to reach the network")

    monkeypatch.setattr(socket.socket, "connect", no_network)
    north = ec.clearsky_monthly_irradiation(42.1, -75.9).set_index("month")["irradiation_kwh_per_m2_day"]
    south = ec.clearsky_monthly_irradiation(-33.9, 151.2).set_index("month")["irradiation_kwh_per_m2_day"]
    assert north.idxmin() in (11, 12, 1) and south.idxmin() in (5, 6, 7)
    # below the solar constant's daily dose on a surface facing the sun all day (1.361 kW/m^2 x 24 h)
    assert ((north > 1.0) & (north < 1.361 * 24 * 0.5)).all()
    scaled = ec.clearsky_monthly_irradiation(42.1, -75.9, 0.5)["irradiation_kwh_per_m2_day"].to_numpy()
    assert scaled == pytest.approx(0.5 * north.to_numpy(), rel=1e-12)
    with pytest.raises(InputError, match="latitude"):
        ec.clearsky_monthly_irradiation(95.0, 0.0)


def sizing_table():
    rows = []
    for seed, min_wh in ((1, 40.0), (2, 90.0)):
        rows.append(dict(seed=seed, bump_id="b1", device="sensor", verdict="runs", verdict_code="runs",
                         min_battery_wh=min_wh, battery_wh=256.0, device_energy_wh_per_day=1.2))
        rows.append(dict(seed=seed, bump_id="b1", device="camera", verdict="cannot run", verdict_code="cannot_run",
                         min_battery_wh=math.inf, battery_wh=256.0, device_energy_wh_per_day=144.0))
    return pd.DataFrame(rows)


def test_device_costs_use_the_worst_seed_and_price_every_option(costs):
    irr = pd.DataFrame({"month": range(1, 13), "irradiation_kwh_per_m2_day": 3.0})
    d = ec.device_costs(sizing_table(), costs, BATTERY, irr).set_index("device")
    sensor, camera = d.loc["sensor"], d.loc["camera"]
    assert sensor["battery_wh"] == 90.0  # the worst seed's smallest battery
    assert sensor["bump_cost_per_device_year"] == pytest.approx(ec.bump_annual_cost(costs, 90.0)["annual_cost"])
    assert math.isnan(camera["bump_cost_per_device_year"]) and math.isnan(camera["battery_wh"])
    assert camera["grid_cost_per_device_year"] == pytest.approx(0.144 * 365 * costs["grid.tariff_per_kwh"])
    for _, row in d.iterrows():
        options = {"bump": row["bump_cost_per_device_year"], "pv": row["pv_cost_per_device_year"],
                   "grid": row["grid_cost_per_device_year"]}
        assert row["cheapest"] == min((k for k in options if not math.isnan(options[k])), key=options.get)
    cheap_bump = costs.with_value("harvester.installed_cost", 0.0).with_value("electronics.installed_cost", 0.0) \
        .with_value("harvester.maintenance_per_year", 0.0).with_value("pv.maintenance_per_year", 10.0)
    assert ec.device_costs(sizing_table(), cheap_bump, BATTERY, irr).set_index("device").loc[
        "sensor", "payback_vs_pv_years"] == 0.0
    no_pv = ec.device_costs(sizing_table(), costs, BATTERY, None)
    assert no_pv["pv_cost_per_device_year"].isna().all()


def test_sensitivity_moves_each_input_over_its_range(costs):
    s = ec.lcoe_sensitivity(costs, 20.0).set_index("input")
    base = ec.lcoe(costs, 20.0)
    life = s.loc["harvester.life_years"]
    assert life["lcoe_at_low"] > base > life["lcoe_at_high"]
    cost = s.loc["harvester.installed_cost"]
    assert cost["lcoe_at_low"] < base < cost["lcoe_at_high"]
    swings = (s["lcoe_at_high"] - s["lcoe_at_low"]).abs().to_numpy()
    assert np.all(np.diff(swings) <= 0)


def test_the_shipped_costs_are_sourced_and_inside_their_ranges(costs):
    assert costs.currency == "USD"
    for name, v in costs.values.items():
        lo, hi = costs.ranges[name]
        assert lo <= v <= hi, name
        assert costs.sources[name].strip(), name
    assert -1.0 < costs.rate < 1.0


def edited(tmp_path, old, new):
    text = (data_dir() / "costs.toml").read_text()
    assert old in text
    path = tmp_path / "costs.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("old,new,field,message", [
    ("installed_cost = 4000.0", "installed_cost = -4000.0", "harvester.installed_cost", "must be >= 0"),
    ("discount_rate = 0.07", "discount_rate = -1.0", "finance.discount_rate", "-100 %"),
    ("discount_rate = 0.07", "discount_rate = -2.5", "finance.discount_rate", "-100 %"),
    ("life_years = 10.0", "life_years = 0.0", "harvester.life_years", "must be > 0"),
    ("tariff_per_kwh = 0.13", "tariff_per_kwh = nan", "grid.tariff_per_kwh", "finite"),
    ('"pv.autonomy_days" = [3.0, 11.0]', '"pv.autonomy_days" = [6.0, 11.0]', "ranges.pv.autonomy_days", "around"),
    ("[pv]\n", "[pv]\nwatts = 3\n", "pv.watts", "unknown key"),
])
def test_bad_costs_are_one_line_errors_naming_file_and_field(tmp_path, old, new, field, message):
    path = edited(tmp_path, old, new)
    with pytest.raises(InputError) as err:
        ec.load_costs(path)
    text = str(err.value)
    assert str(path) in text and field in text and message in text and "\n" not in text


def test_a_value_without_a_source_is_refused(tmp_path):
    path = edited(tmp_path, '"finance.discount_rate" = "OMB', '"finance.discount_ratio" = "OMB')
    with pytest.raises(InputError, match="sources.finance.discount_rate"):
        ec.load_costs(path)


def test_monthly_irradiation_table(tmp_path):
    good = tmp_path / "irr.csv"
    good.write_text("# PVGIS, plane of array\nmonth,irradiation_kwh_per_m2_day\n"
                    + "".join(f"{m},{2 + m / 4}\n" for m in range(12, 0, -1)))
    t = ec.read_monthly_irradiation(good)
    assert t["month"].tolist() == list(range(1, 13)) and t["irradiation_kwh_per_m2_day"].iloc[0] == 2.25
    bad = tmp_path / "bad.csv"
    bad.write_text("month,irradiation_kwh_per_m2_day\n" + "".join(f"{m},3\n" for m in range(1, 12)) + "12,-1\n")
    with pytest.raises(InputError, match=r"bad.csv: line 13, irradiation_kwh_per_m2_day"):
        ec.read_monthly_irradiation(bad)
    short = tmp_path / "short.csv"
    short.write_text("month,irradiation_kwh_per_m2_day\n1,3\n")
    with pytest.raises(InputError, match="each month"):
        ec.read_monthly_irradiation(short)


def test_cli_bad_discount_rate_exits_2_with_one_line_and_writes_nothing(tmp_path, report_folder):
    costs = edited(tmp_path, "discount_rate = 0.07", "discount_rate = -1.2")
    proc = subprocess.run([sys.executable, "-m", "sbeh_yield.cli.main", "report", str(report_folder),
                           "--costs", str(costs)], capture_output=True, text=True, cwd=REPO,
                          env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "finance.discount_rate" in lines[0] and str(costs) in lines[0]
    assert "Traceback" not in proc.stderr
    assert not (report_folder / "report.html").exists()


@pytest.fixture
def report_folder(tmp_path):
    """A run's --out folder with synthetic daily and sizing reports (units and provenance metadata)."""
    from sbeh_yield.output.parquet import write_parquet

    out = tmp_path / "out"
    write_parquet(daily_table(np.full(2, 500.0)), out / "daily.parquet", provenance={"scenario": "synthetic"})
    write_parquet(sizing_table(), out / "sizing.parquet", provenance={"scenario": "synthetic"})
    return out
