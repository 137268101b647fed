"""OpenStreetMap extracts to ready scenario folders, with SUMO's own tools.

``build_scenario(extract, out)`` makes, in a temporary folder moved into place at the end
(nothing is left behind on an error):

1. ``net.xml``: ``netconvert`` with SUMO's OSM typemaps (``sumo/data/typemap``:
   ``osmNetconvert.typ.xml`` and ``osmNetconvertUrbanDe.typ.xml``) and the options of SUMO's
   ``osmWebWizard.py`` for cars (geometry simplified, junctions joined, traffic lights guessed),
   keeping only roads open to cars, trucks or buses;
2. ``routes.rou.xml``: trips from SUMO's ``randomTrips.py`` for cars, trucks and buses (one
   call per class, in parallel), their hourly numbers ``vehicles_per_hour x share``
   (randomTrips replaces trips it cannot route), routed by ``duarouter`` (trips it cannot
   route are dropped and counted); the vTypes are in ``vtypes.add.xml``;
3. ``bumps.csv``: a bump wherever the extract maps a vertical traffic-calming device
   (``traffic_calming=bump|hump|table|cushion|...`` on a node, or on a way: at the way's
   middle), on each driving direction of the road it lies on (``direction=forward|backward``
   keeps one), at the position of the device's lon/lat on the nearest lane of that road; the
   crossing speed per device type is from ``data/traffic_calming.toml`` (sourced). The OSM
   element is kept in the ``osm_id`` column (``node/123``, ``way/456``);
4. ``osm.sumocfg`` and ``scenario.toml`` pointing at it, ``osm_build.json`` (what was built
   from what, every skipped element with the reason).

Skipped and named (not errors): devices that are not vertical (``chicane``, ``choker``,
``island``...), and devices on no road open to cars (a footway, a parking aisle).
Errors (:class:`InputError`, one line naming the extract and the element): a device on a road
open to cars but further than ``tolerance_m`` from every lane of it, an extract with no road
open to cars, a SUMO tool that fails.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import sys
import tempfile
import time
import warnings
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING


from sbeh_yield.inputs.clock import REFERENCE_DATE
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.sumotools import open_maybe_gz as _open, run_tool as _run, run_tools as _run_all
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.paths import data_dir

if TYPE_CHECKING:  # pragma: no cover - the command line reads this module's defaults without pandas
    import pandas as pd

#: SUMO typemaps used for the import (osmWebWizard's choice for road traffic in Germany).
TYPEMAPS = ("osmNetconvert.typ.xml", "osmNetconvertUrbanDe.typ.xml")
#: netconvert options for OSM road networks (as SUMO's osmWebWizard.py uses them).
NETCONVERT_OPTIONS = ("--geometry.remove", "--ramps.guess", "--junctions.join",
                      "--tls.guess-signals", "--tls.discard-simple", "--tls.join",
                      "--tls.default-type", "actuated", "--output.street-names",
                      "--output.original-names", "--remove-edges.isolated",
                      "--keep-edges.by-vclass", "passenger,truck,bus")
#: Vehicle classes of the generated demand: key -> (SUMO vClass, vType id).
CLASSES = {"car": "passenger", "truck": "truck", "bus": "bus"}
#: A device further than this from every lane of its road is an error [m].
TOLERANCE_M = 10.0
#: randomTrips: trips start and end at least this far apart [m] (short trips see no bump).
MIN_TRIP_DISTANCE_M = 300.0
#: randomTrips: weight of edges at the extract's border (through traffic comes from outside).
FRINGE_FACTOR = 5.0
DEFAULT_DESIGN = "paper-prototype"
NO_ROADS = "no drivable roads (no way the extract maps is open to cars, trucks or buses)"
CALMING_FILE = "traffic_calming.toml"


@dataclass(frozen=True)
class Demand:
    """Generated traffic over ``hours`` [h] from ``begin_hour`` (0-23) of the simulation clock.

    ``vehicles_per_hour`` [1/h] given: uniform random trips, ``truck_share`` and ``bus_share``
    [1] of them trucks and buses. None (default): demand per street by its OSM road class
    (:mod:`sbeh_yield.inputs.road_demand`), or from counts where the build is given them.
    """

    hours: float = 1.0
    vehicles_per_hour: float | None = None
    truck_share: float = 0.10
    bus_share: float = 0.02
    seed: int = 1
    #: Hour of the day the window starts [h]: the morning peak (7-8 h of the urban-weekday
    #: profile, data/hourly_profiles.toml) unless counts set it.
    begin_hour: int = 7

    @property
    def begin_s(self) -> float:
        return self.begin_hour * 3600.0

    @property
    def end_s(self) -> float:
        return self.begin_s + self.hours * 3600.0

    def check(self) -> None:
        """Raise :class:`InputError` naming the option for an impossible value."""
        for name, value, ok in (
                ("--hours", self.hours, self.hours > 0 and math.isfinite(self.hours)),
                ("--vehicles-per-hour", self.vehicles_per_hour, self.vehicles_per_hour is None or (
                    self.vehicles_per_hour > 0 and math.isfinite(self.vehicles_per_hour))),
                ("--begin-hour", self.begin_hour, 0 <= self.begin_hour <= 23),
                ("--truck-share", self.truck_share, 0 <= self.truck_share <= 1),
                ("--bus-share", self.bus_share, 0 <= self.bus_share <= 1),
                ("--seed", self.seed, self.seed >= 0)):
            if not ok:
                raise InputError(f"impossible value {value!r}", field=name)
        if self.truck_share + self.bus_share > 1:
            raise InputError(f"truck and bus shares add up to {self.truck_share + self.bus_share:g}"
                             " (at most 1)", field="--truck-share")

    def per_hour(self) -> dict[str, float]:
        """Vehicles per hour of each class [1/h]."""
        shares = {"car": 1.0 - self.truck_share - self.bus_share, "truck": self.truck_share,
                  "bus": self.bus_share}
        return {k: self.vehicles_per_hour * s for k, s in shares.items()}


@dataclass(frozen=True)
class Device:
    """A traffic-calming element of the extract: ``osm_id`` (``node/N``, ``way/N``), its
    ``kind`` (the tag value), position [deg], the OSM ways it lies on, ``direction``
    (``forward``/``backward`` along the way, None: both) and the way's heading there."""

    osm_id: str
    kind: str
    lon: float
    lat: float
    ways: tuple[str, ...]
    direction: str | None = None
    #: The OSM way's direction at the element (east, north) [m, unscaled]; None if unknown.
    heading: tuple[float, float] | None = None


