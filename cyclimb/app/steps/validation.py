"""Steps of the validation studies: constant crank power, measured pedal loads, the
model's values for published studies."""

from __future__ import annotations

import numpy as np

from cyclimb import io
from cyclimb.app.steps.sweeps import floats

#: The tables of :func:`cyclimb.studies.published_study.run`, by output name.
PUBLISHED_TABLES = ("model_values", "cadence_map", "bands", "work", "loads", "readings")


def constant_power(settings, inputs, outputs) -> None:
    """Averages at constant mean crank power against cadence, and their minima (section 4.5
    against Redfield & Hull 1986): :func:`cyclimb.studies.constant_power.constant_power_study`."""
    from cyclimb.studies import constant_power as study

    grid = settings["cadence_rpm"]
    lo, hi, step = (float(grid[k]) for k in ("start", "stop", "step"))
    curves, minima = study.constant_power_study(
        settings["model"], rpm=np.arange(lo, hi + step / 2, step),
        saddle_pct=floats(settings["saddle_pct"]),
        power_factors=floats(settings["power_factors"]))
    io.write_csv(curves, outputs["curves"])
    io.write_csv(minima, outputs["minima"])


def measured(settings, inputs, outputs) -> None:
    """The consistent model under the thesis load and each measured pedal load
    (``mirror``: a local copy of the measured data, "" downloads them)."""
    from cyclimb.studies import measured as study

    prof, peaks, status = study.measured_study(
        settings["mirror"], saddle_pct=np.asarray(floats(settings["saddle_pct"])),
        kautz_cadence_rpm=float(settings["kautz_cadence_rpm"]),
        kautz_cadence_source=settings["kautz_cadence_source"])
    io.write_csv(prof, outputs["profiles"])
    io.write_csv(peaks, outputs["peaks"])
    io.write_csv(status, outputs["status"])


def published(settings, inputs, outputs) -> None:
    """The model's values for data/published_values.csv and the optimum cadence against power
    (:func:`cyclimb.studies.published_study.run`; ``published``: the config's block)."""
    from cyclimb.studies import published_study

    tables = published_study.run(settings["model"], settings["published"],
                                 published_csv=inputs["published"], mirror=settings["mirror"],
                                 n_angles=int(settings["n_angles"]))
    for name in PUBLISHED_TABLES:
        io.write_csv(tables[name], outputs[name])
