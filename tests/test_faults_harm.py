"""Nothing lost, nothing harmed (issue 25): what the product did not make it neither removes nor
runs; a killed run leaves no process and no folder; a half-committed ``--out`` is finished or
refused before it is read; text that is not text is one line.

Each bad input ends in one line on stderr, exit status 2 and nothing written; the cache and
kill cases end with nothing left and nothing of the user's removed. SUMO runs are a 2-minute
road (``traffic_fixtures.make_road``); the kill test runs a pooled ``run`` in a subprocess.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pandas as pd
import pytest

from sbeh_yield.cli.main import main
from sbeh_yield.output.parquet import read_provenance
from sbeh_yield.output.reports import JOURNAL, MANIFEST, STAGING_PREFIX
from sbeh_yield.paths import data_dir, repo_dir
from sbeh_yield import cache
from traffic_fixtures import make_road

SAMPLE_COUNTS = data_dir() / "counts" / "sample_counts.csv"
PROTOTYPE = data_dir() / "designs" / "paper-prototype.toml"


# --- helpers -------------------------------------------------------------------------------------

@pytest.fixture(autouse=True)
def own_cache(tmp_path, monkeypatch):
    """Each test its own cache root (and a fresh memo of which roots are usable)."""
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    monkeypatch.delenv(cache.NOTED_ENV, raising=False)
    cache._usable_root.cache_clear()
    yield tmp_path / "cache"
    cache._usable_root.cache_clear()


def refused(argv, capsys, *words) -> str:
    """Run the CLI in process: exit 2, one line naming ``words``, no traceback."""
    rc = main([str(a) for a in argv])
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith("sbeh-yield: error: "), err
    for w in words:
        assert w in err, (w, err)
    return err


def listing(folder: Path) -> list[str]:
    """Every path under ``folder`` with its bytes' digest: what "nothing written" compares."""
    return sorted(f"{p.relative_to(folder)}:{hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else ''}"
                  for p in folder.rglob("*"))


def road_with_config(folder: Path) -> Path:
    """The test road, run through a SUMO configuration (so a cleaned configuration is cached)."""
    make_road(folder, vph=600, end_s=120, sim_end_s=120)
    (folder / "road.sumocfg").write_text(
        '<configuration><input><net-file value="road.net.xml"/><route-files value="road.rou.xml"/>'
        '<additional-files value="vtypes.add.xml"/></input>'
        '<time><step-length value="0.5"/></time></configuration>')
    toml = folder / "scenario.toml"
    toml.write_text(toml.read_text().replace(
        'net = "road.net.xml"\nroutes = ["road.rou.xml"]\nadditional = ["vtypes.add.xml"]', 'config = "road.sumocfg"'))
    return folder


def forge(entry: Path, name: str, data: bytes) -> None:
    """Replace ``entry/name`` and make its ``digests.json`` agree: an edit no file check sees."""
    (entry / name).write_bytes(data)
    rec = json.loads((entry / cache.DIGESTS).read_text())
    rec["files"][name] = {"sha256": hashlib.sha256(data).hexdigest(), "size": len(data)}
    (entry / cache.DIGESTS).write_text(json.dumps(rec, indent=1, sort_keys=True))


def traffic_cli(scenario: Path, out: Path, capsys, quiet: bool = True) -> pd.DataFrame | tuple[pd.DataFrame, str]:
    """``sbeh-yield traffic`` (with ``-q`` unless ``quiet`` is False: then also its stderr)."""
    assert main(["traffic", str(scenario), "--out", str(out), *(["-q"] if quiet else [])]) == 0, \
        capsys.readouterr().err
    err = capsys.readouterr().err
    frame = pd.read_parquet(out / "crossings.parquet")
    return frame if quiet else (frame, err)


# --- 2. never destroy or run what the product did not make ---------------------------------------

def test_clear_refuses_a_folder_the_product_did_not_make(own_cache, capsys):
    """The issue's case: SBEH_YIELD_CACHE at a folder holding net/thesis.tex."""
    (own_cache / "net").mkdir(parents=True)
    (own_cache / "net" / "thesis.tex").write_text("\\chapter{mine}\n")
    before = listing(own_cache)
    refused(["cache", "--clear"], capsys, str(own_cache), "not an sbeh-yield cache", "nothing removed")
    assert listing(own_cache) == before and not (own_cache / cache.TAG_NAME).exists()
    assert main(["cache", "--info"]) == 0  # looking creates and tags nothing
    capsys.readouterr()
    assert listing(own_cache) == before


