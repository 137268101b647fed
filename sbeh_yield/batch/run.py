"""A scenario run: a batch of units, each SUMO traffic -> the model chain, combined into one result.

A run is a batch of units (:mod:`sbeh_yield.batch.units`), one per (seed, day type, design):
:func:`run_unit` runs one (SUMO traffic of its day type, then :class:`sbeh_yield.chain.ModelChain`);
:func:`run_scenario` loads and checks the scenario once (every input, before any work), plans
the batch, runs the units missing from the store on an engine (a local process pool by default,
Dask on a cluster) with the loaded scenario, writes each unit's Parquet partition as it
finishes, and combines the partitions into one :class:`sbeh_yield.results.RunResult` (with the
summaries across seeds and the yearly budget). A unit's traffic tables are kept in the store
(``<store>/traffic/<key>/``) as soon as SUMO is done, before the harvest: a unit that fails
after its simulation, and every other design of the same traffic, reuse them.
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import shutil
import tempfile
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import Callable, Sequence

import pandas as pd

from sbeh_yield import lifeline
from sbeh_yield import __version__
from sbeh_yield.batch import accounting, engine as eng
from sbeh_yield.batch.store import PARTS, UnitStore, pending
from sbeh_yield.batch.units import Unit, plan_units, unit_inputs, unit_key
from sbeh_yield.budgets import assessment as am
from sbeh_yield.budgets import energy as budget
from sbeh_yield.budgets.annual import annual_budget
from sbeh_yield.budgets.demand_fit import demand_fit
from sbeh_yield.chain import ModelChain, bump_designs, check_drive
from sbeh_yield.harvest import compiling
from sbeh_yield.inputs.vehicles import default_tire
from sbeh_yield.errors import InputError
from sbeh_yield.hashing import code_digest, text_digest
from sbeh_yield.inputs import daytypes
from sbeh_yield.inputs.design import design_path
from sbeh_yield.budgets import calendar_year as cy
from sbeh_yield.inputs import calendar
from sbeh_yield.inputs.clock import HOW_TO_STATE, override, whole_hours
from sbeh_yield.inputs.scenario import Scenario, load_scenario, with_clock
from sbeh_yield.inputs.validate import check_period, check_seed_count
from sbeh_yield.io import share_mode
from sbeh_yield.output.parquet import write_parquet
from sbeh_yield.output.progress import BatchProgress, log, step
from sbeh_yield.output.software import versions
from sbeh_yield.results import RunResult
from sbeh_yield.traffic.driver import fork_is_safe
from sbeh_yield.traffic import counted_routes
from sbeh_yield.traffic.layer import run_traffic

#: The traffic tables a unit keeps in the store before its harvest.
TRAFFIC_PARTS = ("crossings", "axles")
#: Shortest period [s] worth a forked SUMO: beside it this process loads the harvest kernel
#: (numba; benchmarks/README.md) and parses the output; SUMO's time in a shorter period
#: is mostly its network load, and such a period rarely has an axle to harvest (an empty one
#: has none: the kernel would be loaded for nothing).
FORK_MIN_PERIOD_S = 60.0


def fork_sumo(runner, n_units: int, period_s: float, *, fork_safe: Callable[[], bool] | None = None) -> bool:
    """The batch's one execution choice: whether its units' SUMO steps in a forked child while
    the process running the unit loads the harvest kernel and parses SUMO's output.

    Yes when the units run in this process (a pool's or a cluster's workers fill the cores
    already), there is a second core, a fork is safe here
    (``fork_safe()``, default :func:`sbeh_yield.traffic.driver.fork_is_safe`) and the period has
    work to overlap (:data:`FORK_MIN_PERIOD_S`); else SUMO steps in the process that runs the unit.
    """

    runs_here = getattr(runner, "runs_here", lambda n: False)(n_units)
    return (runs_here and eng.cores() >= 2 and period_s >= FORK_MIN_PERIOD_S
            and (fork_safe or fork_is_safe)())


def choose_seeds(scenario, n: int | None) -> tuple[int, ...]:
    """The first ``n`` of the scenario's seeds, continued with consecutive integers if it lists fewer."""
    seeds = list(scenario.seeds) or [1]
    if n is None:
        return tuple(seeds)
    check_seed_count(n)
    while len(seeds) < n:
        seeds.append(seeds[-1] + 1)
    return tuple(seeds[:n])


