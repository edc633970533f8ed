"""The report's building blocks: the checkout being read, and the page blocks it becomes.

A page is ``{"label", "title", "blocks", "notebooks"?}``; a block is a plain dict (so it
serialises to JSON for the typst template unchanged). `cyclimb.report.myst` writes
each kind as MyST (HTML) and typst reads the same dicts (PDF, `cyclimb.report.typst_doc`).

Block kinds::

    {"kind": "heading", "text", "label"}          a section (level 2) with a link target
    {"kind": "para", "spans": [span, ...]}         span: str | {"ref", "text"} | {"math"}
                                                   | {"badge": verdict, "color"}
    {"kind": "list", "items": [[span, ...], ...]}
    {"kind": "missing", "what", "path"}            an input that was not built
    {"kind": "table", "title", "label", "source", "csv", "columns", "rows", "total",
     "widths"}                                     rows of cells; a cell is str or a span list
    {"kind": "figure", "label", "title", "caption", "quote", "claims", "note", "panels"}
    {"kind": "math", "equation", "latex", "typst", "label"}
    {"kind": "code", "language", "text"}
    {"kind": "details", "title", "items": [[span, ...], ...]}   collapsed in the HTML
    {"kind": "embed", "file", "title", "height", "link_text", "pdf_text"}
                                                   a standalone HTML page in an iframe (the
                                                   PDF prints pdf_text instead)

A figure's ``panels`` are ``{"model", "file", "status"}`` with ``file`` relative to the
checkout (None when the image was not drawn). A table holds at most `MAX_ROWS` rows on
the page; ``csv`` names the full table, linked beside it.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd
import yaml

MAX_ROWS = 30  # a page table holds at most this many rows; the full table is linked


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", str(text).lower()).strip("-")


DEFAULT_CONFIG = "config/config.yaml"  # the Snakefile's configfile


class Context:
    """The checkout being reported on, its configuration, and the inputs read or missing.

    ``config`` is the configuration the pipeline ran with (Snakemake's effective
    ``config``, after every ``configfile:``, ``--configfile`` and ``--config``) and
    ``config_files`` where it came from, in merge order (files relative to ``root``;
    ``"--config"`` for command-line values). Without ``config`` (`build` called by hand)
    `DEFAULT_CONFIG` is read from ``root`` and ``config_given`` is False: a pipeline run
    with ``--configfile`` or ``--config`` may have used other values.
    """

    def __init__(self, root: str | os.PathLike, *, config: Mapping | None = None,
                 config_files: Sequence[str] | None = None):
        self.root = Path(root).resolve()
        self.read: set[str] = set()
        self.missing: list[dict] = []
        self.config_given = config is not None
        if config is None:
            cfg = self.root / DEFAULT_CONFIG
            config = (yaml.safe_load(cfg.read_text(encoding="utf-8")) or {}) \
                if cfg.exists() else {}
            config_files = [DEFAULT_CONFIG] if cfg.exists() else []
        self.config: dict = dict(config)
        self.config_files: tuple[str, ...] = tuple(config_files or ())
        #: Tables derived from the inputs that several pages use, computed once per
        #: context (`cyclimb.report.verdicts.claim_table`).
        self.derived: dict = {}

    def models(self) -> list[str]:
        """The models the configuration names (default: printed, then consistent)."""
        return list(self.config.get("models") or ["printed", "consistent"])

    def exists(self, rel: str) -> bool:
        return (self.root / rel).is_file()

    def csv(self, rel: str, dtype=None) -> pd.DataFrame | None:
        path = self.root / rel
        if not path.exists():
            return None
        self.read.add(rel)
        return pd.read_csv(path, keep_default_na=False, na_values=[""], dtype=dtype)

    def text(self, rel: str) -> str | None:
        path = self.root / rel
        if not path.exists():
            return None
        self.read.add(rel)
        return path.read_text(encoding="utf-8")

    def glob(self, pattern: str) -> list[str]:
        return sorted(p.relative_to(self.root).as_posix() for p in self.root.glob(pattern)
                      if p.is_file())

    def image(self, rel: str) -> str | None:
        """``rel`` if that image exists (recorded as read), else None."""
        if self.exists(rel):
            self.read.add(rel)
            return rel
        return None

    def missing_block(self, what: str, rel: str) -> dict:
        block = {"kind": "missing", "what": what, "path": rel}
        self.missing.append(block)
        return block


def fmt(value, digits: int = 4) -> str:
    """A table cell: floats to ``digits`` significant figures, NaN empty."""
    if isinstance(value, float):
        return "" if pd.isna(value) else format(value, f".{digits}g")
    return "" if value is None else str(value)


def heading(text: str, label: str) -> dict:
    return {"kind": "heading", "text": text, "label": label}


def para(*spans) -> dict:
    return {"kind": "para", "spans": [s for s in spans if s != ""]}


def bullets(items) -> dict:
    return {"kind": "list", "items": [list(i) if isinstance(i, (list, tuple)) else [i]
                                      for i in items]}


def ref(label: str, text: str) -> dict:
    return {"ref": label, "text": text}


def config_source_names(files) -> list[str]:
    """A build's config sources in words, in merge order (``"--config"``: the command line)."""
    return ["values given with --config on the command line" if f == "--config" else str(f)
            for f in files]


def badge(text: str, color: str) -> dict:
    """A verdict badge (``color``: a sphinx-design colour: success, warning, danger, ...)."""
    return {"badge": text, "color": color}


def details(title: str, items) -> dict:
    """Detail behind a row: collapsed under ``title`` in the HTML, small type in the PDF."""
    return {"kind": "details", "title": title,
            "items": [list(i) if isinstance(i, (list, tuple)) else [i] for i in items]}


def math_span(latex: str) -> dict:
    return {"math": latex}


def page(label: str, title: str, blocks: list[dict], **extra) -> dict:
    return {"label": label, "title": title, "blocks": blocks, **extra}


def table(ctx: Context, df: pd.DataFrame | None, title: str, *, label: str,
          source: str, csv: str | None = None, widths=None,
          max_rows: int = MAX_ROWS) -> dict:
    """A compact table block of ``df`` (at most ``max_rows`` rows), or "not built".

    ``source`` names where the rows come from (a file, or how they were counted);
    ``csv`` is the full table to link (default ``source`` when it is a file).
    ``widths`` are relative column widths for the PDF (default: equal).
    """
    if df is None:
        return ctx.missing_block(title, source)
    if csv is None and ctx.exists(source):
        csv = source
    shown = df.head(max_rows)
    rows = [[c if isinstance(c, list) else fmt(c) for c in rec]
            for rec in shown.itertuples(index=False)]
    return {"kind": "table", "title": title, "label": label, "source": source, "csv": csv,
            "columns": [str(c) for c in df.columns], "rows": rows, "total": len(df),
            "widths": list(widths) if widths is not None else [1] * len(df.columns)}


def image_figure(label: str, title: str, caption: str, file: str | None, *,
                 model: str = "", missing: str = "", note: str = "") -> dict:
    """A figure block of one image (a pipeline plot, not a thesis figure).

    The caption goes under the image. ``missing`` names the file the pipeline makes,
    for the "not built" note when ``file`` is None.
    """
    return {"kind": "figure", "label": label, "title": title, "caption": "",
            "quote": None, "claims": [], "note": note,
            "panels": [{"model": model, "file": file,
                        "status": caption if file else f"not built: {missing} does not exist"}]}
