"""The small public API that notebooks use (re-exported from :mod:`sbeh_yield`).

Every table is a pandas DataFrame with unit-named columns (``energy_wh``, ``speed_mps``,
``mass_kg``). Heavy modules (SUMO, numba, pandas) are imported inside the functions, so
``import sbeh_yield`` stays cheap.

>>> import sbeh_yield as sy
>>> result = sy.run("scenarios/campus", seeds=1, end_s=7200)      # doctest: +SKIP
>>> sy.size(result.hourly).head()                                 # doctest: +SKIP
>>> sy.design_sweep(result, gear_ratio=[10, 20, 30])              # doctest: +SKIP
"""

from __future__ import annotations

import math
import numbers
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Sequence

from sbeh_yield.errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

    from sbeh_yield.results import CountsResult, RunResult
    from sbeh_yield.inputs.scenario import Scenario

__all__ = ["load_scenario", "run", "site", "hourly_budget", "size", "design_sweep", "harvest_counts", "counts_axles",
           "calibrate", "calibrate_observations"]

#: Key columns of an hourly budget besides (seed, bump_id) that :func:`size` keeps apart.
GROUP_COLUMNS = ("day_type", "design")


def load_scenario(path: str | Path) -> "Scenario":
    """Load and validate a scenario folder.

    Parameters
    ----------
    path : folder with ``scenario.toml`` (or the file itself).

    Returns
    -------
    Scenario
        Its ``bumps`` DataFrame (``bump_id, edge, pos_m, lanes, design, crossing_speed_kmh,
        crossing_speed_mps, ...``), files, period ``begin_s``/``end_s`` [s], seeds, day types,
        designs and the assessment's tables (``uncertainty``, ``traffic_factors``,
        ``hourly_profile``), every one parsed and checked.
    """
    from sbeh_yield.inputs.scenario import load_scenario as _load

    return _load(path)


def run(scenario_dir: str | Path, seeds: int | None = None, design: str | None = None, drive: str = "mmr",
        begin_s: float | None = None, end_s: float | None = None, progress: Any = True,
        **options: Any) -> "RunResult":
    """Run a scenario end to end: SUMO traffic, harvest of every axle, budgets, device sizing.

    Parameters
    ----------
    scenario_dir : scenario folder.
    seeds : number of seeds (default: all the scenario lists).
    design : design name or file for every bump (default: each bump's own).
    drive : ``"mmr"`` or ``"rigid"``.
    begin_s, end_s : simulated period [s] (default: the scenario's).
    progress : True (default): a bar over the simulated time with its ETA (a widget in a notebook
        with ipywidgets, text otherwise); False: none; or ``progress(unit, sim_time_s, crossings)``.
    **options : passed on to ``run_scenario`` (``day_types``, ``engine``, ``workers``, ``store``, the clock's
        ``start``, ``timezone``, ``country``, ...).

    Returns
    -------
    RunResult
        DataFrames ``crossings, axles, hourly, daily, classes, summary, sizing, soc`` and the
        run's ``provenance``; see :func:`sbeh_yield.batch.run.run_scenario`. Its ``repr`` is a
        short summary with the delivered P50 per bump; :func:`sbeh_yield.results.bump_table` is
        the headline table the command line prints.
    """
    from sbeh_yield.batch.run import run_scenario

    return run_scenario(scenario_dir, seeds=seeds, design=design, drive=drive, begin_s=begin_s, end_s=end_s,
                        progress=progress, **options)


def site(scenario_dir: str | Path, *, candidates: str | Path = "all", top: int = 5, max_speed_kmh: float = 50,
         min_spacing_m: float = 100, seed: int | None = None, **options: Any):
    """Rank candidate bump sites of a scenario (thin over :func:`sbeh_yield.studies.siting.site_scenario`).

    Parameters
    ----------
    scenario_dir : scenario folder.
    candidates : ``"all"`` (every eligible lane position) or a candidates CSV file.
    top : number of sites to choose.
    max_speed_kmh : roads with a higher speed limit [km/h] are not candidates.
    min_spacing_m : smallest distance between chosen bumps [m].
    seed : SUMO seed (default: the scenario's first).
    **options : passed on to ``site_scenario``.

    Returns
    -------
    The siting result; its ``ranking`` DataFrame has one row per candidate, best first.
    """
    from sbeh_yield.studies.siting import site_scenario

    return site_scenario(scenario_dir, candidates=candidates, top=top, max_speed_kmh=max_speed_kmh,
                         min_spacing_m=min_spacing_m, seed=seed, **options)


def _devices(devices, default: dict) -> list:
    """Device objects from None (all), a Device, a key, or an iterable/mapping of either."""
    from sbeh_yield.budgets.sizing import Device

    if devices is None:
        return list(default.values())
    if isinstance(devices, (str, Device)):
        devices = [devices]
    elif isinstance(devices, dict):
        devices = list(devices.values())
    out = []
    for d in devices:
        if isinstance(d, Device):
            out.append(d)
        elif isinstance(d, str) and d in default:
            out.append(default[d])
        else:
            raise InputError(f"unknown device {d!r} (known: {', '.join(default)})", field="devices")
    if not out:
        raise InputError("no devices given", field="devices")
    return out


