"""``sbeh-yield cache``: where the prepared-network cache is, what it holds, and clearing it."""

from __future__ import annotations

import json


def register(sub) -> None:
    p = sub.add_parser("cache", help="show or clear the cache of prepared networks and routes",
                       description="The cache of bump-split SUMO networks and remapped route files "
                                   "($SBEH_YIELD_CACHE, default ~/.cache/sbeh-yield). Every entry is "
                                   "checked against its recorded digests on use and rebuilt if damaged.")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--info", action="store_true", help="location, entries, size, damaged entries (default)")
    what.add_argument("--clear", action="store_true", help="remove the entries this product recorded (nothing else)")
    p.add_argument("--json", action="store_true", help="print the information as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield import cache

    if args.clear:
        where = cache.current_root()
        n = cache.clear(where)  # refuses a folder without this product's tag and manifest
        print(json.dumps({"root": str(where), "removed": n}) if args.json else f"removed {n} cache entries from {where}")
        return 0
    info = cache.info()
    if args.json:
        print(json.dumps(info))
        return 0
    print(f"cache: {info['root']}{'' if info['exists'] else ' (not created yet)'}  (override: ${info['env']})")
    for kind, k in info["kinds"].items():
        bad = f", {len(k['damaged'])} damaged or from an older version (rebuilt or ignored)" if k['damaged'] else ""
        print(f"  {kind:7s} {k['entries']:5d} entries  {k['bytes'] / 1e6:8.2f} MB{bad}")
    return 0
