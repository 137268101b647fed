"""Scenario folders: ``scenario.toml``, a SUMO configuration (or net + routes) and a bump file.

A scenario folder holds ``scenario.toml``::

    [sumo]
    config = "campus.sumocfg"      # or: net = "x.net.xml", routes = ["a.rou.xml"], additional = [...]
    begin_s = 0
    end_s = 86400

    [bumps]
    file = "bumps.csv"             # bump_id,edge,pos_m,lanes,design,crossing_speed_kmh (or lon,lat)
    slow_before_m = 3.0            # optional: the slow segment starts this far before the bump
    slow_after_m = 10.0            #           and ends this far after it (rear axles)
    approach_m = 15.0              #           a moderate-speed approach segment before it
    no_lane_change_after_m = 20.0  #           no lane changes from the slow start to here

    [run]
    seeds = [1, 2]

    [clock]                        # optional: when simulation time 0 is (sbeh_yield.inputs.clock)
    start = "2026-03-10T08:00"
    timezone = "Europe/Rome"

    [weather]                      # optional: the weather of the solar comparison
    file = "site.epw"              # PVGIS TMY, EPW, SAM/NSRDB CSV or a monthly table (sbeh_yield.inputs.weather)

    [demand]                       # optional: station counts the traffic must match (sbeh_yield.inputs.stations)
    counts = "counts.csv"          # without `routes`: the run samples routes to them in place of [sumo]'s
                                   # (sbeh_yield.traffic.counted_routes); the period is the hours counted

Paths are relative to the scenario folder. ``begin_s``/``end_s`` may also sit at the top level.
``pos_m`` is the bump's leading edge along the lane [m] from the lane start, in driving direction.

Everything is read and checked here, before any work: the tables above, the day types
(:mod:`sbeh_yield.inputs.daytypes`), the assessment's ``[uncertainty]``, ``[traffic_factors]``
and ``[hourly_profile]`` (parsed by :mod:`sbeh_yield.inputs.uncertainty`, ``.traffic_factors``
and ``.hourly_profile``), the bumps' designs and the ``sbeh.*`` params of every vType in the route and
additional files (:func:`sbeh_yield.inputs.vehicles.check_vtypes`). A :class:`Scenario` holds
them parsed; nothing downstream reads the TOML again.
"""

from __future__ import annotations

import dataclasses
import gzip
import math
import warnings
import xml.etree.ElementTree as ET
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.inputs import hourly_profile as profile_table
from sbeh_yield.inputs import traffic_factors as factor_table
from sbeh_yield.inputs import uncertainty as uncertainty_table
from sbeh_yield.errors import InputError
from sbeh_yield.inputs import calendar, daytypes
from sbeh_yield.inputs.clock import Clock, assumed_clock, parse_clock
from sbeh_yield.inputs.design import Design, load_design
from sbeh_yield.inputs.validate import check_seed, check_seed_count
from sbeh_yield.inputs.csvtable import LINE, read_csv_table
from sbeh_yield.inputs.sumocfg import SumoConfig, read_sumocfg
from sbeh_yield.inputs.stations import counts_clock, counts_period, demand_counts, parse_demand, profile_from_counts
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number, resolve_path, table
from sbeh_yield.inputs.vehicles import check_vtypes
from sbeh_yield.inputs.design import available_designs
from sbeh_yield.paths import data_dir

#: Footprint of the paper's trapezoid bump along the road, 2 l_1 + l_2 = 13.66 in [m]
#: (Todaria et al. 2015, Fig. 2); two bumps on one lane closer than this overlap.
BUMP_FOOTPRINT_M = 13.66 * 0.0254

#: vClasses that make a lane drivable for the bumps' purposes.
MOTOR_CLASSES = ("passenger", "private", "taxi", "bus", "coach", "delivery", "truck", "trailer",
                 "emergency", "motorcycle", "evehicle", "custom1", "custom2")

#: SUMO networks store lane speeds in m/s to 2 decimals (30 km/h is 8.33 m/s = 29.99 km/h): a
#: crossing speed may exceed the stored limit by this much [m/s].
SPEED_LIMIT_SLACK_MPS = 0.01

BUMP_COLUMNS = ("bump_id", "lanes", "design", "crossing_speed_kmh")

_TOP_KEYS = {"sumo", "bumps", "run", "begin_s", "end_s", "name", "description", "sources",
             "day_types",  # [day_types.*]: parsed by sbeh_yield.inputs.daytypes
             # assessment tables, parsed by sbeh_yield.inputs.uncertainty, .traffic_factors, .hourly_profile
             "uncertainty", "traffic_factors", "hourly_profile",
             "demand",  # [demand]: parsed by sbeh_yield.inputs.stations
             "clock",  # [clock]: parsed by sbeh_yield.inputs.clock
             "weather"}  # [weather] file: read by sbeh_yield.inputs.weather