def hourly_budget(result) -> "pd.DataFrame":
    """The hourly energy budget of a run, counts or siting result.

    For a siting result it is the budget of the chosen bumps in the re-run with real bumps
    (each bump with its own design, the siting's drive).

    Returns
    -------
    DataFrame
        ``seed, bump_id, day, hour, hour_start_s, duration_s, energy_wh, energy_load_wh,
        energy_delivered_wh, vehicles, axles, mean_power_w, mean_delivered_power_w``.
    """
    table = getattr(result, "hourly", None)
    if table is not None:
        return table
    rerun, chosen = getattr(result, "rerun", None), getattr(result, "chosen_bumps", None)
    if rerun is None or chosen is None:
        raise InputError(f"expected a run, counts or siting result, got {type(result).__name__}", field="result")
    from sbeh_yield.studies.siting import chosen_budgets

    return chosen_budgets(result)["hourly"]


def size(hourly, devices=None, battery=None, *, traces: bool = False):
    """Can the harvest run these roadside devices? (over :func:`sbeh_yield.budgets.sizing.size_devices`).

    Parameters
    ----------
    hourly : DataFrame or result
        An hourly budget (``seed, bump_id, day, hour, duration_s, energy_delivered_wh``), or a
        run, counts or siting result (see :func:`hourly_budget`).
    devices : None, device key, Device, or an iterable or mapping of them
        Default: every device of ``data/devices.toml``.
    battery : None, Battery, or a number
        Default: the battery of ``data/devices.toml``; a number is that battery with this
        nominal capacity [Wh].
    traces : also return the state-of-charge traces.

    Each (seed, bump) series, and each day type and design where the table has those columns,
    is sized on its own.

    Returns
    -------
    DataFrame, or (DataFrame, DataFrame) with ``traces``
        One verdict per (seed, bump, device): ``verdict, min_battery_wh, harvest_wh_per_day,
        device_energy_wh_per_day, loss_of_load_probability, autonomy_days, ...``; the traces
        have ``time_h, stored_wh, soc, ...``.
    """
    from sbeh_yield.budgets.sizing import Battery, load_devices, size_devices

    import pandas as pd

    table = hourly if isinstance(hourly, pd.DataFrame) else hourly_budget(hourly)
    default_devices, default_battery = load_devices()
    devs = _devices(devices, default_devices)
    if battery is None:
        battery = default_battery
    elif not isinstance(battery, Battery):
        if isinstance(battery, bool) or not isinstance(battery, numbers.Real) or not math.isfinite(battery) \
                or battery <= 0:
            raise InputError(f"must be a Battery or a capacity > 0 Wh, got {battery!r}", field="battery")
        battery = default_battery.with_capacity(float(battery))
    extra = [c for c in GROUP_COLUMNS if c in table.columns]
    if not extra:
        sizing, soc = size_devices(table, devs, battery)
    else:  # one storage series per (day type, design) as well as per (seed, bump)
        parts = []
        for key, g in table.groupby(extra, sort=True):
            sz, tr = size_devices(g, devs, battery)
            for col, value in zip(extra, key if isinstance(key, tuple) else (key,)):
                sz.insert(1, col, value)
                tr.insert(1, col, value)
            parts.append((sz, tr))
        sizing = pd.concat([p[0] for p in parts], ignore_index=True)
        soc = pd.concat([p[1] for p in parts], ignore_index=True)
    return (sizing, soc) if traces else sizing


def design_sweep(axles, base_design: str | None = None, *, gear_ratio: float | Sequence[float] | None = None,
                 load_resistance_ohm: float | Sequence[float] | None = None,
                 flywheel_inertia_kg_m2: float | Sequence[float] | None = None,
                 converter: str | Sequence[str] | None = None,
                 drives: Iterable[str] = ("mmr", "rigid"), duration_s: float | None = None) -> "pd.DataFrame":
    """Re-harvest the same axles with every combination of design parameters, converters and drives.

    See :func:`sbeh_yield.studies.sweep.design_sweep` for the parameters and the table returned
    (one row per variant, drive, bump and class, with energy per day, the clipped energy by limit
    and the cost); :func:`sbeh_yield.studies.sweep.rank_variants` ranks it by delivered energy per cost.
    """
    from sbeh_yield.studies.sweep import design_sweep as _sweep

    return _sweep(axles, base_design, gear_ratio=gear_ratio, load_resistance_ohm=load_resistance_ohm,
                  flywheel_inertia_kg_m2=flywheel_inertia_kg_m2, converter=converter, drives=drives,
                  duration_s=duration_s)


