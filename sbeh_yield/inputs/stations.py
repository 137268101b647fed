"""Counts at stations: the counts file of ``sbeh-yield counts`` plus a ``station`` column, each
station mapped to the network edge(s) and direction it counts.

The file
--------
The columns of :mod:`sbeh_yield.inputs.counts` (``hour, class, count``; speed columns are
allowed and not used: SUMO's drivers set the speeds) plus:

``station``
    where the count was taken, one of
    ``<bump id>`` (a bump of the scenario; its edge, its direction),
    ``node/<id>`` (an OSM node of the extract, e.g. a bump's ``osm_id``),
    ``way/<id>`` (an OSM way: its edges),
    ``edge:<id>`` (a SUMO edge: that edge and direction),
    ``geo:<lat>,<lon>`` (RFC 5870 order, quoted in CSV: the nearest road open to cars within
    the stated radius, ``--station-radius-m``).
``direction`` (optional)
    ``forward`` or ``backward`` along the OSM way (its node order), or ``both`` (default): the
    count is of both directions; routes are sampled for an even split and the fit compares the
    sum. A bump or an ``edge:`` station has its own direction.

``hour`` is ``0-23`` (an hour of the simulation clock) or an ISO timestamp on the hour
(``2024-05-14T08:00``, or with its UTC offset ``2024-05-14T08:00+02:00``): a local wall-clock
hour. Timestamps lie on one date, with one offset (or none), and are not mixed with plain
hours; they set the scenario's clock where it states none (:func:`counts_clock`: midnight of
that date, in the stated zone or at the timestamps' offset). A station, hour and class may
appear once; hours need not cover the day (the simulated window is the hours counted).

Bad input, one line naming the file, the line and the field: a station matching no road open
to cars (within the radius), an unknown bump / node / way / edge, a station on a footway, a
one-way road counted against its direction, an hour or class twice, a negative or fractional
count, an unknown class, timestamps on two dates or with two UTC offsets, timestamps mixed with
plain hours.
"""

from __future__ import annotations

import csv
import warnings
import xml.etree.ElementTree as ET
import dataclasses
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.clock import Clock, dated_clock, offset_text
from sbeh_yield.inputs.counts import COLUMNS as COUNT_FILE_COLUMNS, _count, _hour
from sbeh_yield.inputs.csvtable import first_duplicate, read_csv_table, read_text
from sbeh_yield.inputs.sumotools import open_maybe_gz
from sbeh_yield.inputs.tomlio import check_keys, number
from sbeh_yield.inputs.vehicles import load_vehicle_classes

#: Columns a station counts file may have.
COLUMNS = ("station", "direction", *COUNT_FILE_COLUMNS)
DIRECTIONS = ("forward", "backward", "both")
#: Default radius a ``geo:`` station is matched to a road in [m] (the bumps' match radius:
#: consumer GPS within ~5 m, GPS.gov; map and lane geometry add some metres).
STATION_RADIUS_M = 30.0
#: vClasses that make an edge a road open to cars for a station.
CAR_CLASSES = ("passenger", "truck", "bus")
SECONDS_PER_HOUR = 3600.0
#: Columns of the stations table (:func:`resolve_stations`).
STATION_COLUMNS = ("station", "direction", "edge", "bump_id", "line")


@dataclass(frozen=True)
class StationCounts:
    """A read station counts file: ``counts`` (``station, direction, hour, class_key, count,
    line``), the date of its timestamps (None: hours 0-23), their UTC offset (``"+02:00"``; None:
    none given) and the file."""

    path: Path
    counts: pd.DataFrame
    date: str | None = None
    utc_offset: str | None = None

    @property
    def hours(self) -> list[int]:
        return sorted(int(h) for h in self.counts["hour"].unique())


