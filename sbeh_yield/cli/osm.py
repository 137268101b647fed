"""``sbeh-yield osm``: an OpenStreetMap extract in, a ready scenario folder out."""

from __future__ import annotations

import sys


def register(sub) -> None:
    from sbeh_yield.inputs import osm

    d = osm.Demand()
    p = sub.add_parser(
        "osm", help="build a scenario folder from an OpenStreetMap extract (bumps from traffic_calming)",
        description="Build a ready scenario folder from an OpenStreetMap extract with SUMO's own "
                    "tools: netconvert with SUMO's OSM typemaps, randomTrips.py and duarouter for "
                    "cars, trucks and buses, and bumps.csv from the extract's traffic_calming "
                    "nodes and ways (crossing speeds from data/traffic_calming.toml).")
    p.add_argument("extract", metavar="EXTRACT", help="OpenStreetMap extract (.osm, .osm.xml, .osm.gz)")
    p.add_argument("--out", required=True, metavar="SCENARIO_DIR",
                   help="scenario folder to create (must not exist or be empty)")
    p.add_argument("--hours", type=float, default=d.hours, help=f"simulated hours [h] (default {d.hours:g})")
    p.add_argument("--vehicles-per-hour", type=float, default=d.vehicles_per_hour,
                   help=f"vehicles departing per hour [1/h] (default {d.vehicles_per_hour:g})")
    p.add_argument("--truck-share", type=float, default=d.truck_share,
                   help=f"share of trucks [0-1] (default {d.truck_share:g})")
    p.add_argument("--bus-share", type=float, default=d.bus_share,
                   help=f"share of buses [0-1] (default {d.bus_share:g})")
    p.add_argument("--seed", type=int, default=d.seed,
                   help=f"seed of the demand and of the scenario's run (default {d.seed})")
    p.add_argument("--tolerance-m", type=float, default=osm.TOLERANCE_M,
                   help="a device further than this from every lane of its road is an error [m] "
                        f"(default {osm.TOLERANCE_M:g})")
    p.add_argument("--design", default=osm.DEFAULT_DESIGN,
                   help=f"harvester design of every bump (default {osm.DEFAULT_DESIGN})")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield.errors import InputError
    from sbeh_yield.inputs import osm

    if not args.tolerance_m > 0:
        raise InputError(f"must be > 0, got {args.tolerance_m!r}", field="--tolerance-m")
    demand = osm.Demand(hours=args.hours, vehicles_per_hour=args.vehicles_per_hour,
                        truck_share=args.truck_share, bus_share=args.bus_share, seed=args.seed)
    res = osm.build_scenario(args.extract, args.out, demand, tolerance_m=args.tolerance_m,
                             design=args.design)
    for osm_id, reason in res.skipped:
        print(f"skipped {osm_id}: {reason}", file=sys.stderr)
    devices = res.bumps["osm_id"].nunique()
    print(f"{res.dir}: {len(res.bumps)} bump(s) from {devices} traffic-calming element(s) "
          f"({len(res.skipped)} skipped), {res.routes} vehicles routed of "
          f"{sum(res.trips.values())} trips ({', '.join(f'{n} {k}' for k, n in res.trips.items())}); "
          f"run it with: sbeh-yield run {res.dir} --out REPORTS")
    return 0
