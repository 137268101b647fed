"""Units of work: one (scenario, seed, day type, design, drive, period) each, keyed by content.

A unit's **key** is a SHA-256 over everything its result depends on: the bytes of every input
file (network, the day type's routes, additionals, SUMO configuration, bumps, designs, vehicle
data, devices), the digest of the prepared network and route files SUMO runs on (verified cache
entries, :mod:`sbeh_yield.cache`), the scenario settings, the unit's own values, the
package version, the SUMO release and the package's source code. The same key means the same
result; a worker that ran on other prepared files than its key names is an error
(:func:`sbeh_yield.batch.engine.execute`).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Iterable

from sbeh_yield import __version__
from sbeh_yield.hashing import code_digest, file_digest, sumo_release, text_digest
from sbeh_yield.inputs.daytypes import input_files
from sbeh_yield.inputs.design import design_path
from sbeh_yield.inputs.validate import check_seed
from sbeh_yield.paths import data_dir
from sbeh_yield.traffic import netprep

#: Bump when a unit's result changes for reasons the key does not see.
STORE_VERSION = "1"


@dataclass(frozen=True)
class Unit:
    """One unit of work. ``design`` None: each bump's own design; times on the simulation clock [s]."""

    scenario_dir: str
    seed: int
    day_type: str
    design: str | None
    drive: str
    begin_s: float
    end_s: float
    key: str = ""
    #: :attr:`sbeh_yield.traffic.netprep.Prepared.digest` of the day type's prepared files.
    prepared: str = ""

    def label(self) -> str:
        design = "" if self.design is None else f" {Path(self.design).stem}"
        return f"seed {self.seed} {self.day_type}{design} {self.drive}"


def unit_inputs(unit: Unit, scenario, day_type) -> dict[str, str]:
    """``{file path: sha256}`` of every file the unit reads."""

    names = {unit.design} if unit.design is not None else set(scenario.bumps["design"])
    files = [*input_files(scenario, day_type), *sorted(design_path(n) for n in names),
             *sorted((data_dir() / "vehicles").glob("*.toml")),
             data_dir() / "vehicle_classes.toml", data_dir() / "devices.toml"]
    return {str(Path(p).resolve()): file_digest(p) for p in files}


def scenario_settings(scenario) -> dict:
    """The scenario's parsed settings a unit's result depends on beside its files (hashed apart)
    and its own values: the name, the configured period and how bumps reshape the network."""
    return {"name": scenario.name, "begin_s": scenario.begin_s, "end_s": scenario.end_s,
            "bumps": asdict(scenario.settings)}


def unit_key(unit: Unit, scenario, day_type) -> str:
    """Content hash of a unit: input file bytes, settings, the unit's values, versions, code."""
    settings = scenario_settings(scenario)
    values = {k: v for k, v in asdict(unit).items() if k not in ("key", "scenario_dir")}
    if unit.design is not None:
        values["design"] = Path(unit.design).stem
    spec = {"unit": values, "day_type": day_type.spec(), "scenario": settings, "store": STORE_VERSION,
            "version": __version__, "sumo": sumo_release(), "code": code_digest()}
    files = sorted((Path(p).name, d) for p, d in unit_inputs(unit, scenario, day_type).items())
    return text_digest(json.dumps(spec, sort_keys=True, default=str)
                       + "".join(f"\0{name}\0{d}" for name, d in files))


def prepared_digest(scenario, day_type) -> str:
    """Digest of the prepared (bump-split) network and route files a day type runs on."""
    import dataclasses


    sc = scenario if day_type.route_files is None else dataclasses.replace(
        scenario, route_files=day_type.route_files)
    return netprep.prepare(sc).digest


def plan_units(scenario, day_types: Iterable, seeds: Iterable[int], designs: Iterable[str | None],
               drive: str, begin_s: float, end_s: float) -> list[Unit]:
    """Every unit of a batch, keyed, in (design, day type, seed) order (a repeated one once)."""

    out: dict[str, Unit] = {}
    day_types = list(day_types)
    prepared = {dt.name: prepared_digest(scenario, dt) for dt in day_types}
    for design in designs:
        for dt in day_types:
            for seed in seeds:
                u = Unit(str(Path(scenario.dir).resolve()), check_seed(seed, "seeds"), dt.name, design,
                         drive, float(begin_s), float(end_s), prepared=prepared[dt.name])
                u = replace(u, key=unit_key(u, scenario, dt))
                out.setdefault(u.key, u)
    return list(out.values())



__all__ = ["Unit", "unit_inputs", "unit_key", "scenario_settings", "plan_units", "prepared_digest", "STORE_VERSION"]
