"""Do the subjects' ratings order the saddle heights as the model's joint moments do?

Compares, per joint, the order of the subjects' median ratings at 95, 75 and 40 % (thesis
Tables 3.1-3.6, section 4.10) with the order of the model's mean |M| at the same heights
(``results/stats/model_averages.csv``). Ratings are ordinal (see
:mod:`cyclimb.evidence.stats`); a higher rating is read as a worse experience.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, fields

import numpy as np
import pandas as pd

from cyclimb.evidence.subject_data import SWEPT_RANGE_PCT
from cyclimb.evidence.tidy import TidyResult


@dataclass(frozen=True)
class AgreementResult(TidyResult):
    """Ordering agreement between subjects' medians and model moments, shape (n_rows,).

    ``agrees`` is True/False, or None where it cannot be computed or subjects tie.
    """

    model: np.ndarray
    saddle_definition: np.ndarray
    joint: np.ndarray
    comparison: np.ndarray
    status: np.ndarray
    subject_order: np.ndarray
    model_order: np.ndarray
    agrees: np.ndarray
    reason: np.ndarray


def _order(values: dict[float, float]) -> str:
    """'40% > 95% > 75%' (descending, '=' for ties)."""
    items = sorted(values.items(), key=lambda kv: -kv[1])
    out = f"{items[0][0]:g}%"
    for (_, v0), (p1, v1) in itertools.pairwise(items):
        out += f" {'=' if np.isclose(v0, v1) else '>'} {p1:g}%"
    return out


MODEL_COLUMNS = ("model", "saddle_definition", "saddle_pct", "joint", "mean_abs_moment_Nm",
                 "reachable")


def ordering_agreement(responses: pd.DataFrame, model_averages: pd.DataFrame, *,
                       relabel: dict[float, float] | None = None) -> AgreementResult:
    """Compare orderings of saddle heights by subjects' median rating and by model moment.

    Parameters
    ----------
    responses : DataFrame
        Output of :func:`load_responses`.
    model_averages : DataFrame
        Columns ``model, saddle_definition, saddle_pct, joint, mean_abs_moment_Nm,
        reachable`` (bool): the model's average absolute joint moment per saddle height.
    relabel : dict, optional
        Map a response saddle_pct to the model's, e.g. ``{95: 90}`` to follow
        section 4.10 instead of the table headings.

    Notes
    -----
    For knee and hip, per (model, saddle definition): one row over all three
    heights and one per pair. A higher median rating is read as worse (section
    4.10, line 1505) and is expected to go with a larger mean |moment|. A row
    "cannot be computed" if a height is absent from the model table or
    unreachable (40 % lies below the swept 72-100 %, Table 4.1, and the text
    says the seat cannot be lower than 72 %, line 1306).
    """
    missing = [c for c in MODEL_COLUMNS if c not in model_averages.columns]
    if missing:
        raise ValueError(f"model_averages lacks column(s) {missing}")
    relabel = relabel or {}
    pct = responses["saddle_pct"].map(lambda p: float(relabel.get(p, p)))
    med = responses.assign(saddle_pct=pct).groupby(["joint", "saddle_pct"])["response"].median()
    rows = []
    for (model, sdef), grp in model_averages.groupby(["model", "saddle_definition"], sort=True):
        for joint in ("knee", "hip"):
            subj = med.loc[joint].to_dict()
            g = grp[grp["joint"] == joint]
            mod, why = {}, {}
            for p in subj:
                hit = g[np.isclose(g["saddle_pct"].astype(float), p)]
                if hit.empty:
                    why[p] = f"{p:g}% missing from model table"
                elif not bool(hit["reachable"].iloc[0]):
                    why[p] = f"{p:g}% unreachable in model"
                else:
                    mod[p] = float(hit["mean_abs_moment_Nm"].iloc[0])
            below = [p for p in subj if p < SWEPT_RANGE_PCT[0]]
            note = (f"; {', '.join(f'{p:g}%' for p in below)} is below the thesis's swept "
                    f"72-100 % (Table 4.1)") if below else ""
            heights = sorted(subj, reverse=True)
            for comp in [tuple(heights), *itertools.combinations(heights, 2)]:
                label = "all heights" if len(comp) > 2 else f"{comp[0]:g}% vs {comp[1]:g}%"
                lack = [why[p] for p in comp if p in why]
                s_ord = _order({p: subj[p] for p in comp})
                if lack:
                    rows.append((model, sdef, joint, label, "cannot be computed", s_ord, "",
                                 None, "; ".join(lack) + note))
                    continue
                m_ord = _order({p: mod[p] for p in comp})
                pairs = list(itertools.combinations(comp, 2))
                s_sign = [np.sign(subj[a] - subj[b]) for a, b in pairs]
                m_sign = [np.sign(mod[a] - mod[b]) for a, b in pairs]
                tie = any(s == 0 for s in s_sign)
                agrees = None if tie else bool(s_sign == m_sign)
                rows.append((model, sdef, joint, label, "computed", s_ord, m_ord, agrees,
                             "subjects' medians tie" if tie else ""))
    cols = list(zip(*rows, strict=True)) if rows else [()] * len(fields(AgreementResult))
    return AgreementResult(*(np.asarray(c, dtype=object) for c in cols))
