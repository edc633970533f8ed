"""Steps of the Snakemake pipeline that are not notebooks: the study tables and the index.

Run as ``python -m cyclimb.app.pipeline <step> ...``; every value comes on the command line
from the rule's ``params`` (so Snakemake reruns a step exactly when its values change).
Each step imports its study where it runs, so a step's process loads only what it uses
(importing every study and the report took 2.4 s of each job's start).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb import io
from cyclimb.model import anthropometry, readings
from cyclimb.model.params import (
    CONSISTENT_DEFAULTS,
    DEFAULT_RULE,
    OPTION_CHOICES,
    PRINTED_DEFAULTS,
    PRINTED_FIXED,
    Options,
    option_grid,
    thesis_rider,
)
from cyclimb.model.solver import reachable_saddle


def _floats(text):
    return [float(x) for x in str(text).split(",") if x != ""]


def step_sweep(args) -> None:
    """Per-angle profiles and per-condition averages of one model.

    With ``--substitute`` a thesis saddle height the linkage cannot close under the model's
    default reading is computed at the nearest reachable height (column
    ``saddle_computed_pct``, :func:`cyclimb.studies.sweeps.substitutes`).
    """
    from cyclimb.studies import sweeps
    kw = dict(mu=[args.friction], n_angles=args.angles, substitute=args.substitute)
    prof = sweeps.sweep(args.model, rpm=_floats(args.profile_rpm),
                        accel=_floats(args.profile_accel),
                        saddle_pct=_floats(args.saddle), **kw)
    grid = sweeps.grid(start=args.cadence_start, stop=args.cadence_stop,
                       step=args.cadence_step)
    rpm = np.union1d(grid, _floats(args.profile_rpm))
    full = sweeps.sweep(args.model, rpm=rpm, accel=_floats(args.accel),
                        saddle_pct=_floats(args.saddle), **kw)
    io.write_csv(prof, args.profiles)
    io.write_csv(sweeps.averages(full), args.averages)


def step_readings(args) -> None:
    """Sweep tables of one model under its default and every other reading of the options
    (:mod:`cyclimb.studies.reading_sweeps`), for the claims' reading sensitivity."""
    from cyclimb.studies import reading_sweeps, sweeps

    grid = sweeps.grid(start=args.cadence_start, stop=args.cadence_stop,
                       step=args.cadence_step)
    rpm = np.union1d(grid, _floats(args.profile_rpm))
    tables = reading_sweeps.reading_tables(
        args.model, profile_rpm=_floats(args.profile_rpm),
        profile_accel=_floats(args.profile_accel), rpm=rpm, accel=_floats(args.accel),
        saddle_pct=_floats(args.saddle),
        scan_rpm=args.scan_rpm, scan_saddle_pct=_floats(args.scan_saddle), mu=args.friction,
        n_angles=args.angles)
    for key, path in (("profiles", args.profiles), ("averages", args.averages),
                      ("scan", args.scan)):
        io.write_csv(tables[key], path)


def step_friction(args) -> None:
    from cyclimb.studies import sweeps
    io.write_csv(sweeps.friction_table(mu=_floats(args.friction), accel=_floats(args.accel)),
                 args.out)


def step_reach(args) -> None:
    """Reachable saddle-height ranges under every model and geometric reading.

    ``is_default``: the model's default for every option but ``saddle_definition``;
    ``model_default``: the model's default reading itself; ``coverage_pct``: share of
    Table 4.1's 72-100 % that closes (step 2 of ``params.DEFAULT_RULE``).
    """
    low, high = readings.stated_saddle_range()
    rows = []
    for model in ("printed", "consistent"):
        for opts in option_grid(model, readings.GEOMETRY_OPTIONS[model]):
            rr = reachable_saddle(model, opts, n_angles=args.angles)
            sd = opts.saddle_definition
            rows.append({"model": model, "saddle_definition": sd,
                         "foot_reference": opts.foot_reference or "",
                         "knee_branch": opts.knee_branch,
                         "quadratic_constant": opts.quadratic_constant if model == "printed"
                         else "",
                         "is_default": opts == Options(saddle_definition=sd).resolve(model),
                         "model_default": opts == Options().resolve(model),
                         "low_pct": rr.intervals[0][0] if rr.intervals else np.nan,
                         "high_pct": rr.intervals[-1][1] if rr.intervals else np.nan,
                         "reachable": str(rr),
                         "coverage_pct": round(readings.coverage_pct(rr, low, high), 2)})
    io.write_csv(pd.DataFrame(rows), args.out)
    if args.rule:
        io.write_csv(pd.DataFrame({"step": range(1, len(DEFAULT_RULE) + 1),
                                   "rule": DEFAULT_RULE}), args.rule)
    if args.defaults:
        io.write_csv(defaults_table(), args.defaults)


