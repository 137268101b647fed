"""What a bump costs the traffic: time loss, extra fuel or electric energy, and ride comfort.

Method
------
Two SUMO runs with the same seed, both with every vehicle carrying the tripinfo and emissions
devices (``--device.emissions.probability 1``; SUMO >= 1.14 writes ``fuel_abs`` in mg and
``electricity_abs`` in Wh in each trip's ``<emissions>`` element):

- *base*: the original network, with virtual ``instantInductionLoop`` detectors at the bump
  positions (they do not change the traffic; they show how fast vehicles pass there anyway);
- *bumped*: the network with the bumps (:func:`sbeh_yield.traffic.netprep.prepare`).

For every vehicle that finished its trip in both runs, the difference bumped - base of
``timeLoss`` [s], fuel [kg] and electricity [Wh] is its cost. A trip that crossed ``k`` bumps in
the bumped run gives ``1/k`` of its difference to each; differences of trips that crossed no
bump (knock-on effects: queues, other insertion times) are reported as ``unattributed``. Fuel
mass becomes energy with the lower heating value of the vehicle's fuel (``data/fuels.toml``;
the fuel follows SUMO's emission class, :func:`fuel_of_class`). The harvest-to-cost ratio
divides the energy delivered by the bump (load energy x power-electronics efficiency) by that
extra vehicle energy (NaN where the measured extra energy is not positive).

Comfort: the kernel's ``body_peak_accel_mps2`` per axle crossing, with the harvester and with a
fixed bump of the same profile (the same design with a preload no tire can overcome, so the
cover never moves), mean and 95th percentile per bump.
"""

from __future__ import annotations

import math
import re
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from sbeh_yield import lifeline
from sbeh_yield.traffic import netprep
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.validate import check_period, check_seed
from sbeh_yield.paths import data_dir
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.output.reprs import Summary
from sbeh_yield.chain import ModelChain, bump_designs
from sbeh_yield.inputs import vehicles
from sbeh_yield.inputs.scenario import Scenario, load_scenario, read_bumps
from sbeh_yield.traffic import conservation, driver, layer as traffic
from sbeh_yield.traffic.conservation import compare
from sbeh_yield.traffic.layer import run_traffic

#: Preload [N] that makes a harvester a fixed bump: no tire lifts the cover off its upper stop.
FIXED_PRELOAD_N = 1e12
#: Simulated seconds between parsing rounds of the detector output.
CHUNK_S = 600.0



# --- fuels -----------------------------------------------------------------------------------

@lru_cache(maxsize=4)
def load_fuels(path: str | Path | None = None) -> dict[str, float]:
    """Lower heating value per fuel [J/kg] from ``data/fuels.toml`` (each with its source)."""
    path = Path(path) if path is not None else data_dir() / "fuels.toml"
    raw = load_toml(path)
    check_keys(raw, {"fuels"}, file=path)
    out = {}
    for name, table in raw.get("fuels", {}).items():
        check_keys(table, {"lower_heating_value_mj_per_kg", "source"}, file=path,
                   where=f"fuels.{name}")
        if not str(table.get("source", "")).strip():
            raise InputError("missing source", file=path, field=f"fuels.{name}.source")
        out[name] = number(table, "lower_heating_value_mj_per_kg", file=path,
                           where=f"fuels.{name}", positive=True) * 1e6
    return out


_ELECTRIC = re.compile(r"^(zero|energy|mmpevem)|/zero|_bev|electric", re.I)
_GASOLINE = re.compile(r"petrol|gasoline|/pc_g_|/lcv_g_|/mc_|/moped|_g_eu", re.I)
_CNG = re.compile(r"cng|lng|_gas_", re.I)


def fuel_of_class(emission_class: str) -> str:
    """``"gasoline"``, ``"diesel"``, ``"cng"`` or ``"electric"`` for a SUMO emission class.

    HBEFA classes name their fuel (``PC_petrol``, ``LCV_diesel``, HBEFA3 ``PC_G_``/``PC_D_``);
    motorcycles and mopeds burn gasoline; HBEFA heavy-duty classes without a fuel in the name
    (trucks, buses, coaches) are diesel; ``Zero``, ``Energy`` and ``MMPEVEM`` are electric.
    """
    text = str(emission_class)
    if _ELECTRIC.search(text):
        return "electric"
    if _CNG.search(text):
        return "cng"
    if _GASOLINE.search(text):
        return "gasoline"
    return "diesel"