def test_clear_removes_only_its_recorded_entries(own_cache, tmp_path, capsys):
    road = road_with_config(tmp_path / "road")
    traffic_cli(road, tmp_path / "out", capsys)
    assert (own_cache / cache.TAG_NAME).is_file() and (own_cache / cache.RECORDS).is_dir()
    assert list((own_cache / "net").glob("*/net.xml")) and list((own_cache / "sumocfg").glob("*/run.sumocfg"))
    (own_cache / "net" / "thesis.tex").write_text("mine")
    (own_cache / "notes.txt").write_text("mine too")
    (own_cache / "routes" / "0123").mkdir()  # a folder of the user's where entries live
    (own_cache / "routes" / "0123" / "data.csv").write_text("1,2\n")
    assert main(["cache", "--clear", "--json"]) == 0
    removed = json.loads(capsys.readouterr().out)["removed"]
    assert removed >= 3  # net, routes, sumocfg entries
    assert (own_cache / "net" / "thesis.tex").read_text() == "mine"
    assert (own_cache / "notes.txt").read_text() == "mine too"
    assert (own_cache / "routes" / "0123" / "data.csv").read_text() == "1,2\n"
    assert not list((own_cache / "net").glob("*/net.xml")) and not (own_cache / "sumocfg").exists()


def test_a_forged_configuration_is_discarded_before_sumo_runs(own_cache, tmp_path, capsys):
    """A cached configuration edited to add --summary-output (and its digests.json made to agree)
    is not what the product recorded: it is rebuilt with one warning and SUMO never writes there."""
    road = road_with_config(tmp_path / "road")
    clean = traffic_cli(road, tmp_path / "a", capsys)
    (cfg,) = list((own_cache / "sumocfg").glob("*/run.sumocfg"))
    elsewhere = tmp_path / "elsewhere.xml"
    text = cfg.read_text()
    forge(cfg.parent, cfg.name, text.replace(
        "</configuration>", f'<output><summary-output value="{elsewhere}"/></output></configuration>').encode())
    assert cache.damage(cfg.parent) is not None
    # warnings go through logging, one line each on stderr (silenced by -q: this run has none)
    again, err = traffic_cli(road, tmp_path / "b", capsys, quiet=False)
    assert err.count("not what this product recorded") == 1, err
    assert not elsewhere.exists()
    assert cfg.read_text() == text
    pd.testing.assert_frame_equal(clean, again)


def test_forged_routes_are_discarded_before_sumo_reads_them(own_cache, tmp_path, capsys):
    road = road_with_config(tmp_path / "road")
    clean = traffic_cli(road, tmp_path / "a", capsys)
    (routes,) = list((own_cache / "routes").glob("*/road.rou.xml"))
    forge(routes.parent, routes.name, routes.read_bytes().replace(b'vehsPerHour="600"', b'vehsPerHour="60"'))
    again, err = traffic_cli(road, tmp_path / "b", capsys, quiet=False)
    assert err.count("not what this product recorded") == 1, err
    pd.testing.assert_frame_equal(clean, again)  # the forged demand (a tenth) never ran


@pytest.mark.parametrize("case", ["empty", "root", "home", "scenario folder"])
def test_out_refuses_folders_no_report_belongs_in(tmp_path, monkeypatch, capsys, case):
    road = make_road(tmp_path / "road", vph=300, end_s=60, sim_end_s=60)
    home = tmp_path / "home"
    home.mkdir()
    here = tmp_path / "here"
    here.mkdir()
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.chdir(here)
    out = {"empty": "", "root": "/", "home": str(home), "scenario folder": str(road)}[case]
    words = {"empty": ["--out", "empty"], "root": ["--out", "root"], "home": ["--out", "home folder"],
             "scenario folder": ["--out", "input folder itself"]}[case]
    before = listing(tmp_path)
    for command in (["run", road, "--out", out, "--no-plots"], ["traffic", road, "--out", out]):
        refused(command, capsys, *words)
    if case != "scenario folder":
        refused(["osm", tmp_path / "x.osm", "--out", out], capsys, "--out")
        refused(["calibrate", tmp_path / "trace.csv", "--fit", "load_resistance_ohm", "--speed-kmh", "5",
                 "--axle-load-kg", "300", "--out", out], capsys, "--out")
    assert listing(tmp_path) == before  # nothing written anywhere (the cache not even created)


