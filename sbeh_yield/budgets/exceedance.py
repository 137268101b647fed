"""Probabilities of exceedance (P50, P75, P90, P99) of daily and annual energy per bump.

``Pxx`` is the energy **exceeded with xx % probability** (the convention of wind and solar
energy-yield assessments, IEC 61400-15 style): P90 < P75 < P50. It is not the 90th
percentile of the seeds (the ``_p90`` columns of :func:`sbeh_yield.budgets.energy.seed_summary`
are that, the opposite end).

Sources of uncertainty
----------------------
Each source ``i`` has a relative standard uncertainty (one sigma) ``u_i`` of an input quantity
[%] and an elasticity ``e_i`` of energy to that input (% energy per % input):

==================== ===================================== ==========================================
source               input uncertainty ``u_i``             elasticity ``e_i``
==================== ===================================== ==========================================
traffic_randomness   measured: coefficient of variation of 1 (it is an energy spread already)
                     daily energy across seeds and days
demand               count / AADT uncertainty              1 (energy is a sum over vehicles)
vehicle_mix          share of heavy vehicles (> 3.5 t)     from the class energies (see below)
vehicle_mass         axle loads                            re-harvest, axle loads x (1 +- h)
speed                crossing speed                        re-harvest, speeds x (1 +- h)
model                each design parameter                 re-harvest, parameter x (1 +- h)
model_form           the choice of a model (below)          re-harvest with the alternative model
interannual          AADT of one year vs the long term     1 (annual horizon only)
==================== ===================================== ==========================================

Model form (``[uncertainty.model_form]``, docs/physics.md "Model-form uncertainty"): a choice
between models that no measurement settles enters as the relative change ``d = E_alt / E - 1``
of re-harvesting the sample with the alternative, the truth taken as anywhere between the two
models with equal probability (a rectangle from the default to the alternative, GUM 4.3.7):
its factor is ``1 + d U`` with ``U`` uniform on [0, 1] (``distribution = "uniform"``; its
standard uncertainty ``|d| / sqrt(12)``), so a one-sided alternative moves the P50 towards it.
The alternatives: the other tire model (``tire_model``), each other reading a design file
states in its ``[alternatives]`` (``reading.<field>``: Table 1's inconsistencies) and, off by
default, a converter whose ratings act on the mean power behind a DC-link buffer
(``converter_buffer``, rated designs only: a different build, not a different reading, whose
figure docs/physics.md states); ``validation_pct`` is the default model's RMS log error over the
public measurements (docs/validation.md), a normal factor of elasticity 1.

Defaults and their sources are in ``data/uncertainty.toml``; a scenario overrides them with an
``[uncertainty]`` table (:func:`parse_uncertainty`, when the scenario loads: ``Scenario.uncertainty``).

Mix elasticity: with heavy vehicles (``h``) scaled by ``1 + d`` and light ones (``l``) taking up
the difference so that the count stays, ``dE/E = d (E_h - E_l N_h / N_l) / E``.

Horizons
--------
``day``: the energy of one day of average demand. Traffic randomness enters with its daily
spread. ``year``: one year's energy = days a year x the average day (day types weighted by
their ``days_per_year``). Traffic randomness of independent days averages out (variance / days);
interannual variation is added.

Method (stated, as the brief allows): a **sensitivity-based linearisation with Monte Carlo
over the factors**. The elasticities come from a few re-harvests of a seeded sample of the
axles (:func:`sensitivity`; no new SUMO runs); each source is then a factor ``1 + e_i u_i z_i``
with independent standard normals ``z_i`` (common random numbers for every bump and horizon),
``e_i`` the one-sided secant on the side of the draw (``elasticity_up`` for ``z_i > 0``, else
``elasticity_down``; :func:`assess` takes the secants over +-1 sigma of each input, so the
response is piecewise linear through the re-harvested points, curvature on each side kept);
the energy of a draw is ``mean x product of the factors`` (clipped at 0) and ``Pxx`` is its
``(100 - xx)``-th percentile. For small, symmetric ``u`` this equals the analytic
``mean (1 - z_xx u)`` with ``u = sqrt(sum (e_i u_i)^2)`` (a test checks it); the product keeps
the skew of large factors. ``_mean`` is the simulated (central) energy, not the draws' mean.
Each source's ``variance_share`` is ``(e_i u_i)^2 / u^2``.

Why not Monte Carlo on re-harvests: a year of the district is ~10^5 axles per seed; one
re-harvest per draw x 10^4 draws is ~10^4 times the cost of one harvest. How good the
piecewise-linear response is (tests/test_exceedance.py checks it against direct re-harvests):
within 2 % of the re-harvested energy at +-0.5 sigma of the mechanical damping ratio and the
spring stiffness, exact at +-1 sigma, and below it at +-2 sigma (energy is convex in both:
the secants are conservative for P90 and P99, by 9 % of the energy at +2 sigma of damping).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Iterable, Mapping

import numpy as np
import pandas as pd

from sbeh_yield.errors import InputError
from sbeh_yield.inputs.design import Design, load_design
from sbeh_yield.harvest.layout import design_params
from sbeh_yield.harvest.axles import AXLE_PARAM_COLUMNS, CONTACT_LENGTH_COLUMN, harvest, model_params
from sbeh_yield.inputs.vehicles import load_axle_model
from sbeh_yield.inputs.uncertainty import (DESIGN_FLOATS, MODEL_FORM_KEYS, MODEL_FORM_SWITCHES,  # noqa: F401 (the
                                          SCALAR_KEYS, Uncertainty, load_uncertainty, parse_uncertainty)  # inputs)

#: Probabilities of exceedance reported [%].
EXCEEDANCE_LEVELS = (50, 75, 90, 99)
#: Daily traffic randomness [%, 1 sigma] assumed where one seed-day cannot measure it: an
#: assumption of the order of the day-to-day variation of urban daily traffic volumes (about
#: 10 %); set ``traffic_randomness_pct`` or run two or more seeds to replace it.
ONE_SAMPLE_RANDOMNESS_PCT = 10.0
#: Sources in the order they are reported.
SOURCES = ("traffic_randomness", "demand", "vehicle_mix", "vehicle_mass", "speed", "model",
           "model_form", "interannual")
#: Standard uncertainty of "switching the model": U uniform on [0, 1] (GUM 4.3.7), 1 / sqrt(12).
SWITCH_U = 1.0 / math.sqrt(12.0)
#: Gross vehicle mass above which a vehicle counts as heavy [kg] (EU M1/N1 limit, 3.5 t).
HEAVY_VEHICLE_MASS_KG = 3500.0
DAYS_PER_YEAR = 365.0
#: Bounds of the relative steps :func:`assess` re-harvests at (+-1 sigma of each input) [-].
MIN_STEP, MAX_STEP = 0.02, 0.45
#: Traffic-side parameters of :func:`sensitivity` (scaled columns of the axle table).
TRAFFIC_PARAMETERS = {"speed_mps": "speed", "axle_load_kg": "vehicle_mass"}
#: Energy column of the daily budget -> elasticity column of :func:`sensitivity`.
ELASTICITY_OF = {"energy_wh": "elasticity_energy", "energy_load_wh": "elasticity_load",
                 "energy_delivered_wh": "elasticity_delivered"}


def sample_vehicles(axles: pd.DataFrame, max_vehicles_per_bump: int | None, seed: int = 0,
                    bump_rank: Mapping[str, int] | None = None) -> pd.DataFrame:
    """Every axle of at most ``max_vehicles_per_bump`` vehicles per bump (seeded, without replacement).

    A vehicle is a (``seed``, ``vehicle_id``) pair at a bump; all its axles are kept, so the
    axle-to-axle interaction within a vehicle stays. None keeps every vehicle. Each bump's draw
    is seeded by ``seed`` and the bump's rank among the bumps of ``axles`` (sorted), or among
    those of the whole table the axles were taken from (``bump_rank``: bump -> rank), so that a
    bump's sample is the same alone or with the others.
    """
    if max_vehicles_per_bump is None:
        return axles
    keys = [c for c in ("seed", "vehicle_id") if c in axles.columns]
    keep = []
    for i, (bump, g) in enumerate(axles.groupby("bump_id", sort=True)):
        vehicles = g[keys].drop_duplicates()
        if len(vehicles) > max_vehicles_per_bump:
            rng = np.random.default_rng([int(seed), i if bump_rank is None else int(bump_rank[bump])])
            vehicles = vehicles.iloc[np.sort(rng.choice(len(vehicles), max_vehicles_per_bump,
                                                        replace=False))]
        keep.append(g.merge(vehicles, on=keys, how="inner"))
    return pd.concat(keep, ignore_index=True) if keep else axles.iloc[:0]


def _designs_of(axles: pd.DataFrame, designs) -> dict[str, Design]:
    if isinstance(designs, Design):
        return {designs.name: designs}
    names = axles["design"].unique() if "design" in axles.columns else ["paper-prototype"]
    designs = dict(designs or {})
    return {str(n): designs.get(str(n)) or load_design(str(n)) for n in names}


def sensitivity(axles: pd.DataFrame, designs: Design | Mapping[str, Design] | None = None, *,
                drive: str = "mmr", parameters: Iterable[str] | None = None,
                rel_step: float | Mapping[str, float] = 0.05,
                max_vehicles_per_bump: int | None = 100, seed: int = 0,
                model_form: Mapping[str, object] | None = None,
                bump_rank: Mapping[str, int] | None = None, chunk: tuple[int, int] | None = None,
                harvested: pd.DataFrame | None = None) -> pd.DataFrame:
    """Elasticity of each bump's daily energy to design parameters, speed and axle loads.

    Each parameter is scaled by ``1 + h`` and ``1 - h`` and the sampled axles are re-harvested
    (all variants in one call of :func:`sbeh_yield.harvest.axles.harvest`); the elasticity is
    the central difference ``(E+ - E-) / (2 h E0)`` [-] of the summed energy per bump (a sum
    over axles, so that of daily energy too), with the one-sided secants ``(E+ - E0) / (h E0)``
    (``_up``) and ``(E0 - E-) / (h E0)`` (``_down``) beside it: where they differ, energy is
    curved over the step (the Monte Carlo of :func:`exceedance` uses each on its side). Rows
    for the heavy-vehicle share (from the class energies of all axles) and demand (1) are added.

    Parameters
    ----------
    axles : DataFrame
        Per-axle table of a run (``axles.parquet``): ``bump_id, vehicle_id, time_s, speed_mps``,
        ``axle_model`` + ``axle_load_kg`` [kg], ``energy_j`` [J]; ``seed``, ``lane_index`` and
        ``design`` (name) where present.
    designs : Design or mapping name -> Design, optional
        Designs by the ``design`` column's names (default: loaded from ``data/designs``).
    drive : {"mmr", "rigid"}
    parameters : iterable of str, optional
        Design fields to perturb (default: every float field that is not 0). Speed and axle
        load are always perturbed.
    rel_step : float or mapping parameter -> float
        Relative perturbation ``h`` (0 < h < 0.5) [-], one for all or per parameter (missing
        ones 0.05); :func:`assess` sets each to its one-sigma uncertainty (secants over the
        range that matters).
    max_vehicles_per_bump : int or None
        Vehicles sampled per bump for the re-harvests (None: all; see :func:`sample_vehicles`).
    seed : int
        Seed of the sample.
    model_form : mapping, optional
        The model-form switches of :class:`Uncertainty` set to ``"alternative"``: each adds a
        variant harvested with the alternative model (rows of kind ``model_form``, the relative
        change ``E_alt / E - 1`` as their elasticity at a step of 1).
    bump_rank : mapping bump -> int, optional
        The bumps' ranks in the table ``axles`` were taken from (:func:`sample_vehicles`): one
        bump's rows give the rows the whole table gives for it.
    chunk : (j, k), optional
        Re-harvest only every k-th distinct variant from the j-th and return that harvest
        (``variant, bump_id, energy_j, energy_load_j``, one row per sampled axle): a share of the
        work for another process; ``harvested`` takes the k shares (concatenated) back.
    harvested : DataFrame, optional
        The re-harvest of every variant (the ``chunk`` shares), used instead of harvesting here.

    Returns
    -------
    DataFrame
        ``bump_id, parameter, kind`` (``design``, ``traffic``, ``model_form``), ``design, base_value,
        rel_step, sample_vehicles, sample_axles, elasticity_energy`` (generator energy),
        ``elasticity_load`` (to the load), ``elasticity_delivered`` (after the power
        electronics) [-], and each of the three with ``_up`` and ``_down`` [-].
    """

    for col in ("bump_id", "vehicle_id", "time_s", "speed_mps", "axle_load_kg", "axle_model", "energy_j"):
        if col not in axles.columns:
            raise InputError("missing column", field=f"axles.{col}")
    _one_design_per_bump(axles, "axles")
    by_name = _designs_of(axles, designs)
    params = _parameters(by_name, parameters)
    steps = _steps(rel_step, [p for p, _ in params])
    base = axles.copy()
    if "design" not in base.columns:
        base["design"] = next(iter(by_name))
    base["design"] = base["design"].astype(str)
    sample = sample_vehicles(base, max_vehicles_per_bump, seed, bump_rank)
    keys = [c for c in ("seed", "bump_id", "lane_index") if c in sample.columns]
    cols = list(dict.fromkeys(keys + ["vehicle_id", "time_s", "speed_mps", "axle_load_kg",
                                      "axle_model", "design"]))
    sample = sample[cols]

    forms = _model_forms(by_name, model_form)
    variants = ([("base", "", 0.0)] + [(p, k, s) for p, k in params for s in (steps[p], -steps[p])]
                + [(name, "model_form", 1.0) for name in forms])
    # each variant's designs; variants whose kernel inputs are the same (e.g. the power
    # electronics efficiency, which acts after the kernel, or K_t and K_g, which enter only
    # as their product) are harvested once
    designs_of_variant, representative, seen = [], [], {}
    for param, kind, step in variants:
        if kind == "design":
            ds = {name: dataclasses.replace(d, **{param: getattr(d, param) * (1.0 + step)}) for name, d in by_name.items()}
        elif kind == "model_form":
            ds = {name: forms[param](d) for name, d in by_name.items()}
        else:
            ds = dict(by_name)
        designs_of_variant.append(ds)
        key = (param, step) if kind == "traffic" or param == "tire_model" else tuple(
            float(f"{x:.12e}") for name in sorted(ds) for x in design_params(ds[name]))
        representative.append(seen.setdefault(key, len(representative)))
    todo = sorted(set(representative))
    if chunk is not None:
        return _reharvest(sample, todo[chunk[0]::chunk[1]], variants, designs_of_variant, forms, keys, drive)
    out = _reharvest(sample, todo, variants, designs_of_variant, forms, keys, drive) if harvested is None \
        else harvested
    bumps = sorted(sample["bump_id"].unique())
    design_of = sample.drop_duplicates("bump_id").set_index("bump_id")["design"]
    sums = _variant_sums(out, bumps, representative, designs_of_variant, design_of)
    counts = sample.groupby("bump_id").agg(sample_axles=("vehicle_id", "size"))
    counts["sample_vehicles"] = sample.drop_duplicates([c for c in ("seed", "bump_id", "vehicle_id")
                                                        if c in sample.columns]).groupby("bump_id").size()
    rows = []
    for b, bump in enumerate(bumps):
        e0 = sums[0][b]
        first_design = by_name[design_of[bump]]
        for j, (param, kind) in enumerate(params):
            up, down = sums[1 + 2 * j][b], sums[2 + 2 * j][b]
            row = {"bump_id": bump, "parameter": param, "kind": kind, "design": design_of[bump],
                   "base_value": float(getattr(first_design, param)) if kind == "design" else math.nan,
                   "rel_step": steps[param],
                   "sample_vehicles": int(counts.loc[bump, "sample_vehicles"]),
                   "sample_axles": int(counts.loc[bump, "sample_axles"])}
            for col, name in (("energy_j", "elasticity_energy"), ("energy_load_j", "elasticity_load"),
                              ("energy_delivered_j", "elasticity_delivered")):
                h, e = steps[param], e0[col]
                ok = e > 0
                row[name] = float((up[col] - down[col]) / (2.0 * h * e)) if ok else 0.0
                row[f"{name}_up"] = float((up[col] - e) / (h * e)) if ok else 0.0
                row[f"{name}_down"] = float((e - down[col]) / (h * e)) if ok else 0.0
            rows.append(row)
        for j, name in enumerate(forms):
            alt = sums[1 + 2 * len(params) + j][b]
            row = {"bump_id": bump, "parameter": name, "kind": "model_form", "design": design_of[bump],
                   "base_value": math.nan, "rel_step": 1.0,
                   "sample_vehicles": int(counts.loc[bump, "sample_vehicles"]),
                   "sample_axles": int(counts.loc[bump, "sample_axles"])}
            for col, el_name in (("energy_j", "elasticity_energy"), ("energy_load_j", "elasticity_load"),
                                 ("energy_delivered_j", "elasticity_delivered")):
                d = float(alt[col] / e0[col] - 1.0) if e0[col] > 0 else 0.0
                row.update({el_name: d, f"{el_name}_up": d, f"{el_name}_down": d})
            rows.append(row)
    sens = pd.DataFrame(rows)
    return pd.concat([sens, _mix_and_demand(base, sens)], ignore_index=True)


def _reharvest(sample: pd.DataFrame, todo: list[int], variants: list, designs_of_variant: list[dict], forms: dict,
               keys: list[str], drive: str) -> pd.DataFrame:
    """The sample harvested for the variants ``todo`` (indexes into ``variants``), each variant's
    streams their own: ``variant, bump_id, energy_j, energy_load_j`` per sampled axle."""
    frames, variant_designs = [], {}
    for i in todo:
        param, kind, step = variants[i]
        f = sample.copy()
        f["variant"] = i
        if kind == "traffic":
            f[param] = f[param].to_numpy(dtype=float) * (1.0 + step)
        f["design"] = f["design"] + f"@{i}"
        variant_designs.update({f"{name}@{i}": d for name, d in designs_of_variant[i].items()})
        frames.append(_with_tire(f, other_tire=(param == "tire_model")) if "tire_model" in forms else f)
    if not frames:
        return pd.DataFrame({"variant": pd.Series(dtype="int64"), "bump_id": pd.Series(dtype=object),
                             "energy_j": pd.Series(dtype=float), "energy_load_j": pd.Series(dtype=float)})
    table = pd.concat(frames, ignore_index=True)
    out = harvest(table, variant_designs, drive, unit_columns=tuple(["variant"] + keys),
                  source="sensitivity sample")
    return out[["variant", "bump_id", "energy_j", "energy_load_j"]]


def _variant_sums(out: pd.DataFrame, bumps: list, representative: list[int], designs_of_variant: list[dict],
                  design_of: pd.Series) -> list[list[dict[str, float]]]:
    """Per variant and bump (in ``bumps`` order) the summed ``energy_j``, ``energy_load_j`` and
    ``energy_delivered_j`` [J] (the load energy times the variant's power electronics
    efficiency); a variant harvested as another (``representative``) takes its sums."""
    harvested = out.groupby(["variant", "bump_id"])[["energy_j", "energy_load_j"]].sum()
    at = {key: n for n, key in enumerate(harvested.index)}
    energy, load = harvested["energy_j"].to_numpy(), harvested["energy_load_j"].to_numpy()
    names = [design_of[b] for b in bumps]
    sums = []
    for i, rep in enumerate(representative):
        rows = [at[(rep, b)] for b in bumps]
        eff = [float(designs_of_variant[i][n].power_electronics_efficiency) for n in names]
        sums.append([{"energy_j": energy[r], "energy_load_j": load[r], "energy_delivered_j": load[r] * e}
                     for r, e in zip(rows, eff)])
    return sums


def _model_forms(designs: Mapping[str, Design], model_form) -> dict:
    """Name -> design transform of every model-form alternative switched on (the tire's is the identity:
    its variant differs in the axle parameters, :func:`_with_tire`)."""
    on = {k for k, v in (model_form or {}).items() if v == "alternative"}
    forms = {}
    if "tire_model" in on:
        forms["tire_model"] = lambda d: d
    if "readings" in on:
        fields = sorted({f for d in designs.values() for f, _ in d.alternatives})
        for f in fields:
            forms[f"reading.{f}"] = (lambda name: lambda d: dataclasses.replace(d, **{name: v for k, v in d.alternatives
                                                                                   if k == name}))(f)
    if "converter_buffer" in on and any(d.rated for d in designs.values()):
        forms["converter_buffer"] = lambda d: dataclasses.replace(d, converter_max_power_w=math.inf,
                                                                  converter_max_current_a=math.inf) if d.rated else d
    return forms


def _with_tire(frame: pd.DataFrame, other_tire: bool) -> pd.DataFrame:
    """The sample's axles as explicit kernel parameters: each axle model's own tire, or the other
    tire model (``other_tire``: the model-form alternative)."""

    out = frame.copy()
    params = np.zeros((len(frame), len(AXLE_PARAM_COLUMNS) + 1))
    loads = frame["axle_load_kg"].to_numpy(dtype=float)
    for name, rows in frame.groupby("axle_model", sort=False).indices.items():
        model = load_axle_model(str(name))
        tire = ("enveloping" if model.tire == "point" else "point") if other_tire else None
        params[rows] = model_params(model, loads[rows], tire, source="sensitivity sample")
    for j, col in enumerate([*AXLE_PARAM_COLUMNS, CONTACT_LENGTH_COLUMN]):
        out[col] = params[:, j]
    return out


def _steps(rel_step, names: list[str]) -> dict[str, float]:
    if isinstance(rel_step, Mapping):
        steps = {p: float(rel_step.get(p, 0.05)) for p in names}
    else:
        steps = {p: float(rel_step) for p in names}
    for p, h in steps.items():
        if not 0.0 < h < 0.5:
            raise InputError(f"must be in (0, 0.5), got {h!r}", field=f"rel_step.{p}")
    return steps


def _parameters(designs: Mapping[str, Design], parameters) -> list[tuple[str, str]]:
    if parameters is None:
        names = [p for p in DESIGN_FLOATS if any(getattr(d, p) != 0.0 for d in designs.values())]
    else:
        names = list(dict.fromkeys(parameters))
        for p in names:
            if p not in DESIGN_FLOATS:
                raise InputError(f"not a design parameter (known: {', '.join(DESIGN_FLOATS)})",
                                 field=f"parameters.{p}")
    return [(p, "design") for p in names] + [(p, "traffic") for p in TRAFFIC_PARAMETERS]


def _mix_and_demand(axles: pd.DataFrame, sens: pd.DataFrame) -> pd.DataFrame:
    """Elasticity to the heavy-vehicle share (class energies of all axles) and to demand (1)."""
    vkeys = [c for c in ("seed", "bump_id", "vehicle_id") if c in axles.columns]
    v = axles.groupby(vkeys).agg(mass_kg=("axle_load_kg", "sum"), energy_j=("energy_j", "sum"))
    v = v.reset_index()
    v["heavy"] = v["mass_kg"] > HEAVY_VEHICLE_MASS_KG
    rows = []
    for bump, g in v.groupby("bump_id", sort=True):
        e_h = float(g.loc[g["heavy"], "energy_j"].sum())
        e_l = float(g.loc[~g["heavy"], "energy_j"].sum())
        n_h, n_l = int(g["heavy"].sum()), int((~g["heavy"]).sum())
        total = e_h + e_l
        el = (e_h - e_l * n_h / n_l) / total if total > 0 and n_l > 0 else 0.0
        design = sens.loc[sens["bump_id"] == bump, "design"]
        base = {"bump_id": bump, "kind": "traffic", "design": design.iloc[0] if len(design) else "",
                "base_value": math.nan, "rel_step": math.nan,
                "sample_vehicles": len(g), "sample_axles": -1}
        rows.append({**base, "parameter": "heavy_vehicle_share", "base_value": n_h / len(g),
                     **{f"{c}{side}": el for c in ELASTICITY_OF.values() for side in ("", "_up", "_down")}})
        rows.append({**base, "parameter": "demand",
                     **{f"{c}{side}": 1.0 for c in ELASTICITY_OF.values() for side in ("", "_up", "_down")}})
    return pd.DataFrame(rows)


# --- the budget and the exceedance ------------------------------------------------------------

def _one_design_per_bump(df: pd.DataFrame, what: str) -> None:
    if "design" in df.columns and len(df) and df.groupby("bump_id")["design"].nunique().max() > 1:
        raise InputError("several designs at one bump: pass one design's rows at a time", field=f"{what}.design")


def _check_full_days(daily: pd.DataFrame) -> None:
    for col in ("seed", "bump_id", "duration_s"):
        if col not in daily.columns:
            raise InputError("missing column", field=f"daily.{col}")
    _one_design_per_bump(daily, "daily")
    if not np.allclose(daily["duration_s"].to_numpy(dtype=float), 86400.0):
        raise InputError("a partial day: expand the simulated window to a day with "
                         "sbeh_yield.budgets.profiles.expand_window (a stated hourly profile) first",
                         field="daily.duration_s")


def _day_stats(daily: pd.DataFrame, energy: str, day_types: Mapping | None) -> pd.DataFrame:
    """Per bump: the average day [Wh/d], the year [Wh/a], the daily and yearly randomness (1 sigma) [Wh]."""
    if energy not in daily.columns:
        raise InputError("missing column", field=f"daily.{energy}")
    df = daily.copy()
    if "day_type" not in df.columns:
        df["day_type"] = "day"
    types = sorted(df["day_type"].unique())
    if day_types is None:
        if len(types) > 1:
            raise InputError("several day types: pass day_types (their days_per_year)",
                             field="daily.day_type")
        weights = {types[0]: DAYS_PER_YEAR}
    else:
        weights = {str(k): float(getattr(v, "days_per_year", v)) for k, v in day_types.items()}
        missing = [t for t in types if t not in weights]
        if missing:
            raise InputError(f"day type {missing[0]!r} has no days_per_year", field="daily.day_type")
        not_run = [t for t, w in weights.items() if w > 0 and t not in types]
        if not_run:  # a part of the year is not a year
            raise InputError(f"day type(s) {', '.join(not_run)} not in the table: run every day type "
                             "(--day-types all) or pass only those run", field="daily.day_type")
    rows = []
    for bump, g in df.groupby("bump_id", sort=True):
        year, var_year, n_min = 0.0, 0.0, math.inf
        for t, gt in g.groupby("day_type"):
            e = gt[energy].to_numpy(dtype=float)
            year += weights[t] * e.mean()
            var = float(np.var(e, ddof=1)) if len(e) > 1 else math.nan
            var_year += weights[t] * var
            n_min = min(n_min, len(e))
        days = sum(weights[t] for t in g["day_type"].unique())
        day = year / days if days > 0 else 0.0
        rows.append({"bump_id": bump, "day_wh": day, "year_wh": year, "days_per_year": days,
                     "sd_day_wh": math.sqrt(var_year / days) if days > 0 else math.nan,
                     "sd_year_wh": math.sqrt(var_year), "samples_min": n_min})
    return pd.DataFrame(rows)


def uncertainty_budget(daily: pd.DataFrame, sens: pd.DataFrame, uncertainty: Uncertainty, *,
                       day_types: Mapping | None = None,
                       energy: str = "energy_delivered_wh") -> pd.DataFrame:
    """Each source's uncertainty of energy per bump and horizon, and its share of the variance.

    Parameters
    ----------
    daily : DataFrame
        Full days of :func:`sbeh_yield.budgets.energy.daily_budget` (``seed, bump_id,
        duration_s`` = 86400 s, ``energy``; ``day_type`` if several).
    sens : DataFrame
        Output of :func:`sensitivity`.
    uncertainty : Uncertainty
    day_types : mapping name -> DayType or days per year, optional
        Weights of the day types (default: one day type of 365 days).
    energy : str
        ``energy_wh``, ``energy_load_wh`` or ``energy_delivered_wh``.

    Returns
    -------
    DataFrame
        ``bump_id, horizon`` (``day``, ``year``), ``source, parameter`` (design field for model
        rows, else the input), ``input_uncertainty_pct`` [%], ``elasticity`` [-] (central) with
        ``elasticity_up``, ``elasticity_down`` (one-sided secants, used by the Monte Carlo),
        ``energy_uncertainty_pct`` (``|e| u``) [%], ``variance_share`` [-] (of the row),
        ``source_variance_share`` [-] (of its source: model rows summed), ``origin`` (where the
        input value came from). Shares add up to 1 per bump and horizon.
    """
    _check_full_days(daily)
    if energy not in ELASTICITY_OF:
        raise InputError(f"unknown energy column (known: {', '.join(ELASTICITY_OF)})", field="energy")
    el_col = ELASTICITY_OF[energy]
    stats = _day_stats(daily, energy, day_types)
    rows = []
    for st in stats.itertuples():
        s = sens[sens["bump_id"] == st.bump_id].set_index("parameter")
        if not len(s) and st.day_wh == 0:  # no vehicle crossed it: nothing to perturb, no energy to doubt
            params = ["demand", "heavy_vehicle_share", "axle_load_kg", "speed_mps", *sorted(uncertainty.model_pct)]
            s = pd.DataFrame(0.0, index=pd.Index(params, name="parameter"),
                             columns=[el_col, f"{el_col}_up", f"{el_col}_down"])
        if not len(s):
            raise InputError(f"no sensitivity for bump {st.bump_id!r}", field="sens.bump_id")
        for horizon in ("day", "year"):
            rows += _rows(st, s, el_col, uncertainty, horizon)
    out = pd.DataFrame(rows)
    var = out["energy_uncertainty_pct"] ** 2
    total = var.groupby([out["bump_id"], out["horizon"]]).transform("sum")
    out["variance_share"] = np.divide(var, total, out=np.zeros(len(out)), where=total > 0)
    out["source_variance_share"] = out.groupby(["bump_id", "horizon", "source"])[
        "variance_share"].transform("sum")
    return out


def _rows(st, s: pd.DataFrame, el_col: str, u: Uncertainty, horizon: str) -> list[dict]:
    def el(param):
        central = float(s.loc[param, el_col])
        sides = [float(s.loc[param, f"{el_col}{x}"]) if f"{el_col}{x}" in s.columns else central
                 for x in ("_up", "_down")]
        return (central, *(central if math.isnan(v) else v for v in sides))

    def row(source, parameter, u_pct, elasticity, origin, distribution="normal"):
        central, up, down = elasticity
        return {"bump_id": st.bump_id, "horizon": horizon, "source": source, "parameter": parameter,
                "input_uncertainty_pct": u_pct, "elasticity": central, "elasticity_up": up,
                "elasticity_down": down, "energy_uncertainty_pct": abs(central) * u_pct, "origin": origin,
                "distribution": distribution}

    o = u.origin
    pct, one, origin = _randomness(st, u, horizon)
    rows = [row("traffic_randomness", "daily_energy", pct, (one, one, one), origin)]
    rows.append(row("demand", "demand", u.demand_pct, el("demand"), o.get("uncertainty.demand_pct", "")))
    rows.append(row("vehicle_mix", "heavy_vehicle_share", u.vehicle_mix_pct, el("heavy_vehicle_share"),
                    o.get("uncertainty.vehicle_mix_pct", "")))
    rows.append(row("vehicle_mass", "axle_load_kg", u.vehicle_mass_pct, el("axle_load_kg"),
                    o.get("uncertainty.vehicle_mass_pct", "")))
    rows.append(row("speed", "speed_mps", u.speed_pct, el("speed_mps"), o.get("uncertainty.speed_pct", "")))
    for param, pct in sorted(u.model_pct.items()):
        if param not in s.index:
            raise InputError(f"no sensitivity to design parameter {param!r} (run sensitivity with it)",
                             field=f"uncertainty.model.{param}")
        rows.append(row("model", param, pct, el(param), o.get(f"uncertainty.model.{param}", "")))
    if "kind" in s.columns:
        for param in s.index[s["kind"] == "model_form"]:
            key = "readings" if param.startswith("reading.") else param
            rows.append(row("model_form", param, 100.0 * SWITCH_U, el(param),
                            f"alternative model ({o.get(f'uncertainty.model_form.{key}', '')})", "uniform"))
    if u.model_form.get("validation_pct"):
        rows.append(row("model_form", "validation", float(u.model_form["validation_pct"]), (1.0, 1.0, 1.0),
                        o.get("uncertainty.model_form.validation_pct", "") + " (docs/validation.md)"))
    if horizon == "year":
        rows.append(row("interannual", "aadt", u.interannual_pct, (1.0, 1.0, 1.0),
                        o.get("uncertainty.interannual_pct", "")))
    return rows


def _randomness(st, u: Uncertainty, horizon: str) -> tuple[float, float, str]:
    """(input uncertainty [%], elasticity 1, origin) of traffic randomness for the horizon."""
    if u.traffic_randomness_pct is not None:
        daily_pct = u.traffic_randomness_pct
        origin = u.origin.get("uncertainty.traffic_randomness_pct", "given")
        pct = daily_pct / math.sqrt(st.days_per_year) if horizon == "year" else daily_pct
        return pct, 1.0, origin
    if not st.samples_min >= 2:  # one seed-day cannot measure it: a stated assumption instead
        pct = ONE_SAMPLE_RANDOMNESS_PCT / math.sqrt(st.days_per_year) if horizon == "year" \
            else ONE_SAMPLE_RANDOMNESS_PCT
        return pct, 1.0, f"assumed {ONE_SAMPLE_RANDOMNESS_PCT:g} % (one seed-day cannot measure it; run >= 2 seeds)"
    if st.day_wh <= 0:
        return 0.0, 1.0, "seeds"
    sd = st.sd_day_wh / st.day_wh if horizon == "day" else st.sd_year_wh / st.year_wh
    return 100.0 * sd, 1.0, f"seeds (>= {int(st.samples_min)} seed-days per day type)"


def exceedance(daily: pd.DataFrame, budget: pd.DataFrame, uncertainty: Uncertainty, *,
               day_types: Mapping | None = None, energy: str = "energy_delivered_wh") -> pd.DataFrame:
    """P50, P75, P90, P99 (energy exceeded with 50, 75, 90, 99 % probability) per bump.

    Parameters
    ----------
    daily : DataFrame
        Full days (see :func:`uncertainty_budget`); gives the mean.
    budget : DataFrame
        Output of :func:`uncertainty_budget` for the same ``daily`` and ``energy``.
    uncertainty : Uncertainty
        Its ``samples`` and ``seed`` set the Monte Carlo.
    day_types, energy : as :func:`uncertainty_budget`.

    Returns
    -------
    DataFrame
        ``bump_id, days_per_year`` [d/a], ``<energy>_per_day_mean, _p50, _p75, _p90, _p99``
        [Wh/d], ``<energy>_per_year_mean, _p50, ..., _p99`` [Wh/a],
        ``uncertainty_day_pct, uncertainty_year_pct`` (combined one sigma, linear) [%],
        ``samples``. Same inputs and seed give the same numbers.
    """
    _check_full_days(daily)
    stats = _day_stats(daily, energy, day_types).set_index("bump_id")
    n_max = int(budget.groupby(["bump_id", "horizon"]).size().max()) if len(budget) else 0
    rng = np.random.default_rng(uncertainty.seed)
    z = rng.standard_normal((uncertainty.samples, max(n_max, 1)))  # common random numbers
    z_up = np.ascontiguousarray(np.maximum(z, 0.0).T)  # (source, draw): rows are contiguous
    z_down = np.ascontiguousarray(np.minimum(z, 0.0).T)
    u_of_z = np.ascontiguousarray(_normal_cdf(z).T)      # the same draws as uniforms on [0, 1]
    groups = {key: g for key, g in budget.groupby(["bump_id", "horizon"], sort=False)}
    quantiles = [100 - level for level in EXCEEDANCE_LEVELS]
    rows = []
    for bump, st in stats.iterrows():
        row = {"bump_id": bump, "days_per_year": st["days_per_year"]}
        for horizon, mean, unit in (("day", st["day_wh"], "per_day"), ("year", st["year_wh"], "per_year")):
            b = groups[(bump, horizon)]
            u_in = b["input_uncertainty_pct"].to_numpy(dtype=float) / 100.0
            k = len(u_in)
            # factor of each source and draw: 1 + e_side u z (the secant on the side of z); a
            # model-form alternative 1 + d U with U = Phi(z) uniform on [0, 1]
            up = (u_in * b["elasticity_up"].to_numpy(dtype=float))[:, None]
            down = (u_in * b["elasticity_down"].to_numpy(dtype=float))[:, None]
            each = 1.0 + up * z_up[:k] + down * z_down[:k]
            uniform = (b["distribution"] == "uniform").to_numpy() if "distribution" in b else np.zeros(k, bool)
            if uniform.any():
                d = b["elasticity"].to_numpy(dtype=float)[uniform][:, None]
                each[uniform] = 1.0 + d * u_of_z[:k][uniform]
            factors = np.prod(each, axis=0)
            rel = b["energy_uncertainty_pct"].to_numpy(dtype=float) / 100.0
            draws = mean * np.clip(factors, 0.0, None)
            row[f"{energy}_{unit}_mean"] = float(mean)
            for level, value in zip(EXCEEDANCE_LEVELS, np.percentile(draws, quantiles)):
                row[f"{energy}_{unit}_p{level}"] = float(value)
            row[f"uncertainty_{horizon}_pct"] = float(np.sqrt(np.sum((100.0 * rel) ** 2)))
        row["samples"] = uncertainty.samples
        rows.append(row)
    return pd.DataFrame(rows)


def _normal_cdf(z: np.ndarray) -> np.ndarray:
    """Phi(z), the standard normal's distribution function (no SciPy at run time)."""
    return 0.5 * (1.0 + np.frompyfunc(math.erf, 1, 1)(z / math.sqrt(2.0)).astype(float))