# --- SUMO runs with detectors and trip outputs -----------------------------------------------

@dataclass
class SimOutput:
    """One SUMO run: crossings and axles at the detectors, and one row per finished trip."""

    crossings: pd.DataFrame
    axles: pd.DataFrame
    trips: pd.DataFrame
    seed: int
    begin_s: float
    end_s: float
    vehicles_inserted: int
    teleports: int
    network: str
    stats: dict = field(default_factory=dict)
    sumo_log: object = None  #: :class:`sbeh_yield.traffic.driver.SumoLog`


def original_prepared(scenario, detectors: pd.DataFrame) -> netprep.Prepared:
    """The scenario's own network and routes, unchanged, with ``detectors`` (virtual bumps)."""
    return netprep.Prepared(net_file=scenario.net_file, route_files=tuple(scenario.route_files),
                            additional_files=tuple(scenario.additional_files),
                            detectors=detectors.reset_index(drop=True), pieces={},
                            key="original",
                            stats={"config_options_dropped": sorted(getattr(scenario, "sumo_ignored", {}))})


def site_detectors(sites: pd.DataFrame) -> pd.DataFrame:
    """Detectors on the original lanes: one per (site, lane) of ``sites`` (bump-table rows)."""
    rows = [{"det_id": netprep.detector_id(s.bump_id, k, i), "bump_id": s.bump_id,
             "lane_index": int(i),
             "lane_id": f"{s.edge}_{int(i)}", "pos_m": float(s.pos_m)}
            for k, s in enumerate(sites.itertuples()) for i in s.lane_indexes]
    return pd.DataFrame(rows, columns=["det_id", "bump_id", "lane_index", "lane_id", "pos_m"])


def trip_args(tripinfo_file: Path) -> list[str]:
    """SUMO options for per-trip time loss and emissions of every vehicle (fuel in mg)."""
    return ["--tripinfo-output", str(tripinfo_file), "--device.emissions.probability", "1",
            "--emissions.volumetric-fuel", "false", "--tripinfo-output.write-unfinished",
            "false"]


def simulate(scenario, prepared: netprep.Prepared, seed: int, *, begin_s: float | None = None,
             end_s: float | None = None, trips: bool = True, classes=None,
             progress: Callable[[float, int], None] | None = None) -> SimOutput:
    """Run SUMO (libsumo) on ``prepared`` with its detectors; crossings, axles and trips out.

    Runs SUMO through the traffic layer's driver (:func:`sbeh_yield.traffic.driver.run_sumo`)
    with the traffic layer's detectors, reader and tables, so crossings and axles mean exactly
    what :func:`traffic.run_traffic` returns; adds the tripinfo and emissions devices when
    ``trips`` and stops once SUMO expects no more vehicles. ``stats`` holds SUMO's traffic
    accounting; ``sumo_log`` its warnings and errors.
    """

    begin, end = check_period(scenario.begin_s if begin_s is None else begin_s,
                              scenario.end_s if end_s is None else end_s)
    classes = vehicles.load_vehicle_classes() if classes is None else classes
    work = lifeline.mkdtemp("costs")
    try:
        out_file = work / "instant.xml"
        det_file = traffic.write_detectors(prepared.detectors, work / "det.add.xml", out_file)
        args = traffic.sumo_args(scenario, prepared, seed, begin, end, (det_file,))
        trip_file = work / "tripinfo.xml"
        reader = traffic.InstantReader(out_file, prepared.detectors)
        run = driver.run_sumo(args, begin, end, reader=reader, work=work,
                              sources=driver.Sources.of(scenario), detectors=prepared.detectors,
                              extra_args=trip_args(trip_file) if trips else (),
                              end_early=True, emission_classes=True, chunk_s=CHUNK_S,
                              progress=progress)
        trip_df = read_tripinfo(trip_file if trips else None, run.emission_classes)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    crossings, axles = traffic.build_tables(run.records, scenario, classes, seed, run.type_info)
    crossings, axles, after_end = traffic.drop_after_end(crossings, axles, end)
    stats = {"crossings": len(crossings), "trips": len(trip_df), "crossings_after_end": after_end,
             "depart_speed_capped": prepared.stats.get("depart_speed_capped", 0), **run.stats}
    return SimOutput(crossings, axles, trip_df, int(seed), begin, end,
                     run.stats["vehicles_inserted"], run.stats["teleports"], prepared.key, stats,
                     sumo_log=run.log)


