"""The report's own figures, run by the ``report_figures`` rule (``workflow/rules/report.smk``).

``python -m cyclimb.app.report_figures --claims data/claims.csv --reach ... AVERAGES...``
draws, with :mod:`cyclimb.figures.report_figures`,

- ``headline_fig4_36``: Fig 4.36 (average |M| against crank speed) under every model, at
  the saddle height each reaches (`headline_saddle`), with the crank speeds at which
  section 4.5 says the knee and the hip cross the ankle marked (`claimed_crossings`);
  what it shows is written to ``--conditions`` for the report's caption: the thesis
  height (``saddle_pct``) and the height the curves were computed at
  (``saddle_computed_pct``, the nearest reachable one where the thesis height cannot
  close the linkage);
- ``linkage_diagram``: the linkage of section 3.1 at one crank angle (eq. 3.17,
  consistent model, Table 4.1 rider), with the symbols of Fig 3.4.

A module of its own, so that adding a report figure does not make the sweep steps of
:mod:`cyclimb.app.pipeline` (code the sweeps depend on) rerun.
"""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd

from cyclimb import io
from cyclimb.model.params import Options


def claimed_crossings(claims: pd.DataFrame) -> dict[str, float]:
    """Joint -> crank speed [rpm] at which section 4.5 says it crosses the ankle.

    Read from the claims ledger: the ``crossing_cadence`` claims of section 4.5 with one
    joint, target from their criterion (``cadence_rpm within 5 of 50``): C4.5-02, C4.5-03.
    """
    from cyclimb.evidence.claims import parse_arguments, parse_criterion

    out = {}
    for row in claims.itertuples():
        if row.check != "crossing_cadence" or not row.section.startswith("4.5"):
            continue
        joint = parse_arguments(row.arguments).get("joint")
        if isinstance(joint, list):
            continue  # "knee,hip": the optimum claim (C4.5-06), not one crossing
        for clause in parse_criterion(row.criterion).primary:
            if clause.op == "within" and clause.name == "cadence_rpm":
                out.setdefault(joint, clause.number)
    return out


def headline_saddle(model: str, averages: pd.DataFrame, reach: pd.DataFrame,
                    preferred: float) -> float:
    """The saddle height [%] the headline figure shows for ``model``: ``preferred`` (the
    pipeline's figure default, 100 % per Figs 4.69-4.71) where the model's default options
    reach it, else the highest swept height they reach."""
    ok = averages[averages["reachable"].astype(bool)]
    heights = sorted(set(ok["saddle_pct"]))
    if not heights:
        raise ValueError(f"model={model}: no swept saddle height is reachable")
    return preferred if preferred in heights else heights[-1]


def computed_saddle(rows: pd.DataFrame, thesis_pct: float) -> float:
    """The saddle height [%] ``rows`` were computed at: ``saddle_computed_pct`` (one value)
    where the sweep substituted the nearest reachable height, else ``thesis_pct``."""
    if "saddle_computed_pct" not in rows or rows.empty:
        return thesis_pct
    values = sorted(set(rows["saddle_computed_pct"].astype(float)))
    if len(values) != 1:
        raise ValueError(f"saddle_pct={thesis_pct:g}: rows computed at {values}, expected one "
                         "height")
    return values[0]


def run(args) -> None:
    """The report's headline figure (Fig 4.36, every model) and the linkage diagram."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cyclimb.figures import report_figures
    from cyclimb.figures.style import FULL_WIDTH_IN, save_figure
    from cyclimb.model import reach
    from cyclimb.model.pose import POINTS, pose

    plt.style.use("cyclimb.figures.paper")
    claimed = claimed_crossings(pd.read_csv(args.claims, dtype=str, keep_default_na=False))
    reach_table = pd.read_csv(args.reach)
    rows, saddle, computed, conditions = {}, {}, {}, []
    for path in args.averages:
        df = pd.read_csv(path)
        model = str(df["model"].iloc[0])
        base = df[np.isclose(df["accel_m_s2"], 0.0) & np.isclose(df["friction_coeff"], 0.0)]
        saddle[model] = headline_saddle(model, base, reach_table, args.saddle)
        rows[model] = base[np.isclose(base["saddle_pct"], saddle[model])]
        computed[model] = computed_saddle(rows[model], saddle[model])
        conditions += [{"model": model, "saddle_pct": saddle[model],
                        "saddle_computed_pct": computed[model], "accel_m_s2": 0.0,
                        "joint": j, "claimed_rpm": r} for j, r in claimed.items()]
    fig, axes = plt.subplots(1, len(rows), figsize=(FULL_WIDTH_IN, 2.8), sharey=True,
                             layout="constrained")
    report_figures.plot_headline(np.atleast_1d(axes), rows, claimed=claimed, saddle=saddle,
                                 computed=computed)
    out = args.out_dir
    save_figure(fig, "headline_fig4_36", out, registered=False, formats=args.formats)
    plt.close(fig)
    io.write_csv(pd.DataFrame(conditions), args.conditions)

    opts = Options().resolve("consistent")
    leg = pose(args.diagram_angle, saddle_pct=args.diagram_saddle, model="consistent",
               options=opts)
    if np.isnan(leg.l_y):
        raise reach.SaddleHeightUnreachable(
            f"--diagram-saddle {args.diagram_saddle:g} %: no hip height has this saddle height "
            f"under saddle_definition='{opts.saddle_definition}'")
    pts = pd.DataFrame(leg.points[0], index=list(POINTS), columns=["x_m", "y_m"]).astype(float)
    angles = {"q1": args.diagram_angle, "phi_f": float(np.degrees(leg.phi_f[0])),
              "q2_reference": 90.0 if opts.foot_reference == "vertical" else 0.0,
              "theta1": float(np.degrees(leg.theta1[0])),
              "theta2": float(np.degrees(leg.theta2[0]))}
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    report_figures.plot_linkage_diagram(ax, pts, angles_deg=angles)
    save_figure(fig, "linkage_diagram", out, registered=False, formats=args.formats)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m cyclimb.app.report_figures",
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--claims", required=True)
    p.add_argument("--reach", required=True)
    p.add_argument("--saddle", type=float, required=True, help="preferred saddle height [%%]")
    p.add_argument("--diagram-angle", type=float, required=True, help="crank angle [deg]")
    p.add_argument("--diagram-saddle", type=float, required=True, help="saddle height [%%]")
    p.add_argument("--out-dir", required=True, help="folder for the figure files")
    p.add_argument("--formats", type=lambda s: s.split(","), default=["png"],
                   help="comma-separated file formats (png, pdf, svg; default png)")
    p.add_argument("--conditions", required=True, help="CSV: what the headline shows")
    p.add_argument("averages", nargs="+")
    run(p.parse_args(argv))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