def read_station_counts(path: str | Path, classes=None) -> StationCounts:
    """Read and check a station counts file (format in the module docstring)."""
    path = Path(path)
    classes = load_vehicle_classes() if classes is None else classes
    header, rows = _station_rows(path)
    records, dates, offsets, plain = [], set(), set(), None
    for line, cells in rows:
        if len(cells) != len(header):
            raise InputError(f"{len(cells)} fields, the header has {len(header)}", file=path, field=f"line {line}")
        row = dict(zip(header, cells))
        station = row["station"].strip()
        if not station:
            raise InputError("empty station", file=path, field=f"line {line}, station")
        direction = (row.get("direction") or "both").strip().lower()
        if direction not in DIRECTIONS:
            raise InputError(f"direction must be one of {', '.join(DIRECTIONS)}, got {row['direction']!r}",
                             file=path, field=f"line {line}, direction")
        hour = _hour(row["hour"], path, line)
        stamped = isinstance(hour, datetime)
        if plain is not None and plain[0] != stamped:
            raise InputError(f"{'a timestamp' if stamped else 'a plain hour'} after "
                             f"{'plain hours' if plain[0] else 'timestamps'} (line {plain[1]}): give every hour "
                             "the same way", file=path, field=f"line {line}, hour")
        plain = plain or (stamped, line)
        if stamped:
            dates.add(hour.date().isoformat())
            if len(dates) > 1:
                raise InputError(f"timestamps on two dates ({', '.join(sorted(dates))}): a run simulates one day, "
                                 "give one day of counts", file=path, field=f"line {line}, hour")
            offsets.add(_offset(row["hour"]))
            if len(offsets) > 1:
                raise InputError(f"timestamps with two UTC offsets ({', '.join(sorted(map(str, offsets)))}): give "
                                 "every hour with the same offset, or none", file=path, field=f"line {line}, hour")
            hour = hour.hour
        cls = row["class"].strip()
        if cls not in classes:
            raise InputError(f"unknown class {cls!r} (known: {', '.join(classes)})", file=path,
                             field=f"line {line}, class")
        records.append((station, direction, int(hour), cls, _count(row["count"], path, line), line))
    df = pd.DataFrame(records, columns=["station", "direction", "hour", "class_key", "count", "line"])
    _check_once(df, path)
    return StationCounts(path, df.astype({"hour": "int64", "count": "int64", "line": "int64"}),
                         next(iter(dates)) if dates else None, next(iter(offsets)) if offsets else None)


def _offset(cell: str) -> str | None:
    """The UTC offset a (valid) ISO timestamp carries, as ``+HH:MM``; None without one."""
    off = datetime.fromisoformat(cell.strip()).utcoffset()
    return None if off is None else offset_text(off)


def _station_rows(path: Path):
    """Header and rows, the header checked for the station file's columns."""
    text = read_text(path)
    header_line = next((n for n, ln in enumerate(text.splitlines(), start=1)
                        if ln.strip() and not ln.lstrip().startswith("#")), None)
    if header_line is None:
        raise InputError("empty file (no header)", file=path)
    header = [c.strip().lower() for c in next(csv.reader([text.splitlines()[header_line - 1]]))]
    where = f"line {header_line}"
    for col in header:
        if col not in COLUMNS:
            raise InputError(f"unknown column {col!r} (allowed: {', '.join(COLUMNS)})", file=path, field=where)
    for col in ("station", "hour", "class", "count"):
        if col not in header:
            raise InputError(f"missing column {col!r}", file=path, field=where)
    dup = [c for c in header if header.count(c) > 1]
    if dup:
        raise InputError(f"column {dup[0]!r} appears twice", file=path, field=where)
    body = []
    for line_no, line in enumerate(text.splitlines(), start=1):
        if line_no <= header_line or not line.strip() or line.lstrip().startswith("#"):
            continue
        body.append((line_no, [c.strip() for c in next(csv.reader([line]))]))
    if not body:
        raise InputError("no data rows", file=path)
    return header, body


def _check_once(df: pd.DataFrame, path: Path) -> None:
    dup = first_duplicate(df, ["station", "direction", "hour", "class_key"])
    if dup is not None:
        first, lines = dup
        raise InputError(f"station {first['station']!r}, hour {first['hour']}, class {first['class_key']!r} appears "
                         f"again on line {lines[1]}", file=path, field=f"line {lines[0]}, hour")


# --- stations to edges -----------------------------------------------------------------------------

def _car_edge(edge) -> bool:
    return edge.getFunction() != "internal" and any(
        lane.allows(c) for lane in edge.getLanes() for c in CAR_CLASSES)


def _way_ids(edge) -> set[str]:
    ids = set()
    for lane in edge.getLanes():
        ids.update((lane.getParam("origId") or "").split())
    if not ids:
        ids.add(edge.getID().lstrip("-").split("#")[0])
    return ids


def _against(edge) -> bool:
    """The edge runs against its OSM way (netconvert names those ``-<way>#<n>``)."""
    return edge.getID().startswith("-")


