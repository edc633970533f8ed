"""The verdict tables of model validation (thesis section 4.10) and its status table.

:func:`published_tables` judges the model's values for ``data/published_values.csv``
(:mod:`cyclimb.evidence.published`): every value under every load, reading and power, the
one primary verdict per verdict unit that ``data/validation_protocol.csv`` declared before
computing, and every other load and reading beside it. :func:`status_table` gathers one
row per check of the validation (``check, status, reason``): the published values, the
comparison with digitised reference curves, the constant-power check and the
measured-load checks.

Tables in, tables out: nothing here solves the model or reads a file.
"""

from __future__ import annotations

import pandas as pd

from . import published

STATUS_COLUMNS = ["check", "status", "reason"]

#: The constant-power check of section 4.5 against Redfield & Hull (1986).
CONSTANT_POWER_CHECK = (
    "constant_power", "ok", "Redfield R, Hull ML (1986): hip and knee average moments "
    "minimum near 105 rpm at constant power (data/published_values.csv)")
#: The printed model has no measured-load mode.
MEASURED_SKIPPED = (
    "measured_loads", "skipped", "measured-load mode drives the consistent model only; the "
    "printed equations fix the pedal load (eqs 3.94, 3.96, 3.104)")


def published_tables(values: pd.DataFrame, model_values: pd.DataFrame,
                     protocol: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """The published values beside the model, judged.

    Parameters
    ----------
    values : DataFrame
        ``data/published_values.csv`` (:func:`~cyclimb.evidence.published.load_published`).
    model_values : DataFrame
        The model's values per published value, load, reading and power
        (``published_model_values.csv`` of the published study).
    protocol : DataFrame
        The declared primary comparison per value
        (:func:`~cyclimb.evidence.published.load_protocol`).

    Returns
    -------
    dict of str to DataFrame
        ``published_values`` (every comparison, :func:`~cyclimb.evidence.published.compare`),
        ``published_summary`` (one primary verdict per verdict unit,
        :func:`~cyclimb.evidence.published.primary`) and ``published_sensitivity``
        (:func:`~cyclimb.evidence.published.sensitivity`).
    """
    compared = published.compare(values, model_values)
    return {"published_values": compared,
            "published_summary": published.primary(compared, protocol),
            "published_sensitivity": published.sensitivity(compared, protocol)}


def published_check(summary: pd.DataFrame) -> tuple[str, str, str]:
    """The status row of the published values: verdict counts per comparison kind.

    e.g. ``("published_values", "ok", "primary comparison, same quantity: 3 reproduces,
    ...; analogues: ...")``, counted by :func:`~cyclimb.evidence.published.headline_counts`.
    """
    same, analogue = (published.headline_counts(summary, k) for k in published.COMPARISON_KINDS)
    return ("published_values", "ok", "primary comparison, same quantity: "
            + ", ".join(f"{n} {w}" for w, n in same.items()) + "; analogues: "
            + ", ".join(f"{n} {w}" for w, n in analogue.items()))


def reference_check(comparison: pd.DataFrame) -> tuple[str, str, str]:
    """The status row of the reference comparison: ``ok`` when at least one digitised
    curve was compared, else ``pending``."""
    n_ok = int((comparison["status"] == "ok").sum())
    return ("reference_comparison", "ok" if n_ok else "pending",
            f"{n_ok} of {len(comparison)} references compared; no digitised curve for the rest")


def status_table(summary: pd.DataFrame, comparison: pd.DataFrame,
                 measured_status: pd.DataFrame | None) -> pd.DataFrame:
    """One row per check of the validation, in the order the notebook explains them.

    Parameters
    ----------
    summary : DataFrame
        ``published_summary`` of :func:`published_tables`.
    comparison : DataFrame
        The reference comparison (``reference_comparison.csv``), with a ``status`` column.
    measured_status : DataFrame or None
        ``measured_status.csv`` of the measured-load study (consistent model); None for a
        model without measured loads, which gives one ``skipped`` row.

    Returns
    -------
    DataFrame
        Columns ``check, status, reason``.
    """
    rows = [published_check(summary), reference_check(comparison), CONSTANT_POWER_CHECK]
    if measured_status is None:
        rows.append(MEASURED_SKIPPED)
    else:
        rows += list(measured_status[STATUS_COLUMNS].itertuples(index=False, name=None))
    return pd.DataFrame(rows, columns=STATUS_COLUMNS)
