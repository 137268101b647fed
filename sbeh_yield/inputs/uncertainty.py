"""The uncertainty inputs: relative standard uncertainties of a yield's inputs and their sources.

``data/uncertainty.toml`` holds the defaults; a scenario's ``[uncertainty]`` table overrides them
(parsed when the scenario loads). :mod:`sbeh_yield.budgets.exceedance` turns them into P50/P90.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.design import Design
from sbeh_yield.inputs.tomlio import check_keys, load_toml, number
from sbeh_yield.paths import data_dir

#: Model-form switches of an ``[uncertainty.model_form]`` table ("alternative" or "off") and its
#: one percentage, the default model's error against the measurements.
MODEL_FORM_SWITCHES = ("tire_model", "readings", "converter_buffer")
MODEL_FORM_KEYS = (*MODEL_FORM_SWITCHES, "validation_pct")
#: Scalar keys of an ``[uncertainty]`` table [%].
SCALAR_KEYS = ("traffic_randomness_pct", "demand_pct", "vehicle_mix_pct", "vehicle_mass_pct",
               "speed_pct", "interannual_pct")

# --- the uncertainty inputs ------------------------------------------------------------------

@dataclass(frozen=True)
class Uncertainty:
    """Relative standard uncertainties (one sigma) of the inputs [%] and the Monte Carlo settings.

    Attributes
    ----------
    demand_pct, vehicle_mix_pct, vehicle_mass_pct, speed_pct, interannual_pct : float
        Uncertainty of the count, the heavy-vehicle share, the axle loads, the crossing speed,
        one year's traffic against the long-term mean [%].
    traffic_randomness_pct : float or None
        Daily spread of energy from traffic randomness [%]; None: measured from the seeds.
    model_pct : mapping
        Design parameter (a :class:`~sbeh_yield.inputs.design.Design` field) -> uncertainty [%].
    model_form : mapping
        ``tire_model``, ``readings``, ``converter_buffer`` -> ``"alternative"`` or ``"off"``;
        ``validation_pct`` -> the default model's error against the measurements [%].
    samples, seed : int
        Monte Carlo draws and the seed of their generator.
    origin : mapping
        Key -> file the value came from (``"uncertainty.demand_pct" -> path``).
    """

    demand_pct: float
    vehicle_mix_pct: float
    vehicle_mass_pct: float
    speed_pct: float
    interannual_pct: float
    traffic_randomness_pct: float | None = None
    model_pct: Mapping[str, float] = field(default_factory=dict)
    model_form: Mapping[str, object] = field(default_factory=dict)
    samples: int = 20000
    seed: int = 0
    origin: Mapping[str, str] = field(default_factory=dict)


#: The design fields an ``[uncertainty.model]`` table may name (the float fields of a design).
DESIGN_FLOATS = tuple(f.name for f in dataclasses.fields(Design)
                       if f.type in ("float", float))


def _pct(table: dict, key: str, file, where: str) -> float:
    v = number(table, key, file=file, where=where)
    if not 0.0 <= v <= 100.0:
        raise InputError(f"must be a percentage between 0 and 100, got {table[key]!r}", file=file,
                         field=f"{where}.{key}")
    return v


def parse_uncertainty(table: Mapping, *, file: str | Path, base: Uncertainty | None = None,
                      where: str = "uncertainty") -> Uncertainty:
    """An :class:`Uncertainty` from an ``[uncertainty]`` table, over ``base`` for missing keys.

    Values are percentages in [0, 100]; anything else, an unknown key or a model parameter that
    is not a design field is a one-line :class:`InputError` naming ``file`` and the field.
    """
    if not isinstance(table, Mapping):
        raise InputError("expected a table", file=file, field=where)
    check_keys(dict(table), [*SCALAR_KEYS, "model", "model_form"], file=file, where=where)
    values = {} if base is None else dataclasses.asdict(base)
    origin = dict(values.pop("origin", {}) or {})
    values["model_pct"] = dict(values.get("model_pct", {}) or {})
    values["model_form"] = dict(values.get("model_form", {}) or {})
    for key in SCALAR_KEYS:
        if key in table:
            values[key] = _pct(dict(table), key, file, where)
            origin[f"{where}.{key}"] = str(file)
        elif key not in values and key != "traffic_randomness_pct":
            raise InputError("missing value", file=file, field=f"{where}.{key}")
    model = table.get("model", {})
    if not isinstance(model, Mapping):
        raise InputError("expected a table of design parameter = percent", file=file,
                         field=f"{where}.model")
    check_keys(dict(model), DESIGN_FLOATS, file=file, where=f"{where}.model")
    for key in model:
        values["model_pct"][key] = _pct(dict(model), key, file, f"{where}.model")
        origin[f"{where}.model.{key}"] = str(file)
    form = table.get("model_form", {})
    if not isinstance(form, Mapping):
        raise InputError("expected a table", file=file, field=f"{where}.model_form")
    check_keys(dict(form), MODEL_FORM_KEYS, file=file, where=f"{where}.model_form")
    for key in form:
        if key == "validation_pct":
            values["model_form"][key] = _pct(dict(form), key, file, f"{where}.model_form")
        elif form[key] in ("alternative", "off"):
            values["model_form"][key] = form[key]
        else:
            raise InputError(f"must be \"alternative\" or \"off\", got {form[key]!r}", file=file,
                             field=f"{where}.model_form.{key}")
        origin[f"{where}.model_form.{key}"] = str(file)
    return Uncertainty(**values, origin=origin)


def load_uncertainty(path: str | Path | None = None) -> Uncertainty:
    """The default budget of ``data/uncertainty.toml`` (or ``path``); every value needs a source."""
    path = Path(path) if path is not None else data_dir() / "uncertainty.toml"
    doc = load_toml(path)
    check_keys(doc, ["uncertainty", "monte_carlo", "sources"], file=path)
    sources = doc.get("sources", {})
    u = parse_uncertainty(doc.get("uncertainty", {}), file=path)
    for key in u.origin:
        if not str(sources.get(key, "")).strip():
            raise InputError("value has no source (add it to [sources])", file=path,
                             field=f"sources.{key}")
    mc = doc.get("monte_carlo", {})
    check_keys(mc, ["samples", "seed"], file=path, where="monte_carlo")
    samples = number(mc, "samples", file=path, where="monte_carlo", minimum=100, default=20000)
    seed = number(mc, "seed", file=path, where="monte_carlo", minimum=0, default=0)
    if samples != int(samples) or seed != int(seed):
        raise InputError("must be an integer", file=path, field="monte_carlo")
    return dataclasses.replace(u, samples=int(samples), seed=int(seed))


# --- sensitivity by re-harvesting ------------------------------------------------------------
