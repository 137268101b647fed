"""One check per rule for the run parameters every command shares; errors name the Python parameter.

The CLI shows a parameter by its flag (``drive`` -> ``--drive``: :data:`sbeh_yield.cli.main.FLAGS`).
"""

from __future__ import annotations

import math
import numbers

from sbeh_yield.errors import InputError
from sbeh_yield import bounds

#: SUMO takes seeds as a C ``int``; numpy's generators take any non-negative integer.
MAX_SEED = 2**31 - 1


def check_seed(seed, field: str = "seed") -> int:
    """``seed`` as an int if it is an integer in ``[0, 2^31 - 1]``."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise InputError(f"must be an integer, got {seed!r}", field=field)
    if not 0 <= int(seed) <= MAX_SEED:
        raise InputError(f"must be an integer in [0, {MAX_SEED}], got {seed}", field=field)
    return int(seed)


def check_seed_count(n, field: str = "seeds") -> int:
    """A number of seeds: an integer >= 1, at most ``run.seeds`` of :mod:`sbeh_yield.bounds`."""
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise InputError(f"must be an integer >= 1, got {n!r}", field=field)
    return _count("run.seeds", n, field)


def _count(key: str, n: int, field: str) -> int:
    """``n`` if within the bound ``key`` (the memory and time it implies: :mod:`sbeh_yield.bounds`)."""

    return int(bounds.check(key, int(n), field=field))


def check_period(begin_s, end_s) -> tuple[float, float]:
    """``(begin_s, end_s)`` as floats if both are finite, ``begin_s >= 0``, ``end_s > begin_s`` and
    the period at most a year (``scenario.period_s`` in :mod:`sbeh_yield.bounds`) [s]."""
    out = []
    for name, v in (("begin_s", begin_s), ("end_s", end_s)):
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v) or v < 0:
            raise InputError(f"must be a finite number >= 0, got {v!r}", field=name)
        out.append(float(v))
    if out[1] <= out[0]:
        raise InputError(f"end_s ({out[1]:g}) must be after begin_s ({out[0]:g})", field="end_s")

    bounds.check_period(out[0], out[1], field="end_s - begin_s")  # at most a year (bounds.BOUNDS)
    return out[0], out[1]


def check_workers(n, field: str = "workers") -> int | None:
    """A pool size: None (one per core) or an integer >= 1, at most ``run.workers`` of
    :mod:`sbeh_yield.bounds`."""
    if n is None:
        return None
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise InputError(f"must be >= 1, got {n!r}", field=field)
    return _count("run.workers", n, field)


def check_candidate_count(n, field: str = "candidates") -> int:
    """A number of siting candidates, at most ``site.candidates`` of :mod:`sbeh_yield.bounds`."""
    return _count("site.candidates", n, field)


__all__ = ["check_seed", "check_seed_count", "check_period", "check_workers", "check_candidate_count", "MAX_SEED"]