def assess(axles: pd.DataFrame, daily: pd.DataFrame, uncertainty: Uncertainty, *,
           designs: Design | Mapping[str, Design] | None = None, drive: str = "mmr",
           day_types: Mapping | None = None, energy: str = "energy_delivered_wh",
           max_vehicles_per_bump: int | None = 100, sens: pd.DataFrame | None = None) -> dict[str, pd.DataFrame]:
    """Sensitivity, uncertainty budget and exceedance in one call: ``{"sensitivity", "uncertainty", "exceedance"}``.

    The sensitivity is :func:`uncertainty_sensitivity` (or ``sens``, made by it elsewhere, e.g. a
    bump at a time). Parameters as :func:`sensitivity` and :func:`exceedance`.
    """
    if sens is None:
        sens = uncertainty_sensitivity(axles, uncertainty, designs=designs, drive=drive,
                                       max_vehicles_per_bump=max_vehicles_per_bump)
    budget = uncertainty_budget(daily, sens, uncertainty, day_types=day_types, energy=energy)
    return {"sensitivity": sens, "uncertainty": budget,
            "exceedance": exceedance(daily, budget, uncertainty, day_types=day_types, energy=energy)}


def uncertainty_sensitivity(axles: pd.DataFrame, uncertainty: Uncertainty, *,
                            designs: Design | Mapping[str, Design] | None = None, drive: str = "mmr",
                            max_vehicles_per_bump: int | None = 100,
                            bump_rank: Mapping[str, int] | None = None, chunk: tuple[int, int] | None = None,
                            harvested: pd.DataFrame | None = None) -> pd.DataFrame:
    """:func:`sensitivity` as the uncertainty budget needs it: only the design parameters that
    ``uncertainty.model_pct`` names are re-harvested, each (and speed and axle load) at +-1 sigma
    of its uncertainty, clipped to [:data:`MIN_STEP`, :data:`MAX_STEP`]; the sample seeded by
    ``uncertainty.seed``; ``chunk`` and ``harvested`` share the re-harvest out (:func:`sensitivity`)."""
    u = uncertainty
    steps = {p: v for p, v in u.model_pct.items()}   # the model-form alternatives are re-harvested as they are
    steps.update(speed_mps=u.speed_pct, axle_load_kg=u.vehicle_mass_pct)
    steps = {p: min(max(v / 100.0, MIN_STEP), MAX_STEP) for p, v in steps.items()}
    return sensitivity(axles, designs, drive=drive, parameters=sorted(u.model_pct), rel_step=steps,
                       max_vehicles_per_bump=max_vehicles_per_bump, seed=u.seed, model_form=u.model_form,
                       bump_rank=bump_rank, chunk=chunk, harvested=harvested)
