"""Bumps into the SUMO network: split edges around each bump, remap routes, cache by content hash.

SUMO's maintainers recommend modelling a local speed restriction by splitting the edge with
``netconvert`` into normal / slow / normal segments; vehicles then keep their own speed factor
(``speedDev``) relative to the slow segment's limit. Around each bump we make, along the lane:

``approach`` (moderate speed, ``approach_m`` long) | ``slow`` (crossing speed, from
``slow_before_m`` before to ``slow_after_m`` after the bump) | normal speed, with lane changes
forbidden from the start of the slow segment to ``no_lane_change_after_m`` after the bump (so a
vehicle crosses a bump's cover on one lane, and per-lane detectors count each crossing once).

Segments are cut in two ``netconvert`` passes (``<split>`` on the loaded network, then lane
speeds and lane-change permissions on the pieces). Routes naming a split edge ``E`` are
rewritten to its pieces ``E E.sb1 ...`` (re-routing with duarouter would send traffic around
the bumps). Prepared files live in a cache folder keyed by the SHA-256 of every input; every
cached file is checked against the digest recorded when it was made, and a damaged entry is
rebuilt (:mod:`sbeh_yield.cache`). ``Prepared.digest`` names the content SUMO runs on.
"""

from __future__ import annotations

import json
import subprocess
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.hashing import digest, text_digest
from sbeh_yield.sumo import cache_root, sumo_binary, sumo_home  # noqa: F401 (re-exported)
from sbeh_yield import cache
from sbeh_yield.inputs.scenario import open_xml
from sbeh_yield.traffic.departs import DepartLimits, file_routes

#: Bump the version when the preparation changes, so old caches are not reused.
#: 5: detector ids of bump ids SUMO cannot write; piece ids never taken. 6: verified entries
#: (digests.json), netconvert's dated header stripped. 7: fixed depart speeds capped ahead of bumps.
PREP_VERSION = "7"
#: Split points closer than this to each other or to an edge end are merged [m].
MIN_PIECE_M = 0.5
PIECE_SEP = ".sb"
#: netconvert has no "nobody" permission (an empty list is an error, "ignoring" is dropped):
#: allowing only high-speed rail to change lanes forbids it for every road vehicle.
NO_CHANGE_CLASS = "rail_fast"


@dataclass(frozen=True)
class Prepared:
    """A prepared network: files for SUMO and the detector placement.

    ``detectors``: one row per (bump, lane): ``det_id, bump_id, lane_index, lane_id, pos_m``
    (position on the piece lane [m]). ``pieces``: original edge id -> its piece ids in order.
    """

    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    detectors: pd.DataFrame
    pieces: dict[str, list[str]]
    key: str
    #: SHA-256 over the digests of every prepared file SUMO reads (net, routes, additionals).
    digest: str = ""
    #: What the preparation changed in the inputs (``depart_speed_capped``: vehicles and flows;
    #: ``config_options_dropped``: options of the .sumocfg the run ignores, :mod:`sbeh_yield.inputs.sumocfg`).
    stats: dict = field(default_factory=dict)


# --- planning --------------------------------------------------------------------------------

@dataclass(frozen=True)
class Piece:
    """A piece of a split edge, ``[start_m, end_m)`` in lane coordinates of the original edge."""

    edge_id: str
    start_m: float
    end_m: float
    lane_speeds_mps: tuple[float, ...]
    no_lane_change: bool