@dataclass
class OsmBuild:
    """A built scenario: its folder, the bumps placed, the skipped elements, counts, timings."""

    dir: Path
    bumps: pd.DataFrame
    skipped: list[tuple[str, str]]
    trips: dict[str, int]
    routes: int
    wall_s: dict[str, float] = field(default_factory=dict)
    #: How the demand was made ("counts", "road_class", "random") and what it could not meet.
    demand_mode: str = "random"
    demand_notes: list[str] = field(default_factory=list)


# --- the crossing speeds table -----------------------------------------------------------------

def load_crossing_speeds(path: str | Path | None = None) -> dict[str, float]:
    """Crossing speed [km/h] per ``traffic_calming`` value (``data/traffic_calming.toml``).

    Strict: unknown keys, a value without a source or outside ``[limits]`` are
    :class:`InputError` naming the field.
    """
    path = Path(path) if path else data_dir() / CALMING_FILE
    raw = load_toml(path)
    check_keys(raw, {"limits", "types", "sources"}, file=path)
    limits = raw.get("limits", {})
    check_keys(limits, {"min_kmh", "max_kmh"}, file=path, where="limits")
    lo = number(limits, "min_kmh", file=path, where="limits", positive=True)
    hi = number(limits, "max_kmh", file=path, where="limits", positive=True)
    sources = raw.get("sources", {})
    out = {}
    for kind, spec in raw.get("types", {}).items():
        where = f"types.{kind}"
        if not isinstance(spec, dict):
            raise InputError("expected a table", file=path, field=where)
        check_keys(spec, {"crossing_speed_kmh"}, file=path, where=where)
        v = number(spec, "crossing_speed_kmh", file=path, where=where, positive=True)
        if not lo <= v <= hi:
            raise InputError(f"{v:g} km/h is outside [{lo:g}, {hi:g}]", file=path,
                             field=f"{where}.crossing_speed_kmh")
        if not str(sources.get(f"{where}.crossing_speed_kmh", "")).strip():
            raise InputError("no source", file=path, field=f"sources.{where}.crossing_speed_kmh")
        out[kind] = v
    if not out:
        raise InputError("no types", file=path, field="types")
    return out


