"""Day types: the scenario.toml table, its errors, the scaled SUMO configuration, the yearly budget."""

import shutil
import xml.etree.ElementTree as ET

import pandas as pd
import pytest

from sbeh_yield.budgets.annual import annual_budget
from sbeh_yield.inputs import daytypes
from sbeh_yield.errors import InputError
from sbeh_yield.paths import repo_dir
from sbeh_yield.inputs.scenario import load_scenario
from sbeh_yield.inputs.sumocfg import read_sumocfg

CAMPUS = repo_dir() / "scenarios" / "campus"


@pytest.fixture(scope="module")
def campus():
    return load_scenario(CAMPUS)


@pytest.fixture
def folder(tmp_path):
    """A copy of campus whose day types a test rewrites."""
    dst = tmp_path / "campus"
    shutil.copytree(CAMPUS, dst)
    return dst


def with_day_types(folder, text):
    toml = (folder / "scenario.toml").read_text()
    head = toml[:toml.index("# Day types")]
    tail = toml[toml.index("[sources]"):]
    (folder / "scenario.toml").write_text(head + text + "\n" + tail)
    return load_scenario(folder)


def test_campus_day_types(campus):
    dts = campus.day_types
    assert list(dts) == ["weekday", "saturday", "sunday", "holiday"]
    assert sum(d.days_per_year for d in dts.values()) == 365
    assert dts["weekday"].scale == 1.0 and dts["weekday"].route_files is None
    assert dts["holiday"].route_files == ((CAMPUS / "traffic.rou.xml").resolve(),)
    assert 0 < dts["sunday"].scale < dts["saturday"].scale < 1
    assert "day_types" in campus.sources


def test_no_table_is_one_day_type_of_365_days(folder):
    sc = with_day_types(folder, "")
    assert sc.day_types == {"day": daytypes.DayType("day", 365.0)}


@pytest.mark.parametrize("text, field", [
    ("[day_types.weekday]\nscale = 0.5", "day_types.weekday.days_per_year"),
    ("[day_types.weekday]\ndays_per_year = -1", "day_types.weekday.days_per_year"),
    ("[day_types.weekday]\ndays_per_year = 200\nscale = 0", "day_types.weekday.scale"),
    ("[day_types.weekday]\ndays_per_year = 200\nscal = 0.5", "day_types.weekday.scal"),
    ("[day_types.weekday]\ndays_per_year = 200\nroutes = ['nowhere.rou.xml']", "day_types.weekday.routes[0]"),
    ("[day_types.weekday]\ndays_per_year = 200\nroutes = []", "day_types.weekday.routes"),
    ("[day_types.a]\ndays_per_year = 300\n[day_types.b]\ndays_per_year = 100", "day_types"),
    ("[day_types]\nweekday = 3", "day_types.weekday"),
])
def test_bad_day_types_name_file_and_field(folder, text, field):
    with pytest.raises(InputError) as err:  # when the scenario loads
        with_day_types(folder, text)
    assert err.value.field == field and err.value.file.endswith("scenario.toml")
    assert "\n" not in str(err.value)


def test_select(campus):
    dts = campus.day_types
    assert [d.name for d in daytypes.select(dts, None)] == ["weekday"]
    assert [d.name for d in daytypes.select(dts, "all")] == list(dts)
    assert [d.name for d in daytypes.select(dts, "sunday, weekday,sunday")] == ["sunday", "weekday"]
    assert [d.name for d in daytypes.select(dts, ["holiday"])] == ["holiday"]
    with pytest.raises(InputError, match="monday"):
        daytypes.select(dts, "weekday,monday")


def test_scaled_configuration_keeps_the_scenario_options(campus, tmp_path):
    dts = campus.day_types
    sc = daytypes.scenario_for(campus, dts["holiday"], tmp_path)
    assert sc.route_files == dts["holiday"].route_files and sc.net_file == campus.net_file
    opts, original = sc.sumo_options, campus.sumo_options
    assert float(opts["scale"]) == 0.4
    for key in ("step-length", "time-to-teleport"):
        assert opts[key] == original[key]
    for key in ("net-file", "route-files", "additional-files", "begin", "end", "seed"):
        assert key not in opts  # the traffic layer sets these on the command line
    assert sc.sumo_config == campus.sumo_config  # the input file, for hashes
    assert daytypes.scenario_for(campus, dts["weekday"], tmp_path) is campus


def test_day_type_scale_multiplies_the_configuration_scale():
    assert float(daytypes.scaled_options({"scale": "2", "x": "y"}, 0.25)["scale"]) == 0.5
    assert daytypes.scaled_options({}, 0.4) == {"scale": repr(0.4)}


def test_relative_input_files_of_a_configuration_become_absolute(tmp_path):
    (tmp_path / "w.xml").write_text("<x/>")
    (tmp_path / "n.xml").write_text("<net/>")
    cfg = tmp_path / "a.sumocfg"
    cfg.write_text('<configuration><input><weight-files value="w.xml"/><net-file value="n.xml"/></input>'
                   '<processing><ignore-junction-blocker value="5"/></processing></configuration>')
    (tmp_path / "out").mkdir()
    out = daytypes.write_scaled_config(cfg, 0.25, tmp_path / "out" / "b.sumocfg")
    assert read_sumocfg(out).options == {"weight-files": str((tmp_path / "w.xml").resolve()),
                                         "ignore-junction-blocker": "5", "scale": "0.25"}
    root = ET.parse(out).getroot()
    assert all(len(section) for section in root)  # SUMO rejects empty sections


def test_annual_budget_by_hand():
    dts = {"weekday": daytypes.DayType("weekday", 250), "sunday": daytypes.DayType("sunday", 50, 0.5),
           "holiday": daytypes.DayType("holiday", 10)}
    rows = []
    for seed, (wd, su) in {1: (10.0, 4.0), 2: (12.0, 2.0)}.items():
        rows += [{"design": "d", "bump_id": "b1", "seed": seed, "day_type": "weekday", "day": day,
                  "energy_wh": wd + day, "energy_load_wh": 0.0, "energy_delivered_wh": 0.0, "vehicles": 100}
                 for day in (0, 1)]  # two simulated days: their mean counts
        rows.append({"design": "d", "bump_id": "b1", "seed": seed, "day_type": "sunday", "day": 0,
                     "energy_wh": su, "energy_load_wh": 0.0, "energy_delivered_wh": 0.0, "vehicles": 40})
    out = annual_budget(pd.DataFrame(rows), dts)
    assert len(out) == 1
    r = out.iloc[0]
    year = [250 * 10.5 + 50 * 4.0, 250 * 12.5 + 50 * 2.0]
    assert r["energy_wh_per_year_mean"] == pytest.approx(sum(year) / 2)
    assert r["energy_wh_per_year_seed_p10"] == pytest.approx(min(year) + 0.1 * (max(year) - min(year)))
    assert r["vehicles_per_year_mean"] == pytest.approx(250 * 100 + 50 * 40)
    assert r["days_per_year"] == 300 and r["day_types"] == "weekday,sunday" and r["seeds"] == 2
    with pytest.raises(InputError, match="monday"):
        annual_budget(pd.DataFrame(rows).assign(day_type="monday"), dts)
