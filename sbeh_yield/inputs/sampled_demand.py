"""Routes that match counts, with SUMO's own tools: candidates from ``randomTrips.py`` (routed by
duarouter), a sample of them that meets hourly edge counts from ``routeSampler.py``, per class.

As SUMO's documentation describes (Tools/Turns, "routeSampler.py"): the candidate routes come
from randomTrips with ``--route-file`` (duarouter validates them); routeSampler samples from
them so that the edge counts of an edgeData file (attribute ``entered``, one interval per
hour) are met. Where the targets are a few counted edges, each candidate is made to pass one
of them (randomTrips ``--intermediate 1`` with via weights on the counted edges only,
``--weights-prefix``), else most random trips would pass none. One call of each tool per
vehicle class (a vType whose id is the class key of ``data/vehicle_classes.toml``), in
parallel; the tools run with the eclipse-sumo wheel's python and binaries.

A target edge that no candidate route of its class passes (a station the routes cannot reach:
an island of the network, a dead end against its direction) is named in the result's
``unreachable``, not dropped in silence.
"""

from __future__ import annotations

import os
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from sbeh_yield import sumo as installed
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.sumotools import run_tools as _run_all

#: Candidate routes per counted edge of a class (counts mode), and at least this many in all.
CANDIDATES_PER_EDGE = 30
MIN_CANDIDATES = 200
#: Candidate routes per class where every street has a target (road-class mode).
NETWORK_CANDIDATES = {"passenger_car": 4000, "rigid_truck": 800, "bus": 300}
#: randomTrips: start and end at least this far apart [m]; edges at the border weigh this much more.
MIN_TRIP_DISTANCE_M = 300.0
FRINGE_FACTOR = 5.0
SECONDS_PER_HOUR = 3600.0


@dataclass
class SampledDemand:
    """The sampled routes: vehicles per class, the target edges no candidate of their class passes
    (``(class_key, edge)``) and the tools' wall times [s]."""

    routes: Path
    vehicles: dict[str, int]
    unreachable: list[tuple[str, str]] = field(default_factory=list)
    candidates: dict[str, int] = field(default_factory=dict)


def vclass_of(class_key: str, classes) -> str:
    """The SUMO vClass a class's vehicles get (its first mapped vClass; ``passenger`` for a class
    reached only through ``sbeh.class``, such as ``suv``)."""
    vc = classes[class_key].vclasses
    return vc[0] if vc else "passenger"


def write_class_vtypes(keys, path: Path, classes, type_prefix: str = "") -> Path:
    """vTypes named ``<type_prefix><class key>``, SUMO's defaults of their vClass, ``sbeh.class`` set."""
    root = ET.Element("additional")
    for key in keys:
        vt = ET.SubElement(root, "vType", id=type_prefix + key, vClass=vclass_of(key, classes))
        ET.SubElement(vt, "param", key="sbeh.class", value=key)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def _edgedata(targets: pd.DataFrame, path: Path) -> Path:
    """An edgeData file of hourly counts (``entered``), one interval per hour."""
    root = ET.Element("data")
    for hour, g in targets.groupby("hour", sort=True):
        b = float(hour) * SECONDS_PER_HOUR
        iv = ET.SubElement(root, "interval", id=f"h{int(hour):02d}", begin=repr(b), end=repr(b + SECONDS_PER_HOUR))
        for r in g.groupby("edge", sort=True)["count"].sum().items():
            ET.SubElement(iv, "edge", id=str(r[0]), entered=str(int(r[1])))
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def _via_router(trips: Path, edges: list[str], net: Path, vtypes: Path, out: Path, seed: int) -> list[str]:
    """Give the random trips of ``trips`` a ``via`` through the counted ``edges`` in turn (rewrites
    the file) and return the duarouter call that routes them into ``out`` (unroutable trips dropped)."""
    root = ET.parse(trips).getroot()
    for i, trip in enumerate(root.iter("trip")):
        trip.set("via", edges[i % len(edges)])
    ET.ElementTree(root).write(trips, encoding="UTF-8", xml_declaration=True)
    return [installed.sumo_binary("duarouter"), "-n", str(Path(net).resolve()), "--route-files", trips.name,
            "--additional-files", vtypes.name, "--vtype-output", os.devnull, "-o", out.name, "--ignore-errors", "true", "--seed", str(seed),
            "--no-step-log", "true", "--no-warnings", "true", "--write-trips", "false"]