# --- reading the extract -----------------------------------------------------------------------

def read_devices(extract: str | Path) -> list[Device]:
    """Every element of the extract tagged ``traffic_calming`` (nodes, and ways at their
    middle), in file order, with the ways each lies on."""
    extract = Path(extract)
    nodes: dict[str, tuple[float, float]] = {}
    tagged: dict[str, tuple[str, str | None]] = {}  # node id -> (kind, direction)
    ways_of: dict[str, list[str]] = {}
    heading_of: dict[str, tuple[float, float]] = {}
    way_devices: list[tuple[str, str, str | None, list[str]]] = []
    try:
        with _open(extract) as fh:
            for _, el in ET.iterparse(fh, events=("end",)):
                if el.tag == "node":
                    nid = el.get("id")
                    try:
                        nodes[nid] = (float(el.get("lon")), float(el.get("lat")))
                    except (TypeError, ValueError):
                        raise InputError("node without a numeric lon/lat", file=extract,
                                         field=f"node/{nid}") from None
                    tags = {t.get("k"): t.get("v") for t in el.iter("tag")}
                    if tags.get("traffic_calming"):
                        tagged[nid] = (tags["traffic_calming"], tags.get("direction"))
                    el.clear()
                elif el.tag == "way":
                    wid = el.get("id")
                    refs = [nd.get("ref") for nd in el.iter("nd")]
                    for i, r in enumerate(refs):
                        if r in tagged:
                            ways_of.setdefault(r, []).append(wid)
                            if r not in heading_of:
                                ends = [refs[max(i - 1, 0)], refs[min(i + 1, len(refs) - 1)]]
                                heading_of[r] = _heading([nodes[n] for n in ends if n in nodes])
                    tags = {t.get("k"): t.get("v") for t in el.iter("tag")}
                    kind = tags.get("traffic_calming")
                    if kind:
                        direction = ("forward" if tags.get("traffic_calming:forward") else
                                     "backward" if tags.get("traffic_calming:backward") else None)
                        way_devices.append((wid, kind, direction, refs))
                    el.clear()
                elif el.tag == "relation":
                    el.clear()
    except ET.ParseError as err:
        raise InputError(f"malformed OSM XML ({err})", file=extract) from None
    except (OSError, EOFError) as err:
        raise InputError(f"cannot read ({err})", file=extract) from None
    out = [Device(f"node/{nid}", kind, *nodes[nid], tuple(dict.fromkeys(ways_of.get(nid, []))),
                  direction, heading_of.get(nid)) for nid, (kind, direction) in tagged.items()]
    for wid, kind, direction, refs in way_devices:
        pts = [nodes[r] for r in refs if r in nodes]
        if not pts:
            continue
        lon, lat = _middle(pts)
        out.append(Device(f"way/{wid}", kind, lon, lat, (wid,), direction, _heading(pts)))
    return out


def _heading(pts: list[tuple[float, float]]) -> tuple[float, float] | None:
    """(east, north) from the first to the last lon/lat point (None if they coincide)."""
    if len(pts) < 2:
        return None
    k = math.cos(math.radians(pts[0][1]))
    east, north = (pts[-1][0] - pts[0][0]) * k, pts[-1][1] - pts[0][1]
    return (east, north) if (east or north) else None