def plan_edge(edge_length_m: float, lane_speeds_mps: tuple[float, ...], bumps: pd.DataFrame,
              settings, edge_id: str, sep: str = PIECE_SEP) -> list[Piece]:
    """Pieces of one edge carrying ``bumps`` (rows of the scenario's bump table).

    Per lane the speed limit is the lowest of the zones covering it: the slow zone at the
    bump's crossing speed, the approach zone at ``settings.approach_speed_mps`` (default:
    halfway between crossing and free speed), otherwise the lane's own limit. Pieces after
    the first are named ``<edge_id><sep><k>``.
    """
    n = len(lane_speeds_mps)
    L = edge_length_m
    zones = []  # (start, end, lanes, speed or None, no_lane_change)
    for b in bumps.itertuples():
        p, v = b.pos_m, b.crossing_speed_mps
        s0 = p - settings.slow_before_m
        zones.append((s0, p + settings.slow_after_m, b.lane_indexes, v, True))
        free = max(lane_speeds_mps[i] for i in b.lane_indexes)
        v_app = settings.approach_speed_mps or 0.5 * (v + free)
        if settings.approach_m > 0 and v_app > v:
            zones.append((s0 - settings.approach_m, s0, b.lane_indexes, v_app, False))
        zones.append((s0, p + max(settings.no_lane_change_after_m, settings.slow_after_m),
                      tuple(range(n)), None, True))
    cuts = sorted({min(max(c, 0.0), L) for z in zones for c in z[:2]} | {0.0, L})
    kept = [0.0]
    for c in cuts[1:-1]:
        if c - kept[-1] >= MIN_PIECE_M and L - c >= MIN_PIECE_M:
            kept.append(c)
    kept.append(L)

    raw_pieces = []
    for a, b_ in zip(kept[:-1], kept[1:]):
        mid = 0.5 * (a + b_)
        speeds = list(lane_speeds_mps)
        nolc = False
        for z0, z1, lanes, v, lc in zones:
            if z0 <= mid < z1:
                nolc = nolc or lc
                if v is not None:
                    for i in lanes:
                        speeds[i] = min(speeds[i], v)
        raw_pieces.append([a, b_, tuple(speeds), nolc])
    merged = [raw_pieces[0]]
    for pc in raw_pieces[1:]:
        if pc[2:] == merged[-1][2:]:
            merged[-1][1] = pc[1]
        else:
            merged.append(pc)
    return [Piece(edge_id if k == 0 else f"{edge_id}{sep}{k}", a, b_, sp, nolc)
            for k, (a, b_, sp, nolc) in enumerate(merged)]


def _edge_geometry_pos(edge, lane_pos_m: float) -> float:
    """Position along the edge's netconvert geometry of lane position ``lane_pos_m``."""
    from sumolib import geomhelper

    lane = edge.getLanes()[0]
    shape = lane.getShape()
    factor = geomhelper.polyLength(shape) / lane.getLength()
    xy = geomhelper.positionAtShapeOffset(shape, lane_pos_m * factor)
    return geomhelper.polygonOffsetWithMinimumDistanceToPoint(xy, edge.getRawShape())


def _bump_xy(edge, lane_index: int, pos_m: float):
    from sumolib import geomhelper

    lane = edge.getLanes()[lane_index]
    shape = lane.getShape()
    return geomhelper.positionAtShapeOffset(
        shape, pos_m * geomhelper.polyLength(shape) / lane.getLength())


# --- preparation -----------------------------------------------------------------------------

def _digest(paths: list[Path], extra: object) -> str:
    """Cache key [24 hex]: ``extra`` and the bytes of ``paths`` (:func:`sbeh_yield.hashing.digest`)."""
    return digest(paths, extra, names=False)[:24]


