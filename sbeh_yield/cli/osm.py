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
    p.add_argument("--counts", default=None, metavar="FILE",
                   help="hourly counts by class at stations (the counts format plus a station column: a bump id, "
                        "node/<id>, way/<id>, edge:<id> or geo:<lat>,<lon>; docs/demand.md): routes sampled to match "
                        "them with SUMO's routeSampler.py; the window is the hours counted")
    p.add_argument("--window", default=None, metavar="H1-H2",
                   help="with --counts: simulate only the hours H1 to H2 of the counts (e.g. 7-9)")
    p.add_argument("--station-radius-m", type=float, default=None,
                   help="with --counts: a geo:/node station matches a road within this distance [m] (default 30)")
    p.add_argument("--timezone", default=None, metavar="ZONE",
                   help="IANA time zone of the built scenario's [clock] (e.g. Europe/Berlin; default: the UTC offset "
                        "of the counts' timestamps where they carry one, else UTC); counts with timestamps give its "
                        "date, else the reference date")
    p.add_argument("--hours", type=float, default=d.hours,
                   help=f"simulated hours without --counts [h] (default {d.hours:g})")
    p.add_argument("--begin-hour", type=int, default=d.begin_hour,
                   help=f"hour of the day the window starts without --counts (default {d.begin_hour}, the morning peak)")
    p.add_argument("--vehicles-per-hour", type=float, default=None,
                   help="uniform random trips, this many departing per hour [1/h], in place of the default demand "
                        "by road class (data/road_class_demand.toml)")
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
                        truck_share=args.truck_share, bus_share=args.bus_share, seed=args.seed,
                        begin_hour=args.begin_hour)
    if args.station_radius_m is not None and not args.station_radius_m > 0:
        raise InputError(f"must be > 0, got {args.station_radius_m!r}", field="--station-radius-m")
    res = osm.build_scenario(args.extract, args.out, demand, tolerance_m=args.tolerance_m,
                             design=args.design, counts=args.counts, window=_window(args.window),
                             station_radius_m=args.station_radius_m, timezone=args.timezone)
    for osm_id, reason in res.skipped:
        print(f"skipped {osm_id}: {reason}", file=sys.stderr)
    for note in res.demand_notes:
        print(f"note: {note}", file=sys.stderr)
    devices = res.bumps["osm_id"].nunique()
    print(f"{res.dir}: {len(res.bumps)} bump(s) from {devices} traffic-calming element(s) "
          f"({len(res.skipped)} skipped), {res.routes} vehicles routed of "
          f"{sum(res.trips.values())} trips ({', '.join(f'{n} {k}' for k, n in res.trips.items())}), demand "
          f"{DEMAND_WORDS[res.demand_mode]}; "
          f"run it with: sbeh-yield run {res.dir} --out REPORTS")
    return 0


DEMAND_WORDS = {"counts": "sampled to match the counts (routeSampler.py)",
                "road_class": "a default by OSM road class (routeSampler.py)", "random": "uniform random trips"}


def _window(text: str | None) -> tuple[int, int] | None:
    from sbeh_yield.errors import InputError

    if text is None:
        return None
    try:
        lo, hi = (int(x) for x in text.split("-"))
    except ValueError:
        raise InputError(f"expected H1-H2 like 7-9, got {text!r}", field="--window") from None
    return lo, hi