def _middle(pts: list[tuple[float, float]]) -> tuple[float, float]:
    """The point halfway along a lon/lat polyline (local flat-earth lengths)."""
    if len(pts) == 1:
        return pts[0]
    k = math.cos(math.radians(pts[0][1]))
    seg = [math.hypot((b[0] - a[0]) * k, b[1] - a[1]) for a, b in zip(pts[:-1], pts[1:])]
    half, run = 0.5 * sum(seg), 0.0
    for (a, b), s in zip(zip(pts[:-1], pts[1:]), seg):
        if s > 0 and run + s >= half:
            f = (half - run) / s
            return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
        run += s
    return pts[-1]


# --- SUMO tools --------------------------------------------------------------------------------

def build_network(extract: Path, folder: Path) -> Path:
    """``folder/net.xml`` from the extract (netconvert, SUMO's OSM typemaps)."""
    from sbeh_yield import sumo as installed

    typemaps = ",".join(str(installed.sumo_home() / "data" / "typemap" / t) for t in TYPEMAPS)
    net = folder / "net.xml"
    try:
        _run([installed.sumo_binary("netconvert"), "--osm-files", str(extract), "--type-files",
              typemaps, *NETCONVERT_OPTIONS, "--no-warnings", "true", "-o", net.name],
             "netconvert", extract, folder)
    except InputError as err:
        if "No edges loaded" in err.detail or "No nodes loaded" in err.detail:
            raise InputError(NO_ROADS, file=extract) from None
        raise
    return net


def write_vtypes(path: Path) -> Path:
    """The generated demand's vTypes: SUMO's defaults of their vClass (length, mass...)."""
    root = ET.Element("additional")
    for vid, vclass in CLASSES.items():
        ET.SubElement(root, "vType", id=vid, vClass=vclass)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def build_demand(net: Path, demand: Demand, folder: Path, extract: Path) -> tuple[dict, int]:
    """Trips per class (randomTrips.py) routed by duarouter into ``routes.rou.xml``.

    Returns the number of trips per class and of routed vehicles.
    """
    from sbeh_yield import sumo as installed

    begin_s, end_s = demand.begin_s, demand.end_s
    vtypes = write_vtypes(folder / "vtypes.add.xml")
    random_trips = installed.sumo_home() / "tools" / "randomTrips.py"
    jobs = {}
    for k, (key, per_hour) in enumerate(demand.per_hour().items()):
        if per_hour > 0:
            out = folder / f"trips.{key}.xml"
            # randomTrips validates its trips with duarouter (1.28: by default) into the route
            # file -r; one each, or the parallel calls race for "routes.rou.xml"
            jobs[key] = (out, [
                sys.executable, str(random_trips), "-n", net.name, "-o", out.name,
                "-r", f"trips.{key}.rou.xml", "--duarouter-additional-files", vtypes.name,
                "-b", repr(begin_s), "-e", repr(end_s), "--period", repr(3600.0 / per_hour),
                "--seed", str(demand.seed * 10 + k), "--prefix", key, "--vclass", CLASSES[key],
                "--trip-attributes", f'type="{key}"', "--fringe-factor", repr(FRINGE_FACTOR),
                "--min-distance", repr(MIN_TRIP_DISTANCE_M)])
    _run_all({f"randomTrips.py ({key})": cmd for key, (_, cmd) in jobs.items()}, extract, folder)
    trips = {key: 0 for key in CLASSES}
    for key, (out, _) in jobs.items():
        trips[key] = sum(1 for _, el in ET.iterparse(out) if el.tag == "trip")
    trip_files = [out for out, _ in jobs.values()]
    routes = folder / "routes.rou.xml"
    _run([installed.sumo_binary("duarouter"), "-n", net.name, "--route-files",
          ",".join(p.name for p in trip_files), "--additional-files", vtypes.name,
          "--vtype-output", os.devnull, "-o", routes.name, "--ignore-errors", "true",
          "--seed", str(demand.seed), "--no-step-log", "true", "--no-warnings", "true",
          "--begin", repr(begin_s), "--end", repr(end_s)], "duarouter", extract, folder)
    for p in [*trip_files, *folder.glob("trips.*.rou.xml"), *folder.glob("*.alt.xml")]:
        p.unlink()
    routed = sum(1 for _, el in ET.iterparse(routes) if el.tag == "vehicle")
    if routed == 0:
        raise InputError("no trip could be routed (the roads open to cars are not connected)",
                         file=extract)
    return trips, routed


