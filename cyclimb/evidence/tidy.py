"""The one base of the evidence layer's result classes: arrays to a tidy table.

`TidyResult` gives a frozen dataclass of equal-length 1-D arrays (and scalars) its
``to_frame()`` (STYLE.md section 5); the statistics (:mod:`cyclimb.evidence.stats`,
:mod:`cyclimb.evidence.stats_ordinal`) and the model agreement
(:mod:`cyclimb.evidence.model_agreement`) results derive from it.
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pandas as pd


class TidyResult:
    """Mixin: frozen dataclass of equal-length 1-D arrays (+ scalars) -> tidy DataFrame."""

    def to_frame(self) -> pd.DataFrame:
        """Tidy DataFrame: one column per array field; scalar fields are repeated, tuples
        (e.g. thresholds) are left out."""
        vals = {f.name: getattr(self, f.name) for f in fields(self)}
        arrays = {k: v for k, v in vals.items() if isinstance(v, np.ndarray)}
        scalars = {k: v for k, v in vals.items() if isinstance(v, (str, int, float, bool))}
        return pd.DataFrame(arrays).assign(**scalars)
