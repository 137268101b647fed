"""Every input is checked when the scenario loads, before any work: a bad value in any table of
``scenario.toml``, in a design, in a vType's ``sbeh.*`` params or in an option of ``run`` is one
line and exit 2, with nothing written, no network prepared and SUMO never started."""

from __future__ import annotations

from pathlib import Path

import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.paths import data_dir
from sbeh_yield.traffic import driver, netprep
from traffic_fixtures import make_road

HOLIDAY_ROUTES = """<routes>
    <vType id="heavy" vClass="truck"><param key="sbeh.mass_kg" value="heavy"/></vType>
    <route id="r" edges="ab bc"/>
    <flow id="h" type="heavy" route="r" begin="0" end="60" vehsPerHour="60"/>
</routes>
"""


def _append(text: str):
    def edit(folder: Path) -> None:
        with open(folder / "scenario.toml", "a") as fh:
            fh.write("\n" + text + "\n")
    return edit


def _vtypes(old: str, new: str):
    def edit(folder: Path) -> None:
        path = folder / "vtypes.add.xml"
        text = path.read_text()
        assert old in text
        path.write_text(text.replace(old, new))
    return edit


def _holiday(folder: Path) -> None:
    (folder / "holiday.rou.xml").write_text(HOLIDAY_ROUTES)
    _append('[day_types.weekday]\ndays_per_year = 251\n[day_types.holiday]\ndays_per_year = 10\n'
            'routes = ["holiday.rou.xml"]')(folder)


def _bad_design(folder: Path) -> None:
    text = (data_dir() / "designs" / "paper-prototype.toml").read_text()
    assert "height_m = 0.0889" in text
    (folder / "mine.toml").write_text(text.replace("height_m = 0.0889", "height_m = 88.9"))
    bumps = folder / "bumps.csv"
    bumps.write_text(bumps.read_text().replace("k2,bc,120,0,paper-prototype,15", "k2,bc,120,0,mine.toml,15"))


#: (what is wrong, the edit, words the one line must hold)
TABLE_CASES = [
    ("uncertainty typo", _append("[uncertainty]\ndemand_pc = 25"), ["scenario.toml", "uncertainty.demand_pc"]),
    ("uncertainty value", _append("[uncertainty]\ndemand_pct = 250"), ["scenario.toml", "uncertainty.demand_pct"]),
    ("uncertainty model", _append("[uncertainty.model]\nno_such_parameter = 5"),
     ["scenario.toml", "uncertainty.model.no_such_parameter"]),
    ("traffic factors typo", _append("[traffic_factors]\nlife_yars = 15"),
     ["scenario.toml", "traffic_factors.life_yars"]),
    ("traffic factors value", _append("[traffic_factors]\nmonth_factors = [1.0]"),
     ["scenario.toml", "traffic_factors.month_factors"]),
    ("hourly profile name", _append('[hourly_profile]\nname = "nope"'), ["scenario.toml", "hourly_profile.name"]),
    ("hourly profile shares", _append("[hourly_profile]\nshares_pct = [5.0]"),
     ["scenario.toml", "hourly_profile.shares_pct"]),
    ("day types typo", _append("[day_types.weekday]\ndays_per_yer = 200"),
     ["scenario.toml", "day_types.weekday.days_per_yer"]),
    ("day types value", _append("[day_types.weekday]\ndays_per_year = 200\nscale = 0"),
     ["scenario.toml", "day_types.weekday.scale"]),
    ("scenario name", lambda folder: (folder / "scenario.toml").write_text(
        "name = 5\n" + (folder / "scenario.toml").read_text()), ["scenario.toml", "name"]),
    ("vType mass param", _vtypes('<vType id="truck" vClass="truck" length="9.0" accel="1.1" speedDev="0.1" '
                                 'probability="0.15"/>',
                                 '<vType id="truck" vClass="truck" length="9.0" accel="1.1" speedDev="0.1" '
                                 'probability="0.15"><param key="sbeh.mass_kg" value="heavy"/></vType>'),
     ["vtypes.add.xml", "'truck'", "sbeh.mass_kg", "'heavy'"]),
    ("vType class param", _vtypes('value="passenger_car"', 'value="spaceship"'),
     ["vtypes.add.xml", "'car'", "spaceship"]),
    ("vType param typo", _vtypes('<param key="sbeh.class" value="passenger_car"/>',
                                 '<param key="sbeh.class" value="passenger_car"/>'
                                 '<param key="sbeh.axel_models" value="car-front car-rear"/>'),
     ["vtypes.add.xml", "'car'", "sbeh.axel_models"]),
    ("vType mass", _vtypes('mass="30000"', 'mass="300000"'), ["vtypes.add.xml", "'semi'", "300000"]),
    ("a day type's vType", _holiday, ["holiday.rou.xml", "'heavy'", "sbeh.mass_kg"]),
    ("design", _bad_design, ["mine.toml", "profile.height_m", "88.9"]),
]

OPTION_CASES = [
    ("seeds", ["--seeds", "3000000000"], ["--seeds", "3e+09", "1000"]),
    ("workers", ["--workers", "100000"], ["--workers", "512"]),
    ("day types", ["--day-types", "monday"], ["--day-types", "monday"]),
    ("design", ["--design", "nosuch"], ["nosuch"]),
    ("period", ["--begin-s", "500", "--end-s", "100"], ["--end-s"]),
]


@pytest.fixture
def road(tmp_path, monkeypatch):
    """A small road scenario, its own cache, and a record of every network preparation and SUMO run."""
    monkeypatch.setenv("SBEH_YIELD_CACHE", str(tmp_path / "cache"))
    folder = make_road(tmp_path / "road", vph=300, end_s=120, sim_end_s=120)
    work = []
    real_prepare, real_sumo = netprep.prepare, driver.run_sumo
    monkeypatch.setattr(netprep, "prepare", lambda *a, **kw: work.append("netconvert") or real_prepare(*a, **kw))
    monkeypatch.setattr(driver, "run_sumo", lambda *a, **kw: work.append("sumo") or real_sumo(*a, **kw))
    return folder, work


def _refused_before_work(folder: Path, work: list, capsys, words, options=()) -> None:
    out = folder.parent / "out"
    rc = main(["run", str(folder), "--out", str(out), "--no-plots", *options])
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert len(err.splitlines()) == 1 and err.startswith("sbeh-yield: error: ") and "Traceback" not in err, err
    for w in words:
        assert w in err, (w, err)
    assert not out.exists(), "something was written"
    assert work == [], f"work was done before the error: {work}"
    assert not (folder.parent / "cache" / "net").exists()


@pytest.mark.parametrize("what, edit, words", TABLE_CASES, ids=[c[0] for c in TABLE_CASES])
def test_a_bad_scenario_input_stops_before_any_work(road, capsys, what, edit, words):
    folder, work = road
    edit(folder)
    _refused_before_work(folder, work, capsys, words)


@pytest.mark.parametrize("what, options, words", OPTION_CASES, ids=[c[0] for c in OPTION_CASES])
def test_a_bad_option_stops_before_any_work(road, capsys, what, options, words):
    folder, work = road
    _refused_before_work(folder, work, capsys, words, options)


def test_the_road_itself_runs(road, capsys):
    """The cases above fail for their edit alone: the unedited road runs, SUMO and all."""
    folder, work = road
    assert main(["run", str(folder), "--out", str(folder.parent / "out"), "--no-plots", "--quiet"]) == 0
    assert work.count("sumo") == 1 and "netconvert" in work