_SUMO_KEYS = {"config", "net", "routes", "additional", "begin_s", "end_s"}
_BUMP_KEYS = {"file", "slow_before_m", "slow_after_m", "approach_m", "approach_speed_kmh",
              "no_lane_change_after_m", "match_radius_m"}
_RUN_KEYS = {"seeds"}


@dataclass(frozen=True)
class BumpSettings:
    """How bumps reshape the network around them (all lengths [m], speeds [m/s])."""

    slow_before_m: float = 3.0
    slow_after_m: float = 10.0
    approach_m: float = 15.0
    approach_speed_mps: float | None = None  # None: halfway between crossing and free speed
    no_lane_change_after_m: float = 20.0
    match_radius_m: float = 30.0


@dataclass(frozen=True)
class Scenario:
    """A validated scenario, every table of its ``scenario.toml`` parsed.

    ``bumps`` has one row per bump: ``bump_id, edge, pos_m, lanes`` (the scenario file's text),
    ``design, crossing_speed_kmh, crossing_speed_mps, lane_indexes`` (tuple of ints, resolved),
    ``edge_length_m, edge_speed_mps``, ``x_m, y_m`` (its place in the network's coordinates [m],
    on lane 0); ``designs`` the designs they name, by that name.
    ``day_types`` (:class:`~sbeh_yield.inputs.daytypes.DayType` by name, in file order),
    ``uncertainty``, ``traffic_factors`` and ``hourly_profile`` are the scenario's tables over
    the bundled defaults (``data/``).
    """

    dir: Path
    toml_path: Path
    sumo_config: Path | None
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    begin_s: float
    end_s: float
    step_length_s: float
    ballistic: bool
    seeds: tuple[int, ...]
    bumps: pd.DataFrame
    bump_file: Path
    settings: BumpSettings
    vtypes: pd.DataFrame = field(repr=False)
    name: str = ""
    description: str = ""
    #: The ``[sources]`` table: where the scenario's numbers come from (key -> text).
    sources: dict[str, Any] = field(default_factory=dict, repr=False)
    day_types: dict[str, daytypes.DayType] = field(default_factory=dict, repr=False)
    designs: dict[str, Design] = field(default_factory=dict, repr=False)
    uncertainty: uncertainty_table.Uncertainty | None = field(default=None, repr=False)
    traffic_factors: factor_table.TrafficFactors | None = field(default=None, repr=False)
    hourly_profile: profile_table.HourlyProfile | None = field(default=None, repr=False)
    #: ``[demand]``: how the demand was made and the station counts it must match
    #: (:class:`sbeh_yield.inputs.stations.DemandSpec`); None without the table.
    demand: Any = field(default=None, repr=False)
    #: Options SUMO gets from the scenario's configuration (:mod:`sbeh_yield.inputs.sumocfg`).
    sumo_options: dict[str, str] = field(default_factory=dict, repr=False)
    #: Options of the configuration that the run ignores, with the reason (named in a warning).
    sumo_ignored: dict[str, str] = field(default_factory=dict, repr=False)
    #: The stated clock (``[clock]`` or a command-line override; :func:`with_clock`); None: not stated.
    clock: Clock | None = None
    #: ``[weather] file``: the weather of the solar comparison (None: clear sky).
    weather_file: Path | None = None

    def run_clock(self) -> Clock | None:
        """The clock a run uses: the stated one, else midnight of the reference date for a scenario
        whose own period is whole days (:func:`sbeh_yield.inputs.clock.assumed_clock`), else None."""
        return self.clock if self.clock is not None else assumed_clock(self.begin_s, self.end_s)

    def year_calendar(self) -> "calendar.YearCalendar | None":
        """The calendar of the run clock's year with the day types' dates (None: no clock)."""
        clock = self.run_clock()
        return None if clock is None else calendar.calendar_of(clock, self.day_types)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario folder (or its ``scenario.toml``).

    Raises :class:`InputError` naming the file and item for anything wrong: missing files,
    unknown keys, a bad value in any table, unknown edges or lanes, positions past a lane's end,
    bumps on internal edges, overlapping bumps, a bad design, vTypes with a bad mass or
    ``sbeh.*`` param.
    """
    path = Path(path)
    toml_path = path / "scenario.toml" if path.is_dir() else path
    if not toml_path.is_file():
        raise InputError("scenario file not found", file=toml_path)
    raw = load_toml(toml_path)
    base = toml_path.parent
    check_keys(raw, _TOP_KEYS, file=toml_path)
    name, description, sources = _texts(raw, toml_path, base.name)
    assessment = _assessment_tables(raw, toml_path, name)
    counts = demand_counts(raw.get("demand"), file=toml_path, base=base)  # timestamps may give the clock
    clock = counts_clock(counts, parse_clock(raw.get("clock"), file=toml_path), file=toml_path)
    weather_file = _weather_file(raw, base, toml_path)
    types = daytypes.parse_day_types(raw.get("day_types"), file=toml_path, folder=base, calendar=clock is not None)
    if clock is not None:
        types = _calendar_day_types(types, clock, toml_path)
    sumo = table(raw, "sumo", file=toml_path)
    check_keys(sumo, _SUMO_KEYS, file=toml_path, where="sumo")

    cfg = None
    if "config" in sumo:
        if "net" in sumo or "routes" in sumo:
            raise InputError("give either config or net/routes, not both", file=toml_path,
                             field="sumo")
        cfg = read_sumocfg(_existing(base, sumo["config"], toml_path, "sumo.config"))
        if cfg.net_file is None:
            raise InputError("missing value", file=cfg.path, field="net-file")
    elif "net" not in sumo:
        raise InputError("missing value: give config or net (and routes)", file=toml_path,
                         field="sumo")

    net = _existing(base, sumo["net"], toml_path, "sumo.net") if cfg is None else cfg.net_file
    routes = (_file_list(base, sumo.get("routes", []), toml_path, "sumo.routes") if cfg is None
              else cfg.route_files)
    adds = cfg.additional_files if cfg is not None else ()
    adds = adds + _file_list(base, sumo.get("additional", []), toml_path, "sumo.additional")

    begin_s, end_s = _period(raw, sumo, cfg, toml_path)
    step = cfg.step_length_s if cfg is not None else 1.0
    ballistic = cfg.ballistic if cfg is not None else False

    seeds = _seeds(table(raw, "run", file=toml_path, required=False), cfg, toml_path)

    btab = table(raw, "bumps", file=toml_path)
    check_keys(btab, _BUMP_KEYS, file=toml_path, where="bumps")
    settings = _settings(btab, toml_path)
    if "file" not in btab:
        raise InputError("missing value", file=toml_path, field="bumps.file")
    bump_file = _existing(base, btab["file"], toml_path, "bumps.file")

    import sumolib  # heavy; only needed here

    try:
        # what the bump checks need: edges and lanes (internal edges are refused by their
        # ':' id); no junction internals, connections or signal programs (half the read)
        netobj = sumolib.net.readNet(str(net), withInternal=False, withConnections=False,
                                     withPrograms=False, withFoes=False,
                                     withPedestrianConnections=False)
    except Exception as err:  # sumolib raises assorted errors on bad files
        _parse_xml(net)  # a malformed file says so
        raise InputError(f"not a readable SUMO network ({type(err).__name__}: {err})",
                         file=net) from None
    bumps = read_bumps(bump_file, netobj, settings, base=base)
    demand = parse_demand(raw.get("demand"), file=toml_path, base=base, net=netobj, bumps=bumps, route_files=routes,
                          counts=counts)
    if demand is not None and demand.needs_routes:
        begin_s, end_s = counts_period(demand.counts, begin_s, end_s)
        demand, assessment["hourly_profile"] = _counts_profile(demand, assessment["hourly_profile"],
                                                               "hourly_profile" in raw, toml_path)
    designs = {d: load_design(d) for d in sorted(set(bumps["design"]))}
    vtypes = read_vtypes(list(routes) + list(adds))
    check_vtypes(vtypes)
    types = {n: _with_vtypes(d, adds) for n, d in types.items()}
    return Scenario(clock=clock, weather_file=weather_file, dir=base, toml_path=toml_path,
                    sumo_config=cfg.path if cfg is not None else None, net_file=net,
                    route_files=tuple(routes), additional_files=tuple(adds), begin_s=begin_s,
                    end_s=end_s, step_length_s=step, ballistic=ballistic,
                    seeds=seeds, bumps=bumps, bump_file=bump_file,
                    settings=settings, vtypes=vtypes, name=name, description=description,
                    sources=sources, day_types=types, designs=designs, **assessment, demand=demand,
                    sumo_options=dict(cfg.options) if cfg is not None else {},
                    sumo_ignored=dict(cfg.ignored) if cfg is not None else {})


def _counts_profile(demand, profile: profile_table.HourlyProfile, stated: bool, file: Path):
    """Counts of a whole day give the hourly profile (named ``counts``) in place of the default
    one; a stated ``[hourly_profile]`` is kept, with a note."""
    shares = profile_from_counts(demand.counts)
    if shares is None:
        return demand, profile
    if stated:
        note = (f"the counts of {demand.counts.path.name} cover the whole day, but {file.name} states its "
                f"[hourly_profile] ({profile.name}), which is kept")
        return dataclasses.replace(demand, notes=(*demand.notes, note)), profile
    return demand, profile_table.HourlyProfile("counts", tuple(x / sum(shares) for x in shares),
                                               f"{demand.counts.path}: each hour's share of the day's counts")


def with_clock(scenario: Scenario, clock: Clock | None) -> Scenario:
    """The scenario on another stated clock (a command-line ``--start``): its day types' unstated
    days a year counted on the new clock's calendar."""
    if clock is None or clock == scenario.clock:
        return scenario
    return dataclasses.replace(scenario, clock=clock,
                               day_types=_calendar_day_types(scenario.day_types, clock, scenario.toml_path))


