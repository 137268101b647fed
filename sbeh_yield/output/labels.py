"""Point labels that do not overlap: a small deterministic repel for the maps.

:func:`place_labels` puts each label at the first of a fixed list of offsets around its point
(eight directions, rings further out) whose box overlaps no label placed before it, no marker
and stays inside the axes; a label moved off its first ring gets a leader line to its point.
The same points and labels always give the same picture (no iteration to a tolerance, no
randomness), which is why this is not adjustText: a map in a report must be reproducible, and
a handful of bumps needs no force simulation.
"""

from __future__ import annotations

import math
from typing import Sequence

#: Directions tried, in order (unit vectors): NE first (the usual place), then the other corners, then sides.
DIRECTIONS = ((1, 1), (-1, 1), (1, -1), (-1, -1), (0, 1), (0, -1), (1, 0), (-1, 0))
#: Distances from the point tried, in multiples of the first ring's [1].
RINGS = (1.0, 2.0, 3.0, 4.5, 6.0, 8.0)
#: Clearance between boxes [pt].
PAD_PT = 1.5
#: The label's background box around its text [fraction of the font size].
BOX_PAD = 0.15


def _box(cx: float, cy: float, dx: float, dy: float, w: float, h: float) -> tuple[float, float, float, float]:
    """The label box (x0, y0, x1, y1) for an offset (dx, dy) from (cx, cy): the box's corner or
    side nearest the point sits at the offset."""
    x0 = cx + dx - (w if dx < 0 else w / 2 if dx == 0 else 0.0)
    y0 = cy + dy - (h if dy < 0 else h / 2 if dy == 0 else 0.0)
    return x0, y0, x0 + w, y0 + h


def _overlap(a, b, pad: float) -> float:
    """Overlap area of two boxes grown by ``pad``."""
    w = min(a[2], b[2]) + pad - max(a[0], b[0])
    h = min(a[3], b[3]) + pad - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def place_labels(ax, xs: Sequence[float], ys: Sequence[float], labels: Sequence[str], *,
                 marker_radius_pt: float = 6.0, fontsize: float = 8.0) -> list:
    """Annotate each point (data coordinates) with its label, without overlaps where there is room.

    Call after the axes' limits are final. Returns the annotation artists, in the input order.
    """
    fig = ax.figure
    if not hasattr(fig.canvas, "get_renderer"):  # a bare Figure: the Agg canvas its PNG is drawn on
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    fig.canvas.draw()  # a renderer, the final layout and limits
    renderer = fig.canvas.get_renderer()
    px_per_pt = fig.dpi / 72.0
    pad = PAD_PT * px_per_pt
    r_marker = marker_radius_pt * px_per_pt
    centres = [tuple(ax.transData.transform((float(x), float(y)))) for x, y in zip(xs, ys)]
    bounds = ax.get_window_extent(renderer)
    markers = [(cx - r_marker, cy - r_marker, cx + r_marker, cy + r_marker) for cx, cy in centres]
    placed: list[tuple[float, float, float, float]] = []
    artists = []
    first = r_marker + 2.0 * px_per_pt
    for i, ((cx, cy), label) in enumerate(zip(centres, labels)):
        probe = ax.text(0, 0, label, fontsize=fontsize)
        ext = probe.get_window_extent(renderer)
        probe.remove()
        grow = 2.0 * BOX_PAD * fontsize * px_per_pt  # the label's background box
        w, h = ext.width + grow, ext.height + grow
        best, best_cost = None, math.inf
        for ring in RINGS:
            for ux, uy in DIRECTIONS:
                dx, dy = first * ring * ux, first * ring * uy  # a diagonal's corner clears the marker too
                box = _box(cx, cy, dx, dy, w, h)
                cost = sum(_overlap(box, o, pad) for o in placed)
                cost += sum(_overlap(box, m, pad) for j, m in enumerate(markers) if j != i)
                cost += _overlap(box, markers[i], 0.0)
                outside = max(0.0, bounds.x0 - box[0]) + max(0.0, box[2] - bounds.x1) + \
                    max(0.0, bounds.y0 - box[1]) + max(0.0, box[3] - bounds.y1)
                cost += outside * h
                cost += 1e-3 * ring  # among equals, the nearest
                if cost < best_cost:
                    best, best_cost = (dx, dy, ring, box), cost
                if cost < 1e-2:
                    break
            if best_cost < 1e-2:
                break
        dx, dy, ring, box = best
        placed.append(box)
        ha = "left" if dx > 0 else "right" if dx < 0 else "center"
        va = "bottom" if dy > 0 else "top" if dy < 0 else "center"
        leader = dict(arrowstyle="-", color="0.3", lw=0.7, shrinkA=0, shrinkB=marker_radius_pt * 0.8) \
            if ring > RINGS[0] else None
        artists.append(ax.annotate(label, (float(xs[i]), float(ys[i])), xytext=(dx / px_per_pt, dy / px_per_pt),
                                   textcoords="offset points", ha=ha, va=va, fontsize=fontsize, zorder=5,
                                   arrowprops=leader,
                                   bbox=dict(boxstyle=f"round,pad={BOX_PAD}", fc="white", ec="none", alpha=0.75)))
    return artists


__all__ = ["place_labels"]
