"""Scale-out engines and the resumable unit store, on campus with a 30-minute window.

One batch (2 seeds x day types weekday and holiday = 4 units) is run in this process, on the
local process pool (2 workers) and on a real Dask LocalCluster (2 worker processes on
loopback); every report table must be identical. Then a unit's partition is deleted and the
batch run again: only that unit may run, and the tables must not change.
"""

import json
import shutil

import pandas as pd
import pytest

from sbeh_yield.batch import engine, store as unit_store, units as unit_plan
from sbeh_yield.cli.main import main
from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir, repo_dir
from sbeh_yield.batch.run import run_scenario
from sbeh_yield.inputs.scenario import load_scenario

CAMPUS = repo_dir() / "scenarios" / "campus"
BATCH = dict(seeds=2, day_types="weekday,holiday", begin_s=25200.0, end_s=27000.0)  # 07:00-07:30
TABLES = ("crossings", "axles", "hourly", "daily", "classes", "summary", "sizing", "soc", "annual")


def assert_same_tables(a, b):
    for name in TABLES:
        pd.testing.assert_frame_equal(getattr(a, name), getattr(b, name), obj=name)


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The batch in this process (also compiles the kernel once for the workers' cache)."""
    store = tmp_path_factory.mktemp("serial")
    return run_scenario(CAMPUS, **BATCH, engine="local", workers=1, store=store), store


@pytest.fixture(scope="module")
def pooled(tmp_path_factory, serial):
    store = tmp_path_factory.mktemp("pool")
    return run_scenario(CAMPUS, **BATCH, engine="local", workers=2, store=store), store


def test_batch_is_one_unit_per_seed_and_day_type(serial):
    result, store = serial
    assert len(result.units) == 4 and len(result.ran) == 4 and not result.reused
    assert {(u.seed, u.day_type) for u in result.units} == {(s, d) for s in (1, 2) for d in ("weekday", "holiday")}
    for u in result.units:
        folder = store / u.key
        assert sorted(p.name for p in folder.iterdir()) == sorted([f"{p}.parquet" for p in unit_store.PARTS]
                                                                  + ["manifest.json"])
        manifest = json.loads((folder / "manifest.json").read_text())
        assert manifest["key"] == u.key and manifest["unit"]["day_type"] == u.day_type
        assert any(path.endswith("net.xml") for path in manifest["inputs"])
    assert not [p for p in store.iterdir() if p.name.startswith(".")]  # no temporary folders left
    # the day types change the traffic: holiday has no buses (its own route set) and less demand (--scale)
    cr = result.crossings
    cars = cr[cr["vtype_id"] != "bus"].groupby(["day_type", "seed"]).size()
    assert (cars.loc["holiday"] < 0.7 * cars.loc["weekday"]).all()
    assert not (cr.loc[cr["day_type"] == "holiday", "vtype_id"] == "bus").any()
    assert (cr.loc[cr["day_type"] == "weekday", "vtype_id"] == "bus").any()
    # yearly budget: days x energy per simulated day, summed over the day types run
    dt = result.day_types
    per_day = result.daily.groupby(["bump_id", "day_type", "seed"])["energy_wh"].mean()
    year = (per_day * per_day.index.get_level_values("day_type").map(
        {n: d.days_per_year for n, d in dt.items()}).to_numpy()).groupby(level=["bump_id", "seed"]).sum()
    got = result.annual.set_index("bump_id")["energy_wh_per_year_mean"]
    pd.testing.assert_series_equal(got, year.groupby(level="bump_id").mean(), check_names=False, rtol=1e-12)
    assert (result.annual["days_per_year"] == 261).all()


ASSESSMENT = ("window", "exceedance", "uncertainty", "sensitivity", "month_hour", "lifetime", "losses")


def test_the_fanned_out_assessment_is_the_one_call_assessment(serial, pooled):
    """The pool's workers re-harvest the sensitivity a bump at a time and make each unit's loss
    waterfall; the tables are those of :func:`assess` in one call, to the bit, and those of the
    batch run in this process (one call there, the units' loss waterfalls joined)."""
    from sbeh_yield.budgets.assessment import assess

    (a, _), (b, _) = serial, pooled
    sc = b.scenario
    one, _ = assess(b.axles, b.hourly, b.daily, begin_s=BATCH["begin_s"], end_s=BATCH["end_s"], drive="mmr",
                    uncertainty=sc.uncertainty, traffic_factors=sc.traffic_factors, hourly_profile=sc.hourly_profile,
                    day_types={n: sc.day_types[n] for n in b.day_types_run})
    def unstamped(df):  # the batch places its tables on the clock (window_begin_local, ...); assess() has none
        return df.drop(columns=[c for c in df.columns if c.endswith("_local")])

    for name in ASSESSMENT:
        assert len(getattr(b, name)), name
        pd.testing.assert_frame_equal(unstamped(getattr(b, name)), one[name], obj=name, check_exact=True)
        pd.testing.assert_frame_equal(unstamped(getattr(a, name)), one[name], obj=name, check_exact=True)


def test_the_sensitivity_in_shares_is_the_sensitivity_in_one_call(pooled):
    """The re-harvest split into shares of its variants (as a pool runs it) gives the one call's
    table exactly, whatever the sample size."""
    from sbeh_yield.budgets import assessment as am
    from sbeh_yield.budgets.exceedance import uncertainty_sensitivity

    b, _ = pooled
    u = b.scenario.uncertainty
    for chunks in (1, 3, 40):   # 40: more shares than variants (some empty)
        tasks = am.sensitivity_tasks(b.axles, b.daily, drive="mmr", designs=None, uncertainty=u, chunks=chunks,
                                     max_vehicles_per_bump=5)
        assert len(tasks) == chunks * b.daily["design"].nunique() and len(tasks[0].axles)
        joined = am.join_sensitivities(tasks, [am.bump_sensitivity(t) for t in tasks])
        for design, table in joined.items():
            whole = uncertainty_sensitivity(b.axles[b.axles["design"] == design], u, max_vehicles_per_bump=5)
            assert (whole["sample_vehicles"] == 5).any()  # the draws matter
            pd.testing.assert_frame_equal(table, whole, check_exact=True)


def test_unit_losses_join_in_the_one_call_order_whatever_the_seed_order(pooled):
    """A batch planned with seeds (2, 1): its units' loss waterfalls give the one-call table, row
    for row. (The values to 1e-12 only: pandas sums a group in another order when the table's keys
    are not sorted, as the one-call table's are not with seeds (2, 1); each unit's are.)"""
    from sbeh_yield.budgets.assessment import assess, batch_losses, unit_losses

    b, _ = pooled
    order = [(s, d) for d in ("weekday", "holiday") for s in (2, 1)]

    def pick(df, seed, day_type):
        return df[(df["seed"] == seed) & (df["day_type"] == day_type)]

    axles, hourly, daily = (pd.concat([pick(t, s, d) for s, d in order], ignore_index=True)
                            for t in (b.axles, b.hourly, b.daily))
    units = pd.concat([unit_losses(pick(axles, s, d), pick(hourly, s, d)) for s, d in order], ignore_index=True)
    sc = b.scenario
    one, _ = assess(axles, hourly, daily, begin_s=BATCH["begin_s"], end_s=BATCH["end_s"], drive="mmr",
                    uncertainty=sc.uncertainty, day_types={n: sc.day_types[n] for n in b.day_types_run})
    pd.testing.assert_frame_equal(batch_losses(units), one["losses"], check_exact=False, rtol=1e-12, atol=1e-12)


def test_process_pool_gives_the_same_tables(serial, pooled):
    (a, _), (b, store) = serial, pooled
    assert_same_tables(a, b)
    stats = [json.loads((store / u.key / "manifest.json").read_text())["stats"] for u in b.units]
    assert len({s["pid"] for s in stats}) >= 1
    # workers x numba threads <= cores
    assert all(s["numba_threads"] == engine.numba_threads(2) for s in stats)


def test_dask_local_cluster_gives_the_same_tables(serial, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        result = run_scenario(CAMPUS, **BATCH, engine="dask", scheduler=cluster.scheduler_address,
                              store=tmp_path)
    assert len(result.ran) == 4
    assert_same_tables(serial[0], result)
    manifests = [json.loads((tmp_path / u.key / "manifest.json").read_text()) for u in result.units]
    assert {m["provenance"]["engine"] for m in manifests} == {"dask"}
    assert all(m["stats"]["numba_threads"] == engine.numba_threads(2) for m in manifests)


def test_dask_worker_with_two_threads_runs_one_simulation_at_a_time(serial, tmp_path):
    distributed = pytest.importorskip("distributed")
    holiday = {**BATCH, "day_types": "holiday"}
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        result = run_scenario(CAMPUS, **holiday, engine="dask", scheduler=cluster.scheduler_address,
                              store=tmp_path)
    stats = sorted((json.loads((tmp_path / u.key / "manifest.json").read_text())["stats"] for u in result.units),
                   key=lambda s: s["started_unix_s"])
    assert len(stats) == 2 and stats[0]["pid"] == stats[1]["pid"]
    assert stats[0]["ended_unix_s"] <= stats[1]["started_unix_s"]  # the lock queued the second
    ref = serial[0]
    for name in ("crossings", "axles", "daily", "sizing"):
        want = getattr(ref, name)
        want = want[want["day_type"] == "holiday"].reset_index(drop=True)
        pd.testing.assert_frame_equal(getattr(result, name), want, obj=name)


def test_resume_runs_only_the_missing_unit(pooled):
    first, store = pooled
    lost = first.units[2]
    shutil.rmtree(store / lost.key)
    seen = []
    again = run_scenario(CAMPUS, **BATCH, engine="local", workers=2, store=store,
                         on_unit=lambda done, total, unit, stats: seen.append((unit.key, stats is not None)))
    assert again.ran == [lost.key]
    assert sorted(k for k, ran in seen if ran) == [lost.key] and len(seen) == 4
    assert sorted(again.reused) == sorted(u.key for u in first.units if u.key != lost.key)
    assert_same_tables(first, again)
    # nothing missing: nothing runs
    third = run_scenario(CAMPUS, **BATCH, store=store)
    assert third.ran == [] and len(third.reused) == 4


def test_changed_inputs_make_new_keys(tmp_path):
    sc_dir = tmp_path / "campus"
    shutil.copytree(CAMPUS, sc_dir)
    sc = load_scenario(sc_dir)

    def keys(scenario, **kw):
        types = scenario.day_types
        args = dict(day_types=[types["weekday"], types["holiday"]], seeds=[1], designs=[None], drive="mmr",
                    begin_s=0.0, end_s=3600.0)
        args.update(kw)
        return [u.key for u in unit_plan.plan_units(scenario, **args)]

    base = keys(sc)
    assert base == keys(load_scenario(sc_dir)) and len(set(base)) == 2  # stable, and per day type
    assert keys(sc, seeds=[2]) != base
    assert keys(sc, drive="rigid") != base
    assert keys(sc, end_s=7200.0) != base
    # a design file's content is an input
    mine = tmp_path / "mine.toml"
    shutil.copy(data_dir() / "designs" / "paper-prototype.toml", mine)
    own = keys(sc, designs=[str(mine)])
    mine.write_text(mine.read_text() + "\n# edited\n")
    assert keys(sc, designs=[str(mine)]) != own
    # the bus routes feed the weekday, not the holiday
    with open(sc_dir / "bus.rou.xml", "a") as fh:
        fh.write("<!-- changed -->\n")
    changed = keys(load_scenario(sc_dir))
    assert changed[0] != base[0] and changed[1] == base[1]
    # the holiday's demand scale changes its key only; a day count changes no key
    toml = (sc_dir / "scenario.toml").read_text()
    holiday = 'routes = ["traffic.rou.xml"]   # no bus service\nscale = 0.4\n'
    assert holiday in toml and "days_per_year = 251" in toml
    toml = toml.replace(holiday, holiday.replace("0.4", "0.5")).replace("days_per_year = 251", "days_per_year = 250")
    (sc_dir / "scenario.toml").write_text(toml)
    rescaled = keys(load_scenario(sc_dir))
    assert rescaled[0] == changed[0] and rescaled[1] != changed[1]


def test_interrupted_unit_write_leaves_nothing(tmp_path, monkeypatch, serial):
    import sbeh_yield.batch.store as report  # the store writes each partition with write_parquet

    result, src = serial
    unit = result.units[0]
    frames = {p: pd.read_parquet(src / unit.key / f"{p}.parquet") for p in unit_store.PARTS}
    real = report.write_parquet

    def broken(df, path, **kw):
        if path.name == "soc.parquet":
            raise KeyboardInterrupt
        return real(df, path, **kw)

    monkeypatch.setattr(report, "write_parquet", broken)
    store = unit_store.UnitStore(tmp_path)
    with pytest.raises(KeyboardInterrupt):
        store.write(unit, frames, {"key": unit.key})
    assert list(tmp_path.iterdir()) == [] and not store.complete(unit.key)
    monkeypatch.setattr(report, "write_parquet", real)
    store.write(unit, frames, {"key": unit.key})
    assert store.complete(unit.key) and unit_store.pending([unit], store) == []


def test_numba_threads_never_oversubscribe():
    assert engine.numba_threads(1, 2) == 2
    assert engine.numba_threads(2, 2) == 1
    assert engine.numba_threads(3, 2) == 1
    assert engine.numba_threads(4, 16) == 4


def test_engine_choices_are_checked():
    # library errors name the Python parameter; the CLI shows it as its flag (test_cli_engine_options)
    with pytest.raises(InputError, match="^engine: "):
        engine.make_engine("ray")
    with pytest.raises(InputError, match="^scheduler: "):
        engine.make_engine("local", scheduler="tcp://127.0.0.1:8786")
    with pytest.raises(InputError, match="^workers: "):
        engine.make_engine("local", workers=0)


def test_cli_engine_options(tmp_path, capsys):
    assert main(["run", str(CAMPUS), "--out", str(tmp_path), "--engine", "local", "--scheduler",
                 "tcp://127.0.0.1:1"]) == 2
    assert "--scheduler" in capsys.readouterr().err
    assert main(["run", str(CAMPUS), "--out", str(tmp_path), "--day-types", "monday"]) == 2
    err = capsys.readouterr().err
    assert "monday" in err and "--day-types:" in err
    assert main(["run", str(CAMPUS), "--out", str(tmp_path), "--workers", "0"]) == 2
    assert "--workers: must be >= 1" in capsys.readouterr().err
    assert not tmp_path.joinpath("units").exists()


def test_two_designs_are_two_sets_of_units(tmp_path):
    other = tmp_path / "low-load.toml"
    text = (data_dir() / "designs" / "paper-prototype.toml").read_text()
    assert "load_resistance_ohm = 10.5" in text
    other.write_text(text.replace("load_resistance_ohm = 10.5", "load_resistance_ohm = 2.0"))
    result = run_scenario(CAMPUS, seeds=1, design=["paper-prototype", str(other)], begin_s=25200.0,
                          end_s=26100.0, workers=1)
    assert len(result.units) == 2 and {u.design for u in result.units} == {"paper-prototype", str(other)}
    assert result.provenance["design"] == ["low-load", "paper-prototype"]
    energy = result.summary.set_index(["design", "bump_id"])["energy_wh_mean"]
    assert set(energy.index.get_level_values("design")) == {"low-load", "paper-prototype"}
    # the same traffic over both designs; the load resistance changes the harvest
    cr = result.crossings
    pd.testing.assert_frame_equal(cr.iloc[: len(cr) // 2].reset_index(drop=True),
                                  cr.iloc[len(cr) // 2:].reset_index(drop=True))
    assert (energy.loc["low-load"] != energy.loc["paper-prototype"]).all()
    assert set(result.annual["design"]) == {"low-load", "paper-prototype"}


def test_traffic_is_kept_before_the_harvest_and_reused(tmp_path, monkeypatch):
    """A unit that fails after its SUMO run reruns only the harvest; other designs share the traffic."""
    from sbeh_yield.chain import ModelChain

    window = dict(seeds=1, begin_s=25200.0, end_s=25800.0)
    store = tmp_path / "store"
    real = ModelChain.harvest

    def failing(self, *a, **kw):
        raise RuntimeError("harvest failed")

    monkeypatch.setattr(ModelChain, "harvest", failing)
    with pytest.raises(RuntimeError, match="harvest failed"):
        run_scenario(CAMPUS, store=store, **window)
    kept = list((store / "traffic").iterdir())
    assert len(kept) == 1 and sorted(p.name for p in kept[0].iterdir()) == ["axles.parquet", "crossings.parquet",
                                                                             "stats.json"]
    monkeypatch.setattr(ModelChain, "harvest", real)
    again = run_scenario(CAMPUS, store=store, **window)
    stats = unit_store.UnitStore(store).manifest(again.units[0].key)["stats"]
    assert stats["traffic_reused"] is True and stats["crossings"] == len(again.crossings) > 0
    fresh = run_scenario(CAMPUS, store=tmp_path / "fresh", **window)
    assert_same_tables(again, fresh)
    rigid = run_scenario(CAMPUS, store=store, drive="rigid", **window)
    assert unit_store.UnitStore(store).manifest(rigid.units[0].key)["stats"]["traffic_reused"] is True