def _calendar_day_types(types: dict, clock: Clock, file: Path) -> dict:
    """Day types on a stated clock: each must say which dates it stands for; unstated days a year
    are the calendar's counts (at most 366 in all)."""
    calendar.check_day_types(types, file=file)
    out = calendar.apply_calendar(types, calendar.calendar_of(clock, types))
    total = sum(d.days_per_year for d in out.values())
    if total > daytypes.MAX_DAYS_PER_YEAR:
        raise InputError(f"days_per_year add up to {total:g} on the calendar of {clock.year} "
                         f"(at most {daytypes.MAX_DAYS_PER_YEAR:g})", file=file, field="day_types")
    return out


def _weather_file(raw: dict, base: Path, file: Path) -> Path | None:
    """``[weather] file`` (relative to the scenario folder), checked to exist (read when the report is made)."""
    weather = table(raw, "weather", file=file, required=False)
    check_keys(weather, {"file"}, file=file, where="weather")
    return _existing(base, weather["file"], file, "weather.file") if "file" in weather else None


def _texts(raw: dict, file: Path, folder_name: str) -> tuple[str, str, dict]:
    """``name`` (default: the folder's), ``description`` and the ``[sources]`` table."""
    name, description = raw.get("name", folder_name), raw.get("description", "")
    for key, value in (("name", name), ("description", description)):
        if not isinstance(value, str):
            raise InputError(f"expected a text, got {value!r}", file=file, field=key)
    sources = table(raw, "sources", file=file, required=False)
    return name, description, dict(sources)


