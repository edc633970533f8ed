"""Layer 3, evidence: tables to verdicts.

Modules
-------
- :mod:`~cyclimb.evidence.claims`: the claims ledger, its criterion language and
  :func:`~cyclimb.evidence.claims.evaluate`.
- :mod:`~cyclimb.evidence.claims_checks`: the catalogue of claim checks.
- :mod:`~cyclimb.evidence.profile_checks`: checks on the moment profiles over the cycle.
- :mod:`~cyclimb.evidence.average_checks`: checks on the averages against a condition.
- :mod:`~cyclimb.evidence.claim_tables`: what the checks read, and how they look rows up.
- :mod:`~cyclimb.evidence.curve_features`: peak angles, zero crossings, fits, shape tests.
- :mod:`~cyclimb.evidence.claim_values`: the value and substitution texts of the claims'
  results, written and read back.
- :mod:`~cyclimb.evidence.claim_verdicts`: each claim's verdict of record (the default
  reading) and the readings that differ from it.
- :mod:`~cyclimb.evidence.subject_data`: the subject responses of Tables 3.1-3.6, loaded
  and checked.
- :mod:`~cyclimb.evidence.stats`: statistics of Tables 3.1-3.6.
- :mod:`~cyclimb.evidence.stats_ordinal`: order-based analyses of the responses.
- :mod:`~cyclimb.evidence.subject_tables`: those statistics gathered as the tables the
  pipeline writes.
- :mod:`~cyclimb.evidence.model_agreement`: do the ratings order the saddle heights as the
  model's moments do?
- :mod:`~cyclimb.evidence.tidy`: :class:`~cyclimb.evidence.tidy.TidyResult`, the results'
  ``to_frame()``.
- :mod:`~cyclimb.evidence.reference`: digitised reference curves.
- :mod:`~cyclimb.evidence.digitise`: a published curve digitised from an image.
- :mod:`~cyclimb.evidence.curve_comparison`: two periodic curves compared.
- :mod:`~cyclimb.evidence.published`: published values and their comparison rules.
- :mod:`~cyclimb.evidence.validation_status`: the validation's verdict and status tables.

May import: :mod:`cyclimb.io`. Never :mod:`cyclimb.model` or :mod:`cyclimb.studies`:
evidence reads the tables the studies wrote, so a verdict always rests on a file the
pipeline declared.
"""
