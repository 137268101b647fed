"""``sbeh-yield calibrate``: fit design parameters to a measured trace of one crossing.

The fitting modules (pandas, scipy, the numba kernel) are imported when the command runs, so
that building the parser stays cheap.
"""

from __future__ import annotations

import math
from pathlib import Path

from sbeh_yield.errors import InputError


def register(sub) -> None:
    p = sub.add_parser("calibrate", help="fit design parameters to a measured trace or to summary observations",
                       description="Fit design parameters (and the trace's time origin) to a measured trace of one "
                                   "axle crossing one bump, or to summary observations (peak or RMS power per "
                                   "crossing, per phase or total); write the calibrated design and a plot.")
    p.add_argument("trace", metavar="TRACE", nargs="?", default=None,
                   help="CSV or Parquet (e.g. from crossing --trace): time_s and any of cover_disp_m, power_w, "
                        "load_power_w, current_a, voltage_v (docs/calibration.md)")
    p.add_argument("--observations", metavar="FILE", default=None,
                   help="instead of a trace: summary observations, CSV or TOML (docs/calibration.md: Calibration from "
                        "summary figures)")
    p.add_argument("--design", default="paper-prototype", help="base design name in data/designs or a TOML path")
    p.add_argument("--fit", required=True, metavar="PARAM[,PARAM...]",
                   help="design parameters to fit, e.g. mechanical_damping_ratio,load_resistance_ohm "
                        "(all names: docs/calibration.md, Calibration to a measured trace)")
    p.add_argument("--speed-kmh", type=float, default=None, help="trace: vehicle speed over the bump [km/h]")
    p.add_argument("--axle-load-kg", type=float, default=None, help="trace: static load of the crossing axle [kg]")
    p.add_argument("--axle", default=None, help="trace: axle model (suspension, tire) in data/vehicles or a path "
                                                "(default paper-sedan)")
    p.add_argument("--tire", choices=("point", "enveloping"), default=None,
                   help="trace: tire contact model (default: the axle model's own), as in crossing --tire")
    p.add_argument("--drive", choices=("mmr", "rigid"), default="mmr")
    p.add_argument("--signals", metavar="SIGNAL[,SIGNAL...]", default=None,
                   help="trace: the signals to fit (default: all it has)")
    p.add_argument("--starts", type=int, default=8,
                   help="starting points: the base design and N-1 more around it (default 8)")
    p.add_argument("--bootstrap", type=int, default=0, metavar="N",
                   help="trace: also N bootstrap refits (residuals resampled in blocks) for percentile intervals")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.set_defaults(func=run)


#: Options that only a trace takes (each row of an observation table says its own).
TRACE_ONLY = (("speed_kmh", "--speed-kmh"), ("axle_load_kg", "--axle-load-kg"), ("axle", "--axle"),
              ("tire", "--tire"), ("signals", "--signals"))


def run(args) -> int:
    from sbeh_yield.inputs.design import load_design
    from sbeh_yield.studies import calibrate as cal

    if (args.trace is None) == (args.observations is None):
        raise InputError("give a TRACE or --observations FILE (one of them)", field="TRACE")
    if not 1 <= args.starts <= 64:
        raise InputError(f"must be 1-64, got {args.starts}", field="--starts")
    if not 0 <= args.bootstrap <= 1000:
        raise InputError(f"must be 0-1000, got {args.bootstrap}", field="--bootstrap")
    from sbeh_yield.output.reports import check_target

    out = check_target(args.out, field="--out")
    if out.exists() and not out.is_dir():
        raise InputError("exists and is not a folder", file=out, field="--out")
    if args.observations is not None:
        for name, flag in TRACE_ONLY + (("bootstrap", "--bootstrap"),):
            if getattr(args, name) not in (None, 0):
                raise InputError("only with a TRACE: each observation gives its own", field=flag)
        from sbeh_yield.inputs.observations import read_observations

        params = cal.parse_fit(args.fit, field="--fit")
        load_design(args.design)
        table = read_observations(args.observations)
        result = cal.calibrate_observations(table, args.design, [p.name for p in params], args.drive,
                                            starts=args.starts, source=args.observations, fit_field="--fit")
        written = write_outputs(result, out, trace_name=Path(args.observations).name, speed_kmh=None)
        print_observations(result, args)
        print("wrote " + ", ".join(str(p) for p in written))
        return 0
    from sbeh_yield import bounds
    from sbeh_yield.inputs.measured_trace import read_trace

    for value, flag in ((args.speed_kmh, "--speed-kmh"), (args.axle_load_kg, "--axle-load-kg")):
        if value is None:
            raise InputError("required with a TRACE", field=flag)
        if not math.isfinite(value) or value <= 0:
            raise InputError(f"must be > 0, got {value:g}", field=flag)
    bounds.check("bump.crossing_speed_kmh", args.speed_kmh, field="--speed-kmh")
    bounds.check("vehicle.axle_load_kg", args.axle_load_kg, field="--axle-load-kg")
    args.axle = args.axle or "paper-sedan"
    params = cal.parse_fit(args.fit, field="--fit")
    axle = cal.axle_for_load(args.axle, args.axle_load_kg, field="--axle-load-kg", tire=args.tire)
    load_design(args.design)  # a bad design is named before the trace is read
    chosen = None if args.signals is None else [n.strip() for n in args.signals.split(",")]
    trace = read_trace(args.trace, chosen, signals_field="--signals")
    result = cal.calibrate(trace, args.design, [p.name for p in params], args.speed_kmh / 3.6, axle, args.drive,
                           starts=args.starts, bootstrap=args.bootstrap, source=args.trace, fit_field="--fit",
                           signals=args.signals, signals_field="--signals")
    written = write_outputs(result, out, trace_name=Path(args.trace).name, speed_kmh=args.speed_kmh)
    print_summary(result, args)
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


