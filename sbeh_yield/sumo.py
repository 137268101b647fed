"""Where the SUMO release lives (SUMO_HOME, its binaries and tools) and where this product caches.

One small module below both the inputs (the SUMO configuration reader asks the installed
``sumo`` for its options) and the traffic layer, so that neither imports the other for it.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from sbeh_yield import cache


def sumo_home() -> Path:
    """SUMO_HOME of the installed eclipse-sumo wheel (set in the environment if unset)."""
    try:
        import sumo

        home = Path(sumo.SUMO_HOME)
    except ImportError:  # pragma: no cover - a system SUMO
        return Path(os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    if not (Path(os.environ.get("SUMO_HOME", "/nonexistent")) / "data").is_dir():
        os.environ["SUMO_HOME"] = str(home)
    return home


def sumo_binary(name: str) -> str:
    """Path of a SUMO binary (``sumo``, ``netconvert``...): the eclipse-sumo wheel's, else PATH."""
    exe = sumo_home() / "bin" / name
    return str(exe) if exe.exists() else (shutil.which(name) or name)


def cache_root() -> Path:
    """Cache folder: ``$SBEH_YIELD_CACHE`` or ``~/.cache/sbeh-yield``; a temporary folder (with one
    warning) when that cannot be created or written (:func:`sbeh_yield.cache.root`)."""

    return cache.root()


__all__ = ["sumo_home", "sumo_binary", "cache_root"]
