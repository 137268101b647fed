"""Summary observations of crossings, as field tests and vendors publish them (CSV or TOML).

One observation per CSV row (header below) or per ``[[observation]]`` table of a TOML file:

============== ==========================================================================
``source``     where the figure comes from (paper, table, page; required, non-empty)
``axle``       axle model name (``data/vehicles``) or TOML path
``axle_load_kg`` static load of the crossing axle [kg]
``speed_kmh``  vehicle speed over the bump [km/h] (inside ``bump.crossing_speed_kmh``)
``quantity``   ``peak`` (largest instantaneous power) or ``rms`` (``V_rms^2 / R``: the mean
               power over ``window_s`` from the tire's arrival)
``phases``     ``1``: the power of one phase of a balanced three-phase generator; ``3``: all
               three (the total: a DC machine, or the DC side of the rectifier)
``value``      the figure, in ``unit``
``unit``       ``W`` (convert anything else first)
``uncertainty`` its standard uncertainty, in ``unit`` (optional; all rows or none)
``window_s``   ``rms`` only: the averaging window [s]
``tire``       ``point`` or ``enveloping`` (optional; default: the axle model's own)
============== ==========================================================================

The power is the power into the load (what a field test measures across its load resistors).
Per phase, for a balanced sinusoidal three-phase set into a resistive load of total
(DC-equivalent) power ``P``: phase ``a`` carries ``p_a = v_a i_a = V I cos^2(theta) =
(2 P / 3) cos^2(theta)``, so one phase averages ``P / 3`` (:data:`PHASE_MEAN_SHARE`) and peaks
at ``2 P / 3`` (:data:`PHASE_PEAK_SHARE`) within each electrical cycle; the generator's
electrical cycles (hundreds of hertz) are far faster than a crossing, so one phase's peak over a
crossing is 2/3 of the total's peak and its RMS power over a window 1/3 of the total's. (Behind a
six-pulse rectifier the phase currents are 120-degree blocks and the peak share is ``pi / (3
sqrt 3)`` = 0.605; the model's load is a resistor, so 2/3 is used.)
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from sbeh_yield import bounds
from sbeh_yield.errors import InputError
from sbeh_yield.inputs.csvtable import LINE, read_csv_table
from sbeh_yield.inputs.tomlio import check_keys, load_toml

#: One phase's share of the total power's peak over a crossing (balanced, sinusoidal, resistive).
PHASE_PEAK_SHARE = 2.0 / 3.0
#: One phase's share of the total power's mean (and so of its RMS power over a window).
PHASE_MEAN_SHARE = 1.0 / 3.0
QUANTITIES = ("peak", "rms")
REQUIRED = ("source", "axle", "axle_load_kg", "speed_kmh", "quantity", "phases", "value", "unit")
OPTIONAL = ("uncertainty", "window_s", "tire")
#: The longest averaging window an RMS figure may have [s] (a crossing and its coast-down last
#: a few seconds; a longer window is a different quantity, an energy per hour).
MAX_WINDOW_S = 60.0
#: Columns of the table :func:`read_observations` returns.
COLUMNS = ("observation", "where", "source", "axle", "axle_load_kg", "speed_kmh", "quantity", "phases",
           "value_w", "uncertainty_w", "window_s", "tire", "phase_share")


def read_observations(path: str | Path) -> pd.DataFrame:
    """Read and validate an observation table (``.toml``, else CSV): one row per observation with
    :data:`COLUMNS` (``uncertainty_w`` and ``window_s`` NaN where not given, ``tire`` None for
    the axle model's own; ``phase_share`` the share of the total the figure stands for). Any
    problem is an :class:`InputError` naming the file, the field and the row."""
    path = Path(path)
    if path.suffix.lower() == ".toml":

        doc = load_toml(path)
        check_keys(doc, ("description", "observation"), file=path)
        items = doc.get("observation")
        if not isinstance(items, list) or not items or not all(isinstance(i, dict) for i in items):
            raise InputError("need one or more [[observation]] tables", file=path, field="observation")
        raw = []
        for k, item in enumerate(items):
            check_keys(item, REQUIRED + OPTIONAL, file=path, where=f"observation[{k}]")
            raw.append((f"observation[{k}]", item))
    else:

        table = read_csv_table(path)
        unknown = [c for c in table.columns if c != LINE and c not in REQUIRED + OPTIONAL]
        if unknown:
            raise InputError(f"unknown column (known: {', '.join(REQUIRED + OPTIONAL)})", file=path, field=unknown[0])
        if table.empty:
            raise InputError("no observation (a header and one row per observation)", file=path)
        raw = [(f"line {row[LINE]}", {k: v for k, v in row.items() if k != LINE and v != ""})
               for row in table.to_dict("records")]
    rows = [_row(i + 1, where, item, path) for i, (where, item) in enumerate(raw)]
    with_u = [r["uncertainty_w"] == r["uncertainty_w"] for r in rows]  # not NaN
    if any(with_u) and not all(with_u):
        where = rows[with_u.index(False)]["where"]
        raise InputError(f"{where}: no uncertainty while other rows give one (give it for all rows or for none)",
                         file=path, field="uncertainty")
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _row(number: int, where: str, item: dict, path: Path) -> dict:
    def fail(field, message):
        raise InputError(f"{where}: {message}", file=path, field=field)

    for key in REQUIRED:
        if key not in item or (isinstance(item[key], str) and not item[key].strip()):
            fail(key, "missing (every observation needs " + ", ".join(REQUIRED) + ")")

    def num(key):
        raw = item[key]
        if isinstance(raw, bool):
            fail(key, f"not a number: {raw!r}")
        try:
            value = float(raw)
        except (TypeError, ValueError):
            fail(key, f"not a number: {raw!r}")
        if not math.isfinite(value):
            fail(key, f"not a finite number: {raw!r}")
        return value

    source = str(item["source"]).strip()
    unit = str(item["unit"]).strip()
    if unit != "W":
        fail("unit", f"{unit!r} is not W (give the value in watts)")
    quantity = str(item["quantity"]).strip().lower()
    if quantity not in QUANTITIES:
        fail("quantity", f"{item['quantity']!r} is not one of {', '.join(QUANTITIES)}")
    phases = num("phases")
    if phases not in (1.0, 3.0):
        fail("phases", f"{item['phases']!r}: 1 (one phase of a three-phase generator) or 3 (all three, the total)")
    speed = num("speed_kmh")
    b = bounds.BOUNDS["bump.crossing_speed_kmh"]
    if not b.low <= speed <= b.high:
        fail("speed_kmh", f"{speed:g} km/h is outside the kernel's range {b.describe()} ({b.source})")
    load = num("axle_load_kg")
    b = bounds.BOUNDS["vehicle.axle_load_kg"]
    if not b.low <= load <= b.high:
        fail("axle_load_kg", f"{load:g} kg is outside {b.describe()} ({b.source})")
    value = num("value")
    if value <= 0:
        fail("value", f"must be > 0 W, got {value:g}")
    uncertainty = num("uncertainty") if "uncertainty" in item else math.nan
    if uncertainty == uncertainty and uncertainty <= 0:
        fail("uncertainty", f"must be > 0 W, got {uncertainty:g}")
    window = num("window_s") if "window_s" in item else math.nan
    if quantity == "rms":
        if window != window:
            fail("window_s", "an rms figure needs its averaging window [s]")
        if not 0 < window <= MAX_WINDOW_S:
            fail("window_s", f"must be > 0 and at most {MAX_WINDOW_S:g} s, got {window:g}")
    elif window == window:
        fail("window_s", "only for quantity rms (a peak has no window)")
    tire = str(item["tire"]).strip() if "tire" in item else None
    if tire is not None and tire not in ("point", "enveloping"):
        fail("tire", f"{tire!r} is not point or enveloping")
    share = 1.0 if phases == 3.0 else (PHASE_PEAK_SHARE if quantity == "peak" else PHASE_MEAN_SHARE)
    return {"observation": number, "where": where, "source": source, "axle": str(item["axle"]).strip(),
            "axle_load_kg": load, "speed_kmh": speed, "quantity": quantity, "phases": int(phases), "value_w": value,
            "uncertainty_w": uncertainty, "window_s": window, "tire": tire, "phase_share": share}
