"""The store of finished units: one folder per unit key with its Parquet partitions and manifest.

``<store>/<key>/`` holds ``crossings, axles, hourly, daily, classes, sizing, soc, losses .parquet`` and
``manifest.json`` (unit, input file hashes, provenance, run statistics). It is written into a
temporary folder beside it and renamed into place, so a folder exists only complete; a study
started again runs only the units whose folder is missing (:func:`pending`).
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Iterable

import pandas as pd

from sbeh_yield import columns
from sbeh_yield.batch.units import Unit
from sbeh_yield.io import share_mode
from sbeh_yield.output.parquet import write_parquet
from sbeh_yield.folders import recover

#: The tables of one unit, each a Parquet file in its store folder.
PARTS = columns.UNIT_PARTS
MANIFEST = "manifest.json"


class UnitStore:
    """One folder per finished unit under ``root``, each complete or absent."""

    def __init__(self, root: str | Path):
        self.root = Path(root)

    def clean(self) -> None:
        """Remove the ``.part`` folders that runs no longer alive left behind (unit folders and
        the kept traffic tables, ``traffic/``)."""

        recover(self.root)
        recover(self.root / "traffic")

    def folder(self, key: str) -> Path:
        return self.root / key

    def complete(self, key: str) -> bool:
        return (self.folder(key) / MANIFEST).is_file()

    def write(self, unit: Unit, frames: dict[str, pd.DataFrame], manifest: dict) -> Path:
        """Write a unit's tables and manifest into a temporary folder, then rename it into place."""
        self.root.mkdir(parents=True, exist_ok=True)
        final = self.folder(unit.key)
        tmp = Path(tempfile.mkdtemp(prefix=f".{unit.key[:16]}.{os.getpid()}.", suffix=".part", dir=self.root))
        try:
            prov = {"unit_key": unit.key, "scenario_dir": unit.scenario_dir, "seed": unit.seed,
                    "day_type": unit.day_type, "design": unit.design, "drive": unit.drive,
                    "begin_s": unit.begin_s, "end_s": unit.end_s}
            for name in PARTS:
                write_parquet(frames[name], tmp / f"{name}.parquet", provenance=prov, table=name)
            (tmp / MANIFEST).write_text(json.dumps(manifest, indent=1, sort_keys=True, default=str))
            share_mode(tmp, folder=True)  # mkdtemp's 0700 -> what the umask gives a folder
            try:
                os.rename(tmp, final)
            except OSError:  # already there (another run finished it first): keep that one
                if not self.complete(unit.key):
                    raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        return final

    def read(self, key: str, part: str) -> pd.DataFrame:
        return pd.read_parquet(self.folder(key) / f"{part}.parquet")

    def manifest(self, key: str) -> dict:
        return json.loads((self.folder(key) / MANIFEST).read_text())


def pending(units: Iterable[Unit], store: UnitStore) -> list[Unit]:
    """The units without a complete folder in ``store``."""
    return [u for u in units if not store.complete(u.key)]


__all__ = ["UnitStore", "pending", "PARTS", "MANIFEST"]