def resolve_stations(counts: StationCounts, net, bumps: pd.DataFrame, *, node_lonlat: dict | None = None,
                     radius_m: float = STATION_RADIUS_M) -> pd.DataFrame:
    """One row per (station, direction, edge) counted: :data:`STATION_COLUMNS` (``bump_id`` where the
    station is a bump, else empty). ``node_lonlat``: ``node id -> (lon, lat)`` of the extract."""
    rows = []
    by_way: dict[str, list] = {}
    for e in net.getEdges():
        if e.getFunction() != "internal":
            for w in _way_ids(e):
                by_way.setdefault(w, []).append(e)
    bump_edge = dict(zip(bumps["bump_id"], bumps["edge"]))
    bump_osm = {}
    if "osm_id" in bumps:
        for b, e, o in zip(bumps["bump_id"], bumps["edge"], bumps["osm_id"]):
            bump_osm.setdefault(str(o), []).append((b, e))
    first = counts.counts.drop_duplicates(["station", "direction"])
    for r in first.itertuples():
        where = f"line {r.line}, station"
        edges = _station_edges(r.station, r.direction, net, by_way, bump_edge, bump_osm, node_lonlat,
                               radius_m, counts.path, where)
        for edge_id, bump in edges:
            rows.append({"station": r.station, "direction": r.direction, "edge": edge_id, "bump_id": bump or "",
                         "line": int(r.line)})
    return pd.DataFrame(rows, columns=list(STATION_COLUMNS))


def _station_edges(station, direction, net, by_way, bump_edge, bump_osm, node_lonlat, radius_m, path, where
                   ) -> list[tuple[str, str | None]]:
    """``[(edge id, bump id or None)]`` a station counts on."""
    if station in bump_edge:
        if direction != "both":
            raise InputError(f"bump {station!r} counts its own edge's direction; leave direction empty",
                             file=path, field=where.replace("station", "direction"))
        return [(bump_edge[station], station)]
    if station.startswith("edge:"):
        eid = station[5:]
        if not net.hasEdge(eid):
            raise InputError(f"unknown edge {eid!r}", file=path, field=where)
        edge = net.getEdge(eid)
        _check_car(edge, station, path, where)
        return [(eid, None)]
    if station.startswith("way/"):
        edges = by_way.get(station[4:], [])
        if not edges:
            raise InputError(f"OSM {station} is not a road of the network (the network keeps the roads open to "
                             "cars, trucks or buses: a footway, a cycleway or a way outside the extract is none)",
                             file=path, field=where)
        cars = [e for e in edges if _car_edge(e)]
        if not cars:
            raise InputError(f"OSM {station} is not open to cars (a footway, a cycleway...)", file=path, field=where)
        return _directed(cars, direction, station, path, where)
    if station.startswith("node/"):
        if station in bump_osm and direction == "both":
            return [(e, b) for b, e in bump_osm[station]]
        if node_lonlat is None or station[5:] not in node_lonlat:
            raise InputError(f"OSM {station} is not in the extract", file=path, field=where)
        lon, lat = node_lonlat[station[5:]]
        return _near(net, lon, lat, direction, radius_m, station, path, where)
    if station.startswith("geo:"):
        try:
            lat, lon = (float(x) for x in station[4:].split(";")[0].split(","))
        except ValueError:
            raise InputError(f"expected geo:<lat>,<lon>, got {station!r}", file=path, field=where) from None
        if not (-90 <= lat <= 90 and -180 <= lon <= 180):
            raise InputError(f"latitude {lat:g} / longitude {lon:g} out of range", file=path, field=where)
        return _near(net, lon, lat, direction, radius_m, station, path, where)
    raise InputError(f"unknown station {station!r} (a bump id, node/<id>, way/<id>, edge:<id> or geo:<lat>,<lon>)",
                     file=path, field=where)


def _check_car(edge, station, path, where) -> None:
    if not _car_edge(edge):
        raise InputError(f"{station} is not open to cars (a footway, a cycleway...)", file=path, field=where)


def _directed(edges: list, direction: str, station: str, path, where) -> list[tuple[str, None]]:
    """The edges of one way in the counted direction(s); a one-way road counted against it is an error."""
    fwd = [e for e in edges if not _against(e)]
    bwd = [e for e in edges if _against(e)]
    if direction == "forward":
        if not fwd:
            raise InputError(f"{station} is a one-way road against its node order: no forward direction",
                             file=path, field=where.replace("station", "direction"))
        pick = fwd
    elif direction == "backward":
        if not bwd:
            raise InputError(f"{station} is a one-way road: counted backward, against its direction",
                             file=path, field=where.replace("station", "direction"))
        pick = bwd
    else:
        pick = fwd[:1] + bwd[:1] if fwd or bwd else edges[:1]
        return [(e.getID(), None) for e in pick]
    return [(pick[0].getID(), None)]