def prepare(scenario, cache_dir: Path | None = None) -> Prepared:
    """Prepared network, routes and detector placement for ``scenario`` (cached)."""
    import sumolib

    bumps = scenario.bumps
    s = scenario.settings
    bump_spec = bumps[["bump_id", "edge", "pos_m", "lane_indexes", "crossing_speed_mps"]]
    extra = {"v": PREP_VERSION, "layout": cache.LAYOUT, "bumps": bump_spec.to_dict("records"),
             "settings": s.__dict__, "sumo": sumo_version()}
    key = _digest([scenario.net_file], extra)
    base = cache.root(cache_dir) if cache_dir is not None else cache_root()

    def build(tmp: Path) -> dict:
        net = sumolib.net.readNet(str(scenario.net_file), withInternal=False)
        pieces: dict[str, list[Piece]] = {}
        taken = {e.getID() for e in net.getEdges()}
        for edge_id, grp in bumps.groupby("edge", sort=True):
            edge = net.getEdge(edge_id)
            speeds = tuple(lane.getSpeed() for lane in edge.getLanes())
            sep = PIECE_SEP
            while True:  # piece ids must not be ids the network (or another piece) has
                pieces[edge_id] = plan_edge(edge.getLength(), speeds, grp, s, edge_id, sep)
                new_ids = {p.edge_id for p in pieces[edge_id][1:]}
                if not new_ids & taken:
                    break
                sep += "_"
            taken |= new_ids
        _build_net(scenario.net_file, net, pieces, tmp)
        dets = _place_detectors(bumps, net, tmp / "net.xml", pieces)
        meta = {"pieces": {e: [p.edge_id for p in ps] for e, ps in pieces.items()},
                "starts": {e: [p.start_m for p in ps] + [ps[-1].end_m] for e, ps in pieces.items()},
                "detectors": dets.to_dict("records"),
                # for capping fixed depart speeds ahead of the pieces (departs.py)
                "speeds": {e: [list(p.lane_speeds_mps) for p in ps] for e, ps in pieces.items()},
                "own": {e: [lane.getSpeed() for lane in net.getEdge(e).getLanes()] for e in pieces},
                "lengths": {inc.getID(): inc.getLength() for e in pieces
                            for inc in net.getEdge(e).getIncoming()}}
        (tmp / "prepared.json").write_text(json.dumps(meta, indent=1))
        return None

    entry = cache.ensure(base / "net" / key, build)
    meta = json.loads((entry.path / "prepared.json").read_text())
    piece_map = meta["pieces"]
    starts = meta["starts"]

    departs = DepartLimits(starts, meta["speeds"], meta["own"], meta["lengths"], tuple(scenario.route_files))
    shared = _digest(list(scenario.route_files), {})  # shared routes may sit in another file
    routes = [remap_entry(p, piece_map, base, starts, departs, shared) for p in scenario.route_files]
    adds = [remap_entry(p, piece_map, base, starts, departs, shared) for p in scenario.additional_files]
    content = text_digest(json.dumps({"net": entry.digest, "routes": [d for _, d, _ in routes],
                                      "additional": [d for _, d, _ in adds]}))
    return Prepared(entry.path / "net.xml", tuple(p for p, _, _ in routes), tuple(p for p, _, _ in adds),
                    pd.DataFrame(meta["detectors"]), piece_map, key, content,
                    stats={"depart_speed_capped": sum(n for _, _, n in (*routes, *adds)),
                           "config_options_dropped": sorted(getattr(scenario, "sumo_ignored", {}))})


def sumo_version() -> str:
    """The installed eclipse-sumo wheel's version (part of every cache key built with its tools)."""
    try:
        from importlib.metadata import version

        return version("eclipse-sumo")
    except Exception:  # pragma: no cover - source builds
        return "unknown"


def _netconvert(args: list[str], cwd: Path) -> None:
    cmd = [sumo_binary("netconvert"), "--no-warnings", "true", "--offset.disable-normalization",
           "true", *args]
    res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if res.returncode != 0:
        msg = " ".join((res.stderr or res.stdout).split())[-400:]
        raise InputError(f"netconvert failed preparing the bump network: {msg}")


