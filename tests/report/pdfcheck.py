"""Test helper: is the PDF readable? Overprinted and overfull text, from the glyphs' positions.

typst warns about some layout problems but not about text that runs out of a table cell
into its neighbour, or off the page. `overprinted` reads every glyph's box with
pdfplumber (pdfminer) and reports, per page, glyphs whose boxes overlap another glyph's
(two texts printed over each other) and glyphs outside the page. `past_text_block`
reports tables (their rules and cell text) and any other text wider than the text block
of ``report/report.typ`` (the page less its side margins, `MARGIN_X_PT`). Figures
embedded as images carry no text, so only the report's own text is checked. `page_count`
counts the pages as pdfplumber reads them (a reader independent of typst).
"""

from __future__ import annotations

import functools
import os
from collections import defaultdict
from dataclasses import dataclass

__all__ = ["MARGIN_X_PT", "Problem", "overprinted", "page_count", "past_text_block"]

# Two glyphs overprint when their centres are closer than this share of the narrower
# (horizontally) and the shorter (vertically) glyph [1]: a kerned pair (".”") or a
# subscript sits beside its neighbour, a text set over another lands on it.
CENTRE = 0.4
CELL_PT = 12.0  # spatial-hash cell size [pt]: larger than any glyph of the report
#: Side margin of the report's pages [pt]: ``margin: (x: 1.8cm)`` in report/report.typ.
MARGIN_X_PT = 1.8 / 2.54 * 72
TOLERANCE_PT = 1.0  # a table rule's half stroke width and rounding


@dataclass(frozen=True)
class Problem:
    """One layout problem: page (1-based), what, and the text involved."""

    page: int
    kind: str  # "overlap", "off page" or "past the text block"
    text: str

    def __str__(self) -> str:
        return f"page {self.page}: {self.kind}: {self.text!r}"


def _overprints(a, b) -> bool:
    """Do glyph boxes ``a`` and ``b`` (pdfplumber chars) sit on top of each other?"""
    wide = min(a["x1"] - a["x0"], b["x1"] - b["x0"])
    tall = min(a["bottom"] - a["top"], b["bottom"] - b["top"])
    dx = abs((a["x0"] + a["x1"]) - (b["x0"] + b["x1"])) / 2
    dy = abs((a["top"] + a["bottom"]) - (b["top"] + b["bottom"])) / 2
    return wide > 0 and tall > 0 and dx < CENTRE * wide and dy < CENTRE * tall


def _page_problems(number: int, page, limit: int) -> list[Problem]:
    chars = [c for c in page.chars if c["text"].strip() and c["x1"] > c["x0"]]
    out: list[Problem] = []
    for c in chars:
        if c["x0"] < -0.5 or c["x1"] > page.width + 0.5 or c["top"] < -0.5 \
                or c["bottom"] > page.height + 0.5:
            out.append(Problem(number, "off page", c["text"]))
            break
    grid = defaultdict(list)
    for i, c in enumerate(chars):
        grid[(int(c["x0"] // CELL_PT), int(c["top"] // CELL_PT))].append(i)
    seen = set()
    for i, c in enumerate(chars):
        gx, gy = int(c["x0"] // CELL_PT), int(c["top"] // CELL_PT)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in grid.get((gx + dx, gy + dy), ()):
                    if j <= i or (i, j) in seen:
                        continue
                    seen.add((i, j))
                    if _overprints(c, chars[j]):
                        line = [d["text"] for d in chars
                                if abs(d["top"] - c["top"]) < 2 and abs(d["x0"] - c["x0"]) < 60]
                        out.append(Problem(number, "overlap", "".join(line)[:60]))
                        if len(out) >= limit:
                            return out
    return out


def overprinted(pdf: str | os.PathLike, *, limit_per_page: int = 3) -> list[Problem]:
    """Every page's overprinted or off-page text (at most ``limit_per_page`` each)."""
    return [problem for number, page in enumerate(_pages(pdf), start=1)
            for problem in _page_problems(number, page, limit_per_page)]


def page_count(pdf: str | os.PathLike) -> int:
    import pdfplumber

    with pdfplumber.open(pdf) as doc:
        return len(doc.pages)


def _past_block(number: int, page, margin: float, limit: int) -> list[Problem]:
    left, right = margin - TOLERANCE_PT, page.width - margin + TOLERANCE_PT
    out: list[Problem] = []
    rules = [e for e in (*page.lines, *page.rects) if e["x1"] - e["x0"] > 0.5
             or e["bottom"] - e["top"] > 0.5]
    for e in rules:
        if e["x0"] < left or e["x1"] > right:
            out.append(Problem(number, "past the text block",
                               f"a table rule from x = {e['x0']:.0f} to {e['x1']:.0f} pt "
                               f"(text block {margin:.0f}-{page.width - margin:.0f} pt)"))
            break
    wide = [c for c in page.chars if c["text"].strip() and (c["x0"] < left or c["x1"] > right)]
    for c in wide[:limit]:
        line = "".join(d["text"] for d in page.chars if abs(d["top"] - c["top"]) < 2)
        out.append(Problem(number, "past the text block", line[:60]))
    return out[:limit]


def past_text_block(pdf: str | os.PathLike, *, margin_pt: float = MARGIN_X_PT,
                    limit_per_page: int = 3) -> list[Problem]:
    """Table rules and text of every page that reach past the text block (the page less
    ``margin_pt`` each side): a table wider than the column, a cell's long word run out."""
    return [problem for number, page in enumerate(_pages(pdf), start=1)
            for problem in _past_block(number, page, margin_pt, limit_per_page)]


@dataclass(frozen=True)
class _Page:
    """What the checks read of one page: its size [pt], glyphs, lines and rectangles
    (pdfplumber's objects)."""

    width: float
    height: float
    chars: list
    lines: list
    rects: list


def _pages(pdf: str | os.PathLike) -> tuple[_Page, ...]:
    """Every page of ``pdf`` as pdfplumber reads it, read once per version of the file
    (the checks of one build share one reading)."""
    st = os.stat(pdf)
    return _read_pages(os.path.abspath(pdf), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=4)
def _read_pages(path: str, mtime_ns: int, size: int) -> tuple[_Page, ...]:
    import pdfplumber

    pages = []
    with pdfplumber.open(path) as doc:
        for page in doc.pages:
            pages.append(_Page(page.width, page.height, page.chars, page.lines, page.rects))
            page.flush_cache()
    return tuple(pages)
