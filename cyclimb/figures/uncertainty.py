"""Figures of the uncertainty and sensitivity analysis (fig7_01-fig7_04; not thesis figures).

Their ids and captions are registered in ``data/figures.csv`` (notebook ``uncertainty``);
the notebook saves them with :func:`cyclimb.figures.save_figure` like every other figure.
The ``plot_*`` functions draw on one axes; :func:`claim_probability_figure`,
:func:`distributions_figure`, :func:`sobol_figure` and :func:`saddle_optima_figure` lay
out the whole figures and return them. :func:`load_tables` reads the tables they draw.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .style import COLUMN_WIDTH_IN, FULL_WIDTH_IN, legend_outside, model_name

#: Uncertain inputs (``data/uncertainty_inputs.csv`` names) in words, with units.
INPUT_LABEL = {
    "H": "rider height [m]", "M_R": "rider mass [kg]",
    "mass_fraction_foot": "foot mass fraction", "mass_fraction_shank": "shank mass fraction",
    "mass_fraction_thigh": "thigh mass fraction",
    "com_fraction_foot": "foot centre of mass", "com_fraction_shank": "shank centre of mass",
    "com_fraction_thigh": "thigh centre of mass",
    "gyration_fraction_foot": "foot radius of gyration",
    "gyration_fraction_shank": "shank radius of gyration",
    "gyration_fraction_thigh": "thigh radius of gyration",
    "mu": "coefficient of friction", "l_x": "hip offset [m]", "F_R": "pedal force [N]",
    "cadence_saddle_pct": "saddle height [%]", "foot_reference": "foot-angle reference",
    "saddle_definition": "saddle-height definition", "pedal_load": "horizontal pedal load",
    "travel_direction": "direction of travel", "knee_branch": "knee branch",
    "com_location": "centre-of-mass reading", "quadratic_constant": "constant of eq. 3.44",
}
#: Outputs of the uncertainty study in words (Figure 7.3 panel titles).
OUTPUT_LABEL = {
    "knee_mean_abs_Nm_ref": "average |knee moment|", "hip_mean_abs_Nm_ref":
    "average |hip moment|", "knee_minus_ankle_Nm_ref": "knee minus ankle average",
    "hip_minus_ankle_Nm_ref": "hip minus ankle average",
}


def words(name: str, table: dict | None = None) -> str:
    """``name`` from ``table``, else with its underscores read as spaces."""
    return (table or {}).get(name, name.replace("_", " "))


def plot_claim_probabilities(ax, claims: pd.DataFrame):
    """Horizontal bars of ``probability`` per claim and model with the exact interval."""
    models = list(dict.fromkeys(claims["model"]))
    names = list(dict.fromkeys(claims["claim"]))
    h = 0.8 / len(models)
    for k, m in enumerate(models):
        t = claims[claims["model"] == m].set_index("claim").loc[names]
        y = np.arange(len(names)) + (k - (len(models) - 1) / 2) * h
        p = t["probability"].to_numpy(float)
        err = np.vstack([p - t["ci_low"].to_numpy(float), t["ci_high"].to_numpy(float) - p])
        bars = ax.barh(y, np.nan_to_num(p), height=h, xerr=np.nan_to_num(err),
                       label=model_name(m), capsize=1.5)
        # each bar's value at its end, so that a probability of 0 reads "0", not nothing
        color = bars.patches[0].get_facecolor() if bars.patches else "k"
        high = t["ci_high"].to_numpy(float)
        for yi, pi, hi in zip(y, p, high, strict=True):
            if np.isnan(pi):
                ax.text(0.015, yi, "undefined", va="center", ha="left", fontsize=5.5)
                continue
            ax.plot([pi], [yi], marker="|", ms=5, mew=1.2, color=color, clip_on=False)
            if hi < 0.88:  # beside the interval's end
                ax.text(hi + 0.015, yi, f"{pi:.2g}", va="center", ha="left", fontsize=5.5)
            else:  # inside the bar's end
                ax.text(pi - 0.03, yi, f"{pi:.2g}", va="center", ha="right", fontsize=5.5,
                        color="white")
    ax.set_yticks(np.arange(len(names)), [words(n) for n in names], fontsize=6)
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("Probability that the claim holds")
    legend_outside(ax, fontsize=6)
    return ax


def plot_distribution(ax, values, *, reference=None, label="", bins=40):
    """Histogram (density) of the finite ``values`` with a vertical line at ``reference``."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    ax.hist(v, bins=bins, density=True, histtype="step", label=f"{label} (n = {v.size})")
    if reference is not None:
        ax.axvline(reference, ls="--", lw=0.8, color="k")
    return ax


