"""The figure registry: one row per figure part of thesis chapter 4.

``data/figures.csv`` lists every figure the compendium draws, named after the
thesis figure (``fig4_43b`` is Figure 4.43 (b)), with its caption as printed in
the thesis, the notebook that draws it and the parameters the thesis states for
it. This module loads and validates that file, answers "which figures does
notebook X draw" (for the Snakefile's ``FIGURES`` mapping, STYLE.md section 8)
and writes ``figures/index.csv``, the table of drawn files.

Registry columns
----------------
figure : str
    Figure id, ``fig<chapter>_<two-digit number>[<part letter>]``.
thesis_number : str
    The thesis's number, e.g. ``4.43b``; empty for figures new to the compendium.
caption, caption_note : str
    Caption as printed in thesis.md, and any problem with it (garbled, split,
    mis-titled).
family, notebook, kind : str
    One of `FAMILIES`, `NOTEBOOKS`, `KINDS`.
joint : str
    One of `JOINTS` (empty where no joint applies, e.g. Fig. 4.65).
cadence_rpm, saddle_pct, accel_m_s2 : str
    A number, a ``;``-separated list of numbers, or empty where the thesis does
    not state the value (the pipeline config supplies it).
source_lines : str
    thesis.md line(s) of the caption: ``901``, ``1259-1260`` or ``802;816``.
parameter_source : str
    Where the thesis states each parameter value.
"""

from __future__ import annotations

import csv
import functools
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from cyclimb.io.files import atomic_path

__all__ = [
    "COLUMNS",
    "FAMILIES",
    "INDEX_COLUMNS",
    "JOINTS",
    "KINDS",
    "NOTEBOOKS",
    "REGISTRY_CSV",
    "FigureRegistryError",
    "FigureSpec",
    "UnknownFigureError",
    "figure_ids",
    "figures_by_notebook",
    "figures_for",
    "format_parameters",
    "get_figure",
    "load_registry",
    "write_index",
]

#: Default registry file, ``data/figures.csv`` at the top of the repository.
REGISTRY_CSV = Path(__file__).resolve().parents[2] / "data" / "figures.csv"

COLUMNS = (
    "figure",
    "thesis_number",
    "caption",
    "caption_note",
    "family",
    "notebook",
    "kind",
    "joint",
    "cadence_rpm",
    "saddle_pct",
    "accel_m_s2",
    "source_lines",
    "parameter_source",
)
INDEX_COLUMNS = ("figure", "model", "file", "caption", "notebook", "parameters", "status")

#: Each family is drawn by the notebook of the same name.
FAMILY_NOTEBOOK = {
    "profiles": "profiles",
    "acceleration": "acceleration",
    "cadence": "cadence",
    "saddle": "saddle",
    "friction": "friction",
    "validation": "validation",
    "subjects": "subjects",
    "uncertainty": "uncertainty",
}
#: Families drawn once for all models, saved under ``figures/<family>/``.
MODEL_FREE_FAMILIES = frozenset({"subjects", "uncertainty"})
FAMILIES = frozenset(FAMILY_NOTEBOOK)
NOTEBOOKS = frozenset(FAMILY_NOTEBOOK.values())
KINDS = frozenset(
    {
        "moment",
        "components",
        "average_vs_accel",
        "average_vs_saddle",
        "moment_vs_cadence",
        "friction",
        "validation_model",
        "validation_reference",
        "validation_map",
        "subjects",
        "uncertainty",
    }
)
JOINTS = frozenset({"ankle", "knee", "hip", "all", ""})
#: Parameter columns, in the order they appear in ``index.csv``'s parameters string.
PARAMETER_COLUMNS = ("joint", "cadence_rpm", "saddle_pct", "accel_m_s2")
_NUMERIC_COLUMNS = ("cadence_rpm", "saddle_pct", "accel_m_s2")

ID_PATTERN = re.compile(r"fig\d_\d\d[a-z]?")
_THESIS_NUMBER = re.compile(r"(\d)\.(\d+)([a-z]?)")
_SOURCE_LINES = re.compile(r"\d+(-\d+)?(;\d+(-\d+)?)*")
_MODEL = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
_STATUS = re.compile(r"ok|reference_pending|not_reachable: \S.*|substituted: \S.*")