# --- bumps from devices ------------------------------------------------------------------------

def _car_lanes(edge) -> list:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def _edges_by_way(net) -> dict[str, list]:
    """OSM way id -> the network's edges made from it that cars may use."""
    out: dict[str, list] = {}
    for edge in net.getEdges():
        if edge.getFunction() == "internal" or not _car_lanes(edge):
            continue
        ids = set()
        for lane in edge.getLanes():
            ids.update((lane.getParam("origId") or "").split())
        if not ids:  # no origId: the edge id names its way ("-123#4")
            ids.add(edge.getID().lstrip("-").split("#")[0])
        for wid in ids:
            out.setdefault(wid, []).append(edge)
    return out


def _against(lane, pos_m: float, heading: tuple[float, float] | None) -> bool:
    """True if ``lane`` runs against the OSM way's ``heading`` at ``pos_m`` (netconvert
    names edges after ways, but merged edges do not say which way they run)."""
    from sumolib import geomhelper

    if heading is None:
        return lane.getEdge().getID().startswith("-")
    shape, length = lane.getShape(), lane.getLength()
    scale = geomhelper.polyLength(shape) / length if length > 0 else 1.0
    a = geomhelper.positionAtShapeOffset(shape, max(pos_m - 1.0, 0.0) * scale)
    b = geomhelper.positionAtShapeOffset(shape, min(pos_m + 1.0, length) * scale)
    return (b[0] - a[0]) * heading[0] + (b[1] - a[1]) * heading[1] < 0


def capped_speed_kmh(default_kmh: float, edge) -> float:
    """A device's default crossing speed [km/h], at most the slowest car lane's speed limit of
    ``edge`` (drivers do not cross a 40 km/h table faster than the 30 km/h road's limit), rounded
    to 0.1 km/h no higher than the limit allows (SUMO stores 30 km/h as 8.33 m/s)."""
    from sbeh_yield.inputs.scenario import SPEED_LIMIT_SLACK_MPS

    lanes = _car_lanes(edge) or list(edge.getLanes())
    limit_mps = min(lane.getSpeed() for lane in lanes)
    if default_kmh / 3.6 <= limit_mps + SPEED_LIMIT_SLACK_MPS:
        return float(default_kmh)
    cap = round(limit_mps * 3.6, 1)
    if cap / 3.6 > limit_mps + SPEED_LIMIT_SLACK_MPS:
        cap = math.floor(limit_mps * 36.0) / 10.0
    return cap


