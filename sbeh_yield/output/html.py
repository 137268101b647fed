"""``report.html``: one self-contained page a non-programmer reads top to bottom.

:func:`render_report` takes a plain mapping of tables (pandas DataFrames, or None) and a
provenance mapping, so it depends on no result class; every section renders when its tables
are given and otherwise says plainly that it was not computed. The page has its CSS inline and
its figures embedded as base64 PNG; it has no scripts, fonts, style sheets or images from
anywhere else, so it opens offline and makes no network requests.

Why Jinja2 and not string templates: the page interpolates many values that come from the user
(bump ids, device names, file names, provenance); Jinja2's autoescape escapes every one of them
by default (``<``, ``&``, quotes; non-ASCII passes through in UTF-8), where ``string.Template``
would need an ``html.escape`` at each of a hundred places and one forgotten call is an
injection. The template lives beside this file (``templates/report.html.j2``); this module
builds the sections as plain data (text, table cells, PNG bytes) and the template only lays
them out.

Tables read (all optional; columns named as the product writes them):

``daily``
    :func:`sbeh_yield.budgets.energy.daily_budget`: ``seed, bump_id, day, duration_s,
    energy_delivered_wh, vehicles`` (``design``, ``day_type`` where several).
``hourly``
    :func:`sbeh_yield.budgets.energy.hourly_budget`: ``seed, bump_id, day, hour, duration_s,
    energy_delivered_wh``.
``classes``
    :func:`sbeh_yield.budgets.energy.class_budget`: ``seed, bump_id, day, class_key,
    energy_delivered_wh``.
``sizing``
    :func:`sbeh_yield.budgets.sizing.size_devices`: ``seed, bump_id, device, verdict,
    verdict_code, min_battery_wh, battery_wh, device_energy_wh_per_day``.
``monthly``
    ``bump_id, month`` (1-12), ``energy_delivered_kwh_per_day`` (mean delivered energy per day
    in that month [kWh/d]).
``losses``
    ``stage, energy_wh`` in order: the energy remaining after each stage [Wh] (first row: what
    enters, e.g. the tires' work on the covers; last: what is delivered); optionally per
    ``bump_id`` (summed).
``bump_locations``, ``roads``
    :func:`sbeh_yield.inputs.location.network_geometry`: ``bump_id, x_m, y_m, lon_deg,
    lat_deg`` and ``road_id, point, x_m, y_m, lon_deg, lat_deg``.
``economics_bumps``, ``economics_devices``, ``economics_sensitivity``, ``economics_inputs``, ``irradiation``
    :meth:`sbeh_yield.budgets.economics.Assessment.tables`.

The provenance mapping is what the Parquet reports carry (``scenario, seeds, design, drive,
begin_s, end_s, day_types, config_hash, version, ...``); every key is listed in the last
section.
"""

from __future__ import annotations

import base64
import json
import math
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from sbeh_yield import __version__
from sbeh_yield.budgets.demand_fit import GEH_OK, GEH_SHARE_OK, fit_summary
from sbeh_yield.output.headline import TEXT_COLUMNS, headline, num, shown, text_table  # num: the one number format
from sbeh_yield.output import report_figures as fig
from sbeh_yield.io import atomic_path
from sbeh_yield.inputs.vehicles import default_tire

#: Section order: (anchor, title).
SECTIONS = [
    ("question", "The question"),
    ("answer", "The answer per bump"),
    ("demand", "The traffic: how it was made and how well it fits the counts"),
    ("map", "Where the bumps are"),
    ("daily-profile", "Daily profile"),
    ("monthly-profile", "Monthly profile"),
    ("classes", "Energy by vehicle class"),
    ("losses", "Where the energy goes (loss waterfall)"),
    ("limits", "What the rated chain's limits cost"),
    ("sizing", "Which devices run, with which battery"),
    ("cost", "Cost of energy"),
    ("assumptions", "Assumptions and sources of uncertainty"),
    ("provenance", "Provenance"),
]

#: Columns each table needs (a table without them is reported as not computed, naming them).
EXPECTED = {
    "daily": ["seed", "bump_id", "day", "duration_s", "energy_delivered_wh"],
    "hourly": ["seed", "bump_id", "day", "hour", "duration_s", "energy_delivered_wh"],
    "classes": ["seed", "bump_id", "day", "class_key", "energy_delivered_wh"],
    "sizing": ["seed", "bump_id", "device", "verdict", "verdict_code", "min_battery_wh", "battery_wh",
               "device_energy_wh_per_day"],
    "monthly": ["bump_id", "month", "energy_delivered_kwh_per_day"],
    "losses": ["stage", "energy_wh"],
    "bump_locations": ["bump_id", "x_m", "y_m"],
    "economics_bumps": ["bump_id", "upfront", "annual_cost", "lcoe_mean", "lcoe_p50", "lcoe_p90",
                        "energy_delivered_kwh_per_year", "payback_years", "discounted_payback_years"],
    "economics_devices": ["device", "bump_id", "verdict_code", "bump_cost_per_device_year",
                          "pv_cost_per_device_year", "grid_cost_per_device_year", "payback_vs_pv_years"],
}


