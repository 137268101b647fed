"""Design sweeps: the same axles re-harvested by every variant of a design (gear ratio, load, flywheel,
converter, drive), with the share each limit of the rated chain clips, the cost and the delivered
energy per cost.

Each variant harvests exactly the same axle arrivals, so the differences between variants are
the design's alone (``sy.design_sweep``, ``sbeh-yield sweep``; ``notebooks/harvester_design.ipynb``).
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math
import numbers
from pathlib import Path
from typing import TYPE_CHECKING, Iterable, Sequence

from sbeh_yield.errors import InputError
from sbeh_yield.budgets.economics import load_costs
from sbeh_yield.harvest import axles as hv
from sbeh_yield.inputs.design import design_path, load_design
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.io import atomic_path
from sbeh_yield.paths import data_dir

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

#: Design fields that :func:`design_sweep` varies, with their lower bound and whether it is excluded.
SWEEP_FIELDS = {"gear_ratio": (0.0, True), "load_resistance_ohm": (0.0, True),
                "flywheel_inertia_kg_m2": (0.0, False)}
#: The rated chain's limits, as the axle and budget columns name them (clipped_<limit>_j).
LIMITS = ("speed", "voltage", "cutin", "current", "power")


def _values(name: str, given, base: float) -> list[float]:
    """The sweep values of one design field: the base design's if None, else one or several numbers."""
    if given is None:
        return [float(base)]
    vals = [given] if isinstance(given, numbers.Real) else list(given)
    lo, strict = SWEEP_FIELDS[name]
    if not vals:
        raise InputError("no values given", field=name)
    out = []
    for v in vals:
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v) \
                or (v <= lo if strict else v < lo):
            raise InputError(f"values must be finite numbers {'>' if strict else '>='} {lo:g}, got {v!r}", field=name)
        out.append(float(v))
    return out


def _sweep_input(axles) -> tuple["pd.DataFrame", float | None]:
    """The axle table and, for a run/counts result, its simulated duration [s]."""
    frame = getattr(axles, "axles", None)
    if frame is None:
        return axles, None
    prov = getattr(axles, "provenance", {}) or {}
    if "begin_s" in prov and "end_s" in prov:
        return frame, float(prov["end_s"]) - float(prov["begin_s"])
    return frame, None