def place_devices(devices: list[Device], net, speeds: dict[str, float], extract: Path, *,
                  tolerance_m: float = TOLERANCE_M, design: str = DEFAULT_DESIGN
                  ) -> tuple[pd.DataFrame, list[tuple[str, str]]]:
    """Bump rows (``bump_id, edge, pos_m, lanes, design, crossing_speed_kmh, osm_id``) for the
    vertical devices on roads open to cars, and ``(osm_id, reason)`` of those skipped."""
    from sbeh_yield.inputs.scenario import BUMP_FOOTPRINT_M

    by_way = _edges_by_way(net)
    rows, skipped = [], []
    taken: dict[str, list[float]] = {}
    for dev in devices:
        if dev.kind not in speeds:
            skipped.append((dev.osm_id, f"traffic_calming={dev.kind}: no vertical bump "
                                        f"(types with a crossing speed: {', '.join(speeds)})"))
            continue
        edges = [e for w in dev.ways for e in by_way.get(w, [])]
        if not edges:
            skipped.append((dev.osm_id, f"traffic_calming={dev.kind} lies on no road open to "
                                        "cars (a footway, a parking aisle, or none)"))
            continue
        x, y = net.convertLonLat2XY(dev.lon, dev.lat)
        best: dict[bool, tuple] = {}  # against the way? -> (dist, -room after, edge id, pos)
        nearest = math.inf
        for edge in dict.fromkeys(edges):
            for lane in _car_lanes(edge):
                pos, dist = lane.getClosestLanePosAndDist((x, y))
                nearest = min(nearest, dist)
                if dist > tolerance_m:
                    continue
                pos = min(max(float(pos), 0.0), lane.getLength() - 0.01)
                against = _against(lane, pos, dev.heading)
                if (dev.direction == "forward" and against) or (dev.direction == "backward"
                                                               and not against):
                    continue
                key = (round(dist, 1), -(lane.getLength() - pos), edge.getID(), pos)
                if against not in best or key[:3] < best[against][:3]:
                    best[against] = key
        if not best:
            raise InputError(f"traffic_calming={dev.kind} at lon {dev.lon:.7f}, lat {dev.lat:.7f}"
                             f" is {nearest:.1f} m from the nearest lane of its road (tolerance "
                             f"{tolerance_m:g} m)", file=extract, field=dev.osm_id)
        for against in sorted(best):
            _, _, edge_id, pos = best[against]
            near = [p for p in taken.get(edge_id, []) if abs(p - pos) < BUMP_FOOTPRINT_M]
            if near:
                skipped.append((dev.osm_id, f"overlaps another device on edge {edge_id!r}"))
                continue
            taken.setdefault(edge_id, []).append(pos)
            num = dev.osm_id.split("/", 1)[1]
            rows.append({"bump_id": f"{dev.kind}-{num}" + (f"@{edge_id}" if len(best) > 1 else ""),
                         "edge": edge_id, "pos_m": round(pos, 3), "lanes": "all",
                         "design": design,
                         "crossing_speed_kmh": capped_speed_kmh(speeds[dev.kind], net.getEdge(edge_id)),
                         "osm_id": dev.osm_id})
    cols = ["bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh", "osm_id"]
    import pandas as pd

    return pd.DataFrame(rows, columns=cols), skipped


# --- the scenario folder -----------------------------------------------------------------------

def _scenario_toml(demand: Demand, extract: Path, built=None, clock=None) -> str:
    clock = clock if clock is not None else build_clock(built, None)
    if built is None:
        what = (f"randomTrips.py + duarouter, {demand.vehicles_per_hour:g}\n# vehicles/h ({demand.truck_share:g} "
                f"trucks, {demand.bus_share:g} buses), seed {demand.seed}.")
    else:
        what = (f"routeSampler.py over randomTrips.py + duarouter candidates,\n# "
                f"{'matching the counts of ' + Path(built.files['counts']).name if built.mode == 'counts' else 'each street by its OSM road class'}"
                f", seed {demand.seed}.")
    extra = "" if built is None else built.toml
    if built is not None and built.mode == "road_class":
        extra += ('\n[sources]\n"uncertainty.demand_pct" = "data/road_class_demand.toml: the spread of the AADT '
                  'range of the bumps\' road classes (FHWA 2013 Table 3-5), uniform -> (high - low) / (2 sqrt 3) / middle"\n')
    return f"""# Built by `sbeh-yield osm` from {extract.name} (OpenStreetMap data (c) OpenStreetMap
# contributors, ODbL 1.0). Demand: {what}
name = "{extract.name.split('.')[0]}"

[sumo]
config = "osm.sumocfg"

[bumps]
file = "bumps.csv"

[run]
seeds = [{demand.seed}]

[clock]
# The build's simulation clock: second 0 is midnight, the window starts at {demand.begin_hour:02d}:00.
{_clock_comment(clock)}
start = "{clock.start.tz_localize(None).date().isoformat()}T00:00"
timezone = "{clock.timezone}"
""" + extra


