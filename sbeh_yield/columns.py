"""Every table's columns in one place: name, dtype, unit and a one-line meaning.

In the spirit of sgkit's ``variables.py``: a column is defined once in :data:`VARIABLES` and
tables (:data:`TABLES`) list the columns they may hold. The Parquet writer takes units from
here (field metadata ``unit`` and a file-level ``units`` entry), input validation names the
missing columns with their meaning (:func:`require`), and the column reference ``docs/columns.md``
is generated from here (``python -m sbeh_yield.columns --docs`` rewrites it, ``--check`` compares;
a test fails when the page and the registry disagree). A new report column is one :func:`_var` line here and
its name in the table's list, plus the code that computes it.

Units are SI as written in the column name: ``s, m, m/s, kg, J, W, Wh, N``; ``1`` is a count or
a dimensionless ratio; ``Wh/d`` per day, ``Wh/a`` per year. Columns without a unit (ids,
labels, flags) have ``unit`` None. A ``*_local`` column is a tz-aware timestamp (dtype
``datetime``, unit :data:`LOCAL_TIME`) of the run's clock (:mod:`sbeh_yield.inputs.clock`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

from sbeh_yield.errors import InputError
from sbeh_yield.io import atomic_path
from sbeh_yield.paths import repo_dir

DTYPES = ("int64", "float64", "string", "bool", "list", "map", "datetime")  # list, map: JSON arrays and objects (--json, GeoJSON)
#: The unit of a timestamp column: a tz-aware wall-clock time (the Parquet type carries the zone).
LOCAL_TIME = "datetime[tz]"


@dataclass(frozen=True)
class Column:
    """One column: ``dtype`` one of :data:`DTYPES`, ``unit`` None for ids and labels."""

    name: str
    dtype: str
    unit: str | None
    meaning: str


@dataclass(frozen=True)
class Table:
    """A table: its file name (without ``.parquet``), what one row is, and its columns in order."""

    name: str
    row: str
    columns: tuple[str, ...]
    #: ``(name, unit, meaning)`` for a column that means something else in this table.
    overrides: tuple[tuple[str, str | None, str], ...] = ()

    def column(self, name: str) -> Column:
        col = VARIABLES[name]
        for n, unit, meaning in self.overrides:
            if n == name:
                return Column(name, col.dtype, unit, meaning)
        return col


VARIABLES: dict[str, Column] = {}


def _var(name: str, dtype: str, unit: str | None, meaning: str) -> str:
    assert dtype in DTYPES and name not in VARIABLES, name
    VARIABLES[name] = Column(name, dtype, unit, meaning)
    return name


def _stats(base: str, unit: str, meaning: str, stats=("mean", "seed_p10", "seed_p50", "seed_p90")) -> list[str]:
    """``<base>_mean, _seed_p10, _seed_p50, _seed_p90``: the statistic across seeds (``seed_p10``: the value
    10 % of seeds fall below; not an exceedance probability, see the ``exceedance`` table)."""
    words = {"mean": "mean across seeds", "seed_p10": "10th percentile across seeds (not an exceedance P)",
             "seed_p50": "median across seeds", "seed_p90": "90th percentile across seeds (not an exceedance P)"}
    return [_var(f"{base}_{s}", "float64", unit, f"{meaning}, {words[s]}") for s in stats]


# --- keys and labels ---------------------------------------------------------------------------
_var("seed", "int64", None, "SUMO seed (and seed of the per-vehicle draws) of the run")
_var("day_type", "string", None, "day type of the scenario this row was simulated for (weekday, saturday, ...)")
_var("design", "string", None, "harvester design name (data/designs/ or a design file's stem)")
_var("bump_id", "string", None, "bump id as given in the bump file (opaque string)")
_var("lane_index", "int64", None, "lane of the bump's edge (0 = rightmost); one harvester cover per lane")
_var("vehicle_id", "string", None, "SUMO vehicle id (or a counts-mode vehicle id)")
_var("vtype_id", "string", None, "SUMO vehicle type id")
_var("vclass", "string", None, "SUMO vehicle class (passenger, bus, truck, ...)")
_var("class_key", "string", None, "vehicle class of data/vehicle_classes.toml (passenger_car, bus, ...)")
_var("axle_index", "int64", None, "axle of the vehicle, 0 = front")
_var("axle_model", "string", None, "axle model of data/vehicles/ (masses, stiffness, damping of the axle)")
_var("crossing_index", "int64", None, "crossing's row in crossings.parquet of the same run (axles point back to it)")
_var("day", "int64", None, "day of the simulation clock, floor(time_s / 86400) (counts: days from the earliest date)")
_var("hour", "int64", None, "hour of the day, 0-23, on the simulation clock")
_var("device", "string", None, "roadside device of data/devices.toml")
_var("day_types", "string", None, "day types the row sums over, comma-separated")

# --- traffic -----------------------------------------------------------------------------------
_var("time_s", "float64", "s", "simulation-clock time the axle (or the vehicle's front axle) reaches the bump")
_var("time_local", "datetime", LOCAL_TIME, "wall-clock time of time_s in the clock's time zone (the day type's date)")
_var("speed_mps", "float64", "m/s", "speed over the bump at that time")
_var("length_m", "float64", "m", "vehicle length (SUMO vType length)")
_var("mass_kg", "float64", "kg", "vehicle mass used for the axle loads (drawn per vehicle, or the vType's)")
_var("axle_count", "int64", "1", "number of axles of the vehicle")
_var("vtype_mass_kg", "float64", "kg", "the vType's own mass attribute (NaN where the vType gives none)")
_var("front_bumper_time_s", "float64", "s", "time the front bumper reaches the bump (SUMO instant loop)")
_var("front_bumper_speed_mps", "float64", "m/s", "speed when the front bumper reaches the bump")
_var("offset_m", "float64", "m", "axle's distance behind the front bumper")
_var("axle_load_kg", "float64", "kg", "static load of the axle on the road (its share of the vehicle mass)")
_var("road_speed_mps", "float64", "m/s", "counts mode: the file's road speed before the driver slows for the bump")

# --- demand fit (counts at stations against the simulation) ----------------------------------------
_var("station", "string", None, "counting station as the counts file names it (bump id, node/<id>, way/<id>, edge:<id>, geo:<lat>,<lon>)")
_var("direction", "string", None, "direction the station counts: forward, backward (along the OSM way) or both")
_var("counted_vehicles", "int64", "1", "vehicles the counts file gives for the station, hour and class")
_var("simulated_vehicles", "int64", "1", "vehicles of the class the run put over the station in that hour (crossings at a bump, SUMO edgeData elsewhere)")
_var("geh", "float64", "1", "GEH statistic of the hourly flows, sqrt(2 (simulated - counted)^2 / (simulated + counted)); < 5 is a good fit (UK DMRB)")

# --- per-axle harvest (kernel outputs) -----------------------------------------------------------
_var("energy_j", "float64", "J", "electrical energy at the generator (back-EMF x current, over the crossing)")
_var("bus_energy_j", "float64", "J", "electrical energy into the DC bus (the converter's and the brake chopper's; the load resistor's without a rated chain)")
_var("energy_load_j", "float64", "J", "electrical energy the converter takes from the bus, within its ratings")
_var("chopper_energy_j", "float64", "J", "bus energy the brake chopper burns (the converter at its ratings, or below its start-up voltage)")
_var("clipped_energy_j", "float64", "J", "what the rated chain's limits cost: the sum of the five clipped_*_j")
_var("clipped_speed_j", "float64", "J", "winding loss above the load line while the brake chopper holds the bus at the generator's speed limit")
_var("clipped_voltage_j", "float64", "J", "the same at the converter's maximum input voltage")
_var("clipped_cutin_j", "float64", "J", "bus energy the brake chopper burns while the bus is below the converter's start-up voltage")
_var("clipped_current_j", "float64", "J", "bus energy the brake chopper burns while the converter is at its input current rating")
_var("clipped_power_j", "float64", "J", "bus energy the brake chopper burns while the converter is at its power rating")
_var("over_rating", "bool", None, "the generator passed its speed or current rating in this crossing (the brake did not hold it)")
_var("peak_power_w", "float64", "W", "largest instantaneous electrical power at the generator")
_var("peak_generator_speed_mps", "float64", "m/s", "largest generator speed referred to the cover (rack speed) in this crossing")
_var("tire_work_j", "float64", "J", "work the tire did on the cover (the resource the harvester draws on)")
_var("mechanical_loss_j", "float64", "J", "energy dissipated by the cover's mechanical damping")
_var("impact_loss_j", "float64", "J", "energy lost in the cover's impacts on its end stops (inelastic)")
_var("stored_start_j", "float64", "J", "energy stored in cover springs and generator inertia when the axle arrived")
_var("stored_end_j", "float64", "J", "the same when the next axle arrives (or the cover is at rest)")
_var("bottomed_out", "bool", None, "the cover hit its lower stop during this crossing")
_var("body_peak_accel_mps2", "float64", "m/s^2", "largest vertical acceleration of the vehicle body above the axle")
_var("active_time_s", "float64", "s", "time the kernel integrated for this axle (until the cover rests or the next axle)")
_var("end_generator_speed_mps", "float64", "m/s", "generator rack speed when the next axle arrives")
_var("active_end_generator_speed_mps", "float64", "m/s", "generator rack speed at the end of the integrated time")

# --- budgets -------------------------------------------------------------------------------------
_var("hour_start_s", "float64", "s", "simulation-clock start of the hour")
_var("hour_start_local", "datetime", LOCAL_TIME, "wall-clock start of the hour in the clock's time zone")
_var("day_start_local", "datetime", LOCAL_TIME, "wall-clock time of the day's simulation-clock start (day x 86400 s)")
_var("duration_s", "float64", "s", "part of the hour (day) inside the simulated window")
_var("energy_wh", "float64", "Wh", "electrical energy at the generator")
_var("energy_load_wh", "float64", "Wh", "electrical energy the converter takes (after the winding, within its ratings)")
_var("clipped_energy_wh", "float64", "Wh", "what the rated chain's limits cost (the sum of the five clipped_*_wh)")
_var("clipped_speed_wh", "float64", "Wh", "clipped at the generator's speed limit (winding loss above the load line while the bus is held)")
_var("clipped_voltage_wh", "float64", "Wh", "clipped at the converter's maximum input voltage (winding loss above the load line while the bus is held)")
_var("clipped_cutin_wh", "float64", "Wh", "clipped below the converter's start-up voltage (burnt in the brake chopper)")
_var("clipped_current_wh", "float64", "Wh", "clipped at the converter's input current rating (burnt in the brake chopper)")
_var("clipped_power_wh", "float64", "Wh", "clipped at the converter's power rating (burnt in the brake chopper)")
_var("energy_delivered_wh", "float64", "Wh", "energy a device can use: load energy x the design's power-electronics efficiency")
_var("vehicles", "int64", "1", "vehicles that crossed (counted once per bump, in the hour of their first axle)")
_var("axles", "int64", "1", "axle crossings")
_var("mean_power_w", "float64", "W", "energy_wh over duration_s")
_var("mean_delivered_power_w", "float64", "W", "energy_delivered_wh over duration_s")
_var("share", "float64", "1", "the class's share of the bump's energy that day")
_var("seeds", "int64", "1", "number of seeds the statistics are taken over")
SUMMARY_STATS = (_stats("energy_wh", "Wh/d", "generator energy per simulated day")
                 + _stats("energy_load_wh", "Wh/d", "load energy per simulated day")
                 + _stats("energy_delivered_wh", "Wh/d", "delivered energy per simulated day")
                 + _stats("clipped_energy_wh", "Wh/d", "energy clipped by the ratings per simulated day")
                 + _stats("vehicles", "1/d", "vehicles per simulated day"))
_var("days_per_year", "float64", "d/a", "days of the year the day types run cover")
ANNUAL_STATS = (_stats("energy_wh_per_year", "Wh/a", "generator energy per year")
                + _stats("energy_load_wh_per_year", "Wh/a", "load energy per year")
                + _stats("energy_delivered_wh_per_year", "Wh/a", "delivered energy per year")
                + _stats("vehicles_per_year", "1/a", "vehicles per year"))

# --- sizing ----------------------------------------------------------------------------------------
_var("verdict", "string", None, "whether the harvest runs the device: 'runs', 'runs with battery >= X Wh', 'cannot run'")
_var("verdict_code", "string", None, "the verdict as a code: runs, needs_battery, cannot_run")
_var("device_energy_wh_per_day", "float64", "Wh/d", "energy the device uses per day (its duty cycle)")
_var("harvest_wh_per_day", "float64", "Wh/d", "delivered harvest per day over the simulated days")
_var("battery_wh", "float64", "Wh", "nominal capacity of the battery sized against")
_var("min_battery_wh", "float64", "Wh", "smallest nominal battery with no loss of load (inf: none suffices)")
_var("loss_of_load_hours", "int64", "h", "hours the device could not be supplied with the given battery")
_var("loss_of_load_probability", "float64", "1", "loss_of_load_hours over the hours simulated")
_var("shortfall_wh_per_day", "float64", "Wh/d", "energy the device lacked per day with the given battery")
_var("autonomy_days", "float64", "d", "days the full usable battery runs the device with no harvest")
_var("days_to_first_loss_of_load", "float64", "d", "days from a full battery to the first hour of loss of load (inf: never)")
_var("capacity_wh", "float64", "Wh", "nominal battery capacity of this trace")
_var("repetition", "int64", "1", "repetition of the simulated days in the storage trace (steady state is the last)")
_var("time_h", "float64", "h", "hours since the trace's start")
_var("stored_wh", "float64", "Wh", "energy in the battery at the end of the hour")
_var("soc", "float64", "1", "state of charge: stored_wh over the usable capacity")
_var("harvest_wh", "float64", "Wh", "delivered harvest in the hour")
_var("load_wh", "float64", "Wh", "device energy demand in the hour")
_var("shortfall_wh", "float64", "Wh", "demand not met in the hour")
_var("spilled_wh", "float64", "Wh", "harvest that did not fit into the full battery")

# --- traffic costs -----------------------------------------------------------------------------------
_var("period_s", "float64", "s", "simulated period of the two runs (with and without bumps)")
_var("time_loss_s", "float64", "s", "extra travel time (SUMO timeLoss, bumped minus plain; per trip in trip_costs)")
_var("time_loss_per_vehicle_s", "float64", "s", "time_loss_s over the vehicles")
_var("extra_fuel_kg", "float64", "kg", "extra fuel burnt (SUMO fuel_abs, bumped minus plain)")
_var("extra_fuel_energy_kwh", "float64", "kWh", "extra fuel at its lower heating value (data/fuels.toml)")
_var("extra_electricity_wh", "float64", "Wh", "extra electricity of electric vehicles")
_var("extra_energy_kwh", "float64", "kWh", "extra fuel energy plus extra electricity")
_var("extra_energy_per_vehicle_wh", "float64", "Wh", "extra_energy_kwh per vehicle")
_var("harvested_wh", "float64", "Wh", "delivered energy the bump harvested in the period")
_var("harvest_to_extra_energy", "float64", "1", "harvested_wh over the extra energy the traffic spent")
_var("base_speed_mps_mean", "float64", "m/s", "mean speed at the bump's place without bumps")
_var("bump_speed_mps_mean", "float64", "m/s", "mean crossing speed with bumps")
_var("body_peak_accel_mps2_mean", "float64", "m/s^2", "mean body peak acceleration over the bump's axles")
_var("body_peak_accel_mps2_p95", "float64", "m/s^2", "95th percentile of body peak acceleration")
_var("fixed_body_peak_accel_mps2_mean", "float64", "m/s^2", "the same over a fixed bump of the same profile")
_var("fixed_body_peak_accel_mps2_p95", "float64", "m/s^2", "95th percentile over a fixed bump of the same profile")
_var("fuel_kg", "float64", "kg", "fuel of the trip difference (bumped minus plain)")
_var("fuel_energy_kwh", "float64", "kWh", "fuel_kg at its lower heating value")
_var("electricity_wh", "float64", "Wh", "electricity of the trip difference")
_var("fuel", "string", None, "fuel of the vehicle's emission class (gasoline, diesel, cng, electric)")

# --- siting --------------------------------------------------------------------------------------------
_var("rank", "int64", None, "rank among the chosen sites (1 = best); 0 or NA for sites not chosen")
_var("edge", "string", None, "SUMO edge id of the site (opaque string)")
_var("pos_m", "float64", "m", "position along the edge's lanes")
_var("lanes", "string", None, "lanes of the bump: 'all' or indexes like '0;1'")
_var("crossing_speed_kmh", "float64", "km/h", "set crossing speed over the bump")
_var("crossing_speed_mps", "float64", "m/s", "set crossing speed over the bump")
_var("edge_length_m", "float64", "m", "length of the edge")
_var("edge_speed_mps", "float64", "m/s", "speed limit of the edge")
_var("edge_speed_kmh", "float64", "km/h", "speed limit of the edge")
_var("lane_count", "int64", "1", "drivable lanes of the edge")
_var("junction_distance_m", "float64", "m", "distance to the nearer end of the edge (a junction)")
_var("x_m", "float64", "m", "network x coordinate of the site")
_var("y_m", "float64", "m", "network y coordinate of the site")
_var("est_vehicles", "int64", "1", "vehicles a virtual detector counted at the site")
_var("est_vehicles_per_day", "float64", "1/d", "est_vehicles per day of simulated time")
_var("est_free_speed_mps_mean", "float64", "m/s", "mean speed at the virtual detector (no bump)")
_var("est_crossing_speed_mps_mean", "float64", "m/s", "mean crossing speed drawn for the estimate")
_var("est_energy_wh", "float64", "Wh", "estimated generator energy over the period")
_var("est_energy_delivered_wh", "float64", "Wh", "estimated delivered energy over the period")
_var("est_energy_delivered_wh_per_day", "float64", "Wh/d", "estimated delivered energy per day")
_var("est_kinetic_cost_wh", "float64", "Wh", "kinetic energy the bump takes that vehicles would have kept")
_var("est_harvest_to_kinetic_cost", "float64", "1", "est_energy_delivered_wh over est_kinetic_cost_wh")
_var("score", "float64", "Wh", "ranking score: est_energy_delivered_wh (--score energy) or the ratio (--score ratio, unit 1)")
_var("eligible", "bool", None, "the site passes the speed, junction and lane constraints")
_var("reason", "string", None, "why a site is not eligible or not chosen")
_var("rerun_vehicles", "int64", "1", "vehicles that crossed the real bump in the re-run")
_var("rerun_vehicles_per_day", "float64", "1/d", "rerun_vehicles per day")
_var("rerun_crossing_speed_mps_mean", "float64", "m/s", "mean crossing speed in the re-run")
_var("speed_ratio_measured", "float64", "1", "re-run crossing speed over the estimate's free speed")
_var("rerun_energy_wh", "float64", "Wh", "generator energy in the re-run with real bumps")
_var("rerun_energy_delivered_wh", "float64", "Wh", "delivered energy in the re-run")
_var("rerun_energy_delivered_wh_per_day", "float64", "Wh/d", "delivered energy per day in the re-run")

# --- one crossing's trace (sbeh-yield crossing --trace) -------------------------------------------------
_var("cover_disp_m", "float64", "m", "cover displacement, positive down from its top rest")
_var("cover_vel_mps", "float64", "m/s", "cover velocity, positive down")
_var("generator_speed_mps", "float64", "m/s", "generator rack speed (the cover's when the clutch is engaged)")
_var("body_disp_m", "float64", "m", "body (sprung mass) displacement from static, positive up")
_var("wheel_disp_m", "float64", "m", "wheel (unsprung mass) displacement from static, positive up")
_var("surface_height_m", "float64", "m", "height of the surface under the tire (road or cover)")
_var("power_w", "float64", "W", "instantaneous electrical power at the generator")
_var("load_power_w", "float64", "W", "instantaneous electrical power into the external load R_e")
_var("current_a", "float64", "A", "generator current (signed with the rigid drive: + while the cover moves down)")
_var("voltage_v", "float64", "V", "voltage across the external load R_e")
_var("cover_force_n", "float64", "N", "tire force on the cover")
_var("contact", "float64", None, "tire contact mode code: 0 air, 1 road, 2 cover, 3 flush")
_var("cover_mode", "float64", None, "cover mode code: 0 free, 1 held at the top stop, 2 held at the bottom stop")
_var("clutch_engaged", "float64", None, "1 while the MMR clutch drives the generator, else 0")


# --- the assessment (budgets/assessment.py and the modules it calls) ------------------------------
EXCEEDANCE_LEVELS = (50, 75, 90, 99)
_var("window_begin_s", "float64", "s", "start of the simulated window on the simulation clock")
_var("window_end_s", "float64", "s", "end of the simulated window")
_var("window_duration_s", "float64", "s", "length of the simulated window")
_var("window_begin_local", "datetime", LOCAL_TIME, "wall-clock start of the simulated window")
_var("window_end_local", "datetime", LOCAL_TIME, "wall-clock end of the simulated window")
_var("expanded", "bool", None, "the window was expanded to a day by the profile at its clock hours (False: it has no clock)")
_var("profile", "string", None, "hourly traffic profile the window was expanded to a day with (data/hourly_profiles.toml)")
_var("window_share_of_day", "float64", "1", "the window's share of a day's traffic by the profile")
_var("expansion_factor", "float64", "1", "1 / window_share_of_day: the day estimate over the window's value")
for _e, _what in (("energy", "generator energy"), ("energy_load", "load energy"),
                  ("energy_delivered", "delivered energy")):
    _var(f"window_{_e}_wh", "float64", "Wh", f"{_what} in the simulated window, as simulated")
    _var(f"window_{_e}_wh_per_hour", "float64", "Wh/h", f"{_what} per simulated hour of the window")
    _var(f"{_e}_wh_per_day_estimate", "float64", "Wh/d", f"{_what} per day: the window expanded by the profile")
_var("window_vehicles", "int64", "1", "vehicles in the simulated window")
_var("vehicles_per_day_estimate", "float64", "1/d", "vehicles per day: the window expanded by the profile")
_var("energy_delivered_wh_per_day_mean", "float64", "Wh/d", "delivered energy of an average day")
for _p in EXCEEDANCE_LEVELS:
    _var(f"energy_delivered_wh_per_day_p{_p}", "float64", "Wh/d",
         f"P{_p}: the daily delivered energy exceeded with {_p} % probability (all uncertainty sources)")
    _var(f"energy_delivered_wh_per_year_p{_p}", "float64", "Wh/a",
         f"P{_p}: the yearly delivered energy exceeded with {_p} % probability (all uncertainty sources)")
    _var(f"cumulative_energy_delivered_wh_p{_p}", "float64", "Wh", f"P{_p} yearly energy summed over the years so far")
_var("cumulative_energy_delivered_wh_mean", "float64", "Wh", "mean yearly energy summed over the years so far")
_var("uncertainty_day_pct", "float64", "%", "combined one-sigma uncertainty of the daily energy")
_var("uncertainty_year_pct", "float64", "%", "combined one-sigma uncertainty of the yearly energy")
_var("samples", "int64", "1", "Monte Carlo draws the exceedance levels are taken from")
_var("horizon", "string", None, "what the uncertainty is of: day or year")
_var("source", "string", None, "uncertainty source: traffic_randomness, demand, vehicle_mix, vehicle_mass, speed, model, interannual")
_var("parameter", "string", None, "the input a sensitivity or uncertainty row is about (a design field, speed_mps, ...)")
_var("input_uncertainty_pct", "float64", "%", "one-sigma uncertainty of the input (data/uncertainty.toml or the scenario)")
_var("elasticity", "float64", "1", "relative change of energy per relative change of the input (mean of both sides)")
_var("elasticity_up", "float64", "1", "elasticity for an increase of the input")
_var("elasticity_down", "float64", "1", "elasticity for a decrease of the input")
_var("energy_uncertainty_pct", "float64", "%", "one-sigma uncertainty of energy this source gives")
_var("origin", "string", None, "where the input uncertainty comes from (default file, scenario, measured)")
_var("variance_share", "float64", "1", "this row's share of the energy's variance")
_var("source_variance_share", "float64", "1", "the source's share of the energy's variance (its rows summed)")
_var("kind", "string", None, "what is perturbed: design parameter, traffic input")
_var("base_value", "float64", None, "the parameter's value in the design (its unit is the design field's)")
_var("rel_step", "float64", "1", "relative perturbation the elasticity was measured with")
_var("sample_vehicles", "int64", "1", "vehicles re-harvested for the sensitivity (a seeded sample)")
_var("sample_axles", "int64", "1", "their axles")
for _c, _what in (("elasticity_energy", "generator energy"), ("elasticity_load", "load energy"),
                  ("elasticity_delivered", "delivered energy")):
    _var(_c, "float64", "1", f"elasticity of {_what} to the parameter")
    _var(f"{_c}_up", "float64", "1", f"elasticity of {_what}, for an increase")
    _var(f"{_c}_down", "float64", "1", f"elasticity of {_what}, for a decrease")
_var("month", "int64", None, "month of the year, 1-12")
_var("days_in_month", "float64", "d", "days in the month")
_var("month_factor", "float64", "1", "the month's traffic over the year's average (data/traffic_factors.toml)")
_var("energy_delivered_kwh_per_day", "float64", "kWh/d", "delivered energy on an average day of the month")
_var("year", "int64", "a", "year of the device's life, 1 = the first")
_var("traffic_factor", "float64", "1", "traffic of the year over the first: (1 + growth)^(year - 1)")
_var("degradation_factor", "float64", "1", "harvester output of the year over the first: (1 - degradation)^(year - 1)")
_var("availability", "float64", "1", "share of the time the harvester works")
_var("tire_work_wh", "float64", "Wh", "work the tires did on the covers (the resource)")
_var("mechanical_loss_wh", "float64", "Wh", "lost in the cover's mechanical damping")
_var("impact_loss_wh", "float64", "Wh", "lost in the cover's end-stop impacts")
_var("cover_stored_change_wh", "float64", "Wh", "energy left in springs and inertia at the end minus at the start")
_var("winding_loss_wh", "float64", "Wh", "lost in the generator winding's resistance")
_var("power_electronics_loss_wh", "float64", "Wh", "lost in the power electronics (1 - efficiency)")
_var("battery_spilled_wh", "float64", "Wh", "harvest that did not fit into the full battery")
_var("battery_charge_loss_wh", "float64", "Wh", "lost charging the battery")
_var("battery_self_discharge_wh", "float64", "Wh", "lost to the battery's self-discharge")
_var("battery_discharge_loss_wh", "float64", "Wh", "lost discharging the battery")
_var("battery_stored_change_wh", "float64", "Wh", "battery energy at the end of the day minus at its start")
_var("used_wh", "float64", "Wh", "energy the device used")
_var("unserved_load_wh", "float64", "Wh", "device demand the harvest and battery could not meet")
_var("distribution", "string", None, "how the source's factor is drawn: normal (1 + e u z), or uniform (1 + d U, U on [0, 1]: the truth anywhere between the default and the alternative model)")
_var("residual_wh", "float64", "Wh", "tire work minus every loss minus used: the ledger's closing error")

# --- design sweeps (studies/sweep.py) ------------------------------------------------------------
_var("variant", "int64", "1", "number of the design variant in the sweep's grid")
_var("drive", "string", None, "generator drive: mmr or rigid")
_var("gear_ratio", "float64", "1", "gearbox ratio of the variant")
_var("load_resistance_ohm", "float64", "ohm", "load the converter emulates (the generator's external resistance)")
_var("flywheel_inertia_kg_m2", "float64", "kg m^2", "flywheel inertia of the variant")
_var("converter", "string", None, "converter of data/converters.toml ('' : the base design's)")
_var("cost_usd", "float64", "USD", "capital cost of one bump: harvester and electronics installed, plus the converter's price")
_var("equivalent_mass_kg", "float64", "kg", "rotating inertia referred to the cover (paper eq. 4)")
_var("electrical_damping_ns_per_m", "float64", "N s/m", "electrical damping on the load line (paper eq. 5)")
_var("vehicles_per_day", "float64", "1/d", "vehicles a day")
_var("axles_per_day", "float64", "1/d", "axle crossings a day")
_var("energy_wh_per_day", "float64", "Wh/d", "generator energy a day")
_var("energy_load_wh_per_day", "float64", "Wh/d", "energy the converter takes a day")
_var("energy_delivered_wh_per_day", "float64", "Wh/d", "delivered energy a day (after the power electronics)")
_var("clipped_energy_wh_per_day", "float64", "Wh/d", "what the rated chain's limits cost a day")
for _limit, _what in (("speed", "the generator's speed limit"), ("voltage", "the converter's maximum voltage"),
                      ("cutin", "the converter's start-up voltage"), ("current", "the converter's current rating"),
                      ("power", "the converter's power rating")):
    _var(f"clipped_{_limit}_wh_per_day", "float64", "Wh/d", f"clipped a day at {_what}")
_var("energy_j_per_vehicle", "float64", "J", "generator energy per vehicle")
_var("bottomed_out_share", "float64", "1", "share of axles that bottomed the cover out")
_var("over_rating_share", "float64", "1", "share of axles that drove the generator past its speed or current rating")
_var("axles_total", "int64", "1", "axle crossings of the class at the bump in the swept axles")


# --- the headline per bump (sbeh_yield/output/headline.py: terminal, --json, report.html, bumps.geojson) ------
for _stat, _what in (("p50", "exceeded with 50 % probability"), ("p90", "exceeded with 90 % probability"),
                     ("mean", "mean")):
    _var(f"energy_delivered_kwh_per_day_{_stat}", "float64", "kWh/d",
         f"delivered energy a day, {_what} (over every uncertainty source where the exceedance covers the row, "
         "else over the seed-days)")
_var("generator_energy_kwh_per_day", "float64", "kWh/d",
     "generator energy a day, mean (before the rated chain's limits and the power electronics)")
_var("clipped_energy_kwh_per_day", "float64", "kWh/d", "what the rated chain's limits cost a day, mean")
_var("clipped_share", "float64", "1", "clipped energy over the converter's energy plus it")
_var("energy_delivered_kwh_in_window", "float64", "kWh", "delivered energy in the simulated window, mean over seeds")
_var("vehicles_in_window", "float64", "1", "vehicles in the simulated window, mean over seeds (a window without a clock)")
_var("devices_run", "list", None, "devices the bump runs with the default battery (the worst seed decides)")
_var("devices_need_battery_wh", "map", "Wh", "device -> the larger battery it runs with (the worst seed decides)")
_var("delivered_share_by_class", "map", "1", "vehicle class -> its share of the delivered energy, largest first")
_var("basis", "string", None, "where P50 and P90 come from: exceedance (every uncertainty source) or seed-days; "
     "window: a window without a clock, as simulated (no figure per day)")
_var("lon_deg", "float64", "deg", "longitude (WGS 84) from the network's projection")
_var("lat_deg", "float64", "deg", "latitude (WGS 84) from the network's projection")

_RUN_KEYS = ("seed", "day_type", "design", "bump_id")
_CLIPPED_WH = ("clipped_speed_wh", "clipped_voltage_wh", "clipped_cutin_wh", "clipped_current_wh", "clipped_power_wh")

TABLES: dict[str, Table] = {t.name: t for t in (
    Table("crossings", "one vehicle crossing one bump lane",
          ("seed", "day_type", "bump_id", "lane_index", "vehicle_id", "vtype_id", "vclass", "class_key", "day",
           "hour", "time_s", "time_local", "road_speed_mps", "speed_mps", "length_m", "mass_kg", "axle_count", "vtype_mass_kg",
           "front_bumper_time_s", "front_bumper_speed_mps", "crossing_index")),
    Table("axles", "one axle crossing one bump lane, with its harvest",
          ("seed", "day_type", "bump_id", "lane_index", "vehicle_id", "class_key", "axle_index", "offset_m", "time_s",
           "time_local", "speed_mps", "axle_load_kg", "axle_model", "crossing_index", "design", "energy_j", "bus_energy_j",
           "energy_load_j", "peak_power_w", "peak_generator_speed_mps", "tire_work_j", "mechanical_loss_j",
           "impact_loss_j", "stored_start_j", "stored_end_j", "bottomed_out", "body_peak_accel_mps2", "active_time_s",
           "end_generator_speed_mps", "active_end_generator_speed_mps", "chopper_energy_j", "clipped_energy_j",
           "clipped_speed_j", "clipped_voltage_j", "clipped_cutin_j", "clipped_current_j", "clipped_power_j",
           "over_rating")),
    Table("hourly", "one hour of one bump in one run",
          (*_RUN_KEYS, "day", "hour", "hour_start_s", "hour_start_local", "duration_s", "energy_wh", "energy_load_wh",
           "energy_delivered_wh", "clipped_energy_wh", *_CLIPPED_WH, "vehicles", "axles", "mean_power_w",
           "mean_delivered_power_w")),
    Table("daily", "one day of one bump in one run",
          (*_RUN_KEYS, "day", "day_start_local", "duration_s", "energy_wh", "energy_load_wh", "energy_delivered_wh",
           "clipped_energy_wh", *_CLIPPED_WH, "vehicles", "axles",
           "mean_power_w", "mean_delivered_power_w")),
    Table("classes", "one vehicle class at one bump on one day",
          (*_RUN_KEYS, "day", "day_start_local", "class_key", "vehicles", "axles", "energy_wh", "energy_load_wh", "energy_delivered_wh",
           "clipped_energy_wh", "share")),
    Table("summary", "one bump (per day type and design): statistics across seeds of a simulated day",
          ("day_type", "design", "bump_id", "seeds", *SUMMARY_STATS)),
    Table("sizing", "one device at one bump in one run",
          (*_RUN_KEYS, "device", "verdict", "verdict_code", "device_energy_wh_per_day", "harvest_wh_per_day",
           "battery_wh", "min_battery_wh", "loss_of_load_hours", "loss_of_load_probability", "shortfall_wh_per_day",
           "autonomy_days", "days_to_first_loss_of_load")),
    Table("soc", "one hour of a device's battery trace",
          (*_RUN_KEYS, "device", "verdict", "capacity_wh", "repetition", "day", "hour", "time_h", "stored_wh", "soc",
           "harvest_wh", "load_wh", "shortfall_wh", "spilled_wh")),
    Table("annual", "one bump (per design) over the year the day types make",
          ("design", "bump_id", "seeds", "day_types", "days_per_year", *ANNUAL_STATS)),
    Table("window", "one seed and bump: the simulated window and its expansion to a day by a stated profile",
          ("seed", "day_type", "design", "bump_id", "window_begin_s", "window_begin_local", "window_end_s",
           "window_end_local", "window_duration_s", "profile",
           "window_share_of_day", "expansion_factor", "window_energy_wh", "window_energy_wh_per_hour",
           "energy_wh_per_day_estimate", "window_energy_load_wh", "window_energy_load_wh_per_hour",
           "energy_load_wh_per_day_estimate", "window_energy_delivered_wh", "window_energy_delivered_wh_per_hour",
           "energy_delivered_wh_per_day_estimate", "window_vehicles", "vehicles_per_day_estimate", "expanded")),
    Table("year_hourly", "one hour of the clock's year (standard time) at one bump: its day type's mean simulated day",
          ("design", "bump_id", "time_local", "day_type", "energy_wh", "energy_delivered_wh", "vehicles_mean"),
          overrides=(("time_local", LOCAL_TIME, "start of the hour in the zone's standard time (fixed UTC offset)"),
                     ("energy_wh", "Wh", "generator energy in the hour, mean over seeds"),
                     ("energy_delivered_wh", "Wh", "delivered energy in the hour, mean over seeds"),
                     ("vehicles_mean", "1", "vehicles in the hour, mean over seeds"))),
    Table("exceedance", "one bump (per design): P50/P75/P90/P99 of daily and yearly delivered energy",
          ("design", "bump_id", "days_per_year", "energy_delivered_wh_per_day_mean",
           *(f"energy_delivered_wh_per_day_p{p}" for p in EXCEEDANCE_LEVELS), "uncertainty_day_pct",
           "energy_delivered_wh_per_year_mean", *(f"energy_delivered_wh_per_year_p{p}" for p in EXCEEDANCE_LEVELS),
           "uncertainty_year_pct", "samples")),
    Table("uncertainty", "one uncertainty source (and parameter) at one bump and horizon, with its share",
          ("design", "bump_id", "horizon", "source", "parameter", "input_uncertainty_pct", "elasticity",
           "elasticity_up", "elasticity_down", "energy_uncertainty_pct", "origin", "distribution", "variance_share",
           "source_variance_share")),
    Table("sensitivity", "one design or traffic parameter at one bump: the elasticity of energy to it",
          ("bump_id", "parameter", "kind", "design", "base_value", "rel_step", "sample_vehicles", "sample_axles",
           "elasticity_energy", "elasticity_energy_up", "elasticity_energy_down", "elasticity_load",
           "elasticity_load_up", "elasticity_load_down", "elasticity_delivered", "elasticity_delivered_up",
           "elasticity_delivered_down")),
    Table("month_hour", "one hour of an average day of one month at one bump (12 x 24 per bump)",
          ("design", "bump_id", "month", "hour", "days_in_month", "month_factor", "energy_delivered_wh",
           "mean_power_w"),
          overrides=(("energy_delivered_wh", "Wh", "delivered energy in that hour on an average day of the month"),)),
    Table("lifetime", "one year of the device's life at one bump",
          ("design", "bump_id", "year", "traffic_factor", "degradation_factor", "availability",
           "energy_delivered_wh_per_year_mean", "cumulative_energy_delivered_wh_mean",
           *(c for p in EXCEEDANCE_LEVELS for c in (f"energy_delivered_wh_per_year_p{p}",
                                                     f"cumulative_energy_delivered_wh_p{p}")))),
    Table("losses", "one day of one device at one bump: the energy from tire work to the device, stage by stage",
          ("design", "seed", "day_type", "bump_id", "device", "day", "day_start_local", "tire_work_wh", "mechanical_loss_wh", "impact_loss_wh",
           "cover_stored_change_wh", "winding_loss_wh", "clipped_energy_wh", "power_electronics_loss_wh", "battery_spilled_wh",
           "battery_charge_loss_wh", "battery_self_discharge_wh", "battery_discharge_loss_wh",
           "battery_stored_change_wh", "used_wh", "unserved_load_wh", "residual_wh")),
    Table("bump_costs", "what one bump costs the traffic in the period",
          ("bump_id", "period_s", "vehicles", "time_loss_s", "time_loss_per_vehicle_s", "extra_fuel_kg",
           "extra_fuel_energy_kwh", "extra_electricity_wh", "extra_energy_kwh", "extra_energy_per_vehicle_wh",
           "harvested_wh", "harvest_to_extra_energy", "base_speed_mps_mean", "bump_speed_mps_mean",
           "body_peak_accel_mps2_mean", "body_peak_accel_mps2_p95", "fixed_body_peak_accel_mps2_mean",
           "fixed_body_peak_accel_mps2_p95")),
    Table("trip_costs", "one trip finished in both runs: bumped minus plain",
          ("vehicle_id", "time_loss_s", "duration_s", "fuel_kg", "fuel_energy_kwh", "electricity_wh", "fuel"),
          overrides=(("duration_s", "s", "trip duration, bumped minus plain"),)),
    Table("site_candidates", "one candidate site with its estimate",
          ("bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh", "crossing_speed_mps", "edge_length_m",
           "edge_speed_mps", "edge_speed_kmh", "lane_count", "junction_distance_m", "x_m", "y_m", "est_vehicles",
           "est_vehicles_per_day", "est_free_speed_mps_mean", "est_crossing_speed_mps_mean", "est_energy_wh",
           "est_energy_delivered_wh", "est_energy_delivered_wh_per_day", "est_kinetic_cost_wh",
           "est_harvest_to_kinetic_cost", "score", "eligible", "reason", "rank")),
    Table("site_ranking", "one chosen site: estimate, re-run with real bumps and traffic cost side by side",
          ("rank", "bump_id", "edge", "pos_m", "lanes", "design", "crossing_speed_kmh", "edge_speed_kmh",
           "junction_distance_m", "score", "est_vehicles", "est_vehicles_per_day", "est_free_speed_mps_mean",
           "est_crossing_speed_mps_mean", "est_energy_wh", "est_energy_delivered_wh",
           "est_energy_delivered_wh_per_day", "est_kinetic_cost_wh", "est_harvest_to_kinetic_cost", "rerun_vehicles",
           "rerun_vehicles_per_day", "rerun_crossing_speed_mps_mean", "speed_ratio_measured", "rerun_energy_wh",
           "rerun_energy_delivered_wh", "rerun_energy_delivered_wh_per_day", "period_s", "time_loss_s",
           "time_loss_per_vehicle_s", "extra_fuel_kg", "extra_fuel_energy_kwh", "extra_electricity_wh",
           "extra_energy_kwh", "extra_energy_per_vehicle_wh", "harvest_to_extra_energy", "base_speed_mps_mean",
           "bump_speed_mps_mean", "body_peak_accel_mps2_mean", "body_peak_accel_mps2_p95",
           "fixed_body_peak_accel_mps2_mean", "fixed_body_peak_accel_mps2_p95")),
    Table("sweep", "one design variant, drive, bump and vehicle class of a design sweep",
          ("variant", "drive", "gear_ratio", "load_resistance_ohm", "flywheel_inertia_kg_m2", "converter", "cost_usd",
           "equivalent_mass_kg", "electrical_damping_ns_per_m", "bump_id", "class_key", "vehicles_per_day",
           "axles_per_day", "energy_wh_per_day", "energy_load_wh_per_day", "energy_delivered_wh_per_day",
           "clipped_energy_wh_per_day", *(f"clipped_{k}_wh_per_day" for k in ("speed", "voltage", "cutin", "current",
                                                                               "power")),
           "energy_j_per_vehicle", "bottomed_out_share", "over_rating_share", "axles_total", "share")),
    Table("demand_fit", "one counted station, hour and vehicle class in one run: counted against simulated",
          ("seed", "day_type", "station", "direction", "hour", "class_key", "counted_vehicles", "simulated_vehicles",
           "geh")),
    Table("trace", "one integration step of one axle over one bump (sbeh-yield crossing --trace)",
          ("time_s", "cover_disp_m", "cover_vel_mps", "generator_speed_mps", "body_disp_m", "wheel_disp_m",
           "surface_height_m", "power_w", "cover_force_n", "contact", "cover_mode", "clutch_engaged",
           "load_power_w", "current_a", "voltage_v")),
)}

#: Tables that are not Parquet reports: the headline the terminal, ``--json`` and report.html
#: show (:mod:`sbeh_yield.output.headline`) and the properties of the GeoJSON files
#: (:mod:`sbeh_yield.output.geojson`); documented in docs/outputs.md, not in the README's report tables.
VIEWS: dict[str, Table] = {t.name: t for t in (
    Table("headline", "one bump (per design and day type where several): what the terminal, --json and "
                      "report.html show",
          ("design", "day_type", "bump_id", "energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90",
           "energy_delivered_kwh_per_day_mean", "vehicles_per_day", "generator_energy_kwh_per_day",
           "clipped_energy_kwh_per_day", "clipped_share", "energy_delivered_kwh_in_window", "vehicles_in_window",
           "devices_run",
           "devices_need_battery_wh", "delivered_share_by_class", "basis"),
          overrides=(("vehicles_per_day", "1/d", "vehicles a day, mean (a window: expanded by its profile)"),)),
    Table("bumps_geojson", "one bump: the properties of its Point feature in bumps.geojson (WGS 84)",
          ("bump_id", "design", "day_type", "edge", "pos_m", "x_m", "y_m", "lon_deg", "lat_deg",
           "energy_delivered_kwh_per_day_p50", "energy_delivered_kwh_per_day_p90", "energy_delivered_kwh_per_day_mean",
           "vehicles_per_day", "generator_energy_kwh_per_day", "devices_run", "devices_need_battery_wh"),
          overrides=(("x_m", "m", "network x coordinate of the bump"), ("y_m", "m", "network y coordinate of the bump"),
                     ("edge", None, "SUMO edge id of the bump (opaque string)"))),
    Table("site_candidates_geojson", "one candidate site: the properties of its Point feature in "
                                     "site_candidates.geojson (WGS 84)",
          ("rank", "bump_id", "edge", "pos_m", "x_m", "y_m", "lon_deg", "lat_deg", "eligible", "reason",
           "est_vehicles_per_day", "est_energy_delivered_wh_per_day", "score", "rerun_energy_delivered_wh_per_day")),
)}

#: The tables of the model chain, axles to state of charge (:mod:`sbeh_yield.chain`).
CHAIN_REPORTS = ("axles", "hourly", "daily", "classes", "sizing", "soc")
#: The tables of the yield assessment (:mod:`sbeh_yield.budgets.assessment`).
ASSESSMENT_REPORTS = ("window", "exceedance", "uncertainty", "sensitivity", "month_hour", "lifetime", "losses")
#: The tables a unit of a batch keeps in its store (:mod:`sbeh_yield.batch.store`): its crossings,
#: its chain and its loss waterfall.
UNIT_PARTS = ("crossings", *CHAIN_REPORTS, "losses")
#: The reports of ``sbeh-yield run`` in the order they are written.
RUN_REPORTS = ("crossings", *CHAIN_REPORTS[:4], "summary", *CHAIN_REPORTS[4:], "annual", "year_hourly", *ASSESSMENT_REPORTS,
               "demand_fit")
#: The reports of ``sbeh-yield counts``.
COUNTS_REPORTS = ("crossings", *CHAIN_REPORTS[:4], "summary", *CHAIN_REPORTS[4:], *ASSESSMENT_REPORTS)


def table(name: str) -> Table:
    """A report table (:data:`TABLES`) or a view (:data:`VIEWS`) by name."""
    try:
        return TABLES[name] if name in TABLES else VIEWS[name]
    except KeyError:
        raise KeyError(f"no table {name!r} in the column registry (known: {', '.join([*TABLES, *VIEWS])})") from None


def units_of(columns: Iterable[str], table_name: str | None = None) -> dict[str, str]:
    """``{column: unit}`` of the registered columns among ``columns`` that have a unit."""
    t = (TABLES.get(table_name) or VIEWS.get(table_name)) if table_name else None
    out = {}
    for name in map(str, columns):
        if name in VARIABLES:
            col = t.column(name) if t is not None and name in t.columns else VARIABLES[name]
            if col.unit:
                out[name] = col.unit
    return out


def unregistered(columns: Iterable[str], table_name: str) -> list[str]:
    """Columns of a frame that the table does not list (a report column must be registered)."""
    allowed = set(table(table_name).columns)
    return [str(c) for c in columns if str(c) not in allowed]


def require(df, columns: Iterable[str], *, what: str, file: str | None = None) -> None:
    """Raise a one-line :class:`InputError` naming the missing ``columns`` of ``df`` and their meaning."""
    missing = [c for c in columns if c not in df.columns]
    if missing:
        parts = [f"{c} ({VARIABLES[c].meaning})" if c in VARIABLES else c for c in missing]
        raise InputError(f"missing column(s) {', '.join(parts)}", file=file, field=what)


# --- the column reference, docs/columns.md ------------------------------------------------------

DOCS_PAGE = "docs/columns.md"
DOCS_BEGIN = "<!-- columns: generated by `python -m sbeh_yield.columns --docs`; do not edit by hand -->"
DOCS_END = "<!-- columns: end -->"


def markdown(names: Iterable[str] = TABLES) -> str:
    """The report tables as Markdown: per table one collapsible block of column | unit | meaning."""
    blocks = []
    for name in names:
        t = table(name)
        lines = [f"<details><summary><code>{name}</code>: {t.row}</summary>", "",
                 "| column | type | unit | meaning |", "|---|---|---|---|"]
        for c in t.columns:
            col = t.column(c)
            lines.append(f"| `{c}` | {col.dtype} | {col.unit or ''} | {col.meaning.replace('|', '/')} |")
        lines += ["", "</details>"]
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def readme_block() -> str:
    """The generated block of :data:`DOCS_PAGE` (named from when it was in the README)."""
    views = ("Not Parquet files: the headline every view shows (the terminal, `--json`, report.html; "
             "docs/outputs.md) and the properties of the GeoJSON files.")
    return f"{DOCS_BEGIN}\n\n{markdown()}\n\n{views}\n\n{markdown(VIEWS)}\n\n{DOCS_END}"


def update_docs(text: str) -> str:
    """``text`` (the page) with its generated block replaced by the registry's."""
    a, b = text.index(DOCS_BEGIN), text.index(DOCS_END) + len(DOCS_END)
    return text[:a] + readme_block() + text[b:]


def _main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m sbeh_yield.columns", description="the column registry")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--docs", "--readme", dest="docs", action="store_true",
                      help=f"rewrite the column reference {DOCS_PAGE} from the registry")
    what.add_argument("--check", action="store_true",
                      help=f"exit 1 when {DOCS_PAGE} and the registry disagree")
    args = p.parse_args(argv)
    path = repo_dir() / DOCS_PAGE
    if args.docs:
        text = update_docs(path.read_text())
        with atomic_path(path) as tmp:
            tmp.write_text(text)
        print(f"updated {path}")
    elif args.check:
        if readme_block() not in path.read_text():
            print(f"{path}: out of date; run: python -m sbeh_yield.columns --docs")
            return 1
        print(f"{path}: up to date")
    else:
        print(markdown())
    return 0


__all__ = ["Column", "Table", "VARIABLES", "TABLES", "VIEWS", "RUN_REPORTS", "COUNTS_REPORTS", "table", "units_of",
           "unregistered", "require", "markdown", "readme_block", "update_docs", "DOCS_PAGE"]

if __name__ == "__main__":
    raise SystemExit(_main())
