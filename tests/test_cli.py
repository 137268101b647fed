"""Command-line habits every command shares: --version, python -m, -q/-v, --json, flags in errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from sbeh_yield import __version__
from sbeh_yield.cli.main import COMMANDS, main
from sbeh_yield.paths import data_dir


def test_version_and_python_dash_m():
    out = subprocess.run([sys.executable, "-m", "sbeh_yield", "--version"], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == f"sbeh-yield {__version__}"


def test_the_program_exits_with_mains_code_and_its_reports_whole(tmp_path):
    """``python -m sbeh_yield`` (and the ``sbeh-yield`` script, the same function) exits with the
    code :func:`main` returned; the exit without the last garbage collections loses nothing."""
    bad = subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(tmp_path / "missing"), "--out",
                          str(tmp_path / "o")], capture_output=True, text=True)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "missing" in bad.stderr
    from sbeh_yield.paths import data_dir

    out = tmp_path / "counts"
    ok = subprocess.run([sys.executable, "-m", "sbeh_yield", "counts", str(data_dir() / "counts" / "sample_counts.csv"),
                         "--out", str(out), "--no-plots", "-q"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    import pandas as pd

    daily = pd.read_parquet(out / "daily.parquet")  # complete Parquet files: footers written
    assert len(daily) and (daily["energy_wh"] > 0).all()


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_takes_quiet_and_verbose(command, capsys):
    with pytest.raises(SystemExit) as exit_:
        main([command, "--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert "-q, --quiet" in text and "-v, --verbose" in text


def test_the_parser_imports_no_plotting_nor_the_kernel():
    code = ("import sys; from sbeh_yield.cli.main import build_parser; build_parser(); "
            "print(sorted(m for m in ('matplotlib', 'numba', 'pandas', 'libsumo') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_counts_json_is_the_bump_table_alone(tmp_path, capsys):
    assert main(["counts", str(data_dir() / "counts" / "sample_counts.csv"), "--out", str(tmp_path), "--no-plots",
                 "--json", "-q"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["bump_id"] for r in rows] == ["b1"] and rows[0]["energy_delivered_kwh_per_day_p50"] > 0
    # the headline's names (sbeh_yield.output.headline): delivered P50/P90 first, generator energy named as such
    keys = list(rows[0])
    assert keys[1:3] == ["energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90"]
    assert {"vehicles_per_day", "generator_energy_kwh_per_day", "delivered_share_by_class", "devices_run"} <= set(keys)
    # numbers and arrays, not comma-joined strings; rounded to 3 significant digits, no float noise
    r = rows[0]
    assert isinstance(r["devices_run"], list) and isinstance(r["delivered_share_by_class"], dict)
    assert all(isinstance(v, float) for v in r["delivered_share_by_class"].values())
    numbers = [v for k, v in r.items() if isinstance(v, float)] + list(r["delivered_share_by_class"].values())
    assert all(v == 0 or abs(v) >= 1e-6 for v in numbers)
    assert all(float(f"{v:.3g}") == v for v in numbers)


def test_library_parameters_show_as_flags(tmp_path, capsys):
    assert main(["counts", str(data_dir() / "counts" / "sample_counts.csv"), "--out", str(tmp_path),
                 "--seed", "-5"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("sbeh-yield: error: --seed: must be an integer in [0, 2147483647], got -5")
    assert not any(tmp_path.iterdir())