def _design_choices(design) -> list[str | None]:
    """Unit design choices: None (each bump's own), one name/path, or several."""
    if design is None:
        return [None]
    names = [design] if isinstance(design, (str, Path)) else list(design)
    if not names:
        return [None]
    out = []
    for n in names:
        if n is None:
            raise InputError("give design names, or none for each bump's own design", field="design")
        path = design_path(n)
        out.append(str(path.resolve()) if Path(n).suffix == ".toml" or Path(n).exists() else str(n))
    return list(dict.fromkeys(out))


def traffic_key(unit: Unit, scenario, day_type) -> str:
    """Key of a unit's traffic: the unit's key with no design choice and no drive (they do not change SUMO)."""
    return unit_key(replace(unit, design=None, drive="traffic", key=""), scenario, day_type)


def run_unit(unit, progress: Callable[[float, int], None] | None = None, *, scenario: Scenario,
             designs: dict, traffic_store: str | None = None, fork: bool = False
             ) -> tuple[dict[str, pd.DataFrame], dict]:
    """One unit end to end: SUMO traffic of its day type, then the model chain.

    Parameters
    ----------
    unit : :class:`sbeh_yield.batch.units.Unit`
    progress : ``progress(sim_time_s, crossings_so_far)`` during the SUMO run.
    scenario : the batch's scenario, loaded once by :func:`run_scenario`.
    designs : ``{unit design choice: {bump_id: Design}}`` of the batch.
    traffic_store : folder where the unit's traffic tables are kept once SUMO is done (and
        found again); None: not kept.
    fork : SUMO steps in a forked child while this process loads the harvest kernel
        (:func:`fork_sumo`); else in this process.

    Returns
    -------
    frames : dict
        ``crossings, axles, hourly, daily, classes, sizing, soc, losses``; each carries ``seed``
        and ``day_type``; the budget and sizing tables also ``design`` (the bump's design name);
        ``losses`` is the unit's loss waterfall (:func:`sbeh_yield.budgets.assessment.unit_losses`).
    stats : dict
        ``crossings, axles, vehicles_inserted, teleports, traffic_wall_s``, ``traffic`` (the
        traffic layer's accounting, :attr:`TrafficResult.stats`) and ``sumo_log`` (SUMO's
        warnings and errors by kind, :meth:`sbeh_yield.traffic.driver.SumoLog.summary`).
    """
    day_type = scenario.day_types[unit.day_type]
    chain = ModelChain(designs[unit.design], unit.drive, labels={"day_type": unit.day_type}, label_design=True)
    crossings, axles, stats = _traffic(unit, scenario, day_type, progress, traffic_store, fork,
                                       chain.warm_up)
    cr = crossings.copy()
    cr.insert(0, "seed", unit.seed)
    cr.insert(1, "day_type", unit.day_type)
    frames = {"crossings": cr, **chain.run(axles, cr, begin_s=unit.begin_s, end_s=unit.end_s, seed=unit.seed)}
    frames["losses"] = am.unit_losses(frames["axles"], frames["hourly"], chain.devices, chain.battery)
    return frames, {**stats, "crossings": len(cr), "axles": len(frames["axles"])}


