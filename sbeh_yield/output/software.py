"""The software a result was made with, for its provenance: SUMO and the numerical libraries.

Read from the installed distributions' metadata (no import of SUMO, numba or pyarrow: a report
writer need not load them to name them). SUMO is named three times because three packages make
it (``libsumo``: the simulation in process; ``eclipse-sumo``: netconvert and the tools;
``sumolib``: the network reader); pyproject.toml pins them to one release.
"""

from __future__ import annotations

import functools
from importlib import metadata

from sbeh_yield import __version__

#: Distribution name -> provenance key.
PACKAGES = {"libsumo": "sumo", "eclipse-sumo": "eclipse_sumo", "sumolib": "sumolib", "numpy": "numpy",
            "numba": "numba", "pandas": "pandas", "pyarrow": "pyarrow", "sbeh-yield": "sbeh_yield"}


@functools.lru_cache(maxsize=1)
def versions() -> dict[str, str]:
    """``{key: version}`` of :data:`PACKAGES` (``"not installed"`` for one that is missing); the
    product's own version is :data:`sbeh_yield.__version__`, whatever the metadata says (an
    editable install keeps the metadata of its install time)."""
    out = {}
    for dist, key in PACKAGES.items():
        try:
            out[key] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[key] = "not installed"
    out["sbeh_yield"] = __version__
    return out


__all__ = ["versions", "PACKAGES"]
