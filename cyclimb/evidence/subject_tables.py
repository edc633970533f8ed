"""The statistics of the subject responses (thesis Tables 3.1-3.6, section 4.10), as tables.

:func:`subject_tables` runs every analysis of :mod:`cyclimb.evidence.stats`,
:mod:`cyclimb.evidence.stats_ordinal` and :mod:`cyclimb.evidence.model_agreement` on the
validated responses and returns one tidy table per analysis, named after its file in
``results/stats/``; :data:`TABLES` lists them in that order, and :func:`read_tables`
reads them back. The rating scale is never
defined in the thesis, so every analysis treats it as ordinal.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from . import model_agreement, stats, stats_ordinal

#: The tables of :func:`subject_tables`, in order (``ordering_agreement`` only when the
#: model's averages are given).
TABLES = ("summary_row_check", "descriptives_by_table", "descriptives_by_saddle", "friedman",
          "pairwise_wilcoxon", "ordinal_fit", "po_check", "group_permutation",
          "power_knee_95_vs_75", "ordering_agreement")


def subject_tables(responses: pd.DataFrame, printed: pd.DataFrame,
                   model_averages: pd.DataFrame | None = None, *,
                   n_boot: int = 999) -> tuple[dict, str]:
    """Every statistic of the subject responses, one table each, and the limitations text.

    Parameters
    ----------
    responses : DataFrame
        Validated responses (:func:`cyclimb.evidence.subject_data.load_responses`).
    printed : DataFrame
        The printed "mean ± SD" rows (``data/table_summary_rows.csv``, read as strings).
    model_averages : DataFrame, optional
        The model's mean absolute moment per saddle height (``model_averages.csv``); None
        leaves out ``ordering_agreement``.
    n_boot : int, optional
        Subject-bootstrap resamples of the Firth odds ratios' intervals
        (:func:`~cyclimb.evidence.stats_ordinal.fit_proportional_odds`).

    Returns
    -------
    tables : dict of str to DataFrame
        Named as in `TABLES`: the recomputed summary rows
        (:func:`~cyclimb.evidence.stats.check_summary_rows`), descriptives by table and by
        saddle height, Friedman and pairwise Wilcoxon (Holm) tests, the proportional-odds
        fit and its check, the athletic vs non-athletic permutation test, the power of
        knee 95 % vs 75 % and the ordering agreement with the model.
    limitations : str
        :func:`~cyclimb.evidence.stats_ordinal.limitations_statement` of the
        proportional-odds check.
    """
    fit = stats_ordinal.fit_proportional_odds(responses, n_boot=n_boot)
    po = stats_ordinal.check_proportional_odds(responses, fit)
    tables = {
        "summary_row_check": stats.check_summary_rows(responses, printed),
        "descriptives_by_table": stats.describe(responses, by="table"),
        "descriptives_by_saddle": stats.describe(responses, by="saddle_pct"),
        "friedman": stats.friedman_by_joint(responses),
        "pairwise_wilcoxon": stats.pairwise_wilcoxon(responses),
        "ordinal_fit": fit,
        "po_check": po,
        "group_permutation": stats_ordinal.group_permutation_test(responses),
        "power_knee_95_vs_75": stats_ordinal.power_knee_95_vs_75(responses, fit),
    }
    if model_averages is not None:
        tables["ordering_agreement"] = model_agreement.ordering_agreement(responses,
                                                                          model_averages)
    return ({name: result.to_frame() for name, result in tables.items()},
            stats_ordinal.limitations_statement(po.verdict))


def read_tables(stats_dir) -> dict:
    """The tables of :func:`subject_tables` as the pipeline wrote them to ``stats_dir``.

    Returns a dict named as in `TABLES` (``ordering_agreement`` only where its file
    exists) plus ``limitations`` (the text of ``limitations.txt``, without its final
    newline).

    Raises
    ------
    FileNotFoundError
        A table other than ``ordering_agreement`` is missing (naming it).
    """
    d = Path(stats_dir)
    tables = {}
    for name in TABLES:
        path = d / f"{name}.csv"
        if name == "ordering_agreement" and not path.is_file():
            continue
        if not path.is_file():
            raise FileNotFoundError(f"{path}: not written; run snakemake (rule subject_tables)")
        tables[name] = pd.read_csv(path)
    tables["limitations"] = (d / "limitations.txt").read_text(encoding="utf-8").rstrip("\n")
    return tables
