"""The subjects step: every statistic of the subject responses of Tables 3.1-3.6, one table
each (:mod:`cyclimb.evidence.subject_tables`; the notebook ``subjects`` shows them)."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from cyclimb import io


def subject_tables(settings: Mapping, inputs: Mapping, outputs: Mapping) -> None:
    """Every statistic of the subject responses (Tables 3.1-3.6), one table each.

    Parameters
    ----------
    settings : mapping
        ``bootstrap_resamples``: subject-bootstrap resamples of the Firth odds ratios'
        intervals (config ``subjects``; default 999).
    inputs : mapping
        ``responses`` and ``responses_sha256`` (checked before any use),
        ``summary_rows`` (``data/table_summary_rows.csv``) and, optionally,
        ``model_averages`` (the model's averages at the subjects' saddle heights).
    outputs : mapping
        One CSV path per table of :data:`cyclimb.evidence.subject_tables.TABLES`
        (``ordering_agreement`` only with ``model_averages``) and ``limitations`` (text).

    Notes
    -----
    Floats are written at full precision (the shortest text that reads back the same
    number), as these tables have always been.
    """
    from cyclimb.evidence import subject_tables as st
    from cyclimb.evidence.subject_data import load_responses

    responses = load_responses(inputs["responses"], sha256_path=inputs["responses_sha256"])
    averages = inputs.get("model_averages")
    tables, limitations = st.subject_tables(
        responses, pd.read_csv(inputs["summary_rows"], dtype=str),
        pd.read_csv(averages) if averages else None,
        n_boot=int(settings.get("bootstrap_resamples", 999)))
    for name, table in tables.items():
        io.write_csv(table, outputs[name], float_format=None)
    with io.atomic_path(outputs["limitations"], parents=True) as tmp:
        tmp.write_text(limitations + "\n", encoding="utf-8")
