"""``sbeh-yield crossing``: one axle over one bump, as in the paper's Figures 7-10."""

from __future__ import annotations

import json
import math

from sbeh_yield.errors import InputError
from sbeh_yield.harvest.constants import DRIVES, TIRES


def register(sub) -> None:
    p = sub.add_parser("crossing", help="simulate one axle crossing one harvester bump",
                       description="Simulate one axle crossing a harvester bump at rest.")
    p.add_argument("--speed-kmh", type=float, required=True, help="vehicle speed [km/h]")
    p.add_argument("--design", default="paper-prototype", help="design name in data/designs or a TOML path")
    p.add_argument("--axle", default="paper-sedan", help="axle model name in data/vehicles or a TOML path")
    p.add_argument("--axle-load-kg", type=float, default=None,
                   help="static axle load [kg] (default: the axle model's sprung + unsprung mass)")
    p.add_argument("--drive", choices=DRIVES, default="mmr")
    p.add_argument("--tire", choices=TIRES, default=None,
                   help="tire contact model (default: the axle model's own, the project default data/tires.toml: point, the one docs/validation.md supports)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--trace", metavar="FILE.parquet", help="write the time trace as Parquet")
    p.add_argument("--plot", metavar="FILE.png",
                   help="plot displacements and power, MMR and rigid side by side, each with both tire models")
    p.set_defaults(func=run)


def run(args) -> int:
    if not math.isfinite(args.speed_kmh) or args.speed_kmh <= 0:
        raise InputError(f"must be > 0, got {args.speed_kmh:g}", field="--speed-kmh")
    from sbeh_yield.harvest.axles import CONTACT_LENGTH_COLUMN, axle_for_load, crossing_trace
    from sbeh_yield.inputs.design import load_design
    from sbeh_yield.output.parquet import write_parquet

    from sbeh_yield import bounds

    bounds.check("bump.crossing_speed_kmh", args.speed_kmh, field="--speed-kmh")
    if args.axle_load_kg is not None:
        bounds.check("vehicle.axle_load_kg", args.axle_load_kg, field="--axle-load-kg")

    design = load_design(args.design)
    axle = axle_for_load(args.axle, args.axle_load_kg, field="--axle-load-kg", tire=args.tire)
    tire = "enveloping" if axle[CONTACT_LENGTH_COLUMN] > 0 else "point"
    speed_mps = args.speed_kmh / 3.6
    results, trace = crossing_trace(design, axle, speed_mps, args.drive)
    if args.trace:
        from sbeh_yield.inputs.measured_trace import model_signals

        # the measured signals, as the calibration defines them: the file is a calibration input as it is
        signals = model_signals(trace, design, args.drive)
        trace = trace.assign(**{k: v for k, v in signals.items() if k not in trace.columns})
        write_parquet(trace, args.trace, table="trace",
                      provenance={"design": design.name, "axle": args.axle, "drive": args.drive, "tire": tire,
                                  "speed_mps": speed_mps, "axle_load_kg": args.axle_load_kg})
    if args.plot:
        from sbeh_yield.output.plots_crossing import plot_crossing

        other = "rigid" if args.drive == "mmr" else "mmr"
        other_tire = "point" if tire == "enveloping" else "enveloping"
        axle_other = axle_for_load(args.axle, args.axle_load_kg, field="--axle-load-kg", tire=other_tire)
        traces = {(d, t): crossing_trace(design, a, speed_mps, d)[1]
                  for d in (args.drive, other) for t, a in ((tire, axle), (other_tire, axle_other))}
        plot_crossing(traces, args.plot, title=f"{args.axle} axle at {args.speed_kmh:g} km/h over {design.name}")
    summary = {"speed_kmh": args.speed_kmh, "design": design.name, "axle": args.axle, "drive": args.drive,
               "tire": tire, "contact_length_m": axle[CONTACT_LENGTH_COLUMN], **results}
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"{args.axle} axle at {args.speed_kmh:g} km/h over {design.name} ({args.drive}, {tire} tire):")
        print(f"  electrical energy   {results['energy_j']:10.2f} J   (to the converter {results['energy_load_j']:.2f} J, "
              f"clipped {results['clipped_energy_j']:.2f} J)")
        print(f"  peak power          {results['peak_power_w']:10.1f} W")
        print(f"  tire work on cover  {results['tire_work_j']:10.2f} J")
        print(f"  mechanical loss     {results['mechanical_loss_j']:10.2f} J   impact loss {results['impact_loss_j']:.2f} J")
        print(f"  cover bottomed out  {'yes' if results['bottomed_out'] else 'no'}   "
              f"over a rating {'yes' if results['over_rating'] else 'no'}")
        print(f"  ledger residual     {results['ledger_residual_j']:10.2e} J")
    return 0
