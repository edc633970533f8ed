"""The published-values step: the model's values for data/published_values.csv."""

from __future__ import annotations

from cyclimb import io

#: The tables of :func:`cyclimb.studies.published_study.run`, by output name.
PUBLISHED_TABLES = ("model_values", "cadence_map", "bands", "work", "loads", "readings")


def published(settings, inputs, outputs) -> None:
    """The model's values for data/published_values.csv and the optimum cadence against power
    (:func:`cyclimb.studies.published_study.run`; ``published``: the config's block)."""
    from cyclimb.studies import published_study

    tables = published_study.run(settings["model"], settings["published"],
                                 published_csv=inputs["published"], mirror=settings["mirror"],
                                 n_angles=int(settings["n_angles"]))
    for name in PUBLISHED_TABLES:
        io.write_csv(tables[name], outputs[name])