def _near(net, lon: float, lat: float, direction: str, radius_m: float, station, path, where):
    """The edges of the nearest road open to cars within ``radius_m`` of lon/lat (both directions
    of it, or the one of its OSM way the direction names)."""
    if not net.hasGeoProj():
        raise InputError("the network has no projection for a lon/lat station", file=path, field=where)
    x, y = net.convertLonLat2XY(lon, lat)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        anything = net.getNeighboringEdges(x, y, radius_m, includeJunctions=False)
    near = sorted(((e, d) for e, d in anything if _car_edge(e)), key=lambda t: (t[1], t[0].getID()))
    if not near:
        what = "only roads closed to cars (a footway, a cycleway...)" if anything else "no road open to cars"
        raise InputError(f"{what} within {radius_m:g} m of lon {lon:.7f}, lat {lat:.7f}", file=path, field=where)
    best, dist = near[0]
    ways = _way_ids(best)
    same = [e for e, d in near if _way_ids(e) & ways and d <= dist + 1.0]
    return _directed(same, direction, station, path, where)


def node_positions(extract: str | Path, wanted: set[str]) -> dict[str, tuple[float, float]]:
    """``node id -> (lon, lat)`` of the ``wanted`` nodes of an OSM extract."""
    out = {}
    if not wanted:
        return out
    with open_maybe_gz(Path(extract)) as fh:
        for _, el in ET.iterparse(fh, events=("end",)):
            if el.tag == "node":
                if el.get("id") in wanted:
                    out[el.get("id")] = (float(el.get("lon")), float(el.get("lat")))
                el.clear()
            elif el.tag in ("way", "relation"):
                el.clear()
    return out


# --- the scenario's [demand] table ------------------------------------------------------------------

DEMAND_KEYS = {"mode", "counts", "stations", "station_radius_m", "routes", "notes"}
MODES = ("counts", "road_class", "random")
#: What ``sbeh-yield osm`` writes beside a scenario it built (an old build's sampled routes are
#: its ``routes.rou.xml``, named by no ``[demand] routes`` key).
OSM_BUILD_FILE, OSM_ROUTES = "osm_build.json", "routes.rou.xml"


@dataclass(frozen=True)
class DemandSpec:
    """A scenario's ``[demand]``: how its demand was made (``mode``), the counts it must match and
    their stations (``counts`` mode), the route file sampled to them (``routes``; None in counts
    mode: the run samples them, :mod:`sbeh_yield.traffic.counted_routes`), and notes (e.g.
    stations the routes cannot reach). ``sampled``: what the run's sampling made (provenance)."""

    mode: str
    counts: StationCounts | None = None
    stations: pd.DataFrame | None = None
    notes: tuple[str, ...] = ()
    routes: Path | None = None
    sampled: dict | None = None

    @property
    def needs_routes(self) -> bool:
        """Counts with no routes sampled to them yet: the run samples them."""
        return self.mode == "counts" and self.routes is None

    def files(self) -> list[Path]:
        """The files the demand reads (they enter the run's unit keys)."""
        return [] if self.counts is None else [self.counts.path]


def demand_counts(table, *, file: Path, base: Path) -> StationCounts | None:
    """The station counts of a ``[demand]`` table in counts mode, read and checked (None: no
    counts); read before the rest of the scenario, since their timestamps may set its clock."""
    if not isinstance(table, dict):
        return None
    mode = table.get("mode", "counts" if "counts" in table else None)
    if mode != "counts" or "counts" not in table:
        return None
    return read_station_counts(_file(base, table["counts"], file, "demand.counts"))


