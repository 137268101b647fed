"""`sbeh-yield crossing`: JSON summary, Parquet trace with units, plot, one-line errors."""

import json

import pandas as pd
import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.output.parquet import read_provenance, read_units


def test_json_summary(capsys):
    assert main(["crossing", "--speed-kmh", "5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("energy_j", "energy_load_j", "peak_power_w", "tire_work_j", "ledger_residual_j"):
        assert key in out
    assert 0 < out["energy_load_j"] < out["energy_j"] < out["tire_work_j"]
    assert abs(out["ledger_residual_j"]) < 5e-3 * out["tire_work_j"]


def test_trace_and_plot(tmp_path, capsys):
    trace, png = tmp_path / "t.parquet", tmp_path / "t.png"
    assert main(["crossing", "--speed-kmh", "10", "--drive", "rigid", "--trace", str(trace), "--plot", str(png)]) == 0
    df = pd.read_parquet(trace)
    assert df["time_s"].is_monotonic_increasing and len(df) > 50
    assert read_units(trace)["power_w"] == "W"
    assert read_provenance(trace)["drive"] == "rigid"
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("args,needle", [
    (["--speed-kmh", "0"], "--speed-kmh"),
    (["--speed-kmh", "nan"], "--speed-kmh"),
    (["--speed-kmh", "5", "--axle", "no-such-axle"], "no-such-axle"),
    (["--speed-kmh", "5", "--design", "no-such-design"], "no-such-design"),
    (["--speed-kmh", "5", "--axle-load-kg", "-3"], "--axle-load-kg"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, args, needle):
    trace = tmp_path / "t.parquet"
    assert main(["crossing", *args, "--trace", str(trace)]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1 and "Traceback" not in err
    assert not trace.exists()


def test_tire_choice_and_plot_of_both_tires(tmp_path, capsys):
    """--tire enveloping on the paper's axle: a 15-25 cm patch, less energy than its point
    follower (the axle model's own tire); --plot draws both tires."""
    assert main(["crossing", "--speed-kmh", "2", "--json"]) == 0
    point = json.loads(capsys.readouterr().out)
    png = tmp_path / "both.png"
    assert main(["crossing", "--speed-kmh", "2", "--tire", "enveloping", "--json", "--plot", str(png)]) == 0
    env = json.loads(capsys.readouterr().out)
    assert point["tire"] == "point" and point["contact_length_m"] == 0.0
    assert env["tire"] == "enveloping" and 0.15 < env["contact_length_m"] < 0.25
    assert env["energy_j"] < point["energy_j"] and env["peak_power_w"] < point["peak_power_w"]
    assert abs(env["ledger_residual_j"]) < 5e-3 * env["tire_work_j"]
    assert png.stat().st_size > 10_000
