"""Reading the project's data files (``data/``) and writing tidy tables.

The data directory is ``<repository>/data`` (the package is installed editable from
the repository); the environment variable ``CYCLIMB_DATA`` points elsewhere.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import math
import os
from pathlib import Path

import numpy as np
import pandas as pd

REPO_DIR = Path(__file__).resolve().parents[2]


def data_dir() -> Path:
    """Directory holding the project's data files."""
    return Path(os.environ.get("CYCLIMB_DATA", REPO_DIR / "data"))


class DataTableError(ValueError):
    """A data table that cannot be used; the message names the file, line and value."""


def read_csv(name: str, **kwargs) -> pd.DataFrame:
    """Read ``data/<name>`` with pandas; a missing, empty or malformed file raises one line.

    Raises
    ------
    DataTableError
        Naming the file (and pandas's reason) if it is missing, empty or not CSV.
    """
    path = data_dir() / name
    if not path.is_file():
        raise DataTableError(f"data file {path} not found (set CYCLIMB_DATA to its folder)")
    try:
        return pd.read_csv(path, **kwargs)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as err:
        reason = " ".join(str(err).split())
        raise DataTableError(f"{path}: not a readable CSV table ({reason})") from None


def numeric_column(frame: pd.DataFrame, column: str, path, *, key: str | None = None,
                   low: float = -math.inf, high: float = math.inf,
                   low_inclusive: bool = True, allow_empty: bool = False) -> pd.Series:
    """Column ``column`` of a data table as finite floats, every value within the bounds.

    Parameters
    ----------
    frame : DataFrame
        The table as read (strings are fine).
    column : str
    path : path
        The file, for the message.
    key : str, optional
        A column whose value names the row in the message (e.g. ``symbol``).
    low, high : float
        Allowed range; ``low`` is excluded if ``low_inclusive`` is False.
    allow_empty : bool
        An empty cell (no value stated) is NaN instead of an error.

    Raises
    ------
    DataTableError
        ``<path> line <n> (<key value>): <column>=<value> ...``: the first bad row, with
        its line in the file (the header is line 1).
    """
    if column not in frame.columns:
        raise DataTableError(f"{path}: no column {column!r} (columns: {', '.join(frame.columns)})")
    values = pd.to_numeric(frame[column], errors="coerce").astype(float)
    too_low = values < low if low_inclusive else values <= low
    bad = ~np.isfinite(values) | too_low | (values > high)
    if allow_empty:
        bad &= frame[column].astype(str).str.strip() != ""
    if bad.any():
        i = int(np.flatnonzero(bad.to_numpy())[0])
        raw = frame[column].iloc[i]
        where = f" ({frame[key].iloc[i]})" if key is not None else ""
        bracket = "[" if low_inclusive else "("
        allowed = ("a finite number" if math.isinf(low) and math.isinf(high)
                   else f"a number in {bracket}{low:g}, {high:g}]")
        raise DataTableError(f"{path} line {i + 2}{where}: {column}={raw!r} is not {allowed}")
    return values


@functools.cache
def table4_1() -> dict[str, float]:
    """Table 4.1 scalar parameters as ``{symbol: value}`` (SI units).

    Raises
    ------
    DataTableError
        If a value is not a finite number or a symbol appears twice.
    """
    path = data_dir() / "table4_1_parameters.csv"
    t = read_csv("table4_1_parameters.csv", dtype=str, keep_default_na=False)
    values = numeric_column(t, "value", path, key="symbol")
    dup = t["symbol"].duplicated()
    if dup.any():
        i = int(np.flatnonzero(dup.to_numpy())[0])
        raise DataTableError(f"{path} line {i + 2}: symbol {t['symbol'].iloc[i]!r} appears twice")
    return dict(zip(t["symbol"], values.tolist(), strict=True))


def table4_1_values(names) -> dict[str, float]:
    """The Table 4.1 values of ``names``; a missing symbol raises one line naming the file."""
    t = table4_1()
    missing = [n for n in names if n not in t]
    if missing:
        raise DataTableError(f"{data_dir() / 'table4_1_parameters.csv'}: no row for symbol(s) "
                             f"{', '.join(missing)}")
    return {n: t[n] for n in names}


@functools.cache
def drillis_contini() -> dict[str, float]:
    """Segment length fractions of height, eqs 3.113-3.116 (each in (0, 1))."""
    path = data_dir() / "drillis_contini_lengths.csv"
    t = read_csv("drillis_contini_lengths.csv", dtype=str, keep_default_na=False)
    values = numeric_column(t, "length_fraction_of_height", path, key="segment", low=0.0,
                            high=1.0, low_inclusive=False)
    out = dict(zip(t["segment"], values.tolist(), strict=True))
    missing = [s for s in ("thigh", "shank", "foot") if s not in out]
    if missing:
        raise DataTableError(f"{path}: no row for segment(s) {', '.join(missing)}")
    return out


ANTHROPOMETRY_COLUMNS = ("mass_fraction", "com_fraction_from_proximal",
                         "radius_of_gyration_fraction")
"""Numeric columns of ``data/anthropometry.csv``, each a fraction in (0, 1)."""


