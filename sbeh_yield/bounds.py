"""Physical plausibility: a range and a source for every physical input, and checks of the results.

Inputs
------
:data:`BOUNDS` holds one :class:`Bound` per physical input (design TOML fields, axle models,
vehicle classes, vType ``sbeh.*`` params, scenario periods, bump crossing speeds, counts):
the **error** range (outside it the value cannot be meant: :class:`InputError` naming the
file, the field, the value and the range) and optionally a narrower **warning** range
(outside it the value is possible but unusual: one :class:`PlausibilityWarning` line; silence
it with ``SBEH_YIELD_QUIET_BOUNDS=<key>[,<key>...]`` or ``=all``, or with a ``warnings`` filter
on :class:`PlausibilityWarning`). Each bound cites where its numbers come from.

Results
-------
:func:`check_axle_results` (and :func:`check_budget_results` for the hourly, daily and class
budgets) is the model chain's last look at a per-axle harvest table before
anything is written: an axle harvesting more than its tire work plus the energy stored at its
start, a vehicle whose tire work exceeds ``m g stroke`` plus all its kinetic energy, or a body
acceleration no vehicle survives is a **defect** of the model (:class:`ResultDefect`, not an
input error), listing the offending rows.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd  # the result checks take DataFrames; the input bounds load no pandas (the CLI's parser)

from sbeh_yield.errors import InputError

GRAVITY_MPS2 = 9.80665
#: Environment variable naming warning bounds to keep quiet (comma-separated keys, or ``all``).
QUIET_ENV = "SBEH_YIELD_QUIET_BOUNDS"

MIN_SPEED_MPS = 0.3
"""Speeds below this (a crawl, ~1 km/h, or a stop on the bump) are simulated at this speed [m/s]
(the kernel's floor: the harvest and the counts both apply it)."""


class PlausibilityWarning(UserWarning):
    """A physical input outside its usual range (but inside what is possible)."""


class ResultDefect(RuntimeError):
    """A result that breaks physics: a defect of the model or the code, not of the input.

    ``rows`` holds the offending rows of the checked table.
    """

    def __init__(self, message: str, rows: pd.DataFrame | None = None):
        if rows is None:
            import pandas as pd

            rows = pd.DataFrame()
        self.rows = rows
        super().__init__(message)


@dataclass(frozen=True)
class Bound:
    """Plausible range of one input: ``[low, high]`` (outside: error), ``[warn_low, warn_high]``
    (outside: a warning), in ``unit``, with the ``source`` of the numbers."""

    key: str
    low: float
    high: float
    unit: str
    source: str
    warn_low: float | None = None
    warn_high: float | None = None
    low_open: bool = False  # the low end itself is outside (an efficiency of 0, a life of 0 years)

    def describe(self) -> str:
        return f"{'(' if self.low_open else '['}{self.low:g}, {self.high:g}] {self.shown_unit}".rstrip()

    @property
    def shown_unit(self) -> str:
        return "" if self.unit == "1" else self.unit


_PAPER = "Todaria et al. 2015 (shared/paper)"
_B = Bound
BOUNDS: dict[str, Bound] = {b.key: b for b in (
    # --- harvester designs (data/designs/*.toml) ---------------------------------------------
    _B("cover.mass_kg", 5.0, 2000.0, "kg", f"{_PAPER} Table 1: Mb = 150 kg; a steel road plate 0.5 m x 4 m x 25 mm is ~400 kg", warn_low=20.0, warn_high=800.0),
    _B("cover.spring_stiffness_n_per_m", 1e3, 1e7, "N/m", f"{_PAPER} Table 1: Kb = 130 kN/m; Sec. 2.2: four 742 lb/in springs = 520 kN/m", warn_low=1e4, warn_high=3e6),
    _B("cover.preload_n", 0.0, 5e4, "N", f"{_PAPER} Sec. 2.2: 297 lbf = 1321 N; 5e4 N exceeds the static load of a 9 t axle's two wheels", warn_high=2e4),
    _B("cover.stroke_m", 0.002, 0.15, "m", f"{_PAPER} Sec. 2.2: 2 in = 0.0508 m; a stroke above a speed bump's height (<= 0.15 m) is not a cover"),
    _B("profile.ramp_length_m", 0.02, 3.0, "m", f"{_PAPER} Sec. 3.1: l1 = 4.33 in = 0.11 m; ITE speed humps are 12 ft = 3.7 m long in all (ramps <= ~1.8 m)", warn_high=2.0),
    _B("profile.top_length_m", 0.0, 7.0, "m", f"{_PAPER} Sec. 3.1: l2 = 5 in = 0.127 m; ITE speed tables: 10 ft (3 m) flat top, 22 ft (6.7 m) long in all", warn_high=3.5),
    _B("profile.height_m", 0.01, 0.15, "m", f"{_PAPER} Sec. 2.2: h = 3.5 in = 0.0889 m; ITE speed humps 3-4 in (0.076-0.10 m), parking-lot speed bumps 3-6 in (to 0.15 m)", warn_low=0.025, warn_high=0.12),
    _B("harvester.pinion_radius_m", 0.003, 0.3, "m", f"{_PAPER} Table 1: R = 0.0254 m", warn_low=0.005, warn_high=0.1),
    _B("harvester.gear_ratio", 1.0, 1000.0, "1", f"{_PAPER} Table 1: n = 50", warn_high=300.0),
    _B("harvester.pinion_inertia_kg_m2", 0.0, 1.0, "kg m^2", "solid steel disc 0.5 m r^2: r = 0.1 m, 50 mm face is 0.06 kg m^2 (data/designs/paper-prototype.toml: 2.05e-4)"),
    _B("harvester.coupling_inertia_kg_m2", 0.0, 1.0, "kg m^2", "as pinion_inertia_kg_m2 (paper-prototype: 2.5e-5)"),
    _B("harvester.generator_inertia_kg_m2", 1e-8, 0.5, "kg m^2", "rotors of 0.1-10 kW machines are 1e-5 to 1e-2 kg m^2 (maker data); paper-prototype 1.6e-4 reproduces Table 1's Me = 620 kg", warn_high=0.05),
    _B("harvester.flywheel_inertia_kg_m2", 0.0, 10.0, "kg m^2", f"{_PAPER} Sec. 2.1: optional flywheel; 10 kg m^2 is a 0.6 m, 150 kg steel disc", warn_high=1.0),
    _B("harvester.flywheel_speed_ratio", 0.01, 1000.0, "1", "assumption of data/designs/paper-prototype.toml: the generator shaft, n = 50"),
    _B("harvester.torque_constant_nm_per_a", 1e-4, 20.0, "N m/A", "DC machines of 10 W-10 kW: 0.005-2 N m/A (maker data); paper-prototype 0.034 (from Table 1 Ce via eq. 5)", warn_low=1e-3, warn_high=5.0),
    _B("harvester.voltage_constant_v_s_per_rad", 1e-4, 20.0, "V s/rad", "equal to the torque constant in SI units for a DC machine", warn_low=1e-3, warn_high=5.0),
    _B("harvester.internal_resistance_ohm", 0.0, 1e3, "ohm", "winding resistance of 10 W-10 kW machines 0.01-50 ohm (maker data); paper-prototype 1 ohm", warn_high=100.0),
    _B("harvester.load_resistance_ohm", 1e-3, 1e6, "ohm", f"{_PAPER} Sec. 3.3: 10.5 ohm", warn_low=0.1, warn_high=1e4),
    _B("harvester.mechanical_damping_ratio", 0.0, 2.0, "1", f"{_PAPER} Sec. 3.1: 10 % structural damping; machine structures 0.01-0.2; above 1 the cover is overdamped, above 2 the kernel's fastest mode explodes (1e6 took 175 s for 18 axles)", warn_high=0.5),
    _B("electronics.power_electronics_efficiency", 0.05, 1.0, "1", "rectifier + buck-boost charge controllers 85-98 % (small-wind/PV charge controller datasheets)", warn_low=0.5),
    # --- ratings of the generator and its converter ([ratings], docs/physics.md, Rated chain) -------
    _B("ratings.generator_max_speed_rpm", 100.0, 2e5, "rpm", "maxon EC 45 flat 50 W: 10,000 rpm (data/designs/paper-prototype.toml); small PM generators 1,000-6,000 rpm, high-speed micro machines to ~1e5 rpm", warn_low=500.0, warn_high=6e4),
    _B("ratings.converter_max_voltage_v", 1.0, 2000.0, "V", "Victron SmartSolar MPPT 75/15: 75 V input; small-wind and PV charge controllers 50-250 V, string inverters 600-1500 V", warn_low=5.0, warn_high=1500.0),
    _B("ratings.converter_max_current_a", 0.01, 2000.0, "A", "Victron SmartSolar MPPT 75/15: 15 A; charge controllers 5-100 A", warn_low=0.1, warn_high=200.0),
    _B("ratings.converter_max_power_w", 0.1, 1e6, "W", "Victron SmartSolar MPPT 75/15: 440 W on 24 V; charge controllers 50 W-5 kW", warn_low=1.0, warn_high=1e5),
    _B("ratings.generator_max_current_a", 0.01, 5000.0, "A", "rated currents of 10 W-10 kW machines 0.5-200 A (maker data; maxon RE 65: 6.8 A nominal, 131 A stall); a flag only", warn_low=0.1, warn_high=1000.0),
    _B("ratings.converter_min_voltage_v", 0.0, 500.0, "V", "a buck charge controller starts above the battery voltage: Victron SmartSolar 100/30-100/50 'PV voltage must exceed Vbat + 5V for the controller to start' (product manual, Specifications, note 1b); 0: a converter that boosts from any voltage", warn_high=100.0),
    _B("ratings.clamp_voltage_v", 1.0, 2000.0, "V", "the brake chopper's set point, at most the converter's absolute maximum input (e.g. 145 V on a TriStar MPPT 150 V: Morningstar wind-mode note); shunt regulators of servo drives 24-800 V (Elmo application note)", warn_low=5.0, warn_high=1500.0),
    _B("design.fastest_rate_per_s", 0.0, 2e4, "1/s", "kernel work cap: the RK4 step is 0.3 / fastest rate (harvest/kernel.py); the prototype's cover is 29 1/s, a car axle 84 1/s; 2e4 1/s bounds a 0.5 s crossing to ~3e4 steps"),
    # --- axle models (data/vehicles/*.toml: the quarter car doubled for an axle) -------------
    _B("axle.sprung_mass_kg", 20.0, 20000.0, "kg", "DESIGN.md: 300 kg car / 2500 kg bus per corner (x2 per axle); a motorcycle wheel ~100 kg; 20,000 lb = 9.1 t US single-axle limit (23 CFR 658.17)", warn_high=12000.0),
    _B("axle.unsprung_mass_kg", 3.0, 3000.0, "kg", "DESIGN.md: 60 kg car / 320 kg bus per corner; truck axles 550-1200 kg (VBI_DC_v2019, see data/vehicles/truck-*.toml)", warn_high=1500.0),
    _B("axle.suspension_stiffness_n_per_m", 2e3, 1e7, "N/m", "DESIGN.md: 16 kN/m car / 80 kN/m bus per corner; 1e6 N/m truck suspension (VBI_DC_v2019 'Truck_2')", warn_high=3e6),
    _B("axle.suspension_damping_ns_per_m", 10.0, 2e5, "N s/m", "DESIGN.md: 1 kN s/m car per corner; 1e4-2e4 N s/m truck axles (VBI_DC_v2019)", warn_high=5e4),
    _B("axle.tire_stiffness_n_per_m", 2e4, 2e7, "N/m", "DESIGN.md: 190 kN/m car tyre, 500 kN/m bus per corner; 3.5e6 N/m dual truck tyres per axle (VBI_DC_v2019)", warn_high=8e6),
    _B("axle.tire_unloaded_radius_m", 0.15, 1.0, "m", "ISO 4000-1/ETRTO geometry R0 = rim / 2 + aspect x width: 145/70R12 car tyre 0.254 m, 120/70R17 motorcycle 0.300 m, 315/80R22.5 truck 0.538 m; 10-inch scooter wheels ~0.18 m, agricultural tyres to ~1 m", warn_low=0.2, warn_high=0.7),
    _B("axle.contact_length_m", 0.0, 0.6, "m", "tyre footprints: cars 0.10-0.20 m, trucks and buses 0.2-0.3 m (data/tires.toml); 0 is the point follower; 0.6 m is a very soft agricultural tyre", warn_high=0.35),
    _B("axle.fastest_rate_per_s", 0.0, 2e4, "1/s", "kernel work cap, as design.fastest_rate_per_s (the axle's stiffest mode and its damping rate)"),
    # --- vehicles (data/vehicle_classes.toml, vType params) ------------------------------------
    _B("vehicle.mass_kg", 30.0, 150000.0, "kg", "a moped with rider ~100 kg; 80,000 lb = 36.3 t US gross (23 CFR 658.17), 40-44 t EU (Directive 96/53/EC), 60-76 t Nordic combinations; 150 t is a heavy-haul permit load", warn_high=80000.0),
    _B("vehicle.length_m", 1.0, 40.0, "m", "a moped ~1.8 m; 18.75 m EU road trains (96/53/EC), 25.25 m EMS, ~35 m Australian road trains", warn_high=27.0),
    _B("vehicle.axle_offset_m", 0.0, 40.0, "m", "an axle lies within the vehicle (vehicle.length_m)"),
    _B("vehicle.axle_load_kg", 10.0, 20000.0, "kg", "US single-axle limit 20,000 lb = 9.1 t (23 CFR 658.17); EU drive axle 11.5 t (96/53/EC); overloaded axles are weighed at up to ~15 t", warn_high=13000.0),
    # --- scenarios -------------------------------------------------------------------------
    _B("scenario.period_s", 1.0, 366 * 86400.0, "s", "at most a (leap) year: day types and the yearly budget cover <= 366 days (inputs/daytypes.py); longer studies are day types x days_per_year", warn_high=7 * 86400.0),
    _B("bump.crossing_speed_kmh", 1.0, 80.0, "km/h", f"{_PAPER}: tests at 2, 5 and 10 km/h; ITE speed humps are designed for 15-20 mph (24-32 km/h); below ~1 km/h the kernel floors the speed (bounds.MIN_SPEED_MPS = 0.3 m/s); never above the lane's limit", warn_high=40.0),
    # --- counts of work: checked before anything is allocated ----------------------------------
    _B("run.seeds", 1.0, 1000.0, "1", "each seed is a SUMO run per day type and design, all combined in memory: a campus weekday is 3,372 crossings, 6,892 axles and 25,200 state-of-charge rows, ~7 MB, and ~2.5 s of CPU (measured 2026-12-23), so 1,000 seeds are ~7 GB and ~40 min per day type and design; the spread across seeds needs tens"),
    _B("run.workers", 1.0, 512.0, "1", "a worker is a Python process with pandas, numba and libsumo loaded, ~340 MB resident (measured 2026-12-23): 512 are ~170 GB; the largest two-socket hosts have 384 cores (2 x AMD EPYC 9965)"),
    _B("site.candidates", 1.0, 20000.0, "1", "each candidate is a detector on each of its lanes in one SUMO run: on campus, 07-08 h, 282 candidates gave 10,147 crossings (36 a candidate-hour) and 1,348 gave 48,575 (measured 2026-12-23); a crossing and its axles are ~0.7 kB in memory, so 20,000 candidates of such traffic over a day are ~7 million crossings, ~5 GB"),
    # --- counts files ------------------------------------------------------------------------
    _B("counts.vehicles_per_hour", 0.0, 3600.0, "veh/h", "one cover is one lane: HCM 7th ed. base capacity 2,400 pc/h/ln (freeway), 1,900 pc/h/ln saturation flow at signals; 3,600 veh/h is one vehicle a second, more than any lane carries", warn_high=2400.0),
    _B("counts.speed_kmh", 0.5, 200.0, "km/h", "spot speeds: walking pace to above any posted limit (130 km/h EU motorways); 200 km/h is a recording error", warn_high=140.0),
    _B("counts.speed_sd_kmh", 0.0, 60.0, "km/h", "spot-speed standard deviations are 5-15 km/h (ITE Manual of Transportation Engineering Studies)", warn_high=30.0),
    # --- results -----------------------------------------------------------------------------
    # --- the costs file (data/costs.toml) and the devices file (data/devices.toml): domain limits;
    # each value's own plausible range is stated beside it in the file ([ranges], [sources]) -------
    _B("costs.harvester.installed_cost", 0.0, math.inf, "currency", "a cost is not negative"),
    _B("costs.harvester.maintenance_per_year", 0.0, math.inf, "currency/a", "a cost is not negative"),
    _B("costs.harvester.life_years", 0.0, 100.0, "a", "a service life of (0, 100] years", low_open=True),
    _B("costs.electronics.installed_cost", 0.0, math.inf, "currency", "a cost is not negative"),
    _B("costs.electronics.maintenance_per_year", 0.0, math.inf, "currency/a", "a cost is not negative"),
    _B("costs.electronics.life_years", 0.0, 100.0, "a", "a service life of (0, 100] years", low_open=True),
    _B("costs.battery.cost_per_wh", 0.0, math.inf, "currency/Wh", "a cost is not negative"),
    _B("costs.battery.life_years", 0.0, 100.0, "a", "a service life of (0, 100] years", low_open=True),
    _B("costs.finance.discount_rate", -1.0, 1.0, "1", "a discount rate must be > -100 % and <= 100 %", low_open=True),
    _B("costs.grid.tariff_per_kwh", 0.0, math.inf, "currency/kWh", "a tariff is not negative"),
    _B("costs.grid.connection_cost", 0.0, math.inf, "currency", "a cost is not negative"),
    _B("costs.pv.module_cost_per_wp", 0.0, math.inf, "currency/Wp", "a cost is not negative"),
    _B("costs.pv.fixed_cost", 0.0, math.inf, "currency", "a cost is not negative"),
    _B("costs.pv.maintenance_per_year", 0.0, math.inf, "currency/a", "a cost is not negative"),
    _B("costs.pv.life_years", 0.0, 100.0, "a", "a service life of (0, 100] years", low_open=True),
    _B("costs.pv.performance_ratio", 0.0, 1.0, "1", "a performance ratio is in (0, 1] (IEC 61724)", low_open=True),
    _B("costs.pv.clear_sky_fraction", 0.0, 1.0, "1", "a share of clear-sky irradiation is in (0, 1]", low_open=True),
    _B("costs.pv.autonomy_days", 0.0, 365.0, "d", "days of battery autonomy in (0, 365]", low_open=True),
    _B("devices.battery.capacity_wh", 0.0, math.inf, "Wh", "a capacity is not negative"),
    _B("devices.battery.charge_efficiency", 0.0, 1.0, "1", "an efficiency is in (0, 1]", low_open=True),
    _B("devices.battery.discharge_efficiency", 0.0, 1.0, "1", "an efficiency is in (0, 1]", low_open=True),
    _B("devices.battery.depth_of_discharge", 0.0, 1.0, "1", "a usable share of the capacity is in (0, 1]", low_open=True),
    _B("devices.battery.self_discharge_per_month", 0.0, 0.999999, "1/month", "a battery keeps some charge over a month"),
    _B("devices.active_power_w", 0.0, math.inf, "W", "a device that runs draws power", low_open=True),
    _B("devices.standby_power_w", 0.0, math.inf, "W", "a power draw is not negative"),
    _B("devices.duty_cycle", 0.0, 1.0, "1", "a share of the active hours is in [0, 1]"),
    _B("result.body_peak_accel_mps2", 0.0, 10 * GRAVITY_MPS2, "m/s^2", "chassis durability load cases use a 3 g vertical bump; 10 g vertical breaks suspensions and injures occupants (crash pulses are 20-40 g)"),
)}


def bound(key: str) -> Bound:
    return BOUNDS[key]


def _quiet(key: str) -> bool:
    names = {n.strip() for n in os.environ.get(QUIET_ENV, "").split(",") if n.strip()}
    return "all" in names or key in names


def check(key: str, value: float, *, file: str | Path | None = None, field: str | None = None) -> float:
    """``value`` if inside the bound ``key``; else an :class:`InputError` naming ``file``, ``field``
    (default: the key), the value and the range. Inside the error range but outside the warning
    range: one :class:`PlausibilityWarning` line (unless quiet, see :data:`QUIET_ENV`)."""
    b = BOUNDS[key]
    v = float(value)
    field = field or key
    if b.low_open or b.high == math.inf:  # a limit of the quantity's domain, not of plausibility
        if not (math.isfinite(v) and (b.low < v if b.low_open else b.low <= v) and v <= b.high):
            high = f" and <= {b.high:g}" if b.high < math.inf else ""
            raise InputError(f"must be {'>' if b.low_open else '>='} {b.low:g}{high}, got {v:g} ({b.source})",
                             file=file, field=field)
    elif not (math.isfinite(v) and b.low <= v <= b.high):
        raise InputError(f"{v:g}{' ' + b.shown_unit if b.shown_unit else ''} is outside the plausible range {b.describe()} ({b.source})",
                         file=file, field=field)
    lo = b.low if b.warn_low is None else b.warn_low
    hi = b.high if b.warn_high is None else b.warn_high
    if not lo <= v <= hi and not _quiet(key):
        unit = f" {b.shown_unit}" if b.shown_unit else ""
        warnings.warn_explicit(f"{field}: {v:g}{unit} is unusual (usual range [{lo:g}, {hi:g}]{unit}; "
                               f"{b.source}); set {QUIET_ENV}={key} to silence", PlausibilityWarning,
                               filename=str(file or "sbeh-yield"), lineno=0)
    return v


# --- inputs --------------------------------------------------------------------------------------

def design_fastest_rate_per_s(design) -> float:
    """The fastest rate of the cover and generator [1/s] (the kernel's step scale without a tire)."""
    cb = design.electrical_damping_ns_per_m + design.mechanical_damping_ns_per_m
    me = max(design.equivalent_mass_kg, 1e-30)
    rate = max(math.sqrt(design.spring_stiffness_n_per_m / design.cover_mass_kg), cb / me,
               cb / (design.cover_mass_kg + me))
    if math.isfinite(design.brake_speed_mps):   # the clamped bus: the current through the winding alone
        rate = max(rate, (design.clamp_damping_ns_per_m + design.mechanical_damping_ns_per_m) / me)
    return rate


def check_design(design, raw: dict, path: str | Path) -> None:
    """Every numeric field of a design file (``raw``: the parsed TOML) and its fastest rate."""
    for section in ("cover", "profile", "harvester", "electronics", "ratings"):
        for key, value in (raw.get(section) or {}).items():
            name = f"{section}.{key}"
            if name in BOUNDS and isinstance(value, (int, float)) and not isinstance(value, bool):
                check(name, value, file=path, field=name)
    check("design.fastest_rate_per_s", design_fastest_rate_per_s(design), file=path,
          field="cover and harvester (fastest rate sqrt(Kb/Mb), Cb/Me)")


def axle_fastest_rate_per_s(model, load_kg: float | None = None) -> float:
    """The axle's stiffest mode or damping rate [1/s] (as the kernel bounds it, cover excluded)."""
    ms = model.sprung_mass_kg if load_kg is None else max(load_kg - model.unsprung_mass_kg, 1e-9)
    mu = model.unsprung_mass_kg
    w2 = (model.suspension_stiffness_n_per_m + model.tire_stiffness_n_per_m) / mu \
        + model.suspension_stiffness_n_per_m / ms
    return max(math.sqrt(w2), model.suspension_damping_ns_per_m * (1.0 / mu + 1.0 / ms))


def check_axle_model(model, path: str | Path) -> None:
    """Every ``[axle]`` value of an axle model file and its fastest rate."""
    for key in ("sprung_mass_kg", "unsprung_mass_kg", "suspension_stiffness_n_per_m",
                "suspension_damping_ns_per_m", "tire_stiffness_n_per_m"):
        check(f"axle.{key}", getattr(model, key), file=path, field=f"axle.{key}")
    if getattr(model, "tire_unloaded_radius_m", 0.0) > 0.0:
        check("axle.tire_unloaded_radius_m", model.tire_unloaded_radius_m, file=path,
              field="axle.tire_unloaded_radius_m")
    check("axle.fastest_rate_per_s", axle_fastest_rate_per_s(model), file=path, field="axle (fastest rate)")


def check_vehicle_class(vc, path: str | Path) -> None:
    """A vehicle class: length, mass range, axle offsets and the heaviest axle load."""
    where = vc.key
    check("vehicle.length_m", vc.length_m, file=path, field=f"{where}.length_m")
    for m in vc.mass_range_kg:
        check("vehicle.mass_kg", m, file=path, field=f"{where}.mass_range_kg")
    for off in vc.axle_offsets_m:
        check("vehicle.axle_offset_m", off, file=path, field=f"{where}.axle_offsets_m")
    for shares, mass in ((vc.load_shares_empty, vc.mass_range_kg[0]), (vc.load_shares_laden, vc.mass_range_kg[1])):
        check("vehicle.axle_load_kg", max(shares) * mass, file=path,
              field=f"{where}.load_shares x mass_range_kg (heaviest axle)")


def check_period(begin_s: float, end_s: float, *, file=None, field: str = "end_s - begin_s") -> None:
    """The simulated period's length (at most a year)."""
    check("scenario.period_s", float(end_s) - float(begin_s), file=file, field=field)


# --- results -------------------------------------------------------------------------------------

#: Absolute slack of the energy checks [J] (the kernel's ledger closes to ~1e-9 relative).
ENERGY_SLACK_J = 1e-6
ENERGY_SLACK_REL = 1e-6


def check_axle_results(axles: pd.DataFrame, stroke_m=None) -> pd.DataFrame:
    """Raise :class:`ResultDefect` if a per-axle harvest table breaks physics; else return it.

    Checks (each on what the per-axle table holds):

    1. electrical energy ``energy_j <= tire_work_j + stored_start_j`` (the tire's work plus the
       spring, cover and generator energy carried in from the previous axle);
    2. ``energy_load_j <= energy_j``, both >= 0, and ``peak_power_w >= 0``;
    3. per vehicle (``vehicle_id`` with ``seed``/``day_type``/``bump_id``/``lane_index`` where
       present): ``sum tire_work_j <= m g stroke + m v^2 / 2`` with ``m`` the sum of its axle
       loads, ``v`` its fastest axle's speed: the vehicle can give no more than its fall
       through the stroke plus all the kinetic energy it could lose to the bump;
    4. ``|body_peak_accel_mps2| <= 10 g`` (what a vehicle survives, see :data:`BOUNDS`).

    Parameters
    ----------
    axles : DataFrame from :func:`sbeh_yield.harvest.axles.harvest` (``axle_load_kg`` needed
        for check 3; without it, or without ``vehicle_id``, check 3 is skipped).
    stroke_m : float, array per row [m], or mapping design name -> Design (with a ``design``
        column); default the widest stroke of :data:`BOUNDS` (0.15 m).
    """
    if len(axles) == 0:
        return axles
    e = axles["energy_j"].to_numpy(dtype=float)
    w = axles["tire_work_j"].to_numpy(dtype=float)
    s0 = axles["stored_start_j"].to_numpy(dtype=float) if "stored_start_j" in axles else np.zeros(len(e))
    slack = ENERGY_SLACK_J + ENERGY_SLACK_REL * (np.abs(w) + np.abs(s0))
    problems = []
    bad = ~np.isfinite(e) | (e > w + s0 + slack) | (e < -slack)
    if bad.any():
        problems.append(("electrical energy above the tire work plus the stored energy at its start", bad))
    if "energy_load_j" in axles:
        el = axles["energy_load_j"].to_numpy(dtype=float)
        bad = ~np.isfinite(el) | (el > e + slack) | (el < -slack)
        if bad.any():
            problems.append(("energy to the load above the electrical energy (or negative)", bad))
    if "peak_power_w" in axles:
        p = axles["peak_power_w"].to_numpy(dtype=float)
        bad = ~np.isfinite(p) | (p < 0)
        if bad.any():
            problems.append(("negative or non-finite peak power", bad))
    if "body_peak_accel_mps2" in axles:
        acc = np.abs(axles["body_peak_accel_mps2"].to_numpy(dtype=float))
        limit = BOUNDS["result.body_peak_accel_mps2"].high
        bad = ~np.isfinite(acc) | (acc > limit)
        if bad.any():
            problems.append((f"body acceleration above {limit:.1f} m/s^2 (10 g: no vehicle survives it)", bad))
    veh_bad = _vehicle_energy_violations(axles, _stroke_per_row(axles, stroke_m))
    if veh_bad is not None and veh_bad.any():
        problems.append(("a vehicle's tire work above m g stroke + m v^2 / 2", veh_bad))
    if problems:
        rows = np.zeros(len(axles), dtype=bool)
        for _, b in problems:
            rows |= b
        offending = axles[rows]
        what = "; ".join(f"{msg} ({int(b.sum())} rows, first at index {axles.index[np.argmax(b)]!r})"
                         for msg, b in problems)
        raise ResultDefect(f"harvest results break physics: {what}", offending)
    return axles


def _stroke_per_row(axles: pd.DataFrame, stroke_m) -> np.ndarray:
    n = len(axles)
    if stroke_m is None:
        return np.full(n, BOUNDS["cover.stroke_m"].high)
    if isinstance(stroke_m, (int, float)):
        return np.full(n, float(stroke_m))
    if isinstance(stroke_m, dict) or hasattr(stroke_m, "items"):
        widest = BOUNDS["cover.stroke_m"].high
        if "design" not in axles:
            return np.full(n, max((d.stroke_m for d in stroke_m.values()), default=widest))
        by_name = {k: d.stroke_m for k, d in stroke_m.items()}
        by_name.update({d.name: d.stroke_m for d in stroke_m.values()})
        return axles["design"].map(by_name).fillna(widest).to_numpy(dtype=float)
    return np.asarray(stroke_m, dtype=float)


def _vehicle_energy_violations(axles: pd.DataFrame, stroke: np.ndarray) -> np.ndarray | None:
    if "vehicle_id" not in axles or "axle_load_kg" not in axles or "speed_mps" not in axles:
        return None
    keys = [c for c in ("seed", "day_type", "design", "bump_id", "lane_index", "vehicle_id") if c in axles]
    load = axles["axle_load_kg"].to_numpy(dtype=float)
    v = axles["speed_mps"].to_numpy(dtype=float)
    import pandas as pd

    groups = np.zeros(len(axles), dtype=np.int64)  # one integer per vehicle crossing (factorized keys)
    for c in keys:
        k, uniques = pd.factorize(axles[c], sort=False)
        groups = pd.factorize(groups * (len(uniques) + 1) + k, sort=False)[0]
    n = int(groups.max()) + 1
    work = np.bincount(groups, weights=axles["tire_work_j"].to_numpy(dtype=float), minlength=n)
    mass = np.bincount(groups, weights=load, minlength=n)
    fall = np.bincount(groups, weights=load * GRAVITY_MPS2 * stroke, minlength=n)
    vmax = np.full(n, -np.inf)
    np.maximum.at(vmax, groups, v)
    limit = fall + 0.5 * mass * vmax ** 2
    bad = work > limit * (1 + ENERGY_SLACK_REL) + ENERGY_SLACK_J
    return bad[groups]


def check_budget_results(budget: pd.DataFrame) -> pd.DataFrame:
    """Raise :class:`ResultDefect` if an hourly/daily/class budget breaks its own chain; else return it.

    ``0 <= energy_delivered_wh <= energy_load_wh <= energy_wh`` (each step loses, none creates),
    ``vehicles, axles >= 0`` and an hour's ``vehicles`` within ``counts.vehicles_per_hour``'s
    error range per hour of ``duration_s`` (where the table has it). For the model chain to
    call before writing, like :func:`check_axle_results`.
    """
    if len(budget) == 0:
        return budget
    problems = []
    cols = [c for c in ("energy_wh", "energy_load_wh", "energy_delivered_wh") if c in budget]
    values = {c: budget[c].to_numpy(dtype=float) for c in cols}
    slack_wh = ENERGY_SLACK_J / 3600.0
    for c in cols:
        bad = ~np.isfinite(values[c]) | (values[c] < -slack_wh)
        if bad.any():
            problems.append((f"negative or non-finite {c}", bad))
    for lo, hi in (("energy_delivered_wh", "energy_load_wh"), ("energy_load_wh", "energy_wh")):
        if lo in values and hi in values:
            bad = values[lo] > values[hi] * (1 + ENERGY_SLACK_REL) + slack_wh
            if bad.any():
                problems.append((f"{lo} above {hi}", bad))
    for c in ("vehicles", "axles"):
        if c in budget:
            bad = ~(budget[c].to_numpy(dtype=float) >= 0)
            if bad.any():
                problems.append((f"negative {c}", bad))
    if "vehicles" in budget and "duration_s" in budget:
        hours = np.maximum(budget["duration_s"].to_numpy(dtype=float) / 3600.0, 1e-9)
        limit = BOUNDS["counts.vehicles_per_hour"].high
        bad = budget["vehicles"].to_numpy(dtype=float) / hours > limit * (1 + ENERGY_SLACK_REL)
        if "hour" in budget and bad.any():  # a partial hour counts as an hour (a few vehicles in it)
            bad &= budget["vehicles"].to_numpy(dtype=float) > limit
        if bad.any():
            problems.append((f"more than {limit:g} vehicles an hour over one bump", bad))
    if problems:
        rows = np.zeros(len(budget), dtype=bool)
        for _, b in problems:
            rows |= b
        what = "; ".join(f"{msg} ({int(b.sum())} rows, first at index {budget.index[np.argmax(b)]!r})"
                         for msg, b in problems)
        raise ResultDefect(f"budget results break physics: {what}", budget[rows])
    return budget


def table_markdown() -> str:
    """The bounds as a Markdown table (docs/bounds.md)."""
    lines = ["| input | error outside | warning outside | source |", "|---|---|---|---|"]
    for b in BOUNDS.values():
        lo = b.low if b.warn_low is None else b.warn_low
        hi = b.high if b.warn_high is None else b.warn_high
        warn = f"[{lo:g}, {hi:g}]" if (b.warn_low, b.warn_high) != (None, None) else "-"
        lines.append(f"| `{b.key}` | {b.describe()} | {warn} | {b.source} |")
    return "\n".join(lines)


__all__ = ["Bound", "BOUNDS", "PlausibilityWarning", "ResultDefect", "check", "check_design",
           "check_axle_model", "check_vehicle_class", "check_period", "check_axle_results", "check_budget_results",
           "design_fastest_rate_per_s", "axle_fastest_rate_per_s", "table_markdown", "QUIET_ENV"]
