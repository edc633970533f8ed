"""Each claim's verdict of record: one row per claim and model, under its default reading.

``results/claims/claims_results.csv`` (:func:`cyclimb.evidence.claims.evaluate`) has one
row per claim x model x reading: each model's default options and every other reading of
them, and for the claims about the crank-speed figures each saddle height tried (the
first is the default). The row marked ``default_reading`` is the verdict of record
(:func:`claim_verdicts`); the other readings whose verdict differs from it are listed
apart (:func:`differing_readings`), so a reader sees where a reading changes the verdict.
The claims step writes both (``results/claims/verdicts.csv`` and
``differing_readings.csv``, :func:`verdict_tables`); the report reads them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from cyclimb.evidence.claim_values import substitution_pairs

#: Columns of :func:`claim_verdicts`.
VERDICT_COLUMNS = ("claim_id", "model", "verdict", "value", "substitution",
                   "saddle_thesis_pct", "saddle_computed_pct", "n_other_readings")
#: Columns of :func:`differing_readings`.
DIFFERING_COLUMNS = ("claim_id", "model", "verdict", "options", "figure_saddle_pct")


def _is_default(results: pd.DataFrame) -> pd.Series:
    return results["default_reading"].astype(str).str.lower() == "true"


def _groups(results: pd.DataFrame):
    """(claim, model) -> its rows, with the row of record first: the default reading, or
    the first row where no row is marked."""
    default = _is_default(results)
    for key, g in results.groupby(["claim_id", "model"], sort=False):
        pick = g.index[default[g.index]]
        first = pick[0] if len(pick) else g.index[0]
        yield key, g.loc[first], g.drop(index=first)


def claim_verdicts(results: pd.DataFrame) -> pd.DataFrame:
    """One row per claim and model: the verdict and value of its default reading.

    Columns `VERDICT_COLUMNS`: ``substitution`` as the results write it, and its first
    thesis saddle height and the height computed instead [%] (``saddle_thesis_pct``,
    ``saddle_computed_pct``; NaN where the check read every height as stated);
    ``n_other_readings`` counts the claim's other rows for that model.
    """
    rows = []
    for (cid, model), row, rest in _groups(results):
        sub = row.get("substitution", "")
        sub = "" if pd.isna(sub) else str(sub)
        pairs = substitution_pairs(sub)
        thesis, computed = pairs[0] if pairs else (np.nan, np.nan)
        rows.append({"claim_id": cid, "model": model, "verdict": row["verdict"],
                     "value": row["value"], "substitution": sub,
                     "saddle_thesis_pct": thesis, "saddle_computed_pct": computed,
                     "n_other_readings": len(rest)})
    return pd.DataFrame(rows, columns=list(VERDICT_COLUMNS))


def differing_readings(results: pd.DataFrame) -> pd.DataFrame:
    """The other readings whose verdict differs from the default reading's: one row per
    claim, model and such reading, in the order of the results.

    Columns `DIFFERING_COLUMNS`: the reading's verdict, its options label and the saddle
    height of the crank-speed figures it was tried at [%] (NaN: the claim's stated
    conditions).
    """
    rows = []
    for (cid, model), row, rest in _groups(results):
        for r in rest[rest["verdict"] != row["verdict"]].itertuples():
            rows.append({"claim_id": cid, "model": model, "verdict": r.verdict,
                         "options": r.options,
                         "figure_saddle_pct": pd.to_numeric(r.figure_saddle_pct,
                                                            errors="coerce")})
    return pd.DataFrame(rows, columns=list(DIFFERING_COLUMNS))


def verdict_tables(results: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(:func:`claim_verdicts`, :func:`differing_readings`) of ``results``: the tables
    ``results/claims/verdicts.csv`` and ``results/claims/differing_readings.csv``."""
    return claim_verdicts(results), differing_readings(results)