def _traffic(unit, scenario, day_type, progress, traffic_store, fork: bool, while_waiting
             ) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """The unit's crossings and axles: from the traffic store, or SUMO (then kept there;
    ``fork``, ``while_waiting``: see :func:`sbeh_yield.traffic.layer.run_traffic`)."""

    folder = None if traffic_store is None else Path(traffic_store) / "traffic" / traffic_key(unit, scenario, day_type)
    if folder is not None and (folder / "stats.json").is_file():
        stats = json.loads((folder / "stats.json").read_text())
        tables = [pd.read_parquet(folder / f"{n}.parquet") for n in TRAFFIC_PARTS]
        return tables[0], tables[1], {**stats, "traffic_reused": True}
    with lifeline.temporary_folder("unit") as work:
        sc = daytypes.scenario_for(scenario, day_type, Path(work))
        traffic = run_traffic(sc, unit.seed, progress=progress, begin_s=unit.begin_s, end_s=unit.end_s,
                              fork_sumo=fork, while_waiting=while_waiting)
    stats = {**{k: v for k, v in traffic.stats.items() if k not in ("crossings", "axles")},
             "vehicles_inserted": traffic.vehicles_inserted, "teleports": traffic.teleports,
             "traffic_wall_s": traffic.wall_s, "traffic": traffic.stats, "sumo_log": traffic.sumo_log.summary()}
    if folder is not None:
        _keep_traffic(folder, traffic.crossings, traffic.axles, stats)
    return traffic.crossings, traffic.axles, stats


def _keep_traffic(folder: Path, crossings: pd.DataFrame, axles: pd.DataFrame, stats: dict) -> None:
    """Write the traffic tables into ``folder`` (a temporary folder renamed into place); best effort."""
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name[:16]}.{os.getpid()}.", suffix=".part", dir=folder.parent))
        try:
            write_parquet(crossings, tmp / "crossings.parquet", table="crossings")
            write_parquet(axles, tmp / "axles.parquet", table="axles")
            (tmp / "stats.json").write_text(json.dumps(stats, sort_keys=True, default=str))
            share_mode(tmp, folder=True)
            try:
                os.rename(tmp, folder)
            except OSError:  # another unit kept the same traffic first
                pass
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    except OSError:  # the store cannot take it (e.g. not shared with a Dask worker): only a cache
        pass


def combine(store: UnitStore, units: Sequence, day_types: dict, read: dict | None = None,
            partitions: dict | None = None) -> dict[str, pd.DataFrame]:
    """The batch's tables from its store partitions (in batch order), with summaries and the year;
    ``read``: parts already combined (:func:`combine_part`); ``partitions``: partitions already
    read, by (unit key, part).

    Always read back from the partitions, so a batch gives the same tables whichever engine ran
    it and whether its units were run now or found in the store.
    """
    out = dict(read or {})
    for part in PARTS:
        if part not in out:
            out[part] = combine_part(store, units, part, partitions)
    rows = []
    for (design, day_type), g in out["daily"].groupby(["design", "day_type"], sort=False):
        s = budget.seed_summary(g)
        s.insert(0, "day_type", day_type)
        s.insert(1, "design", design)
        rows.append(s)
    out["summary"] = pd.concat(rows, ignore_index=True)
    out["annual"] = annual_budget(out["daily"], day_types)
    return out


def combine_part(store: UnitStore, units: Sequence, part: str, partitions: dict | None = None) -> pd.DataFrame:
    """One table of the batch from its units' partitions, in batch order (``partitions``: those
    already read, by (unit key, part))."""
    partitions = partitions or {}
    frames = [partitions[(u.key, part)] if (u.key, part) in partitions else store.read(u.key, part) for u in units]
    frames = [f for f in frames if len(f)] or frames[:1]
    return pd.concat(frames, ignore_index=True)


