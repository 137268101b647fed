"""Weather for the solar side: PVGIS TMY, EPW and SAM/NSRDB CSV read offline through pvlib.iotools,
their refusals (missing hours, the wrong unit), and the comparison saying which weather it used."""

from __future__ import annotations

import gzip
from pathlib import Path

import pytest

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.weather import detect, read_irradiation

pytest.importorskip("pvlib")

HERE = Path(__file__).parent / "data" / "weather"
FILES = {"pvgis": HERE / "synthetic_pvgis_tmy.csv.gz", "epw": HERE / "synthetic.epw.gz",
         "sam": HERE / "synthetic_sam.csv.gz"}


def text(kind: str) -> str:
    return gzip.decompress(FILES[kind].read_bytes()).decode()


@pytest.mark.parametrize("kind", FILES)
def test_each_format_is_told_apart_and_read_into_twelve_months(kind, tmp_path):
    assert detect(FILES[kind]) == kind
    plain = tmp_path / FILES[kind].name.removesuffix(".gz")  # the same file, not gzipped
    plain.write_text(text(kind))
    t = read_irradiation(plain)
    assert list(t["month"]) == list(range(1, 13)) and (t["irradiation_kwh_per_m2_day"] > 0).all()
    assert plain.name in t["source"].iloc[0] and "45.070" in t["source"].iloc[0]
    assert t["irradiation_kwh_per_m2_day"].to_numpy() == pytest.approx(
        read_irradiation(FILES[kind])["irradiation_kwh_per_m2_day"].to_numpy())


def test_the_three_formats_of_one_year_give_the_same_months():
    """The sample files carry one synthetic year in three formats (UTC, hour-ending and half-hour
    stamps): read right, they agree to the rounding of their values."""
    tables = {k: read_irradiation(f)["irradiation_kwh_per_m2_day"].to_numpy() for k, f in FILES.items()}
    assert tables["epw"] == pytest.approx(tables["pvgis"], abs=0.03)
    assert tables["sam"] == pytest.approx(tables["pvgis"], abs=0.03)
    # winter below summer, a synthetic cloudiness below pvlib's clear sky at the site
    from sbeh_yield.budgets.economics import clearsky_monthly_irradiation

    clear = clearsky_monthly_irradiation(45.07, 7.69)["irradiation_kwh_per_m2_day"].to_numpy()
    assert (tables["pvgis"] < clear).all() and tables["pvgis"][11] < tables["pvgis"][6]


def _write(tmp_path: Path, name: str, body: str) -> Path:
    p = tmp_path / name
    p.write_text(body)
    return p


def test_missing_hours_are_refused_in_one_line(tmp_path):
    lines = text("epw").split("\n")
    short = _write(tmp_path, "short.epw", "\n".join(lines[:8] + lines[8:5000] + lines[5001:]))
    with pytest.raises(InputError, match="missing hours: 8759 hourly rows") as err:
        read_irradiation(short)
    assert err.value.file == str(short)
    sam = text("sam").split("\n")
    gap = sam[:3] + sam[3:100] + [sam[100].replace(",", ",", 1).rsplit(",", 4)[0] + ",,,,"] + sam[101:]
    with pytest.raises(InputError, match="missing hours"):
        read_irradiation(_write(tmp_path, "gap.csv", "\n".join(gap)))
    pv = text("pvgis").split("\r\n")
    with pytest.raises(InputError, match="pvgis"):
        read_irradiation(_write(tmp_path, "short_pvgis.csv", "\r\n".join(pv[:100] + pv[200:])))


def test_irradiance_in_the_wrong_unit_is_refused(tmp_path):
    sam = text("sam")
    with pytest.raises(InputError, match="irradiance in 'kw/m2'") as err:
        read_irradiation(_write(tmp_path, "kw.csv", sam.replace("w/m2,w/m2,w/m2", "kw/m2,kw/m2,kw/m2")))
    assert err.value.field == "DHI Units"
    rows = sam.split("\n")
    head, body = rows[:3], [r for r in rows[3:] if r]
    scaled = []
    for r in body:  # the same year in kW/m^2
        c = r.split(",")
        c[5:8] = [f"{float(v) / 1000:.4f}" for v in c[5:8]]
        scaled.append(",".join(c))
    with pytest.raises(InputError, match="wrong unit: the year's largest GHI is 0.8"):
        read_irradiation(_write(tmp_path, "kwvalues.csv", "\n".join(head + scaled) + "\n"))


def test_a_file_of_another_kind_is_named_not_guessed(tmp_path):
    with pytest.raises(InputError, match="not a weather file"):
        read_irradiation(_write(tmp_path, "x.csv", "a,b\n1,2\n"))
    with pytest.raises(InputError, match="not found"):
        read_irradiation(tmp_path / "none.epw")


def test_the_report_states_the_weather_it_used_and_refuses_bad_weather(tmp_path, capsys):
    from sbeh_yield.cli.main import main
    from sbeh_yield.paths import data_dir

    out = tmp_path / "out"
    assert main(["counts", str(data_dir() / "counts" / "sample_counts.csv"), "--out", str(out), "--no-plots",
                 "-q"]) == 0
    assert main(["report", str(out), "--irradiation", str(FILES["epw"]), "--latitude", "45.07",
                 "--longitude", "7.69"]) == 0
    html = (out / "report.html").read_text()
    assert "EPW (pvlib.iotools.read_epw) synthetic.epw.gz" in html
    before = (out / "report.html").stat().st_mtime_ns
    bad = _write(tmp_path, "bad.epw", "\n".join(text("epw").split("\n")[:4000]))
    capsys.readouterr()
    assert main(["report", str(out), "--irradiation", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.epw" in err and "missing hours" in err and err.count("\n") == 1
    assert (out / "report.html").stat().st_mtime_ns == before


def test_run_refuses_bad_weather_before_the_work(tmp_path, capsys):
    from sbeh_yield.cli.main import main
    from sbeh_yield.paths import repo_dir

    bad = _write(tmp_path, "bad.epw", "\n".join(text("epw").split("\n")[:100]))
    assert main(["run", str(repo_dir() / "scenarios" / "campus"), "--out", str(tmp_path / "o"), "-q",
                 "--irradiation", str(bad)]) == 2
    assert "missing hours" in capsys.readouterr().err and not (tmp_path / "o" / "daily.parquet").exists()


def test_a_scenario_names_its_weather_file(tmp_path):
    import shutil

    from sbeh_yield.inputs.scenario import load_scenario
    from sbeh_yield.paths import repo_dir

    folder = tmp_path / "sc"
    shutil.copytree(repo_dir() / "scenarios" / "campus", folder)
    shutil.copy(FILES["sam"], folder / "site.csv.gz")
    toml = folder / "scenario.toml"
    toml.write_text(toml.read_text() + '\n[weather]\nfile = "site.csv.gz"\n')
    assert load_scenario(folder).weather_file == folder / "site.csv.gz"
    toml.write_text(toml.read_text().replace("site.csv.gz", "nowhere.epw"))
    with pytest.raises(InputError, match="file not found") as err:
        load_scenario(folder)
    assert err.value.field == "weather.file"

