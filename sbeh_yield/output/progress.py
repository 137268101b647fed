"""Progress and step logs: one bar over a batch's simulated time, with its total and ETA.

:class:`BatchProgress` is the one progress path of a run: the units' SUMO runs report their
simulated time as they go (in this process, from the local pool's workers through a queue, from
Dask workers through the cluster's events, :mod:`sbeh_yield.batch.engine`), and the bar shows
simulated hours done of the total with tqdm's rate and time left. ``tqdm.auto`` draws it as a
widget in a notebook with ipywidgets and as text on stderr elsewhere.

:func:`step` logs a step of the work with its duration on the ``sbeh_yield`` logger (shown by
``-v``; :mod:`sbeh_yield.cli.main` routes the log and Python's warnings, one line each, around the
bar).
"""

from __future__ import annotations

import contextlib
import logging
import sys
import threading
import time
import warnings
from typing import Iterable, Iterator

log = logging.getLogger("sbeh_yield")


def _tqdm():
    """``tqdm.auto.tqdm`` without its note that ipywidgets is missing (the text bar works there too)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from tqdm.auto import tqdm
    return tqdm


def _interactive(file) -> bool:
    """Whether a bar on ``file`` is seen as it moves: a terminal, or a Jupyter kernel's output."""
    if bool(getattr(file, "isatty", lambda: False)()):
        return True
    return "ipykernel" in sys.modules and type(file).__module__.startswith("ipykernel")


def _width(file) -> int | None:
    """None where the terminal tells its width (the bar follows it), else a fixed 100 columns (a
    terminal that says 0 columns would get no bar at all)."""
    import os

    try:
        return None if os.get_terminal_size(file.fileno()).columns > 0 else 100
    except (AttributeError, OSError, ValueError):
        return 100


def write(text: str, file=None) -> None:
    """A line on stderr (or ``file``) that does not break a bar being drawn."""
    from tqdm import tqdm

    tqdm.write(text, file=file or sys.stderr)


class BatchProgress:
    """A bar over the simulated time of ``units`` (each with ``key, begin_s, end_s``) [h].

    Call it as ``progress(unit, sim_time_s, crossings)`` from any thread (``sim_time_s`` on
    SUMO's clock); :meth:`unit_done` when a unit has finished. ``show`` False keeps the count
    without drawing (``None``: draw on a terminal or in a notebook, not into a log file).
    """

    def __init__(self, units: Iterable, *, total_units: int | None = None, show: bool | None = None,
                 file=None, desc: str = "simulating"):
        self.units = {u.key: u for u in units}
        self.span_h = {k: max(0.0, float(u.end_s) - float(u.begin_s)) / 3600.0 for k, u in self.units.items()}
        self.done_h = dict.fromkeys(self.units, 0.0)
        self.crossings = dict.fromkeys(self.units, 0)
        self.finished = 0
        self.total_units = len(self.units) if total_units is None else total_units
        self.reused = self.total_units - len(self.units)
        self.lock = threading.Lock()
        file = file or sys.stderr
        if show is None:
            show = _interactive(file)
        width = _width(file)
        self.bar = _tqdm()(total=round(sum(self.span_h.values()), 6), desc=desc, unit=" sim h", file=file,
                           disable=not show or not self.units, dynamic_ncols=width is None, ncols=width,
                           leave=True, mininterval=0.5,
                           bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.2f}/{total:.2f} simulated h "
                                      "[{elapsed}<{remaining}{postfix}]")
        self._postfix()

    def __call__(self, unit, sim_time_s: float, crossings: int) -> None:
        key = getattr(unit, "key", unit)
        if key not in self.units:
            return
        u = self.units[key]
        done = min(self.span_h[key], max(0.0, (float(sim_time_s) - float(u.begin_s)) / 3600.0))
        with self.lock:
            self._advance(key, done)
            self.crossings[key] = max(self.crossings[key], int(crossings))
            self._postfix()

    def unit_done(self, unit, stats: dict | None = None) -> None:
        """A unit has finished: its whole span counts as simulated."""
        key = getattr(unit, "key", unit)
        with self.lock:
            if key in self.units:
                self._advance(key, self.span_h[key])
                if stats and "crossings" in stats:
                    self.crossings[key] = int(stats["crossings"])
                self.finished += 1
            self._postfix()

    def _advance(self, key: str, done: float) -> None:
        delta = done - self.done_h[key]
        if delta > 0:
            self.done_h[key] = done
            self.bar.update(delta)

    def _postfix(self) -> None:
        found = f", {self.reused} found in the store" if self.reused else ""
        self.bar.set_postfix_str(f"units {self.finished + self.reused}/{self.total_units}{found}, "
                                 f"{sum(self.crossings.values()):,} crossings", refresh=False)

    @property
    def simulated_h(self) -> float:
        return sum(self.done_h.values())

    def close(self) -> None:
        self.bar.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


@contextlib.contextmanager
def step(what: str, level: int = logging.INFO) -> Iterator[None]:
    """Log ``what`` with the time it took (at ``level`` on the ``sbeh_yield`` logger) once done."""
    t0 = time.perf_counter()
    yield
    log.log(level, "%s: %.2f s", what, time.perf_counter() - t0)


__all__ = ["BatchProgress", "step", "write", "log"]