def run_scenario(scenario_dir: str | Path | Scenario, *, seeds: int | None = None,
                 design: str | Sequence[str] | None = None, drive: str = "mmr",
                 progress: bool | Callable[[object, float, int], None] | None = None,
                 begin_s: float | None = None, end_s: float | None = None,
                 day_types: str | Sequence[str] | None = None, engine="local",
                 workers: int | None = None, scheduler=None, store: str | Path | None = None,
                 on_unit: Callable[[int, int, object, dict | None], None] | None = None,
                 start=None, timezone: str | None = None, country: str | None = None) -> RunResult:
    """Run a scenario end to end as a batch of units.

    Parameters
    ----------
    scenario_dir : folder with ``scenario.toml`` (or a loaded :class:`~sbeh_yield.inputs.scenario.Scenario`).
    seeds : number of seeds to run (default: all the scenario lists).
    design : design name or path for every bump, or several (one batch each); default: each bump's own.
    drive : ``"mmr"`` or ``"rigid"``.
    progress : True: a progress bar over the batch's simulated time with its ETA
        (:class:`sbeh_yield.output.progress.BatchProgress`, tqdm: a widget in a notebook, text on stderr);
        a callable: ``progress(unit, sim_time_s, crossings_so_far)`` while each unit's SUMO runs,
        wherever it runs (this process, pool or Dask workers); None or False: nothing.
    begin_s, end_s : override the simulated period [s].
    day_types : day type names (a list or ``"a,b"``), ``"all"``, or None for the scenario's first.
    engine : ``"local"`` (process pool; one unit runs in this process), ``"dask"``, or an engine object.
    workers : local pool size or LocalCluster workers (default: one per core).
    scheduler : Dask scheduler address or ``distributed.Client`` (``engine="dask"``; None: a LocalCluster).
    store : folder of the unit partitions; units found complete there are not run again.
        None: a temporary folder, removed afterwards.
    on_unit : ``on_unit(done, total, unit, stats)`` after each unit (``stats`` None if reused).
    start, timezone, country : override the scenario's ``[clock]`` (:func:`sbeh_yield.inputs.clock.override`):
        the ISO 8601 local time of simulation time 0, its IANA time zone, the public holidays' country.
    """
    check_drive(drive)
    if seeds is not None:
        check_seed_count(seeds)  # before anything is read or made
    runner = eng.make_engine(engine, workers=workers, scheduler=scheduler)
    with step("scenario loaded and checked"):
        scenario = scenario_dir if isinstance(scenario_dir, Scenario) else load_scenario(scenario_dir)
        scenario = with_clock(scenario, override(scenario.clock, start, timezone, country))
        seed_list = choose_seeds(scenario, seeds)
        all_types = scenario.day_types
        chosen = daytypes.select(all_types, day_types)
        choices = _design_choices(design)
        sets = {c: bump_designs(scenario.bumps, c, scenario.designs) for c in choices}
        begin, end = check_period(scenario.begin_s if begin_s is None else begin_s,
                                  scenario.end_s if end_s is None else end_s)
    if scenario.demand is not None and scenario.demand.needs_routes:  # after every check, before the units
        with step("routes sampled to the [demand] counts (or found in the cache)"):
            scenario = counted_routes.sampled_scenario(scenario)
    with step("units planned"):
        units = plan_units(scenario, chosen, seed_list, choices, drive, begin, end)
    lifeline.sweep()  # temporary folders of killed runs
    with lifeline.temporary_folder("store") as tmp:
        st = UnitStore(store if store is not None else tmp)
        st.clean()
        todo = pending(units, st)
        todo_keys = {u.key for u in todo}
        reused = [u.key for u in units if u.key not in todo_keys]
        log.info("%d unit(s): %d to run on the %s engine, %d found in %s", len(units), len(todo),
                 getattr(runner, "name", type(runner).__name__), len(reused), st.root)
        done = 0
        partitions: dict = {}  # (unit key, part) -> the partition read back
        if on_unit is not None:
            for u in units:
                if u.key not in todo_keys:
                    done += 1
                    on_unit(done, len(units), u, None)
        work = functools.partial(run_unit, scenario=scenario, designs=sets, traffic_store=str(st.root.resolve()),
                                 fork=fork_sumo(runner, len(todo), end - begin))
        keep = functools.partial(_keep_unit, store=str(st.root.resolve()), scenario=scenario,
                                 engine=getattr(runner, "name", type(runner).__name__), code=code_digest())
        bar = BatchProgress(todo, total_units=len(units)) if progress is True else None
        report = bar if progress is True else (progress or None)
        if isinstance(runner, eng.LocalEngine) and todo and not runner.runs_here(len(todo)) \
                and not compiling.kernel_cached():
            _compile_here(sets[choices[0]], drive, scenario)
        with _session(runner, len(todo)) as run_on:  # the units, then the assessment's tasks
            # where the workers see the store, each writes its units' partitions (the tables
            # need not travel, nor this process write them while the workers run)
            with step(f"{len(todo)} unit(s) run"), (bar or contextlib.nullcontext()):
                for unit, (frames, stats) in run_on(todo, work, report,
                                                    keep if getattr(runner, "shares_files", False) else None):
                    if frames is not None:
                        keep(unit, frames, stats)
                    # read back now, while the other units run: the batch's tables come from the
                    # partitions whatever ran them, and the tail after the last unit is shorter
                    partitions.update({(unit.key, p): st.read(unit.key, p) for p in PARTS})
                    done += 1
                    if bar is not None:
                        bar.unit_done(unit, stats)
                    log.info("unit %s done: %s crossings in %.1f s", unit.label(), f"{stats.get('crossings', 0):,}",
                             stats.get("wall_s", float("nan")))
                    if on_unit is not None:
                        on_unit(done, len(units), unit, stats)
            with step("tables combined from the store"):
                read = {p: combine_part(st, units, p, partitions) for p in ("axles", "daily")}
                sensitivity = _submit_sensitivity(run_on, _task_workers(runner, len(todo)), read["axles"],
                                                  read["daily"], scenario, sets, drive)
                tables = combine(st, units, all_types, read, partitions)  # while the workers re-harvest
                stats_of = {u.key: st.manifest(u.key).get("stats", {}) for u in units}
            with step("assessment (window, exceedance, uncertainty, seasons, lifetime, losses)"):
                assessed, notes = _assess(sensitivity, tables, scenario, sets, chosen, begin, end, drive)
    tables.update(assessed)
    tables["demand_fit"] = _demand_fit(scenario, tables["crossings"], units, stats_of, begin, end)
    clock = scenario.run_clock()
    tables, clock_notes = on_calendar(tables, scenario, clock, chosen, begin, end)
    notes = clock_notes + notes
    first = sets[choices[0]]
    provenance = {
        "scenario": scenario.name, "scenario_dir": str(scenario.dir), "seeds": list(seed_list),
        "design": sorted({d.name for s in sets.values() for d in s.values()}), "drive": drive,
        "begin_s": begin, "end_s": end, "day_types": [d.name for d in chosen],
        "days_per_year": {d.name: d.days_per_year for d in chosen},
        "config_hash": text_digest("".join(u.key for u in units)),
        "unit_keys": [u.key for u in units], "assessment_notes": notes,
        "clock": None if clock is None else clock.to_dict(), "clock_notes": clock_notes,
        "traffic": accounting.summarize(units, stats_of), "software": versions(),
        **_demand_provenance(scenario), **counted_routes.provenance(scenario),
    }
    return RunResult(scenario=scenario, seeds=seed_list, drive=drive, designs=first, provenance=provenance,
                     day_types=all_types, day_types_run=tuple(d.name for d in chosen), units=units,
                     ran=[u.key for u in todo], reused=reused, design_choices=sets,
                     sumo_log=accounting.sumo_log_text(units, stats_of), clock=clock,
                     **{k: tables.get(k, pd.DataFrame()) for k in RunResult.REPORTS})


