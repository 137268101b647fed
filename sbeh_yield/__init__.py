"""sbeh-yield: energy yield of speed-bump energy harvesters under SUMO traffic."""

#: The package's version, the one place it is written (pyproject.toml reads it from here:
#: ``[tool.hatch.version]``); importlib.metadata would cost every run its imports (benchmarks/README.md).
__version__ = "0.1.0"

from sbeh_yield.errors import InputError  # noqa: E402
from sbeh_yield.api import (counts_axles, design_sweep, harvest_counts, hourly_budget,  # noqa: E402
                            load_scenario, run, site, size, calibrate, calibrate_observations)

__all__ = ["InputError", "__version__", "ModelChain", "load_scenario", "run", "site", "hourly_budget", "size",
           "design_sweep", "harvest_counts", "counts_axles", "calibrate", "calibrate_observations"]



def __getattr__(name: str):
    """``sy.ModelChain`` (the model chain) on first use, so that ``import sbeh_yield`` stays cheap."""
    if name == "ModelChain":
        from sbeh_yield.chain import ModelChain

        return ModelChain
    raise AttributeError(f"module 'sbeh_yield' has no attribute {name!r}")
