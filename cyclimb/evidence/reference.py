"""Digitised reference curves for model validation (thesis section 4.10).

Thesis section 4.10 compares the model's joint moments (Figs 4.66-4.71) with the
published curves of Hull & Jorge (1985) and Redfield & Hull (1986). This module loads
such published curves *only* as digitised values with provenance (one CSV per curve,
described by ``data/reference_curves/schema.json``), reports which references are
available and which are still pending; :mod:`cyclimb.evidence.curve_comparison`
compares two curves over the crank cycle.

Glossary
--------
theta : crank angle [rad], measured from top dead centre (TDC) in the direction of
    pedalling, periodic with period 2*pi. Files store it as ``crank_angle_deg`` [deg].
value : ordinate of a curve (e.g. a joint moment) in the units of its file; the two
    curves compared must share units and sign convention, which the caller checks.

Nothing here draws, fits or synthesises a published curve: a reference enters only
through :func:`load_curve` on a file produced by digitising the published figure
(see :mod:`cyclimb.evidence.digitise`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.io import json_schema
from cyclimb.io.files import data_dir


def reference_dir() -> Path:
    """Folder of ``schema.json``, ``pending.csv`` and ``digitised/``: ``data/reference_curves``."""
    return data_dir() / "reference_curves"


FIELDS = (
    "source", "figure", "panel", "joint", "condition", "units", "sign_convention",
    "crank_angle_deg", "value", "digitiser", "date", "source_image_sha256",
)
"""Column order of a digitised curve file."""

NUMERIC_FIELDS = ("crank_angle_deg", "value")
METADATA_FIELDS = tuple(f for f in FIELDS if f not in NUMERIC_FIELDS)


class ReferenceCurveError(ValueError):
    """A digitised curve file does not conform to the schema; the message names the field."""


@dataclass(frozen=True)
class CurveMetadata:
    """Provenance of one digitised curve; every field is a column of the curve file.

    See ``data/reference_curves/schema.json`` for the meaning of each field.
    """

    source: str
    figure: str
    panel: str
    joint: str
    condition: str
    units: str
    sign_convention: str
    digitiser: str
    date: str
    source_image_sha256: str


@dataclass(frozen=True)
class ReferenceCurve:
    """One digitised reference curve.

    Attributes
    ----------
    reference_id : str
        ``reference_id`` of ``pending.csv`` this curve belongs to: the file stem, up to
        an optional ``__<tag>`` that tells several curves of one reference apart.
    curve_id : str
        The file stem, unique per curve.
    metadata : CurveMetadata
        Provenance, identical on every row of the file.
    crank_angle_deg : ndarray, shape (n,)
        Crank angle of each sample [deg], strictly increasing, within [0, 360].
    value : ndarray, shape (n,)
        Digitised ordinate of each sample, in ``metadata.units``.
    """

    reference_id: str
    curve_id: str
    metadata: CurveMetadata
    crank_angle_deg: np.ndarray
    value: np.ndarray

    @property
    def theta(self) -> np.ndarray:
        """Crank angle of each sample [rad], shape (n,)."""
        return np.deg2rad(self.crank_angle_deg)

    def to_frame(self) -> pd.DataFrame:
        """Tidy table in the file's column order, one row per sample."""
        meta = {f: getattr(self.metadata, f) for f in METADATA_FIELDS}
        frame = pd.DataFrame(
            {"crank_angle_deg": self.crank_angle_deg, "value": self.value, **meta}
        )
        return frame[list(FIELDS)]


def load_schema(path: str | Path | None = None) -> dict:
    """Read the JSON Schema of a digitised curve file (default ``reference_dir()/schema.json``)."""
    path = reference_dir() / "schema.json" if path is None else Path(path)
    return json.loads(path.read_text(encoding="utf-8"))


def _as_number(cell):
    """Parse a CSV cell to a finite float; leave it unparsed so the schema names it."""
    try:
        number = float(cell)
    except (TypeError, ValueError):
        return cell
    return number if math.isfinite(number) else str(cell)  # NaN/inf: the schema names it