def on_calendar(tables: dict, scenario, clock, chosen: list, begin_s: float, end_s: float) -> tuple[dict, list[str]]:
    """The batch's tables on the calendar: timestamps beside the simulation clock and the year's
    hourly series (:mod:`sbeh_yield.budgets.calendar_year`), with notes on the clock and on what
    could not be laid on it."""
    if clock is None:  # a window's own note (the assessment's) says how to state it
        return tables, ([] if not am.is_whole_days(begin_s, end_s) else
                        [f"The simulation clock's start is not stated: the tables have no wall-clock times and the "
                         f"hours of the day are the simulation clock's; {HOW_TO_STATE}."])
    cal = calendar.calendar_of(clock, scenario.day_types)
    names = [d.name for d in chosen]
    clocks = cy.day_type_clocks(clock, cal, names)
    out = cy.add_timestamps(tables, clocks)
    placed = ", ".join(f"{n} on {c.start.date().isoformat()} ({c.start.day_name()})" for n, c in clocks.items())
    notes = [f"Clock: {clock.describe()}; {placed}; calendar {calendar.describe(cal)}."]
    ran = {n: scenario.day_types[n] for n in names}
    why = None
    if not am.is_whole_days(begin_s, end_s):
        why = "it needs whole simulated days"
    elif not whole_hours(clock):
        why = "the clock does not start on a full hour"
    elif calendar.disagreements(ran, cal):
        why = (f"the day types' days a year are not the calendar's ({'; '.join(calendar.disagreements(ran, cal))}): "
               "leave days_per_year out (with a stated [clock]) or make them agree")
    if why is None:
        out["year_hourly"] = cy.year_hours(out["hourly"], clock, cal)
    else:
        notes.append(f"The year's hourly series (year_hourly.parquet/.csv) was not written: {why}.")
    return out, notes