def defaults_table() -> pd.DataFrame:
    """Every option's default under each model, with its reason (cyclimb.model.params)."""
    rows = []
    for model in ("consistent", "printed"):
        for name in OPTION_CHOICES:
            if model == "printed" and name in PRINTED_FIXED:
                value, why, how = *PRINTED_FIXED[name], "fixed by the printed equations"
            else:
                table = CONSISTENT_DEFAULTS if model == "consistent" else PRINTED_DEFAULTS
                value, why = table[name]
                how = ("not used by this model" if model == "consistent"
                       and name == "quadratic_constant" else "default; other values are options")
            rows.append({"model": model, "option": name, "value": value, "how": how,
                         "reason": why})
    return pd.DataFrame(rows)


def step_model_averages(args) -> None:
    """Model averages at the subjects' saddle heights, for
    :func:`cyclimb.evidence.model_agreement.ordering_agreement`.

    Long format: model, saddle_definition, saddle_pct, joint, mean_abs_moment_Nm, reachable.
    Both models, both saddle-height definitions; unreachable heights are kept, flagged.
    """
    from cyclimb.studies import sweeps
    frames = []
    for model in ("printed", "consistent"):
        for sd in OPTION_CHOICES["saddle_definition"]:
            df = sweeps.averages(sweeps.sweep(
                model, rpm=[args.rpm], accel=[args.accel], saddle_pct=_floats(args.saddle),
                options=Options(saddle_definition=sd), n_angles=args.angles))
            long = df.melt(id_vars=["model", "saddle_definition", "saddle_pct", "reachable"],
                           value_vars=[f"{j}_mean_abs_Nm" for j in ("ankle", "knee", "hip")],
                           var_name="joint", value_name="mean_abs_moment_Nm")
            long["joint"] = long["joint"].str.replace("_mean_abs_Nm", "", regex=False)
            frames.append(long)
    out = pd.concat(frames, ignore_index=True).sort_values(
        ["model", "saddle_definition", "joint", "saddle_pct"], kind="stable")
    io.write_csv(out, args.out)


def step_overlay(args) -> None:
    """``figures/both/<id>.png``: both models on the same axes for one figure family."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cyclimb.figures import chapter4, overlay

    plt.style.use("cyclimb.figures.paper")
    tables = {m: chapter4.load_tables(args.sweeps_dir, m) for m in args.models.split(",")}
    defaults = chapter4.Defaults(args.saddle, args.accel, args.friction)
    status = overlay.make_overlays(args.family, tables, defaults, args.out_dir, only=args.only,
                                   formats=args.formats.split(","))
    io.write_csv(status, args.status)


def step_index(args) -> None:
    """figures/index.csv from the registry and the notebooks' figure-status tables."""
    from cyclimb.figures.registry import write_index

    status = {}
    for path in args.status:
        model = Path(path).parent.name
        for row in pd.read_csv(path).itertuples():
            status[(model, row.figure)] = row.status
    extra = set(args.extra.split(",") if args.extra else [])
    models = args.models.split(",")
    built = {m: {fid for (mm, fid) in status if mm == m} | extra for m in models}
    write_index(models, args.out, status, figures=built)


def step_saddle_scan(args) -> None:
    """Averages at saddle heights off the sweep grid (the 40 % and "below 50 %" claims)."""
    from cyclimb.studies import sweeps
    df = sweeps.sweep(args.model, rpm=[args.rpm], accel=[0.0], saddle_pct=_floats(args.saddle),
                      n_angles=args.angles)
    io.write_csv(sweeps.averages(df), args.out)