# --- formatting ------------------------------------------------------------------------------

def cell(text, cls: str = "") -> dict:
    return {"text": str(text), "cls": cls}


def ncell(v, digits: int = 3, **kw) -> dict:
    return cell(num(v, digits, **kw), "num")


def table(caption: str, headers: Sequence[str], rows: Iterable[Sequence[dict]], note: str = "") -> dict:
    return {"caption": caption, "headers": list(headers), "rows": [list(r) for r in rows], "note": note}


def image(png: bytes, alt: str, caption: str = "") -> dict:
    return {"data": base64.b64encode(png).decode("ascii"), "alt": alt, "caption": caption}


def _has(tables: Mapping, name: str) -> bool:
    df = tables.get(name)
    return df is not None and isinstance(df, pd.DataFrame) and len(df) > 0 and \
        all(c in df.columns for c in EXPECTED.get(name, []))


def _why_missing(tables: Mapping, *names: str) -> str:
    parts = []
    for name in names:
        df = tables.get(name)
        need = ", ".join(EXPECTED.get(name, [])) or "see the documentation"
        if df is None:
            parts.append(f"the table '{name}' was not given (expected columns: {need})")
        elif not len(df):
            parts.append(f"the table '{name}' is empty")
        else:
            lack = [c for c in EXPECTED.get(name, []) if c not in df.columns]
            parts.append(f"the table '{name}' lacks the column(s) {', '.join(lack)}")
    return "This report was made without it: " + "; ".join(parts) + "."


# --- the sections ----------------------------------------------------------------------------

