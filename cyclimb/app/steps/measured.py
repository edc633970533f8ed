"""The measured-loads step: the consistent model under measured pedal loads."""

from __future__ import annotations

import numpy as np

from cyclimb import io
from cyclimb.app.steps import floats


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
