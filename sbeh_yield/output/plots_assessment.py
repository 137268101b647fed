"""PNG plots of a yield assessment: the loss waterfall and the month-by-hour heatmap.

Built like :mod:`sbeh_yield.output.plots`: a :class:`matplotlib.figure.Figure` on the Agg canvas
(no pyplot state), written atomically with :func:`sbeh_yield.output.parquet.atomic_path`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from sbeh_yield.budgets.losses import LOSS_TERMS, waterfall_steps
from sbeh_yield.errors import InputError
from sbeh_yield.io import atomic_path
from sbeh_yield.output.plots import plain

DPI = 120
_LABELS = {
    "tire_work_wh": "tire work\n(resource)", "mechanical_loss_wh": "mechanical\ndamping",
    "impact_loss_wh": "impacts", "cover_stored_change_wh": "cover energy\nleft",
    "winding_loss_wh": "generator\nwinding", "clipped_energy_wh": "ratings\n(brake resistor)",
    "power_electronics_loss_wh": "power\nelectronics",
    "battery_spilled_wh": "battery\nfull (spilt)", "battery_charge_loss_wh": "battery\ncharge",
    "battery_self_discharge_wh": "battery self-\ndischarge", "battery_discharge_loss_wh": "battery\ndischarge",
    "battery_stored_change_wh": "battery energy\nleft", "used_wh": "used by\nthe device",
}


def _save(fig: Figure, path: str | Path) -> Path:
    FigureCanvasAgg(fig)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI)
    return Path(path)


def plot_loss_waterfall(losses: pd.DataFrame, path: str | Path, *, bump_id: str | None = None,
                        device: str | None = None) -> Path:
    """Waterfall from tire work to the energy the device used [Wh/d], one bump (None: all summed).

    ``losses`` is :func:`sbeh_yield.budgets.losses.loss_waterfall`'s table; bars are the mean
    day over seeds and days; each loss bar hangs from what remained before it, labelled with
    its share of the resource.
    """
    steps = waterfall_steps(losses, bump_id=bump_id, device=device)
    dev = device if device is not None else losses["device"].iloc[0]
    e = steps["energy_wh_per_day"].to_numpy()
    rem = steps["remaining_wh_per_day"].to_numpy()
    resource = e[0]
    fig = Figure(figsize=(11, 5.5), layout="constrained")
    ax = fig.add_subplot()
    x = np.arange(len(steps))
    for i, stage in enumerate(steps["stage"]):
        if stage in ("tire_work_wh", "used_wh"):
            ax.bar(i, e[i], color="tab:blue" if i == 0 else "tab:green")
            top = e[i]
        else:
            before = rem[i - 1]
            ax.bar(i, -e[i], bottom=before, color="tab:red" if e[i] >= 0 else "tab:olive")
            top = max(before, before - e[i])
        share = e[i] / resource if resource > 0 else 0.0
        ax.annotate(f"{e[i]:.3g}\n{share:.1%}", (i, top), ha="center", va="bottom", fontsize=7,
                    xytext=(0, 2), textcoords="offset points")
    ax.set_xticks(x, [_LABELS.get(s, s) for s in steps["stage"]], fontsize=7)
    ax.set_ylabel("energy per day [Wh/d]")
    where = f"bump {plain(bump_id)}" if bump_id is not None else f"all {losses['bump_id'].nunique()} bumps"
    ax.set_title(f"Loss waterfall, {where}, device {dev}: mean day over "
                 f"{losses.groupby(['seed', 'day']).ngroups} seed-day(s)")
    ax.set_ylim(0, max(resource, 1e-12) * 1.15)
    return _save(fig, path)


def plot_month_hour(table: pd.DataFrame, path: str | Path, *, bump_id: str | None = None,
                    energy: str = "energy_delivered_wh") -> Path:
    """Heatmap of energy per hour [Wh] by month (rows) and hour of the day (columns).

    ``table`` is :func:`sbeh_yield.budgets.seasons.month_hour_energy`'s; None sums the bumps.
    """
    for col in ("bump_id", "month", "hour", energy):
        if col not in table.columns:
            raise InputError("missing column", field=f"month_hour.{col}")
    df = table if bump_id is None else table[table["bump_id"] == str(bump_id)]
    if not len(df):
        raise InputError(f"no rows for bump {bump_id!r}", field="month_hour.bump_id")
    grid = df.groupby(["month", "hour"])[energy].sum().unstack("hour").reindex(
        index=range(1, 13), columns=range(24))
    fig = Figure(figsize=(10, 4.8), layout="constrained")
    ax = fig.add_subplot()
    im = ax.imshow(grid.to_numpy(), aspect="auto", origin="upper", cmap="viridis",
                   extent=(0, 24, 12.5, 0.5))
    ax.set_xticks(range(0, 25, 3))
    ax.set_yticks(range(1, 13), ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep",
                                 "Oct", "Nov", "Dec"])
    ax.set_xlabel("hour of the day [h]")
    fig.colorbar(im, ax=ax, label=f"{energy} per hour, average day of the month [Wh]")
    where = f"bump {plain(bump_id)}" if bump_id is not None else f"all {table['bump_id'].nunique()} bumps"
    ax.set_title(f"Month-by-hour energy, {where}")
    return _save(fig, path)


__all__ = ["plot_loss_waterfall", "plot_month_hour", "LOSS_TERMS"]
