"""A counts run: measured hourly counts -> drawn crossings and axles -> the model chain.

The counts file and the draws are :mod:`sbeh_yield.inputs.counts`; the steps after the axles
are the same :class:`sbeh_yield.chain.ModelChain` a SUMO run uses, so the tables are the same.
"""

from __future__ import annotations

from pathlib import Path

from sbeh_yield import __version__
from sbeh_yield.budgets import energy as budget
from sbeh_yield.budgets.assessment import assess
from sbeh_yield.chain import ModelChain, check_drive
from sbeh_yield.hashing import digest
from sbeh_yield.inputs.counts import counts_axles
from sbeh_yield.inputs.design import design_path, load_design
from sbeh_yield.inputs.validate import check_seed
from sbeh_yield.paths import data_dir
from sbeh_yield.results import CountsResult
from sbeh_yield.output.software import versions

DEFAULT_DESIGN = "paper-prototype"


def config_hash(path: Path, design_file: Path, options: dict) -> str:
    """SHA-256 over the counts file, the design file, the bundled vehicle and device data and the options."""
    files = [path, design_file, data_dir() / "vehicle_classes.toml", data_dir() / "devices.toml",
             *sorted((data_dir() / "vehicles").glob("*.toml"))]
    return digest(files, {**options, "version": __version__})


def harvest_counts(path: str | Path, *, seed: int = 1, design: str | Path | None = None, drive: str = "mmr",
                   crossing_speed_kmh: float | None = None, devices=None, battery=None) -> CountsResult:
    """Counts CSV -> crossings -> per-axle harvest -> hourly/daily/class budgets -> device sizing.

    Parameters
    ----------
    path : counts CSV (format: :mod:`sbeh_yield.inputs.counts`).
    seed : integer seed of the crossing draws and vehicle masses.
    design : design name or path for every bump (default ``paper-prototype``).
    drive : ``"mmr"`` or ``"rigid"``.
    crossing_speed_kmh : the bump's crossing speed [km/h] if the file's speeds are road speeds.
    devices, battery : sizing inputs (default: ``data/devices.toml``).

    Returns
    -------
    CountsResult
        The run's tables with the columns of ``sbeh-yield run``'s reports; the simulated window
        is whole days from day 0, 00:00.
    """
    check_drive(drive)
    path = Path(path)
    seed = check_seed(seed)
    d = load_design(design or DEFAULT_DESIGN)
    counts, crossings, axles = counts_axles(path, seed=seed, crossing_speed_kmh=crossing_speed_kmh)
    bumps = sorted(counts["bump_id"].unique())
    chain = ModelChain({b: d for b in bumps}, drive, devices=devices, battery=battery)
    begin, end = 0.0, (int(counts["day"].max()) + 1) * 86400.0
    tables = chain.run(axles, None, begin_s=begin, end_s=end, seed=seed, source=str(path))
    crossings.insert(0, "seed", seed)
    assessed, notes = assess(tables["axles"], tables["hourly"], tables["daily"], begin_s=begin, end_s=end,
                             drive=drive, designs={d.name: d}, devices=devices, battery=battery)
    options = {"seed": seed, "design": d.name, "drive": drive, "crossing_speed_kmh": crossing_speed_kmh}
    provenance = {"counts_file": str(path), "seeds": [seed], "design": [d.name], "drive": drive,
                  "crossing_speed_kmh": crossing_speed_kmh, "begin_s": begin, "end_s": end,
                  "config_hash": config_hash(path, design_path(design or DEFAULT_DESIGN), options),
                  "assessment_notes": notes, "software": versions()}
    return CountsResult(source=path, seeds=(seed,), drive=drive, design=d, counts=counts, crossings=crossings,
                        summary=budget.seed_summary(tables["daily"]), provenance=provenance,
                        **{k: tables[k] for k in ("axles", "hourly", "daily", "classes", "sizing", "soc")}, **assessed)


__all__ = ["harvest_counts", "config_hash", "CountsResult"]
