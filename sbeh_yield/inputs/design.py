"""Harvester designs: loading from ``data/designs``, validation, and the derived quantities.

The derived cover-side parameters follow the paper (Todaria et al. 2015):
equivalent mass eq. (4), electrical damping eq. (5), mechanical damping from a damping ratio.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield import bounds

_SECTIONS = {
    "cover": ("mass_kg", "spring_stiffness_n_per_m", "preload_n", "stroke_m"),
    "profile": ("shape", "ramp_length_m", "top_length_m", "height_m"),
    "harvester": ("pinion_radius_m", "gear_ratio", "pinion_inertia_kg_m2", "coupling_inertia_kg_m2",
                  "generator_inertia_kg_m2", "flywheel_inertia_kg_m2", "flywheel_speed_ratio",
                  "torque_constant_nm_per_a", "voltage_constant_v_s_per_rad", "internal_resistance_ohm",
                  "load_resistance_ohm", "mechanical_damping_ratio"),
    "electronics": ("power_electronics_efficiency",),
    "ratings": ("generator_max_speed_rpm", "generator_max_current_a", "converter_max_voltage_v",
                "converter_min_voltage_v", "converter_max_current_a", "converter_max_power_w", "clamp_voltage_v"),
}
#: Sections a design may leave out (their fields keep the Design's defaults): no [ratings] is the
#: paper's bench, the generator on a plain load resistor.
_OPTIONAL_SECTIONS = ("ratings",)
#: Keys a present section may leave out: the generator's current rating (then none is checked),
#: the converter's start-up voltage (then it converts from 0 V) and the brake chopper's set point
#: (then the converter's maximum input voltage).
_OPTIONAL_KEYS = ("generator_max_current_a", "converter_min_voltage_v", "clamp_voltage_v")
_NONNEGATIVE_RATINGS = ("converter_min_voltage_v",)
_NONNEGATIVE = {"preload_n", "top_length_m", "pinion_inertia_kg_m2", "coupling_inertia_kg_m2",
                "flywheel_inertia_kg_m2", "internal_resistance_ohm", "mechanical_damping_ratio"}
PROFILE_SHAPES = ("trapezoid",)


@dataclass(frozen=True)
class Design:
    """A speed-bump harvester design, SI units, as written in its file plus derived terms."""

    name: str
    cover_mass_kg: float
    spring_stiffness_n_per_m: float
    preload_n: float
    stroke_m: float
    ramp_length_m: float
    top_length_m: float
    height_m: float
    pinion_radius_m: float
    gear_ratio: float
    pinion_inertia_kg_m2: float
    coupling_inertia_kg_m2: float
    generator_inertia_kg_m2: float
    flywheel_inertia_kg_m2: float
    flywheel_speed_ratio: float
    torque_constant_nm_per_a: float
    voltage_constant_v_s_per_rad: float
    internal_resistance_ohm: float
    load_resistance_ohm: float
    mechanical_damping_ratio: float
    power_electronics_efficiency: float
    profile_shape: str = "trapezoid"
    # the rated chain (docs/physics.md, Rated chain); infinity: no limit
    generator_max_speed_rpm: float = math.inf
    generator_max_current_a: float = math.inf
    converter_max_voltage_v: float = math.inf
    converter_min_voltage_v: float = 0.0
    converter_max_current_a: float = math.inf
    converter_max_power_w: float = math.inf
    clamp_voltage_v: float = math.inf
    #: Other readings of the design's sources (``[alternatives]``: (field, value) pairs), the
    #: model-form alternatives of the uncertainty budget (budgets/exceedance.py).
    alternatives: tuple = ()

    @property
    def rated(self) -> bool:
        """Whether the generator feeds a rated converter (else a plain load resistor, the paper's bench)."""
        return self.converter_min_voltage_v > 0.0 or any(
            math.isfinite(v) for v in (self.generator_max_speed_rpm, self.converter_max_voltage_v,
                                       self.converter_max_current_a, self.converter_max_power_w))

    @property
    def bus_clamp_v(self) -> float:
        """Voltage [V] at which the brake chopper holds the DC bus: its set point, else the
        converter's maximum input voltage."""
        return self.clamp_voltage_v if math.isfinite(self.clamp_voltage_v) else self.converter_max_voltage_v

    @property
    def equivalent_mass_kg(self) -> float:
        """Rotating inertia referred to the cover [kg], paper eq. (4) plus an optional flywheel."""
        j = (self.pinion_inertia_kg_m2 + self.coupling_inertia_kg_m2
             + self.gear_ratio ** 2 * self.generator_inertia_kg_m2
             + self.flywheel_speed_ratio ** 2 * self.flywheel_inertia_kg_m2)
        return j / self.pinion_radius_m ** 2

    @property
    def electrical_damping_ns_per_m(self) -> float:
        """C_e [N s/m], paper eq. (5)."""
        return (self.torque_constant_nm_per_a * self.voltage_constant_v_s_per_rad * self.gear_ratio ** 2
                / ((self.internal_resistance_ohm + self.load_resistance_ohm) * self.pinion_radius_m ** 2))

    @property
    def mechanical_damping_ns_per_m(self) -> float:
        """C_m = 2 zeta sqrt(K_b (M_b + M_e)) [N s/m] (paper Sec. 3.1, 10 % damping ratio)."""
        return 2.0 * self.mechanical_damping_ratio * math.sqrt(
            self.spring_stiffness_n_per_m * (self.cover_mass_kg + self.equivalent_mass_kg))

    @property
    def load_share(self) -> float:
        """Share of the electrical energy delivered to the external load, R_e / (R_i + R_e)."""
        return self.load_resistance_ohm / (self.internal_resistance_ohm + self.load_resistance_ohm)

    @property
    def current_per_speed_a_s_per_m(self) -> float:
        """Generator current per cover-referred generator speed [A s/m]: K_g n / (r (R_i + R_e))."""
        return (self.voltage_constant_v_s_per_rad * self.gear_ratio
                / (self.pinion_radius_m * (self.internal_resistance_ohm + self.load_resistance_ohm)))

    @property
    def rated_speed_mps(self) -> float:
        """Generator speed referred to the cover [m/s] at the generator's maximum shaft speed."""
        return self.generator_max_speed_rpm * 2.0 * math.pi / 60.0 * self.pinion_radius_m / self.gear_ratio

    @property
    def voltage_limit_speed_mps(self) -> float:
        """Generator speed referred to the cover [m/s] at which the bus voltage on the load line
        (``R_e I``) reaches the clamp's set point :attr:`bus_clamp_v`."""
        return self.bus_clamp_v / (self.load_resistance_ohm * self.current_per_speed_a_s_per_m)

    @property
    def cut_in_speed_mps(self) -> float:
        """Generator speed referred to the cover [m/s] below which the bus voltage on the load line is
        under the converter's start-up voltage (it converts nothing there)."""
        return self.converter_min_voltage_v / (self.load_resistance_ohm * self.current_per_speed_a_s_per_m)

    @property
    def brake_speed_mps(self) -> float:
        """Generator speed referred to the cover [m/s] above which the brake chopper holds the bus:
        the first of the generator's speed limit and the clamp voltage (infinite: none)."""
        return min(self.rated_speed_mps, self.voltage_limit_speed_mps)

    @property
    def brake_limit(self) -> str | None:
        """Which limit sets the clamp: ``"voltage"`` (the converter's input), ``"speed"`` (the
        generator's shaft) or None (no clamp)."""
        if not math.isfinite(self.brake_speed_mps):
            return None
        return "speed" if self.rated_speed_mps < self.voltage_limit_speed_mps else "voltage"

    @property
    def held_bus_voltage_v(self) -> float:
        """Voltage [V] at which the brake chopper holds the bus: the load line's at the clamp's speed
        (the clamp's set point, or lower when the generator's speed limit comes first)."""
        return self.load_resistance_ohm * self.current_per_speed_a_s_per_m * self.brake_speed_mps

    @property
    def clamp_damping_ns_per_m(self) -> float:
        """Electrical damping while the bus is clamped [N s/m]: ``K_t K_g n^2 / (R_i r^2)`` (the
        current above the load line flows through the winding alone; infinite for ``R_i = 0``)."""
        if self.internal_resistance_ohm <= 0.0:
            return math.inf
        return (self.torque_constant_nm_per_a * self.voltage_constant_v_s_per_rad * self.gear_ratio ** 2
                / (self.internal_resistance_ohm * self.pinion_radius_m ** 2))

    @property
    def current_limit_speed_generator_mps(self) -> float:
        """Generator speed referred to the cover [m/s] at which the current on the load line reaches
        the generator's own rating (a flag only: nothing in the chain limits it)."""
        return self.generator_max_current_a / self.current_per_speed_a_s_per_m

    def generator_current_a(self, speed_mps):
        """Generator current [A] at generator speed ``speed_mps`` referred to the cover (array or
        float): on the load line below the clamp, ``(E - V_clamp) / R_i`` above it."""
        g = np.asarray(speed_mps, dtype=float)
        line = self.current_per_speed_a_s_per_m * g
        wb = self.brake_speed_mps
        if not math.isfinite(wb):
            return line
        emf_per_speed = self.voltage_constant_v_s_per_rad * self.gear_ratio / self.pinion_radius_m
        held_v = self.load_resistance_ohm * self.current_per_speed_a_s_per_m * wb
        clamped = (emf_per_speed * g - held_v) / self.internal_resistance_ohm
        return np.where(g > wb, clamped, line)

    @property
    def current_limit_speed_mps(self) -> float:
        """Generator speed referred to the cover [m/s] at which the current reaches the converter's maximum."""
        return self.converter_max_current_a / self.current_per_speed_a_s_per_m

    @property
    def bump_length_m(self) -> float:
        """Length of the cover along the road, L = 2 l1 + l2 [m]."""
        return 2.0 * self.ramp_length_m + self.top_length_m

    @property
    def natural_frequency_hz(self) -> float:
        """Cover natural frequency with the harvester engaged, paper eq. (1) [Hz]."""
        return math.sqrt(self.spring_stiffness_n_per_m / (self.cover_mass_kg + self.equivalent_mass_kg)) / (2 * math.pi)


def design_path(name_or_path: str | Path) -> Path:
    """A design name (``data/designs/<name>.toml``) or a path to a design file."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return path
    return data_dir() / "designs" / f"{name_or_path}.toml"


def available_designs() -> list[str]:
    """Names of the bundled designs."""
    return sorted(p.stem for p in (data_dir() / "designs").glob("*.toml"))


def load_design(name_or_path: str | Path = "paper-prototype") -> Design:
    """Load and validate a design; any bad value is an :class:`InputError` naming file and field."""
    path = design_path(name_or_path)
    if not path.exists():
        known = ", ".join(available_designs())
        raise InputError(f"no such design (bundled: {known})", file=path)
    raw = load_toml(path)
    check_keys(raw, ["description", "sources", "discrepancies", "alternatives", *_SECTIONS], file=path)
    values: dict[str, float | str] = {}
    for section, keys in _SECTIONS.items():
        table = raw.get(section)
        if section in _OPTIONAL_SECTIONS and table is None:
            continue   # no [ratings]: no limits (the Design's defaults, infinity)
        if not isinstance(table, dict):
            raise InputError("missing section", file=path, field=section)
        check_keys(table, keys, file=path, where=section)
        for key in keys:
            if key in _OPTIONAL_KEYS and key not in table:
                continue
            if key == "shape":
                shape = table.get("shape", "trapezoid")
                if shape not in PROFILE_SHAPES:
                    raise InputError(f"unknown profile shape {shape!r} (known: {', '.join(PROFILE_SHAPES)})",
                                     file=path, field="profile.shape")
                values["profile_shape"] = shape
                continue
            nonneg = key in _NONNEGATIVE or key in _NONNEGATIVE_RATINGS
            field = "cover_mass_kg" if (section, key) == ("cover", "mass_kg") else key
            values[field] = number(table, key, file=path, where=section,
                                 minimum=0.0 if nonneg else None, positive=not nonneg)
    values["alternatives"] = _alternatives(raw, path)
    design = Design(name=path.stem, **values)
    _check_consistency(design, path)

    bounds.check_design(design, raw, path)  # plausible ranges and the kernel's work cap
    return design


def _field_name(section: str, key: str) -> str:
    """The Design field of a file's ``section.key``."""
    return "cover_mass_kg" if (section, key) == ("cover", "mass_kg") else key


def _alternatives(raw: dict, path: Path) -> tuple:
    """``[alternatives]``: ``"section.key" = value`` pairs, each a numeric field of the design with a
    source (``sources."alternatives.section.key"``), as (Design field, value) pairs."""
    table = raw.get("alternatives")
    if table is None:
        return ()
    if not isinstance(table, dict):
        raise InputError("expected a table", file=path, field="alternatives")
    out = []
    sources = raw.get("sources") or {}
    for name, value in table.items():
        section, _, key = name.partition(".")
        if key not in _SECTIONS.get(section, ()) or key == "shape":
            raise InputError("not a numeric design field (write section.key, e.g. cover.preload_n)", file=path,
                             field=f"alternatives.{name}")
        v = number(table, name, file=path, where="alternatives", minimum=0.0)
        if not str(sources.get(f"alternatives.{name}", "")).strip():
            raise InputError("every alternative reading needs a source string", file=path,
                             field=f"sources.alternatives.{name}")

        if name in bounds.BOUNDS:
            bounds.check(name, v, file=path, field=f"alternatives.{name}")
        out.append((_field_name(section, key), v))
    return tuple(out)


def _check_consistency(d: Design, path: Path) -> None:
    if d.power_electronics_efficiency > 1.0:
        raise InputError("must be <= 1", file=path, field="electronics.power_electronics_efficiency")
    if d.stroke_m > d.height_m:
        raise InputError(f"stroke {d.stroke_m:g} m exceeds the cover height {d.height_m:g} m",
                         file=path, field="cover.stroke_m")
    if math.isfinite(d.clamp_voltage_v) and not d.clamp_voltage_v <= d.converter_max_voltage_v:
        raise InputError(f"clamp voltage {d.clamp_voltage_v:g} V is above the converter's absolute maximum input "
                         f"voltage {d.converter_max_voltage_v:g} V (ratings.converter_max_voltage_v)",
                         file=path, field="ratings.clamp_voltage_v")
    if d.converter_min_voltage_v > 0.0 and not d.converter_min_voltage_v < d.held_bus_voltage_v:
        raise InputError(f"the converter's start-up voltage {d.converter_min_voltage_v:g} V is not below the voltage "
                         f"{d.held_bus_voltage_v:.4g} V at which the brake chopper holds the bus: it would never convert",
                         file=path, field="ratings.converter_min_voltage_v")
    if d.rated and not math.isfinite(d.converter_max_voltage_v):
        raise InputError("a rated chain needs the converter's maximum input voltage (the brake chopper's limit)",
                         file=path, field="ratings.converter_max_voltage_v")
    if math.isfinite(d.brake_speed_mps) and d.internal_resistance_ohm <= 0.0:
        raise InputError("must be > 0 with a rated chain: the clamped bus drives the current through the "
                         "winding resistance alone", file=path, field="harvester.internal_resistance_ohm")
