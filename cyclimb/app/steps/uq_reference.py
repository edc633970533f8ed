"""The uncertainty study's reference step: the sampling rule's exclusions and the Table 4.1
rider at the reference condition (:mod:`cyclimb.studies.uncertainty_reference`; the
notebook ``uncertainty`` shows and draws them)."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from cyclimb import io


def uq_reference(settings: Mapping, inputs: Mapping, outputs: Mapping) -> None:
    """The sampling rule's exclusions and the Table 4.1 rider at the reference condition.

    Parameters
    ----------
    settings : mapping
        The uncertainty settings (``config_check.uncertainty_settings``): ``inputs`` (the
        input table in ``data/``), ``models`` and ``conditions``.
    inputs : mapping
        ``samples`` and ``averages``: per model (in the order of ``settings["models"]``)
        its ``samples.npy`` and its sweep ``averages.csv``.
    outputs : mapping
        ``excluded`` and ``nominal`` (CSV paths):
        :func:`~cyclimb.studies.uncertainty_reference.excluded_table` (at full float
        precision, as it has always been written) and
        :func:`~cyclimb.studies.uncertainty_reference.nominal_table`.
    """
    import numpy as np

    from cyclimb.studies import uncertainty
    from cyclimb.studies import uncertainty_reference as ur

    models = list(settings["models"])
    samples = {m: np.load(p, allow_pickle=False)
               for m, p in zip(models, inputs["samples"], strict=True)}
    averages = {m: pd.read_csv(p) for m, p in zip(models, inputs["averages"], strict=True)}
    excluded = ur.excluded_table(uncertainty.read_inputs(settings["inputs"]), samples)
    nominal = ur.nominal_table(averages, settings["conditions"])
    io.write_csv(excluded, outputs["excluded"], float_format=None)
    io.write_csv(nominal, outputs["nominal"])