class _Report:
    """Builds the sections from the tables (one method per section)."""

    def __init__(self, tables: Mapping, provenance: Mapping, currency: str | None, notes: Sequence[str]):
        self.t = {k: v for k, v in tables.items()}
        self.p = dict(provenance or {})
        self.notes = list(notes)
        self.currency = currency or self.p.get("currency") or "currency"
        w = self.t.get("window")
        #: A window without a clock: figures are the window's as simulated, not per day.
        self.per_window = bool(w is not None and len(w) and "expanded" in w.columns and not w["expanded"].all())
        self.energy = self._bump_energy() if _has(self.t, "daily") else None

    # shared numbers
    def _bump_energy(self) -> pd.DataFrame:
        """The headline per bump (:func:`sbeh_yield.output.headline.headline`): what the terminal shows too."""

        return headline(self.t)

    def _window_warning(self) -> list[str]:
        if self.energy is None or not len(self.energy):
            return []
        out = []
        d = self.t["daily"][self.t["daily"]["duration_s"] > 0]
        h = float(d.groupby("bump_id")["duration_s"].mean().min()) / 3600.0 if len(d) else 0.0
        if self.per_window:
            out.append(f"Only {h:.3g} h were simulated and the simulation clock's start is not stated: the window is "
                       "reported as simulated, not expanded to a day; every 'kWh' below is the energy in the window. "
                       'State when the clock starts ([clock] start = "2026-03-10T08:00", timezone = "Europe/Rome" in '
                       "scenario.toml, or run --start) to expand it by the hourly profile at its real hours.")
            return out
        if "daily_simulated" in self.t and self.t["daily_simulated"] is not None:
            sim = self.t["daily_simulated"]
            hours = float(sim["duration_s"].max()) / 3600.0 if len(sim) else 0.0
            profile = str(self.t["daily"]["profile"].iloc[0]) if "profile" in self.t["daily"] else "?"
            out.append(f"Only {hours:.3g} h of each day were simulated. Figures per day are that window "
                       f"expanded to a day by the stated hourly traffic profile '{profile}' (window.parquet), "
                       "not simulated; run the full day for a decision.")
        elif h < 23.999:
            out.append(f"Only {h:.3g} h of each day were simulated. Figures per day scale that window to "
                       "24 h, which overstates a day if the window is a busy period; run the full day for a "
                       "decision.")
        n = int(d.groupby("bump_id").size().min()) if len(d) else 0
        if self._exceedance():
            out.append("P50 and P90 are the daily energies exceeded with 50 % and 90 % probability over every "
                       "uncertainty source (exceedance.parquet; each source's share in uncertainty.parquet).")
        elif n < 10:
            out.append(f"P50 and P90 come from {n} seed-day(s) per bump"
                       + (" (with one, they are equal)" if n == 1 else "")
                       + ": they show the traffic's day-to-day randomness only with more seeds or days.")
        return out

    def question(self) -> dict:
        p = self.p
        nb = int(self.energy["bump_id"].nunique()) if self.energy is not None else None
        where = p.get("scenario") or "this site"
        what = f"the {nb} energy-harvesting speed bump{'' if nb == 1 else 's'}" if nb else \
            "the energy-harvesting speed bumps"
        lead = [f"How much electrical energy will {what} at {where} deliver per day, which roadside devices can that energy run, and what does "
                "a kilowatt-hour from them cost compared with the grid and with a small solar panel?"]
        bullets = []
        for key, label in [("scenario", "scenario"), ("description", "description"), ("design", "harvester design"),
                           ("drive", "drive (mmr: mechanical motion rectifier; rigid: traditional)"),
                           ("seeds", "traffic seeds"), ("day_types", "day types")]:
            if key in p and p[key] not in (None, "", []):
                v = p[key]
                bullets.append(f"{label}: {', '.join(map(str, v)) if isinstance(v, (list, tuple)) else v}")
        if "begin_s" in p and "end_s" in p:
            b, e = float(p["begin_s"]), float(p["end_s"])
            bullets.append(f"simulated window: {_clock(b)} to {_clock(e)} ({(e - b) / 3600.0:.3g} h)")
        traffic = (f"traffic from measured hourly counts by vehicle class ({p['counts_file']}), each crossing "
                   "drawn from them" if p.get("counts_file") else "traffic simulated with Eclipse SUMO")
        lead.append(f"How it was answered: {traffic}; every axle that crosses a bump is run through a dynamic "
                    "model of the harvester (Todaria et al., SPIE 2015); the energy is summed per hour and day, a "
                    "battery is simulated hour by hour for each device, and costs are discounted over the "
                    "equipment's life.")
        return {"lead": lead, "bullets": bullets}

    def answer(self) -> dict:
        if self.energy is None:
            return {"missing": _why_missing(self.t, "daily")}
        e = self.energy.sort_values("energy_delivered_kwh_per_day_p50", ascending=False, kind="stable")
        lcoe = self._by_bump("economics_bumps", "lcoe_p50")
        headers, text = text_table(e)  # as the terminal shows it
        headers = headers + [f"cost of energy, P50 [{self.currency}/kWh]"]
        kinds = ["" if c in TEXT_COLUMNS else "num" for c in shown(e)]
        rows = [[cell(t[0])] + [cell(v, k) for v, k in zip(t[1:], kinds)]
                + [ncell(lcoe.get(b, math.nan), inf="no energy")] for t, b in zip(text, e["bump_id"])]
        runs = "devices_run" in e and e["devices_run"].map(bool).any()
        best = e.iloc[0]
        p50 = best["energy_delivered_kwh_per_day_p50"]
        power = f"a mean power of {num(p50 * 1000.0 / 24.0)} W"
        if self.per_window:
            lead = [f"In the simulated window (not a day: it has no clock) the bumps deliver between "
                    f"{num(e['energy_delivered_kwh_in_window'].min())} and "
                    f"{num(e['energy_delivered_kwh_in_window'].max())} kWh (mean over seeds, after the power "
                    "electronics)."]
        elif len(e) == 1:
            lead = [f"The bump {best['bump_id']} delivers {num(p50)} kWh a day (P50, after the power electronics), "
                    f"{power}."]
        else:
            lead = [f"The {len(e)} bumps deliver between {num(e['energy_delivered_kwh_per_day_p50'].min())} and "
                    f"{num(e['energy_delivered_kwh_per_day_p50'].max())} kWh a day (P50, after the power "
                    f"electronics); the best, {best['bump_id']}, delivers {num(p50)} kWh a day, {power}."]
        if runs:
            lead.append("Devices are named where the bump runs them with no loss of load in the steady state "
                        "(the worst traffic seed decides): with the default battery, or with the larger one named.")
        return {"lead": lead, "warnings": self._window_warning(),
                "tables": [table("Energy delivered per bump", headers, rows,
                                 "P50 and P90: the daily energy exceeded with 50 % and 90 % probability over every "
                                 "uncertainty source (exceedance.parquet), as in wind and solar yield assessments. "
                                 "Generator energy: before the rated chain's limits and the power electronics."
                                 if self._exceedance() else
                                 "P50: the median seed-day; P90: the value exceeded on 90 % of the seed-days "
                                 "(the 10th percentile), as in wind and solar yield assessments. Generator energy: "
                                 "before the rated chain's limits and the power electronics.")]}

    def _exceedance(self) -> bool:
        return self.energy is not None and len(self.energy) and self.energy["basis"].iloc[0] == "exceedance"

    def _by_bump(self, name: str, column: str) -> dict:
        df = self.t.get(name)
        if not _has(self.t, name) or column not in df.columns:
            return {}
        return df.groupby("bump_id")[column].min().to_dict()

    def demand(self) -> dict:
        """How the demand was made (provenance ``demand_mode``/``demand_notes``) and the fit to the counts."""
        mode = self.p.get("demand_mode")
        notes = [str(n) for n in (self.p.get("demand_notes") or [])]
        fit = self.t.get("demand_fit")
        s = fit_summary(fit) if isinstance(fit, pd.DataFrame) else None
        if mode is None and s is None:
            return {"lead": ["The scenario's own SUMO demand (no [demand] table): nothing says how it compares with "
                             "counts at these streets."]}
        words = {"counts": "sampled from candidate routes with SUMO's routeSampler.py to match the hourly counts "
                           f"by class at the stations of {self.p.get('demand_counts_file', 'the counts file')}",
                 "road_class": "a DEFAULT BY OSM ROAD CLASS, not counted: each street's AADT range middle "
                               "(data/road_class_demand.toml) split by the hourly profile, sampled with SUMO's "
                               "routeSampler.py; its spread enters the uncertainty budget as demand uncertainty",
                 "random": "uniform random trips over the whole network (randomTrips.py), not counted"}
        lead = [f"Traffic: {words.get(mode, 'the scenario own demand')}."]
        routes = self.p.get("demand_routes")
        if routes:
            lead.append(f"The run sampled these routes to the counts ({sum(routes.get('vehicles', {}).values()):,} "
                        f"vehicles, seed {routes.get('seed')}) and drove them IN PLACE OF the scenario's own routes "
                        f"({', '.join(routes.get('replaced') or []) or 'none'}).")
        warnings_, tables = [], []
        if mode in ("road_class", "random"):
            warnings_.append("The demand is not a count at these streets: the energy scales with the vehicles over a "
                             "bump, so count the candidate streets (sbeh-yield osm --counts) before deciding.")
        if s is not None:
            lead.append(f"Fit: GEH < {GEH_OK:g} for {s['share_ok']:.0%} of the {s['n']} counted station-hours by class "
                        f"(the UK DMRB calibration criterion asks at least {GEH_SHARE_OK:.0%}: "
                        f"{'met' if s['meets'] else 'NOT met'}); counted {s['counted']:,}, simulated "
                        f"{s['simulated']:,} vehicles at {s['stations']} station(s).")
            if not s["meets"]:
                warnings_.append("The simulated traffic does not reproduce the counts to the DMRB criterion: the "
                                 "energies are for other traffic than the one counted.")
            worst = fit.groupby("station").agg(counted=("counted_vehicles", "sum"),
                                               simulated=("simulated_vehicles", "sum"), geh=("geh", "mean"),
                                               geh_max=("geh", "max"), ok=("geh", lambda g: float((g < GEH_OK).mean())))
            worst = worst.sort_values("geh", ascending=False, kind="stable")
            tables.append(table("Stations, worst fit first", ["station", "counted", "simulated", "mean GEH",
                                                              "largest GEH", f"share GEH < {GEH_OK:g}"],
                                [[cell(st), ncell(r.counted), ncell(r.simulated), ncell(r.geh, 2), ncell(r.geh_max, 2),
                                  cell(f"{r.ok:.0%}")] for st, r in worst.iterrows()],
                                "Counted and simulated are summed over the hours, classes and seeds; "
                                "demand_fit.parquet has each hour and class."))
        return {"lead": lead, "bullets": notes, "warnings": warnings_, "tables": tables}

    def map(self) -> dict:
        if not _has(self.t, "bump_locations"):
            return {"missing": _why_missing(self.t, "bump_locations")}
        loc = self.t["bump_locations"]
        energy = self.energy.groupby("bump_id")["energy_delivered_kwh_per_day_p50"].max() \
            if self.energy is not None else pd.Series(dtype=float)  # the best design / day type
        roads = self.t.get("roads")
        geo = "lat_deg" in loc and bool(np.isfinite(loc["lat_deg"].to_numpy(dtype=float)).all())
        site = self.p.get("site_lon_lat_deg")
        lead = ["Longitude and latitude from the network's projection (WGS 84); bumps.geojson has each bump there "
                "with its delivered P50/P90, vehicles per day and the devices it runs, for a GIS or a web map."
                if geo else
                "The network has no geographic projection: positions are the network's x/y in metres, and no "
                "bumps.geojson was written (GeoJSON is longitude/latitude; a network imported from OpenStreetMap, "
                "`sbeh-yield osm`, or converted with netconvert --proj.utm has one). "
                + (f"The site's location was given separately (longitude {site[0]}, latitude {site[1]} deg)."
                   if site else "The site's location is missing (give --latitude and --longitude for the solar "
                                "comparison).")]
        rows = [[cell(r.bump_id), ncell(r.x_m, 5), ncell(r.y_m, 5),
                 ncell(getattr(r, "lon_deg", math.nan), 8), ncell(getattr(r, "lat_deg", math.nan), 8)]
                for r in loc.itertuples()]
        return {"lead": lead, "images": [image(fig.bump_map(loc, roads, energy), "map of the bumps",
                                               "Bumps coloured by delivered energy (P50) [kWh/day]; grey: roads.")],
                "tables": [table("Bump positions", ["bump", "x [m]", "y [m]", "longitude [deg]", "latitude [deg]"],
                                 rows)]}

    def daily_profile(self) -> dict:
        if not _has(self.t, "hourly"):
            return {"missing": _why_missing(self.t, "hourly")}
        return {"lead": ["Energy delivered in each hour of the day, mean over the simulated seed-days; it follows "
                         "the traffic, with the heavy vehicles weighing most."],
                "images": [image(fig.daily_profile(self.t["hourly"]), "daily profile",
                                 "Delivered energy per hour of the day [Wh] per bump.")]}

    def monthly_profile(self) -> dict:
        if not _has(self.t, "monthly"):
            return {"missing": _why_missing(self.t, "monthly")}
        return {"images": [image(fig.monthly_profile(self.t["monthly"]), "monthly profile",
                                 "Delivered energy per day by month [kWh/day] per bump.")]}

    def classes(self) -> dict:
        if not _has(self.t, "classes"):
            return {"missing": _why_missing(self.t, "classes")}
        c = self.t["classes"]
        share = c.groupby("class_key")["energy_delivered_wh"].sum()
        share = (share / share.sum()).sort_values(ascending=False) if share.sum() > 0 else share
        rows = [[cell(k), ncell(100.0 * v)] for k, v in share.items()]
        return {"images": [image(fig.energy_by_class(c), "energy by vehicle class",
                                 "Delivered energy per bump by vehicle class [Wh] in the simulated part of a day, mean of the seed-days.")],
                "tables": [table("Share of the delivered energy by vehicle class (all bumps)",
                                 ["vehicle class", "share [%]"], rows)]}

    def losses(self) -> dict:
        if not _has(self.t, "losses"):
            return {"missing": _why_missing(self.t, "losses")}
        d = self.t["losses"]
        total = d.groupby(d["stage"].astype(str), sort=False)["energy_wh"].sum()
        first = float(total.iloc[0]) if len(total) else 0.0
        rows = [[cell(k), ncell(v), ncell(100.0 * v / first if first > 0 else math.nan)] for k, v in total.items()]
        return {"images": [image(fig.loss_waterfall(d), "loss waterfall",
                                 "Energy left after each stage [Wh], summed over bumps.")],
                "tables": [table("Energy after each stage", ["stage", "energy [Wh]", "of the first stage [%]"],
                                 rows)]}

    def limits(self) -> dict:
        d = self.t.get("daily_simulated", self.t.get("daily"))
        cols = [f"clipped_{k}_wh" for k in LIMIT_NAMES]
        if d is None or not len(d) or not all(c in d.columns for c in ["energy_wh", "energy_delivered_wh", *cols]):
            return {"missing": "The daily budget has no clipped energy by limit (a run before the rated chain, or "
                               "results without ratings)."}
        d = d[d["duration_s"] > 0]
        per_day = d[["energy_wh", "energy_delivered_wh", *cols]].mul(86400.0 / d["duration_s"], axis=0)
        mean = per_day.groupby(d["bump_id"].astype(str)).mean()
        rows = []
        for bump, r in mean.iterrows():
            e = r["energy_wh"]
            shares = [100.0 * r[c] / e if e > 0 else math.nan for c in cols]
            worst = max(zip(shares, LIMIT_NAMES.values()), key=lambda x: (0 if math.isnan(x[0]) else x[0]))
            rows.append([cell(bump), ncell(e)] + [ncell(s) for s in shares]
                        + [ncell(100.0 * r["energy_delivered_wh"] / e if e > 0 else math.nan),
                           cell(worst[1] if worst[0] > 0.5 else "none")])
        headers = ["bump", "generator energy [Wh/day]"] + [f"{v} [%]" for v in LIMIT_NAMES.values()] + \
                  ["delivered [%]", "limit that costs most"]
        return {"lead": ["The generator feeds a DC bus; a brake chopper holds the bus at the first of the generator's "
                         "speed limit and the converter's maximum voltage (the extra current then heats the winding), "
                         "and burns what the converter cannot take below its start-up voltage or above its current "
                         "and power ratings (docs/physics.md, Rated chain). Each column is the share of the generator "
                         "energy a limit costs; `sbeh-yield sweep` re-harvests the run's axles with other gearing, "
                         "loads and converters."],
                "tables": [table("Share of the generator energy each limit costs, mean seed-day", headers, rows)]}

    def sizing(self) -> dict:
        if not _has(self.t, "sizing"):
            return {"missing": _why_missing(self.t, "sizing")}
        worst = _worst_seed(self.t["sizing"])
        devices = sorted(worst["device"].unique())
        energy = worst.groupby("device")["device_energy_wh_per_day"].first()
        rows = []
        for bump, g in worst.groupby("bump_id", sort=True):
            g = g.set_index("device")
            rows.append([cell(bump)] + [cell(g.loc[d, "verdict"], g.loc[d, "verdict_code"]) if d in g.index
                                        else cell("–") for d in devices])
        headers = ["bump"] + [f"{d} ({num(energy[d])} Wh/day)" for d in devices]
        battery = worst["battery_wh"].iloc[0]
        return {"lead": [f"For each bump and device, the battery is simulated hour by hour with the simulated "
                         f"day(s) repeated until they settle (default battery {num(battery)} Wh). 'runs': the "
                         "default battery is enough; 'runs with battery ≥ X Wh': a larger one is; 'cannot run': "
                         "the bump delivers less than the device uses. The worst traffic seed decides."],
                "tables": [table("Verdict per bump and device", headers, rows)]}

    def cost(self) -> dict:
        if not _has(self.t, "economics_bumps"):
            return {"missing": _why_missing(self.t, "economics_bumps")}
        cur = self.currency
        b = self.t["economics_bumps"]
        lead = [f"Money in {cur}, real terms. Levelised cost of energy: LCOE = Σ_t (I_t + M_t)/(1+r)^t ÷ "
                "Σ_t E_t/(1+r)^t over the life, with investment I, maintenance M, delivered energy E and real "
                "discount rate r; with constant yearly figures it is Σ_i (C_i·CRF(r, N_i) + M_i) / E, "
                "CRF(r, N) = r(1+r)^N / ((1+r)^N − 1), for each component i (bump, electronics) with cost C_i "
                "and life N_i. Payback against the grid: the installed cost over the yearly value of the "
                "delivered energy at the grid tariff less maintenance ('never' where that is not positive)."]
        rows = [[cell(_bump_label(r)), ncell(r.energy_delivered_kwh_per_year), ncell(r.upfront, 4),
                 ncell(r.annual_cost), ncell(r.lcoe_p50, inf="no energy"), ncell(r.lcoe_p90, inf="no energy"),
                 ncell(getattr(r, "grid_value_per_year", math.nan)), ncell(r.payback_years),
                 ncell(r.discounted_payback_years)] for r in b.itertuples()]
        tables = [table("Cost of energy per bump",
                        ["bump", "delivered kWh/year (mean)", f"installed cost [{cur}]", f"annual cost [{cur}/yr]",
                         f"LCOE P50 [{cur}/kWh]", f"LCOE P90 [{cur}/kWh]", f"grid value [{cur}/yr]",
                         "payback [yr]", "discounted payback [yr]"], rows)]
        images = []
        if _has(self.t, "economics_devices"):
            d = self.t["economics_devices"]
            images.append(image(fig.cost_comparison(d, cur), "cost per device-year",
                                f"Cost per device-year powered [{cur}/yr]: harvesting bump (the cheapest bump "
                                "that runs the device) against a PV panel with battery and against the grid."))
            tables.append(self._device_table(d))
        else:
            lead.append("Costs per device were not computed: " + _why_missing(self.t, "economics_devices"))
        if _has(self.t, "irradiation"):
            irr = self.t["irradiation"]
            src = str(irr["source"].iloc[0]) if "source" in irr.columns else ""
            tables.append(table("Irradiation used for the PV alternative (plane of the panel)",
                                ["month", "kWh/m²/day"],
                                [[cell(int(r.month)), ncell(r.irradiation_kwh_per_m2_day)] for r in irr.itertuples()],
                                src))
        inp = self.t.get("economics_inputs")
        if inp is not None and len(inp) and "input" in inp.columns:
            conn = inp.loc[inp["input"] == "grid.connection_cost", "value"]
            if len(conn) and float(conn.iloc[0]) == 0.0:
                lead.append("The grid's connection cost is 0 here (a supply at hand), so the grid is the cheapest "
                            "source wherever a device can be connected; where it cannot, set grid.connection_cost "
                            "to the quote for bringing power to the device.")
        sens = self.t.get("economics_sensitivity")
        if sens is not None and len(sens):
            tables.append(table("What moves the cost of energy (each input over its range, one at a time; "
                                "median bump)", ["input", "low", "high", f"LCOE at low [{cur}/kWh]",
                                                 f"LCOE at high [{cur}/kWh]"],
                                [[cell(r.input), ncell(r.low), ncell(r.high), ncell(r.lcoe_at_low),
                                  ncell(r.lcoe_at_high)] for r in sens.itertuples()]))
        return {"lead": lead, "images": images, "tables": tables}

    def _device_table(self, d: pd.DataFrame) -> dict:
        cur = self.currency
        rows = []
        for dev, g in d.groupby("device", sort=True):
            ok = g[g["bump_cost_per_device_year"].notna()]
            best = ok.sort_values("bump_cost_per_device_year").iloc[0] if len(ok) else g.iloc[0]
            cheapest = _cheapest(best)
            rows.append([cell(dev), ncell(best.get("device_energy_wh_per_day", math.nan)),
                         cell(", ".join(map(str, ok["bump_id"])) or "none"),
                         ncell(best["bump_cost_per_device_year"]) if len(ok) else cell("cannot run", "cannot_run"),
                         ncell(best["pv_cost_per_device_year"]),
                         cell(f"{num(best.get('pv_peak_power_w', math.nan))} W, "
                              f"{num(best.get('pv_battery_wh', math.nan))} Wh"),
                         ncell(best["grid_cost_per_device_year"]), ncell(best["payback_vs_pv_years"]),
                         cell(cheapest)])
        return table("Cost per device-year powered",
                     ["device", "uses [Wh/day]", "bumps that run it", f"by bump [{cur}/yr]", f"by PV [{cur}/yr]",
                      "PV panel, battery", f"by grid [{cur}/yr]", "bump's payback against PV [yr]", "cheapest"],
                     rows, "By bump: the bump's and electronics' annual cost plus the battery the sizing needs. "
                           "By grid: the device's energy at the tariff plus the connection's annual cost.")

    def assumptions(self) -> dict:
        bullets = [
            "Traffic: SUMO's demand (how it was made: section 3) and driver behaviour; the spread between P50 and P90 "
            "over seeds alone shows only their randomness, not the uncertainties below.",
            "Crossing speeds come from SUMO drivers slowing for the bump; real drivers' speeds over harvesting "
            "bumps are not measured here.",
            "Vehicles: quarter-car parameters and axle loads per class from published sets (data/vehicles); a "
            "real fleet differs.",
            "Harvester: the paper's Table 1 parameters as printed (its inconsistencies are recorded in the design "
            "file, and their other readings enter the uncertainty as model-form sources); the mechanical damping "
            "ratio (10 %) is the paper's assumption, not a measurement.",
            f"Tire: every axle model's tire is the {_default_tire()} model, the one the public measurements support "
            "(docs/validation.md); the other model's result, the other readings of Table 1 and the default model's "
            "error against the measurements (27 %) are in the P90 (model_form in uncertainty.parquet).",
            "Electronics and battery: fixed efficiencies; the battery is simulated hourly.",
            "Economics: real terms, the same energy every year (no traffic growth, no wear), equipment replaced at "
            "the end of its life; costs marked 'estimate' below are not quotes.",
        ]
        tables = []
        inp = self.t.get("economics_inputs")
        if inp is not None and len(inp):
            est = int(inp["source"].astype(str).str.startswith("estimate").sum())
            bullets.append(f"{est} of the {len(inp)} cost inputs are estimates (no published figure at hand): "
                           "replace them with local quotes before signing.")
            tables.append(table("Cost inputs, their plausible ranges and sources",
                                ["input", "value", "low", "high", "source"],
                                [[cell(r.input), ncell(r.value), ncell(r.low), ncell(r.high), cell(r.source)]
                                 for r in inp.itertuples()]))
        return {"bullets": bullets + list(self.notes), "tables": tables}

    def provenance(self) -> dict:
        if not self.p:
            return {"missing": "No provenance was given to the report."}
        rows = [[cell(k), cell(v if isinstance(v, str) else json.dumps(v, default=str, ensure_ascii=False))]
                for k, v in sorted(self.p.items())]
        return {"lead": ["Everything needed to reproduce the numbers: the same inputs (their SHA-256 is in the "
                         "configuration hash) and seeds give the same results."],
                "tables": [table("Provenance", ["key", "value"], rows)]}