TRIP_COLUMNS = ("vehicle_id", "vtype_id", "depart_s", "arrival_s", "duration_s",
                "route_length_m", "time_loss_s", "waiting_time_s", "fuel_kg", "electricity_wh",
                "fuel", "fuel_energy_kwh")


def read_tripinfo(path: Path | None, emission_classes: dict[str, str]) -> pd.DataFrame:
    """SUMO tripinfo output with emissions as a table (SI and unit-named columns).

    ``fuel_kg`` is ``fuel_abs`` [mg] / 1e6, ``electricity_wh`` is ``electricity_abs`` [Wh],
    ``fuel`` the vehicle type's fuel (:func:`fuel_of_class`) and ``fuel_energy_kwh`` the fuel's
    lower-heating-value energy.
    """
    rows = []
    if path is not None and Path(path).exists():
        for _, el in ET.iterparse(path, events=("end",)):
            if el.tag != "tripinfo":
                continue
            em = el.find("emissions")
            rows.append((el.get("id"), el.get("vType"), float(el.get("depart")),
                         float(el.get("arrival")), float(el.get("duration")),
                         float(el.get("routeLength")), float(el.get("timeLoss")),
                         float(el.get("waitingTime")),
                         float(em.get("fuel_abs", 0.0)) * 1e-6 if em is not None else math.nan,
                         float(em.get("electricity_abs", 0.0)) if em is not None else math.nan))
            el.clear()
    df = pd.DataFrame(rows, columns=list(TRIP_COLUMNS[:-2]))
    lhv = load_fuels()
    df["fuel"] = [fuel_of_class(emission_classes.get(t, "")) for t in df["vtype_id"]]
    df["fuel_energy_kwh"] = df["fuel_kg"].to_numpy(dtype=float) * \
        df["fuel"].map(lambda f: lhv.get(f, 0.0)).to_numpy(dtype=float) / 3.6e6
    return df


# --- costs -----------------------------------------------------------------------------------

def trip_deltas(base: pd.DataFrame, bumped: pd.DataFrame) -> pd.DataFrame:
    """Per vehicle finished in both runs: bumped - base time loss [s], fuel [kg], energy."""
    cols = ["time_loss_s", "duration_s", "fuel_kg", "fuel_energy_kwh", "electricity_wh"]
    b = base.set_index("vehicle_id")[cols]
    m = bumped.set_index("vehicle_id")[cols]
    common = b.index.intersection(m.index)
    d = (m.loc[common] - b.loc[common]).reset_index()
    d["fuel"] = bumped.set_index("vehicle_id").loc[common, "fuel"].to_numpy()
    return d


def attribute(deltas: pd.DataFrame, crossings: pd.DataFrame, bump_ids) -> pd.DataFrame:
    """Sum each trip's difference over the bumps it crossed (1/k to each of its k bumps).

    Returns one row per bump plus a row ``bump_id = "unattributed"`` for trips that crossed
    none: ``vehicles`` (trips compared that crossed the bump), ``time_loss_s``,
    ``extra_fuel_kg``, ``extra_fuel_energy_kwh``, ``extra_electricity_wh``.
    """
    pairs = crossings[["vehicle_id", "bump_id"]].drop_duplicates()
    pairs = pairs[pairs["vehicle_id"].isin(deltas["vehicle_id"])]
    k = pairs.groupby("vehicle_id")["bump_id"].transform("size").to_numpy(dtype=float)
    d = deltas.set_index("vehicle_id")
    vals = ["time_loss_s", "fuel_kg", "fuel_energy_kwh", "electricity_wh"]
    share = d.loc[pairs["vehicle_id"], vals].to_numpy(dtype=float) / k[:, None]
    per = pd.DataFrame(share, columns=vals)
    per["bump_id"] = pairs["bump_id"].to_numpy()
    per["vehicles"] = 1
    out = per.groupby("bump_id").sum().reindex(list(bump_ids), fill_value=0.0)
    rest = d.loc[~d.index.isin(pairs["vehicle_id"]), vals].sum()
    rest["vehicles"] = int((~d.index.isin(pairs["vehicle_id"])).sum())
    out.loc["unattributed"] = rest
    out = out.rename(columns={"fuel_kg": "extra_fuel_kg", "fuel_energy_kwh": "extra_fuel_energy_kwh",
                              "electricity_wh": "extra_electricity_wh"})
    out["vehicles"] = out["vehicles"].astype(np.int64)
    return out.rename_axis("bump_id").reset_index()


