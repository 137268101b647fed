"""Short text and HTML representations of result objects (a notebook cell shows a summary, not
every DataFrame in full).

:class:`Summary` is mixed into the result classes (decorate them with ``@dataclass(repr=False)``
so the dataclass does not write its own ``__repr__``): ``repr`` is a few lines (the class, what
it is of, the headline per bump where it has one, its tables with their sizes) and
``_repr_html_`` the same as a small table for Jupyter.
"""

from __future__ import annotations

import html

import pandas as pd

from sbeh_yield.output.headline import num, text_table

#: Bumps listed in a repr's headline before "... and N more".
MAX_BUMPS = 8


class Summary:
    """``__repr__`` and ``_repr_html_`` from :meth:`_summary_head` and :meth:`_summary_headline`."""

    def _summary_head(self) -> str:
        """One line: what the result is of."""
        return ""

    def _summary_headline(self) -> pd.DataFrame | None:
        """The per-bump headline (:mod:`sbeh_yield.output.headline`), or None."""
        return None

    def _summary_tables(self) -> list[tuple[str, pd.DataFrame]]:
        return [(name, v) for name, v in vars(self).items() if isinstance(v, pd.DataFrame)]

    def _summary_sizes(self) -> str:
        return ", ".join(f"{name} ({len(df):,}×{len(df.columns)})" for name, df in self._summary_tables()
                         if len(df.columns))

    def __repr__(self) -> str:
        lines = [f"{type(self).__name__}: {self._summary_head()}".rstrip(": ")]
        table = _safe(self._summary_headline)
        if table is not None and len(table) and "energy_delivered_kwh_per_day_p50" in table:
            items = [f"{b} {num(v)}" for b, v in zip(_labels(table), table["energy_delivered_kwh_per_day_p50"])]
            more = f", ... and {len(items) - MAX_BUMPS} more" if len(items) > MAX_BUMPS else ""
            lines.append("  delivered P50 [kWh/day]: " + ", ".join(items[:MAX_BUMPS]) + more)
        sizes = self._summary_sizes()
        if sizes:
            lines.append(f"  tables (rows×columns): {sizes}")
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        parts = [f"<div><p><b>{html.escape(type(self).__name__)}</b>: {html.escape(self._summary_head())}</p>"]
        table = _safe(self._summary_headline)
        if table is not None and len(table):
            headers, rows = text_table(table.head(MAX_BUMPS * 4))
            parts.append("<table><thead><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in headers)
                         + "</tr></thead><tbody>"
                         + "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows)
                         + "</tbody></table>")
        sizes = self._summary_sizes()
        if sizes:
            parts.append(f"<p>tables (rows×columns): {html.escape(sizes)}</p>")
        return "".join(parts) + "</div>"


def _labels(table: pd.DataFrame) -> list[str]:
    keys = [k for k in ("design", "day_type") if k in table]
    return [str(r["bump_id"]) + (f" ({', '.join(str(r[k]) for k in keys)})" if keys else "")
            for r in table.to_dict(orient="records")]


def _safe(make):
    """``make()``, or None if the result lacks what it needs (a repr must not fail)."""
    try:
        return make()
    except Exception:
        return None


__all__ = ["Summary", "MAX_BUMPS"]