def _demand_fit(scenario, crossings: pd.DataFrame, units, stats_of: dict, begin: float, end: float) -> pd.DataFrame:
    """The counts of the scenario's ``[demand]`` against the run (:mod:`sbeh_yield.budgets.demand_fit`)."""
    runs = {}
    for u in units:
        runs.setdefault((u.seed, u.day_type), stats_of.get(u.key, {}))
    return demand_fit(getattr(scenario, "demand", None), crossings, runs, begin, end)


def _demand_provenance(scenario) -> dict:
    """How the scenario's demand was made, for the reports (``demand_mode``, ``demand_notes``)."""
    spec = getattr(scenario, "demand", None)
    if spec is None:
        return {}
    out = {"demand_mode": spec.mode, "demand_notes": list(spec.notes)}
    if spec.counts is not None:
        out["demand_counts_file"] = str(spec.counts.path)
        if spec.counts.date:
            out["demand_counts_date"] = spec.counts.date
    return out


def _compile_here(designs: dict, drive: str, scenario) -> None:
    """On a fresh machine: compile the harvest kernel once in this process, before a pool starts,
    so that its workers load it from numba's cache instead of each compiling it at once on the same
    cores (the default tire, and the other one where the uncertainty re-harvests with it)."""
    other = ()
    if scenario.uncertainty is not None and scenario.uncertainty.model_form.get("tire_model") == "alternative":
        other = ("enveloping" if default_tire() == "point" else "point",)
    ModelChain(designs, drive).warm_up(other_tires=other)


def _session(runner, n_units: int):
    """The engine's :meth:`~sbeh_yield.batch.engine.LocalEngine.session` (an engine without one:
    its ``run``, a pool per call)."""
    session = getattr(runner, "session", None)
    return session(n_units) if session is not None else contextlib.nullcontext(runner.run)


def _keep_unit(unit, frames: dict, stats: dict, *, store: str, scenario, engine: str, code: str) -> None:
    """A finished unit's partition into the store, where it ran or in this process; ``code``: the
    digest of the caller's sources, which the unit's key promises."""
    if stats.get("code") != code:
        raise InputError(f"worker {stats.get('host')} (pid {stats.get('pid')}) ran other sbeh-yield "
                         "sources than the process that planned the units (install the same version on every "
                         "worker; do not edit the package during a run)", field=f"engine {engine}")
    UnitStore(store).write(unit, frames, _manifest(unit, scenario, scenario.day_types[unit.day_type], stats, engine))