def _assessment_tables(raw: dict, file: Path, name: str) -> dict:
    """The scenario's ``[uncertainty]``, ``[traffic_factors]`` and ``[hourly_profile]`` over the
    bundled defaults, parsed by their own modules in :mod:`sbeh_yield.inputs`."""
    uncertainty = uncertainty_table.load_uncertainty()
    if "uncertainty" in raw:
        uncertainty = uncertainty_table.parse_uncertainty(raw["uncertainty"], file=file, base=uncertainty)
    factors = factor_table.load_traffic_factors()
    if "traffic_factors" in raw:
        factors = factor_table.parse_traffic_factors(raw["traffic_factors"], file=file, base=factors,
                                                  where="traffic_factors")
    profile = profile_table.parse_hourly_profile(raw.get("hourly_profile"), file=file, scenario_name=name)
    return {"uncertainty": uncertainty, "traffic_factors": factors, "hourly_profile": profile}


def _seeds(run: dict, cfg: SumoConfig | None, file: Path) -> tuple[int, ...]:
    """``[run] seeds`` (default: the configuration's own seed, else 1), each a SUMO seed, at most
    as many as :func:`sbeh_yield.inputs.validate.check_seed_count` allows."""
    check_keys(run, _RUN_KEYS, file=file, where="run")
    seeds = run.get("seeds", [cfg.seed if cfg is not None and cfg.seed is not None else 1])
    if (not isinstance(seeds, list) or not seeds
            or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds)):
        raise InputError(f"expected a non-empty list of integers >= 0, got {seeds!r}",
                         file=file, field="run.seeds")
    try:
        check_seed_count(len(seeds), "run.seeds")
        for i, s in enumerate(seeds):
            check_seed(s, f"run.seeds[{i}]")
    except InputError as err:
        raise InputError(err.detail, file=file, field=err.field) from None
    return tuple(int(s) for s in seeds)