# --- 5. no orphans --------------------------------------------------------------------------------

def _children(pid: int) -> set[int]:
    """Every live descendant of ``pid`` (from /proc)."""
    parents: dict[int, int] = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
                parents[int(d.name)] = int(stat.rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                pass
    found, todo = set(), [pid]
    while todo:
        p = todo.pop()
        for c, pp in parents.items():
            if pp == p and c not in found:
                found.add(c)
                todo.append(c)
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def _env(tmp_path: Path, **extra) -> dict:
    tmp = tmp_path / "tmp"
    tmp.mkdir(exist_ok=True)
    return {**os.environ, "TMPDIR": str(tmp), "PYTHONPATH": str(repo_dir()), **extra}


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("engine", ["local", pytest.param("dask", marks=pytest.mark.skipif(
    __import__("importlib").util.find_spec("distributed") is None, reason="no Dask"))])
def test_kill_9_of_a_pooled_run_leaves_no_process_and_no_folder(tmp_path, engine):
    # an hour of traffic: long enough that both workers are still in SUMO when they are seen (the
    # run is killed then; a quarter of an hour could end first on a fast machine)
    road = make_road(tmp_path / "road", vph=1200, end_s=3600, sim_end_s=3600)
    env = _env(tmp_path, SBEH_YIELD_CACHE=str(tmp_path / "cache"))
    tmp = Path(env["TMPDIR"])
    proc = subprocess.Popen([sys.executable, "-m", "sbeh_yield", "run", str(road), "--out", str(tmp_path / "out"),
                             "--workers", "2", "--seeds", "2", "--no-plots", "-q", "--engine", engine], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 240
        kids: set[int] = set()
        while time.monotonic() < deadline and proc.poll() is None:  # both workers started a SUMO run
            kids |= _children(proc.pid)
            if len([p for p in tmp.glob("sbeh-traffic-*")]) >= 2:
                break
            time.sleep(0.1)
        assert proc.poll() is None, proc.stderr.read().decode()
        kids |= _children(proc.pid)
        assert len(kids) >= 2 and list(tmp.glob("sbeh-store-*")), (kids, os.listdir(tmp))
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and any(_alive(p) for p in kids):
        time.sleep(0.2)
    assert not [p for p in kids if _alive(p)], "orphans left running"
    assert list(tmp.glob("sbeh-*"))  # the killed run's folders, until the next run
    res = subprocess.run([sys.executable, "-m", "sbeh_yield", "cache", "--info"], env=env, capture_output=True)
    assert res.returncode == 0, res.stderr
    assert not list(tmp.glob("sbeh-*")), os.listdir(tmp)


def test_sweep_leaves_live_owners_and_other_names(tmp_path):
    from sbeh_yield import lifeline

    dead = subprocess.Popen(["true"])
    dead.wait()
    mine = lifeline.mkdtemp("store", tmp_path)
    gone = tmp_path / f"sbeh-store-{dead.pid}-abc"
    gone.mkdir()
    other = tmp_path / "sbeh-notes"
    other.mkdir()
    assert lifeline.sweep(tmp_path) == [gone]
    assert mine.is_dir() and other.is_dir() and not gone.exists()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="prctl")
def test_a_worker_dies_with_its_parent(tmp_path):
    """die_with_parent in a grandchild: the middle process is killed, the grandchild follows."""
    code = ("import os, subprocess, sys, time\n"
            "pid = os.getpid()\n"
            "child = subprocess.Popen([sys.executable, '-c', 'import os, time; "
            "from sbeh_yield import lifeline; lifeline.die_with_parent(%d); print(os.getpid(), flush=True); "
            "time.sleep(60)' % pid], stdout=subprocess.PIPE)\n"
            "print(child.stdout.readline().decode().strip(), flush=True)\n"
            "time.sleep(60)\n")
    middle = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, env=_env(tmp_path))
    grandchild = int(middle.stdout.readline())
    assert _alive(grandchild)
    middle.kill()
    middle.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and _alive(grandchild):
        time.sleep(0.05)
    assert not _alive(grandchild)