def fixed_designs(designs: dict) -> dict:
    """The same designs as fixed bumps: a preload no tire overcomes, so the cover never moves."""
    return {b: replace(d, name=f"{d.name}+fixed", preload_n=FIXED_PRELOAD_N)
            for b, d in designs.items()}


def comfort(axles: pd.DataFrame, crossings: pd.DataFrame, designs: dict,
            drive: str = "mmr", harvested: pd.DataFrame | None = None) -> pd.DataFrame:
    """Body peak vertical acceleration per axle crossing: harvester vs fixed bump, per bump.

    ``harvested``: the axles already run through the harvester (saves one kernel pass).
    Returns ``bump_id``, ``body_peak_accel_mps2_mean``/``_p95`` and the ``fixed_`` twins.
    """

    live = ModelChain(designs, drive).harvest(axles, crossings) if harvested is None else harvested
    fixed = ModelChain(fixed_designs(designs), drive).harvest(axles, crossings)
    out = []
    for prefix, df in (("", live), ("fixed_", fixed)):
        g = df.groupby("bump_id")["body_peak_accel_mps2"]
        out.append(pd.DataFrame({f"{prefix}body_peak_accel_mps2_mean": g.mean(),
                                 f"{prefix}body_peak_accel_mps2_p95": g.quantile(0.95)}))
    return pd.concat(out, axis=1).rename_axis("bump_id").reset_index()


