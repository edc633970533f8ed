"""The report's own figures: the ``report_figures`` step (rule ``report_figures``,
``workflow/rules/report.smk``, run by ``python -m cyclimb.app.pipeline``) draws, with
:mod:`cyclimb.figures.report_figures`,

- ``headline_fig4_36``: Fig 4.36 (average |M| against crank speed) under every model, at
  the saddle height each reaches (`headline_saddle`), with the crank speeds at which
  section 4.5 says the knee and the hip cross the ankle marked (`claimed_crossings`);
  what it shows is written to the ``conditions`` output for the report's caption: the thesis
  height (``saddle_pct``) and the height the curves were computed at
  (``saddle_computed_pct``, the nearest reachable one where the thesis height cannot
  close the linkage);
- ``linkage_diagram``: the linkage of section 3.1 at one crank angle (eq. 3.17,
  consistent model, Table 4.1 rider), with the symbols of Fig 3.4.

A module of its own, so that adding a report figure does not make the sweep steps (whose
code inputs are their modules' imports) rerun.
"""

from __future__ import annotations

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


def report_figures(settings, inputs, outputs) -> None:
    """The report's headline figure (Fig 4.36, every model; inputs ``averages``, one table per
    model, ``reach`` and ``claims``) at the preferred height ``saddle_pct`` [%], and the
    linkage diagram at crank angle ``diagram_crank_angle_deg`` [deg] and saddle height
    ``diagram_saddle_pct`` [%], as ``formats`` files beside the ``figs`` outputs."""
    import os

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cyclimb.figures import report_figures
    from cyclimb.figures.style import FULL_WIDTH_IN, save_figure
    from cyclimb.model import reach
    from cyclimb.model.pose import POINTS, pose

    preferred = float(settings["saddle_pct"])
    angle = float(settings["diagram_crank_angle_deg"])
    diagram_saddle = float(settings["diagram_saddle_pct"])
    formats = list(settings["formats"])
    out = os.path.dirname(outputs["figs"][0])
    plt.style.use("cyclimb.figures.paper")
    claimed = claimed_crossings(pd.read_csv(inputs["claims"], dtype=str, keep_default_na=False))
    reach_table = pd.read_csv(inputs["reach"])
    rows, saddle, computed, conditions = {}, {}, {}, []
    for path in inputs["averages"]:
        df = pd.read_csv(path)
        model = str(df["model"].iloc[0])
        base = df[np.isclose(df["accel_m_s2"], 0.0) & np.isclose(df["friction_coeff"], 0.0)]
        saddle[model] = headline_saddle(model, base, reach_table, preferred)
        rows[model] = base[np.isclose(base["saddle_pct"], saddle[model])]
        computed[model] = computed_saddle(rows[model], saddle[model])
        conditions += [{"model": model, "saddle_pct": saddle[model],
                        "saddle_computed_pct": computed[model], "accel_m_s2": 0.0,
                        "joint": j, "claimed_rpm": r} for j, r in claimed.items()]
    fig, axes = plt.subplots(1, len(rows), figsize=(FULL_WIDTH_IN, 2.8), sharey=True,
                             layout="constrained")
    report_figures.plot_headline(np.atleast_1d(axes), rows, claimed=claimed, saddle=saddle,
                                 computed=computed)
    save_figure(fig, "headline_fig4_36", out, registered=False, formats=formats)
    plt.close(fig)
    io.write_csv(pd.DataFrame(conditions), outputs["conditions"])

    opts = Options().resolve("consistent")
    leg = pose(angle, saddle_pct=diagram_saddle, model="consistent", options=opts)
    if np.isnan(leg.l_y):
        raise reach.SaddleHeightUnreachable(
            f"diagram_saddle_pct={diagram_saddle:g} %: no hip height has this saddle height "
            f"under saddle_definition='{opts.saddle_definition}'")
    pts = pd.DataFrame(leg.points[0], index=list(POINTS), columns=["x_m", "y_m"]).astype(float)
    angles = {"q1": angle, "phi_f": float(np.degrees(leg.phi_f[0])),
              "q2_reference": 90.0 if opts.foot_reference == "vertical" else 0.0,
              "theta1": float(np.degrees(leg.theta1[0])),
              "theta2": float(np.degrees(leg.theta2[0]))}
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    report_figures.plot_linkage_diagram(ax, pts, angles_deg=angles)
    save_figure(fig, "linkage_diagram", out, registered=False, formats=formats)
    plt.close(fig)