#: The rated chain's limits, as the daily budget's clipped_<key>_wh columns name them.
LIMIT_NAMES = {"speed": "generator speed", "voltage": "converter voltage", "cutin": "converter start-up",
               "current": "converter current", "power": "converter power"}


def _default_tire() -> str:

    return "point-follower" if default_tire() == "point" else "enveloping"


def _clock(s: float) -> str:
    d, rem = divmod(int(round(s)), 86400)
    h, rem = divmod(rem, 3600)
    return (f"day {d} " if d else "") + f"{h:02d}:{rem // 60:02d}"


def _bump_label(r) -> str:
    parts = [str(getattr(r, c)) for c in ("design", "day_type") if hasattr(r, c)]
    return f"{r.bump_id}" + (f" ({', '.join(parts)})" if parts else "")


def _worst_seed(sizing: pd.DataFrame) -> pd.DataFrame:
    """One row per (bump, device): the seed that needs the largest battery."""
    s = sizing.sort_values(["bump_id", "device", "min_battery_wh", "seed"], kind="stable")
    return s.groupby(["bump_id", "device"], sort=True).tail(1)


def _cheapest(row) -> str:
    options = {"harvesting bump": row.get("bump_cost_per_device_year", math.nan),
               "PV + battery": row.get("pv_cost_per_device_year", math.nan),
               "grid": row.get("grid_cost_per_device_year", math.nan)}
    options = {k: float(v) for k, v in options.items() if v is not None and not math.isnan(float(v))}
    return min(options, key=options.get) if options else "–"


