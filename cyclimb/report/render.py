"""Writing the report's pages (see `cyclimb.report.build`) as MyST and typst, and compiling them.

- HTML: MyST markdown pages + ``_config.yml`` + ``_toc.yml`` for Jupyter Book 1 (Sphinx,
  myst-nb with notebook execution off), built by ``jupyter-book build``. Only local
  extensions are loaded (no intersphinx, no thebe, no widget or MathJax CDN), so the book
  builds offline and opens from the file system.
- PDF: the pages as ``report.json`` beside a copy of the typst template
  ``report/report.typ``, compiled with the ``typst`` package using its embedded fonts only,
  so every machine sets the same glyphs. Missing glyphs (typst draws the ``.notdef`` box
  and only says so in the PDF) are found by `pdf_notdef` and fail the build.

Files are rewritten only when their content changes, so Sphinx rereads only changed pages.
"""

from __future__ import annotations

import copy
import html
import json
import os
import re
import shutil
import subprocess
import sys
import zlib
from html.parser import HTMLParser
from pathlib import Path

import yaml

from cyclimb import io
from cyclimb.io.files import REPO_DIR

from .maths import to_typst

TEMPLATE = REPO_DIR / "report" / "report.typ"
CSS = REPO_DIR / "report" / "custom.css"
EXTENSIONS = ["myst_nb", "jupyter_book", "sphinx_comments", "sphinx_external_toc",
              "sphinx_design", "sphinx_book_theme", "cyclimb.report.maths"]


class ReportBuildError(RuntimeError):
    """A compiler failed or warned (in strict mode)."""


