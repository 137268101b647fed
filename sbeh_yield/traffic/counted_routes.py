"""Routes sampled to a scenario's ``[demand]`` counts, in place of its own routes, cached.

A scenario whose ``[demand]`` gives station counts but no routes sampled to them
(:attr:`sbeh_yield.inputs.stations.DemandSpec.needs_routes`: an existing scenario, not an OSM
build) runs on routes sampled to the counts: candidate routes over its network from
``randomTrips.py`` through the counted edges, routed by duarouter, and ``routeSampler.py``'s
sample of them that meets the hourly counts by class at the stations
(:func:`sbeh_yield.inputs.osm_demand.sample_counts`, the same as ``sbeh-yield osm --counts``),
with one vType per class (:func:`sbeh_yield.inputs.sampled_demand.write_class_vtypes`, its id
prefixed with :data:`TYPE_PREFIX` so that it meets no vType of the scenario's additional files).
They are sampled once per scenario, with its first seed (the run's seeds vary SUMO as on any
routes), over the period the loader set to the hours counted
(:func:`sbeh_yield.inputs.stations.counts_period`).

The sampled files are a cache entry (``<cache>/demand/<key>/``, :mod:`sbeh_yield.cache`: every
file checked on use, a damaged entry rebuilt) keyed by the bytes of the network and of the
counts file, the resolved stations, the window, the seed, the vehicle classes' vClasses and
the SUMO version; so a second run neither samples again nor drives other routes.

The scenario's own route files are replaced, and said so (``[demand]`` notes, the run's
provenance ``demand_routes``, report section 3); its additional files stay. A day type with
route files of its own keeps them (a note says its traffic is not the counts'); a ``scale``
scales the sampled routes like any.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from sbeh_yield import cache
from sbeh_yield.hashing import digest
from sbeh_yield.inputs import osm_demand
from sbeh_yield.inputs.sampled_demand import vclass_of
from sbeh_yield.inputs.scenario import read_vtypes
from sbeh_yield.inputs.stations import SECONDS_PER_HOUR
from sbeh_yield.inputs.vehicles import check_vtypes, load_vehicle_classes
from sbeh_yield.sumo import cache_root
from sbeh_yield.traffic.netprep import sumo_version

#: Bump when the sampling changes, so older entries are not reused.
VERSION = "2"
ROUTES, VTYPES = "routes.rou.xml", "vtypes.add.xml"
#: The sampled vehicles' vType ids are the class key after this prefix (``counted.rigid_truck``).
TYPE_PREFIX = "counted."


def sampling_key(scenario, seed: int, hours: tuple[int, int], classes) -> str:
    """The cache key [24 hex] of the routes sampled to ``scenario``'s counts."""
    spec = scenario.demand
    keys = sorted(spec.counts.counts["class_key"].unique())
    extra = {"v": VERSION, "layout": cache.LAYOUT, "seed": int(seed), "hours": list(hours),
             "stations": spec.stations[["station", "direction", "edge", "bump_id"]].astype(str).to_dict("records"),
             "vclasses": {k: vclass_of(k, classes) for k in keys}, "sumo": sumo_version()}
    return digest([scenario.net_file, spec.counts.path], extra, names=False)[:24]


def sampled_scenario(scenario, cache_dir: Path | None = None):
    """``scenario`` on routes sampled to its ``[demand]`` counts (the scenario itself when it
    needs none: no counts, or routes already sampled to them)."""
    spec = getattr(scenario, "demand", None)
    if spec is None or not spec.needs_routes:
        return scenario
    classes = load_vehicle_classes()
    seed = int(scenario.seeds[0]) if scenario.seeds else 1
    hours = (int(scenario.begin_s // SECONDS_PER_HOUR), int(-(-scenario.end_s // SECONDS_PER_HOUR)))
    base = cache.root(cache_dir) if cache_dir is not None else cache_root()

    def build(tmp: Path) -> dict:
        res, notes = osm_demand.sample_counts(scenario.net_file, spec.counts, spec.stations, tmp, classes, seed=seed,
                                              hours=hours, where=spec.counts.path, type_prefix=TYPE_PREFIX)
        return {"vehicles": res.vehicles, "candidates": res.candidates, "notes": notes}

    entry = cache.ensure(base / "demand" / sampling_key(scenario, seed, hours, classes), build)
    routes, vtypes = entry.path / ROUTES, entry.path / VTYPES
    adds = (*scenario.additional_files, vtypes)
    types = read_vtypes([routes, *adds])
    check_vtypes(types)
    own = [Path(p).name for p in scenario.route_files]
    vehicles = {k: int(v) for k, v in entry.meta.get("vehicles", {}).items()}
    sampled = {"routes": str(routes), "vtypes": str(vtypes), "replaced": own, "seed": seed,
               "hours": list(hours), "vehicles": vehicles, "candidates": entry.meta.get("candidates", {}),
               "cache_entry": entry.path.name, "digest": entry.digest}
    sampled["note"] = replaced_note(spec.counts.path.name, own, vehicles, seed, hours)
    notes = [*spec.notes, *entry.meta.get("notes", []), sampled["note"]]
    notes += [f"day type {d.name} drives its own route files ({', '.join(p.name for p in d.route_files)}), not the "
              f"routes sampled to {spec.counts.path.name}: its traffic is not the counts'"
              for d in scenario.day_types.values() if d.route_files is not None]
    demand = dataclasses.replace(spec, routes=routes, notes=tuple(notes), sampled=sampled)
    return dataclasses.replace(scenario, route_files=(routes,), additional_files=adds, vtypes=types, demand=demand)


def replaced_note(counts_name: str, own: list[str], vehicles: dict[str, int], seed: int, hours) -> str:
    """The note that the routes were sampled to the counts and replaced the scenario's own."""
    mix = ", ".join(f"{n:,} {k}" for k, n in sorted(vehicles.items()))
    return (f"routes sampled to the counts of {counts_name} by the run (routeSampler.py over randomTrips.py + "
            f"duarouter candidates on the scenario's network, seed {seed}, hours {hours[0]:02d}-{hours[1]:02d}): "
            f"{sum(vehicles.values()):,} vehicles ({mix}); they replace the scenario's own routes "
            f"({', '.join(own) or 'none'})")


def provenance(scenario) -> dict:
    """``demand_routes`` of the run's provenance: what the sampling made (empty if nothing)."""
    spec = getattr(scenario, "demand", None)
    return {} if spec is None or spec.sampled is None else {"demand_routes": json.loads(json.dumps(spec.sampled))}


__all__ = ["sampled_scenario", "sampling_key", "replaced_note", "provenance"]
