"""``sbeh-yield costs``: what a scenario's bumps cost the traffic."""

from __future__ import annotations

import json
from pathlib import Path

from sbeh_yield.cli.options import add_period, check_non_negative
from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import DRIVES
from sbeh_yield.inputs.validate import check_seed


def register(sub) -> None:
    p = sub.add_parser(
        "costs", help="what the bumps cost the traffic: time loss, extra fuel/electricity, comfort",
        description="Run the scenario with and without its bumps (same seed, SUMO tripinfo and "
                    "emissions devices) and write bump_costs.parquet (per bump: time loss, extra "
                    "fuel and electric energy, harvest / extra energy, body acceleration with the "
                    "harvester and with a fixed bump) and trip_costs.parquet (per trip).")
    p.add_argument("scenario", metavar="SCENARIO_DIR", help="scenario folder (or its scenario.toml)")
    p.add_argument("--bumps", default=None, metavar="FILE",
                   help="a bump CSV to use instead of the scenario's")
    p.add_argument("--design", default=None, help="design for every bump (default: each own)")
    p.add_argument("--drive", choices=DRIVES, default="mmr")
    p.add_argument("--seed", type=int, default=None, help="SUMO seed of both runs")
    add_period(p)
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--json", action="store_true", help="print the table as JSON on stdout")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield.studies.costs import bump_costs, trip_deltas
    from sbeh_yield.output.reports import check_out, write_tables

    check_non_negative(args)
    if args.seed is not None:
        check_seed(args.seed, "--seed")
    if args.bumps is not None and not Path(args.bumps).is_file():
        raise InputError("file not found", file=args.bumps, field="--bumps")
    check_out(args.out, ["bump_costs.parquet", "trip_costs.parquet"], source=args.scenario)
    res = bump_costs(args.scenario, seed=args.seed, begin_s=args.begin_s, end_s=args.end_s,
                     drive=args.drive, design=args.design, bumps_file=args.bumps)
    prov = {**res.provenance, "unattributed": res.unattributed}
    trips = trip_deltas(res.base.trips, res.bumped.trips)
    write_tables({"bump_costs": res.costs, "trip_costs": trips}, args.out, provenance=prov)
    cols = ["bump_id", "vehicles", "time_loss_per_vehicle_s", "extra_energy_per_vehicle_wh",
            "extra_energy_kwh", "harvested_wh", "harvest_to_extra_energy",
            "body_peak_accel_mps2_p95", "fixed_body_peak_accel_mps2_p95"]
    if args.json:
        print(json.dumps({"costs": json.loads(res.costs[cols].to_json(orient="records")),
                          "unattributed": res.unattributed}))
    elif not args.quiet:
        print(res.costs[cols].to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    return 0
