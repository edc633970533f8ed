"""The report's pages (see `cyclimb.report.build`) as MyST markdown for Jupyter Book 1.

Each page becomes ``<label>.md``, its images and tables are copied under ``assets/`` (an
embedded HTML page under ``_static/``), the executed notebooks are copied with their
titles, and ``_toc.yml`` and ``_config.yml`` (`cyclimb.report.book.book_config`) are
written beside them. Files are written only when their content changes.
"""

from __future__ import annotations

import copy
import html
import json
import re
from pathlib import Path

import yaml

from cyclimb.io.files import REPO_DIR

from .book import book_config
from .output import copy_if_changed, write_if_changed

CSS = REPO_DIR / "report" / "custom.css"

_PUNCT = re.compile(r"([!-/:-@\[-`{-~])")  # every ASCII punctuation mark


def esc(text) -> str:
    """Markdown-escape ``text`` (CommonMark lets any ASCII punctuation be escaped)."""
    return _PUNCT.sub(r"\\\1", re.sub(r"\s+", " ", str(text)))


def _role_text(text: str) -> str:
    return re.sub(r"[`<>]", "", " ".join(str(text).split()))


def spans_md(spans) -> str:
    out = []
    for s in spans:
        if isinstance(s, dict) and "math" in s:
            out.append(f"{{math}}`{s['math']}`")
        elif isinstance(s, dict) and "badge" in s:
            out.append(f"{{bdg-{s['color']}}}`{_role_text(s['badge'])}`")
        elif isinstance(s, dict) and "doc" in s:
            out.append(f"{{doc}}`{_role_text(s['text'])} <{s['doc']}>`")
        elif isinstance(s, dict):
            out.append(f"{{ref}}`{_role_text(s['text'])} <{s['ref']}>`")
        else:
            out.append(esc(s))
    return "".join(out)


def _admonition(title: str, body: str, fence: str = ":::") -> str:
    return f"{fence}{{admonition}} {esc(title)}\n:class: warning\n\n{body}\n{fence}\n"


def _cell_md(cell) -> str:
    return spans_md(cell) if isinstance(cell, list) else esc(cell)


def _table_md(b: dict, asset) -> str:
    """A table as a MyST list-table: its relative column widths (``widths``, the PDF's
    too) become the HTML's, and custom.css wraps cells so it never runs past the text
    column."""
    shown = len(b["rows"])
    full = (f"full table: {{download}}`{_role_text(b['csv'])} <{asset(b['csv'])}>`"
            if b.get("csv") else f"from {esc(b['source'])}")
    head = (f"({b['label']})=\n**{esc(b['title'])}** ({b['total']} rows"
            + (f", first {shown} shown" if shown < b["total"] else "") + f"; {full}).\n\n")
    if not b["columns"]:
        return head
    widths = b.get("widths") or [1] * len(b["columns"])
    total = sum(widths)
    # integer percentages that add up to 100 (docutils wants integers)
    pct = [max(1, round(100 * w / total)) for w in widths]
    pct[pct.index(max(pct))] += 100 - sum(pct)
    rows = [[esc(c) for c in b["columns"]]] + [[_cell_md(v) for v in r] for r in b["rows"]]
    body = "".join("* " + "".join(("- " if k == 0 else "  - ") + (c or "\u2014") + "\n"
                                  for k, c in enumerate(r)) for r in rows)
    return (head + ":::{list-table}\n:header-rows: 1\n:class: report-table\n"
            f":widths: {' '.join(map(str, pct))}\n\n{body}:::\n")


def panel_caption(b: dict, p: dict) -> str:
    """Caption under one image: its model and status, else the figure's title."""
    text = ": ".join(x for x in (p["model"].capitalize(), p["status"]) if x)
    return text or b["title"]


def _figure_md(b: dict, asset) -> str:
    text = [f"({b['label']})=\n## {esc(b['title'])}\n"]
    if b["caption"]:
        text.append(f"**{esc(b['caption'])}**\n")
    q = b.get("quote")
    if q and q["text"]:
        text.append(f"Thesis, section {esc(q['section'])} ({esc(q['title'])}): "
                    f"\u201c{esc(q['text'])}\u201d\n")
    elif q:
        text.append(f"The text of section {esc(q['section'])} does not name this figure.\n")
    if b.get("claims"):
        text.append("Claims tied to this figure:\n\n" + "".join(
            f"- {spans_md(c)}\n" for c in b["claims"]))
    if b["note"]:
        text.append(esc(b["note"]) + "\n")
    n = min(len(b["panels"]), 2)
    text.append(f"::::{{grid}} 1 1 {n} {n}\n")
    for p in b["panels"]:
        text.append(":::{grid-item}\n")
        if p["file"]:
            alt = _role_text(f"{b['title']}, {p['model']}: {b['caption']}").replace(":", "")
            text.append(f"```{{figure}} {asset(p['file'])}\n:alt: {alt}\n"
                        f":width: {b.get('width', '100%')}\n\n"
                        f"{esc(panel_caption(b, p))}\n```\n")
        else:
            text.append(_admonition(f"Not built: {p['model']}", esc(p["status"]), "```"))
        text.append(":::\n")
    text.append("::::\n")
    return "\n".join(text)


