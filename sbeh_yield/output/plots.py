"""PNG plots of the budgets and the sizing: daily profile, energy by class, state of charge.

Figures are built with :class:`matplotlib.figure.Figure` on the Agg canvas (no pyplot, no
global backend state) and written atomically with :func:`sbeh_yield.output.parquet.atomic_path`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from sbeh_yield.columns import require
from sbeh_yield.io import atomic_path
from sbeh_yield.output.labels import place_labels

#: Vehicle classes in a fixed order, so that each keeps its colour from plot to plot.
CLASS_ORDER = ["passenger_car", "suv", "van", "motorcycle", "bus", "coach", "rigid_truck",
               "articulated_truck", "emergency"]
MAX_LINES = 8
DPI = 120
#: Longest id drawn whole in a plot [characters]: longer ones end in "..." (the tables and the
#: report's text keep every id whole). 40 characters fit a legend column of a 9-inch figure.
LABEL_CHARS = 40


def plain(text, limit: int = LABEL_CHARS) -> str:
    """``text`` as a plot draws it: at most ``limit`` characters (a longer one cut, ending in
    an ellipsis) and literally (``$`` escaped: no mathtext)."""
    text = str(text)
    if len(text) > limit:
        text = text[:limit - 1] + "\u2026"
    return text.replace("$", r"\$")


def _save(fig: Figure, path: str | Path) -> Path:
    FigureCanvasAgg(fig)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI)
    return Path(path)


def _need(df: pd.DataFrame, columns: list[str], what: str) -> None:
    require(df, columns, what=what)


def _no_data(ax, text: str = "no data") -> None:
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4")


def _top_bumps(values: pd.Series, n: int = MAX_LINES) -> list[str]:
    """The ``n`` bumps with the largest values (ties by name), in that order."""
    order = sorted(values.items(), key=lambda kv: (-kv[1], str(kv[0])))
    return [k for k, _ in order[:n]]


def plot_daily_profile(hourly: pd.DataFrame, path: str | Path, *,
                       column: str = "energy_delivered_wh") -> Path:
    """:func:`daily_profile_figure` as a PNG file (atomic)."""
    return _save(daily_profile_figure(hourly, column=column), path)


def daily_profile_figure(hourly: pd.DataFrame, *, column: str = "energy_delivered_wh") -> Figure:
    """Energy per hour of the day [Wh] per bump: mean over days and seeds, P10-P90 band.

    Partial hours (at the ends of the simulated window) are scaled to a full hour; hours never
    simulated are gaps. At most :data:`MAX_LINES` bumps are drawn, those with the most energy.
    """
    _need(hourly, ["seed", "bump_id", "day", "hour", "duration_s", column], "hourly")
    fig = Figure(figsize=(9, 5), layout="constrained")
    ax = fig.add_subplot()
    df = hourly[hourly["duration_s"] > 0].copy()
    df["per_hour"] = df[column] * 3600.0 / df["duration_s"]
    bumps = df["bump_id"].unique()
    top = _top_bumps(df.groupby("bump_id")["per_hour"].mean()) if len(df) else []
    samples = df.groupby(["seed", "day"]).ngroups
    for bump in top:
        g = df[df["bump_id"] == bump].groupby("hour")["per_hour"]
        stats = pd.DataFrame({"mean": g.mean(), "p10": g.quantile(0.1), "p90": g.quantile(0.9)})
        stats = stats.reindex(range(24))
        x = stats.index.to_numpy() + 0.5
        (line,) = ax.plot(x, stats["mean"], marker="o", ms=3, label=plain(bump))
        if samples > 1:
            ax.fill_between(x, stats["p10"], stats["p90"], color=line.get_color(), alpha=0.15,
                            linewidth=0)
    if not top:
        _no_data(ax)
    what = {"energy_wh": "at the generator", "energy_load_wh": "to the load",
            "energy_delivered_wh": "delivered after power electronics"}.get(column, column)
    shown = f" (top {len(top)} of {len(bumps)} bumps)" if len(bumps) > len(top) else ""
    band = ", band P10-P90 over seed-days" if samples > 1 else ""
    ax.set_title(f"Daily energy profile per bump: energy {what}{shown}\n"
                 f"mean over {samples} seed-day(s){band}")
    ax.set_xlabel("hour of the day [h]")
    ax.set_ylabel("energy per hour [Wh]  (= mean power [W])")
    ax.set_xlim(0, 24)
    ax.set_xticks(range(0, 25, 3))
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    if top:
        ax.legend(title="bump", fontsize="small", ncols=2)
    return fig


def plot_energy_by_class(class_budget: pd.DataFrame, path: str | Path, *,
                         column: str = "energy_delivered_wh") -> Path:
    """:func:`energy_by_class_figure` as a PNG file (atomic)."""
    return _save(energy_by_class_figure(class_budget, column=column), path)


def energy_by_class_figure(class_budget: pd.DataFrame, *, column: str = "energy_delivered_wh") -> Figure:
    """Stacked bars per bump of the energy [Wh] by vehicle class in a simulated day (or window),
    mean over the seed-days.

    The mean divides by the number of (seed, day) pairs in the table (all bumps together),
    so a day without traffic at one bump still counts for it.
    """
    _need(class_budget, ["seed", "bump_id", "day", "class_key", column], "class_budget")
    fig = Figure(figsize=(9, 5), layout="constrained")
    ax = fig.add_subplot()
    samples = max(1, class_budget.groupby(["seed", "day"]).ngroups)
    table = class_budget.pivot_table(index="bump_id", columns="class_key", values=column,
                                     aggfunc="sum", fill_value=0.0) / samples
    if table.empty:
        _no_data(ax)
    else:
        classes = [c for c in CLASS_ORDER if c in table.columns] + \
                  sorted(c for c in table.columns if c not in CLASS_ORDER)
        table = table.loc[sorted(table.index, key=lambda b: (-table.loc[b].sum(), str(b)))[::-1]]
        colours = {c: f"C{i % 10}" for i, c in enumerate(CLASS_ORDER)}
        left = np.zeros(len(table))
        y = np.arange(len(table))
        for i, c in enumerate(classes):
            v = table[c].to_numpy()
            ax.barh(y, v, left=left, color=colours.get(c, f"C{(len(CLASS_ORDER) + i) % 10}"),
                    label=plain(str(c).replace("_", " ")))
            left += v
        for yi, total in zip(y, left):
            ax.text(total, yi, f" {total:.3g}", va="center", fontsize="small")
        ax.set_yticks(y, [plain(b) for b in table.index])
        ax.set_xlim(0, left.max() * 1.12 if left.max() > 0 else 1)
        ax.legend(title="vehicle class", fontsize="small", loc="lower right")
    what = {"energy_wh": "at the generator", "energy_load_wh": "to the load",
            "energy_delivered_wh": "delivered"}.get(column, column)
    ax.set_title(f"Energy by vehicle class per bump (energy {what}, mean of {samples} seed-day(s))")
    ax.set_xlabel("energy in the simulated part of a day [Wh]")
    ax.set_ylabel("bump")
    ax.grid(axis="x", alpha=0.3)
    return fig


def plot_soc(soc: pd.DataFrame, path: str | Path, *, seed: int | None = None) -> Path:
    """State of charge [%] over the repeated series: one panel per device, one line per bump.

    Each line is labelled with its bump and verdict; the battery is the one the verdict names
    (its capacity is in the label). Only one seed is drawn (default: the smallest).
    """
    _need(soc, ["seed", "bump_id", "device", "verdict", "capacity_wh", "time_h", "soc"], "soc")
    if len(soc) and seed is None:
        seed = int(soc["seed"].min())
    df = soc[soc["seed"] == seed] if len(soc) else soc
    devices = list(dict.fromkeys(df["device"])) if len(df) else []
    n = max(1, len(devices))
    ncols = 1 if n == 1 else 2
    nrows = int(np.ceil(n / ncols))
    fig = Figure(figsize=(11, 2.6 * nrows + 0.8), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex=True)
    for ax in axes.flat[len(devices):]:
        ax.set_visible(False) if devices else _no_data(ax)
    for ax, dev in zip(axes.flat, devices):
        d = df[df["device"] == dev]
        bumps = list(dict.fromkeys(d["bump_id"]))
        mean_soc = d.groupby("bump_id")["soc"].mean()
        shown = [b for b in bumps if b in set(_top_bumps(-mean_soc, MAX_LINES))]
        for bump in shown:
            g = d[d["bump_id"] == bump]
            label = f"{plain(bump)}: {g['verdict'].iloc[0]} ({g['capacity_wh'].iloc[0]:.3g} Wh)"
            ax.plot(g["time_h"] / 24.0, 100.0 * g["soc"], lw=1.0, label=label)
        more = f", {len(shown)} of {len(bumps)} bumps" if len(shown) < len(bumps) else ""
        ax.set_title(f"{dev}{more}", fontsize="medium")
        ax.set_ylim(-2, 102)
        ax.set_ylabel("state of charge [%]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="x-small", loc="center right", framealpha=0.85)
    for col in range(ncols):  # the lowest visible panel of each column carries the time axis
        visible = [axes[r, col] for r in range(nrows) if axes[r, col].get_visible()]
        if visible:
            visible[-1].xaxis.set_tick_params(labelbottom=True)
            visible[-1].set_xlabel("time [days] (simulated days repeated back to back)")
    fig.suptitle(f"Battery state of charge per sizing verdict (seed {seed}), starting full; "
                 "the flat bottom is the depth-of-discharge floor")
    return _save(fig, path)


def network_map(net_file: str | Path, bumps: pd.DataFrame, energy_kwh_per_day: pd.Series, *, title: str = "",
                what: str = "delivered energy, P50 [kWh/day]") -> Figure:
    """The road network (sumolib) with each bump as a dot coloured by ``energy_kwh_per_day``
    (indexed by bump id; ``what`` names it with its unit, on the colour bar), labels placed
    without overlaps (:func:`sbeh_yield.output.labels.place_labels`).

    ``bumps`` needs ``bump_id, edge, pos_m`` (lane-0 position [m]).
    """
    import sumolib
    from matplotlib.collections import LineCollection
    from sumolib.geomhelper import positionAtShapeOffset

    _need(bumps, ["bump_id", "edge", "pos_m"], "bumps")
    net = sumolib.net.readNet(str(net_file))
    segments = [edge.getShape() for edge in net.getEdges() if edge.getFunction() != "internal"]
    xs, ys, values, labels = [], [], [], []
    for row in bumps.itertuples():
        lane = net.getEdge(row.edge).getLane(0)
        x, y = positionAtShapeOffset(lane.getShape(), float(row.pos_m))
        xs.append(x)
        ys.append(y)
        values.append(float(energy_kwh_per_day.get(row.bump_id, 0.0)))
        labels.append(plain(row.bump_id))
    fig = Figure(figsize=(8, 7), layout="constrained")
    ax = fig.add_subplot()
    ax.add_collection(LineCollection(segments, colors="0.6", linewidths=1.0))
    points = ax.scatter(xs, ys, c=values, cmap="viridis", s=90, edgecolors="k", zorder=3,
                        vmin=0.0, vmax=max(values + [1e-9]))
    fig.colorbar(points, ax=ax, label=what)
    ax.set_aspect("equal")
    ax.margins(0.05)
    ax.autoscale_view()
    ax.set_xlabel("x [m] (network coordinates)")
    ax.set_ylabel("y [m]")
    ax.set_title(title or f"Bumps coloured by {what}")
    place_labels(ax, xs, ys, labels, marker_radius_pt=5.5)
    return fig


def plot_network_map(net_file: str | Path, bumps: pd.DataFrame, energy_kwh_per_day: pd.Series, path: str | Path,
                     *, title: str = "", what: str = "delivered energy, P50 [kWh/day]") -> Path:
    """:func:`network_map` written to ``path`` (PNG)."""
    return _save(network_map(net_file, bumps, energy_kwh_per_day, title=title, what=what), path)