def write_if_changed(path: Path, data: str | bytes) -> bool:
    """Write ``data`` to ``path`` unless it already holds exactly that; True if written."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if path.exists() and path.read_bytes() == raw:
        return False
    with io.atomic_path(path, parents=True) as tmp:
        tmp.write_bytes(raw)
    return True


def copy_if_changed(source: Path, target: Path) -> None:
    if target.exists() and target.stat().st_size == source.stat().st_size \
            and target.read_bytes() == source.read_bytes():
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, target)


# -- MyST ----------------------------------------------------------------------------------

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


def book_config(meta: dict) -> dict:
    return {
        "title": meta["title"], "author": "cyclimb", "copyright": "",
        "only_build_toc_files": True, "exclude_patterns": ["assets/**", "_build"],
        "execute": {"execute_notebooks": "off"},
        "parse": {"myst_enable_extensions": ["colon_fence"]},
        "html": {"use_repository_button": False, "use_issues_button": False,
                 "use_edit_page_button": False, "extra_footer": "",
                 "use_multitoc_numbering": False},
        "latex": {"use_jupyterbook_latex": False},
        "launch_buttons": {"thebe": False, "binderhub_url": "", "colab_url": ""},
        "sphinx": {"config": {
            "extensions": EXTENSIONS, "numfig": False, "smartquotes": False,
            "html_show_copyright": False, "html_show_sphinx": False,
            "html_copy_source": False, "html_show_sourcelink": False,
            "html_static_path": ["_static"], "html_css_files": ["custom.css"],
            "nb_ipywidgets_js": {}, "html_context": {"default_mode": "light"},
            "suppress_warnings": ["myst.domains"], "html_math_renderer": "mathml",
            "html_theme_options": {"search_bar_text": "Search the report",
                                   "use_download_button": False,
                                   "use_fullscreen_button": False,
                                   "path_to_docs": "", "repository_url": ""},
        }},
    }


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


def jupyter_book(src: Path, out_dir: Path, *, strict: bool = True) -> Path:
    """``jupyter-book build src --path-output out_dir``; returns the HTML index."""
    cmd = [sys.executable, "-c", "from jupyter_book.cli.main import main; main()",
           "build", str(src), "--path-output", str(out_dir), "--builder", "html"]
    if strict:
        cmd += ["-W", "-n", "--keep-going"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    log = out_dir / "_build" / "jupyter-book.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    log.write_text(proc.stdout + proc.stderr)
    html = out_dir / "_build" / "html"
    if proc.returncode != 0:
        warnings = [ln for ln in (proc.stdout + proc.stderr).splitlines()
                    if "WARNING" in ln or "ERROR" in ln or "Error" in ln]
        raise ReportBuildError(f"jupyter-book build failed ({log}):\n" +
                               "\n".join(warnings[-20:]))
    remote = external_resources(html)
    if strict and remote:
        raise ReportBuildError(f"the HTML loads remote resources (not offline): {remote[:5]}")
    return html / "index.html"


class _Resources(HTMLParser):
    def __init__(self):
        super().__init__()
        self.urls: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        url = a.get("src") if tag in ("script", "img", "iframe", "source") else \
            a.get("href") if tag == "link" else None
        if url and re.match(r"(https?:)?//", url):
            self.urls.append(url)


def external_resources(html_dir: Path) -> list[str]:
    """Remote URLs that pages of ``html_dir`` load (scripts, styles, images)."""
    urls = []
    for page in sorted(html_dir.rglob("*.html")):
        parser = _Resources()
        parser.feed(page.read_text(encoding="utf-8"))
        urls += [f"{page.relative_to(html_dir)}: {u}" for u in parser.urls]
    return urls


# -- typst ---------------------------------------------------------------------------------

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


def pdf_streams(data: bytes, *, images: bool = True) -> list[bytes]:
    """Every Flate-decoded stream of a PDF (those that do not decode are left out);
    ``images=False`` leaves out image XObjects (raw pixels can look like text operators)."""
    out = []
    for m in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        if not images:
            head = data[max(0, m.start() - 600):m.start()]
            if b"/Image" in head[head.rfind(b" obj"):]:
                continue
        try:
            out.append(zlib.decompress(m.group(1)))
        except zlib.error:
            continue
    return out


def pdf_pages(data: bytes) -> int:
    """Number of page objects (``/Type /Page``) in a PDF, object streams included."""
    pat = rb"/Type\s*/Page(?![a-zA-Z])"
    return len(re.findall(pat, data)) + sum(len(re.findall(pat, s)) for s in pdf_streams(data)
                                            if b"/Type" in s and b"BT" not in s)


def _pdf_string_bytes(s: bytes) -> bytes:
    out, i = bytearray(), 0
    while i < len(s):
        c = s[i]
        if c == 0x5C:  # backslash escape
            m = re.match(rb"\\([0-7]{1,3}|.)", s[i:], re.S)
            e = m.group(1)
            out += bytes([int(e, 8)]) if e[:1].isdigit() else \
                {b"n": b"\n", b"r": b"\r", b"t": b"\t", b"b": b"\b", b"f": b"\f"}.get(e, e)
            i += len(m.group(0))
        else:
            out.append(c)
            i += 1
    return bytes(out)


def pdf_notdef(data: bytes) -> int:
    """Glyphs drawn as ``.notdef`` (glyph id 0) in a PDF whose fonts are all Identity-H.

    typst writes every font as a CID font with 2-byte glyph ids, and a character that no
    font covers as glyph 0; this counts the 0x0000 ids in the text strings of the page
    content streams.
    """
    count = 0
    for s in pdf_streams(data, images=False):
        if b"BT" not in s:
            continue
        for text in re.findall(rb"BT(.*?)ET", s, re.S):
            for lit in re.findall(rb"\(((?:\\.|[^\\)])*)\)", text, re.S):
                raw = _pdf_string_bytes(lit)
                count += sum(1 for i in range(0, len(raw) - 1, 2) if raw[i:i + 2] == b"\0\0")
            for hexs in re.findall(rb"<([0-9A-Fa-f\s]+)>", text):
                h = re.sub(rb"\s", b"", hexs)
                count += sum(1 for i in range(0, len(h) - 3, 4) if h[i:i + 4] == b"0000")
    return count