def _build_net(src: Path, net, pieces: dict[str, list[Piece]], tmp: Path) -> None:
    """Two netconvert passes: split the edges, then set lane speeds and lane changes."""
    split = ET.Element("edges")
    lanes_xml = ET.Element("edges")
    for edge_id, ps in pieces.items():
        edge = net.getEdge(edge_id)
        el = ET.SubElement(split, "edge", id=edge_id)
        for prev, cur in zip(ps[:-1], ps[1:]):
            ET.SubElement(el, "split", pos=f"{_edge_geometry_pos(edge, cur.start_m):.4f}",
                          idBefore=prev.edge_id, idAfter=cur.edge_id)
        own = [lane.getSpeed() for lane in edge.getLanes()]
        for pc in ps:
            if not pc.no_lane_change and list(pc.lane_speeds_mps) == own:
                continue
            pel = ET.SubElement(lanes_xml, "edge", id=pc.edge_id)
            for i, v in enumerate(pc.lane_speeds_mps):
                attrs = {"index": str(i), "speed": f"{v:.4f}"}
                if pc.no_lane_change:  # only a class no road vehicle has may change lanes
                    attrs.update(changeLeft=NO_CHANGE_CLASS, changeRight=NO_CHANGE_CLASS)
                ET.SubElement(pel, "lane", attrs)
    ET.ElementTree(split).write(tmp / "split.edg.xml")
    ET.ElementTree(lanes_xml).write(tmp / "lanes.edg.xml")
    _netconvert(["-s", str(src), "-e", "split.edg.xml", "-o", "split.net.xml"], tmp)
    _netconvert(["-s", "split.net.xml", "-e", "lanes.edg.xml", "-o", "net.xml"], tmp)
    (tmp / "split.net.xml").unlink()
    _strip_header(tmp / "net.xml")


def _strip_header(net_file: Path) -> None:
    """Drop netconvert's ``<!-- generated on <date> ... -->`` comment: the same inputs then give
    the same bytes, so the prepared file's digest names its content, not the hour it was made."""
    text = net_file.read_text(encoding="utf-8")
    start = text.find("<!-- generated on")
    if start >= 0:
        end = text.find("-->", start)
        if end >= 0:
            text = text[:start] + text[end + 3:].lstrip("\n")
            net_file.write_text(text, encoding="utf-8")


#: Characters SUMO would write into its output unescaped that a reader of its XML cannot
#: take in an attribute value (it writes detector ids as given).
_UNSAFE_IN_OUTPUT = set('"\'&<>')


def detector_id(bump_id: str, row: int, lane_index: int) -> str:
    """Id of the detector of bump ``bump_id`` (row ``row`` of the bump table) on a lane.

    ``sbeh_<bump id>_<lane>`` (one-to-one: the lane is an integer after the last ``_``); a bump
    id SUMO's output could not carry as it is (quotes, ``&``, ``<``, ``>``, control
    characters) gives ``sbeh#<row>_<lane>`` instead; the bump id itself stays unchanged in
    every table.
    """
    if any(ch in _UNSAFE_IN_OUTPUT or not ch.isprintable() for ch in str(bump_id)):
        return f"sbeh#{int(row)}_{int(lane_index)}"
    return f"sbeh_{bump_id}_{int(lane_index)}"


def _place_detectors(bumps: pd.DataFrame, net, new_net_file: Path,
                     pieces: dict[str, list[Piece]]) -> pd.DataFrame:
    """Detector lane and position of each (bump, lane): the bump's x,y on the new pieces."""
    import sumolib

    new = sumolib.net.readNet(str(new_net_file), withInternal=False)
    rows = []
    for row, b in enumerate(bumps.itertuples()):
        edge = net.getEdge(b.edge)
        for i in b.lane_indexes:
            xy = _bump_xy(edge, i, b.pos_m)
            best = None
            for pc in pieces[b.edge]:
                lane = new.getEdge(pc.edge_id).getLanes()[i]
                pos, dist = lane.getClosestLanePosAndDist(xy)
                if best is None or dist < best[2]:
                    best = (lane, pos, dist)
            lane, pos, dist = best
            if dist > 0.5:
                raise InputError(f"bump {b.bump_id!r}: could not place it on the split edge "
                                 f"(nearest piece {dist:.2f} m away)")
            pos = min(max(float(pos), 0.01), lane.getLength() - 0.01)
            rows.append({"det_id": detector_id(b.bump_id, row, i), "bump_id": b.bump_id,
                         "lane_index": int(i), "lane_id": lane.getID(), "pos_m": pos})
    return pd.DataFrame(rows)


