"""How the ``sbeh-yield`` program starts its dependencies (never changed for library users).

numba's first compile or cache load in a process imports ``numba.np.arraymath``, whose import
probes for a BLAS by importing ``scipy.linalg`` (0.27 s on the 2-core VM, a quarter of numba's
first use) only to choose the inner product of ``np.correlate``/``np.convolve`` in compiled
code, which no kernel here uses. In the program (:func:`as_program`, called by
:func:`sbeh_yield.cli.main.command_line`) the kernels' modules import it with the probe
answering "no BLAS" (:func:`numba_loaded`): those two functions then use numba's own loop;
``np.dot`` and ``np.linalg`` in compiled code still import SciPy when they are compiled (numba
calls the same probe again then). Library users and tests that call ``main`` keep numba as it is.
"""

from __future__ import annotations

import sys

_PROGRAM = [False]


def as_program() -> None:
    """This process is the ``sbeh-yield`` program."""
    _PROGRAM[0] = True


def numba_loaded() -> None:
    """Called by each module with numba kernels right after ``import numba``."""
    if _PROGRAM[0] and "numba.np.arraymath" not in sys.modules:
        skip_blas_probe()


def skip_blas_probe() -> None:
    """Import ``numba.np.arraymath`` with its import-time BLAS probe answering "none"."""
    import numba.np.linalg as linalg

    real = linalg.ensure_blas

    def no_blas():
        raise ImportError("BLAS probe skipped at start-up (sbeh_yield.startup)")

    linalg.ensure_blas = no_blas
    try:
        import numba.np.arraymath as arraymath
    finally:
        linalg.ensure_blas = real
    arraymath.ensure_blas = real  # later probes (np.dot, np.linalg in compiled code) are numba's own


__all__ = ["as_program", "numba_loaded", "skip_blas_probe"]