def _made(provenance: Mapping) -> str:
    h = provenance.get("config_hash")
    return f" from the run with configuration hash {str(h)[:16]}…" if h else ""


def build_sections(tables: Mapping[str, pd.DataFrame | None], provenance: Mapping | None = None, *,
                   currency: str | None = None, notes: Sequence[str] = ()) -> list[dict]:
    """The report's sections as plain data (anchor, title, lead, tables, images, missing, ...)."""
    rep = _Report(tables, provenance or {}, currency, notes)
    builders: dict[str, Callable[[], dict]] = {
        "question": rep.question, "answer": rep.answer, "demand": rep.demand, "map": rep.map, "daily-profile": rep.daily_profile,
        "monthly-profile": rep.monthly_profile, "classes": rep.classes, "losses": rep.losses, "limits": rep.limits,
        "sizing": rep.sizing, "cost": rep.cost, "assumptions": rep.assumptions, "provenance": rep.provenance}
    out = []
    for anchor, title in SECTIONS:
        s = {"lead": [], "bullets": [], "images": [], "tables": [], "after": [], "warnings": [], "missing": "",
             **builders[anchor]()}
        out.append({"anchor": anchor, "title": title, **s})
    return out


def render_html(tables: Mapping[str, pd.DataFrame | None], provenance: Mapping | None = None, *,
                title: str | None = None, currency: str | None = None, notes: Sequence[str] = ()) -> str:
    """The report as an HTML string (see :func:`render_report`)."""
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(Path(__file__).with_name("templates")),
                             autoescape=True, undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
    prov = dict(provenance or {})
    scenario = prov.get("scenario")
    title = title or f"Energy-harvesting speed bumps{': ' + str(scenario) if scenario else ''} — yield assessment"
    sub = f"sbeh-yield {prov.get('version', __version__)}"
    if prov.get("design"):
        d = prov["design"]
        sub += f" · design {', '.join(map(str, d)) if isinstance(d, (list, tuple)) else d}"
    return env.get_template("report.html.j2").render(
        title=title, subtitle=sub, version=prov.get("version", __version__), made=_made(prov),
        sections=build_sections(tables, prov, currency=currency, notes=notes))


def render_report(tables: Mapping[str, pd.DataFrame | None], path: str | Path, *,
                  provenance: Mapping | None = None, title: str | None = None, currency: str | None = None,
                  notes: Sequence[str] = ()) -> Path:
    """Write the self-contained ``report.html`` (atomically) and return its path.

    Parameters
    ----------
    tables : mapping name -> DataFrame or None
        The tables of the module docstring; any may be missing (its section then says so).
    path : path
        Where to write the file (its folder is created).
    provenance : mapping, optional
        The run's provenance (listed in the last section; ``scenario``, ``seeds``, ``begin_s``,
        ``end_s``, ... also feed the first).
    title : str, optional
        Page title (default from the scenario name).
    currency : str, optional
        Currency of the economics tables (default ``provenance["currency"]``).
    notes : sequence of str
        Extra assumptions or caveats, listed in the assumptions section.
    """
    text = render_html(tables, provenance, title=title, currency=currency, notes=notes)
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(path)
