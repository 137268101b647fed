"""Vehicle classes and axle models: a SUMO vType becomes a list of axles (offset, load, axle model).

Data lives in ``data/vehicle_classes.toml`` (classes) and ``data/vehicles/<name>.toml`` (axle
models, the paper's quarter car doubled for an axle's two wheels). A vType can override the class
with SUMO's ``mass`` attribute and with these ``<param key="sbeh.*" value="..."/>`` entries:

``sbeh.class``
    class key, e.g. ``suv`` or ``articulated_truck`` (overrides the vClass mapping).
``sbeh.mass_kg``
    fixed mass of every vehicle of the type [kg].
``sbeh.mass_range_kg``
    ``"lightest heaviest"`` [kg]; masses are drawn in this range with the class's Beta shape.
``sbeh.axle_offsets_m``
    ``"1.0 3.7"``: each axle's distance behind the front bumper [m], increasing.
``sbeh.axle_load_shares``
    ``"0.6 0.4"``: share of the mass per axle, positive, summing to 1.
``sbeh.axle_models``
    ``"car-front car-rear"``: axle model names (``data/vehicles/<name>.toml``).

Mass precedence: ``sbeh.mass_kg`` > ``sbeh.mass_range_kg`` > the vType's ``mass`` > the class
draw. Other ``sbeh.*`` keys are refused (a typo must not fall back silently); params without the
``sbeh.`` prefix are ignored.
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.validate import check_seed
from sbeh_yield.paths import data_dir
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number

AXLE_KEYS = ("sprung_mass_kg", "unsprung_mass_kg", "suspension_stiffness_n_per_m",
             "suspension_damping_ns_per_m", "tire_stiffness_n_per_m")
#: Text keys of an axle model's ``[axle]`` table and their allowed values (docs/physics.md).
AXLE_CHOICES = {"suspension": ("steel", "air"), "tire": ("point", "enveloping")}
#: The tire's unloaded radius [m] (sets the contact length of the enveloping tire; its plausible
#: range is ``axle.tire_unloaded_radius_m`` of :mod:`sbeh_yield.bounds`).
TIRE_RADIUS_KEY = "tire_unloaded_radius_m"
CLASS_KEYS = ("description", "vclasses", "length_m", "curb_mass_kg", "mass_range_kg", "mass_shape",
              "axle_offsets_m", "load_shares_empty", "load_shares_laden", "axle_models")
SBEH_PARAMS = ("sbeh.class", "sbeh.mass_kg", "sbeh.mass_range_kg", "sbeh.axle_offsets_m",
               "sbeh.axle_load_shares", "sbeh.axle_models")

#: A vType classed ``passenger_car``, ``van`` or ``emergency`` (SUMO's default vClass is passenger,
#: and many scenarios never set it; long emergency types are fire engines) that is longer than
#: this is a ``rigid_truck`` [m].
RIGID_TRUCK_FROM_M = 7.0
#: A ``passenger_car``, ``van`` or ``rigid_truck`` longer than this is an ``articulated_truck`` [m].
ARTICULATED_FROM_M = 12.0
#: Floor on the speed used for axle arrival times (a vehicle creeping over the bump) [m/s].
MIN_AXLE_SPEED_MPS = 0.1
SHARE_TOLERANCE = 1e-6

_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


@dataclass(frozen=True)
class AxleModel:
    """One axle: the paper's quarter car doubled for its two wheels (one wheel on a motorcycle).

    ``sprung_mass_kg`` is the reference load at which ``suspension_stiffness_n_per_m`` and
    ``suspension_damping_ns_per_m`` hold; in a crossing the axle load decides the sprung mass
    and ``suspension`` how the suspension follows it (:func:`sbeh_yield.harvest.tire.axle_at_load`).
    ``tire`` is the contact model (``point``: the paper's point follower; ``enveloping``: a
    contact patch whose length follows from ``tire_unloaded_radius_m`` and the tire deflection);
    a file that names none gets the project's default (:func:`default_tire`).
    """

    name: str
    sprung_mass_kg: float
    unsprung_mass_kg: float
    suspension_stiffness_n_per_m: float
    suspension_damping_ns_per_m: float
    tire_stiffness_n_per_m: float
    suspension: str = "steel"
    tire: str = "point"
    tire_unloaded_radius_m: float = 0.0


@dataclass(frozen=True)
class VehicleClass:
    """A vehicle class from ``data/vehicle_classes.toml`` (see the file's header for the keys)."""

    key: str
    description: str
    vclasses: tuple[str, ...]
    length_m: float
    curb_mass_kg: float
    mass_range_kg: tuple[float, float]
    mass_shape: tuple[float, float]
    axle_offsets_m: tuple[float, ...]
    load_shares_empty: tuple[float, ...]
    load_shares_laden: tuple[float, ...]
    axle_models: tuple[str, ...]

    @property
    def axle_count(self) -> int:
        return len(self.axle_offsets_m)


@dataclass(frozen=True)
class VehicleAxles:
    """One vehicle's axles: mass [kg]; per axle the offset behind the front bumper [m] (front
    axle first), the static load [kg] (they sum to ``mass_kg``) and the axle model name."""

    mass_kg: float
    offsets_m: tuple[float, ...]
    loads_kg: tuple[float, ...]
    models: tuple[str, ...]

    @property
    def axle_count(self) -> int:
        return len(self.offsets_m)


# ----------------------------------------------------------------------------- axle models

def _model_path(name_or_path: str, base: Path | None = None) -> Path:
    text = str(name_or_path)
    if text.endswith(".toml") or "/" in text or "\\" in text:
        path = Path(text)
        return path if path.is_absolute() or base is None else base / path
    if not _NAME.match(text):
        raise InputError(f"not an axle model name: {text!r}", field="axle model")
    return data_dir() / "vehicles" / f"{text}.toml"


def load_axle_model(name_or_path: str) -> AxleModel:
    """Read and validate an axle model: a name (``data/vehicles/<name>.toml``) or a TOML path.

    Every ``[axle]`` value must be a finite number > 0 and carry a non-empty ``[sources]``
    string; unknown keys are refused. Errors are one-line :class:`InputError` naming file and field.
    A file is read once while it is unchanged (its modification time and size key the cache): the
    sensitivity asks for each model of a sample once per perturbation.
    """
    path = _model_path(name_or_path)
    try:
        stat = path.stat()
    except OSError:
        return _read_axle_model(path)  # its own error names the file
    return _read_axle_model_once(str(path), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=256)
def _read_axle_model_once(path: str, mtime_ns: int, size: int) -> AxleModel:
    return _read_axle_model(Path(path))


def _read_axle_model(path: Path) -> AxleModel:
    doc = load_toml(path)
    check_keys(doc, ("description", "axle", "sources"), file=path)
    if not isinstance(doc.get("description"), str) or not doc["description"].strip():
        raise InputError("missing or empty text", file=path, field="description")
    for table in ("axle", "sources"):
        if not isinstance(doc.get(table), dict):
            raise InputError("missing table", file=path, field=f"[{table}]")
    axle, sources = doc["axle"], doc["sources"]
    keys = AXLE_KEYS + tuple(AXLE_CHOICES) + (TIRE_RADIUS_KEY,)
    check_keys(axle, keys, file=path, where="axle")
    check_keys(sources, keys, file=path, where="sources")
    values: dict = {k: number(axle, k, file=path, where="axle", positive=True) for k in AXLE_KEYS}
    for key, allowed in AXLE_CHOICES.items():
        value = axle.get(key, default_tire() if key == "tire" else None)
        if value not in allowed:
            raise InputError(f"must be one of {', '.join(allowed)}, got {value!r}", file=path, field=f"axle.{key}")
        values[key] = value
    values[TIRE_RADIUS_KEY] = number(axle, TIRE_RADIUS_KEY, file=path, where="axle", positive=True)
    for key in keys:
        if key == "tire" and key not in axle:
            continue   # the project's default tire, sourced in data/tires.toml
        src = sources.get(key)
        if not isinstance(src, str) or not src.strip():
            raise InputError("every [axle] value needs a source string", file=path, field=f"sources.{key}")
    model = AxleModel(name=path.stem, **values)
    bounds.check_axle_model(model, path)
    return model


@lru_cache(maxsize=1)
def default_tire() -> str:
    """The tire contact model an axle model file that names none gets: ``[default] model`` of
    ``data/tires.toml`` (the one the public measurements support, docs/validation.md)."""
    path = data_dir() / "tires.toml"
    model = (load_toml(path).get("default") or {}).get("model")
    if model not in AXLE_CHOICES["tire"]:
        raise InputError(f"must be one of {', '.join(AXLE_CHOICES['tire'])}, got {model!r}", file=path,
                         field="default.model")
    return model


# ----------------------------------------------------------------------------- classes

def _number_list(table: dict, key: str, *, file, where: str, length: int | None = None,
                 minimum: float | None = None, positive: bool = False) -> tuple[float, ...]:
    field = f"{where}.{key}"
    raw = table.get(key)
    if not isinstance(raw, list) or not raw:
        raise InputError("expected a non-empty list of numbers", file=file, field=field)
    if length is not None and len(raw) != length:
        raise InputError(f"expected {length} values, got {len(raw)}", file=file, field=field)
    probe = {f"{key}[{i}]": v for i, v in enumerate(raw)}
    return tuple(number(probe, k, file=file, where=where, minimum=minimum, positive=positive) for k in probe)


def _check_shares(shares: tuple[float, ...], *, file, field: str) -> None:
    total = math.fsum(shares)
    if abs(total - 1.0) > SHARE_TOLERANCE:
        raise InputError(f"shares must sum to 1, got {total:.9g}", file=file, field=field)


def _check_offsets(offsets, *, file, field: str, length_m: float | None = None) -> None:
    if any(b <= a for a, b in zip(offsets, offsets[1:])):
        raise InputError("axle offsets must increase from the front axle backward", file=file, field=field)
    if length_m is not None and offsets[-1] > length_m:
        raise InputError(f"last axle at {offsets[-1]:g} m is behind the vehicle's rear "
                         f"(length {length_m:g} m)", file=file, field=field)


def _check_axle_loads(mass_lo: float, mass_hi: float, shares_lo, shares_hi, models, *, file, field) -> None:
    """Each axle must carry more than its own unsprung mass at both ends of the mass range."""
    for mass, shares in ((mass_lo, shares_lo), (mass_hi, shares_hi)):
        for i, (share, name) in enumerate(zip(shares, models)):
            unsprung = load_axle_model(name).unsprung_mass_kg
            if share * mass <= unsprung:
                raise InputError(f"axle {i} carries {share * mass:.0f} kg at a vehicle mass of {mass:.0f} kg, "
                                 f"not more than the {unsprung:g} kg unsprung mass of axle model {name!r}",
                                 file=file, field=field)


def _parse_class(key: str, table: dict, path: Path) -> VehicleClass:
    where = key
    allowed = CLASS_KEYS + ("sources",)
    check_keys(table, allowed, file=path, where=where)
    for k in CLASS_KEYS:
        if k not in table:
            raise InputError("missing value", file=path, field=f"{where}.{k}")
    if not isinstance(table["description"], str) or not table["description"].strip():
        raise InputError("expected a non-empty text", file=path, field=f"{where}.description")
    vclasses = table["vclasses"]
    if not isinstance(vclasses, list) or not all(isinstance(v, str) and v for v in vclasses):
        raise InputError("expected a list of SUMO vClass names", file=path, field=f"{where}.vclasses")
    length_m = number(table, "length_m", file=path, where=where, positive=True)
    curb = number(table, "curb_mass_kg", file=path, where=where, positive=True)
    lo, hi = _number_list(table, "mass_range_kg", file=path, where=where, length=2, positive=True)
    if hi < lo:
        raise InputError(f"heaviest {hi:g} kg is below lightest {lo:g} kg", file=path, field=f"{where}.mass_range_kg")
    shape = _number_list(table, "mass_shape", file=path, where=where, length=2, positive=True)
    offsets = _number_list(table, "axle_offsets_m", file=path, where=where, minimum=0.0)
    _check_offsets(offsets, file=path, field=f"{where}.axle_offsets_m", length_m=length_m)
    n = len(offsets)
    shares = {}
    for k in ("load_shares_empty", "load_shares_laden"):
        shares[k] = _number_list(table, k, file=path, where=where, length=n, positive=True)
        _check_shares(shares[k], file=path, field=f"{where}.{k}")
    models = table["axle_models"]
    if not isinstance(models, list) or len(models) != n or not all(isinstance(m, str) for m in models):
        raise InputError(f"expected {n} axle model names, one per axle", file=path, field=f"{where}.axle_models")
    resolved = []
    for i, name in enumerate(models):
        model_path = _model_path(name, base=path.parent)
        if not model_path.is_file():
            raise InputError(f"axle model {name!r} not found ({model_path})", file=path,
                             field=f"{where}.axle_models[{i}]")
        load_axle_model(str(model_path))  # its own errors name the model file
        resolved.append(name if model_path.parent == data_dir() / "vehicles" and model_path.stem == name
                        else str(model_path.resolve()))
    _check_axle_loads(lo, hi, shares["load_shares_empty"], shares["load_shares_laden"], resolved,
                      file=path, field=f"{where}.load_shares_empty")
    sources = table.get("sources")
    if not isinstance(sources, dict):
        raise InputError("missing table: every value needs a source", file=path, field=f"[{where}.sources]")
    check_keys(sources, CLASS_KEYS, file=path, where=f"{where}.sources")
    for k in CLASS_KEYS:
        if not isinstance(sources.get(k), str) or not sources[k].strip():
            raise InputError("missing source string", file=path, field=f"{where}.sources.{k}")
    vc = VehicleClass(key=key, description=table["description"], vclasses=tuple(vclasses), length_m=length_m,
                      curb_mass_kg=curb, mass_range_kg=(lo, hi), mass_shape=(shape[0], shape[1]),
                      axle_offsets_m=offsets, load_shares_empty=shares["load_shares_empty"],
                      load_shares_laden=shares["load_shares_laden"], axle_models=tuple(resolved))
    bounds.check_vehicle_class(vc, path)
    return vc


def default_classes_path() -> Path:
    return data_dir() / "vehicle_classes.toml"


def load_vehicle_classes(path: str | Path | None = None) -> dict[str, VehicleClass]:
    """Read and validate the vehicle classes (default ``data/vehicle_classes.toml``).

    Every axle model named must exist and validate; each vClass may map to one class only; at
    both ends of the mass range every axle must carry more than its unsprung mass.
    """
    path = Path(path) if path is not None else default_classes_path()
    doc = load_toml(path)
    classes: dict[str, VehicleClass] = {}
    owner: dict[str, str] = {}
    for key, table in doc.items():
        if key == "description":
            continue
        if not isinstance(table, dict):
            raise InputError("expected a class table (or the top-level 'description')", file=path, field=key)
        vc = _parse_class(key, table, path)
        for v in vc.vclasses:
            if v in owner:
                raise InputError(f"vClass {v!r} is already mapped to class {owner[v]!r}", file=path,
                                 field=f"{key}.vclasses")
            owner[v] = key
        classes[key] = vc
    if not classes:
        raise InputError("no vehicle classes defined", file=path)
    return classes


@lru_cache(maxsize=1)
def _default_classes() -> dict[str, VehicleClass]:
    return load_vehicle_classes()


def vclass_map(classes: Mapping[str, VehicleClass] | None = None) -> dict[str, str]:
    """SUMO vClass -> class key for every vClass the classes map (others have no axle data)."""
    classes = _default_classes() if classes is None else classes
    return {v: key for key, vc in classes.items() for v in vc.vclasses}


# ----------------------------------------------------------------------------- classify

def _param_error(key: str, message: str, vtype_id: str | None, source: str | Path | None) -> InputError:
    who = f"vType {vtype_id!r} " if vtype_id is not None else "vType "
    return InputError(message, file=source, field=f'{who}<param key="{key}">')


def classify(vclass: str, length_m: float, params: Mapping[str, str] | None = None, *,
             classes: Mapping[str, VehicleClass] | None = None, vtype_id: str | None = None,
             source: str | Path | None = None) -> str:
    """Our class key for a SUMO vType.

    Parameters
    ----------
    vclass : SUMO vClass of the type (``passenger``, ``truck``, ...).
    length_m : vType length [m].
    params : the vType's ``<param>`` entries; ``sbeh.class`` overrides everything below.
    classes : class table (default ``data/vehicle_classes.toml``).

    Notes
    -----
    Many scenarios leave ``vClass`` unset (it defaults to ``passenger``) even on 16 m trucks, so
    length corrects the mapping: a ``passenger_car``, ``van`` or ``emergency`` (a fire engine)
    longer than ``RIGID_TRUCK_FROM_M`` (7 m) is a ``rigid_truck``, and a ``passenger_car``, ``van`` or
    ``rigid_truck`` longer than ``ARTICULATED_FROM_M`` (12 m) is an ``articulated_truck``. Buses
    and coaches are not corrected (an 18 m articulated bus stays a two-axle ``bus`` with
    offsets stretched to its length). A vClass no class maps (bicycle, pedestrian, rail...) is
    an :class:`InputError`; see :func:`vclass_map` to filter those first.
    """
    classes = _default_classes() if classes is None else classes
    params = params or {}
    if "sbeh.class" in params:
        key = str(params["sbeh.class"]).strip()
        if key not in classes:
            raise _param_error("sbeh.class", f"unknown class {key!r} (known: {', '.join(sorted(classes))})",
                               vtype_id, source)
        return key
    mapping = vclass_map(classes)
    if vclass not in mapping:
        raise InputError(f"vClass {vclass!r} maps to no vehicle class (mapped: {', '.join(sorted(mapping))}); "
                         f"set <param key=\"sbeh.class\"> on the vType", file=source,
                         field=f"vType {vtype_id!r} vClass" if vtype_id is not None else "vClass")
    key = mapping[vclass]
    length = float(length_m) if length_m is not None else float("nan")
    if math.isfinite(length):
        if key in ("passenger_car", "van", "rigid_truck") and length > ARTICULATED_FROM_M \
                and "articulated_truck" in classes:
            return "articulated_truck"
        if key in ("passenger_car", "van", "emergency") and length > RIGID_TRUCK_FROM_M \
                and "rigid_truck" in classes:
            return "rigid_truck"
    return key


#: SUMO's vClass of a vType that sets none.
SUMO_DEFAULT_VCLASS = "passenger"


def check_vtypes(vtypes: pd.DataFrame, classes: Mapping[str, VehicleClass] | None = None) -> None:
    """The checks a run makes per vehicle type, before SUMO starts: every vType of ``vtypes``
    (:func:`sbeh_yield.inputs.scenario.read_vtypes`) that carries harvester traffic is classified
    and its ``sbeh.*`` params and mass are checked, errors naming its file. Types of a vClass no
    class maps (bicycles...) without ``sbeh.class`` are skipped, as the traffic layer drops their
    vehicles; where a vType sets no length, SUMO's default is unknown here and what depends on it
    (axle offsets behind the rear) is checked when the run classifies the type.
    """
    classes = _default_classes() if classes is None else classes
    mapped = vclass_map(classes)
    for row in vtypes.itertuples():
        vclass = row.vclass or SUMO_DEFAULT_VCLASS
        params = dict(row.params)
        if vclass not in mapped and "sbeh.class" not in params:
            continue
        length = None if math.isnan(row.length_m) else float(row.length_m)
        mass = None if math.isnan(row.mass_kg) else float(row.mass_kg)
        key = classify(vclass, math.nan if length is None else length, params, classes=classes,
                       vtype_id=row.vtype_id, source=row.file)
        _spec(classes, key, mass, params, length, row.vtype_id, row.file)


# ----------------------------------------------------------------------------- axles per vType

@dataclass(frozen=True)
class _Spec:
    """Everything about a (class, vType) pair that does not depend on the vehicle."""

    fixed_mass_kg: float | None
    mass_lo_kg: float
    mass_hi_kg: float
    shape: tuple[float, float]
    share_lo_kg: float          # masses between which the shares interpolate
    share_hi_kg: float
    shares_empty: np.ndarray
    shares_laden: np.ndarray
    offsets_m: np.ndarray
    models: tuple[str, ...]
    unsprung_kg: np.ndarray
    mass_origin: str            # names what set the mass, for error messages


def _param_floats(key: str, raw, vtype_id, source) -> list[float]:
    parts = str(raw).replace(",", " ").split()
    if not parts:
        raise _param_error(key, "empty value", vtype_id, source)
    out = []
    for p in parts:
        try:
            v = float(p)
        except ValueError:
            raise _param_error(key, f"not a number: {p!r}", vtype_id, source) from None
        if not math.isfinite(v):
            raise _param_error(key, f"must be finite, got {p!r}", vtype_id, source)
        out.append(v)
    return out


def _spec(classes: Mapping[str, VehicleClass], class_key: str, vtype_mass_kg: float | None,
          params: Mapping[str, str] | None, length_m: float | None, vtype_id: str | None,
          source: str | Path | None) -> _Spec:
    if class_key not in classes:
        raise InputError(f"unknown vehicle class {class_key!r} (known: {', '.join(sorted(classes))})",
                         file=source, field="class_key")
    vc = classes[class_key]
    params = {str(k): v for k, v in (params or {}).items() if str(k).startswith("sbeh.")}
    for key in params:
        if key not in SBEH_PARAMS:
            raise _param_error(key, f"unknown sbeh param (known: {', '.join(SBEH_PARAMS)})", vtype_id, source)

    if length_m is not None:
        length_m = float(length_m)
        if math.isnan(length_m):
            length_m = None
        elif not math.isfinite(length_m) or length_m <= 0:
            raise InputError(f"vehicle length must be > 0, got {length_m!r}", file=source,
                             field=f"vType {vtype_id!r} length" if vtype_id is not None else "length_m")

    # masses
    lo, hi = vc.mass_range_kg
    fixed = None
    origin = f"class {class_key!r}"
    if "sbeh.mass_range_kg" in params:
        vals = _param_floats("sbeh.mass_range_kg", params["sbeh.mass_range_kg"], vtype_id, source)
        if len(vals) != 2 or vals[0] <= 0 or vals[1] < vals[0]:
            raise _param_error("sbeh.mass_range_kg", "expected 'lightest heaviest', 0 < lightest <= heaviest [kg]",
                               vtype_id, source)
        lo, hi = (_bounded("vehicle.mass_kg", v, "sbeh.mass_range_kg", vtype_id, source) for v in vals)
        origin = 'param "sbeh.mass_range_kg"'
    share_lo, share_hi = lo, hi
    if "sbeh.mass_kg" in params:
        vals = _param_floats("sbeh.mass_kg", params["sbeh.mass_kg"], vtype_id, source)
        if len(vals) != 1 or vals[0] <= 0:
            raise _param_error("sbeh.mass_kg", "expected one mass > 0 [kg]", vtype_id, source)
        fixed, origin = _bounded("vehicle.mass_kg", vals[0], "sbeh.mass_kg", vtype_id, source), 'param "sbeh.mass_kg"'
    elif "sbeh.mass_range_kg" not in params and vtype_mass_kg is not None:
        m = float(vtype_mass_kg)
        if not math.isnan(m):
            if not math.isfinite(m) or m <= 0:
                raise InputError(f"mass must be a finite number > 0 kg, got {vtype_mass_kg!r}", file=source,
                                 field=f"vType {vtype_id!r} mass" if vtype_id is not None else "vtype_mass_kg")
            fixed, origin = bounds.check("vehicle.mass_kg", m, file=source, field=f"vType {vtype_id!r} mass"
                                         if vtype_id is not None else "vtype_mass_kg"), "vType mass"

    # axles
    given = {}
    if "sbeh.axle_offsets_m" in params:
        off = _param_floats("sbeh.axle_offsets_m", params["sbeh.axle_offsets_m"], vtype_id, source)
        if min(off) < 0:
            raise _param_error("sbeh.axle_offsets_m", "offsets must be >= 0 m", vtype_id, source)
        for v in off:
            _bounded("vehicle.axle_offset_m", v, "sbeh.axle_offsets_m", vtype_id, source)
        try:
            _check_offsets(off, file=None, field="", length_m=length_m)
        except InputError as err:
            raise _param_error("sbeh.axle_offsets_m", err.detail, vtype_id, source) from None
        given["sbeh.axle_offsets_m"] = off
    if "sbeh.axle_load_shares" in params:
        sh = _param_floats("sbeh.axle_load_shares", params["sbeh.axle_load_shares"], vtype_id, source)
        if min(sh) <= 0:
            raise _param_error("sbeh.axle_load_shares", "shares must be > 0", vtype_id, source)
        if abs(math.fsum(sh) - 1.0) > SHARE_TOLERANCE:
            raise _param_error("sbeh.axle_load_shares", f"shares must sum to 1, got {math.fsum(sh):.9g}",
                               vtype_id, source)
        given["sbeh.axle_load_shares"] = sh
    if "sbeh.axle_models" in params:
        names = str(params["sbeh.axle_models"]).replace(",", " ").split()
        if not names:
            raise _param_error("sbeh.axle_models", "empty value", vtype_id, source)
        for name in names:
            try:
                load_axle_model(name)
            except InputError as err:
                raise _param_error("sbeh.axle_models", f"axle model {name!r}: {err}", vtype_id, source) from None
        given["sbeh.axle_models"] = names
    counts = {k: len(v) for k, v in given.items()}
    n = next(iter(counts.values())) if counts else vc.axle_count
    if any(c != n for c in counts.values()):
        raise _param_error(next(iter(counts)), "sbeh.axle_* params disagree on the axle count: "
                           + ", ".join(f"{k} has {c}" for k, c in counts.items()), vtype_id, source)
    if n != vc.axle_count:
        missing = [k for k in ("sbeh.axle_offsets_m", "sbeh.axle_load_shares", "sbeh.axle_models") if k not in given]
        if missing:
            raise _param_error(next(iter(given)), f"{n} axles differ from class {class_key!r}'s {vc.axle_count}: "
                               f"also give {', '.join(missing)}", vtype_id, source)

    if "sbeh.axle_offsets_m" in given:
        offsets = np.array(given["sbeh.axle_offsets_m"], dtype=float)
    else:
        scale = 1.0 if length_m is None else length_m / vc.length_m
        offsets = np.array(vc.axle_offsets_m, dtype=float) * scale
    if "sbeh.axle_load_shares" in given:
        empty = laden = np.array(given["sbeh.axle_load_shares"], dtype=float)
    else:
        empty, laden = np.array(vc.load_shares_empty), np.array(vc.load_shares_laden)
    models = tuple(given.get("sbeh.axle_models", vc.axle_models))
    unsprung = np.array([load_axle_model(m).unsprung_mass_kg for m in models])
    spec = _Spec(fixed_mass_kg=fixed, mass_lo_kg=lo, mass_hi_kg=hi, shape=vc.mass_shape, share_lo_kg=share_lo,
                 share_hi_kg=share_hi, shares_empty=empty, shares_laden=laden, offsets_m=offsets, models=models,
                 unsprung_kg=unsprung, mass_origin=origin)
    # fixed mass or a param range: check the axle loads once here (class ranges were checked on loading)
    check = [fixed] if fixed is not None else ([lo, hi] if origin != f"class {class_key!r}" or given else [])
    for m in check:
        _check_loads(spec, np.array([m]), vtype_id, source)
        heaviest = float(_loads(spec, np.array([m])).max())
        bounds.check("vehicle.axle_load_kg", heaviest, file=source,
                     field=(f"vType {vtype_id!r} " if vtype_id is not None else "") + f"heaviest axle at {m:g} kg")
    return spec


def _bounded(key: str, value: float, param: str, vtype_id, source) -> float:
    """``value`` of a vType's ``sbeh.*`` param checked against :data:`sbeh_yield.bounds.BOUNDS`."""
    who = f"vType {vtype_id!r} " if vtype_id is not None else ""
    return bounds.check(key, value, file=source, field=f'{who}<param key="{param}">')


def _shares(spec: _Spec, masses: np.ndarray) -> np.ndarray:
    span = spec.share_hi_kg - spec.share_lo_kg
    t = np.zeros_like(masses) if span <= 0 else np.clip((masses - spec.share_lo_kg) / span, 0.0, 1.0)
    return spec.shares_empty[None, :] + t[:, None] * (spec.shares_laden - spec.shares_empty)[None, :]


def _loads(spec: _Spec, masses: np.ndarray) -> np.ndarray:
    """(n, k) axle loads [kg]; the last axle takes the rounding so each row sums to its mass."""
    loads = masses[:, None] * _shares(spec, masses)
    if loads.shape[1] > 1:
        loads[:, -1] = masses - loads[:, :-1].sum(axis=1)
    else:
        loads[:, 0] = masses
    return loads


def _check_loads(spec: _Spec, masses: np.ndarray, vtype_id, source) -> None:
    loads = _loads(spec, masses)
    bad = loads <= spec.unsprung_kg[None, :]
    if bad.any():
        r, i = map(int, np.argwhere(bad)[0])
        msg = (f"a {masses[r]:.0f} kg vehicle puts {loads[r, i]:.0f} kg on axle {i}, not more than the "
               f"{spec.unsprung_kg[i]:g} kg unsprung mass of axle model {spec.models[i]!r}")
        if spec.mass_origin.startswith("param"):
            raise _param_error(spec.mass_origin.split('"')[1], msg, vtype_id, source)
        raise InputError(msg, file=source, field=f"vType {vtype_id!r} mass" if vtype_id is not None
                         else spec.mass_origin)


def _mass_fraction(seed: int, vehicle_id: str, shape: tuple[float, float]) -> float:
    """Beta(a, b) draw from a generator seeded by a stable hash of (seed, vehicle id)."""
    digest = hashlib.blake2b(f"{seed}\x00{vehicle_id}".encode(), digest_size=8, person=b"sbeh-mass").digest()
    return float(np.random.default_rng(int.from_bytes(digest, "little")).beta(shape[0], shape[1]))


def _masses(spec: _Spec, seed: int, vehicle_ids, cache: dict | None = None) -> np.ndarray:
    if spec.fixed_mass_kg is not None:
        return np.full(len(vehicle_ids), spec.fixed_mass_kg)
    cache = {} if cache is None else cache
    frac = np.empty(len(vehicle_ids))
    for j, vid in enumerate(vehicle_ids):
        key = (vid, spec.shape)
        f = cache.get(key)
        if f is None:
            f = cache[key] = _mass_fraction(seed, str(vid), spec.shape)
        frac[j] = f
    return spec.mass_lo_kg + frac * (spec.mass_hi_kg - spec.mass_lo_kg)


def vehicle_axles(classes: Mapping[str, VehicleClass], class_key: str, *, vehicle_id: str, seed: int,
                  vtype_mass_kg: float | None = None, params: Mapping[str, str] | None = None,
                  length_m: float | None = None, vtype_id: str | None = None,
                  source: str | Path | None = None) -> VehicleAxles:
    """Mass and axles of one vehicle.

    Parameters
    ----------
    classes : from :func:`load_vehicle_classes`.
    class_key : from :func:`classify`.
    vehicle_id, seed : the mass is drawn in the class range from a Beta(a, b) (``mass_shape``)
        with ``numpy.random.default_rng`` seeded by a blake2b hash of (seed, vehicle_id):
        the same pair always gives the same mass, whatever else is in the run.
    vtype_mass_kg : the vType's SUMO ``mass`` [kg] when the scenario set it (None or NaN: unset);
        it fixes the mass of every vehicle of the type.
    params : the vType's ``<param>`` entries; ``sbeh.*`` keys override the class (module doc).
    length_m : vType length [m]; class axle offsets scale by ``length_m / class length_m``
        (explicit ``sbeh.axle_offsets_m`` are used as given and must lie within the length).
    vtype_id, source : only name the vType and its file in error messages.

    Returns
    -------
    VehicleAxles with loads interpolated linearly in mass between the class's empty and laden
    load shares; the loads sum to the mass.
    """
    seed = check_seed(seed)
    spec = _spec(classes, class_key, vtype_mass_kg, params, length_m, vtype_id, source)
    masses = _masses(spec, seed, [vehicle_id])
    loads = _loads(spec, masses)[0]
    return VehicleAxles(mass_kg=float(masses[0]), offsets_m=tuple(float(x) for x in spec.offsets_m),
                        loads_kg=tuple(float(x) for x in loads), models=spec.models)


# ----------------------------------------------------------------------------- tables

CROSSING_COLUMNS = ("bump_id", "vehicle_id", "class_key", "time_s", "speed_mps", "length_m", "vtype_mass_kg")
AXLE_COLUMNS = ("bump_id", "vehicle_id", "axle_index", "offset_m", "time_s", "speed_mps", "axle_load_kg",
                "axle_model")


def axles_table(crossings: pd.DataFrame, classes: Mapping[str, VehicleClass], seed: int, *,
                vtype_params: Mapping[str, Mapping[str, str]] | None = None,
                source: str | Path | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per-crossing masses and one row per axle.

    Parameters
    ----------
    crossings : one row per vehicle per bump with at least ``bump_id, vehicle_id, class_key,
        time_s`` (front bumper at the bump) [s], ``speed_mps``, ``length_m``, ``vtype_mass_kg``
        (NaN if the vType did not set it); a ``vtype_id`` column is needed with ``vtype_params``.
    classes : from :func:`load_vehicle_classes`.
    seed : run seed; masses depend only on (seed, vehicle_id), so a vehicle weighs the same at
        every bump.
    vtype_params : vType id -> its ``<param>`` entries.

    Returns
    -------
    (crossings_out, axles): ``crossings_out`` is a copy with ``mass_kg`` and ``axle_count``;
    ``axles`` has ``bump_id, vehicle_id, axle_index`` (0 = front), ``offset_m``, ``time_s =
    time_s + offset_m / speed_mps`` (constant-speed approximation, speed floored at
    ``MIN_AXLE_SPEED_MPS``), ``speed_mps``, ``axle_load_kg``, ``axle_model``, in crossing order.
    Work is done once per (class, vType, length, vType mass) group.
    """
    seed = check_seed(seed)
    where = source if source is not None else "crossings table"
    for col in CROSSING_COLUMNS:
        if col not in crossings.columns:
            raise InputError("missing column", file=where, field=col)
    vtype_params = dict(vtype_params or {})
    has_vtype = "vtype_id" in crossings.columns
    if vtype_params and not has_vtype:
        raise InputError("a vtype_id column is needed with vtype_params", file=where, field="vtype_id")
    n = len(crossings)
    time_s = crossings["time_s"].to_numpy(dtype=float)
    speed = crossings["speed_mps"].to_numpy(dtype=float)
    for col, arr in (("time_s", time_s), ("speed_mps", speed)):
        bad = ~np.isfinite(arr) | ((arr < 0) if col == "speed_mps" else False)
        if bad.any():
            r = int(np.flatnonzero(bad)[0])
            raise InputError(f"row {r}: bad value {arr[r]!r}", file=where, field=col)

    key_cols = ["class_key", "vtype_id", "length_m", "vtype_mass_kg"] if has_vtype else \
        ["class_key", "length_m", "vtype_mass_kg"]
    mass = np.empty(n)
    count = np.empty(n, dtype=np.int64)
    parts = []
    cache: dict = {}
    vehicle_ids = crossings["vehicle_id"].to_numpy()
    if n:
        groups = crossings.groupby(key_cols, sort=False, dropna=False).indices
    else:
        groups = {}
    for key, pos in groups.items():
        key = dict(zip(key_cols, key if isinstance(key, tuple) else (key,)))
        vtype_id = key.get("vtype_id")
        vtype_id = None if vtype_id is None or (isinstance(vtype_id, float) and math.isnan(vtype_id)) else vtype_id
        vmass = key["vtype_mass_kg"]
        vmass = None if vmass is None or pd.isna(vmass) else float(vmass)
        length = key["length_m"]
        length = None if length is None or pd.isna(length) else float(length)
        params = vtype_params.get(vtype_id) if vtype_id is not None else None
        spec = _spec(classes, str(key["class_key"]), vmass, params, length,
                     str(vtype_id) if vtype_id is not None else None, source)
        m = _masses(spec, seed, vehicle_ids[pos], cache)
        loads = _loads(spec, m)
        k = len(spec.models)
        mass[pos], count[pos] = m, k
        parts.append((np.repeat(pos, k), np.tile(np.arange(k), len(pos)), loads.ravel(),
                      np.tile(spec.offsets_m, len(pos)), np.tile(np.array(spec.models, dtype=object), len(pos))))

    out = crossings.copy()
    out["mass_kg"] = mass
    out["axle_count"] = count
    if parts:
        row, idx, load, off, model = (np.concatenate(p) for p in zip(*parts))
        order = np.lexsort((idx, row))
        row, idx, load, off, model = row[order], idx[order], load[order], off[order], model[order]
    else:
        row = idx = np.empty(0, dtype=np.int64)
        load = off = np.empty(0)
        model = np.empty(0, dtype=object)
    v = speed[row]
    axles = pd.DataFrame({
        "bump_id": crossings["bump_id"].to_numpy()[row],
        "vehicle_id": vehicle_ids[row],
        "axle_index": idx.astype(np.int64),
        "offset_m": off,
        "time_s": time_s[row] + off / np.maximum(v, MIN_AXLE_SPEED_MPS),
        "speed_mps": v,
        "axle_load_kg": load,
        "axle_model": model,
    })
    return out, axles