def step_segments(args) -> None:
    """Segment lengths, masses, centres of mass and inertias of the Table 4.1 rider under
    each anthropometric table (eqs 3.113-3.118), for the claims about the segments."""
    rider = thesis_rider()
    rows = []
    for table in OPTION_CHOICES["anthropometry"]:
        seg = anthropometry.segments(rider.H, rider.M_R, anthropometry=table)
        for name, k in (("foot", "f"), ("shank", "s"), ("thigh", "t")):
            rows.append({"anthropometry": table, "segment": name,
                         "length_m": float(getattr(seg, f"l_{k}")),
                         "mass_kg": float(getattr(seg, f"m_{k}")),
                         "inertia_kg_m2": float(getattr(seg, f"I_{k}cg"))})
    io.write_csv(pd.DataFrame(rows), args.out)


def step_constant_power(args) -> None:
    """Averages at constant mean crank power against cadence, and their minima (section 4.5
    against Redfield & Hull 1986): :func:`cyclimb.studies.constant_power.constant_power_study`."""
    from cyclimb.studies import constant_power
    lo, hi, step = _floats(args.rpm)
    rpm = np.arange(lo, hi + step / 2, step)
    curves, minima = constant_power.constant_power_study(
        args.model, rpm=rpm, saddle_pct=_floats(args.saddle),
        power_factors=_floats(args.power_factors))
    io.write_csv(curves, args.curves)
    io.write_csv(minima, args.minima)


def step_measured(args) -> None:
    """The consistent model under the thesis load and each measured pedal load."""
    from cyclimb.studies import measured
    prof, peaks, status = measured.measured_study(
        args.mirror, saddle_pct=np.asarray(_floats(args.saddle)),
        kautz_cadence_rpm=args.kautz_cadence, kautz_cadence_source=args.kautz_cadence_source)
    io.write_csv(prof, args.profiles)
    io.write_csv(peaks, args.peaks)
    io.write_csv(status, args.status)


PUBLISHED_TABLES = ("model_values", "cadence_map", "bands", "work", "loads", "readings")


def step_published(args) -> None:
    """The model's values for data/published_values.csv and the optimum cadence against power
    (:func:`cyclimb.studies.published_study.run`)."""
    from cyclimb.studies import published_study
    tables = published_study.run(args.model, json.loads(args.settings),
                                 published_csv=args.published, mirror=args.mirror,
                                 n_angles=args.n_angles)
    for name in PUBLISHED_TABLES:
        io.write_csv(tables[name], getattr(args, name))


def step_uq_chunk(args) -> None:
    """One chunk of Monte Carlo samples (:func:`cyclimb.studies.uncertainty.run`)."""
    from cyclimb.studies import uncertainty
    cfg = json.loads(args.settings)
    mc = cfg["monte_carlo"]
    start, stop = uncertainty.chunk_bounds(mc["n_samples"], mc["n_chunks"], args.chunk)
    arr = uncertainty.run(uncertainty.read_inputs(cfg["inputs"]),
                          uncertainty.conditions_from_config(cfg), cfg["claims"],
                          model=args.model, seed=mc["seed"], start=start, stop=stop,
                          batch=mc["batch"], progress=True)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    np.save(args.out, arr, allow_pickle=False)


def step_uq_merge(args) -> None:
    """Merge the chunks; write the claims and distributions tables (and the samples)."""
    from cyclimb.studies import uncertainty
    arr = uncertainty.merge(np.load(f, allow_pickle=False) for f in args.chunks)
    if args.samples:
        Path(args.samples).parent.mkdir(parents=True, exist_ok=True)
        np.save(args.samples, arr, allow_pickle=False)
    io.write_csv(uncertainty.summarise_claims(arr, model=args.model), args.claims)
    io.write_csv(uncertainty.summarise_distributions(arr, model=args.model), args.distributions)


def step_uq_sobol(args) -> None:
    """Sobol indices of the averages and optima (:func:`cyclimb.studies.sensitivity.sobol`)."""
    from cyclimb.studies import sensitivity, uncertainty
    cfg = json.loads(args.settings)
    s = cfg["sensitivity"]
    res = sensitivity.sobol(uncertainty.read_inputs(cfg["inputs"]),
                            uncertainty.conditions_from_config(cfg), model=args.model,
                            n_base=s["base_samples"], seed=s["seed"],
                            fixed=s["fixed"].get(args.model, {}),
                            num_resamples=s["num_resamples"], conf_level=s["conf_level"],
                            batch=cfg["monte_carlo"]["batch"], jobs=args.jobs, progress=True)
    io.write_csv(res.to_frame(), args.out)