class FigureRegistryError(ValueError):
    """The registry file, or an argument checked against it, is invalid."""


class UnknownFigureError(FigureRegistryError, KeyError):
    """A figure id that is not in the registry."""

    def __str__(self) -> str:  # KeyError would repr() the message
        return str(self.args[0])


@dataclass(frozen=True)
class FigureSpec:
    """One registry row; numeric parameters parsed to tuples of floats."""

    figure: str
    thesis_number: str
    caption: str
    caption_note: str
    family: str
    notebook: str
    kind: str
    joint: str
    cadence_rpm: tuple[float, ...]
    saddle_pct: tuple[float, ...]
    accel_m_s2: tuple[float, ...]
    source_lines: str
    parameter_source: str

    def parameters(self) -> dict[str, str | tuple[float, ...]]:
        """Parameters the thesis states for this figure (empty ones left out)."""
        out: dict[str, str | tuple[float, ...]] = {}
        for col in PARAMETER_COLUMNS:
            value = getattr(self, col)
            if value not in ("", ()):
                out[col] = value
        return out


def _fail(path: Path, row: int, figure: str, column: str, problem: str) -> FigureRegistryError:
    where = f"{path.name} row {row}" + (f" ({figure})" if figure else "")
    return FigureRegistryError(f"{where}, column {column!r}: {problem}")


def _parse_numbers(text: str) -> tuple[float, ...]:
    if text == "":
        return ()
    return tuple(float(part) for part in text.split(";"))


def _check_row(path: Path, row: int, rec: dict[str, str]) -> FigureSpec:
    fid = rec["figure"]

    def fail(column: str, problem: str) -> FigureRegistryError:
        return _fail(path, row, fid, column, problem)

    if not ID_PATTERN.fullmatch(fid):
        raise fail("figure", f"{fid!r} does not match {ID_PATTERN.pattern!r}")
    for column, allowed in (("family", FAMILIES), ("notebook", NOTEBOOKS), ("kind", KINDS),
                            ("joint", JOINTS)):
        if rec[column] not in allowed:
            raise fail(column, f"{rec[column]!r} not one of {sorted(allowed)}")
    if rec["notebook"] != FAMILY_NOTEBOOK[rec["family"]]:
        raise fail("notebook", f"{rec['notebook']!r}; family {rec['family']!r} is drawn by "
                               f"notebook {FAMILY_NOTEBOOK[rec['family']]!r}")
    number = rec["thesis_number"]
    if number:
        m = _THESIS_NUMBER.fullmatch(number)
        if not m:
            raise fail("thesis_number", f"{number!r} is not like '4.43b'")
        expected = f"fig{m.group(1)}_{int(m.group(2)):02d}{m.group(3)}"
        if expected != fid:
            raise fail("thesis_number", f"{number!r} names figure {expected!r}, not {fid!r}")
    if not rec["caption"].strip():
        raise fail("caption", "empty caption")
    # compendium figures that are not in the thesis (no thesis number) may cite no lines
    if (rec["source_lines"] or rec["thesis_number"]) and not _SOURCE_LINES.fullmatch(
            rec["source_lines"]):
        raise fail("source_lines", f"{rec['source_lines']!r} is not like '901' or '1259-1260'")
    if not rec["parameter_source"].strip():
        raise fail("parameter_source", "empty; say where each value is stated, or 'not stated'")
    for column in PARAMETER_COLUMNS:
        if f"{column}:" not in rec["parameter_source"]:
            raise fail("parameter_source", f"does not say where {column} is stated "
                                           f"(expected '{column}: <source or not stated>')")
    numbers = {}
    for column in _NUMERIC_COLUMNS:
        try:
            numbers[column] = _parse_numbers(rec[column])
        except ValueError:
            raise fail(column, f"{rec[column]!r} is not a number or ';'-separated "
                               "list of numbers") from None
        if numbers[column] and f"{column}: not stated" in rec["parameter_source"]:
            raise fail(column, "has a value but parameter_source says 'not stated'")
    return FigureSpec(
        figure=fid,
        thesis_number=number,
        caption=rec["caption"],
        caption_note=rec["caption_note"],
        family=rec["family"],
        notebook=rec["notebook"],
        kind=rec["kind"],
        joint=rec["joint"],
        source_lines=rec["source_lines"],
        parameter_source=rec["parameter_source"],
        **numbers,
    )


