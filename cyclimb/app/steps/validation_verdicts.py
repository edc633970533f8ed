"""The validation's verdict step: the published values judged, the comparison with digitised
reference curves and the status table of one model (thesis section 4.10;
:mod:`cyclimb.evidence.validation_status`; the notebook ``validation`` shows them)."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from cyclimb import io


def validation_tables(settings: Mapping, inputs: Mapping, outputs: Mapping) -> None:
    """Published verdicts, reference comparison and status of one model (section 4.10).

    Parameters
    ----------
    settings : mapping
        ``model``; ``saddle_pct`` [%], ``accel_m_s2`` [m/s^2] and ``friction_coeff`` [1]
        where a figure states none (config ``figures``).
    inputs : mapping
        ``profiles`` (the model's sweep profiles), ``published``
        (``data/published_values.csv``), ``protocol`` (``data/validation_protocol.csv``),
        ``model_values`` (``published_model_values.csv``) and, for the consistent model,
        ``measured_status`` (``measured_status.csv``).
    outputs : mapping
        ``published_values``, ``published_summary``, ``published_sensitivity``,
        ``reference_comparison`` and ``status`` (CSV paths).
    """
    from cyclimb.evidence import published, reference, validation_status
    from cyclimb.figures import load_registry
    from cyclimb.figures.validation import comparison_table

    values = published.load_published(inputs["published"])
    tables = validation_status.published_tables(
        values, pd.read_csv(inputs["model_values"]),
        published.load_protocol(inputs["protocol"], values))
    tables["reference_comparison"] = comparison_table(
        load_registry(), pd.read_csv(inputs["profiles"]), model=settings["model"],
        saddle_pct=float(settings["saddle_pct"]), accel_m_s2=float(settings["accel_m_s2"]),
        friction_coeff=float(settings["friction_coeff"]),
        ref_status=reference.reference_status())
    measured = inputs.get("measured_status") or None  # [] (none) for the printed model
    tables["status"] = validation_status.status_table(
        tables["published_summary"], tables["reference_comparison"],
        None if measured is None else pd.read_csv(measured))
    for name in ("published_values", "published_summary", "published_sensitivity",
                 "reference_comparison", "status"):
        io.write_csv(tables[name], outputs[name])
