"""Per-subject responses across saddle heights (thesis Tables 3.1-3.6, section 4.10).

One panel per joint; each subject's ratings at the three saddle heights are
connected; athletic subjects (F, J) are drawn dashed with square markers.
The rating scale is undefined in the thesis (ordinal), so the y axis shows the
printed integers only. :func:`subject_responses_figure` lays out the three panels of
fig3_01 and returns the figure.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .style import FULL_WIDTH_IN

JOINTS = ("ankle", "knee", "hip")


def plot_subject_responses(axes, responses: pd.DataFrame, *, jitter: float = 0.035):
    """Draw one panel per joint of each subject's rating against saddle height.

    Parameters
    ----------
    axes : sequence of matplotlib Axes, length 3
        Panels for ankle, knee, hip (in that order).
    responses : DataFrame
        Validated responses (``cyclimb.evidence.stats.load_responses``).
    jitter : float, keyword-only
        Vertical offset between subjects [rating units], so tied lines stay
        visible; subjects are spread symmetrically about the true value.

    Returns
    -------
    axes
        The same axes.
    """
    subjects = sorted(responses["subject"].unique())
    offsets = dict(zip(subjects, jitter * (np.arange(len(subjects)) - (len(subjects) - 1) / 2),
                       strict=True))
    heights = sorted(responses["saddle_pct"].unique(), reverse=True)
    xpos = {h: i for i, h in enumerate(heights)}
    for ax, joint in zip(axes, JOINTS, strict=True):
        sub = responses[responses["joint"] == joint]
        for subj, g in sub.groupby("subject"):
            g = g.sort_values("saddle_pct", ascending=False)
            athletic = g["group"].iloc[0] == "athletic"
            ax.plot(g["saddle_pct"].map(xpos), g["response"] + offsets[subj],
                    ls="--" if athletic else "-", marker="s" if athletic else "o", ms=3, lw=0.8,
                    color="C3" if athletic else "0.4",
                    label="athletic" if athletic else "non-athletic")
        ax.set_xticks(range(len(heights)), [f"{h:g}" for h in heights])
        ax.set_title(joint.capitalize())
        ax.set_yticks(range(1, int(responses["response"].max()) + 1))
        ax.set_xlabel("Saddle height [%]")
    axes[0].set_ylabel("Rating (ordinal, scale undefined)")
    handles, labels = axes[-1].get_legend_handles_labels()
    uniq = dict(zip(labels, handles, strict=False))
    axes[-1].legend(uniq.values(), [f"{k} subject" for k in uniq], loc="upper left",
                    bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize="small",
                    title=f"{len(subjects)} subjects,\nmeasured data", title_fontsize="small")
    return axes


def subject_responses_figure(responses: pd.DataFrame) -> Figure:
    """fig3_01: each subject's rating at the three saddle heights, one panel per joint
    (:func:`plot_subject_responses`), sharing the rating axis."""
    fig, axes = plt.subplots(1, 3, figsize=(FULL_WIDTH_IN, 2.6), sharey=True,
                             layout="constrained")
    plot_subject_responses(axes, responses)
    return fig