def parse_demand(table, *, file: Path, base: Path, net, bumps: pd.DataFrame, route_files=(),
                 counts: StationCounts | None = None) -> DemandSpec | None:
    """``[demand]`` of a scenario.toml::

        [demand]
        mode = "counts"             # counts (matched by routeSampler), road_class or random
        counts = "counts.csv"       # station counts (this module's format)
        stations = "stations.csv"   # optional: the stations resolved at build time
        station_radius_m = 30.0     # a geo: station matches a road this close
        routes = "routes.rou.xml"   # optional: the route file already sampled to the counts (one of
                                    # the scenario's route files; sbeh-yield osm writes it)
        notes = ["..."]

    ``counts`` without ``stations`` resolves the stations against the network here (``node/``
    stations then need a bump with that ``osm_id``). Counts without ``routes``: the run samples
    routes to them in place of the scenario's own (an OSM build older than the key: its
    ``routes.rou.xml`` are). ``route_files``: the scenario's; ``counts``: already read
    (:func:`demand_counts`). None when there is no table.
    """
    if table is None:
        return None
    if not isinstance(table, dict):
        raise InputError("expected a table", file=file, field="demand")
    check_keys(table, DEMAND_KEYS, file=file, where="demand")
    mode = table.get("mode", "counts" if "counts" in table else None)
    if mode not in MODES:
        raise InputError(f"mode must be one of {', '.join(MODES)}, got {mode!r}", file=file, field="demand.mode")
    notes = table.get("notes", [])
    if not (isinstance(notes, list) and all(isinstance(n, str) for n in notes)):
        raise InputError(f"expected a list of texts, got {notes!r}", file=file, field="demand.notes")
    routes = _sampled_routes(table, base, file, route_files)
    if mode != "counts":
        return DemandSpec(mode, notes=tuple(notes), routes=routes)
    if "counts" not in table:
        raise InputError("missing value (the station counts file)", file=file, field="demand.counts")
    counts_path = _file(base, table["counts"], file, "demand.counts")
    counts = counts if counts is not None and counts.path == counts_path else read_station_counts(counts_path)
    radius = number(table, "station_radius_m", file=file, where="demand", positive=True, default=STATION_RADIUS_M)
    if "stations" in table:
        spath = _file(base, table["stations"], file, "demand.stations")
        df = read_csv_table(spath)
        missing = [c for c in ("station", "direction", "edge") if c not in df.columns]
        if missing:
            raise InputError(f"missing column(s) {', '.join(missing)}", file=spath)
        df["bump_id"] = df["bump_id"] if "bump_id" in df.columns else ""
        for r in df.to_dict("records"):
            if not net.hasEdge(r["edge"]):
                raise InputError(f"unknown edge {r['edge']!r}", file=spath, field=f"line {r['_line']}, edge")
        stations = df[["station", "direction", "edge", "bump_id"]].copy()
        known = set(zip(stations["station"], stations["direction"]))
        lost = counts.counts[[k not in known for k in zip(counts.counts["station"], counts.counts["direction"])]]
        if len(lost):
            r = lost.iloc[0]
            raise InputError(f"station {r['station']!r} ({r['direction']}) is not in {spath.name}", file=counts_path,
                             field=f"line {r['line']}, station")
    else:
        stations = resolve_stations(counts, net, bumps, radius_m=radius).drop(columns="line")
    stations["bump_id"] = stations["bump_id"].fillna("").astype(str)
    if routes is None and "stations" in table and (base / OSM_BUILD_FILE).is_file():
        routes = next((p for p in route_files if Path(p).name == OSM_ROUTES), None)  # an older OSM build's
    return DemandSpec("counts", counts, stations.reset_index(drop=True), tuple(notes), routes)


def _sampled_routes(table: dict, base: Path, file: Path, route_files) -> Path | None:
    """``[demand] routes``: one of the scenario's route files (None: not given)."""
    if "routes" not in table:
        return None
    path = _file(base, table["routes"], file, "demand.routes")
    if path not in {Path(p).resolve() for p in route_files}:
        raise InputError(f"{path.name} is not one of the scenario's route files ([sumo] routes or its configuration's "
                         "route-files): name the routes sampled to the counts that the scenario drives, or leave "
                         "routes out and the run samples them", file=file, field="demand.routes")
    return path


# --- the counts and the scenario's period, profile and clock ---------------------------------------

def counts_window(counts: StationCounts, window: tuple[int, int] | None, path) -> tuple[int, int]:
    """``[first, end)`` hours simulated: ``window`` (inside the counted hours) or the hours counted."""
    hours = counts.hours
    lo, hi = (hours[0], hours[-1] + 1) if window is None else window
    if not 0 <= lo < hi <= 24:
        raise InputError(f"expected hours H1-H2 with 0 <= H1 < H2 <= 24, got {lo}-{hi}", field="--window")
    if window is not None and not any(lo <= h < hi for h in hours):
        raise InputError(f"no count in the hours {lo}-{hi} (counted: {hours[0]}-{hours[-1] + 1})", file=path,
                         field="--window")
    return lo, hi


