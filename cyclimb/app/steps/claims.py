"""The claims step: every claim of chapters 4-5 judged against the sweep tables, per model and
reading (:mod:`cyclimb.evidence.claims`; the notebook ``claims`` shows the tables)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from cyclimb import io


def claim_tables(settings: Mapping, inputs: Mapping, outputs: Mapping) -> None:
    """The claims ledger judged against the sweep tables (:mod:`cyclimb.evidence.claims`).

    Parameters
    ----------
    settings : mapping
        ``models`` (list) and ``figure_saddle_pct``: the readings of the saddle height the
        crank-speed figures do not state [%], the verdict of record first.
    inputs : mapping
        ``ledger`` (``data/claims.csv``), ``responses`` and ``responses_sha256`` (checked
        before any use) and ``reach``: the sweep tables are read from its folder
        (:func:`cyclimb.evidence.claims.load_tables`).
    outputs : mapping
        ``results`` (one row per claim, model and reading), ``summary``, ``sensitivity``
        (reading sensitivity), ``diagnostic``, ``verdicts`` (the verdict of record per
        claim and model) and ``differing`` (the other readings whose verdict differs;
        :mod:`cyclimb.evidence.claim_verdicts`) (CSV paths).

    Raises
    ------
    ValueError
        A claim the ledger marks not diagnostic fails on the grid
        (:func:`cyclimb.evidence.claims.check_marks`); nothing is written.
    """
    from cyclimb.evidence import claim_verdicts, claims
    from cyclimb.evidence.subject_data import load_responses

    responses = load_responses(inputs["responses"], sha256_path=inputs["responses_sha256"])
    tables = claims.load_tables(Path(inputs["reach"]).parent, list(settings["models"]),
                                responses=responses)
    ledger = claims.load_claims(inputs["ledger"])
    readings = {"saddle_pct": tuple(float(p) for p in settings["figure_saddle_pct"])}
    results = claims.evaluate(ledger, tables, readings=readings)
    diagnostic = claims.diagnostic_table(results, ledger)
    claims.check_marks(diagnostic)
    io.write_csv(results, outputs["results"])
    io.write_csv(claims.summary(results), outputs["summary"])
    io.write_csv(claims.reading_sensitivity(results), outputs["sensitivity"])
    io.write_csv(diagnostic, outputs["diagnostic"])
    verdicts, differing = claim_verdicts.verdict_tables(results)
    io.write_csv(verdicts, outputs["verdicts"])
    io.write_csv(differing, outputs["differing"])
