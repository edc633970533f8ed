"""Figures of the uncertainty and sensitivity analysis (fig7_01-fig7_04; not thesis figures).

Their ids and captions are registered in ``data/figures.csv`` (notebook ``uncertainty``);
the notebook saves them with :func:`cyclimb.figures.save_figure` like every other figure.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .style import legend_outside, model_name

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