def write_outputs(result, out: Path, *, trace_name: str, speed_kmh: float | None) -> list[Path]:
    """The calibrated design TOML, ``calibration.csv`` (the fit table), ``calibration.png`` and, for
    summary observations, ``calibration_observations.csv``: all moved into place together, after
    every one of them is written (nothing is left half-written)."""
    from contextlib import ExitStack

    from sbeh_yield.io import atomic_path
    from sbeh_yield.output.plots_calibration import plot_calibration, plot_observations
    from sbeh_yield.studies.calibrate import ARRIVAL

    base = result.design.name
    toml_path = out / f"{base}-calibrated.toml"
    csv_path, png_path = out / "calibration.csv", out / "calibration.png"
    obs_path = out / "calibration_observations.csv"
    fitted = ", ".join(result.fit["parameter"][:-1] if speed_kmh is not None else result.fit["parameter"])
    paths = [toml_path, csv_path, png_path] + ([obs_path] if speed_kmh is None else [])
    with ExitStack() as stack:  # each temporary file replaces its target only when all are written
        tmp = {p: stack.enter_context(atomic_path(p)) for p in paths}
        if speed_kmh is None:
            plot_observations(result.residuals, tmp[png_path], title=f"{trace_name}: {base} fitted ({fitted})")
            result.residuals.to_csv(tmp[obs_path], index=False)
        else:
            signals = list(result.residuals["signal"])
            arrival = float(result.fit.set_index("parameter").loc[ARRIVAL, "value"])
            plot_calibration(result.traces, signals, tmp[png_path], arrival_time_s=arrival,
                             title=f"{trace_name}: {base} fitted ({fitted}) at {speed_kmh:g} km/h")
        result.fit.to_csv(tmp[csv_path], index=False)
        tmp[toml_path].write_text(result.toml, encoding="utf-8")
    return paths


def _num(v: float, unit: str = "") -> str:
    if not math.isfinite(v):
        return str(v)
    return f"{v:.6f}" if unit == "s" else f"{v:.6g}"


def print_summary(result, args) -> None:
    signals = ", ".join(f"{r.signal} ({r.samples} samples)" for r in result.residuals.itertuples())
    print(f"calibrate {args.trace}: design {args.design}, {args.drive} drive, {args.speed_kmh:g} km/h, "
          f"axle load {args.axle_load_kg:g} kg ({args.axle}); signals {signals}")
    boot = "boot_ci_low" in result.fit.columns
    print(f"  {'parameter':<30} {'initial':>11} {'fitted':>11}   95 % interval (linearised)"
          + ("   95 % interval (bootstrap)" if boot else "") + "   unit")
    for r in result.fit.itertuples():
        flag = "  (at bound)" if r.at_bound else ("  (not identifiable)" if not r.identifiable else "")
        extra = f"   {_num(r.boot_ci_low, r.unit):>11} .. {_num(r.boot_ci_high, r.unit):<11}" if boot else ""
        print(f"  {r.parameter:<30} {_num(r.initial, r.unit):>11} {_num(r.value, r.unit):>11}   "
              f"{_num(r.ci_low, r.unit):>11} .. {_num(r.ci_high, r.unit):<11}{extra} {r.unit}{flag}")
    for r in result.residuals.itertuples():
        print(f"  residual {r.signal}: RMS {r.rms_residual:.4g} {r.unit} ({100 * r.rms_share_of_range:.2f} % of the "
              f"measured range), lag-1 autocorrelation {r.lag1_autocorrelation:+.2f}")
    names = list(result.fit["parameter"])
    pairs = [(a, b, result.fit[f"corr_{b}"].iloc[i]) for i, a in enumerate(names) for b in names[i + 1:]]
    print("  correlations: " + ", ".join(f"{a}~{b} {c:+.2f}" for a, b, c in pairs if math.isfinite(c)))
    reached = int(result.starts["reached_best"].sum())
    print(f"  {len(result.starts)} starts, {reached} reached the best fit; {result.evaluations} model runs")
    for w in result.warnings:
        print(f"  warning: {w}")


def print_observations(result, args) -> None:
    print(f"calibrate --observations {args.observations}: design {args.design}, {args.drive} drive; "
          f"{len(result.residuals)} observations")
    print(f"  {'parameter':<30} {'initial':>11} {'fitted':>11}   95 % interval (linearised)   unit")
    for r in result.fit.itertuples():
        flag = "  (at bound)" if r.at_bound else ""
        print(f"  {r.parameter:<30} {_num(r.initial):>11} {_num(r.value):>11}   "
              f"{_num(r.ci_low):>11} .. {_num(r.ci_high):<11} {r.unit}{flag}")
    for r in result.residuals.itertuples():
        print(f"  {r.where}: {r.quantity} {r.phases} phase(s) {r.axle} {r.axle_load_kg:g} kg {r.speed_kmh:g} km/h: "
              f"observed {r.value_w:.4g} W, model {r.model_w:.4g} W ({r.source})")
    reached = int(result.starts["reached_best"].sum())
    print(f"  {len(result.starts)} starts, {reached} reached the best fit; {result.evaluations} model runs")
    for w in result.warnings:
        print(f"  warning: {w}")