# --- routes and additionals --------------------------------------------------------------------

_EDGE_LIST_ATTRS = ("edges", "via")


_POS_ATTRS = ("pos", "startPos", "endPos", "position")


def _remap_lane(el: ET.Element, pieces: dict[str, list[str]], starts: dict[str, list[float]]
                ) -> bool:
    """Move an object on lane ``E_i`` of a split edge to the piece holding its position."""
    lane = el.get("lane")
    if not lane or "_" not in lane:
        return False
    edge, _, idx = lane.rpartition("_")
    if edge not in pieces or edge not in starts:
        return False
    bounds = starts[edge]
    values = {a: float(el.get(a)) for a in _POS_ATTRS if _is_number(el.get(a))}
    ref = values.get("startPos", values.get("pos", values.get("position")))
    if ref is None:  # a stop given by its end only: the piece holding its end
        ref = max(values["endPos"] - 0.01, 0.0) if values.get("endPos", -1.0) >= 0 else 0.0
    if ref < 0:  # counted from the lane's end: the last piece
        k = len(pieces[edge]) - 1
    else:
        k = _piece_at(bounds, ref)
    length = bounds[k + 1] - bounds[k]
    for a, v in values.items():
        if v >= 0:
            el.set(a, f"{min(max(v - bounds[k], 0.0), length):.3f}")
    el.set("lane", f"{pieces[edge][k]}_{idx}")
    return True


def _piece_at(bounds: list[float], pos: float) -> int:
    return max(i for i in range(len(bounds) - 1) if bounds[i] <= pos + 1e-9)


def _remap_depart_arrival(el: ET.Element, pieces: dict[str, list[str]],
                          starts: dict[str, list[float]]) -> bool:
    """A numeric ``departPos``/``arrivalPos`` on a split edge: start/end on the piece holding it.

    Applies to an inline ``<route>`` child or ``from``/``to``; a shared route (``route="id"``)
    is left alone.
    """
    route = el.find("route")
    edges = route.get("edges", "").split() if route is not None else None
    first = edges[0] if edges else el.get("from")
    last = edges[-1] if edges else el.get("to")
    cut = {}
    for attr, edge in (("departPos", first), ("arrivalPos", last)):
        text = el.get(attr)
        if edge in pieces and edge in starts and _is_number(text) and float(text) >= 0:
            bounds = starts[edge]
            k = _piece_at(bounds, float(text))
            cut[attr] = k
            el.set(attr, f"{float(text) - bounds[k]:.3f}")
    if not cut:
        return False
    if edges:
        full = [p for e in edges for p in pieces.get(e, [e])]
        lo = cut.get("departPos", 0)
        n_last = len(pieces.get(last, [last]))
        hi = len(full) - (n_last - 1 - cut["arrivalPos"]) if "arrivalPos" in cut else len(full)
        route.set("edges", " ".join(full[lo:hi]))
    else:
        if "departPos" in cut:
            el.set("from", pieces[first][cut["departPos"]])
        if "arrivalPos" in cut:
            el.set("to", pieces[last][cut["arrivalPos"]])
    return True


def _is_number(text: str | None) -> bool:
    try:
        float(text)  # type: ignore[arg-type]
        return True
    except (TypeError, ValueError):
        return False