def _with_vtypes(day_type: daytypes.DayType, additional_files) -> daytypes.DayType:
    """A day type with its own route files, with their vTypes (checked) beside it."""
    if day_type.route_files is None:
        return day_type
    vtypes = read_vtypes([*day_type.route_files, *additional_files])
    check_vtypes(vtypes)
    return dataclasses.replace(day_type, vtypes=vtypes)


# --- scenario.toml pieces ------------------------------------------------------------------

def _existing(base: Path, rel: Any, file: Path, fieldname: str) -> Path:
    if not isinstance(rel, str) or not rel.strip():
        raise InputError(f"expected a file name, got {rel!r}", file=file, field=fieldname)
    p = resolve_path(base / rel, file, fieldname)
    if not p.is_file():
        raise InputError(f"file not found: {p}", file=file, field=fieldname)
    return p


def _file_list(base: Path, value: Any, file: Path, fieldname: str) -> tuple[Path, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list):
        raise InputError(f"expected a list of file names, got {value!r}", file=file,
                         field=fieldname)
    return tuple(_existing(base, v, file, f"{fieldname}[{i}]") for i, v in enumerate(value))


def _settings(btab: dict, file: Path) -> BumpSettings:
    d = BumpSettings()
    kw = {}
    for key in ("slow_before_m", "slow_after_m", "approach_m", "no_lane_change_after_m"):
        kw[key] = number(btab, key, file=file, where="bumps", minimum=0.0,
                         default=getattr(d, key))
    kw["match_radius_m"] = number(btab, "match_radius_m", file=file, where="bumps",
                                  positive=True, default=d.match_radius_m)
    if "approach_speed_kmh" in btab:
        kw["approach_speed_mps"] = number(btab, "approach_speed_kmh", file=file, where="bumps",
                                          positive=True) / 3.6
    if kw["slow_before_m"] <= 0 or kw["slow_after_m"] <= 0:
        raise InputError("slow_before_m and slow_after_m must be > 0", file=file, field="bumps")
    return BumpSettings(**kw)


def _period(raw: dict, sumo: dict, cfg: SumoConfig | None, file: Path) -> tuple[float, float]:
    out = []
    for key, cfg_value in (("begin_s", cfg.begin_s if cfg else None),
                           ("end_s", cfg.end_s if cfg else None)):
        if key in raw and key in sumo:
            raise InputError("given twice (top level and [sumo])", file=file, field=key)
        tab, where = (sumo, "sumo") if key in sumo else (raw, "")
        if key in tab:
            out.append(number(tab, key, file=file, where=where, minimum=0.0))
        elif cfg_value is not None:
            out.append(cfg_value)
        elif key == "begin_s":
            out.append(0.0)
        else:
            raise InputError("missing value (the simulated period's end)", file=file,
                             field="sumo.end_s")
    if out[1] <= out[0]:
        raise InputError(f"end_s ({out[1]:g}) must be after begin_s ({out[0]:g})", file=file,
                         field="end_s")
    bounds.check_period(out[0], out[1], file=file)
    return out[0], out[1]


# --- SUMO configuration ----------------------------------------------------------------------

def open_xml(path: Path):
    """A binary file object of an XML file, gunzipped if its name ends with ``.gz`` (as SUMO)."""
    return gzip.open(path, "rb") if str(path).endswith(".gz") else open(path, "rb")


def _parse_xml(path: Path) -> ET.Element:
    try:
        with open_xml(path) as fh:
            return ET.parse(fh).getroot()
    except ET.ParseError as err:
        raise InputError(f"malformed XML ({err})", file=path) from None
    except OSError as err:
        raise InputError(f"cannot read ({err.strerror})", file=path) from None


# --- vehicle types ---------------------------------------------------------------------------

def _vtype_elements(fh) -> list[tuple[dict, dict]]:
    """``(attributes, params)`` of every vType of an XML stream, in document order.

    expat with handlers for these elements only (no tree is built: a third of the time of
    ``ElementTree.iterparse`` on route files, which are mostly vehicles); the whole stream is
    still parsed, so a malformed file raises ``xml.parsers.expat.ExpatError``.
    """
    found: list[tuple[dict, dict]] = []
    depth = [0]  # open elements inside the current vType (0: not in one)

    def start(tag: str, attrs: dict) -> None:
        if depth[0]:
            depth[0] += 1
            if tag == "param":
                found[-1][1][attrs.get("key", "")] = attrs.get("value", "")
        elif tag == "vType":
            found.append((attrs, {}))
            depth[0] = 1

    def end(tag: str) -> None:
        if depth[0]:
            depth[0] -= 1

    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.ParseFile(fh)
    return found