def step_report(args) -> None:
    """The HTML and PDF report (:func:`cyclimb.report.build.build`).

    ``--config`` is the pipeline's effective configuration as JSON and ``--config-files``
    its sources in merge order (a JSON list); without ``--config`` the report reads
    ``config/config.yaml`` and says so.
    """
    from cyclimb.report import build
    config = json.loads(args.config) if args.config is not None else None
    files = json.loads(args.config_files) if args.config_files is not None else None
    if config is not None and not isinstance(config, dict):
        raise ValueError(f"--config is not a JSON object: {args.config[:80]}")
    if files is not None and not (isinstance(files, list)
                                  and all(isinstance(f, str) for f in files)):
        raise ValueError(f"--config-files is not a JSON list of strings: {args.config_files}")
    made = build.build(args.root, src=args.src, out=args.out, html=not args.no_html,
                       pdf=not args.no_pdf, strict=not args.lenient, config=config,
                       config_files=files)
    for kind, path in made.items():
        print(f"{kind}: {path}")


def _add_sweep_grid(s) -> None:
    """The condition grids the sweep and readings steps share (config ``sweep``)."""
    s.add_argument("--model", required=True)
    s.add_argument("--profile-rpm", required=True)
    s.add_argument("--profile-accel", required=True)
    s.add_argument("--accel", required=True)
    s.add_argument("--saddle", required=True)
    s.add_argument("--cadence-start", type=float, required=True, help="first crank speed [rpm]")
    s.add_argument("--cadence-stop", type=float, required=True, help="last crank speed [rpm]")
    s.add_argument("--cadence-step", type=float, required=True, help="grid step [rpm]")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m cyclimb.app.pipeline")
    sub = p.add_subparsers(dest="step", required=True)
    s = sub.add_parser("sweep")
    _add_sweep_grid(s)
    s.add_argument("--friction", type=float, default=0.0)
    s.add_argument("--angles", type=int, default=72)
    s.add_argument("--substitute", action="store_true",
                   help="compute unreachable thesis heights at the nearest reachable one")
    s.add_argument("--profiles", required=True)
    s.add_argument("--averages", required=True)
    s.set_defaults(func=step_sweep)
    s = sub.add_parser("readings")
    _add_sweep_grid(s)
    s.add_argument("--scan-rpm", type=float, required=True)
    s.add_argument("--scan-saddle", required=True)
    s.add_argument("--friction", type=float, default=0.0)
    s.add_argument("--angles", type=int, default=72)
    s.add_argument("--profiles", required=True)
    s.add_argument("--averages", required=True)
    s.add_argument("--scan", required=True)
    s.set_defaults(func=step_readings)
    s = sub.add_parser("friction")
    s.add_argument("--friction", required=True)
    s.add_argument("--accel", required=True)
    s.add_argument("--out", required=True)
    s.set_defaults(func=step_friction)
    s = sub.add_parser("reach")
    s.add_argument("--angles", type=int, default=72)
    s.add_argument("--out", required=True)
    s.add_argument("--rule", default="", help="also write params.DEFAULT_RULE here")
    s.add_argument("--defaults", default="", help="also write every option's defaults here")
    s.set_defaults(func=step_reach)
    s = sub.add_parser("model-averages")
    s.add_argument("--rpm", type=float, required=True)
    s.add_argument("--accel", type=float, required=True)
    s.add_argument("--saddle", required=True)
    s.add_argument("--angles", type=int, default=72)
    s.add_argument("--out", required=True)
    s.set_defaults(func=step_model_averages)
    s = sub.add_parser("overlay")
    s.add_argument("--family", required=True)
    s.add_argument("--models", required=True)
    s.add_argument("--sweeps-dir", required=True)
    s.add_argument("--saddle", type=float, required=True)
    s.add_argument("--accel", type=float, required=True)
    s.add_argument("--friction", type=float, default=0.0)
    s.add_argument("--only", default="")
    s.add_argument("--out-dir", required=True)
    s.add_argument("--formats", default="png",
                   help="comma-separated figure file formats (png, pdf, svg)")
    s.add_argument("--status", required=True)
    s.set_defaults(func=step_overlay)
    s = sub.add_parser("saddle-scan")
    s.add_argument("--model", required=True)
    s.add_argument("--rpm", type=float, required=True)
    s.add_argument("--saddle", required=True)
    s.add_argument("--angles", type=int, default=72)
    s.add_argument("--out", required=True)
    s.set_defaults(func=step_saddle_scan)
    s = sub.add_parser("segments")
    s.add_argument("--out", required=True)
    s.set_defaults(func=step_segments)
    s = sub.add_parser("constant-power")
    s.add_argument("--model", required=True)
    s.add_argument("--rpm", required=True, help="low,high,step [rpm]")
    s.add_argument("--saddle", required=True)
    s.add_argument("--power-factors", required=True, help="multiples of 500 N x l_c x 64 rpm")
    s.add_argument("--curves", required=True)
    s.add_argument("--minima", required=True)
    s.set_defaults(func=step_constant_power)
    s = sub.add_parser("measured")
    s.add_argument("--mirror", default="", help="local mirror of the measured data; '' fetches")
    s.add_argument("--saddle", required=True)
    s.add_argument("--kautz-cadence", type=float, required=True)
    s.add_argument("--kautz-cadence-source", required=True)
    s.add_argument("--profiles", required=True)
    s.add_argument("--peaks", required=True)
    s.add_argument("--status", required=True)
    s.set_defaults(func=step_measured)
    s = sub.add_parser("published", help="model values for data/published_values.csv")
    s.add_argument("--model", required=True, choices=("consistent", "printed"))
    s.add_argument("--settings", required=True, help="JSON of the config's 'published' block")
    s.add_argument("--n-angles", type=int, default=72)
    s.add_argument("--mirror", default="", help="external-data mirror; '' downloads")
    s.add_argument("--published", required=True, help="data/published_values.csv")
    for name in PUBLISHED_TABLES:
        s.add_argument(f"--{name.replace('_', '-')}", dest=name, required=True,
                       help=f"output CSV ({name})")
    s.set_defaults(func=step_published)
    s = sub.add_parser("uq-chunk", help="evaluate one chunk of Monte Carlo samples")
    s.add_argument("--settings", required=True, help="JSON of the uncertainty config block")
    s.add_argument("--model", required=True)
    s.add_argument("--chunk", type=int, required=True)
    s.add_argument("--out", required=True, help=".npy file")
    s.set_defaults(func=step_uq_chunk)
    s = sub.add_parser("uq-merge", help="merge chunks and write claims/distributions tables")
    s.add_argument("--model", required=True)
    s.add_argument("--claims", required=True)
    s.add_argument("--distributions", required=True)
    s.add_argument("--samples", help="merged per-sample .npy (optional)")
    s.add_argument("chunks", nargs="+")
    s.set_defaults(func=step_uq_merge)
    s = sub.add_parser("uq-sobol", help="Sobol indices (Saltelli design)")
    s.add_argument("--settings", required=True, help="JSON of the uncertainty config block")
    s.add_argument("--model", required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--jobs", type=int, default=1, help="worker processes (results do not "
                   "depend on it)")
    s.set_defaults(func=step_uq_sobol)
    s = sub.add_parser("report", help="build the HTML and PDF report")
    s.add_argument("--root", default=".", help="checkout to report on (default .)")
    s.add_argument("--src", help="folder for the generated sources")
    s.add_argument("--out", help="folder to put _build/ in (default ROOT/report)")
    s.add_argument("--no-html", action="store_true")
    s.add_argument("--no-pdf", action="store_true")
    s.add_argument("--lenient", action="store_true", help="warnings are not errors")
    s.add_argument("--config", help="the effective pipeline configuration (JSON object; "
                   "default: read config/config.yaml)")
    s.add_argument("--config-files", help="where --config came from, in merge order (JSON "
                   "list of paths relative to ROOT; '--config' for command-line values)")
    s.set_defaults(func=step_report)
    s = sub.add_parser("index")
    s.add_argument("--models", required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--extra", default="", help="figure ids built without a status table")
    s.add_argument("status", nargs="*")
    s.set_defaults(func=step_index)
    args = p.parse_args(argv)
    np.seterr(all="ignore")
    try:
        args.func(args)
    except ValueError as err:  # a bad value or table: one line in the rule's log, no output
        print(f"error: {args.step}: {' '.join(str(err).split())}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