#: A total-order index whose interval stays below this is shown in one "others" bar.
NEGLIGIBLE_ST = 0.02


def plot_sobol(ax, table: pd.DataFrame, *, output: str):
    """Total (ST) and first-order (S1) indices of one output with their intervals.

    Inputs are ordered by ST, largest first; those whose ST interval stays below
    `NEGLIGIBLE_ST` share one bar at the largest of their values ("n others"), so the
    inputs that matter are labelled large enough to read (every index is in the table)."""
    t = table[table["output"] == output].sort_values("ST", ascending=False, kind="stable")
    small = (t["ST"] + t["ST_conf"].abs()) < NEGLIGIBLE_ST
    shown, rest = t[~small], t[small]
    labels = [words(i, INPUT_LABEL) for i in shown["input"]]
    if len(rest):
        rest_row = pd.DataFrame([{"ST": rest["ST"].max(), "ST_conf": 0.0,
                                  "S1": rest["S1"].max(), "S1_conf": 0.0}])
        shown = pd.concat([shown, rest_row], ignore_index=True)
        labels.append(f"{len(rest)} others (each < {NEGLIGIBLE_ST:g})")
    t = shown
    x = np.arange(len(t))
    ax.bar(x - 0.2, t["ST"], width=0.4, yerr=t["ST_conf"], label="total order (ST)", capsize=1.5)
    ax.bar(x + 0.2, t["S1"], width=0.4, yerr=t["S1_conf"], label="first order (S1)", capsize=1.5)
    ax.set_xticks(x, labels, rotation=35, ha="right", rotation_mode="anchor", fontsize=6.5)
    ax.set_ylim(-0.1, 1.1)
    ax.set_ylabel("Sobol index")
    ax.set_title(words(output, OUTPUT_LABEL), fontsize=7)
    return ax


def plot_saddle_optima(ax, arr, *, saddle_pct, label=""):
    """Fraction of samples whose knee average is least / greatest at each saddle height."""
    s = np.asarray(saddle_pct, float)
    for name, off, kind in (("knee_argmin_saddle_pct", -0.8, "least"),
                            ("knee_argmax_saddle_pct", 0.8, "greatest")):
        v = np.asarray(arr[name], float)
        frac = [(v == x).sum() / v.size for x in s]
        ax.bar(s + off, frac, width=1.6, label=f"{kind} knee average")
    ax.set_xticks(s)
    ax.set_xlabel("Saddle height [% of lower-limb length]")
    ax.set_ylabel("Fraction of samples")
    legend_outside(ax, title=model_name(label) if label else None, fontsize=6,
                   title_fontsize=6)
    return ax


def load_tables(uq_dir, models: Sequence[str]) -> dict:
    """The uncertainty study's tables for ``models``, as the pipeline wrote them.

    ``uq_dir`` (``results/uncertainty``) holds ``<model>/claims.csv``,
    ``distributions.csv``, ``sobol.csv`` and ``samples.npy`` (rules uq_merge, uq_sobol)
    and ``excluded.csv``, ``nominal.csv`` (rule uq_reference). Returns the three tables
    of all models concatenated (``claims``, ``distributions``, ``sobol``), ``samples``
    (model to structured array), and ``excluded`` and ``nominal`` (rows of ``models``).
    """
    d = Path(uq_dir)
    tables = {name: pd.concat([pd.read_csv(d / m / f"{name}.csv") for m in models])
              for name in ("claims", "distributions", "sobol")}
    tables["samples"] = {m: np.load(d / m / "samples.npy") for m in models}
    for name in ("excluded", "nominal"):
        t = pd.read_csv(d / f"{name}.csv")
        tables[name] = t[t["model"].isin(models)].reset_index(drop=True)
    return tables