def _designs(sets: dict) -> dict:
    """``{design name: Design}`` of every design choice of a batch."""
    return {d.name: d for s in sets.values() for d in s.values()}


def _task_workers(runner, n_units: int) -> int:
    """Workers a batch's session gives its tasks: 0 when they run in this process, else the
    pool's size (a cluster: at least 2)."""
    if getattr(runner, "runs_here", lambda n: False)(n_units):
        return 0
    return getattr(runner, "size", lambda n: 2)(n_units)


def _submit_sensitivity(run_on, workers: int, axles: pd.DataFrame, daily: pd.DataFrame, scenario, sets: dict,
                        drive: str):
    """The sensitivity's re-harvest submitted to the batch's ``workers`` (``run_on``), in two shares
    per worker of each design's variants (even work whatever the bumps' traffic; one task for one
    worker): its tasks and the iterator of their results. None in this process (:func:`_assess`
    makes it in one call there)."""
    if not workers:
        return None
    tasks = am.sensitivity_tasks(axles, daily, drive=drive, designs=_designs(sets), uncertainty=scenario.uncertainty,
                                 chunks=1 if workers == 1 else 2 * workers)
    return tasks, run_on(tasks, _bump_sensitivity)


def _assess(sensitivity, tables: dict, scenario, sets: dict, chosen: list, begin_s: float, end_s: float,
            drive: str) -> tuple[dict, list[str]]:
    """The batch's assessment (:func:`sbeh_yield.budgets.assessment.assess`): the sensitivity from
    the batch's workers (``sensitivity``: :func:`_submit_sensitivity`; None: made here), the loss
    waterfall of its units (made with them), the rest here."""
    if sensitivity is not None:
        tasks, results = sensitivity
        done = dict(results)
        sensitivity = am.join_sensitivities(tasks, [done[t][0]["sensitivity"] for t in tasks], tables["axles"])
    designs = _designs(sets)
    day_types = {d.name: d for d in chosen} if set(tables["daily"]["day_type"]) else None
    clock = scenario.run_clock()
    lanes = {str(b): len(l) for b, l in zip(scenario.bumps["bump_id"], scenario.bumps["lane_indexes"])}
    return am.assess(tables["axles"], tables["hourly"], tables["daily"], begin_s=begin_s, end_s=end_s, drive=drive,
                     designs=designs, uncertainty=scenario.uncertainty, traffic_factors=scenario.traffic_factors,
                     hourly_profile=scenario.hourly_profile, day_types=day_types, sensitivity=sensitivity,
                     losses=am.batch_losses(tables["losses"]), clock_offset_s=None if clock is None else clock.offset_s,
                     lanes=lanes, scenario_file=scenario.toml_path)


def _bump_sensitivity(task: am.SensitivityTask, progress=None) -> tuple[dict, dict]:
    """An engine's work for a :class:`~sbeh_yield.budgets.assessment.SensitivityTask`."""
    return {"sensitivity": am.bump_sensitivity(task)}, {}


def _manifest(unit, scenario, day_type, stats: dict, engine: str) -> dict:
    """What a unit's store folder records besides its tables."""
    return {"key": unit.key, "unit": asdict(unit), "day_type": day_type.spec(),
            "inputs": unit_inputs(unit, scenario, day_type),
            "provenance": {"package": "sbeh-yield", "version": __version__, "scenario": scenario.name,
                           "engine": engine, "code": code_digest(), "software": versions()},
            "stats": stats, "written_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}


__all__ = ["run_scenario", "run_unit", "combine", "combine_part", "choose_seeds", "traffic_key", "fork_sumo", "RunResult"]