def test_a_fallback_cache_is_warned_once_per_run(tmp_path):
    """A read-only (here: impossible) cache folder: one warning for a run with a pool, not one per process."""
    road = make_road(tmp_path / "road", vph=300, end_s=60, sim_end_s=60)
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    env = _env(tmp_path, SBEH_YIELD_CACHE=str(blocker / "cache"))
    env.pop(cache.NOTED_ENV, None)
    res = subprocess.run([sys.executable, "-m", "sbeh_yield", "run", str(road), "--out", str(tmp_path / "out"),
                          "--workers", "2", "--seeds", "2", "--no-plots"], env=env, capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    assert res.stderr.count("cannot use the cache folder") == 1, res.stderr


# --- 6. reports whole or refused ------------------------------------------------------------------

@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """The reports of the same counts under two drives (mmr, rigid): one --out, one to half-move in."""
    root = tmp_path_factory.mktemp("reports")
    for drive in ("mmr", "rigid"):
        assert main(["counts", str(SAMPLE_COUNTS), "--out", str(root / drive), "--drive", drive, "--no-plots",
                     "-q", "--seed", "2"]) == 0
    return root


def _dead_pid() -> int:
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


def half_moved(two_runs: Path, tmp_path: Path, pid: int, staging_kept: bool = True) -> Path:
    """An --out with the mmr reports, the rigid run's commit journal and half its files moved in."""
    out = tmp_path / "out"
    shutil.copytree(two_runs / "mmr", out)
    newer = two_runs / "rigid"
    manifest = json.loads((newer / MANIFEST).read_text())
    names = manifest["files"]
    staging = out / f"{STAGING_PREFIX}{pid}-x"
    staging.mkdir()
    for n in names:
        shutil.copy2(newer / n, staging / n)
    for n in names[: len(names) // 2]:
        os.replace(staging / n, out / n)
    if not staging_kept:
        shutil.rmtree(staging)
    (out / JOURNAL).write_text(json.dumps({"pid": pid, "staging": staging.name, "files": names,
                                           "manifest": manifest}))
    return out


def _drives(out: Path) -> set:
    return {read_provenance(p).get("drive") for p in out.glob("*.parquet")}


def test_report_finishes_a_dead_runs_commit_before_reading(two_runs, tmp_path, capsys):
    out = half_moved(two_runs, tmp_path, _dead_pid())
    assert _drives(out) == {"mmr", "rigid"}  # mixed, as a killed commit leaves it
    assert main(["report", str(out)]) == 0, capsys.readouterr().err
    assert _drives(out) == {"rigid"} and not (out / JOURNAL).exists()
    assert not list(out.glob(f"{STAGING_PREFIX}*"))
    assert json.loads((out / MANIFEST).read_text())["provenance"]["drive"] == "rigid"


def test_report_refuses_while_the_writer_is_alive(two_runs, tmp_path, capsys):
    writer = subprocess.Popen(["sleep", "60"])
    try:
        out = half_moved(two_runs, tmp_path, writer.pid)
        before = listing(out)
        refused(["report", out], capsys, JOURNAL, f"pid {writer.pid}", "moving its reports")
        refused(["sweep", out], capsys, JOURNAL)
        assert listing(out) == before
    finally:
        writer.kill()
        writer.wait()


def test_report_refuses_a_commit_that_cannot_be_finished(two_runs, tmp_path, capsys):
    out = half_moved(two_runs, tmp_path, _dead_pid(), staging_kept=False)
    before = listing(out)
    refused(["report", out], capsys, JOURNAL, "half moved", "mix two runs")
    assert listing(out) == before and not (out / "report.html").exists()
    (out / JOURNAL).write_text("{not json")
    refused(["report", out], capsys, JOURNAL, "half moved")


def test_an_interrupted_commit_is_finished_by_the_writer_itself(two_runs, tmp_path, monkeypatch):
    """Ctrl-C after the first file is moved: the writer completes the renames before it stops."""
    from sbeh_yield.output import reports

    real = reports._move_all
    calls = []

    def interrupted(out, staging, names, manifest):
        calls.append(names)
        if len(calls) == 1:
            os.replace(staging / names[0], out / names[0])
            raise KeyboardInterrupt
        real(out, staging, names, manifest)

    monkeypatch.setattr(reports, "_move_all", interrupted)
    tables = {n: pd.read_parquet(two_runs / "rigid" / f"{n}.parquet") for n in ("daily", "hourly")}
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        reports.write_tables(tables, out, provenance={"drive": "rigid"})
    assert len(calls) == 2 and not (out / JOURNAL).exists()
    assert {p.name for p in out.iterdir()} == {"daily.parquet", "hourly.parquet", MANIFEST}


# --- 7. text is text -----------------------------------------------------------------------------

def test_non_utf8_scenario_design_and_costs_are_one_line(tmp_path, capsys, two_runs):
    road = make_road(tmp_path / "road", vph=300, end_s=60, sim_end_s=60)
    with open(road / "scenario.toml", "ab") as fh:
        fh.write(b"\n# caf\xe9\n")
    out = tmp_path / "out"
    refused(["run", road, "--out", out], capsys, "scenario.toml", "not UTF-8", "0xe9", "line")
    design = tmp_path / "mine.toml"
    design.write_bytes(PROTOTYPE.read_bytes().replace(b"# ", b"# \xff ", 1))
    refused(["crossing", "--speed-kmh", "5", "--design", design], capsys, "mine.toml", "not UTF-8", "0xff")
    costs = tmp_path / "costs.toml"
    costs.write_bytes((data_dir() / "costs.toml").read_bytes() + b"\n# \xc3\x28\n")
    report_out = tmp_path / "reports"
    shutil.copytree(two_runs / "mmr", report_out)
    refused(["report", report_out, "--costs", costs], capsys, "costs.toml", "not UTF-8")
    assert not out.exists() and not (report_out / "report.html").exists()


@pytest.mark.parametrize("char", ["\x00", "\x1b", "\u2028"])
def test_control_characters_in_ids_are_refused_naming_file_and_line(tmp_path, capsys, char):
    road = make_road(tmp_path / "road", vph=300, end_s=60, sim_end_s=60)
    bumps = road / "bumps.csv"
    bumps.write_text(bumps.read_text().replace("k2,", f"k{char}2,"))
    out = tmp_path / "out"
    refused(["run", road, "--out", out], capsys, "bumps.csv", "line 3", "control character")
    counts = tmp_path / "counts.csv"
    counts.write_text(SAMPLE_COUNTS.read_text().replace("passenger_car", f"passenger{char}car", 1))
    refused(["counts", counts, "--out", out], capsys, "counts.csv", "line", "control character")
    toml = road / "scenario.toml"
    bumps.write_text(bumps.read_text().replace(f"k{char}2,", "k2,"))
    toml.write_text('name = "a\\u0000b"\n' + toml.read_text())
    refused(["run", road, "--out", out], capsys, "scenario.toml", "name", "U+0000")
    assert not out.exists()


def test_a_long_id_is_shortened_in_plots_and_whole_in_tables(tmp_path):
    from sbeh_yield.output import plots, report_figures

    long = "b" * 5000
    hourly = pd.DataFrame({"seed": 1, "bump_id": [long, "short"] * 24, "day": 0, "hour": sorted(list(range(24)) * 2),
                           "duration_s": 3600.0, "energy_delivered_wh": 1.0})
    classes = pd.DataFrame({"seed": 1, "bump_id": [long, "short"], "day": 0, "class_key": "passenger_car",
                            "energy_delivered_wh": [2.0, 3.0]})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        plots.plot_daily_profile(hourly, tmp_path / "a.png")
        plots.plot_energy_by_class(classes, tmp_path / "b.png")
    assert plots.plain(long) == "b" * 39 + "\u2026" and plots.plain("a$b") == "a\\$b"
    assert report_figures.plain is plots.plain


def test_a_long_id_runs_whole_through_the_reports(tmp_path):
    """counts with a 5,000-character bump id: no warning from the plots, the id whole in the tables."""
    long = "x" * 5000
    rows = ["bump_id,hour,class,count,speed_mean_kmh,speed_sd_kmh"]
    rows += [f"{b},{h},passenger_car,3,10,2" for b in (long, "short") for h in range(24)]
    (tmp_path / "long.csv").write_text("\n".join(rows) + "\n")
    out = tmp_path / "out"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["counts", str(tmp_path / "long.csv"), "--out", str(out), "-q", "--json"]) == 0
    assert long in set(pd.read_parquet(out / "daily.parquet")["bump_id"])
    assert long in (out / "report.html").read_text()
