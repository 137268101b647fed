"""The report's figures as PNG bytes (matplotlib, Agg canvas, no pyplot state), for embedding.

Each function takes plain tables (the columns are named in its docstring) and returns the PNG
file's bytes. Text that comes from the data (bump ids, classes, devices) goes through
:func:`plain`, so that a ``$`` in an id is drawn as a dollar and not parsed as mathtext.
"""

from __future__ import annotations

import io
import math

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from sbeh_yield.output.labels import place_labels
from sbeh_yield.output.plots import daily_profile_figure, energy_by_class_figure, plain

DPI = 100
METRES_PER_DEG_LAT = 111_320.0  # mean length of a degree of latitude [m] (spherical Earth, R = 6378 km)


def png_bytes(fig: Figure) -> bytes:
    """The figure as PNG bytes (deterministic: no timestamp in the metadata)."""
    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    return buf.getvalue()


def bump_map(bump_locations: pd.DataFrame, roads: pd.DataFrame | None, energy_kwh_per_day: pd.Series) -> bytes:
    """Bumps coloured by delivered energy, P50 [kWh/d], over the roads, in lon/lat or x/y [m], with a
    scale bar; labels placed without overlaps (:func:`sbeh_yield.output.labels.place_labels`).

    ``bump_locations``: ``bump_id, x_m, y_m[, lon_deg, lat_deg]``; ``roads``: ``road_id, point,
    x_m, y_m[, lon_deg, lat_deg]`` (shape points in order); lon/lat are used where every bump
    and road point has them.
    """
    geo = all(c in bump_locations for c in ("lon_deg", "lat_deg")) and bool(
        np.isfinite(bump_locations[["lon_deg", "lat_deg"]].to_numpy(dtype=float)).all())
    if geo and roads is not None and len(roads):
        geo = all(c in roads for c in ("lon_deg", "lat_deg")) and bool(
            np.isfinite(roads[["lon_deg", "lat_deg"]].to_numpy(dtype=float)).all())
    xc, yc = ("lon_deg", "lat_deg") if geo else ("x_m", "y_m")
    fig = Figure(figsize=(7.5, 6.0), layout="constrained")
    ax = fig.add_subplot()
    if roads is not None and len(roads):
        from matplotlib.collections import LineCollection

        lines = [g[[xc, yc]].to_numpy(dtype=float) for _, g in roads.sort_values(["road_id", "point"]).groupby("road_id")]
        ax.add_collection(LineCollection(lines, colors="0.65", linewidths=1.2))
    values = bump_locations["bump_id"].map(energy_kwh_per_day).fillna(0.0).to_numpy(dtype=float)
    pts = ax.scatter(bump_locations[xc], bump_locations[yc], c=values, cmap="viridis", s=110, edgecolors="k",
                     zorder=3, vmin=0.0, vmax=max(values.max() if len(values) else 0.0, 1e-9))
    fig.colorbar(pts, ax=ax, label="delivered energy, P50 [kWh/day]", shrink=0.8)
    ax.margins(0.1)
    ax.autoscale_view()
    if geo:
        lat0 = float(bump_locations["lat_deg"].mean())
        ax.set_aspect(1.0 / max(math.cos(math.radians(lat0)), 1e-6))
        from matplotlib.ticker import MaxNLocator

        ax.ticklabel_format(useOffset=False, style="plain")
        ax.xaxis.set_major_locator(MaxNLocator(4))
        ax.tick_params(axis="x", labelrotation=20)
        ax.set_xlabel("longitude [deg]")
        ax.set_ylabel("latitude [deg]")
        metres_per_unit = METRES_PER_DEG_LAT * math.cos(math.radians(lat0))
    else:
        ax.set_aspect("equal")
        ax.set_xlabel("x [m] (network coordinates; the network has no geographic projection)")
        ax.set_ylabel("y [m]")
        metres_per_unit = 1.0
    _scale_bar(ax, metres_per_unit)
    ax.set_title("Bumps coloured by delivered energy per day, P50")
    place_labels(ax, bump_locations[xc].to_numpy(dtype=float), bump_locations[yc].to_numpy(dtype=float),
                 [plain(b) for b in bump_locations["bump_id"]], marker_radius_pt=6.0, fontsize=9)
    return png_bytes(fig)