def _clock_comment(clock) -> str:
    """Where the built scenario's clock comes from, as TOML comment lines."""
    if clock.origin.startswith("the timestamps"):
        text = f"From {clock.origin}."
    elif clock.timezone == "UTC" and "--timezone" not in clock.origin:
        text = ("The date is the product's reference date and the zone UTC: state the site's (e.g. \"Europe/Berlin\", "
                "or osm --timezone).")
    else:
        text = f"The date is the product's reference date, the zone {clock.timezone} (osm --timezone)."
    words, lines, line = text.split(), [], "#"
    for w in words:
        if len(line) + 1 + len(w) > 100:
            lines.append(line)
            line = "#"
        line += " " + w
    return "\n".join([*lines, line])


def build_clock(built, timezone: str | None):
    """The built scenario's clock: the counts' (their timestamps' date) or midnight of the
    reference date, in ``timezone`` (default UTC)."""
    from sbeh_yield.inputs.clock import make_clock

    if built is not None and built.clock is not None:
        return built.clock
    return make_clock(f"{REFERENCE_DATE.isoformat()}T00:00", timezone, where="--",
                      origin="the reference date" + (" in the zone of --timezone" if timezone else ""))


def _write_config(folder: Path, demand: Demand) -> Path:
    from sbeh_yield.inputs.sumocfg import write_config

    return write_config({"net-file": "net.xml", "route-files": "routes.rou.xml",
                         "additional-files": "vtypes.add.xml", "begin": repr(demand.begin_s),
                         "end": repr(demand.end_s), "seed": str(demand.seed)},
                        folder / "osm.sumocfg")


def _final(file: str | None, tmp: Path, out: Path) -> str | None:
    """``file`` with the temporary build folder ``tmp`` replaced by the final folder ``out``."""
    if file is None:
        return None
    try:
        return str(out / Path(file).resolve().relative_to(tmp.resolve()))
    except ValueError:
        return file.replace(str(tmp), str(out))


def _usual_permissions(folder: Path) -> None:
    """The folder and its files as a plain ``mkdir``/``open`` makes them (temporary files and
    folders are private to the user)."""
    from sbeh_yield.io import share_mode

    share_mode(folder, folder=True)
    for p in folder.iterdir():
        share_mode(p)