def cost_table(base: SimOutput, bumped: SimOutput, bumps: pd.DataFrame, designs: dict,
               drive: str = "mmr", harvested: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per bump: traffic cost, harvest, their ratio, comfort (see the module docstring).

    ``base`` must carry detectors at the bump sites (ids = bump ids) on the original network,
    ``bumped`` the real bumps; ``harvested`` the bumped run's axles through the harvester
    (default: computed here).
    """

    ids = list(bumps["bump_id"])
    if harvested is None:
        harvested = ModelChain(designs, drive).harvest(bumped.axles, bumped.crossings)
    eff = {b: d.power_electronics_efficiency for b, d in designs.items()}
    h = harvested.assign(delivered_wh=harvested["energy_load_j"].to_numpy(dtype=float)
                         * harvested["bump_id"].map(eff).to_numpy(dtype=float) / 3600.0)
    harvested_wh = h.groupby("bump_id")["delivered_wh"].sum()
    att = attribute(trip_deltas(base.trips, bumped.trips), bumped.crossings, ids)
    att = att.set_index("bump_id")
    t = att.loc[ids].copy()
    t["period_s"] = bumped.end_s - bumped.begin_s
    t["extra_energy_kwh"] = t["extra_fuel_energy_kwh"] + t["extra_electricity_wh"] / 1000.0
    n = t["vehicles"].where(t["vehicles"] > 0)
    t["time_loss_per_vehicle_s"] = t["time_loss_s"] / n
    t["extra_energy_per_vehicle_wh"] = 1000.0 * t["extra_energy_kwh"] / n
    t["harvested_wh"] = harvested_wh.reindex(ids).fillna(0.0)
    extra_wh = 1000.0 * t["extra_energy_kwh"]
    t["harvest_to_extra_energy"] = (t["harvested_wh"] / extra_wh).where(extra_wh > 0)
    t["base_speed_mps_mean"] = base.crossings.groupby("bump_id")["speed_mps"].mean().reindex(ids)
    t["bump_speed_mps_mean"] = bumped.crossings.groupby("bump_id")["speed_mps"].mean().reindex(ids)
    t = t.join(comfort(bumped.axles, bumped.crossings, designs, drive, harvested)
               .set_index("bump_id"))
    t = t.reset_index()
    cols = ["bump_id", "period_s", "vehicles", "time_loss_s", "time_loss_per_vehicle_s",
            "extra_fuel_kg", "extra_fuel_energy_kwh", "extra_electricity_wh", "extra_energy_kwh",
            "extra_energy_per_vehicle_wh", "harvested_wh", "harvest_to_extra_energy",
            "base_speed_mps_mean", "bump_speed_mps_mean", "body_peak_accel_mps2_mean",
            "body_peak_accel_mps2_p95", "fixed_body_peak_accel_mps2_mean",
            "fixed_body_peak_accel_mps2_p95"]
    return t[cols]


@dataclass(repr=False)
class CostResult(Summary):
    """Per-bump costs, the unattributed remainder, and both runs' trips."""

    costs: pd.DataFrame
    unattributed: dict
    base: SimOutput
    bumped: SimOutput
    provenance: dict = field(default_factory=dict)

    def _summary_head(self) -> str:
        return (f"{self.provenance.get('scenario', '')}, {len(self.costs)} bump(s), trips "
                f"{len(self.base.trips):,} without and {len(self.bumped.trips):,} with the bumps")


def bump_costs(scenario_dir, *, seed: int | None = None, begin_s: float | None = None,
               end_s: float | None = None, drive: str = "mmr", design: str | None = None,
               bumps_file: str | Path | None = None) -> CostResult:
    """What the scenario's bumps (or those of ``bumps_file``) cost the traffic.

    Parameters
    ----------
    scenario_dir : scenario folder (or a loaded :class:`~sbeh_yield.inputs.scenario.Scenario`).
    seed : SUMO seed of both runs (default: the scenario's first).
    begin_s, end_s : simulated period [s] (default: the scenario's).
    drive : ``"mmr"`` or ``"rigid"``; design : one design for every bump (default: each own).
    bumps_file : a bump CSV replacing the scenario's bumps (same format as ``bumps.csv``).
    """

    sc = scenario_dir if isinstance(scenario_dir, Scenario) else load_scenario(scenario_dir)
    if bumps_file is not None:
        sc = with_bumps(sc, bumps_file)
    seed = check_seed(sc.seeds[0] if seed is None else seed)
    designs = bump_designs(sc.bumps, design)
    base = simulate(sc, original_prepared(sc, site_detectors(sc.bumps)), seed,
                    begin_s=begin_s, end_s=end_s)
    bumped = simulate(sc, netprep.prepare(sc), seed, begin_s=begin_s, end_s=end_s)
    table = cost_table(base, bumped, sc.bumps, designs, drive)
    att = attribute(trip_deltas(base.trips, bumped.trips), bumped.crossings,
                    list(sc.bumps["bump_id"]))
    rest = att[att["bump_id"] == "unattributed"].iloc[0].drop("bump_id").to_dict()
    prov = {"scenario": sc.name, "scenario_dir": str(sc.dir), "seed": seed, "begin_s": bumped.begin_s, "end_s": bumped.end_s,
            "drive": drive, "trips_base": len(base.trips), "trips_bumped": len(bumped.trips),
            "method": "bumped - base per finished trip, split 1/k over the k bumps it crossed",
            "conservation": conservation.compare(base.stats, bumped.stats, base.sumo_log,
                                                 bumped.sumo_log).summary()}
    return CostResult(table, {k: float(v) for k, v in rest.items()}, base, bumped, prov)


def conservation_check(scenario, seed: int, *, begin_s: float | None = None, end_s: float | None = None,
          cache_dir=None):
    """Run ``scenario`` without bumps (virtual detectors at their sites) and with them, the
    same ``seed`` and period, and compare the vehicles inserted
    (:class:`sbeh_yield.traffic.conservation.Conservation`)."""

    base = simulate(scenario, original_prepared(scenario, site_detectors(scenario.bumps)), seed,
                    begin_s=begin_s, end_s=end_s, trips=False)
    bumped = run_traffic(scenario, seed, begin_s=begin_s, end_s=end_s, cache_dir=cache_dir)
    return compare(base.stats, bumped.stats, base.sumo_log, bumped.sumo_log)


def with_bumps(scenario, bumps_file: str | Path):
    """``scenario`` with its bumps replaced by those of ``bumps_file`` (validated)."""
    import sumolib


    net = sumolib.net.readNet(str(scenario.net_file), withInternal=True)
    bumps = read_bumps(Path(bumps_file), net, scenario.settings)
    return replace(scenario, bumps=bumps, bump_file=Path(bumps_file))


__all__ = ["bump_costs", "cost_table", "comfort", "simulate", "SimOutput", "CostResult",
           "read_tripinfo", "trip_deltas", "attribute", "fuel_of_class", "load_fuels",
           "original_prepared", "site_detectors", "fixed_designs", "with_bumps"]
