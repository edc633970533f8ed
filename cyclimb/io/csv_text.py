"""CSV text of tidy tables, the bytes of pandas's ``to_csv`` written column by column.

pandas formats a float column element by element through several layers of Python calls
(about 1.5 us a value); the tables here are mostly floats, some 10^6 of them per sweep
table. :func:`write_rows` formats each column once with the same ``%`` format (so each
value is the same text), joins the rows in blocks, and writes what
``DataFrame.to_csv(index=False, float_format=..., lineterminator="\\n")`` writes, byte for
byte, for the columns it knows:

- ``float64``: ``float_format % value``, NaN as the empty field (pandas's ``na_rep``);
- numpy integers: ``str(value)``; ``bool``: ``True`` / ``False``;
- strings (pandas's ``str`` dtype, or ``object`` holding only strings and missing values),
  missing as the empty field.

It declines (returns ``False``, and the caller uses pandas) for anything else: another
dtype, a field or column name that the csv module would quote (a comma, a double quote,
a line break), a non-string column name, fewer than two columns, no rows, or no float
format. ``tests/io/test_csv_text.py`` checks the bytes against pandas's.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

#: Rows joined per write (bounds the memory of the joined text).
BLOCK_ROWS = 20_000
#: Characters that make Python's csv module quote a field (QUOTE_MINIMAL, ``,`` and ``"``,
#: line end ``\n``).
_QUOTED = (",", '"', "\n", "\r")


def _needs_quotes(texts) -> bool:
    return any(c in t for t in texts for c in _QUOTED)


def _strings(column: pd.Series) -> list[str] | None:
    """Texts of a string column (missing as ""), or None if it holds anything else."""
    dtype = column.dtype
    if not (isinstance(dtype, pd.StringDtype) or dtype == np.dtype(object)):
        return None
    missing = column.isna().to_numpy()
    values = column.to_numpy(dtype=object)
    if missing.any():
        values = values.copy()
        values[missing] = ""
    texts = values.tolist()
    if not all(type(t) is str for t in texts) or _needs_quotes(texts):
        return None
    return texts


def column_texts(column: pd.Series, float_format: str) -> list[str] | None:
    """Each value of ``column`` as ``to_csv`` writes it, or None if this module does not
    know the column's dtype or a value would be quoted."""
    dtype = column.dtype
    if not isinstance(dtype, np.dtype) or dtype.kind not in "fiub":
        return _strings(column)
    values = column.to_numpy()
    if dtype.kind == "f":
        if dtype != np.float64:
            return None
        texts = [float_format % v for v in values.tolist()]
        missing = np.flatnonzero(np.isnan(values))
        for i in missing.tolist():
            texts[i] = ""
        return texts
    if dtype.kind == "b":
        return ["True" if v else "False" for v in values.tolist()]
    return [str(v) for v in values.tolist()]


def write_rows(df: pd.DataFrame, fh, *, float_format: str | None) -> bool:
    """Write ``df`` to the text file ``fh`` as ``to_csv(index=False, float_format=...,
    lineterminator="\\n")`` would; ``False`` (nothing written) if it declines (see the
    module docstring)."""
    names = list(df.columns)
    if (float_format is None or len(names) < 2 or len(df) == 0
            or not all(type(n) is str for n in names) or _needs_quotes(names)):
        return False
    columns = []
    for i in range(len(names)):
        texts = column_texts(df.iloc[:, i], float_format)
        if texts is None:
            return False
        columns.append(texts)
    fh.write(",".join(names) + "\n")
    n = len(df)
    for start in range(0, n, BLOCK_ROWS):
        stop = min(n, start + BLOCK_ROWS)
        rows = zip(*(c[start:stop] for c in columns), strict=True)
        fh.write("\n".join(map(",".join, rows)) + "\n")
    return True