@functools.cache
def anthropometry_table(name: str) -> pd.DataFrame:
    """Rows of ``data/anthropometry.csv`` for table ``name``, indexed by segment."""
    path = data_dir() / "anthropometry.csv"
    t = read_csv("anthropometry.csv", dtype=str, keep_default_na=False)
    for column in ("table", "segment"):
        if column not in t.columns:
            raise DataTableError(f"{path}: no column {column!r}")
    rows = t[t["table"] == name]
    if rows.empty:
        raise ValueError(
            f"anthropometry={name!r} not in data/anthropometry.csv; "
            f"choose one of {', '.join(sorted(t['table'].unique()))}"
        )
    rows = rows.copy()
    for column in ANTHROPOMETRY_COLUMNS:
        values = numeric_column(t, column, path, key="segment", low=0.0, high=1.0,
                                low_inclusive=False)
        rows[column] = values[rows.index]
    missing = [s for s in ("foot", "shank", "thigh") if s not in set(rows["segment"])]
    if missing:
        raise DataTableError(f"{path}: table {name!r} has no row for segment(s) "
                             f"{', '.join(missing)}")
    return rows.set_index("segment")


def sha256(path: str | os.PathLike) -> str:
    """Hex sha256 of a file."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


class UnsafeDestinationError(OSError):
    """A destination the writer will not replace; the message names the path."""


def check_destination(path: str | os.PathLike, *, parents: bool = False) -> Path:
    """``path`` as a :class:`~pathlib.Path` if a regular file may be written there.

    Parameters
    ----------
    path : path
        The file to be written.
    parents : bool
        Create a missing parent folder instead of refusing it.

    Raises
    ------
    UnsafeDestinationError
        One line naming ``path``: it exists and is not a regular file (a folder, a device,
        a socket or a pipe), its parent folder is missing (and ``parents`` is False), or
        its parent is not a folder.
    """
    path = Path(path)
    if path.exists() and not path.is_file():
        kind = ("a folder" if path.is_dir() else "a device" if path.is_char_device()
                or path.is_block_device() else "a socket" if path.is_socket()
                else "a pipe" if path.is_fifo() else "not a regular file")
        raise UnsafeDestinationError(f"cannot write {path}: it exists and is {kind}; give "
                                     f"the path of a regular file")
    parent = path.parent
    if not parent.exists():
        if not parents:
            raise UnsafeDestinationError(f"cannot write {path}: folder {parent} does not "
                                         f"exist; create it first")
        parent.mkdir(parents=True, exist_ok=True)
    elif not parent.is_dir():
        raise UnsafeDestinationError(f"cannot write {path}: {parent} is a file, not a folder")
    return path


PART_GLOB = ".*.part*"
"""Names of the writers' temporary files: ``.<stem>.part<suffix>`` (:func:`atomic_path`),
``.<figure>.<random>.<format>.part`` (figure files) and ``.<name>.<random>.part``
(downloads). A killed run can leave them; :func:`remove_stale_parts` deletes them."""


def remove_stale_parts(*folders: str | os.PathLike) -> list[Path]:
    """Delete the temporary files (:data:`PART_GLOB`) under ``folders`` (recursively).

    Run when no writer is active in those folders (the pipeline does it at start, holding
    Snakemake's lock); returns the files removed.
    """
    removed = []
    for folder in folders:
        folder = Path(folder)
        if not folder.is_dir():
            continue
        for part in folder.rglob(PART_GLOB):
            if part.is_file() and not part.is_symlink():
                part.unlink(missing_ok=True)
                removed.append(part)
    return removed


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, *, parents: bool = False):
    """Yield a temporary path beside ``path``; rename it to ``path`` if the block succeeds.

    The destination is checked first (:func:`check_destination`): a folder, device, socket
    or pipe at ``path`` and a missing parent folder (unless ``parents``) are refused before
    anything is written. A failure inside the block leaves neither the temporary file nor a
    half-written ``path`` behind; a killed process can leave the temporary file
    ``.<stem>.part<suffix>``, which :func:`remove_stale_parts` removes.

    Raises
    ------
    UnsafeDestinationError
        See :func:`check_destination`.
    """
    path = check_destination(path, parents=parents)
    tmp = path.with_name(f".{path.stem}.part{path.suffix}")  # keeps the format's suffix
    try:
        yield tmp
        check_destination(path)  # the destination may have changed while writing
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_csv(df: pd.DataFrame, path: str | os.PathLike, *,
              float_format: str | None = "%.10g", parents: bool = True) -> None:
    """Write ``df`` deterministically (fixed float format, ``\\n`` line ends), atomically.

    ``float_format``: ``None`` writes each float at full precision (the shortest text that
    reads back the same number). ``parents``: create a missing parent folder (pipeline
    tables); see :func:`atomic_path`. The bytes are pandas's ``to_csv``'s; most tables are
    written column by column (:func:`cyclimb.io.csv_text.write_rows`, several times
    faster).
    """
    from cyclimb.io.csv_text import write_rows

    with atomic_path(path, parents=parents) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            written = write_rows(df, fh, float_format=float_format)
        if not written:  # a table the column writer does not take: pandas writes it
            df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")
