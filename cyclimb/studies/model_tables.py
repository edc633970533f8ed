"""Tables of the model itself: reachable saddle heights per reading, every option's default,
the segments of the Table 4.1 rider, and the averages at the subjects' saddle heights.

Each function takes the models to tabulate (the pipeline's configured ``models``) and
returns a tidy DataFrame; nothing here writes a file.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from cyclimb.model import anthropometry, readings
from cyclimb.model.params import (
    CONSISTENT_DEFAULTS,
    OPTION_CHOICES,
    PRINTED_DEFAULTS,
    PRINTED_FIXED,
    Options,
    option_grid,
    thesis_rider,
)
from cyclimb.model.solver import reachable_saddle
from cyclimb.studies import sweeps


def reach_table(models: Sequence[str], *, n_angles: int) -> pd.DataFrame:
    """Reachable saddle-height ranges of ``models`` under every geometric reading.

    ``is_default``: the model's default for every option but ``saddle_definition``;
    ``model_default``: the model's default reading itself; ``coverage_pct``: share of
    Table 4.1's 72-100 % that closes (step 2 of ``params.DEFAULT_RULE``).
    """
    low, high = readings.stated_saddle_range()
    rows = []
    for model in models:
        for opts in option_grid(model, readings.GEOMETRY_OPTIONS[model]):
            rr = reachable_saddle(model, opts, n_angles=n_angles)
            sd = opts.saddle_definition
            rows.append({"model": model, "saddle_definition": sd,
                         "foot_reference": opts.foot_reference or "",
                         "knee_branch": opts.knee_branch,
                         "quadratic_constant": opts.quadratic_constant if model == "printed"
                         else "",
                         "is_default": opts == Options(saddle_definition=sd).resolve(model),
                         "model_default": opts == Options().resolve(model),
                         "low_pct": rr.intervals[0][0] if rr.intervals else np.nan,
                         "high_pct": rr.intervals[-1][1] if rr.intervals else np.nan,
                         "reachable": str(rr),
                         "coverage_pct": round(readings.coverage_pct(rr, low, high), 2)})
    return pd.DataFrame(rows)


def defaults_table(models: Sequence[str]) -> pd.DataFrame:
    """Every option's default under each of ``models`` (in that order), with its reason
    (:mod:`cyclimb.model.params`)."""
    rows = []
    for model in models:
        for name in OPTION_CHOICES:
            if model == "printed" and name in PRINTED_FIXED:
                value, why, how = *PRINTED_FIXED[name], "fixed by the printed equations"
            else:
                table = CONSISTENT_DEFAULTS if model == "consistent" else PRINTED_DEFAULTS
                value, why = table[name]
                how = ("not used by this model" if model == "consistent"
                       and name == "quadratic_constant" else "default; other values are options")
            rows.append({"model": model, "option": name, "value": value, "how": how,
                         "reason": why})
    return pd.DataFrame(rows)


def segments_table() -> pd.DataFrame:
    """Segment lengths, masses and inertias of the Table 4.1 rider under each
    anthropometric table (eqs 3.113-3.118), for the claims about the segments."""
    rider = thesis_rider()
    rows = []
    for table in OPTION_CHOICES["anthropometry"]:
        seg = anthropometry.segments(rider.H, rider.M_R, anthropometry=table)
        for name, k in (("foot", "f"), ("shank", "s"), ("thigh", "t")):
            rows.append({"anthropometry": table, "segment": name,
                         "length_m": float(getattr(seg, f"l_{k}")),
                         "mass_kg": float(getattr(seg, f"m_{k}")),
                         "inertia_kg_m2": float(getattr(seg, f"I_{k}cg"))})
    return pd.DataFrame(rows)


def model_averages(models: Sequence[str], *, rpm: float, accel_m_s2: float,
                   saddle_pct: Sequence[float], n_angles: int) -> pd.DataFrame:
    """Model averages at the subjects' saddle heights, for
    :func:`cyclimb.evidence.model_agreement.ordering_agreement`.

    Long format: model, saddle_definition, saddle_pct, joint, mean_abs_moment_Nm, reachable;
    every model of ``models`` under both saddle-height definitions, at crank speed ``rpm``
    [rpm] and acceleration ``accel_m_s2`` [m/s^2]; unreachable heights are kept, flagged.
    """
    frames = []
    for model in models:
        for sd in OPTION_CHOICES["saddle_definition"]:
            df = sweeps.averages(sweeps.sweep(
                model, rpm=[rpm], accel=[accel_m_s2], saddle_pct=list(saddle_pct),
                options=Options(saddle_definition=sd), n_angles=n_angles))
            long = df.melt(id_vars=["model", "saddle_definition", "saddle_pct", "reachable"],
                           value_vars=[f"{j}_mean_abs_Nm" for j in ("ankle", "knee", "hip")],
                           var_name="joint", value_name="mean_abs_moment_Nm")
            long["joint"] = long["joint"].str.replace("_mean_abs_Nm", "", regex=False)
            frames.append(long)
    return pd.concat(frames, ignore_index=True).sort_values(
        ["model", "saddle_definition", "joint", "saddle_pct"], kind="stable")