@functools.lru_cache(maxsize=8)
def _load(path_str: str, mtime_ns: int) -> dict[str, FigureSpec]:
    path = Path(path_str)
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        header = tuple(reader.fieldnames or ())
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise FigureRegistryError(f"{path.name}: missing column(s) {missing}")
        specs: dict[str, FigureSpec] = {}
        for row, rec in enumerate(reader, start=2):  # row 1 is the header
            if None in rec or any(v is None for v in rec.values()):
                raise _fail(path, row, rec.get("figure") or "", "*",
                            f"expected {len(header)} cells")
            spec = _check_row(path, row, rec)
            if spec.figure in specs:
                raise _fail(path, row, spec.figure, "figure", f"duplicate id {spec.figure!r}")
            specs[spec.figure] = spec
    if not specs:
        raise FigureRegistryError(f"{path.name}: no rows")
    return dict(sorted(specs.items()))


def load_registry(path: str | os.PathLike[str] | None = None) -> dict[str, FigureSpec]:
    """Load and validate the figure registry.

    Parameters
    ----------
    path : path-like, optional
        Registry CSV; default `REGISTRY_CSV` (``data/figures.csv``).

    Returns
    -------
    dict of str to FigureSpec
        Keyed by figure id, sorted by id.

    Raises
    ------
    FigureRegistryError
        Naming the row (and figure id) and the column of the first problem.
    """
    p = Path(REGISTRY_CSV if path is None else path).resolve()
    return dict(_load(str(p), p.stat().st_mtime_ns))


def figure_ids(path: str | os.PathLike[str] | None = None) -> list[str]:
    """All figure ids, sorted."""
    return list(load_registry(path))


def get_figure(figure_id: str, path: str | os.PathLike[str] | None = None) -> FigureSpec:
    """The registry row of ``figure_id``; raises `UnknownFigureError` naming it."""
    registry = load_registry(path)
    try:
        return registry[figure_id]
    except (KeyError, TypeError):
        hint = ""
        if isinstance(figure_id, str) and not ID_PATTERN.fullmatch(figure_id):
            hint = f" (ids look like 'fig4_43b', pattern {ID_PATTERN.pattern!r})"
        raise UnknownFigureError(
            f"figure id {figure_id!r} is not in the figure registry{hint}"
        ) from None


def figures_for(notebook: str, path: str | os.PathLike[str] | None = None) -> list[str]:
    """Sorted ids of the figures drawn by ``notebook`` (one of `NOTEBOOKS`)."""
    if notebook not in NOTEBOOKS:
        raise FigureRegistryError(f"notebook {notebook!r} not one of {sorted(NOTEBOOKS)}")
    return [fid for fid, spec in load_registry(path).items() if spec.notebook == notebook]


def figures_by_notebook(path: str | os.PathLike[str] | None = None) -> dict[str, list[str]]:
    """Notebook name to its sorted figure ids: the Snakefile's ``FIGURES`` mapping."""
    return {nb: figures_for(nb, path) for nb in sorted(NOTEBOOKS)}


def _format_number(x: float) -> str:
    # Fixed formatting: 6 significant digits, integers without a decimal point.
    return format(float(x), ".6g")


def _format_value(key: str, value: object) -> str:
    if isinstance(value, str):
        text = value
    elif isinstance(value, Iterable):
        text = ",".join(_format_number(v) for v in value)
    else:
        text = _format_number(value)  # type: ignore[arg-type]
    if any(ch in text for ch in ";=\n"):
        raise FigureRegistryError(f"parameter {key}={text!r} contains ';', '=' or a newline")
    return text


def format_parameters(params: Mapping[str, object]) -> str:
    """A stable ``key=value;...`` string.

    Registry parameters come first in `PARAMETER_COLUMNS` order, other keys after
    them sorted; list values are joined with ``,``; numbers use 6 significant
    digits (``64``, ``0.5``); empty values are left out.
    """
    order = {k: i for i, k in enumerate(PARAMETER_COLUMNS)}
    keys = sorted(params, key=lambda k: (order.get(k, len(order)), k))
    parts = []
    for key in keys:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", key):
            raise FigureRegistryError(f"parameter name {key!r} is not an identifier")
        value = params[key]
        if value is None or (not isinstance(value, int | float) and len(value) == 0):
            continue
        parts.append(f"{key}={_format_value(key, value)}")
    return ";".join(parts)