def counts_period(counts: StationCounts, begin_s: float, end_s: float) -> tuple[float, float]:
    """The simulated period [s] of a scenario driven by routes sampled to ``counts``: the hours
    counted, which must lie within the scenario's own period ``begin_s``-``end_s``."""
    lo, hi = counts_window(counts, None, counts.path)
    for r in counts.counts.sort_values("line").itertuples():
        if not (begin_s <= r.hour * SECONDS_PER_HOUR and (r.hour + 1) * SECONDS_PER_HOUR <= end_s):
            raise InputError(f"hour {r.hour} ({r.hour * SECONDS_PER_HOUR:g}-{(r.hour + 1) * SECONDS_PER_HOUR:g} s) is "
                             f"outside the scenario's period {begin_s:g}-{end_s:g} s: the run simulates the hours "
                             "counted, within it", file=counts.path, field=f"line {r.line}, hour")
    return lo * SECONDS_PER_HOUR, hi * SECONDS_PER_HOUR


def profile_from_counts(counts: StationCounts) -> list[float] | None:
    """Percent of the day per hour (all stations and classes) when the counts cover 24 hours."""
    if counts.hours != list(range(24)):
        return None
    per_hour = counts.counts.groupby("hour")["count"].sum().reindex(range(24), fill_value=0)
    total = float(per_hour.sum())
    return None if total <= 0 else [round(100.0 * v / total, 6) for v in per_hour]


def counts_clock(counts: StationCounts | None, clock: Clock | None, *, file: Path, timezone: str | None = None
                 ) -> Clock | None:
    """The clock of a scenario with ``counts``: ``clock`` (stated) or, where none is stated and the
    counts carry timestamps, midnight of their date (:func:`sbeh_yield.inputs.clock.dated_clock`:
    in ``timezone``, else at the timestamps' UTC offset, else UTC). A stated clock must start at
    midnight of the counts' date (a count's hour ``h`` is simulated from ``h x 3600`` s), at
    their offset; else one line naming ``file``'s ``[clock]``."""
    if counts is None or counts.date is None:
        return clock
    what = f"the timestamps of {counts.path.name}"
    if clock is None:
        return dated_clock(counts.date, timezone, counts.utc_offset, what=what, file=counts.path,
                           field="hour" if timezone is None else "--timezone")
    local = clock.start.tz_localize(None)
    if local.date().isoformat() != counts.date:
        raise InputError(f"the clock starts on {local.date().isoformat()}, the counts of {counts.path.name} are of "
                         f"{counts.date}: state start = \"{counts.date}T00:00\" or leave [clock] out (the counts "
                         "then set it)", file=file, field="clock.start")
    if clock.offset_s != 0.0:
        raise InputError(f"the clock starts at {local.time().isoformat('minutes')}, not midnight: a count's hour h of "
                         f"{counts.path.name} is simulated from h x 3600 s, so state start = \"{counts.date}T00:00\"",
                         file=file, field="clock.start")
    if counts.utc_offset is not None and offset_text(clock.start.utcoffset()) != counts.utc_offset:
        raise InputError(f"the counts of {counts.path.name} carry the UTC offset {counts.utc_offset}, the clock's zone "
                         f"{clock.timezone} has {offset_text(clock.start.utcoffset())} on {counts.date}", file=file,
                         field="clock.timezone")
    return dataclasses.replace(clock, origin=f"{clock.origin}; on the date of {what}")


def _file(base: Path, rel, file: Path, fieldname: str) -> Path:
    if not isinstance(rel, str) or not rel.strip():
        raise InputError(f"expected a file name, got {rel!r}", file=file, field=fieldname)
    p = (base / rel).resolve()
    if not p.is_file():
        raise InputError(f"file not found: {p}", file=file, field=fieldname)
    return p


def geh(simulated, counted):
    """GEH statistic of hourly flows [1]: ``sqrt(2 (M - C)^2 / (M + C))`` (0 where both are 0)."""
    m = np.asarray(simulated, dtype=float)
    c = np.asarray(counted, dtype=float)
    s = m + c
    return np.sqrt(np.divide(2.0 * (m - c) ** 2, s, out=np.zeros_like(s), where=s > 0))


__all__ = ["DemandSpec", "parse_demand", "demand_counts", "counts_window", "counts_period", "profile_from_counts",
           "counts_clock", "StationCounts", "read_station_counts", "resolve_stations", "node_positions", "geh",
           "STATION_RADIUS_M", "COLUMNS", "STATION_COLUMNS"]