def _vtype_row(attrs: dict, params: dict, path: Path) -> dict:
    vid = attrs.get("id", "")
    row = {"vtype_id": vid, "vclass": attrs.get("vClass"), "file": str(path), "params": params}
    for attr, col in (("mass", "mass_kg"), ("length", "length_m")):
        text = attrs.get(attr)
        value = math.nan
        if text is not None:
            try:
                value = float(text)
            except ValueError:
                value = -1.0
            if not math.isfinite(value) or value < 0 or (attr == "length" and value == 0):
                raise InputError(f"{attr} must be a positive number, got {text!r}", file=path,
                                 field=f"vType {vid!r}")
        row[col] = value
    return row


def read_vtypes(files: list[Path]) -> pd.DataFrame:
    """vType definitions found in route/additional files.

    Columns: ``vtype_id, vclass`` (None if unset), ``length_m, mass_kg`` (NaN if unset),
    ``params`` (dict of ``<param>`` entries), ``file``. A negative or non-numeric mass or length
    is an :class:`InputError` naming the file and vType.
    """
    rows = []
    for path in files:
        try:
            with open_xml(path) as fh:
                found = _vtype_elements(fh)
        except xml.parsers.expat.ExpatError as err:
            raise InputError(f"malformed XML ({err})", file=path) from None
        rows += [_vtype_row(attrs, params, path) for attrs, params in found]
    cols = ["vtype_id", "vclass", "length_m", "mass_kg", "params", "file"]
    return pd.DataFrame(rows, columns=cols)


# --- bumps -----------------------------------------------------------------------------------

def read_bumps(path: Path, net, settings: BumpSettings = BumpSettings(),
               defaults: dict[str, str] | None = None, base: Path | None = None) -> pd.DataFrame:
    """Read and validate the bump CSV against the network ``net`` (a sumolib net).

    Ids are opaque (``#`` inside a cell is text; a line starting with ``#`` is a comment, see
    :mod:`sbeh_yield.inputs.csvtable`). An optional ``osm_id`` column (the OpenStreetMap
    element a bump came from) is kept; other extra columns are ignored. ``defaults`` fills
    columns the file does not have (column -> cell text).

    A ``design`` naming a file (``*.toml`` or a path) is resolved against ``base`` (the scenario
    folder; default the bump file's folder) and stored absolute; a bare name must be a bundled
    design. A row with both ``edge,pos_m`` and ``lon,lat`` must agree within
    ``settings.match_radius_m``; ``crossing_speed_kmh`` must lie in its plausible range
    (:mod:`sbeh_yield.bounds`) and not above the speed limit of the bump's lanes.
    """
    df = read_csv_table(path)
    for col, text in (defaults or {}).items():
        if col not in df.columns:
            df[col] = text
    missing = [c for c in BUMP_COLUMNS if c not in df.columns]
    has_edge = {"edge", "pos_m"} <= set(df.columns)
    has_geo = {"lon", "lat"} <= set(df.columns)
    if not (has_edge or has_geo):
        missing += ["edge,pos_m (or lon,lat)"]
    if missing:
        raise InputError(f"missing column(s): {', '.join(missing)}", file=path)
    if df.empty:
        raise InputError("no bumps", file=path)
    base = Path(path).parent if base is None else Path(base)
    rows = [_bump_row(r, r[LINE], path, net, settings, has_edge, has_geo, base)
            for r in df.to_dict("records")]
    out = pd.DataFrame(rows)
    if "osm_id" in df.columns:
        out["osm_id"] = df["osm_id"].to_numpy()
    dup = out["bump_id"][out["bump_id"].duplicated()]
    if len(dup):
        raise InputError("duplicate bump_id", file=path, field=f"bump {dup.iloc[0]!r}")
    _check_overlaps(out, path)
    return out