def counts_axles(csv_path: str | Path, *, seed: int = 1, crossing_speed_kmh: float | None = None) -> "pd.DataFrame":
    """Per-axle arrivals drawn from a counts CSV, without harvesting (input for :func:`design_sweep`).

    Returns
    -------
    DataFrame
        ``bump_id, lane_index, vehicle_id, class_key, axle_index, offset_m, time_s, speed_mps,
        axle_load_kg, axle_model`` (see :mod:`sbeh_yield.inputs.counts`).
    """
    from sbeh_yield.inputs.counts import counts_axles as _axles

    return _axles(csv_path, seed=seed, crossing_speed_kmh=crossing_speed_kmh)[2]


def harvest_counts(csv_path: str | Path, *, seed: int = 1, design: str | Path | None = None, drive: str = "mmr",
                   crossing_speed_kmh: float | None = None) -> "CountsResult":
    """Measured hourly counts -> crossings -> harvest -> budgets -> sizing (what ``sbeh-yield counts`` does).

    Parameters
    ----------
    csv_path : counts CSV (format: docs/usage.md "Measured counts", :mod:`sbeh_yield.inputs.counts`).
    seed : integer seed of the crossing draws and vehicle masses.
    design : design name or file (default ``paper-prototype``).
    drive : ``"mmr"`` or ``"rigid"``.
    crossing_speed_kmh : the bump's crossing speed [km/h] if the file's speeds are road speeds.

    Returns
    -------
    CountsResult
        DataFrames ``counts, crossings, axles, hourly, daily, classes, summary, sizing, soc``.
    """
    from sbeh_yield.batch.counts import harvest_counts as _harvest

    return _harvest(csv_path, seed=seed, design=design, drive=drive, crossing_speed_kmh=crossing_speed_kmh)


def calibrate(trace, fit, *, speed_kmh: float, axle_load_kg: float, design: str | Path = "paper-prototype",
              axle: str = "paper-sedan", drive: str = "mmr", starts: int = 8, bootstrap: int = 0,
              tire: str | None = None, signals=None):
    """Fit design parameters to a measured trace of one axle crossing (what ``sbeh-yield calibrate`` does).

    Parameters
    ----------
    trace : CSV or Parquet path (``sbeh-yield crossing --trace`` writes one) or DataFrame with
        ``time_s`` [s] and any of ``cover_disp_m`` [m, down +], ``power_w`` [W, electrical, at the
        generator], ``load_power_w`` [W, into the load], ``current_a`` [A], ``voltage_v`` [V, across
        the load] (:mod:`sbeh_yield.inputs.measured_trace`).
    fit : parameter names, ``"a,b"`` or a list (:data:`sbeh_yield.studies.calibrate.PARAMETERS`).
    speed_kmh : vehicle speed over the bump [km/h].
    axle_load_kg : static load of the crossing axle [kg].
    design : base design name or TOML path.
    axle : axle model (suspension and tire) name or TOML path.
    drive : ``"mmr"`` or ``"rigid"``.
    starts : starting points of the local fit (the base design and ``starts - 1`` around it).
    bootstrap : number of bootstrap refits for percentile intervals (0: none).
    tire : ``"point"`` or ``"enveloping"`` (default: the axle model's own).
    signals : the trace's signals to fit (``"a,b"`` or a list; default: all it has).

    Returns
    -------
    Calibration
        ``fit`` (DataFrame: value, 95 % interval, bounds, correlations per parameter and the
        fitted ``arrival_time_s``), ``design`` (the calibrated Design), ``residuals``, ``traces``,
        ``toml`` (the design file text), ``warnings``.
    """
    from sbeh_yield.inputs.measured_trace import read_trace
    from sbeh_yield.studies import calibrate as cal

    if isinstance(speed_kmh, bool) or not isinstance(speed_kmh, numbers.Real) or not math.isfinite(speed_kmh) \
            or speed_kmh <= 0:
        raise InputError(f"must be > 0, got {speed_kmh!r}", field="speed_kmh")
    source = "trace"
    if isinstance(trace, (str, Path)):
        source, trace = str(trace), read_trace(trace)
    return cal.calibrate(trace, design, fit, float(speed_kmh) / 3.6, cal.axle_for_load(axle, axle_load_kg, tire=tire),
                         drive, starts=starts, bootstrap=bootstrap, source=source, signals=signals)


def calibrate_observations(observations, fit, *, design: str | Path = "paper-prototype", drive: str = "mmr",
                           starts: int = 8):
    """Fit design parameters to summary figures (``sbeh-yield calibrate --observations``).

    ``observations`` is a CSV or TOML path (:mod:`sbeh_yield.inputs.observations`: peak or RMS
    power to the load per crossing [W], per phase or total, optional uncertainties) or the table
    ``read_observations`` returns. Returns a ``Calibration`` whose ``residuals`` has one row per
    observation (observed and model figures).
    """
    from sbeh_yield.inputs.observations import read_observations
    from sbeh_yield.studies import calibrate as cal

    source = "observations"
    if isinstance(observations, (str, Path)):
        source, observations = str(observations), read_observations(observations)
    return cal.calibrate_observations(observations, design, fit, drive, starts=starts, source=source)