#: Outputs on which the claims hinge: the signed gaps at the claimed crossing speed and the
#: claim indicators.
HINGE_OUTPUTS = ("knee_minus_ankle_at_claim_Nm_ref", "hip_minus_ankle_at_claim_Nm_ref",
                 "knee_crosses_near_claim_ref", "hip_crosses_near_claim_ref")


def hinge_table(sobol: pd.DataFrame) -> pd.DataFrame:
    """Per model and hinge output (`HINGE_OUTPUTS`), the input of largest total-order index.

    Columns ``constant, mean, min, max, input, ST``; an output that never varies
    (``constant``) has all indices 0, and its ``mean`` is the share of runs where the claim
    holds.
    """
    hinge = [o for o in HINGE_OUTPUTS if o in set(sobol["output"])]
    top = sobol[sobol["output"].isin(hinge)].sort_values("ST", ascending=False, kind="stable")
    return top.groupby(["model", "output"]).first()[["constant", "mean", "min", "max", "input",
                                                     "ST"]]


def claim_probability_figure(claims: pd.DataFrame) -> Figure:
    """Figure 7.1: probability that each claim holds, per model (`plot_claim_probabilities`)."""
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.8))
    plot_claim_probabilities(ax, claims)
    return fig


def distributions_figure(samples: dict, nominal: pd.DataFrame) -> Figure:
    """Figure 7.2: knee and hip averages at the reference condition over the inputs.

    One histogram per model of ``samples`` (model to structured array, fields
    ``knee_mean_abs_Nm_ref`` and ``hip_mean_abs_Nm_ref``) in each of two panels; dashed:
    the Table 4.1 rider under the model's defaults (``nominal``, one row per model with
    ``knee_mean_abs_Nm`` and ``hip_mean_abs_Nm`` [N m]).
    """
    fig, axes = plt.subplots(1, 2, figsize=(FULL_WIDTH_IN, 2.4), sharey=True,
                             layout="constrained")
    ref = nominal.set_index("model")
    for ax, joint in zip(axes, ("knee", "hip"), strict=True):
        for m, arr in samples.items():
            plot_distribution(ax, arr[f"{joint}_mean_abs_Nm_ref"],
                              reference=float(ref.loc[m, f"{joint}_mean_abs_Nm"]),
                              label=model_name(m))
        ax.set_xlabel(f"Average |{joint} moment| [N m]")
    axes[0].set_ylabel("Density")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside right upper", fontsize=6,
               title="dashed: Table 4.1 rider", title_fontsize=6)
    return fig


#: The outputs of Figure 7.3, one panel column each.
SOBOL_OUTPUTS = ("knee_mean_abs_Nm_ref", "hip_mean_abs_Nm_ref", "knee_minus_ankle_Nm_ref")


def sobol_figure(sobol: pd.DataFrame, models: Sequence[str]) -> Figure:
    """Figure 7.3: total- and first-order Sobol indices (`plot_sobol`), one row of panels
    per model and one column per output of `SOBOL_OUTPUTS`."""
    fig, axes = plt.subplots(len(models), len(SOBOL_OUTPUTS), squeeze=False, sharey=True,
                             figsize=(FULL_WIDTH_IN, 3.0 * len(models)), layout="constrained")
    for i, m in enumerate(models):
        for j, output in enumerate(SOBOL_OUTPUTS):
            ax = plot_sobol(axes[i, j], sobol[sobol["model"] == m], output=output)
            ax.set_title(f"{model_name(m)}: {ax.get_title()}", fontsize=7)
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=2,
               fontsize=6)
    return fig


def saddle_optima_figure(samples: dict, saddle_pct) -> Figure:
    """Figure 7.4: saddle height of the least and greatest knee average, one panel per
    model of ``samples`` (`plot_saddle_optima`; ``saddle_pct``: the heights [%])."""
    fig, axes = plt.subplots(1, len(samples), squeeze=False, layout="constrained",
                             figsize=(FULL_WIDTH_IN, 2.2))
    for ax, (m, arr) in zip(axes[0], samples.items(), strict=True):
        plot_saddle_optima(ax, arr, saddle_pct=saddle_pct, label=m)
    return fig