def _embed_md(b: dict, asset) -> str:
    """A standalone HTML page of the pipeline, shown in an iframe with a link to open it
    alone; the file is copied among the static files (``_static/``) of the built HTML."""
    target = asset(b["file"], static=True)
    title = html.escape(b["title"])
    return ("```{raw} html\n"
            f'<iframe src="{target}" title="{title}" loading="eager" '
            f'style="width: 100%; height: {int(b["height"])}px; border: 0;"></iframe>\n'
            f'<p><a href="{target}">{html.escape(b["link_text"])}</a></p>\n'
            "```\n")


def block_md(b: dict, asset) -> str:
    kind = b["kind"]
    if kind == "heading":
        return f"({b['label']})=\n## {esc(b['text'])}\n"
    if kind == "para":
        return spans_md(b["spans"]) + "\n"
    if kind == "list":
        return "".join(f"- {spans_md(item)}\n" for item in b["items"])
    if kind == "missing":
        return _admonition(f"Not built: {b['what']}",
                           f"{esc(b['path'])} does not exist yet; the pipeline makes it "
                           "(snakemake -j2 report).")
    if kind == "code":
        return f"````{b.get('language', 'text')}\n{b['text'].rstrip()}\n````\n"
    if kind == "math":
        return f"```{{math}}\n{b['latex']}\n```\n"
    if kind == "details":
        items = "".join(f"- {spans_md(i)}\n" for i in b["items"])
        return f"::::{{dropdown}} {esc(b['title'])}\n:class-container: details\n\n{items}::::\n"
    if kind == "table":
        return _table_md(b, asset)
    if kind == "figure":
        return _figure_md(b, asset)
    if kind == "embed":
        return _embed_md(b, asset)
    raise ValueError(f"unknown block kind {kind!r}")


def write_myst(ctx, pages: list[dict], src: Path, meta: dict) -> None:
    """Pages as ``src/<label>.md``, images and tables under ``src/assets/``."""
    def asset(rel: str, static: bool = False) -> str:
        if static:  # copied as it is into the HTML, never read by Sphinx
            copy_if_changed(ctx.root / rel, src / "_static" / rel)
            return f"_static/{rel}"
        copy_if_changed(ctx.root / rel, src / "assets" / rel)
        return f"assets/{rel}"

    for p in pages:
        body = "\n".join(block_md(b, asset) for b in p["blocks"])
        write_if_changed(src / f"{p['label']}.md", f"({p['label']})=\n# {esc(p['title'])}\n\n"
                         f"{body}")
    chapters = []
    for p in pages[1:]:
        entry = {"file": p["label"]}
        nbs = p.get("notebooks") or []
        if nbs:
            entry["sections"] = []
            for nb, title in zip(nbs, p.get("notebook_titles") or nbs, strict=True):
                target = "notebooks/" + nb.removeprefix("results/notebooks/")
                write_if_changed(src / target, titled_notebook(ctx.root / nb, title))
                entry["sections"].append({"file": target.removesuffix(".ipynb")})
        chapters.append(entry)
    toc = {"format": "jb-book", "root": pages[0]["label"], "chapters": chapters}
    write_if_changed(src / "_toc.yml", yaml.safe_dump(toc, sort_keys=False))
    write_if_changed(src / "_config.yml", yaml.safe_dump(book_config(meta), sort_keys=False))
    write_if_changed(src / "_static" / "custom.css", CSS.read_text(encoding="utf-8"))


def titled_notebook(path: Path, title: str) -> str:
    """An executed notebook with ``title`` as its first heading (its page title in the book).

    The notebooks' sources share one title per notebook file (a chapter-4 notebook runs
    once per family and model); the copy in the book names both. Outputs are untouched.
    """
    nb = json.loads(path.read_text(encoding="utf-8"))
    cells = nb.get("cells", [])
    first = next((c for c in cells if c.get("cell_type") == "markdown"), None)
    heading_line = f"# {title}"
    if first is None:
        cells.insert(0, {"cell_type": "markdown", "metadata": {}, "source": heading_line})
    else:
        first = copy.deepcopy(first)
        src = first["source"] if isinstance(first["source"], str) else "".join(first["source"])
        lines = src.splitlines()
        old = next((i for i, ln in enumerate(lines) if ln.startswith("# ")), None)
        if old is None:
            lines.insert(0, heading_line)
        else:
            lines[old] = heading_line + "\n\n" + lines[old][2:].strip()
        first["source"] = "\n".join(lines)
        cells[cells.index(next(c for c in cells if c.get("cell_type") == "markdown"))] = first
    return json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