def _bump_row(r: dict, line: int, path: Path, net, settings, has_edge, has_geo, base: Path) -> dict:
    bid = r["bump_id"].strip()
    item = f"line {line} (bump {bid!r})"
    if not bid:
        raise InputError("empty bump_id", file=path, field=f"line {line}")
    edge_id = r.get("edge", "").strip() if has_edge else ""
    edge_given = bool(edge_id)
    if edge_id:
        pos = _csv_number(r.get("pos_m", ""), path, item, "pos_m")
    elif has_geo and r.get("lon", "").strip():
        edge_id, pos = _match_lonlat(r, path, item, net, settings)
    else:
        raise InputError("give edge and pos_m, or lon and lat", file=path, field=item)
    if edge_id.startswith(":"):
        raise InputError(f"edge {edge_id!r} is an internal (junction) edge", file=path,
                         field=item)
    if not net.hasEdge(edge_id):
        raise InputError(f"unknown edge {edge_id!r}", file=path, field=item)
    edge = net.getEdge(edge_id)
    if edge.getFunction() == "internal":
        raise InputError(f"edge {edge_id!r} is an internal (junction) edge", file=path,
                         field=item)
    length = edge.getLength()
    if pos < 0 or pos >= length:
        raise InputError(f"pos_m {pos:g} is outside the lane (length {length:g} m)", file=path,
                         field=item)
    lanes = _lanes(r["lanes"], edge, path, item)
    if edge_given and has_geo and r.get("lon", "").strip():
        _check_lonlat_agrees(r, path, item, net, edge, lanes, pos, settings)
    speed_kmh = _csv_number(r["crossing_speed_kmh"], path, item, "crossing_speed_kmh")
    if speed_kmh <= 0:
        raise InputError(f"crossing_speed_kmh must be > 0, got {speed_kmh:g}", file=path,
                         field=item)
    bounds.check("bump.crossing_speed_kmh", speed_kmh, file=path, field=f"{item}, crossing_speed_kmh")
    limit_mps = max(edge.getLanes()[i].getSpeed() for i in lanes)
    if speed_kmh / 3.6 > limit_mps + SPEED_LIMIT_SLACK_MPS:
        raise InputError(f"crossing_speed_kmh {speed_kmh:g} is above the speed limit of its lane(s), "
                         f"{limit_mps * 3.6:.1f} km/h", file=path, field=f"{item}, crossing_speed_kmh")
    design = _bump_design(r["design"].strip(), base, path, item)
    from sumolib.geomhelper import positionAtShapeOffset  # sumolib: loaded with the network

    x_m, y_m = positionAtShapeOffset(edge.getLane(0).getShape(), pos)
    return {"bump_id": bid, "edge": edge_id, "pos_m": pos, "lanes": r["lanes"].strip(),
            "design": design, "crossing_speed_kmh": speed_kmh,
            "crossing_speed_mps": speed_kmh / 3.6, "lane_indexes": lanes,
            "edge_length_m": length, "edge_speed_mps": edge.getSpeed(), "x_m": float(x_m), "y_m": float(y_m)}


def _bump_design(design: str, base: Path, path: Path, item: str) -> str:
    """A bump's design: a bundled name as it is, a file resolved against the scenario folder."""

    if not design:
        raise InputError("empty design", file=path, field=item)
    if design.endswith(".toml") or "/" in design or "\\" in design:
        p = Path(design)
        p = p if p.is_absolute() else base / p
        try:
            ok = p.is_file()
        except OSError:
            ok = False
        if not ok:
            raise InputError(f"design file not found: {p}", file=path, field=f"{item}, design")
        return str(p.resolve())
    if not (data_dir() / "designs" / f"{design}.toml").is_file():
        raise InputError(f"unknown design {design!r} (bundled: {', '.join(available_designs())}; "
                         "or a .toml file relative to the scenario folder)", file=path, field=f"{item}, design")
    return design


#: A bump given by edge,pos_m and by lon,lat: the two places may differ by at most
#: ``match_radius_m`` (default 30 m, the radius lon/lat are matched to lanes in): consumer GPS
#: is within ~5 m (GPS.gov, "GPS accuracy"), maps and lane centre lines add some metres.
def _check_lonlat_agrees(r: dict, path: Path, item: str, net, edge, lanes, pos: float, settings) -> None:
    from sumolib import geomhelper

    lon = _csv_number(r["lon"], path, item, "lon")
    lat = _csv_number(r.get("lat", ""), path, item, "lat")
    if not net.hasGeoProj():
        raise InputError("lon/lat given but the network has no projection", file=path, field=item)
    try:
        x, y = net.convertLonLat2XY(lon, lat)
    except (RuntimeError, ImportError) as err:
        raise InputError(f"cannot convert lon/lat ({err})", file=path, field=item) from None
    shape = edge.getLanes()[lanes[0]].getShape()  # the bump's x,y on its first lane
    bx, by = geomhelper.positionAtShapeOffset(shape, pos * geomhelper.polyLength(shape)
                                              / edge.getLanes()[lanes[0]].getLength())
    dist = math.hypot(x - bx, y - by)
    if dist > settings.match_radius_m:
        raise InputError(f"edge {edge.getID()!r} pos_m {pos:g} and lon {lon:g}, lat {lat:g} are {dist:.4g} m apart "
                         f"(at most bumps.match_radius_m = {settings.match_radius_m:g} m); give one or make them agree",
                         file=path, field=item)


