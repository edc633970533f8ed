"""The saddle and foot readings of the published-values study, each at a height it closes at.

Readings: foot reference (vertical, Fig 3.8; horizontal, eq. 3.17) x saddle definition
(vertical l_y, hypotenuse), from the config's ``published.readings``, each at a saddle height
the linkage reaches, with the knee on the crank-axis side of the hip-ankle line
(``knee_branch='plus'`` for the vertical foot, ``'minus'`` for the horizontal one at the
Table 4.1 geometry, found by :func:`cyclimb.model.crank_side_branch`). The printed model
takes only the horizontal foot (its equations fix it) with its default knee branch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.model import crank_side_branch, geometry
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.model.power import facing
from cyclimb.model.reach import hip_height
from cyclimb.model.solver import reachable_saddle
from cyclimb.studies import joint_power, measured


@dataclass(frozen=True)
class SaddleFootReading:
    """One saddle and foot reading of the study, at one saddle height it closes at.

    Attributes
    ----------
    foot_reference : {'vertical', 'horizontal'}
    saddle_definition : {'vertical', 'hypotenuse', 'hip_to_pedal'}
    saddle_pct : float
        Saddle height computed [% of l_f + l_s + l_t].
    knee_branch : {'plus', 'minus'}
    saddle_requested_pct : float
        The height asked for [%]; ``saddle_pct`` is the nearest one the linkage closes at
        (:meth:`cyclimb.model.reach.ReachRange.nearest`), equal where it closes.
    """

    foot_reference: str
    saddle_definition: str
    saddle_pct: float
    knee_branch: str
    saddle_requested_pct: float = np.nan

    @property
    def label(self) -> str:
        return (f"foot {self.foot_reference}, saddle {self.saddle_definition} "
                f"{self.saddle_pct:g} %")

    def options(self, model="consistent") -> Options:
        if model == "printed":  # the printed equations fix the foot reference (horizontal)
            return Options(saddle_definition=self.saddle_definition,
                           knee_branch=self.knee_branch)
        return Options(foot_reference=self.foot_reference,
                       saddle_definition=self.saddle_definition, knee_branch=self.knee_branch)


def readings(model, specs, *, rider=None, bike=None) -> list[SaddleFootReading]:
    """Readings from config entries ``{foot_reference, saddle_definition, saddle_pct}``.

    A height the linkage does not close at is computed at the nearest one it closes at
    (0.1 % grid; e.g. 100 % -> 99.4 % with the hip-to-pedal saddle, erratum E-REACH).
    consistent: knee branch on the crank side (:func:`cyclimb.model.crank_side_branch`).
    printed: only entries with the horizontal foot (fixed by its equations), with its
    default branch.

    Raises
    ------
    ValueError
        If the linkage closes at no height under an entry's reading.
    """
    out = []
    for s in specs:
        if model == "printed" and s["foot_reference"] != "horizontal":
            continue
        opts = (Options(saddle_definition=s["saddle_definition"]) if model == "printed" else
                Options(foot_reference=s["foot_reference"],
                        saddle_definition=s["saddle_definition"])).resolve(model)
        asked = float(s["saddle_pct"])
        pct = reachable_saddle(model, opts, rider, bike).nearest(asked)
        if not np.isfinite(pct):
            raise ValueError(f"published.readings: the {model} linkage closes at no saddle "
                             f"height with foot {s['foot_reference']}, saddle "
                             f"{s['saddle_definition']}")
        if model == "printed":
            branch = Options().resolve("printed").knee_branch
        else:
            branch = crank_side_branch(pct, foot_reference=s["foot_reference"],
                                       saddle_definition=s["saddle_definition"],
                                       rider=rider, bike=bike)
        out.append(SaddleFootReading(s["foot_reference"], s["saddle_definition"], pct, branch,
                                     asked))
    return out


def readings_table(model, rs, *, rider=None, bike=None) -> pd.DataFrame:
    """Each reading's options, hip height and the direction the rider faces."""
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    rows = []
    for r in rs:
        opts = r.options(model).resolve(model)
        seg = geometry(rider, bike, opts)
        l_y = float(hip_height(r.saddle_pct, L=seg.L, l_x=bike.l_x, l_c=bike.l_c,
                               saddle_definition=r.saddle_definition))
        row = {"model": model, "reading": r.label, "foot_reference": opts.foot_reference,
               "saddle_definition": r.saddle_definition, "saddle_pct": r.saddle_pct,
               "knee_branch": opts.knee_branch, "hip_height_m": l_y,
               "hip_height_over_L": l_y / float(seg.L)}
        if model == "consistent":
            st = joint_power.leg(measured.thesis_load(), saddle_pct=r.saddle_pct, rpm=64.0,
                                 options=r.options(model), rider=rider, bike=bike)
            f = float(facing(st.linkage))
            row.update(reachable=bool(st.reachable), rider_faces="+x" if f > 0 else "-x",
                       pedalling="forward" if f > 0 else "backward (crank clockwise from +y, "
                       "the rider facing -x)")
        rows.append(row)
    return pd.DataFrame(rows)
