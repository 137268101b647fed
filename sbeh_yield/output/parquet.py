"""Reports: Parquet files with units in field metadata and provenance in file metadata; atomic writes."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from sbeh_yield import __version__, columns
from sbeh_yield.io import atomic_path
from sbeh_yield.output.software import versions


class UnregisteredColumn(ValueError):
    """A report column missing from :mod:`sbeh_yield.columns` (a defect of the code, not of the input)."""


def to_arrow(df: pd.DataFrame, units: Mapping[str, str] | None = None,
             provenance: Mapping[str, object] | None = None, *, table: str | None = None) -> pa.Table:
    """Arrow table of ``df`` with units from the column registry and ``sbeh_yield`` provenance.

    Each field carries ``unit`` metadata; the file-level metadata carries ``units`` (JSON, for
    readers that drop field metadata) and ``sbeh_yield`` (the provenance). With ``table`` every
    column must be one the registry lists for that table; ``units`` overrides the registry.
    """
    if table is not None:
        extra = columns.unregistered(df.columns, table)
        if extra:
            raise UnregisteredColumn(f"table {table!r}: column(s) {', '.join(extra)} not in sbeh_yield.columns")
    arrow = _from_pandas(df)
    units = {**columns.units_of(df.columns, table), **(units or {})}
    fields = []
    for field in arrow.schema:
        unit = units.get(field.name)
        fields.append(field.with_metadata({"unit": unit}) if unit else field)
    meta = dict(arrow.schema.metadata or {})
    prov = {"package": "sbeh-yield", "version": __version__, "software": versions(), **(provenance or {})}
    if table is not None:
        prov.setdefault("table", table)
    meta[b"sbeh_yield"] = json.dumps(prov, sort_keys=True, default=str).encode()
    meta[b"units"] = json.dumps({f.name: units[f.name] for f in arrow.schema if f.name in units}).encode()
    return pa.Table.from_arrays(arrow.columns, schema=pa.schema(fields, metadata=meta))


def _from_pandas(df: pd.DataFrame) -> pa.Table:
    """``pa.Table.from_pandas`` with tz-aware columns (the clock's ``*_local``) converted here: their
    instants as UTC with the zone in the Arrow type (pyarrow's own path takes ``Series.values``,
    which pandas 3.1 deprecates for them)."""
    zoned = [c for c in df.columns if isinstance(df[c].dtype, pd.DatetimeTZDtype)]
    if not zoned:
        return pa.Table.from_pandas(df, preserve_index=False)
    arrow = pa.Table.from_pandas(df.drop(columns=zoned), preserve_index=False)
    for c in zoned:
        s = df[c]
        values = pa.array(s.dt.tz_convert("UTC").dt.tz_localize(None).to_numpy(),
                          type=pa.timestamp(s.dt.unit, tz=_zone_name(s.dt.tz)))
        arrow = arrow.add_column(list(df.columns).index(c), str(c), values)
    return arrow


def _zone_name(tz) -> str:
    """An Arrow time zone: the IANA name, or ``+HH:MM`` for a fixed offset."""
    import datetime as dt

    if isinstance(tz, dt.timezone):
        minutes = int(tz.utcoffset(None).total_seconds() // 60)
        sign = "+" if minutes >= 0 else "-"
        return f"{sign}{abs(minutes) // 60:02d}:{abs(minutes) % 60:02d}"
    return str(tz)


def write_parquet(df: pd.DataFrame, path: str | Path, units: Mapping[str, str] | None = None,
                  provenance: Mapping[str, object] | None = None, *, table: str | None = None) -> Path:
    """Write ``df`` atomically to ``path`` as Parquet with units and provenance; returns the path."""
    arrow = to_arrow(df, units, provenance, table=table)
    with atomic_path(path) as tmp:
        pq.write_table(arrow, tmp)
    return Path(path)


def read_table(path: str | Path) -> pd.DataFrame:
    """A report as a DataFrame with ``attrs["units"]`` and ``attrs["provenance"]`` (pandas drops field metadata)."""
    df = pd.read_parquet(path)
    df.attrs["units"] = read_units(path)
    df.attrs["provenance"] = read_provenance(path)
    return df


def read_units(path: str | Path) -> dict[str, str]:
    """The ``unit`` metadata of each field of a Parquet file (fields without a unit are left out)."""
    schema = pq.read_schema(path)
    return {f.name: f.metadata[b"unit"].decode() for f in schema if f.metadata and b"unit" in f.metadata}


def read_provenance(path: str | Path) -> dict:
    """The provenance a file was written with."""
    meta = pq.read_schema(path).metadata or {}
    return json.loads(meta.get(b"sbeh_yield", b"{}"))