def remap_file(path: Path, pieces: dict[str, list[str]], cache_dir: Path | None = None,
               starts: dict[str, list[float]] | None = None, departs=None) -> Path:
    """``path`` with split edges replaced by their pieces (the file itself if none occurs).

    Edge lists (``edges``, ``via``) get every piece, ``to`` the last piece; objects on a lane of
    a split edge (``lane="E_0"`` with ``pos``/``startPos``/``endPos``: bus stops, detectors,
    stops) move to the piece holding their start, positions shifted and clipped to it. With
    ``departs`` (:class:`sbeh_yield.traffic.departs.DepartLimits`), fixed depart speeds SUMO
    would refuse ahead of a slowed piece are capped (:func:`remap_file_counted` counts them).
    """
    return remap_entry(path, pieces, cache_dir, starts)[0]


def remap_entry(path: Path, pieces: dict[str, list[str]], cache_dir: Path | None = None,
                starts: dict[str, list[float]] | None = None, departs=None,
                shared_key: str = "") -> tuple[Path, str, int]:
    """:func:`remap_file`, the digest of what SUMO will read (the verified cache entry's, or
    ``"unchanged"`` when the file needs no remapping: its own bytes are a unit input) and the
    number of vehicles, trips and flows whose fixed ``departSpeed`` was capped (``departs``:
    :class:`sbeh_yield.traffic.departs.DepartLimits`)."""
    if not pieces:
        return Path(path), "unchanged", 0
    starts = starts or {}
    key = _digest([path], {"v": PREP_VERSION, "layout": cache.LAYOUT, "pieces": pieces, "starts": starts,
                           "departs": None if departs is None else
                           [departs.speeds, departs.own, departs.lengths, shared_key]})
    base = Path(cache_dir) if cache_dir is not None else cache_root()
    name = Path(path).name.removesuffix(".gz")

    def build(tmp: Path) -> dict:
        tree, capped = _remapped_tree(Path(path), pieces, starts, departs)
        if tree is None:
            return {"unchanged": True, "depart_speed_capped": 0}
        tree.write(tmp / name, encoding="UTF-8", xml_declaration=True)
        return {"unchanged": False, "depart_speed_capped": capped}

    entry = cache.ensure(base / "routes" / key, build)
    capped = int(entry.meta.get("depart_speed_capped", 0))
    if entry.meta.get("unchanged"):
        return Path(path), "unchanged", capped
    return entry.path / name, entry.digest, capped


def _remapped_tree(path: Path, pieces: dict[str, list[str]], starts: dict[str, list[float]], departs=None):
    """The parsed file with split edges replaced (and fixed depart speeds capped), or None if
    nothing in it changed; and the number of depart speeds capped."""
    try:
        with open_xml(path) as fh:
            tree = ET.parse(fh)
    except ET.ParseError as err:
        raise InputError(f"malformed XML ({err})", file=path) from None
    changed = False
    capped = 0
    if departs is not None:  # before the loop rewrites them to pieces

        local_routes = file_routes(tree.getroot())
    handled: set[int] = set()  # inline routes already rewritten (piece 0 keeps the edge id)
    for el in tree.iter():
        if departs is not None and el.tag in ("vehicle", "flow", "trip") \
                and el.get("departSpeed") is not None:
            if departs.cap(el, local_routes):
                capped += 1
                changed = True
        if el.tag in ("vehicle", "flow", "trip") and _remap_depart_arrival(el, pieces, starts):
            changed = True
            if el.find("route") is not None:
                handled.add(id(el.find("route")))
        if id(el) in handled:
            continue
        for attr in _EDGE_LIST_ATTRS:
            val = el.get(attr)
            if val and any(e in pieces for e in val.split()):
                el.set(attr, " ".join(p for e in val.split() for p in pieces.get(e, [e])))
                changed = True
        to = el.get("to")
        if to in pieces and el.tag in ("trip", "flow", "vehicle", "person", "walk", "ride",
                                       "personTrip", "container", "transport", "tranship"):
            el.set("to", pieces[to][-1])
            changed = True
        changed = _remap_lane(el, pieces, starts) or changed
    return (tree, capped) if changed else (None, 0)
