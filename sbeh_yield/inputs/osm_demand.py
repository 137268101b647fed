"""The demand of an OSM scenario: routes sampled to match counts at stations, or each street's
road-class default (:mod:`sbeh_yield.inputs.road_demand`), with SUMO's routeSampler
(:mod:`sbeh_yield.inputs.sampled_demand`); and what the scenario says about it.

With counts the window is the hours counted (or ``window``, a part of them); counts covering all
24 hours give the scenario's ``[hourly_profile]`` (named ``counts``), which expands a shorter
window to a day in place of the generic profile. The scenario has no calendar clock: a count's
timestamp sets only its hour (and must lie on one date).
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs import road_demand as rd
from sbeh_yield.inputs import sampled_demand as sd
from sbeh_yield.inputs import stations as st
from sbeh_yield.inputs.csvtable import write_csv_table


@dataclass
class DemandBuild:
    """What the demand build made: the window, vehicles per class, notes, extra TOML."""

    demand: object  # osm.Demand with the window the demand covers
    mode: str  # "counts", "road_class" or "random"
    vehicles: dict[str, int]
    notes: list[str] = field(default_factory=list)
    toml: str = ""
    files: dict[str, str] = field(default_factory=dict)


def counts_window(counts: st.StationCounts, window: tuple[int, int] | None, path) -> tuple[int, int]:
    """``[first, end)`` hours simulated: ``window`` (inside the counted hours) or the hours counted."""
    hours = counts.hours
    lo, hi = (hours[0], hours[-1] + 1) if window is None else window
    if not 0 <= lo < hi <= 24:
        raise InputError(f"expected hours H1-H2 with 0 <= H1 < H2 <= 24, got {lo}-{hi}", field="--window")
    if window is not None and not any(lo <= h < hi for h in hours):
        raise InputError(f"no count in the hours {lo}-{hi} (counted: {hours[0]}-{hours[-1] + 1})", file=path,
                         field="--window")
    return lo, hi


def profile_from_counts(counts: st.StationCounts) -> list[float] | None:
    """Percent of the day per hour (all stations and classes) when the counts cover 24 hours."""
    if counts.hours != list(range(24)):
        return None
    per_hour = counts.counts.groupby("hour")["count"].sum().reindex(range(24), fill_value=0)
    total = float(per_hour.sum())
    return None if total <= 0 else [round(100.0 * v / total, 6) for v in per_hour]


def build_counts_demand(net_file: Path, net, bumps: pd.DataFrame, counts_file: Path, demand, folder: Path,
                        extract: Path, classes, *, window=None, radius_m: float = st.STATION_RADIUS_M) -> DemandBuild:
    """Routes matching the counts of ``counts_file`` at its stations; ``stations.csv`` and
    ``counts.csv`` (a copy) written into ``folder``."""
    counts = st.read_station_counts(counts_file, classes)
    wanted = {s[5:] for s in counts.counts["station"] if s.startswith("node/")}
    stations = st.resolve_stations(counts, net, bumps, node_lonlat=st.node_positions(extract, wanted),
                                   radius_m=radius_m)
    lo, hi = counts_window(counts, window, counts_file)
    demand = dataclasses.replace(demand, begin_hour=lo, hours=float(hi - lo))
    c = counts.counts[(counts.counts["hour"] >= lo) & (counts.counts["hour"] < hi)]
    targets = rd.count_targets(c, stations)
    vtypes = sd.write_class_vtypes(sorted(targets["class_key"].unique()), folder / "vtypes.add.xml", classes)
    res = sd.sample_routes(net_file, targets, folder, seed=demand.seed, begin_s=demand.begin_s, end_s=demand.end_s,
                           vtypes=vtypes, classes=classes, extract=extract, via=True)
    shutil.copyfile(counts_file, folder / "counts.csv")
    write_csv_table(stations.drop(columns="line"), folder / "stations.csv")
    notes = [f"{_station_of(stations, e)} (edge {e}, {k}): no candidate route of the class passes it; its counts "
             "cannot be met (an island of the network, or a road the class may not use)" for k, e in res.unreachable]
    toml = (f'\n[demand]\nmode = "counts"\ncounts = "counts.csv"\nstations = "stations.csv"\n'
            f'station_radius_m = {radius_m!r}\nnotes = {_toml_list(notes)}\n')
    profile = profile_from_counts(counts)
    if profile is not None:
        toml += (f'\n[hourly_profile]\nname = "counts"\nshares_pct = {profile!r}\n')
    return DemandBuild(demand, "counts", res.vehicles, notes, toml,
                       {"counts": str(counts_file), "stations": "stations.csv"})


def build_road_class_demand(net_file: Path, net, bumps: pd.DataFrame, demand, folder: Path, extract: Path,
                            classes, profile, car_edge) -> DemandBuild:
    """Routes matching each street's road-class default over the window."""
    table = rd.load_road_classes()
    hours = list(range(demand.begin_hour, demand.begin_hour + max(1, int(-(-demand.hours // 1)))))
    hours = [h for h in hours if h < 24]
    targets = rd.road_class_targets(net, table, profile, hours, car_edge)
    if targets.empty:
        raise InputError("no street of a class of data/road_class_demand.toml is open to cars", file=extract)
    vtypes = sd.write_class_vtypes([rd.CAR, rd.TRUCK, rd.BUS], folder / "vtypes.add.xml", classes)
    res = sd.sample_routes(net_file, targets, folder, seed=demand.seed, begin_s=demand.begin_s, end_s=demand.end_s,
                           vtypes=vtypes, classes=classes, extract=extract, via=False)
    bump_classes = sorted({rd.highway_of(net.getEdge(e)) for e in bumps["edge"]})
    pct = rd.demand_uncertainty_pct(table, bump_classes)
    note = (f"demand is a default by OSM road class (data/road_class_demand.toml: AADT ranges of FHWA functional "
            f"classes, the middle of each range, split by the hourly profile '{profile.name}'), not counted; the "
            f"bumps' streets are {', '.join(bump_classes)}; demand uncertainty {pct:.0f} % (the widest of their "
            f"ranges as a uniform distribution); {', '.join(table.skip)} carry no target")
    toml = (f'\n[demand]\nmode = "road_class"\nnotes = {_toml_list([note])}\n'
            f'\n[uncertainty]\ndemand_pct = {round(pct, 1)!r}\n')
    return DemandBuild(demand, "road_class", res.vehicles, [note], toml,
                       {"road_class_table": str(table.path), "demand_uncertainty_pct": round(pct, 1)})


def _station_of(stations: pd.DataFrame, edge: str) -> str:
    s = stations.loc[stations["edge"] == edge, "station"]
    return f"station {s.iloc[0]}" if len(s) else f"edge {edge}"


def _toml_list(items: list[str]) -> str:
    return "[" + ", ".join(json.dumps(i, ensure_ascii=False) for i in items) + "]"


__all__ = ["DemandBuild", "build_counts_demand", "build_road_class_demand", "profile_from_counts", "counts_window"]
