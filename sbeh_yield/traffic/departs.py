"""Fixed depart speeds a bump's slow pieces would make SUMO refuse: capped, so no demand is lost.

A vehicle given a numeric ``departSpeed`` is inserted only if it can brake from that speed to
the limit of every slower lane within reach; otherwise SUMO 1.28 discards it with "Error:
Vehicle 'x' will not be able to depart using the given velocity (slow lane ahead)" (real
scenarios do this: ``tools/game/bs3d`` departs every vehicle at 13.89 m/s). Without the bump
the same vehicle would have been inserted. So where a bump's pieces (the approach and slow
segments of :mod:`sbeh_yield.traffic.netprep`) lie ahead of a fixed-speed departure, the
depart speed is capped at what a vehicle braking at ``DECEL_MPS2`` can bring down to the
piece's limit by the piece's start, with ``STEP_MARGIN_S`` travelled first:

    v_cap = -b dt + sqrt((b dt)^2 + v_p^2 + 2 b d)

where ``d`` [m] is the distance from the vehicle's front at departure to the piece's start,
``v_p`` the piece's lane speed times ``SPEED_FACTOR_MIN`` (a driver's own speed factor scales
the limit), ``b`` = ``DECEL_MPS2``, ``dt`` = ``STEP_MARGIN_S``. It solves
``v^2/(2b) + v dt = d + v_p^2/(2b)``: continuous braking after ``dt`` at the departure speed,
more cautious than SUMO's discrete check (``MSCFModel::freeSpeed``, with the vehicle's own
decel and speed factor), so SUMO accepts the capped speed; it may cap a little more than SUMO
needs (the tests check that SUMO refuses none). Departures that are not numeric (``max``, ``desired``...) need no cap:
SUMO then picks a speed it accepts itself.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable
from sbeh_yield.inputs.scenario import open_xml

#: Braking rate assumed for the cap [m/s^2]: SUMO's default ``decel`` of buses, trucks and
#: trailers (passenger cars: 4.5; SUMO documentation, "Vehicle Type Parameter Defaults").
DECEL_MPS2 = 4.0
#: Time travelled at the departure speed before braking [s]: half of SUMO's default 1 s step
#: (SUMO's ballistic update covers ``v dt / 2`` more than continuous braking; its Euler
#: update less).
STEP_MARGIN_S = 0.5
#: Lowest speed factor assumed [1]: the 2-sigma bound of SUMO's default ``normc(1, 0.1, 0.2, 2)``
#: (SUMO documentation, "Speed Distributions").
SPEED_FACTOR_MIN = 0.8
#: Front bumper position [m] of a ``departPos="base"`` (or unset) departure: at most the
#: longest road vehicle's length (a 16.5 m semitrailer, an 18.75 m articulated bus).
BASE_FRONT_M = 20.0


def allowed_speed(distance_m: float, piece_speed_mps: float) -> float:
    """Highest departure speed [m/s] that can brake to ``piece_speed_mps`` [m/s] (times
    ``SPEED_FACTOR_MIN``) within ``distance_m`` [m] (see the module docstring)."""
    b, dt = DECEL_MPS2, STEP_MARGIN_S
    v_p = piece_speed_mps * SPEED_FACTOR_MIN
    return -b * dt + math.sqrt((b * dt) ** 2 + v_p ** 2 + 2.0 * b * max(distance_m, 0.0))


@dataclass
class DepartLimits:
    """The pieces of the split edges, with lane speeds, for capping depart speeds.

    ``starts``: edge -> piece bounds along the original lane [m]; ``speeds``: edge -> per piece
    the lane speeds [m/s]; ``own``: edge -> its lane speeds before the split [m/s]; ``lengths``: lengths [m] of edges leading into a split edge;
    ``route_files``: where shared routes (``route="id"``) are looked up when a file does not
    define them itself.
    """

    starts: dict[str, list[float]]
    speeds: dict[str, list[list[float]]]
    own: dict[str, list[float]]
    lengths: dict[str, float]
    route_files: tuple[Path, ...] = ()
    _routes: dict[str, list[str]] | None = field(default=None, repr=False)

    def routes(self) -> dict[str, list[str]]:
        """Route id -> original edges over ``route_files`` (read once, when first needed)."""
        if self._routes is None:
            self._routes = {}
            for path in self.route_files:
                self._routes.update(_file_routes(path))
        return self._routes

    def cap(self, el: ET.Element, local_routes: dict[str, list[str]]) -> bool:
        """Lower ``el``'s numeric ``departSpeed`` to what SUMO accepts ahead of the pieces on
        its route; True if it changed. ``el``: a ``vehicle``, ``trip`` or ``flow``."""
        try:
            v0 = float(el.get("departSpeed", ""))
        except ValueError:
            return False
        edges = _route_edges(el, local_routes, self.routes)
        if not edges or v0 <= 0:
            return False
        limit = self.limit(edges, el.get("departPos"), el.get("departLane"))
        if limit is None or v0 <= limit:
            return False
        el.set("departSpeed", f"{math.floor(max(limit, 0.0) * 100.0) / 100.0:.2f}")
        return True

    def limit(self, edges: list[str], depart_pos: str | None, depart_lane: str | None
              ) -> float | None:
        """Highest accepted departure speed [m/s] on a route of original ``edges`` (None: no
        piece within the first two edges)."""
        front = _front(depart_pos)  # None: anywhere on the first edge
        lane = int(depart_lane) if (depart_lane or "").isdigit() else None
        best = None
        ahead = 0.0  # distance from the front to the next edge's start [m]
        for i, edge in enumerate(edges[:2]):
            if edge in self.starts:
                bounds, speeds, own = self.starts[edge], self.speeds[edge], self.own[edge]
                lanes = [lane] if (i == 0 and lane is not None and lane < len(own)) \
                    else list(range(len(own)))
                for k, lane_speeds in enumerate(speeds):
                    slowed = [lane_speeds[j] for j in lanes if lane_speeds[j] < own[j] - 1e-9]
                    if not slowed:
                        continue  # as fast as the edge was: SUMO took it before the bump
                    if i == 0 and (front is None or bounds[k] <= front < bounds[k + 1]):
                        v = min(slowed) * SPEED_FACTOR_MIN  # departing on the slowed piece
                    elif i == 0 and bounds[k + 1] <= front:
                        continue  # behind the departure
                    else:
                        d = (bounds[k] - front) if i == 0 else ahead + bounds[k]
                        v = allowed_speed(d, min(slowed))
                    best = v if best is None else min(best, v)
                length = bounds[-1]
            else:
                length = self.lengths.get(edge)
            if length is None or (i == 0 and front is None):
                break  # the distance to the next edge is unknown
            ahead += length - front if i == 0 else length
        return best


def _front(depart_pos: str | None) -> float | None:
    """Front bumper position [m] at departure; None where it may be anywhere on the edge."""
    if depart_pos is None or depart_pos == "base":
        return BASE_FRONT_M
    try:
        value = float(depart_pos)
    except ValueError:
        return None  # random, free, last, stop...
    return value if value >= 0 else None


def _route_edges(el: ET.Element, local: dict[str, list[str]],
                 shared: Callable[[], dict[str, list[str]]]) -> list[str] | None:
    route = el.find("route")
    if route is not None and route.get("edges"):
        return route.get("edges").split()
    rid = el.get("route")
    if rid:
        return local.get(rid) or shared().get(rid)
    if el.get("from"):
        return [el.get("from")] + ([el.get("to")] if el.get("to") else [])
    return None


def file_routes(root: ET.Element) -> dict[str, list[str]]:
    """Route id -> edges of the routes defined in a parsed route file."""
    return {r.get("id"): r.get("edges", "").split() for r in root.iter("route") if r.get("id")}


def _file_routes(path: Path) -> dict[str, list[str]]:

    out = {}
    try:
        with open_xml(path) as fh:
            for _, el in ET.iterparse(fh, events=("end",)):
                if el.tag == "route" and el.get("id"):
                    out[el.get("id")] = el.get("edges", "").split()
                elif el.tag in ("vehicle", "flow", "trip", "person"):
                    el.clear()
    except (ET.ParseError, OSError):
        pass  # the file's own remapping reports it
    return out


__all__ = ["DepartLimits", "allowed_speed", "file_routes", "DECEL_MPS2", "STEP_MARGIN_S",
           "SPEED_FACTOR_MIN", "BASE_FRONT_M"]
