"""One line on stderr when the harvest kernel compiles: the first run on a machine waits for it.

numba compiles the kernel on its first use with each tire model and keeps the machine code in its
cache (``__pycache__`` beside ``kernel.py``, or ``$NUMBA_CACHE_DIR``); later runs load it in well
under a second. A compile is what numba's ``numba:compile`` event marks (a cache load is not),
so the line appears only when a compile really starts, once per process (not with ``-q``).
"""

from __future__ import annotations

import contextlib
import logging
import sys
from typing import Iterator

_said = False


def _say(what: str) -> None:
    global _said
    if not _said and logging.getLogger("sbeh_yield").isEnabledFor(logging.WARNING):  # -q: silent
        _said = True
        print(f"sbeh-yield: compiling the harvest kernel for the {what} (once per machine: later runs load it "
              "from numba's cache)", file=sys.stderr, flush=True)


@contextlib.contextmanager
def notice(what: str) -> Iterator[None]:
    """Within the block, say once on stderr that the kernel compiles, if numba compiles anything."""
    from numba.core import event

    class _Listener(event.Listener):
        def on_start(self, ev):
            _say(what)

        def on_end(self, ev):
            pass

    listener = _Listener()
    event.register("numba:compile", listener)
    try:
        yield
    finally:
        event.unregister("numba:compile", listener)


def kernel_cached() -> bool:
    """Whether numba's cache holds compiled harvest kernels (its index file exists). Reads numba's
    cache object (not a public API): if numba changes it, the answer is True, as before this check."""
    import os

    from sbeh_yield.harvest import kernel

    try:
        return os.path.exists(kernel._simulate_streams._cache._cache_file._index_path)
    except AttributeError:
        return True


__all__ = ["notice", "kernel_cached"]
