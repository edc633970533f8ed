"""Steps of the sweep tables and of the model's own tables (:mod:`cyclimb.studies.sweeps`,
:mod:`cyclimb.studies.reading_sweeps`, :mod:`cyclimb.studies.model_tables`)."""

from __future__ import annotations

import numpy as np

from cyclimb import io
from cyclimb.app.steps import floats
from cyclimb.model.params import DEFAULT_RULE
from cyclimb.studies import model_tables, reading_sweeps, sweeps


def cadences(settings) -> np.ndarray:
    """The cadence grid ``cadence_rpm`` (start, stop, step by name) with every
    ``profile_rpm`` [rpm]."""
    grid = settings["cadence_rpm"]
    rpm = sweeps.grid(start=float(grid["start"]), stop=float(grid["stop"]),
                      step=float(grid["step"]))
    return np.union1d(rpm, floats(settings["profile_rpm"]))


def sweep(settings, inputs, outputs) -> None:
    """Per-angle profiles and per-condition averages of one model.

    With ``substitute`` a thesis saddle height the linkage cannot close under the model's
    default reading is computed at the nearest reachable height (column
    ``saddle_computed_pct``, :func:`cyclimb.studies.sweeps.substitutes`).
    """
    s = settings
    kw = dict(mu=[float(s["friction_coeff"])], n_angles=int(s["n_angles"]),
              substitute=bool(s["substitute"]))
    prof = sweeps.sweep(s["model"], rpm=floats(s["profile_rpm"]),
                        accel=floats(s["profile_accel_m_s2"]),
                        saddle_pct=floats(s["saddle_pct"]), **kw)
    full = sweeps.sweep(s["model"], rpm=cadences(s), accel=floats(s["accel_m_s2"]),
                        saddle_pct=floats(s["saddle_pct"]), **kw)
    io.write_csv(prof, outputs["profiles"])
    io.write_csv(sweeps.averages(full), outputs["averages"])


def readings(settings, inputs, outputs) -> None:
    """Sweep tables of one model under its default and every other reading of the options
    (:mod:`cyclimb.studies.reading_sweeps`), for the claims' reading sensitivity."""
    s = settings
    tables = reading_sweeps.reading_tables(
        s["model"], profile_rpm=floats(s["profile_rpm"]),
        profile_accel=floats(s["profile_accel_m_s2"]), rpm=cadences(s),
        accel=floats(s["accel_m_s2"]), saddle_pct=floats(s["saddle_pct"]),
        scan_rpm=float(s["scan_rpm"]), scan_saddle_pct=floats(s["scan_saddle_pct"]),
        mu=float(s["friction_coeff"]), n_angles=int(s["n_angles"]))
    for key in ("profiles", "averages", "scan"):
        io.write_csv(tables[key], outputs[key])


def friction(settings, inputs, outputs) -> None:
    """Fig 4.65's table: averages against the friction coefficient."""
    table = sweeps.friction_table(mu=floats(settings["friction_coeff"]),
                                  accel=floats(settings["accel_m_s2"]))
    io.write_csv(table, outputs["friction"])


def reach(settings, inputs, outputs) -> None:
    """Reachable saddle heights per reading (:func:`~cyclimb.studies.model_tables.reach_table`),
    the default rule ``params.DEFAULT_RULE`` and every option's default (models in
    alphabetical order: consistent first)."""
    import pandas as pd

    models = settings["models"]
    io.write_csv(model_tables.reach_table(models, n_angles=int(settings["n_angles"])),
                 outputs["reach"])
    io.write_csv(pd.DataFrame({"step": range(1, len(DEFAULT_RULE) + 1), "rule": DEFAULT_RULE}),
                 outputs["rule"])
    io.write_csv(model_tables.defaults_table(sorted(models)), outputs["defaults"])


def model_averages(settings, inputs, outputs) -> None:
    """Averages at the subjects' saddle heights (:func:`model_tables.model_averages`)."""
    s = settings
    table = model_tables.model_averages(s["models"], rpm=float(s["rpm"]),
                                        accel_m_s2=float(s["accel_m_s2"]),
                                        saddle_pct=floats(s["saddle_pct"]),
                                        n_angles=int(s["n_angles"]))
    io.write_csv(table, outputs["averages"])


def saddle_scan(settings, inputs, outputs) -> None:
    """Averages at saddle heights off the sweep grid (the 40 % and "below 50 %" claims)."""
    s = settings
    df = sweeps.sweep(s["model"], rpm=[float(s["rpm"])], accel=[float(s["accel_m_s2"])],
                      saddle_pct=floats(s["saddle_pct"]), n_angles=int(s["n_angles"]))
    io.write_csv(sweeps.averages(df), outputs["scan"])


def segments(settings, inputs, outputs) -> None:
    """Segments of the Table 4.1 rider per anthropometric table."""
    io.write_csv(model_tables.segments_table(), outputs["segments"])
