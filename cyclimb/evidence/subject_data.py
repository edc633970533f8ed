"""The subject responses of thesis Tables 3.1-3.6: loading, the one sha256 check, types.

Every reader of ``data/subject_responses.csv`` (the statistics, the ordinal model, the
claims) goes through :func:`load_responses`, which checks the file against
``data/subject_responses.sha256`` before anything is computed. Glossary as in
:mod:`cyclimb.evidence.stats`.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from cyclimb.io.files import sha256
from cyclimb.io.schema import Column, TableSchema

JOINTS = ("ankle", "knee", "hip")
SADDLE_PCT = (95.0, 75.0, 40.0)  # Tables 3.1-3.6 headings
COLUMNS = ("table", "subject", "group", "sex", "weight_kg", "height_m",
           "saddle_pct", "rpm", "joint", "response")
_ALLOWED = {"table": {"3.1", "3.2", "3.3", "3.4", "3.5", "3.6"},
            "group": {"non_athletic", "athletic"},
            "sex": {"female", "male", "not_stated"},
            "joint": set(JOINTS)}
SWEPT_RANGE_PCT = (72.0, 100.0)  # Table 4.1 item 5 (thesis line 885)
#: Every cell of data/subject_responses.csv, checked when read (file, line, column, value).
RESPONSES_SCHEMA = TableSchema("data/subject_responses.csv", (
    Column("table", allowed=tuple(sorted(_ALLOWED["table"]))),
    Column("subject"),
    Column("group", allowed=tuple(sorted(_ALLOWED["group"]))),
    Column("sex", allowed=tuple(sorted(_ALLOWED["sex"]))),
    Column("weight_kg", "number", low=0.0, low_open=True),
    Column("height_m", "number", low=0.0, low_open=True),
    Column("saddle_pct", "number", low=0.0, low_open=True),
    Column("rpm", "number", low=0.0, low_open=True, empty=True),
    Column("joint", allowed=JOINTS),
    Column("response", "integer", low=0.0, low_open=True),
))


# --------------------------------------------------------------------------- loading
def verify_sha256(path: str | Path, sha256_path: str | Path) -> str:
    """Check ``path`` against a ``sha256sum``-format file; return the digest.

    Raises
    ------
    ValueError
        If the digests differ, naming both.
    """
    expected = Path(sha256_path).read_text().split()[0].lower()
    actual = sha256(path)
    if actual != expected:
        raise ValueError(f"sha256 of {path} is {actual}, but {sha256_path} expects {expected}")
    return actual


def validate_responses(raw: pd.DataFrame) -> pd.DataFrame:
    """Validate and type the tidy responses table; return a new DataFrame.

    Parameters
    ----------
    raw : DataFrame
        Columns ``COLUMNS`` (strings are fine), one row per subject x saddle
        height x joint, as in ``data/subject_responses.csv``.

    Returns
    -------
    DataFrame
        Typed copy: numeric ``weight_kg, height_m, saddle_pct, rpm`` (NaN where
        no rpm is stated), integer ``response``.

    Raises
    ------
    ValueError
        Naming the offending column and value(s).
    """
    missing = [c for c in COLUMNS if c not in raw.columns]
    if missing:
        raise ValueError(f"responses table lacks column(s) {missing}")
    df = raw.loc[:, list(COLUMNS)].copy()
    for col, allowed in _ALLOWED.items():
        df[col] = df[col].astype(str).str.strip()
        bad = sorted(set(df[col]) - allowed)
        if bad:
            raise ValueError(f"column {col!r} has value(s) {bad}; allowed {sorted(allowed)}")
    df["subject"] = df["subject"].astype(str).str.strip()
    for col in ("weight_kg", "height_m", "saddle_pct", "rpm", "response"):
        num = pd.to_numeric(df[col], errors="coerce")
        bad = df.loc[num.isna() & df[col].notna() & (df[col].astype(str).str.strip() != ""), col]
        if len(bad) or (col != "rpm" and num.isna().any()):
            shown = sorted(set(map(str, bad))) or ["<empty>"]
            raise ValueError(f"column {col!r} has non-numeric value(s) {shown}")
        if col != "rpm" and (num <= 0).any():
            raise ValueError(f"column {col!r} has non-positive value(s) "
                             f"{sorted(set(num[num <= 0]))}")
        df[col] = num
    if (df["response"] != df["response"].round()).any():
        frac = df.loc[df["response"] != df["response"].round(), "response"]
        raise ValueError(f"column 'response' has non-integer value(s) {sorted(set(frac))}")
    df["response"] = df["response"].astype(int)
    dup = df.duplicated(["subject", "saddle_pct", "joint"], keep=False)
    if dup.any():
        raise ValueError("duplicate subject x saddle_pct x joint rows for subject(s) "
                         f"{sorted(set(df.loc[dup, 'subject']))}")
    cells = df.groupby("subject").size()
    n_cells = df["saddle_pct"].nunique() * len(JOINTS)
    if (cells != n_cells).any():
        raise ValueError(f"subject(s) {sorted(cells.index[cells != n_cells])} do not have all "
                         f"{n_cells} saddle_pct x joint cells")
    for col in ("group", "sex", "weight_kg", "height_m"):
        varying = df.groupby("subject")[col].nunique() > 1
        if varying.any():
            raise ValueError(f"column {col!r} varies within subject(s) "
                             f"{sorted(varying.index[varying])}")
    return df


def load_responses(path: str | Path, *, sha256_path: str | Path | None = None) -> pd.DataFrame:
    """Read ``data/subject_responses.csv``, optionally check its sha256, validate it.

    Parameters
    ----------
    path : path
        The responses CSV.
    sha256_path : path, optional
        A ``sha256sum``-format file (``data/subject_responses.sha256``); if
        given the digest must match.
    """
    raw = RESPONSES_SCHEMA.read(path, typed=False)  # file, line, column, value of a bad cell
    if sha256_path is not None:
        verify_sha256(path, sha256_path)
    try:
        return validate_responses(raw)
    except ValueError as err:
        raise ValueError(f"{path}: {err}") from None