def build_scenario(extract: str | Path, out: str | Path, demand: Demand = Demand(), *,
                   tolerance_m: float = TOLERANCE_M, design: str = DEFAULT_DESIGN,
                   calming_file: str | Path | None = None, counts: str | Path | None = None,
                   window: tuple[int, int] | None = None, station_radius_m: float | None = None,
                   timezone: str | None = None) -> OsmBuild:
    """Build a scenario folder ``out`` from an OpenStreetMap extract (``.osm``, ``.osm.gz``).

    See the module docstring for what is built; ``timezone`` (IANA) is the ``[clock]``'s zone
    (default: the counts' UTC offset where their timestamps carry one, else UTC); counts with
    timestamps give its date. ``out`` must not exist or be empty; the folder
    is built beside it and moved into place only when complete and loadable
    (:func:`sbeh_yield.inputs.scenario.load_scenario`).
    """
    import sumolib

    from sbeh_yield.inputs.csvtable import write_csv_table
    from sbeh_yield.inputs.scenario import load_scenario

    from sbeh_yield.folders import check_target

    extract, out = Path(extract).resolve(), check_target(out, field="--out").resolve()
    demand.check()
    build_clock(None, timezone)  # a bad --timezone before any work
    if not extract.is_file():
        raise InputError("file not found", file=extract)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise InputError(f"{out} exists and is not an empty folder", field="--out")
    speeds = load_crossing_speeds(calming_file)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".part", dir=out.parent))
    wall: dict[str, float] = {}
    try:
        t0 = time.perf_counter()
        devices = read_devices(extract)
        wall["read_extract_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        net_file = build_network(extract, tmp)
        wall["netconvert_s"] = time.perf_counter() - t0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "rtree not available"
            net = sumolib.net.readNet(str(net_file), withInternal=False)
        if not any(_car_lanes(e) for e in net.getEdges()):
            raise InputError(NO_ROADS, file=extract)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            bumps, skipped = place_devices(devices, net, speeds, extract,
                                           tolerance_m=tolerance_m, design=design)
        if bumps.empty:
            named = "; ".join(f"{i}: {r}" for i, r in skipped[:3]) or "none in the extract"
            raise InputError(f"no traffic-calming device to put a bump on ({named})",
                             file=extract, field="traffic_calming")
        t0 = time.perf_counter()
        built = _sampled_demand(net_file, net, bumps, demand, tmp, extract, counts, window, station_radius_m,
                                timezone)
        if built is None:
            trips, routed = build_demand(net_file, demand, tmp, extract)
        else:
            demand, trips, routed = built.demand, dict(built.vehicles), sum(built.vehicles.values())
        wall["demand_s"] = time.perf_counter() - t0
        write_csv_table(bumps, tmp / "bumps.csv")
        _write_config(tmp, demand)
        clock = build_clock(built, timezone)
        (tmp / "scenario.toml").write_text(_scenario_toml(demand, extract, built, clock), encoding="utf-8")
        (tmp / "osm_build.json").write_text(json.dumps({
            "extract": str(extract), "demand": asdict(demand), "tolerance_m": tolerance_m,
            "typemaps": list(TYPEMAPS), "netconvert_options": list(NETCONVERT_OPTIONS),
            "crossing_speeds_kmh": speeds, "trips": trips, "routed_vehicles": routed,
            "demand_mode": "random" if built is None else built.mode,
            "demand_notes": [] if built is None else built.notes,
            "demand_files": {} if built is None else built.files, "clock": clock.to_dict(),
            "bumps": bumps.to_dict("records"),
            "skipped": [{"osm_id": i, "reason": r} for i, r in skipped],
            "licence": "OpenStreetMap data (c) OpenStreetMap contributors, ODbL 1.0"},
            indent=1, ensure_ascii=False), encoding="utf-8")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            load_scenario(tmp)  # what the product will read must load
        _usual_permissions(tmp)
        if out.exists():
            out.rmdir()
        os.replace(tmp, out)
    except InputError as err:  # named as the folder would be, never the temporary one (gone by now)
        raise InputError(err.detail.replace(str(tmp), str(out)), file=_final(err.file, tmp, out),
                         field=err.field) from None
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return OsmBuild(out, bumps, skipped, trips, routed, wall, "random" if built is None else built.mode,
                    [] if built is None else built.notes)


def _sampled_demand(net_file: Path, net, bumps, demand: Demand, folder: Path, extract: Path, counts, window,
                    station_radius_m, timezone=None):
    """Routes from counts (``counts`` given) or by road class (no ``vehicles_per_hour``); None: random trips."""
    from sbeh_yield.inputs.hourly_profile import parse_hourly_profile
    from sbeh_yield.inputs import osm_demand
    from sbeh_yield.inputs.stations import STATION_RADIUS_M
    from sbeh_yield.inputs.vehicles import load_vehicle_classes

    if counts is None and (window is not None or station_radius_m is not None):
        raise InputError("needs --counts", field="--window" if window is not None else "--station-radius-m")
    if counts is not None and demand.vehicles_per_hour is not None:
        raise InputError("give counts or a uniform demand, not both", field="--vehicles-per-hour")
    classes = load_vehicle_classes()
    if counts is not None:
        counts = Path(counts)
        if not counts.is_file():
            raise InputError("file not found", file=counts, field="--counts")
        return osm_demand.build_counts_demand(net_file, net, bumps, counts, demand, folder, extract, classes,
                                              window=window, radius_m=station_radius_m or STATION_RADIUS_M,
                                              timezone=timezone)
    if demand.vehicles_per_hour is not None:
        return None
    profile = parse_hourly_profile(None, file=extract, scenario_name=extract.name)
    return osm_demand.build_road_class_demand(net_file, net, bumps, demand, folder, extract, classes, profile,
                                              lambda e: bool(_car_lanes(e)))


__all__ = ["Demand", "Device", "OsmBuild", "build_scenario", "read_devices", "place_devices",
           "load_crossing_speeds", "build_network", "build_demand", "TOLERANCE_M"]
