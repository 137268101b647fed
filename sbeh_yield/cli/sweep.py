"""``sbeh-yield sweep``: choose a design's gearing, load and converter for a site from a run's axles."""

from __future__ import annotations

from pathlib import Path

from sbeh_yield.errors import InputError


def _numbers(text: str | None, flag: str) -> list[float] | None:
    if text is None:
        return None
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise InputError(f"expected comma-separated numbers, got {text!r}", field=flag) from None


def register(sub) -> None:
    p = sub.add_parser("sweep", help="re-harvest a run's axles with every design variant: delivered energy per cost",
                       description="Re-harvest the axles of a run (its --out folder) with every combination of gear "
                                   "ratio, load resistance and converter: delivered energy, the share clipped by each "
                                   "limit of the rated chain, cost and delivered energy per cost; prints the best "
                                   "variants and writes sweep.parquet (and, with --write-design, the best as a design "
                                   "file).")
    p.add_argument("run_dir", help="a run's --out folder (its axles.parquet)")
    p.add_argument("--design", default=None, help="base design name or file (default: the run's first design)")
    p.add_argument("--gear-ratio", default=None, help="comma-separated gear ratios (default: the base design's)")
    p.add_argument("--load-resistance-ohm", default=None, help="comma-separated load resistances [ohm]")
    p.add_argument("--converter", default=None,
                   help="comma-separated converters of data/converters.toml, or 'all' (default: the base design's)")
    p.add_argument("--drive", choices=("mmr", "rigid"), default="mmr")
    p.add_argument("--top", type=int, default=5, help="variants printed (default 5)")
    p.add_argument("--out", default=None, help="folder for sweep.parquet (default: RUN_DIR)")
    p.add_argument("--write-design", default=None, help="write the best variant as a design TOML file here")
    p.set_defaults(func=run)


def run(args) -> int:
    from sbeh_yield.output.parquet import read_provenance, read_table, write_parquet
    from sbeh_yield.output.reports import check_target, settle
    from sbeh_yield.studies import sweep as sw

    run_dir = Path(args.run_dir)
    settle(run_dir)  # a half-committed --out is finished (or refused) before it is read
    path = run_dir / "axles.parquet"
    if not path.is_file():
        raise InputError("no axles.parquet (give a run's --out folder)", file=path)
    if args.top < 1:
        raise InputError(f"must be >= 1, got {args.top}", field="--top")
    axles = read_table(path)
    prov = read_provenance(path)
    duration = float(prov["end_s"]) - float(prov["begin_s"]) if "begin_s" in prov and "end_s" in prov else None
    design = args.design or (prov.get("design") or ["deployed-urban"])[0]
    converters = None
    if args.converter is not None:
        converters = sw.converter_names() if args.converter == "all" else [c.strip() for c in args.converter.split(",")]
    table = sw.design_sweep(axles, design, gear_ratio=_numbers(args.gear_ratio, "--gear-ratio"),
                            load_resistance_ohm=_numbers(args.load_resistance_ohm, "--load-resistance-ohm"),
                            converter=converters, drives=(args.drive,), duration_s=duration)
    ranking = sw.rank_variants(table)
    out = check_target(args.out, field="--out") if args.out is not None else run_dir
    write_parquet(table, out / "sweep.parquet", provenance={"run": str(run_dir), "design": design}, table="sweep")
    shown = ranking.head(args.top)
    cols = ["gear_ratio", "load_resistance_ohm", "converter", "energy_delivered_wh_per_day", "clipped_share",
            "over_rating_share", "cost_usd", "delivered_wh_per_day_per_kusd"]
    print(shown[cols].to_string(index=False, float_format=lambda x: f"{x:.3g}"))
    print("(per bump; clipped_share: what the rated chain's limits cost, of the generator energy; the limit that clips "
          f"most in the best variant: {sw.worst_limit(shown.iloc[0])})")
    if args.write_design:
        written = sw.write_variant_design(design, shown.iloc[0], args.write_design)
        print(f"best variant written to {written}")
    print(f"sweep table in {out / 'sweep.parquet'}")
    return 0
