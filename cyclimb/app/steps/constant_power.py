"""The constant-power step: averages at constant mean crank power against cadence."""

from __future__ import annotations

import numpy as np

from cyclimb import io
from cyclimb.app.steps import floats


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
