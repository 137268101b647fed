"""How well the simulated traffic reproduces the counts: ``demand_fit`` per station, hour and class.

For each counted (station, hour, class) inside the simulated window, per seed and day type:
``counted_vehicles`` (the file's) and ``simulated_vehicles``, from the run's own crossings where
the station is a bump (vehicles crossing it in that hour, each once) and from SUMO's edgeData
on the station's edge(s) otherwise (vehicles entering the edge in that hour; the traffic layer
adds them, :func:`sbeh_yield.traffic.layer.station_meandata`); a station of both directions
sums its two edges. ``geh`` is the GEH statistic of the hourly flows. The usual calibration
criterion (UK DMRB, TA 46/97 and its successors; TfL's modelling guidelines): GEH < 5 for at
least 85 % of the counts.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from sbeh_yield.inputs.stations import geh

#: GEH below this is a good hourly fit; the share of counts that must meet it (UK DMRB).
GEH_OK = 5.0
GEH_SHARE_OK = 0.85
COLUMNS = ("seed", "day_type", "station", "direction", "hour", "class_key", "counted_vehicles",
           "simulated_vehicles", "geh")


def demand_fit(spec, crossings: pd.DataFrame, stats_by_run: dict[tuple[int, str], dict], begin_s: float,
               end_s: float) -> pd.DataFrame:
    """The fit table (:data:`COLUMNS`); empty (no columns) without counts.

    ``stats_by_run``: ``(seed, day_type) -> the unit's stats`` (``station_counts`` from the layer).
    """
    if spec is None or spec.counts is None or spec.stations is None:
        return pd.DataFrame()
    counts = spec.counts.counts
    hours = [h for h in range(24) if h * 3600.0 < end_s and (h + 1) * 3600.0 > begin_s]
    counts = counts[counts["hour"].isin(hours)]
    stations = spec.stations
    cr = crossings.drop_duplicates(["seed", "day_type", "bump_id", "vehicle_id"]) if len(crossings) else crossings
    if len(cr):
        cr = cr.assign(hour=(cr["time_s"] // 3600.0).astype("int64") % 24)
    rows = []
    for (seed, day_type), stats in sorted(stats_by_run.items()):
        edge_counts = pd.DataFrame(stats.get("station_counts") or [], columns=["edge", "begin_s", "class_key", "entered"])
        edge_counts["hour"] = (edge_counts["begin_s"] // 3600).astype("int64") % 24
        mine = cr[(cr["seed"] == seed) & (cr["day_type"] == day_type)] if len(cr) else cr
        for r in counts.itertuples():
            st = stations[(stations["station"] == r.station) & (stations["direction"] == r.direction)]
            bumps = [b for b in st["bump_id"] if b]
            if bumps and len(bumps) == len(st):
                sel = mine[mine["bump_id"].isin(bumps) & (mine["hour"] == r.hour) & (mine["class_key"] == r.class_key)] \
                    if len(mine) else mine
                sim = int(len(sel))
            else:
                sel = edge_counts[edge_counts["edge"].isin(st["edge"]) & (edge_counts["hour"] == r.hour)
                                  & (edge_counts["class_key"] == r.class_key)]
                sim = int(sel["entered"].sum())
            rows.append((int(seed), str(day_type), r.station, r.direction, int(r.hour), r.class_key, int(r.count), sim))
    df = pd.DataFrame(rows, columns=list(COLUMNS[:-1]))
    df["geh"] = geh(df["simulated_vehicles"], df["counted_vehicles"])
    return df.astype({"counted_vehicles": np.int64, "simulated_vehicles": np.int64})


def fit_summary(fit: pd.DataFrame) -> dict | None:
    """``share_ok`` (GEH < 5, of station-hour-class rows over seeds), ``n``, ``meets`` (>= 85 %), the
    worst stations (largest mean GEH) and the counted and simulated totals; None without a fit."""
    if fit is None or not len(fit) or "geh" not in fit:
        return None
    share = float((fit["geh"] < GEH_OK).mean())
    worst = (fit.groupby("station")["geh"].mean().sort_values(ascending=False, kind="stable").head(3))
    return {"share_ok": share, "n": int(len(fit)), "meets": share >= GEH_SHARE_OK,
            "worst": [(s, float(g)) for s, g in worst.items()],
            "counted": int(fit["counted_vehicles"].sum()), "simulated": int(fit["simulated_vehicles"].sum()),
            "stations": int(fit["station"].nunique())}


def fit_line(fit: pd.DataFrame) -> str | None:
    """One line for the end of ``run``; None without counts."""
    s = fit_summary(fit)
    if s is None:
        return None
    worst = ", ".join(f"{st} (GEH {g:.1f})" for st, g in s["worst"][:2])
    return (f"demand fit: GEH < {GEH_OK:g} for {s['share_ok']:.0%} of {s['n']} counted station-hours by class at "
            f"{s['stations']} station(s) ({'meets' if s['meets'] else 'misses'} the DMRB criterion of "
            f"{GEH_SHARE_OK:.0%}); counted {s['counted']:,}, simulated {s['simulated']:,} vehicles; worst: {worst} "
            "(demand_fit.parquet)")


__all__ = ["demand_fit", "fit_summary", "fit_line", "GEH_OK", "GEH_SHARE_OK", "COLUMNS"]
