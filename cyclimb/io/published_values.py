"""``data/published_values.csv``: the one reader of the published values' table.

Both its users read it here: the study that computes the model's value for each row
(:mod:`cyclimb.studies.published_study`) and the evidence that checks the table and judges
the values (:func:`cyclimb.evidence.published.load_published`, which checks the cells
before :func:`with_numbers` converts them). The columns are described in
``data/published_values_README.md``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.io.files import data_dir

FILE = "published_values.csv"
#: Columns holding numbers (an empty cell: not stated).
NUMBER_COLUMNS = ("value", "value_low", "value_high", "model_power_W", "model_cadence_rpm")


def path_of(path: str | Path | None = None) -> Path:
    """``path``, or ``data/published_values.csv`` when None."""
    return Path(path) if path is not None else data_dir() / FILE


def read_cells(path: str | Path | None = None) -> pd.DataFrame:
    """The table as text cells, ``''`` where a cell is empty (default file:
    ``data/published_values.csv``)."""
    return pd.read_csv(path_of(path), dtype=str, keep_default_na=False)


def with_numbers(cells: pd.DataFrame) -> pd.DataFrame:
    """A copy of ``cells`` with the :data:`NUMBER_COLUMNS` as floats (empty cells NaN)."""
    out = cells.copy()
    for col in NUMBER_COLUMNS:
        out[col] = pd.to_numeric(out[col].replace("", np.nan))
    return out