def _lookup(mapping: Mapping, model: str, fid: str):
    if (model, fid) in mapping:
        return mapping[(model, fid)]
    return mapping.get(fid)


def write_index(
    models: Iterable[str],
    out_csv: str | os.PathLike[str],
    status: Mapping[str | tuple[str, str], str] | None = None,
    *,
    parameters: Mapping[str | tuple[str, str], Mapping[str, object]] | None = None,
    registry: str | os.PathLike[str] | None = None,
    figures: Iterable[str] | Mapping[str, Iterable[str]] | None = None,
) -> Path:
    """Write ``figures/index.csv``: one row per model and figure.

    Parameters
    ----------
    models : iterable of str
        Model names (the ``{model}`` of ``figures/{model}/<id>.png``).
    out_csv : path-like
        Output file; written to a temporary name in the same directory and renamed.
    status : mapping, optional
        ``figure id`` or ``(model, figure id)`` to ``"ok"``, ``"reference_pending"``,
        ``"substituted: <height> ..."`` (drawn at the nearest reachable saddle height) or
        ``"not_reachable: <why>"``. Default: ``"reference_pending"`` for figures of
        kind ``validation_reference`` (published curves), ``"ok"`` otherwise.
    parameters : mapping, optional
        ``figure id`` or ``(model, figure id)`` to parameter values that override or
        complete the registry's (e.g. the config's saddle height where the thesis
        states none).
    registry : path-like, optional
        Registry CSV; default ``data/figures.csv``.
    figures : iterable of str, or mapping of model to iterable of str, optional
        Only these figure ids (a reduced pipeline run), or per model (e.g. the overlays
        of model ``both`` exist for chapter-4 parts only); default every registered figure.

    Returns
    -------
    Path
        ``out_csv``. Rows are sorted by model, then figure; columns are
        `INDEX_COLUMNS`; lines end in ``\\n``.
    """
    specs = load_registry(registry)
    model_list = sorted(set(models))
    if not model_list:
        raise FigureRegistryError("write_index needs at least one model")
    for model in model_list:
        if not isinstance(model, str) or not _MODEL.fullmatch(model):
            raise FigureRegistryError(f"model name {model!r} is not a plain directory name")
    status = dict(status or {})
    parameters = dict(parameters or {})
    for name, mapping in (("status", status), ("parameters", parameters)):
        for key in mapping:
            fid = key[1] if isinstance(key, tuple) else key
            if isinstance(key, tuple) and key[0] not in model_list:
                raise FigureRegistryError(f"{name} key {key!r}: model {key[0]!r} not in models")
            if fid not in specs:
                raise UnknownFigureError(f"{name} key {key!r}: figure id {fid!r} is not in "
                                         "the figure registry")
    if figures is None or isinstance(figures, Mapping):
        per_model = {m: (None if figures is None else set(figures.get(m, ())))
                     for m in model_list}
    else:
        per_model = dict.fromkeys(model_list, set(figures))
    rows = []
    for model in model_list:
        keep = per_model[model]
        for fid, spec in specs.items():
            if keep is not None and fid not in keep:
                continue
            st = _lookup(status, model, fid)
            if st is None:
                st = "reference_pending" if spec.kind == "validation_reference" else "ok"
            if not isinstance(st, str) or not _STATUS.fullmatch(st):
                raise FigureRegistryError(
                    f"status of {fid} ({model}): {st!r}; expected 'ok', "
                    "'reference_pending', 'substituted: <height>' or 'not_reachable: <why>'")
            params: dict[str, object] = dict(spec.parameters())
            params.update(_lookup(parameters, model, fid) or {})
            rows.append({
                "figure": fid,
                "model": model,
                "file": (f"figures/{spec.family}/{fid}.png"
                         if spec.family in MODEL_FREE_FAMILIES else f"figures/{model}/{fid}.png"),
                "caption": spec.caption,
                "notebook": spec.notebook,
                "parameters": format_parameters(params),
                "status": st,
            })
    out = Path(out_csv)
    with atomic_path(out, parents=True) as tmp, tmp.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=INDEX_COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return out
