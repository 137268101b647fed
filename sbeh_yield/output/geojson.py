"""GeoJSON (RFC 7946) of the bumps and of the siting candidates, for a GIS or a web map.

GeoJSON coordinates are longitude and latitude in WGS 84, so a file is written only where the
network has a projection (its ``<location projParameter>``; sumolib's ``convertXY2LonLat`` undoes
the ``netOffset`` and the projection); a network in plain x/y metres gets none, and the report
says so. Each bump is a Point feature whose properties are its headline
(:mod:`sbeh_yield.output.headline`: delivered P50/P90 and mean [kWh/d], vehicles per day, generator
energy, the devices it runs) with its network position; the properties of each file are a table
of :mod:`sbeh_yield.columns` (``bumps_geojson``, ``site_candidates_geojson``).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from sbeh_yield import columns
from sbeh_yield.inputs.location import lonlat_of, network_geometry
from sbeh_yield.io import atomic_path
from sbeh_yield.output.headline import rounded

#: Decimals of a coordinate [deg]: 1e-7 deg is about 1 cm, finer than any bump's placement
#: (RFC 7946 section 11.2 advises against more precision than the data has).
COORD_DECIMALS = 7


#: Decimals of a network position [m]: a centimetre.
POSITION_DECIMALS = 2


def features(points: pd.DataFrame, table: str, provenance: dict | None = None) -> dict:
    """A FeatureCollection of Point features at ``lon_deg, lat_deg``; the other columns of
    ``points`` (all registered in ``table``) are each feature's properties, rounded as the headline
    rounds them (:func:`sbeh_yield.output.headline.rounded`)."""
    extra = columns.unregistered(points.columns, table)
    if extra:
        raise ValueError(f"table {table!r}: column(s) {', '.join(extra)} not in sbeh_yield.columns")
    units = {c: columns.table(table).column(c).unit for c in points.columns}
    out = []
    for row in points.to_dict(orient="records"):
        lon, lat = float(row["lon_deg"]), float(row["lat_deg"])
        props = {}
        for c, v in row.items():
            if isinstance(v, float) and c in ("lon_deg", "lat_deg"):
                props[c] = round(v, COORD_DECIMALS)
            elif isinstance(v, float) and units.get(c) == "m":  # a position: to the centimetre, not to 3 digits
                props[c] = round(v, POSITION_DECIMALS)
            elif not isinstance(v, (list, dict)) and pd.isna(v):
                props[c] = None
            else:
                props[c] = rounded(v.item() if isinstance(v, np.generic) else v, units.get(c))
        out.append({"type": "Feature", "id": str(row.get("bump_id", len(out))),
                    "geometry": {"type": "Point",
                                 "coordinates": [round(lon, COORD_DECIMALS), round(lat, COORD_DECIMALS)]},
                    "properties": props})
    collection = {"type": "FeatureCollection", "features": out}
    if provenance:  # a foreign member (RFC 7946 6.1): readers ignore it
        collection["sbeh_yield"] = {"table": table, "units": {c: u for c, u in units.items() if u},
                                    **{k: provenance[k] for k in ("scenario", "version", "config_hash", "design",
                                                                  "drive", "seeds") if k in provenance}}
    return collection


def write(collection: dict, path: str | Path) -> Path:
    """Write a FeatureCollection atomically (UTF-8 JSON)."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(collection, ensure_ascii=False, allow_nan=False, indent=1), encoding="utf-8")
    return Path(path)


def bump_points(headline: pd.DataFrame, bumps: pd.DataFrame, net_file: str | Path) -> pd.DataFrame | None:
    """Each headline row at its bump's lon/lat (``bumps_geojson`` columns), or None without a projection."""
    loc, _ = network_geometry(net_file, bumps, roads=False)
    if not len(loc) or not np.isfinite(loc[["lon_deg", "lat_deg"]].to_numpy(dtype=float)).all():
        return None
    where = loc.merge(bumps[["bump_id", "edge", "pos_m"]].astype({"bump_id": str}), on="bump_id")
    keep = [c for c in columns.table("bumps_geojson").columns if c in headline.columns or c in where.columns]
    merged = headline.astype({"bump_id": str}).merge(where, on="bump_id", how="left")
    return merged[keep]


def write_bumps(headline: pd.DataFrame, bumps: pd.DataFrame, net_file: str | Path, path: str | Path,
                provenance: dict | None = None) -> Path | None:
    """``bumps.geojson`` at ``path``; None (nothing written) where the network has no projection."""
    points = bump_points(headline, bumps, net_file)
    return None if points is None else write(features(points, "bumps_geojson", provenance), path)


def write_candidates(candidates: pd.DataFrame, ranking: pd.DataFrame, net_file: str | Path, path: str | Path,
                     provenance: dict | None = None) -> Path | None:
    """``site_candidates.geojson``: every candidate at its lon/lat with its estimate, rank and (for
    the chosen) its re-run's delivered energy; None where the network has no projection."""
    ll = lonlat_of(net_file, candidates["x_m"], candidates["y_m"])
    if ll is None:
        return None
    cols = [c for c in columns.table("site_candidates_geojson").columns if c in candidates.columns]
    points = candidates[cols].copy()
    points["lon_deg"], points["lat_deg"] = ll
    rerun = ranking.set_index("bump_id")["rerun_energy_delivered_wh_per_day"]
    points["rerun_energy_delivered_wh_per_day"] = points["bump_id"].map(rerun).astype(float)
    order = [c for c in columns.table("site_candidates_geojson").columns if c in points.columns]
    return write(features(points[order], "site_candidates_geojson", provenance), path)


__all__ = ["features", "write", "bump_points", "write_bumps", "write_candidates", "COORD_DECIMALS"]
