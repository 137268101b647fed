"""The hook the harvest kernel calls right after ``import numba`` (``harvest/kernel.py``); it does nothing.

It used to patch numba's private ``ensure_blas`` so that numba's first use in the program skipped
SciPy's import. That was dropped rather than guarded behind a pinned numba: a ``run`` loads the
kernel beside SUMO, where the time it saved is hidden. Remove this module with the kernel's call
to it when the kernel is next edited.
"""

from __future__ import annotations


def numba_loaded() -> None:
    """Nothing (see the module docstring)."""


__all__ = ["numba_loaded"]
