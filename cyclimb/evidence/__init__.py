"""Layer 3, evidence: tables to verdicts.

The claims ledger and its checks (:mod:`~cyclimb.evidence.claims`; the catalogue
:mod:`~cyclimb.evidence.claims_checks` of the checks in
:mod:`~cyclimb.evidence.profile_checks` and :mod:`~cyclimb.evidence.average_checks`, which
read :mod:`~cyclimb.evidence.claim_tables`), the statistics of Tables 3.1-3.6
(:mod:`~cyclimb.evidence.stats`, :mod:`~cyclimb.evidence.stats_ordinal`, gathered as
tables by :mod:`~cyclimb.evidence.subject_tables`), digitised
reference curves and their comparison (:mod:`~cyclimb.evidence.reference`,
:mod:`~cyclimb.evidence.digitise`), published values and their rules
(:mod:`~cyclimb.evidence.published`) and the validation's verdict and status tables
(:mod:`~cyclimb.evidence.validation_status`).

May import: :mod:`cyclimb.io`. Never :mod:`cyclimb.model` or :mod:`cyclimb.studies`:
evidence reads the tables the studies wrote, so a verdict always rests on a file the
pipeline declared.
"""
