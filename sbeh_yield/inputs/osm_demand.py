"""The demand of an OSM scenario: routes sampled to match counts at stations, or each street's
road-class default (:mod:`sbeh_yield.inputs.road_demand`), with SUMO's routeSampler
(:mod:`sbeh_yield.inputs.sampled_demand`); and what the scenario says about it.

With counts the window is the hours counted (or ``window``, a part of them); counts covering all
24 hours give the scenario's ``[hourly_profile]`` (named ``counts``), which expands a shorter
window to a day in place of the generic profile. Counts with timestamps (on one date) give the
built scenario's ``[clock]``: midnight of that date in ``--timezone``'s zone, else at the
timestamps' UTC offset, else UTC (:func:`sbeh_yield.inputs.stations.counts_clock`). The same
sampling (:func:`sample_counts`) serves a run of an existing scenario whose ``[demand]`` counts
have no routes yet (:mod:`sbeh_yield.traffic.counted_routes`).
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
from sbeh_yield.inputs.stations import counts_window, profile_from_counts  # noqa: F401 (the build's, re-exported)


@dataclass
class DemandBuild:
    """What the demand build made: the window, vehicles per class, notes, extra TOML, and the
    clock the counts' timestamps give (None: none)."""

    demand: object  # osm.Demand with the window the demand covers
    mode: str  # "counts", "road_class" or "random"
    vehicles: dict[str, int]
    notes: list[str] = field(default_factory=list)
    toml: str = ""
    files: dict[str, str] = field(default_factory=dict)
    clock: object = None  # sbeh_yield.inputs.clock.Clock


def sample_counts(net_file: Path, counts: st.StationCounts, stations: pd.DataFrame, folder: Path, classes, *,
                  seed: int, hours: tuple[int, int], where: Path, type_prefix: str = ""
                  ) -> tuple[sd.SampledDemand, list[str]]:
    """``folder/routes.rou.xml`` and ``folder/vtypes.add.xml``: routes sampled (routeSampler) to the
    counts of the ``hours`` ``[first, end)`` at their resolved ``stations``, and the notes on the
    counted edges no candidate route of their class passes. ``where``: the file errors name;
    ``type_prefix``: before each class key in the vType ids."""
    lo, hi = hours
    c = counts.counts[(counts.counts["hour"] >= lo) & (counts.counts["hour"] < hi)]
    targets = rd.count_targets(c, stations)
    vtypes = sd.write_class_vtypes(sorted(targets["class_key"].unique()), folder / "vtypes.add.xml", classes,
                                   type_prefix)
    res = sd.sample_routes(net_file, targets, folder, seed=seed, begin_s=lo * 3600.0, end_s=hi * 3600.0,
                           vtypes=vtypes, classes=classes, extract=where, via=True, type_prefix=type_prefix)
    notes = [f"{_station_of(stations, e)} (edge {e}, {k}): no candidate route of the class passes it; its counts "
             "cannot be met (an island of the network, or a road the class may not use)" for k, e in res.unreachable]
    return res, notes


def build_counts_demand(net_file: Path, net, bumps: pd.DataFrame, counts_file: Path, demand, folder: Path,
                        extract: Path, classes, *, window=None, radius_m: float = st.STATION_RADIUS_M,
                        timezone: str | None = None) -> DemandBuild:
    """Routes matching the counts of ``counts_file`` at its stations; ``stations.csv`` and
    ``counts.csv`` (a copy) written into ``folder``. Timestamped counts give the clock (midnight
    of their date in ``timezone``, else at their UTC offset, else UTC)."""
    counts = st.read_station_counts(counts_file, classes)
    clock = st.counts_clock(counts, None, file=counts_file, timezone=timezone)
    wanted = {s[5:] for s in counts.counts["station"] if s.startswith("node/")}
    stations = st.resolve_stations(counts, net, bumps, node_lonlat=st.node_positions(extract, wanted),
                                   radius_m=radius_m)
    lo, hi = counts_window(counts, window, counts_file)
    demand = dataclasses.replace(demand, begin_hour=lo, hours=float(hi - lo))
    res, notes = sample_counts(net_file, counts, stations, folder, classes, seed=demand.seed, hours=(lo, hi),
                               where=extract)
    shutil.copyfile(counts_file, folder / "counts.csv")
    write_csv_table(stations.drop(columns="line"), folder / "stations.csv")
    toml = (f'\n[demand]\nmode = "counts"\ncounts = "counts.csv"\nstations = "stations.csv"\n'
            f'routes = "{st.OSM_ROUTES}"\nstation_radius_m = {radius_m!r}\nnotes = {_toml_list(notes)}\n')
    profile = profile_from_counts(counts)
    if profile is not None:
        toml += (f'\n[hourly_profile]\nname = "counts"\nshares_pct = {profile!r}\n')
    return DemandBuild(demand, "counts", res.vehicles, notes, toml,
                       {"counts": str(counts_file), "stations": "stations.csv"}, clock)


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
    toml = (f'\n[demand]\nmode = "road_class"\nroutes = "{st.OSM_ROUTES}"\nnotes = {_toml_list([note])}\n'
            f'\n[uncertainty]\ndemand_pct = {round(pct, 1)!r}\n')
    return DemandBuild(demand, "road_class", res.vehicles, [note], toml,
                       {"road_class_table": str(table.path), "demand_uncertainty_pct": round(pct, 1)})


def _station_of(stations: pd.DataFrame, edge: str) -> str:
    s = stations.loc[stations["edge"] == edge, "station"]
    return f"station {s.iloc[0]}" if len(s) else f"edge {edge}"


def _toml_list(items: list[str]) -> str:
    return "[" + ", ".join(json.dumps(i, ensure_ascii=False) for i in items) + "]"


__all__ = ["DemandBuild", "sample_counts", "build_counts_demand", "build_road_class_demand", "profile_from_counts", "counts_window"]