def validate_frame(frame: pd.DataFrame, *, schema: dict | None = None) -> None:
    """Check a digitised curve table against the schema and the file-level rules.

    Parameters
    ----------
    frame : DataFrame
        One row per sample, columns named as in :data:`FIELDS`. Cells may be strings
        (as read from CSV) or numbers.
    schema : dict, optional
        The JSON Schema; :func:`load_schema` if omitted.

    Raises
    ------
    ReferenceCurveError
        Naming the offending field (and row, counted from 0 after the header): a
        missing or unexpected column, a cell violating the schema, metadata that
        differs between rows, or crank angles that are not strictly increasing.
    """
    schema = load_schema() if schema is None else schema
    row_schema = schema["items"]
    missing = [f for f in row_schema["required"] if f not in frame.columns]
    if missing:
        raise ReferenceCurveError(f"missing column(s): {', '.join(missing)}")
    extra = [c for c in frame.columns if c not in row_schema["properties"]]
    if extra:
        raise ReferenceCurveError(f"unexpected column(s): {', '.join(map(str, extra))}")

    records = frame.to_dict(orient="records")
    for record in records:
        for field in NUMERIC_FIELDS:
            record[field] = _as_number(record[field])
    validator = json_schema.draft202012(schema)
    errors = sorted(validator.iter_errors(records), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        path = list(err.absolute_path)
        if len(path) >= 2:
            raise ReferenceCurveError(f"field {path[1]!r}, row {path[0]}: {err.message}")
        raise ReferenceCurveError(f"file: {err.message}")

    for field in METADATA_FIELDS:
        distinct = frame[field].astype(str).unique()
        if len(distinct) > 1:
            raise ReferenceCurveError(
                f"field {field!r} must be the same on every row of one curve; "
                f"found {len(distinct)} values: {list(distinct[:3])}"
            )
    angle = np.array([r["crank_angle_deg"] for r in records], dtype=float)
    bad = np.flatnonzero(np.diff(angle) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise ReferenceCurveError(
            f"field 'crank_angle_deg', row {i}: {angle[i]} does not exceed the previous "
            f"row's {angle[i - 1]}; crank angles must be strictly increasing"
        )


def load_curve(path: str | Path, *, schema: dict | None = None) -> ReferenceCurve:
    """Load and validate one digitised curve file.

    Parameters
    ----------
    path : str or Path
        CSV conforming to ``data/reference_curves/schema.json``.
    schema : dict, optional
        Schema to validate against; :func:`load_schema` if omitted.

    Returns
    -------
    ReferenceCurve

    Raises
    ------
    ReferenceCurveError
        If the file does not conform (see :func:`validate_frame`).
    """
    path = Path(path)
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    try:
        validate_frame(frame, schema=schema)
    except ReferenceCurveError as err:
        raise ReferenceCurveError(f"{path}: {err}") from None
    first = frame.iloc[0]
    return ReferenceCurve(
        reference_id=_reference_id(path),
        curve_id=path.stem,
        metadata=CurveMetadata(**{f: str(first[f]) for f in METADATA_FIELDS}),
        crank_angle_deg=frame["crank_angle_deg"].astype(float).to_numpy(),
        value=frame["value"].astype(float).to_numpy(),
    )


def _reference_id(path: Path) -> str:
    """Reference id of a digitised file: its stem up to an optional ``__<tag>``."""
    return path.stem.split("__", 1)[0]


def reference_status(directory: str | Path | None = None) -> pd.DataFrame:
    """List the references of the project, available or pending.

    A reference listed in ``pending.csv`` becomes available when ``digitised/`` holds
    a valid ``<reference_id>.csv``, or several ``<reference_id>__<tag>.csv`` (one per
    curve, e.g. one per pedalling rate of one figure). Digitised files whose id is not
    listed there are reported as available too.

    Parameters
    ----------
    directory : str or Path, optional
        Folder holding ``pending.csv`` and ``digitised/``; :func:`reference_dir` if omitted.

    Returns
    -------
    DataFrame
        Columns ``reference_id, source, thesis_figure, joint, status, n_curves,
        paths``; status is ``"available"`` or ``"pending"``, paths joins the curve
        files with ``";"`` (empty when pending).

    Raises
    ------
    ReferenceCurveError
        If a digitised file is invalid (it is not silently treated as pending).
    """
    directory = reference_dir() if directory is None else Path(directory)
    pending = pd.read_csv(directory / "pending.csv", dtype=str, keep_default_na=False)
    files = sorted((directory / "digitised").glob("*.csv"))
    curves = [(p, load_curve(p)) for p in files]
    ids = list(pending["reference_id"]) + sorted(
        {_reference_id(p) for p in files} - set(pending["reference_id"])
    )
    listed = {rec["reference_id"]: rec for rec in pending.to_dict(orient="records")}
    rows = []
    for ref_id in ids:
        mine = [(p, c) for p, c in curves if _reference_id(p) == ref_id]
        if ref_id in listed:
            rec = listed[ref_id]
        else:  # unlisted ids come from files, so mine is not empty
            meta = mine[0][1].metadata
            rec = {"source": meta.source, "thesis_figure": "", "joint": meta.joint}
        rows.append({
            "reference_id": ref_id, "source": rec["source"],
            "thesis_figure": rec["thesis_figure"], "joint": rec["joint"],
            "status": "available" if mine else "pending", "n_curves": len(mine),
            "paths": ";".join(str(p) for p, _ in mine),
        })
    return pd.DataFrame(rows, columns=["reference_id", "source", "thesis_figure", "joint",
                                       "status", "n_curves", "paths"])


def available_curves(directory: str | Path | None = None) -> tuple[ReferenceCurve, ...]:
    """Load every digitised curve in ``directory/digitised`` (default
    :func:`reference_dir`), sorted by file name; an invalid file raises."""
    directory = reference_dir() if directory is None else Path(directory)
    return tuple(load_curve(p) for p in sorted((directory / "digitised").glob("*.csv")))
