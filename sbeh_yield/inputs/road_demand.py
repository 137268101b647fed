"""Hourly edge targets for the route sampler: from counts at stations, or by road class.

- :func:`count_targets`: a station's count on its edge; a count of both directions is split
  evenly between them (the larger half first).
- :func:`road_class_targets`: every street of a class of ``data/road_class_demand.toml`` gets
  the middle of its AADT range (halved per direction on a two-way road, and on each carriageway
  of a divided road, which OSM maps as two one-way ways) times the hourly
  profile's share of the hour, split into cars, trucks (``rigid_truck``) and buses by the
  class's shares. The range's spread is the demand uncertainty it carries
  (:func:`demand_uncertainty_pct`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.paths import data_dir

ROAD_FILE = "road_class_demand.toml"
#: Class keys of the road-class demand: cars, trucks and buses.
CAR, TRUCK, BUS = "passenger_car", "rigid_truck", "bus"


@dataclass(frozen=True)
class RoadClass:
    """One OSM highway class: AADT range [veh/d, both directions], heavy and bus shares [1]."""

    highway: str
    functional_class: str
    aadt_low: float
    aadt_high: float
    heavy_share: float
    bus_share: float

    @property
    def aadt_mid(self) -> float:
        return 0.5 * (self.aadt_low + self.aadt_high)

    @property
    def uncertainty_pct(self) -> float:
        """Uniform range as a relative standard uncertainty [%] (GUM 4.3.7)."""
        return 100.0 * (self.aadt_high - self.aadt_low) / (2.0 * math.sqrt(3.0)) / self.aadt_mid


@dataclass(frozen=True)
class RoadTable:
    classes: dict[str, RoadClass]
    skip: tuple[str, ...]
    sources: dict[str, str]
    path: Path


def load_road_classes(path: str | Path | None = None) -> RoadTable:
    """``data/road_class_demand.toml`` checked: every class sourced, ranges ordered, shares in [0, 1]."""
    path = Path(path) if path else data_dir() / ROAD_FILE
    raw = load_toml(path)
    check_keys(raw, {"description", "skip", "classes", "sources"}, file=path)
    sources = raw.get("sources", {})
    for key in ("aadt", "functional_class", "heavy_share", "bus_share", "skip"):
        if not str(sources.get(key, "")).strip():
            raise InputError("no source", file=path, field=f"sources.{key}")
    out = {}
    for hw, spec in raw.get("classes", {}).items():
        where = f"classes.{hw}"
        check_keys(spec, {"functional_class", "aadt", "heavy_share", "bus_share"}, file=path, where=where)
        rng = spec.get("aadt")
        if not (isinstance(rng, list) and len(rng) == 2 and all(isinstance(x, (int, float)) for x in rng)
                and 0 < rng[0] <= rng[1]):
            raise InputError(f"expected [low, high] with 0 < low <= high, got {rng!r}", file=path, field=f"{where}.aadt")
        heavy = number(spec, "heavy_share", file=path, where=where, minimum=0.0)
        bus = number(spec, "bus_share", file=path, where=where, minimum=0.0)
        if not bus <= heavy <= 1.0:
            raise InputError(f"need 0 <= bus_share <= heavy_share <= 1, got {bus:g}, {heavy:g}", file=path, field=where)
        out[hw] = RoadClass(hw, str(spec.get("functional_class", "")), float(rng[0]), float(rng[1]), heavy, bus)
    if not out:
        raise InputError("no classes", file=path, field="classes")
    return RoadTable(out, tuple(raw.get("skip", [])), {k: str(v) for k, v in sources.items()}, path)


def highway_of(edge) -> str:
    """OSM highway value of a netconvert edge (type ``highway.residential`` -> ``residential``)."""
    t = (edge.getType() or "").split("|")[0]
    return t.split(".", 1)[1] if t.startswith("highway.") else t


#: A one-way edge with an edge of its class running the other way within this distance [m] is a
#: carriageway of a divided road (OSM maps each as a one-way way): the two halves' centre lines
#: are two lanes and a median apart, 10-20 m in a town (engineering value; parallel streets of
#: a block are further apart).
CARRIAGEWAY_M = 25.0
#: ... and "the other way" is a heading at least this far from the edge's own [deg].
OPPOSITE_DEG = 135.0


def _two_way(edge, net=None) -> bool:
    """The edge's road carries both directions: an edge runs back from its end to its start beside
    it, or (with ``net``) the edge is one carriageway of a divided road (:func:`_carriageway`)."""
    if any(o.getToNode() is edge.getFromNode() for o in edge.getToNode().getOutgoing()):
        return True
    return net is not None and _carriageway(edge, net)


def _heading(edge) -> float:
    (x0, y0), (x1, y1) = edge.getFromNode().getCoord(), edge.getToNode().getCoord()
    return math.degrees(math.atan2(y1 - y0, x1 - x0))


def _carriageway(edge, net) -> bool:
    """A one-way edge with a one-way edge of the same OSM highway class heading the other way
    within :data:`CARRIAGEWAY_M` of its middle."""
    import warnings

    from sumolib import geomhelper

    shape = edge.getShape()
    x, y = geomhelper.positionAtShapeOffset(shape, geomhelper.polyLength(shape) / 2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "rtree not available"
        near = net.getNeighboringEdges(x, y, CARRIAGEWAY_M, includeJunctions=False)
    own, hw = _heading(edge), highway_of(edge)
    for other, _ in near:
        if other is edge or other.getFunction() == "internal" or highway_of(other) != hw or _two_way(other):
            continue
        turn = abs((_heading(other) - own + 180.0) % 360.0 - 180.0)
        if turn >= OPPOSITE_DEG:
            return True
    return False


def road_class_targets(net, table: RoadTable, profile, hours: list[int], car_edge) -> pd.DataFrame:
    """``edge, hour, class_key, count`` for every street open to cars of a listed class."""
    rows = []
    for edge in net.getEdges():
        if edge.getFunction() == "internal" or not car_edge(edge):
            continue
        rc = table.classes.get(highway_of(edge))
        if rc is None:
            continue
        per_dir = rc.aadt_mid / (2.0 if _two_way(edge, net) else 1.0)
        for h in hours:
            total = per_dir * profile.shares[h]
            for key, share in ((CAR, 1.0 - rc.heavy_share), (TRUCK, rc.heavy_share - rc.bus_share), (BUS, rc.bus_share)):
                n = int(round(total * share))
                if n > 0:
                    rows.append((edge.getID(), h, key, n))
    return pd.DataFrame(rows, columns=["edge", "hour", "class_key", "count"])


def count_targets(counts: pd.DataFrame, stations: pd.DataFrame) -> pd.DataFrame:
    """``edge, hour, class_key, count`` of station counts; a count over two edges split evenly."""
    m = counts.merge(stations[["station", "direction", "edge"]], on=["station", "direction"])
    m = m.sort_values(["station", "direction", "hour", "class_key", "edge"], kind="stable")
    g = m.groupby(["station", "direction", "hour", "class_key"], sort=False)
    n = g["edge"].transform("count").to_numpy()
    k = g.cumcount().to_numpy()
    c = m["count"].to_numpy()
    m["count"] = c // n + (k < c % n)
    return m.groupby(["edge", "hour", "class_key"], as_index=False)["count"].sum().astype({"count": np.int64})


def demand_uncertainty_pct(table: RoadTable, highways) -> float:
    """The largest spread [%] among the road classes the bumps lie on (the table's own largest if none)."""
    vals = [table.classes[h].uncertainty_pct for h in highways if h in table.classes]
    return max(vals) if vals else max(rc.uncertainty_pct for rc in table.classes.values())


__all__ = ["RoadClass", "RoadTable", "load_road_classes", "road_class_targets", "count_targets",
           "demand_uncertainty_pct", "highway_of"]
