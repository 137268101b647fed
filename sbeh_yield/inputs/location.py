"""Where the bumps are: network x/y [m] and, where the network has a projection, lon/lat [deg].

Plain tables for the report's map and the PV comparison, from a SUMO network (sumolib):

- bump locations: ``bump_id, x_m, y_m, lon_deg, lat_deg`` (lon/lat NaN without a projection);
- roads: ``road_id, point, x_m, y_m, lon_deg, lat_deg``, one row per shape point of every
  non-internal edge, in order along it.

A network has a projection when its ``<location projParameter=...>`` is not ``"!"``; sumolib's
``net.convertXY2LonLat`` then undoes the ``netOffset`` and the projection (pyproj).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.sumotools import open_maybe_gz


def _read_net(net_file: str | Path):
    import sumolib

    path = Path(net_file)
    if not path.is_file():
        raise InputError("file not found", file=path)
    # edges, lanes and the location: no junction internals, connections or signal programs
    return sumolib.net.readNet(str(path), withInternal=False, withConnections=False, withPrograms=False,
                               withFoes=False, withPedestrianConnections=False)


def located_net(net_file: str | Path):
    """A sumolib network holding only ``net_file``'s ``<location>`` (its offset and projection),
    read from the file's head: enough to turn network x/y into lon/lat without reading the edges."""
    import xml.etree.ElementTree as ET

    import sumolib

    path = Path(net_file)
    if not path.is_file():
        raise InputError("file not found", file=path)
    net = sumolib.net.Net()
    with open_maybe_gz(path) as f:
        for _, elem in ET.iterparse(f, events=("start",)):
            if elem.tag == "location":
                a = elem.attrib
                net.setLocation(a.get("netOffset", "0,0"), a.get("convBoundary", ""), a.get("origBoundary", ""),
                                a.get("projParameter", "!"))
                break
            if elem.tag in ("edge", "junction"):
                break   # no <location> before the network itself: no projection
    return net


def _has_projection(net) -> bool:
    try:
        net.getGeoProj()
    except (RuntimeError, ImportError):
        return False
    return True


def _lonlat(net, xs, ys, projected: bool) -> tuple[np.ndarray, np.ndarray]:
    if not projected or not len(xs):
        return np.full(len(xs), np.nan), np.full(len(xs), np.nan)
    pairs = [net.convertXY2LonLat(float(x), float(y)) for x, y in zip(xs, ys)]
    return np.array([p[0] for p in pairs], dtype=float), np.array([p[1] for p in pairs], dtype=float)


def network_geometry(net_file: str | Path, bumps: pd.DataFrame, *, roads: bool = True
                     ) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Bump locations and road polylines of a network (``roads`` False: the locations only).

    Parameters
    ----------
    net_file : path
        SUMO ``.net.xml``.
    bumps : DataFrame
        ``bump_id, edge, pos_m`` (position along lane 0 [m]), as
        :func:`sbeh_yield.inputs.scenario.load_scenario` gives them.

    Returns
    -------
    bump_locations, roads : DataFrame
        See the module docstring (``roads`` None when not asked for).
    """
    from sumolib.geomhelper import positionAtShapeOffset

    missing = [c for c in ("bump_id", "edge", "pos_m") if c not in bumps.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="bumps")
    if not roads and {"x_m", "y_m"} <= set(bumps.columns):   # placed by the scenario's loader
        net = located_net(net_file)
        xs, ys = bumps["x_m"].to_numpy(dtype=float), bumps["y_m"].to_numpy(dtype=float)
        lon, lat = _lonlat(net, xs, ys, _has_projection(net))
        return pd.DataFrame({"bump_id": bumps["bump_id"].astype(str).to_numpy(), "x_m": xs, "y_m": ys,
                             "lon_deg": lon, "lat_deg": lat}), None
    net = _read_net(net_file)
    projected = _has_projection(net)
    xs, ys = [], []
    for row in bumps.itertuples():
        if not net.hasEdge(str(row.edge)):
            raise InputError(f"unknown edge {row.edge!r}", file=net_file, field=f"bumps.{row.bump_id}")
        x, y = positionAtShapeOffset(net.getEdge(str(row.edge)).getLane(0).getShape(), float(row.pos_m))
        xs.append(x)
        ys.append(y)
    lon, lat = _lonlat(net, xs, ys, projected)
    locations = pd.DataFrame({"bump_id": bumps["bump_id"].astype(str).to_numpy(), "x_m": np.array(xs, dtype=float),
                              "y_m": np.array(ys, dtype=float), "lon_deg": lon, "lat_deg": lat})
    if not roads:
        return locations, None
    rows = []
    for edge in net.getEdges(withInternal=False):
        for i, (x, y) in enumerate(edge.getShape()):
            rows.append((edge.getID(), i, float(x), float(y)))
    polylines = pd.DataFrame(rows, columns=["road_id", "point", "x_m", "y_m"])
    polylines["lon_deg"], polylines["lat_deg"] = _lonlat(net, polylines["x_m"], polylines["y_m"], projected)
    return locations, polylines


def lonlat_of(net_file: str | Path, xs, ys) -> tuple[np.ndarray, np.ndarray] | None:
    """Longitude and latitude [deg] (WGS 84) of network points ``xs, ys`` [m], or None where the
    network has no projection."""
    net = located_net(net_file)
    if not _has_projection(net):
        return None
    return _lonlat(net, list(xs), list(ys), True)


def site_lonlat(bump_locations: pd.DataFrame) -> tuple[float, float] | None:
    """Mean (lon, lat) [deg] of the bumps, or None where the network has no projection."""
    if not len(bump_locations) or "lat_deg" not in bump_locations:
        return None
    lat = bump_locations["lat_deg"].to_numpy(dtype=float)
    lon = bump_locations["lon_deg"].to_numpy(dtype=float)
    if not np.all(np.isfinite(lat)) or not np.all(np.isfinite(lon)):
        return None
    return float(lon.mean()), float(lat.mean())


def check_lonlat(latitude_deg: float | None, longitude_deg: float | None, what: str = "--latitude") -> None:
    """Both or neither; each finite and in range (one-line :class:`InputError` otherwise)."""
    if (latitude_deg is None) != (longitude_deg is None):
        raise InputError("give both latitude and longitude", field=what)
    if latitude_deg is None:
        return
    if not (math.isfinite(latitude_deg) and -90 <= latitude_deg <= 90):
        raise InputError(f"latitude must be in [-90, 90] deg, got {latitude_deg!r}", field="--latitude")
    if not (math.isfinite(longitude_deg) and -180 <= longitude_deg <= 180):
        raise InputError(f"longitude must be in [-180, 180] deg, got {longitude_deg!r}", field="--longitude")
