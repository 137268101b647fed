"""Command-line options several commands share, and their checks."""

from __future__ import annotations

import math

from sbeh_yield.errors import InputError


def add_period(p) -> None:
    """``--begin-s`` and ``--end-s``: the simulated period's override [s]."""
    p.add_argument("--begin-s", type=float, default=None, help="override the simulated period's start [s]")
    p.add_argument("--end-s", type=float, default=None, help="override the simulated period's end [s]")


def check_non_negative(args, names=("begin_s", "end_s")) -> None:
    """Each option ``names`` (argparse's attribute names) given is a finite number >= 0."""
    for name in names:
        v = getattr(args, name)
        if v is not None and not (math.isfinite(v) and v >= 0):
            raise InputError(f"must be a finite number >= 0, got {v}", field="--" + name.replace("_", "-"))