def sample_routes(net: Path, targets: pd.DataFrame, folder: Path, *, seed: int, begin_s: float, end_s: float,
                  vtypes: Path, classes, extract: Path, via: bool, type_prefix: str = "") -> SampledDemand:
    """``folder/routes.rou.xml`` meeting ``targets`` (``edge, hour, class_key, count``) over the
    network ``net`` (anywhere; the tools run in ``folder``); the vehicles' types are
    ``<type_prefix><class key>`` (:func:`write_class_vtypes`).

    ``via``: each candidate passes a target edge (a few counted stations); else plain random
    trips over the network (every street has a target).
    """
    tools = installed.sumo_home() / "tools"
    keys = [k for k in sorted(targets["class_key"].unique()) if targets.loc[targets["class_key"] == k, "count"].sum() > 0]
    if not keys:
        raise InputError("every count is 0: no vehicle to route", file=extract)
    span = end_s - begin_s
    jobs, sampler, vias = {}, {}, {}
    for i, key in enumerate(keys):
        t = targets[targets["class_key"] == key]
        edges = sorted(t.loc[t["count"] > 0, "edge"].unique())
        n = max(MIN_CANDIDATES, CANDIDATES_PER_EDGE * len(edges)) if via else NETWORK_CANDIDATES.get(key, 800)
        # randomTrips validates its trips with duarouter into -r (default routes.rou.xml): a file per
        # class, or the parallel calls race for one
        cmd = [sys.executable, str(tools / "randomTrips.py"), "-n", str(Path(net).resolve()),
               "-o", f"cand.{key}.trips.xml", "-r", f"cand.{key}.{'checked' if via else 'rou'}.xml",
               "--duarouter-additional-files", vtypes.name,
               "-b", repr(begin_s), "-e", repr(end_s), "--period", repr(span / n),
               "--seed", str(seed * 100 + i), "--prefix", f"c{key}", "--vclass", vclass_of(key, classes),
               "--trip-attributes", f'type="{type_prefix}{key}"', "--fringe-factor", repr(FRINGE_FACTOR),
               "--min-distance", repr(MIN_TRIP_DISTANCE_M)]
        jobs[f"randomTrips.py ({key})"] = cmd
        vias[key] = edges
        _edgedata(t, folder / f"counts.{key}.xml")
        sampler[f"routeSampler.py ({key})"] = [
            sys.executable, str(tools / "routeSampler.py"), "-r", f"cand.{key}.rou.xml",
            "-d", f"counts.{key}.xml", "-o", f"sampled.{key}.rou.xml", "--prefix", f"{key}.",
            "-a", f'type="{type_prefix}{key}" departLane="best"', "-s", str(seed * 100 + i)]
    _run_all(jobs, extract, folder)
    if via:  # each random trip through one counted edge in turn, routed by duarouter
        _run_all({f"duarouter ({key})": _via_router(folder / f"cand.{key}.trips.xml", vias[key], net, vtypes,
                                                    folder / f"cand.{key}.rou.xml", seed)
                  for key in keys}, extract, folder)
    unreachable, candidates = [], {}
    for key in keys:
        covered, n = _route_edges(folder / f"cand.{key}.rou.xml")
        candidates[key] = n
        t = targets[(targets["class_key"] == key) & (targets["count"] > 0)]
        unreachable += [(key, e) for e in sorted(set(t["edge"]) - covered)]
    _run_all(sampler, extract, folder)
    per_type = _merge([folder / f"sampled.{k}.rou.xml" for k in keys], folder / "routes.rou.xml")
    vehicles = {t.removeprefix(type_prefix): n for t, n in per_type.items()}  # by class key
    for pattern in ("cand.*", "sampled.*", "counts.*.xml", "*.alt.xml"):
        for p in list(folder.glob(pattern)):
            p.unlink(missing_ok=True)
    return SampledDemand(folder / "routes.rou.xml", vehicles, unreachable, candidates)


def _route_edges(path: Path) -> tuple[set[str], int]:
    """Edges any route of a route file passes, and its number of routes."""
    edges, n = set(), 0
    for _, el in ET.iterparse(path):
        if el.tag == "route":
            edges.update((el.get("edges") or "").split())
            n += 1
            el.clear()
    return edges, n


def _merge(files: list[Path], out: Path) -> dict[str, int]:
    """One route file of the vehicles of ``files``, sorted by departure (ids keep their class
    prefix); vehicles per vType."""
    vehicles = []
    for f in files:
        for v in ET.parse(f).getroot().iter("vehicle"):
            vehicles.append((float(v.get("depart")), v.get("id"), v))
    vehicles.sort(key=lambda t: (t[0], t[1]))
    root = ET.Element("routes")
    counts: dict[str, int] = {}
    for _, _, v in vehicles:
        root.append(v)
        counts[v.get("type")] = counts.get(v.get("type"), 0) + 1
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(out, encoding="UTF-8", xml_declaration=True)
    return counts


__all__ = ["SampledDemand", "sample_routes", "write_class_vtypes", "vclass_of"]