def _csv_number(text: str, path: Path, item: str, col: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{col}: expected a number, got {text!r}", file=path,
                         field=item) from None
    if not math.isfinite(value):
        raise InputError(f"{col}: must be finite, got {text!r}", file=path, field=item)
    return value


def _drivable(lane) -> bool:
    return any(lane.allows(c) for c in MOTOR_CLASSES)


def _lanes(text: str, edge, path: Path, item: str) -> tuple[int, ...]:
    text = text.strip()
    lanes = edge.getLanes()
    if text.lower() == "all":
        idx = tuple(i for i, lane in enumerate(lanes) if _drivable(lane))
        if not idx:
            raise InputError(f"edge {edge.getID()!r} has no drivable lane", file=path, field=item)
        return idx
    out = []
    for part in text.split(";"):
        try:
            i = int(part)
        except ValueError:
            raise InputError(f"lanes: expected 'all' or indexes like 0;1, got {text!r}",
                             file=path, field=item) from None
        if not 0 <= i < len(lanes):
            raise InputError(f"unknown lane {edge.getID()}_{i} (edge has {len(lanes)} lanes)",
                             file=path, field=item)
        if not _drivable(lanes[i]):
            raise InputError(f"lane {edge.getID()}_{i} is not drivable", file=path, field=item)
        if i in out:
            raise InputError(f"lane {i} given twice", file=path, field=item)
        out.append(i)
    return tuple(sorted(out))


def _match_lonlat(r: dict, path: Path, item: str, net, settings) -> tuple[str, float]:
    lon = _csv_number(r["lon"], path, item, "lon")
    lat = _csv_number(r.get("lat", ""), path, item, "lat")
    if not net.hasGeoProj():
        raise InputError("lon/lat given but the network has no projection", file=path,
                         field=item)
    try:
        x, y = net.convertLonLat2XY(lon, lat)
    except (RuntimeError, ImportError) as err:  # sumolib needs pyproj for this
        raise InputError(f"cannot convert lon/lat ({err})", file=path, field=item) from None
    best = None
    with warnings.catch_warnings():  # "rtree not available, brute-force fallback"
        warnings.simplefilter("ignore", UserWarning)
        near = net.getNeighboringLanes(x, y, settings.match_radius_m, includeJunctions=False)
    for lane, dist in near:
        if lane.getEdge().getFunction() == "internal" or not _drivable(lane):
            continue
        if best is None or dist < best[1]:
            best = (lane, dist)
    if best is None:
        raise InputError(f"no drivable lane within {settings.match_radius_m:g} m of "
                         f"lon {lon:g}, lat {lat:g}", file=path, field=item)
    pos, _ = best[0].getClosestLanePosAndDist((x, y))
    return best[0].getEdge().getID(), min(float(pos), best[0].getLength() - 1e-3)


def _check_overlaps(bumps: pd.DataFrame, path: Path) -> None:
    for edge, grp in bumps.groupby("edge", sort=False):
        recs = grp.sort_values("pos_m").to_dict("records")
        for i, a in enumerate(recs):
            for b in recs[i + 1:]:
                if b["pos_m"] - a["pos_m"] >= BUMP_FOOTPRINT_M:
                    break
                if set(a["lane_indexes"]) & set(b["lane_indexes"]):
                    raise InputError(f"overlaps bump {a['bump_id']!r} on edge {edge!r} "
                                     f"({abs(b['pos_m'] - a['pos_m']):.3g} m apart, footprint "
                                     f"{BUMP_FOOTPRINT_M:.3g} m)", file=path,
                                     field=f"bump {b['bump_id']!r}")


def lane_rows(bumps: pd.DataFrame) -> pd.DataFrame:
    """One row per (bump, lane): ``bump_id, edge, lane_index, pos_m, crossing_speed_mps``."""
    rows = [{"bump_id": b.bump_id, "edge": b.edge, "lane_index": int(i), "pos_m": b.pos_m,
             "crossing_speed_mps": b.crossing_speed_mps}
            for b in bumps.itertuples() for i in b.lane_indexes]
    return pd.DataFrame(rows)


__all__ = ["Scenario", "BumpSettings", "load_scenario", "with_clock", "read_bumps", "read_vtypes", "resolve_path",
           "read_sumocfg", "lane_rows", "BUMP_FOOTPRINT_M"]
