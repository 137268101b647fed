"""Siting studies: where on a network do harvesting bumps pay off?

1. **Candidates** (:func:`generate_candidates`, :func:`read_candidates`): positions along every
   drivable, non-internal edge at a spacing and away from junctions, or a CSV like ``bumps.csv``
   (``design``, ``crossing_speed_kmh`` and ``lanes`` may be left out).
2. **Scan** (:func:`scan`): one SUMO run on the *original* network with a virtual
   ``instantInductionLoop`` at every (candidate, lane). Detectors do not change the traffic, so
   one run counts the vehicles, classes and free speeds at every candidate; it also records every
   trip's time loss and emissions (the no-bump baseline of :mod:`sbeh_yield.studies.costs`).
3. **Estimate** (:func:`estimate`): a bump slows the vehicles counted there to about its crossing
   speed. Each crossing gets a speed ``min(v_free, v_set * r)`` with ``r`` drawn deterministically
   from the seed (normal, mean :data:`SPEED_RATIO_MEAN`, spread :data:`SPEED_RATIO_SD`, clipped to
   [:data:`SPEED_RATIO_MIN`, :data:`SPEED_RATIO_MAX`]); its axles then cross the harvester
   (:func:`sbeh_yield.harvest.axles.harvest`). The kinetic cost ``sum 1/2 m (v_ref^2 - v_cross^2)^+``
   is the kinetic energy the bump takes that the vehicle would have kept and must now regain:
   ``v_ref`` is the lower of its free speed at the site and its mean speed from there to the next
   detector it passes within :data:`DOWNSTREAM_HORIZON_M` (a vehicle that slows or stops just
   after the site anyway, at a junction, a gate or a stop, loses little to the bump). It is a
   lower bound of the extra energy the engine must supply.
4. **Ranking** (:func:`rank`): a candidate is eligible if its road's speed limit is at most
   ``max_speed_kmh`` (in whole km/h), it is ``junction_margin_m`` from both ends of its edge
   and its edge has at most ``max_lanes`` drivable lanes. Eligible candidates are taken greedily by score as long as
   each is at least ``min_spacing_m`` from every one already chosen, measured along the network
   (shortest driving distance either way; sumolib). Score: ``"energy"`` = estimated delivered
   energy; ``"ratio"`` = delivered energy / kinetic cost (cheap sites first; the traffic cost
   actually measured by SUMO comes in step 5).
5. **Re-run** (:func:`site_scenario`): the chosen set as real bumps (``netprep``: split edges,
   slow zones), since real bumps slow and divert traffic; estimate and re-run side by side, with
   each bump's traffic cost and comfort (:func:`sbeh_yield.studies.costs.cost_table`). On campus the
   estimate counted the same vehicles and came out 10-15 % below the re-run's energy (real
   rear axles cross faster than the front one, and the real speed spread is skewed).

Energies over the simulated period are scaled to a day linearly (``_per_day`` columns);
simulate a whole day for daily figures that include the daily traffic profile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from sbeh_yield import lifeline
from sbeh_yield import __version__
from sbeh_yield.studies import costs
from sbeh_yield.traffic import netprep
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.validate import check_candidate_count
from sbeh_yield.output.geojson import write_candidates
from sbeh_yield.output.headline import num
from sbeh_yield.output.reprs import Summary
from sbeh_yield.chain import ModelChain, check_drive
from sbeh_yield.inputs.csvtable import write_csv_table
from sbeh_yield.inputs.design import load_design
from sbeh_yield.inputs.scenario import Scenario, _drivable, load_scenario, read_bumps
from sbeh_yield.inputs.validate import check_seed
from sbeh_yield.output.report_inputs import report_inputs
from sbeh_yield.output.reports import write_tables

#: Crossing speed / set crossing speed measured on real bumps in SUMO 1.28: at a 10 km/h split
#: (2.78 m/s) vehicles crossed at mean 2.25 m/s, p5 1.45, p95 2.93 (docs: DESIGN.md section 2).
SPEED_RATIO_MEAN = 2.25 / 2.78
#: Spread of that ratio: (p95 - p5) / (2 x 1.645) / 2.78 (a normal with the measured p5-p95).
SPEED_RATIO_SD = (2.93 - 1.45) / (2 * 1.645) / 2.78
SPEED_RATIO_MIN, SPEED_RATIO_MAX = 0.2, 1.3
#: Seed stream of the crossing-speed draws (kept apart from the mass draws).
_SPEED_STREAM = 0x517E

#: A vehicle's mean speed to its next detector bounds its reference speed only this close [m]:
#: about the distance a car needs to regain 50 km/h from 10 km/h at 2.6 m/s^2 (SUMO's default
#: passenger accel), (13.9^2 - 2.8^2) / (2 x 2.6) = 36 m, with a margin.
DOWNSTREAM_HORIZON_M = 60.0

DEFAULT_DESIGN = "paper-prototype"
DEFAULT_CROSSING_SPEED_KMH = 10.0
SCORES = ("energy", "ratio")
DAY_S = 86400.0


# --- candidates ------------------------------------------------------------------------------

def _drivable_lanes(edge) -> tuple[int, ...]:

    return tuple(i for i, lane in enumerate(edge.getLanes()) if _drivable(lane))


def _bump_rows(net, rows: list[dict]) -> pd.DataFrame:
    """Complete candidate rows (``bump_id, edge, pos_m, lane_indexes, design,
    crossing_speed_kmh``) with the bump-table columns and geometry."""
    out = []
    for r in rows:
        edge = net.getEdge(r["edge"])
        xy = netprep._bump_xy(edge, r["lane_indexes"][0], r["pos_m"])
        length = edge.getLength()
        out.append({**r, "lanes": r.get("lanes", ";".join(map(str, r["lane_indexes"]))),
                    "crossing_speed_mps": r["crossing_speed_kmh"] / 3.6,
                    "edge_length_m": length, "edge_speed_mps": edge.getSpeed(),
                    "edge_speed_kmh": edge.getSpeed() * 3.6,
                    "lane_count": len(r["lane_indexes"]),
                    "junction_distance_m": min(r["pos_m"], length - r["pos_m"]),
                    "x_m": float(xy[0]), "y_m": float(xy[1])})
    cols = ["bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh",
            "crossing_speed_mps", "lane_indexes", "edge_length_m", "edge_speed_mps",
            "edge_speed_kmh", "lane_count", "junction_distance_m", "x_m", "y_m"]
    return pd.DataFrame(out, columns=cols)


def generate_candidates(net, *, spacing_m: float = 25.0, junction_margin_m: float = 10.0,
                        crossing_speed_kmh: float = DEFAULT_CROSSING_SPEED_KMH,
                        design: str = DEFAULT_DESIGN) -> pd.DataFrame:
    """Candidate bumps along every drivable non-internal edge of ``net`` (a sumolib net).

    On an edge of length ``L`` the usable stretch is ``[margin, L - margin]``; candidates sit
    ``spacing_m`` apart, centred on it (one in the middle if it is shorter than the spacing;
    none if ``L < 2 margin``). Each spans all drivable lanes. Ids are ``EDGE@POS``.
    """
    if not spacing_m > 0:
        raise InputError(f"must be > 0, got {spacing_m}", field="spacing_m")
    if not junction_margin_m >= 0:
        raise InputError(f"must be >= 0, got {junction_margin_m}", field="junction_margin_m")
    sites = []  # (edge, its drivable lanes, usable length [m], candidates on it)
    for edge in sorted(net.getEdges(), key=lambda e: e.getID()):
        if edge.getFunction() not in ("", "normal") or edge.getID().startswith(":"):
            continue
        lanes = _drivable_lanes(edge)
        usable = edge.getLength() - 2 * junction_margin_m
        if lanes and usable >= 0:
            sites.append((edge, lanes, usable, int(math.floor(usable / spacing_m + 1e-9)) + 1))
    check_candidate_count(sum(n for *_, n in sites) or 1,  # before a row is made
                          f"candidates every {spacing_m:g} m (spacing_m)")
    rows = []
    for edge, lanes, usable, n in sites:
        first = junction_margin_m + 0.5 * (usable - (n - 1) * spacing_m)
        for k in range(n):
            pos = round(first + k * spacing_m, 2)
            rows.append({"bump_id": f"{edge.getID()}@{pos:.1f}", "edge": edge.getID(),
                         "pos_m": pos, "lanes": "all", "lane_indexes": lanes, "design": design,
                         "crossing_speed_kmh": float(crossing_speed_kmh)})
    if not rows:
        raise InputError("the network has no drivable edge long enough for a candidate "
                         f"(junction margin {junction_margin_m:g} m)")
    return _bump_rows(net, rows)


def read_candidates(path: str | Path, net, settings, *, design: str = DEFAULT_DESIGN,
                    crossing_speed_kmh: float = DEFAULT_CROSSING_SPEED_KMH) -> pd.DataFrame:
    """Candidates from a CSV like ``bumps.csv``; ``design``, ``crossing_speed_kmh`` and ``lanes``
    may be missing (filled with the defaults and ``all``). Validated like a bump file."""

    fill = {"design": design, "crossing_speed_kmh": f"{crossing_speed_kmh:g}", "lanes": "all"}
    bumps = read_bumps(Path(path), net, settings, defaults=fill)
    check_candidate_count(len(bumps), "candidates")
    rows = bumps[["bump_id", "edge", "pos_m", "lanes", "lane_indexes", "design",
                  "crossing_speed_kmh"]].to_dict("records")
    return _bump_rows(net, rows)


# --- scan and estimate -----------------------------------------------------------------------

def scan(scenario, candidates: pd.DataFrame, seed: int, *, begin_s: float | None = None,
         end_s: float | None = None,
         progress: Callable[[float, int], None] | None = None) -> costs.SimOutput:
    """One SUMO run on the original network with a virtual detector at every candidate lane."""
    prepared = costs.original_prepared(scenario, costs.site_detectors(candidates))
    return costs.simulate(scenario, prepared, seed, begin_s=begin_s, end_s=end_s,
                          progress=progress)


def crossing_speeds(free_mps: np.ndarray, set_mps: np.ndarray, seed: int) -> np.ndarray:
    """Speed [m/s] of each crossing over a bump set to ``set_mps``: ``min(free, set * r)``."""
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), _SPEED_STREAM]))
    r = np.clip(rng.normal(SPEED_RATIO_MEAN, SPEED_RATIO_SD, len(free_mps)), SPEED_RATIO_MIN,
                SPEED_RATIO_MAX)
    return np.minimum(np.asarray(free_mps, dtype=float), np.asarray(set_mps, dtype=float) * r)


def _gap_m(net, a, b) -> float:
    """Driving distance [m] from site ``a`` to site ``b`` on the same or the next edge, else inf."""
    if a.edge == b.edge:
        return b.pos_m - a.pos_m if b.pos_m > a.pos_m else math.inf
    ea, eb = net.getEdge(a.edge), net.getEdge(b.edge)
    if eb not in ea.getOutgoing():
        return math.inf
    end = ea.getLanes()[0].getShape()[-1]
    start = eb.getLanes()[0].getShape()[0]
    return ea.getLength() - a.pos_m + math.dist(end, start) + b.pos_m


def downstream_speeds(crossings: pd.DataFrame, candidates: pd.DataFrame, net,
                      horizon_m: float = DOWNSTREAM_HORIZON_M) -> np.ndarray:
    """Each crossing's mean speed [m/s] to the vehicle's next detector (inf if none within
    ``horizon_m`` on the same or the next edge)."""
    n = len(crossings)
    out = np.full(n, np.inf)
    if n == 0 or net is None:
        return out
    order = np.lexsort((crossings["time_s"].to_numpy(), crossings["vehicle_id"].to_numpy()))
    veh = crossings["vehicle_id"].to_numpy()[order]
    bump = crossings["bump_id"].to_numpy()[order]
    t = crossings["time_s"].to_numpy(dtype=float)[order]
    has_next = np.zeros(n, dtype=bool)
    has_next[:-1] = veh[1:] == veh[:-1]
    site = {r.bump_id: r for r in candidates.itertuples()}
    gaps: dict = {}
    v = np.full(n, np.inf)
    for i in np.flatnonzero(has_next):
        key = (bump[i], bump[i + 1])
        if key not in gaps:
            gaps[key] = _gap_m(net, site[key[0]], site[key[1]])
        d, dt = gaps[key], t[i + 1] - t[i]
        if d <= horizon_m and dt > 0:
            v[i] = d / dt
    out[order] = v
    return out


def estimate(base: costs.SimOutput, candidates: pd.DataFrame, designs: dict, *,
             drive: str = "mmr", net=None) -> pd.DataFrame:
    """Estimated harvest per candidate from the scan's counts at the bumps' crossing speeds.

    Returns ``candidates`` with ``est_vehicles``, ``est_vehicles_per_day``,
    ``est_free_speed_mps_mean``, ``est_crossing_speed_mps_mean``, ``est_energy_wh`` (generator),
    ``est_energy_delivered_wh`` (load x power-electronics efficiency),
    ``est_energy_delivered_wh_per_day`` (scaled to a day), ``est_kinetic_cost_wh`` and
    ``est_harvest_to_kinetic_cost``. ``net`` (sumolib) bounds the reference speed by the
    downstream speed (:func:`downstream_speeds`); without it the reference is the free speed.
    """

    cr = base.crossings
    ax = base.axles
    set_mps = cr["bump_id"].map(candidates.set_index("bump_id")["crossing_speed_mps"])
    v_free = cr["speed_mps"].to_numpy(dtype=float)
    v_c = crossing_speeds(v_free, set_mps.to_numpy(dtype=float), base.seed)
    ci = ax["crossing_index"].to_numpy(dtype=np.int64)
    off = ax["offset_m"].to_numpy(dtype=float)
    first_off = pd.Series(off).groupby(ci).transform("min").to_numpy()
    v_ax = np.maximum(v_c[ci], 0.1)
    ax = ax.assign(speed_mps=v_ax,
                   time_s=cr["time_s"].to_numpy(dtype=float)[ci] + (off - first_off) / v_ax)
    harvested = ModelChain(designs, drive).harvest(ax, cr) if len(ax) else \
        ax.assign(energy_j=0.0, energy_load_j=0.0)
    eff = {b: d.power_electronics_efficiency for b, d in designs.items()}
    harvested["delivered_j"] = harvested["energy_load_j"].to_numpy(dtype=float) * \
        harvested["bump_id"].map(eff).to_numpy(dtype=float)
    g = harvested.groupby("bump_id")
    v_ref = np.minimum(v_free, downstream_speeds(cr, candidates, net))
    kinetic = 0.5 * cr["mass_kg"].to_numpy(dtype=float) * np.maximum(v_ref ** 2 - v_c ** 2, 0.0)
    per_cr = pd.DataFrame({"bump_id": cr["bump_id"], "free": v_free, "cross": v_c,
                           "brake": kinetic}).groupby("bump_id")
    ids = candidates["bump_id"]
    scale = DAY_S / (base.end_s - base.begin_s)
    out = candidates.copy()
    out["est_vehicles"] = per_cr.size().reindex(ids).fillna(0).astype(np.int64).to_numpy()
    out["est_vehicles_per_day"] = out["est_vehicles"] * scale
    out["est_free_speed_mps_mean"] = per_cr["free"].mean().reindex(ids).to_numpy()
    out["est_crossing_speed_mps_mean"] = per_cr["cross"].mean().reindex(ids).to_numpy()
    out["est_energy_wh"] = (g["energy_j"].sum() / 3600.0).reindex(ids).fillna(0.0).to_numpy()
    out["est_energy_delivered_wh"] = (g["delivered_j"].sum() / 3600.0).reindex(ids) \
        .fillna(0.0).to_numpy()
    out["est_energy_delivered_wh_per_day"] = out["est_energy_delivered_wh"] * scale
    out["est_kinetic_cost_wh"] = (per_cr["brake"].sum() / 3600.0).reindex(ids).fillna(0.0) \
        .to_numpy()
    out["est_harvest_to_kinetic_cost"] = harvest_ratio(out["est_energy_delivered_wh"],
                                                       out["est_kinetic_cost_wh"])
    return out


def harvest_ratio(harvest_wh: pd.Series, cost_wh: pd.Series) -> pd.Series:
    """``harvest / cost``; infinite where a harvest costs nothing, NaN where both are zero."""
    h = harvest_wh.to_numpy(dtype=float)
    c = cost_wh.to_numpy(dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(c > 0, h / np.where(c > 0, c, 1.0), np.where(h > 0, np.inf, np.nan))
    return pd.Series(r, index=harvest_wh.index)


# --- ranking ---------------------------------------------------------------------------------

def network_distance(net, a, b, limit: float = math.inf) -> float:
    """Shortest driving distance [m] between two sites (rows with ``edge, pos_m``), either way."""
    if a.edge == b.edge:
        return abs(a.pos_m - b.pos_m)
    best = math.inf
    for p, q in ((a, b), (b, a)):
        ep, eq = net.getEdge(p.edge), net.getEdge(q.edge)
        path, cost = net.getShortestPath(ep, eq, maxCost=limit + ep.getLength() + eq.getLength())
        if path is not None:
            best = min(best, cost - p.pos_m - (eq.getLength() - q.pos_m))
    return best


def rank(est: pd.DataFrame, net, *, top: int = 5, max_speed_kmh: float = 50.0,
         min_spacing_m: float = 100.0, junction_margin_m: float = 10.0,
         max_lanes: int | None = None, score: str = "energy") -> pd.DataFrame:
    """Eligibility, score and greedy choice (see the module docstring).

    Returns ``est`` sorted by score with ``score``, ``eligible``, ``reason`` (why not chosen:
    ``speed limit``, ``junction``, ``lanes``, ``spacing``, ``no energy``, ``beyond top``) and
    ``rank`` (1..top for the chosen, 0 otherwise).
    """
    if score not in SCORES:
        raise InputError(f"unknown score {score!r} (known: {', '.join(SCORES)})", field="score")
    if top < 1:
        raise InputError(f"must be >= 1, got {top}", field="top")
    if not min_spacing_m >= 0:
        raise InputError(f"must be >= 0, got {min_spacing_m}", field="min_spacing_m")
    df = est.copy()
    df["score"] = (df["est_energy_delivered_wh"] if score == "energy"
                   else df["est_harvest_to_kinetic_cost"].fillna(0.0))
    reason = np.full(len(df), "", dtype=object)
    # limits are written as 13.89 m/s for 50 km/h: compare whole km/h
    reason[(df["edge_speed_kmh"].round() > max_speed_kmh + 1e-9).to_numpy()] = "speed limit"
    near = (df["junction_distance_m"] < junction_margin_m - 1e-6).to_numpy()
    reason[near & (reason == "")] = "junction"
    if max_lanes is not None:
        reason[(df["lane_count"] > max_lanes).to_numpy() & (reason == "")] = "lanes"
    reason[(df["est_energy_delivered_wh"] <= 0).to_numpy() & (reason == "")] = "no energy"
    df["eligible"] = reason == ""
    df["reason"] = reason
    df = df.sort_values(["score", "bump_id"], ascending=[False, True], kind="stable") \
        .reset_index(drop=True)
    chosen: list = []
    ranks = np.zeros(len(df), dtype=np.int64)
    for i, row in enumerate(df.itertuples()):
        if not row.eligible:
            continue
        if len(chosen) >= top:
            df.at[i, "reason"] = "beyond top"
            continue
        if any(network_distance(net, row, c, min_spacing_m) < min_spacing_m for c in chosen):
            df.at[i, "reason"] = "spacing"
            continue
        chosen.append(row)
        ranks[i] = len(chosen)
    df["rank"] = ranks
    return df


# --- the whole study -------------------------------------------------------------------------

@dataclass(repr=False)
class SiteResult(Summary):
    """A siting study. ``candidates``: every candidate with estimate, eligibility and rank;
    ``ranking``: the chosen bumps, estimate and re-run side by side with costs and comfort."""

    scenario: object
    candidates: pd.DataFrame
    ranking: pd.DataFrame
    chosen_bumps: pd.DataFrame
    scan: costs.SimOutput
    rerun: costs.SimOutput
    provenance: dict = field(default_factory=dict)

    def _summary_head(self) -> str:
        p = self.provenance
        best = ", ".join(f"{b} {num(v / 1000.0)}" for b, v in zip(self.ranking["bump_id"],
                                                                    self.ranking["rerun_energy_delivered_wh_per_day"]))
        return (f"{p.get('scenario', '')}, {len(self.candidates):,} candidates, {len(self.ranking)} chosen "
                f"(delivered in the re-run, scaled to a day [kWh/day]: {best})")

    def _summary_tables(self) -> list[tuple[str, pd.DataFrame]]:
        return [("candidates", self.candidates), ("ranking", self.ranking), ("chosen_bumps", self.chosen_bumps)]


def chosen_budgets(result: SiteResult) -> dict[str, pd.DataFrame]:
    """``hourly, daily, classes, sizing, soc`` of the chosen bumps in the re-run with real bumps
    (each bump with its own design, the study's drive), through the model chain."""

    rerun = result.rerun
    chain = ModelChain.for_bumps(result.chosen_bumps, drive=result.provenance.get("drive", "mmr"))
    tables = chain.run(rerun.axles, rerun.crossings, begin_s=rerun.begin_s, end_s=rerun.end_s, seed=int(rerun.seed))
    return {k: tables[k] for k in ("hourly", "daily", "classes", "sizing", "soc")}


def write_bump_csv(chosen: pd.DataFrame, path: Path) -> Path:
    """The chosen bumps as a scenario bump file (``bump_id,edge,pos_m,lanes,design,...``)."""

    cols = ["bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh"]
    return write_csv_table(chosen[cols], path)  # ids quoted: one starting with # stays data


def site_scenario(scenario_dir, *, candidates: str | Path = "all", top: int = 5,
                  max_speed_kmh: float = 50.0, min_spacing_m: float = 100.0,
                  junction_margin_m: float = 10.0, spacing_m: float = 25.0,
                  max_lanes: int | None = None, score: str = "energy",
                  crossing_speed_kmh: float = DEFAULT_CROSSING_SPEED_KMH,
                  design: str = DEFAULT_DESIGN, drive: str = "mmr", seed: int | None = None,
                  begin_s: float | None = None, end_s: float | None = None,
                  progress: Callable[[str, float, int], None] | None = None) -> SiteResult:
    """Rank candidate sites on a scenario and re-run the best ``top`` as real bumps.

    Parameters
    ----------
    scenario_dir : scenario folder (its own bumps are ignored) or a loaded Scenario.
    candidates : ``"all"`` (generated every ``spacing_m`` [m], ``junction_margin_m`` [m] from
        junctions) or a CSV like ``bumps.csv`` (design/crossing_speed_kmh/lanes optional).
    top : how many bumps to choose. max_speed_kmh : highest road speed limit [km/h].
    min_spacing_m : least driving distance between chosen bumps [m]. max_lanes : most lanes.
    score : ``"energy"`` or ``"ratio"`` (see :func:`rank`).
    crossing_speed_kmh, design : of generated candidates (and of file rows lacking them).
    drive : ``"mmr"`` or ``"rigid"``. seed : SUMO and draw seed (default: scenario's first).
    begin_s, end_s : simulated period [s]. progress : ``progress(stage, sim_time_s, n)``.
    """
    import sumolib


    check_drive(drive)
    if score not in SCORES:
        raise InputError(f"unknown score {score!r} (known: {', '.join(SCORES)})", field="score")
    sc = scenario_dir if isinstance(scenario_dir, Scenario) else load_scenario(scenario_dir)
    seed = check_seed(sc.seeds[0] if seed is None else seed)
    net = sumolib.net.readNet(str(sc.net_file), withInternal=False)
    if str(candidates) == "all":
        cand = generate_candidates(net, spacing_m=spacing_m, junction_margin_m=junction_margin_m,
                                   crossing_speed_kmh=crossing_speed_kmh, design=design)
    else:
        netw = sumolib.net.readNet(str(sc.net_file), withInternal=True)
        cand = read_candidates(candidates, netw, sc.settings, design=design,
                               crossing_speed_kmh=crossing_speed_kmh)
    loaded = {name: load_design(name) for name in sorted(set(cand["design"]))}
    designs = {b: loaded[d] for b, d in zip(cand["bump_id"], cand["design"])}

    def stage(name):
        return None if progress is None else (lambda t, n: progress(name, t, n))

    base = scan(sc, cand, seed, begin_s=begin_s, end_s=end_s, progress=stage("scan"))
    est = estimate(base, cand, designs, drive=drive, net=net)
    ranked = rank(est, net, top=top, max_speed_kmh=max_speed_kmh, min_spacing_m=min_spacing_m,
                  junction_margin_m=junction_margin_m, max_lanes=max_lanes, score=score)
    chosen = ranked[ranked["rank"] > 0].sort_values("rank").reset_index(drop=True)
    if chosen.empty:
        raise InputError(f"no candidate meets the constraints (max speed {max_speed_kmh:g} "
                         f"km/h, junction margin {junction_margin_m:g} m, lanes {max_lanes})",
                         field="candidates")

    with lifeline.temporary_folder("site") as tmp:
        csv = write_bump_csv(chosen, Path(tmp) / "chosen_bumps.csv")
        sc_bumps = costs.with_bumps(sc, csv)
        chosen_designs = {b: designs[b] for b in chosen["bump_id"]}
        rerun = costs.simulate(sc_bumps, netprep.prepare(sc_bumps), seed, begin_s=begin_s,
                               end_s=end_s, progress=stage("rerun"))
    harvested = ModelChain(chosen_designs, drive).harvest(rerun.axles, rerun.crossings)
    base_chosen = replace(base, crossings=base.crossings[
        base.crossings["bump_id"].isin(chosen["bump_id"])])
    cost = costs.cost_table(base_chosen, rerun, sc_bumps.bumps, chosen_designs, drive, harvested)
    ranking = side_by_side(chosen, cost, rerun, harvested)
    prov = {"scenario": sc.name, "scenario_dir": str(sc.dir), "seed": seed,
            "begin_s": base.begin_s, "end_s": base.end_s, "drive": drive, "score": score,
            "candidates": str(candidates), "top": top, "max_speed_kmh": max_speed_kmh,
            "min_spacing_m": min_spacing_m, "junction_margin_m": junction_margin_m,
            "spacing_m": spacing_m, "max_lanes": max_lanes, "version": __version__,
            "speed_ratio_mean": SPEED_RATIO_MEAN, "speed_ratio_sd": SPEED_RATIO_SD,
            "downstream_horizon_m": DOWNSTREAM_HORIZON_M,
            "n_candidates": len(cand), "trips_scan": len(base.trips),
            "trips_rerun": len(rerun.trips)}
    keep = sc_bumps.bumps.drop(columns=["lane_indexes"])
    return SiteResult(sc, ranked, ranking, keep, base, rerun, prov)


def side_by_side(chosen: pd.DataFrame, cost: pd.DataFrame, rerun: costs.SimOutput,
                 harvested: pd.DataFrame) -> pd.DataFrame:
    """Chosen bumps: estimate (``est_``) and re-run with real bumps (``rerun_``), costs, comfort."""
    scale = DAY_S / (rerun.end_s - rerun.begin_s)
    eff_wh = cost.set_index("bump_id")["harvested_wh"]
    g = harvested.groupby("bump_id")
    ids = chosen["bump_id"]
    cols = ["rank", "bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh",
            "edge_speed_kmh", "junction_distance_m", "score", "est_vehicles",
            "est_vehicles_per_day", "est_free_speed_mps_mean", "est_crossing_speed_mps_mean",
            "est_energy_wh", "est_energy_delivered_wh", "est_energy_delivered_wh_per_day",
            "est_kinetic_cost_wh", "est_harvest_to_kinetic_cost"]
    out = chosen[cols].copy()
    veh = rerun.crossings.groupby("bump_id").size()
    out["rerun_vehicles"] = veh.reindex(ids).fillna(0).astype(np.int64).to_numpy()
    out["rerun_vehicles_per_day"] = out["rerun_vehicles"] * scale
    out["rerun_crossing_speed_mps_mean"] = rerun.crossings.groupby("bump_id")["speed_mps"] \
        .mean().reindex(ids).to_numpy()
    out["speed_ratio_measured"] = out["rerun_crossing_speed_mps_mean"] / \
        (chosen["crossing_speed_kmh"].to_numpy() / 3.6)
    out["rerun_energy_wh"] = (g["energy_j"].sum() / 3600.0).reindex(ids).fillna(0.0).to_numpy()
    out["rerun_energy_delivered_wh"] = eff_wh.reindex(ids).fillna(0.0).to_numpy()
    out["rerun_energy_delivered_wh_per_day"] = out["rerun_energy_delivered_wh"] * scale
    c = cost.set_index("bump_id").drop(columns=["harvested_wh", "vehicles"])
    return out.join(c, on="bump_id").reset_index(drop=True)


def write_site_reports(result: SiteResult, out: str | Path) -> dict[str, Path]:
    """``site_ranking.parquet`` (chosen, side by side), ``site_candidates.parquet`` (all),
    ``chosen_bumps.csv`` (a scenario bump file), ``site_map.png``, ``report.html`` and, where the
    network has a projection, ``site_candidates.geojson`` (WGS 84), written together."""
    from sbeh_yield.output.plots import plot_network_map

    prov = dict(result.provenance)
    units = {"score": "Wh" if prov.get("score") == "energy" else "1"}
    tables = {"site_ranking": result.ranking, "site_candidates": result.candidates.drop(columns=["lane_indexes"])}
    energy = result.ranking.set_index("bump_id")["rerun_energy_delivered_wh_per_day"]

    def extra(folder: Path) -> list[Path]:
        from sbeh_yield.output.html import render_report

        page, page_prov, notes = report_inputs(chosen_budgets(result), prov, scenario=result.scenario)
        notes = [f"Siting study: the page shows the {len(result.ranking)} chosen sites re-run with real bumps; "
                 "site_ranking.parquet ranks every candidate.", *notes]
        geo = write_candidates(result.candidates, result.ranking, result.scenario.net_file,
                               folder / "site_candidates.geojson", prov)
        return [write_bump_csv(result.ranking, folder / "chosen_bumps.csv"),
                plot_network_map(result.scenario.net_file, result.ranking[["bump_id", "edge", "pos_m"]],
                                 energy / 1000.0, folder / "site_map.png",
                                 title=f"{result.scenario.name}: chosen sites, delivered energy with real bumps",
                                 what="delivered energy in the re-run, scaled to a day [kWh/day]"),
                render_report(page, folder / "report.html", provenance=page_prov, notes=notes)] + \
            ([] if geo is None else [geo])

    paths = write_tables(tables, out, provenance=prov, units=units, extra=extra)
    return dict(zip(("ranking", "candidates", "bumps", "map", "report", "candidates_geojson"), paths))


__all__ = ["site_scenario", "SiteResult", "generate_candidates", "read_candidates", "scan",
           "estimate", "rank", "crossing_speeds", "downstream_speeds", "harvest_ratio", "network_distance", "side_by_side",
           "write_site_reports", "write_bump_csv"]
