"""The PDF report: the pages as JSON for the typst template, compiled with typst.

`write_typst` writes the pages as ``report.json`` beside a copy of the template
``report/report.typ``; `typst_pdf` compiles them with the ``typst`` package using its
embedded fonts only, so every machine sets the same glyphs. Missing glyphs (typst draws
the ``.notdef`` box and only says so in the PDF) are counted by
`cyclimb.report.pdf_glyphs.pdf_notdef` and fail a strict build.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from cyclimb.io.files import REPO_DIR

from .maths import to_typst
from .output import ReportBuildError, write_if_changed
from .pdf_glyphs import pdf_notdef

TEMPLATE = REPO_DIR / "report" / "report.typ"

LONG_RUN = 24  # characters without a break opportunity before breakable() adds some


def breakable(text):
    """``text`` with a zero-width space after each ``_ / , ; =``, so that typst can break
    a long name or path (``park_caldwell_seam_kept``) instead of running it into the next
    cell or off the page. Non-strings come back unchanged."""
    if not isinstance(text, str):
        return text
    text = re.sub(r"([_/,;=])(?=\S)", "\\1\u200b", text)
    # any run still longer than LONG_RUN characters (a hash, a DOI) may break every 12
    return re.sub(rf"[^\s\u200b]{{{LONG_RUN},}}",
                  lambda m: "\u200b".join(re.findall(r".{1,12}", m.group(0))), text)


def write_typst(ctx, pages: list[dict], src: Path, meta: dict) -> None:
    """``src/report.json`` (image paths from the typst root) and ``src/report.typ``."""
    typst_root = Path(os.path.commonpath([ctx.root, src.resolve()]))

    def image(rel):
        return None if rel is None else "/" + (ctx.root / rel).relative_to(typst_root).as_posix()

    def spans(xs):
        return [{"typst": to_typst(s["math"])} if isinstance(s, dict) and "math" in s
                else breakable(s) for s in xs]

    def typst_block(b):
        if b["kind"] == "figure":
            return {**b, "panels": [{**q, "file": image(q["file"])} for q in b["panels"]],
                    "claims": [spans(c) for c in b["claims"]]}
        if b["kind"] == "para":
            return {**b, "spans": spans(b["spans"])}
        if b["kind"] == "embed":  # an interactive page: the PDF says where it is
            return {"kind": "para", "spans": spans([b["pdf_text"]])}
        if b["kind"] in ("list", "details"):
            return {**b, "items": [spans(i) for i in b["items"]]}
        if b["kind"] == "table":
            return {**b, "columns": [breakable(c) for c in b["columns"]],
                    "rows": [[spans(c) if isinstance(c, list) else breakable(c)
                              for c in r] for r in b["rows"]]}
        return b

    doc = {"meta": meta, "pages": []}
    for p in pages:
        nbs = p.get("notebooks") or []
        doc["pages"].append({"label": p["label"], "title": p["title"],
                             "blocks": [typst_block(b) for b in p["blocks"]],
                             "notebooks": nbs, "notebook_titles": p.get("notebook_titles")
                             or nbs})
    write_if_changed(src / "report.json", json.dumps(doc, indent=1, ensure_ascii=False))
    write_if_changed(src / "report.typ", TEMPLATE.read_text(encoding="utf-8"))


def typst_pdf(root: Path, src: Path, pdf: Path, *, epoch: int | None,
              strict: bool = True) -> Path:
    """Compile ``src/report.typ`` to ``pdf`` with typst's embedded fonts only."""
    import typst

    typst_root = os.path.commonpath([Path(root).resolve(), src.resolve()])
    try:
        data, warnings = typst.compile_with_warnings(
            str(src / "report.typ"), root=typst_root, ignore_system_fonts=True,
            font_paths=[], timestamp=epoch)
    except typst.TypstError as err:
        raise ReportBuildError(f"typst failed on {src / 'report.typ'}: {err}") from None
    if strict and warnings:
        raise ReportBuildError("typst warned: " + "; ".join(str(w) for w in warnings))
    missing = pdf_notdef(data)
    if strict and missing:
        raise ReportBuildError(f"the PDF draws {missing} missing glyph(s) (.notdef boxes)")
    write_if_changed(pdf, data)
    return pdf