def _scale_bar(ax, metres_per_unit: float) -> None:
    """A round-length scale bar in the lower left corner (``metres_per_unit`` along x)."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    span_m = (x1 - x0) * metres_per_unit
    if not span_m > 0:
        return
    target = span_m / 5.0
    nice = max(v * 10 ** math.floor(math.log10(target)) for v in (1, 2, 5)
               if v * 10 ** math.floor(math.log10(target)) <= target)
    length = nice / metres_per_unit
    xs, ys = x0 + 0.05 * (x1 - x0), y0 + 0.05 * (y1 - y0)
    ax.plot([xs, xs + length], [ys, ys], color="k", lw=3, solid_capstyle="butt", zorder=4)
    label = f"{nice / 1000:g} km" if nice >= 1000 else f"{nice:g} m"
    ax.text(xs + length / 2, ys + 0.015 * (y1 - y0), label, ha="center", va="bottom", fontsize=9, zorder=4)


def daily_profile(hourly: pd.DataFrame) -> bytes:
    """:func:`~sbeh_yield.output.plots.daily_profile_figure` of the delivered energy, as PNG bytes."""
    return png_bytes(daily_profile_figure(hourly))


def monthly_profile(monthly: pd.DataFrame) -> bytes:
    """Delivered energy per day [kWh/d] by month, one line per bump.

    ``monthly``: ``bump_id, month`` (1-12), ``energy_delivered_kwh_per_day``.
    """
    fig = Figure(figsize=(8.5, 4.0), layout="constrained")
    ax = fig.add_subplot()
    for bump, g in monthly.groupby("bump_id", sort=True):
        g = g.sort_values("month")
        ax.plot(g["month"], g["energy_delivered_kwh_per_day"], marker="o", label=plain(bump))
    ax.set_xticks(range(1, 13), ["J", "F", "M", "A", "M", "J", "J", "A", "S", "O", "N", "D"])
    ax.set_ylim(bottom=0)
    ax.set_xlabel("month")
    ax.set_ylabel("delivered energy [kWh/day]")
    ax.grid(alpha=0.3)
    ax.legend(title="bump", fontsize="small", ncols=2)
    return png_bytes(fig)


def energy_by_class(classes: pd.DataFrame) -> bytes:
    """:func:`~sbeh_yield.output.plots.energy_by_class_figure` of the delivered energy, as PNG bytes."""
    return png_bytes(energy_by_class_figure(classes))


def loss_waterfall(losses: pd.DataFrame) -> bytes:
    """Waterfall of the energy left after each stage [Wh] (summed over bumps).

    ``losses``: ``stage, energy_wh`` in order (``energy_wh`` the energy remaining after that
    stage; the first row is what enters, the last what is delivered), optionally per ``bump_id``
    (summed, keeping the first bump's stage order).
    """
    order = list(dict.fromkeys(losses["stage"].astype(str)))
    total = losses.groupby(losses["stage"].astype(str), sort=False)["energy_wh"].sum().reindex(order)
    v = total.to_numpy(dtype=float)
    fig = Figure(figsize=(8.5, 4.2), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(v))
    for i, value in enumerate(v):
        if i == 0 or i == len(v) - 1:
            ax.bar(i, value, color="C0" if i == 0 else "C2")
            ax.text(i, value, f"{value:.3g}", ha="center", va="bottom", fontsize=8)
        else:
            drop = v[i - 1] - value
            ax.bar(i, -drop, bottom=v[i - 1], color="C3" if drop >= 0 else "C2")
            ax.text(i, v[i - 1], f"-{drop:.3g}", ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x, [plain(s) for s in order], rotation=20, ha="right")
    ax.set_ylabel("energy [Wh]")
    ax.grid(axis="y", alpha=0.3)
    return png_bytes(fig)


def cost_comparison(devices: pd.DataFrame, currency: str) -> bytes:
    """Cost per device-year [currency/yr] by bump, PV + battery and grid, per device (best bump).

    ``devices``: ``device, bump_cost_per_device_year, pv_cost_per_device_year,
    grid_cost_per_device_year`` (NaN where an option is not available).
    """
    g = devices.groupby("device", sort=True).agg(
        bump=("bump_cost_per_device_year", "min"), pv=("pv_cost_per_device_year", "min"),
        grid=("grid_cost_per_device_year", "min"))
    fig = Figure(figsize=(8.5, 0.9 + 0.55 * max(3, len(g))), layout="constrained")
    ax = fig.add_subplot()
    y = np.arange(len(g))
    h = 0.26
    for k, (col, label, colour) in enumerate([("bump", "harvesting bump + battery", "C0"),
                                              ("pv", "PV panel + battery", "C1"), ("grid", "grid tariff", "C7")]):
        vals = g[col].to_numpy(dtype=float)
        ok = np.isfinite(vals)
        ax.barh(y[ok] + (k - 1) * h, vals[ok], height=h, color=colour, label=label)
        for yi in y[~ok]:
            ax.text(0, yi + (k - 1) * h, "  n/a" if col != "bump" else "  cannot run", va="center", fontsize=7,
                    color=colour)
    ax.set_yticks(y, [plain(d) for d in g.index])
    ax.set_xscale("symlog", linthresh=1.0)
    top = np.nanmax(g.to_numpy(dtype=float)) if np.isfinite(g.to_numpy(dtype=float)).any() else 1.0
    ax.set_xlim(0, top * 3.0)
    ax.set_xlabel(f"cost per device-year powered [{plain(currency)}/yr] (log scale)")
    ax.grid(axis="x", alpha=0.3)
    fig.legend(*ax.get_legend_handles_labels(), fontsize="small", loc="outside upper center", ncols=3)
    return png_bytes(fig)