def design_sweep(axles, base_design: str | None = None, *, gear_ratio: float | Sequence[float] | None = None,
                 load_resistance_ohm: float | Sequence[float] | None = None,
                 flywheel_inertia_kg_m2: float | Sequence[float] | None = None,
                 converter: str | Sequence[str] | None = None,
                 drives: Iterable[str] = ("mmr", "rigid"), duration_s: float | None = None) -> "pd.DataFrame":
    """Re-harvest the same axles with every combination of design parameters and drives.

    Variants are ``dataclasses.replace(base, ...)`` of the base design over the grid
    ``gear_ratio x load_resistance_ohm x flywheel_inertia_kg_m2 x converter x drives`` (a
    parameter left None keeps the base value). Each variant harvests exactly the same axle
    arrivals, so the differences are the design's alone.

    Parameters
    ----------
    axles : DataFrame or result
        Per-axle arrivals (``bump_id``, ``vehicle_id``, ``class_key``, ``time_s`` [s],
        ``speed_mps`` [m/s], ``axle_model``, ``axle_load_kg`` [kg]; ``seed`` and
        ``lane_index`` if present), e.g. a run's or :func:`counts_axles`'s ``axles``; a
        run/counts result gives its ``axles`` and its simulated duration. Harvest columns
        already in the table are ignored.
    base_design : design name or file (default: the axles' own design, their ``design`` column or
        the result's, if it is one; else ``paper-prototype``).
    gear_ratio : gearbox ratio(s) [-] (> 0).
    load_resistance_ohm : external load resistance(s) [ohm] (> 0).
    flywheel_inertia_kg_m2 : flywheel inertia(s) [kg m^2] (>= 0).
    converter : converter key(s) of ``data/converters.toml`` (:func:`with_converter`: its ratings,
        start-up voltage and efficiency, the brake chopper's set point below its maximum voltage).
    drives : subset of ``("mmr", "rigid")``.
    duration_s : simulated time per seed [s] for the per-day figures; default the result's
        period, or the whole days spanned by the axle times.

    Returns
    -------
    DataFrame
        One row per (variant, drive, bump, class): ``variant, drive, gear_ratio,
        load_resistance_ohm, flywheel_inertia_kg_m2, converter, cost_usd, equivalent_mass_kg,
        electrical_damping_ns_per_m, bump_id, class_key, vehicles_per_day, axles_per_day,
        energy_wh_per_day, energy_load_wh_per_day, energy_delivered_wh_per_day,
        clipped_energy_wh_per_day, clipped_<limit>_wh_per_day`` (:data:`LIMITS`),
        ``energy_j_per_vehicle, bottomed_out_share, share`` (the class's share of the variant's
        daily energy at that bump). The total per day of a variant is the sum over classes;
        :func:`rank_variants` ranks the variants by delivered energy per cost.
    """
    import numpy as np
    import pandas as pd


    frame, period = _sweep_input(axles)
    if not isinstance(frame, pd.DataFrame):
        raise InputError(f"expected a DataFrame or a run result, got {type(axles).__name__}", field="axles")
    need = ["bump_id", "vehicle_id", "class_key", "time_s", "speed_mps", "axle_model", "axle_load_kg"]
    missing = [c for c in need if c not in frame.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", field="axles")
    drives = list(drives)
    for d in drives:
        if d not in hv.DRIVES:
            raise InputError(f"unknown drive {d!r} (known: {', '.join(hv.DRIVES)})", field="drives")
    if not drives:
        raise InputError("no drives given", field="drives")
    base = load_design(base_design or _own_design(frame))
    grid = {name: _values(name, given, getattr(base, name)) for name, given in
            (("gear_ratio", gear_ratio), ("load_resistance_ohm", load_resistance_ohm),
             ("flywheel_inertia_kg_m2", flywheel_inertia_kg_m2))}
    converters = _converters(converter)
    units = tuple(c for c in ("seed", "bump_id", "lane_index") if c in frame.columns)
    table = frame[list(units) + [c for c in need if c not in units]].reset_index(drop=True)
    seeds = int(table["seed"].nunique()) if "seed" in table.columns else 1
    if duration_s is None:
        duration_s = period
    if duration_s is None:
        t = table["time_s"].to_numpy(dtype=float)
        duration_s = 86400.0 * (np.floor(t.max() / 86400.0) - np.floor(t.min() / 86400.0) + 1) if len(t) else 86400.0
    if not (math.isfinite(duration_s) and duration_s > 0):
        raise InputError(f"must be > 0, got {duration_s!r}", field="duration_s")
    per_day = 1.0 / (seeds * duration_s / 86400.0)
    vehicle_key = table["vehicle_id"].astype(str)
    if "seed" in table.columns:
        vehicle_key = table["seed"].astype(str) + "/" + vehicle_key
    rows = []
    combos = list(itertools.product(grid["gear_ratio"], grid["load_resistance_ohm"], grid["flywheel_inertia_kg_m2"],
                                    converters))
    for variant, (n, r_load, j_fw, conv) in enumerate(combos):
        design = dataclasses.replace(base, name=f"{base.name}~{variant}", gear_ratio=n, load_resistance_ohm=r_load,
                                     flywheel_inertia_kg_m2=j_fw)
        if conv is not None:
            design = with_converter(design, conv)
        cost = bump_cost_usd(conv)
        for drive in drives:
            out = hv.harvest(table, design, drive, unit_columns=units, source="design_sweep axles")
            out["vehicle_key"] = vehicle_key.to_numpy()
            g = out.groupby(["bump_id", "class_key"], sort=True)
            part = pd.DataFrame({
                "vehicles": g["vehicle_key"].nunique(), "axles": g.size(),
                "energy_j": g["energy_j"].sum(), "energy_load_j": g["energy_load_j"].sum(),
                "clipped_energy_j": g["clipped_energy_j"].sum(),
                **{f"clipped_{k}_j": g[f"clipped_{k}_j"].sum() for k in LIMITS},
                "bottomed_out_share": g["bottomed_out"].mean(),
                "over_rating_share": g["over_rating"].mean(),
            }).reset_index()
            total = part.groupby("bump_id")["energy_j"].transform("sum").to_numpy()
            rows.append(pd.DataFrame({
                "variant": variant, "drive": drive, "gear_ratio": n, "load_resistance_ohm": r_load,
                "flywheel_inertia_kg_m2": j_fw, "converter": conv.key if conv is not None else "",
                "cost_usd": cost, "equivalent_mass_kg": design.equivalent_mass_kg,
                "electrical_damping_ns_per_m": design.electrical_damping_ns_per_m,
                "bump_id": part["bump_id"], "class_key": part["class_key"],
                "vehicles_per_day": part["vehicles"] * per_day, "axles_per_day": part["axles"] * per_day,
                "energy_wh_per_day": part["energy_j"] / 3600.0 * per_day,
                "energy_load_wh_per_day": part["energy_load_j"] / 3600.0 * per_day,
                "energy_delivered_wh_per_day": part["energy_load_j"] / 3600.0 * per_day
                * design.power_electronics_efficiency,
                "clipped_energy_wh_per_day": part["clipped_energy_j"] / 3600.0 * per_day,
                **{f"clipped_{k}_wh_per_day": part[f"clipped_{k}_j"] / 3600.0 * per_day for k in LIMITS},
                "energy_j_per_vehicle": part["energy_j"] / part["vehicles"],
                "bottomed_out_share": part["bottomed_out_share"],
                "over_rating_share": part["over_rating_share"], "axles_total": part["axles"],
                "share": np.divide(part["energy_j"].to_numpy(), total, out=np.zeros(len(part)), where=total > 0),
            }))
    return pd.concat(rows, ignore_index=True)


def _own_design(frame) -> str:
    """The one design the axles were harvested with (their ``design`` column), else the paper's prototype."""
    if "design" in frame.columns:
        names = frame["design"].dropna().unique()
        if len(names) == 1:
            return str(names[0])
        if len(names) > 1:
            raise InputError(f"the axles come from several designs ({', '.join(map(str, names))}): name the base "
                             "design", field="base_design")
    return "paper-prototype"


def _converters(given) -> list:
    """The converter dimension of the grid: [None] (the base design's) or the catalogue entries named."""
    if given is None:
        return [None]
    names = [given] if isinstance(given, str) else list(given)
    if not names:
        raise InputError("no values given", field="converter")
    known = load_converters()
    for name in names:
        if name not in known:
            raise InputError(f"unknown converter {name!r} (known: {', '.join(known)})", field="converter")
    return [known[n] for n in names]


__all__ = ["design_sweep", "rank_variants", "worst_limit", "write_variant_design", "load_converters",
           "converter_names", "with_converter", "bump_cost_usd", "SWEEP_FIELDS", "LIMITS"]


# ----------------------------------------------------------------------------- converters and cost

@dataclasses.dataclass(frozen=True)
class Converter:
    """A charge controller of ``data/converters.toml`` as the rated chain's converter."""

    key: str
    name: str
    max_voltage_v: float
    min_voltage_v: float
    max_current_a: float
    max_power_w: float
    efficiency: float
    price_usd: float


#: The brake chopper's set point below the converter's absolute maximum input voltage (the rule of
#: data/designs/deployed-urban.toml, ratings.clamp_voltage_v).
CLAMP_MARGIN = 0.95
_CONVERTER_KEYS = ("name", "max_voltage_v", "min_voltage_v", "max_current_a", "max_power_w", "efficiency", "price_usd")


def converters_path():

    return data_dir() / "converters.toml"


@functools.lru_cache(maxsize=4)
def load_converters(path: str | None = None) -> dict[str, Converter]:
    """The converter catalogue, validated (every value with a source; errors name file and field)."""

    file = converters_path() if path is None else path
    doc = load_toml(file)
    check_keys(doc, ("description", "converters", "sources"), file=file)
    table, sources = doc.get("converters"), doc.get("sources") or {}
    if not isinstance(table, dict) or not table:
        raise InputError("no [converters.*] tables", file=file, field="converters")
    out = {}
    for key, row in table.items():
        where = f"converters.{key}"
        check_keys(row, _CONVERTER_KEYS, file=file, where=where)
        if not isinstance(row.get("name"), str) or not row["name"].strip():
            raise InputError("missing or empty text", file=file, field=f"{where}.name")
        values = {k: number(row, k, file=file, where=where, positive=(k != "min_voltage_v"), minimum=0.0)
                  for k in _CONVERTER_KEYS if k != "name"}
        if values["efficiency"] > 1.0:
            raise InputError("must be <= 1", file=file, field=f"{where}.efficiency")
        for k in values:
            if not str(sources.get(f"{key}.{k}", "")).strip():
                raise InputError("every value needs a source string", file=file, field=f"sources.{key}.{k}")
        out[key] = Converter(key=key, name=row["name"], **values)
    return out


def converter_names() -> list[str]:
    """Keys of the bundled converters."""
    return list(load_converters())


def with_converter(design, converter: Converter):
    """``design`` with the converter's ratings and efficiency (the chopper's set point CLAMP_MARGIN
    below its maximum input voltage)."""
    return dataclasses.replace(design, converter_max_voltage_v=converter.max_voltage_v,
                               converter_min_voltage_v=converter.min_voltage_v,
                               converter_max_current_a=converter.max_current_a,
                               converter_max_power_w=converter.max_power_w,
                               power_electronics_efficiency=converter.efficiency,
                               clamp_voltage_v=CLAMP_MARGIN * converter.max_voltage_v)


def bump_cost_usd(converter: Converter | None) -> float:
    """Capital cost of one bump [USD]: the harvester and its electronics installed
    (``data/costs.toml``), plus the converter's price when the sweep chooses one."""

    costs = load_costs()
    base = costs["harvester.installed_cost"] + costs["electronics.installed_cost"]
    return base + (converter.price_usd if converter is not None else 0.0)


def rank_variants(table: "pd.DataFrame") -> "pd.DataFrame":
    """Per variant and drive, the mean bump's daily energies, the share the limits clip of the
    generator energy, the share of axles that drive the generator past its speed or current
    rating (``over_rating_share``), the cost and the delivered energy per cost; best first."""
    import numpy as np

    energy = ["energy_wh_per_day", "energy_load_wh_per_day", "energy_delivered_wh_per_day",
              "clipped_energy_wh_per_day", *(f"clipped_{k}_wh_per_day" for k in LIMITS)]
    keys = ["variant", "drive", "gear_ratio", "load_resistance_ohm", "flywheel_inertia_kg_m2", "converter", "cost_usd"]
    t = table.assign(over_axles=table["over_rating_share"] * table["axles_total"])
    per_bump = t.groupby(keys + ["bump_id"], sort=False, dropna=False)[energy + ["over_axles", "axles_total"]].sum()
    out = per_bump.reset_index().groupby(keys, sort=False, dropna=False)[energy + ["over_axles", "axles_total"]].mean()
    out = out.reset_index()
    out["over_rating_share"] = out["over_axles"] / out["axles_total"].where(out["axles_total"] > 0, 1.0)
    out = out.drop(columns=["over_axles", "axles_total"])
    e = out["energy_wh_per_day"].to_numpy()
    out["clipped_share"] = np.divide(out["clipped_energy_wh_per_day"].to_numpy(), e, out=np.zeros(len(out)), where=e > 0)
    out["delivered_wh_per_day_per_kusd"] = out["energy_delivered_wh_per_day"] / (out["cost_usd"] / 1000.0)
    return out.sort_values("delivered_wh_per_day_per_kusd", ascending=False, kind="stable").reset_index(drop=True)


def worst_limit(row) -> str:
    """The limit of the rated chain that clips most in a ranked variant (``none`` if nothing is clipped)."""
    parts = {k: float(row[f"clipped_{k}_wh_per_day"]) for k in LIMITS}
    best = max(parts, key=parts.get)
    return best if parts[best] > 0 else "none"


def write_variant_design(base_design: str, row, path) -> Path:
    """Write the base design file with a ranked variant's values as a new design TOML (atomic)."""

    import tomli_w


    doc = load_toml(design_path(base_design))
    how = "sbeh-yield sweep: the variant with the most delivered energy per cost on the run's axles"
    doc["harvester"]["gear_ratio"] = float(row["gear_ratio"])
    doc["harvester"]["load_resistance_ohm"] = float(row["load_resistance_ohm"])
    doc["harvester"]["flywheel_inertia_kg_m2"] = float(row["flywheel_inertia_kg_m2"])
    sources = doc.setdefault("sources", {})
    for key in ("harvester.gear_ratio", "harvester.load_resistance_ohm", "harvester.flywheel_inertia_kg_m2"):
        sources[key] = how
    if isinstance(row["converter"], str) and row["converter"]:
        conv = load_converters()[row["converter"]]
        ratings = doc.setdefault("ratings", {})
        for key, value in (("converter_max_voltage_v", conv.max_voltage_v), ("converter_min_voltage_v", conv.min_voltage_v),
                           ("converter_max_current_a", conv.max_current_a), ("converter_max_power_w", conv.max_power_w),
                           ("clamp_voltage_v", CLAMP_MARGIN * conv.max_voltage_v)):
            ratings[key] = float(value)
            sources[f"ratings.{key}"] = f"{conv.name} (data/converters.toml); {how}"
        doc["electronics"]["power_electronics_efficiency"] = float(conv.efficiency)
        sources["electronics.power_electronics_efficiency"] = f"{conv.name} (data/converters.toml)"
    doc["description"] = f"{doc.get('description', base_design)} (sweep variant {int(row['variant'])})"
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(tomli_w.dumps(doc))
    load_design(path)   # the written file is a valid design
    return path
