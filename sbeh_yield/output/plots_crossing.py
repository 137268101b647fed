"""Plot of one crossing: displacements and electrical power against time (paper Figs. 7-10)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import pandas as pd

from sbeh_yield.io import atomic_path


def plot_crossing(traces: Mapping, path: str | Path, title: str = "") -> Path:
    """Cover, wheel and body displacement [mm] and power [W] per drive, side by side; atomic PNG.

    ``traces`` maps a drive to its trace, or ``(drive, tire)`` to a trace: then each drive's
    panels show every tire, the first one solid and the others dashed.
    """
    grouped: dict[str, dict[str, pd.DataFrame]] = {}
    for key, tr in traces.items():
        drive, tire = key if isinstance(key, tuple) else (key, "")
        grouped.setdefault(drive, {})[tire] = tr
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drives = list(grouped)
    fig, axes = plt.subplots(2, len(drives), figsize=(6 * len(drives), 7), sharex=True, squeeze=False)
    t_end = max(float(tr["time_s"].iloc[-1]) for tr in traces.values())
    p_max = max(float(tr["power_w"].max()) for tr in traces.values()) * 1.05 or 1.0
    for col, drive in enumerate(drives):
        top, bottom = axes[0, col], axes[1, col]
        for k, (tire, tr) in enumerate(grouped[drive].items()):
            style = "-" if k == 0 else "--"
            tag = f" ({tire} tire)" if tire else ""
            t = tr["time_s"]
            top.plot(t, -1e3 * tr["cover_disp_m"], style, color="C0", label="cover (up +)" + tag)
            top.plot(t, 1e3 * tr["wheel_disp_m"], style, color="C1", label="wheel" + tag)
            top.plot(t, 1e3 * tr["body_disp_m"], style, color="C2", label="body" + tag)
            if k == 0:
                top.plot(t, 1e3 * tr["surface_height_m"], ":", color="C7", label="road input under tire" + tag)
            bottom.plot(t, tr["power_w"], style, color="C3" if k == 0 else "C4", label=(tire or drive) + " tire")
            if k == 0:
                bottom.fill_between(t, tr["power_w"], alpha=0.2, color="C3")
        top.set_ylabel("displacement [mm]")
        top.set_title(f"{drive.upper()} drive")
        top.grid(alpha=0.3)
        top.legend(fontsize=7)
        if len(grouped[drive]) > 1:
            bottom.legend(fontsize=8)
        bottom.set_ylim(0, p_max)
        bottom.set_xlim(min(float(tr["time_s"].iloc[0]) for tr in traces.values()), t_end)
        bottom.set_xlabel("time since the wheel centre reached the bump [s]")
        bottom.set_ylabel("electrical power [W]")
        bottom.grid(alpha=0.3)
    return save_figure(fig, path, title)


def save_figure(fig, path: str | Path, title: str | None = None, dpi: int = 110) -> Path:
    """Title, tight layout and an atomic PNG write of a pyplot figure, which is then closed."""
    import matplotlib.pyplot as plt

    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    plt.close(fig)
    return path
