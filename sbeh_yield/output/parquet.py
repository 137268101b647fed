"""Reports: Parquet files with units in field metadata and provenance in file metadata; atomic writes."""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Mapping

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from sbeh_yield import __version__, columns
from sbeh_yield.software import versions


def current_umask() -> int:
    """The process's file-mode creation mask, read without changing it where Linux shows it
    (``/proc/self/status``, thread-safe), else by setting and restoring it."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # pragma: no cover - not Linux
    os.umask(mask)
    return mask


def share_mode(path: str | Path, *, folder: bool = False) -> None:
    """Give ``path`` the mode a plain ``open``/``mkdir`` would (``0o666``/``0o777`` less the umask:
    0644/0755 under umask 022), not the 0600/0700 of :mod:`tempfile`, so a shared project folder
    can read what the product wrote."""
    os.chmod(path, (0o777 if folder else 0o666) & ~current_umask())


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it into place only if the block succeeds,
    with the mode the umask gives a new file (:func:`share_mode`).

    The temporary name carries the writer's pid, so a later run can tell a dead run's leftover
    (:func:`sbeh_yield.output.reports.recover`) from a live one's.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".part", dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        if tmp_path.is_file():  # a writer may replace the file (its own mode): set it last
            share_mode(tmp_path)
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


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
    arrow = pa.Table.from_pandas(df, preserve_index=False)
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
