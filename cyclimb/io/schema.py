"""Declarative table schemas: one per data file, checked when the file is read.

A :class:`TableSchema` lists a file's columns (:class:`Column`: text with allowed values,
number or integer with a range, an empty cell allowed or not). :meth:`TableSchema.read`
reads the file as text, refuses a missing, empty or unreadable file and a missing column,
then checks every cell, and raises :class:`~cyclimb.io.files.DataTableError` with one line
naming the file, line (the header is line 1), column and value of the first bad cell. The
typed table it returns has numbers as floats (NaN for an allowed empty cell) and integers as
``int``. Checks across rows (duplicates, complete designs) stay with the reader.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.io.files import DataTableError


def _number(text: str) -> float:
    """``text`` as a float (as :func:`pandas.to_numeric` reads it), NaN if it is not one."""
    if "_" in text:
        return math.nan  # float() reads 1_000, a CSV number never has one
    try:
        return float(text)
    except ValueError:
        return math.nan


@dataclass(frozen=True)
class Column:
    """One column: ``kind`` ``'text'``, ``'number'`` or ``'integer'``.

    ``allowed`` (text) lists the values allowed, ``pattern`` (text) a regular expression
    each value must match in full; ``low``/``high`` (numbers) the range, ``low`` excluded
    when ``low_open``; ``empty`` allows an empty cell.
    """

    name: str
    kind: str = "text"
    allowed: tuple[str, ...] = ()
    low: float = -math.inf
    high: float = math.inf
    low_open: bool = False
    empty: bool = False
    pattern: str = ""

    def allowed_text(self) -> str:
        if self.kind == "text":
            if self.allowed:
                return f"one of {', '.join(self.allowed)}"
            return f"a text matching {self.pattern}" if self.pattern else "a non-empty text"
        what = "an integer" if self.kind == "integer" else "a number"
        if math.isinf(self.low) and math.isinf(self.high):
            what = "a finite integer" if self.kind == "integer" else "a finite number"
            rng = ""
        else:
            rng = f" in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}]"
        return what + rng + (" or empty" if self.empty else "")

    def bad(self, raw: pd.Series) -> np.ndarray:
        """Boolean mask of the cells this column refuses (plain Python per cell: the
        tables are small, and pandas' per-column overhead would dominate)."""
        text = [str(v).strip() for v in raw.tolist()]
        blank = np.array([t == "" for t in text], dtype=bool)
        if self.kind == "text":
            if self.allowed:
                bad = np.array([t not in self.allowed for t in text], dtype=bool)
            elif self.pattern:
                rx = re.compile(self.pattern)
                bad = np.array([rx.fullmatch(t) is None for t in text], dtype=bool)
            else:
                bad = blank
        else:
            x = np.array([_number(t) for t in text], dtype=float)
            with np.errstate(invalid="ignore"):
                below = x <= self.low if self.low_open else x < self.low
                bad = ~np.isfinite(x) | below | (x > self.high)
                if self.kind == "integer":
                    bad |= np.isfinite(x) & (x != np.round(x))
        return bad & ~blank if self.empty else bad | (blank & (self.kind != "text"))

    def typed(self, raw: pd.Series) -> pd.Series:
        text = raw.astype(str).str.strip()
        if self.kind == "text":
            return text
        x = pd.to_numeric(text, errors="coerce").astype(float)
        return x.astype(int) if self.kind == "integer" and not self.empty else x


@dataclass(frozen=True)
class TableSchema:
    """The columns of one data file, in the order a reader needs them; ``key`` names a
    column whose value identifies a row in messages (``line 5 (l_x)``)."""

    file: str
    columns: tuple[Column, ...]
    key: str = ""

    def read(self, path: str | Path, *, typed: bool = True) -> pd.DataFrame:
        """The table at ``path``, every cell checked; typed, or as read (text) if not
        ``typed``.

        Raises
        ------
        DataTableError
            ``<path>: ...`` for a missing, empty or unreadable file or a missing column;
            ``<path> line <n> (<key value>), column <name>: value <raw> is not <allowed>``
            for a bad cell.
        """
        path = Path(path)
        if not path.is_file():
            raise DataTableError(f"{path}: no such file ({self.file})")
        try:
            raw = pd.read_csv(path, dtype=str, keep_default_na=False)
        except pd.errors.EmptyDataError:
            raise DataTableError(f"{path}: the file is empty; it must start with the header "
                                 f"{','.join(c.name for c in self.columns)}") from None
        except (pd.errors.ParserError, UnicodeDecodeError) as err:
            reason = " ".join(str(err).split())
            raise DataTableError(f"{path}: not a readable CSV table ({reason})") from None
        missing = [c.name for c in self.columns if c.name not in raw.columns]
        if missing:
            raise DataTableError(f"{path}: no column(s) {', '.join(missing)} (header: "
                                 f"{','.join(raw.columns)})")
        if raw.empty:
            raise DataTableError(f"{path}: a header and no rows")
        out = raw.copy()
        for col in self.columns:
            bad = col.bad(raw[col.name])
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                row = f" ({raw[self.key].iloc[i]})" if self.key in raw.columns else ""
                raise DataTableError(f"{path} line {i + 2}{row}, column {col.name}: value "
                                     f"{raw[col.name].iloc[i]!r} is not "
                                     f"{col.allowed_text()}")
            if typed:
                out[col.name] = col.typed(raw[col.name])
        return out
