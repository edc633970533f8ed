"""The report's prose as a reader sees it, and what it must not contain.

`prose_of` reads the text of one built HTML page's article as a reader meets it:
headings, paragraphs, list items, table cells, captions and collapsible details, without
code (``<pre>``, ``<code>``: file paths, commands), mathematics, notebook code and outputs,
and quotations of the thesis (its words are quoted as printed). `problems` lists, for
that text, code names (`cyclimb.report.labels.code_identifiers`, plus any
``name_with_underscore=value``), sentences that start in lower case, and a number glued
to the next word ("75Ten").
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

from cyclimb.report.labels import code_identifiers

#: Elements whose text is not prose.
SKIP_TAGS = {"pre", "code", "script", "style", "math", "svg", "kbd", "samp", "button",
             "nav", "select", "option", "template"}
#: Classes whose element's text is not prose (notebook code and outputs, MathJax).
SKIP_CLASSES = {"cell_input", "cell_output", "math", "MathJax", "headerlink",
                "toctree-toggle", "highlight"}
#: Elements that end a run of text (a reader sees a new line).
BLOCK_TAGS = {"p", "li", "td", "th", "h1", "h2", "h3", "h4", "h5", "h6", "caption",
              "figcaption", "dt", "dd", "summary", "div", "section", "tr", "table", "ul",
              "ol", "details", "blockquote", "br", "span.caption-text"}
#: Inline elements whose text is left out but stands for a word of the sentence.
INLINE_CODE = {"code", "kbd", "samp", "math"}
VOID = {"br", "img", "hr", "meta", "link", "input", "col", "source", "wbr"}

#: Abbreviations after which a lower-case word does not start a sentence.
ABBREVIATIONS = ("e.g", "i.e", "eq", "eqs", "Eq", "Eqs", "Fig", "Figs", "fig", "al", "vs",
                 "cf", "approx", "no", "p", "etc", "min", "max", "resp", "ca", "St")

_QUOTE = re.compile(r"\u201c[^\u201d]*\u201d|\"[^\"]*\"|\u2018[^\u2019]*\u2019")
_GLUED = re.compile(r"\b\d+[A-Z][a-z]{2,}")
_KEY_VALUE = re.compile(r"\b[A-Za-z]+_[A-Za-z0-9_]+=\S")


class _Article(HTMLParser):
    """Text runs of the page's article, one per block element, prose only."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.runs: list[str] = []
        self.current: list[str] = []
        self.stack: list[tuple[str, bool]] = []  # (tag, skipping)
        self.in_article = 0

    def _skipping(self) -> bool:
        return any(s for _, s in self.stack)

    def _flush(self):
        text = " ".join("".join(self.current).split())
        if text:
            self.runs.append(text)
        self.current = []

    def handle_starttag(self, tag, attrs):
        if tag in VOID:
            if tag == "br":
                self._flush()
            return
        a = dict(attrs)
        classes = set((a.get("class") or "").split())
        if tag == "article":
            self.in_article += 1
        skip = tag in SKIP_TAGS or bool(classes & SKIP_CLASSES)
        if tag in BLOCK_TAGS:
            self._flush()
        if tag in INLINE_CODE and self.in_article and not self._skipping():
            self.current.append(" CODE ")  # a reader sees a word here, not a gap
        self.stack.append((tag, skip))

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        while self.stack:
            t, _ = self.stack.pop()
            if t == tag:
                break
        if tag in BLOCK_TAGS:
            self._flush()
        if tag == "article":
            self.in_article -= 1

    def handle_data(self, data):
        if self.in_article and not self._skipping():
            self.current.append(data)


def prose_of(html: str) -> list[str]:
    """The prose runs (one per paragraph, item, cell, heading) of one HTML page."""
    p = _Article()
    p.feed(html)
    p._flush()
    return [_QUOTE.sub("\u201c\u201d", r) for r in p.runs]


def _identifier_pattern():
    names = sorted(code_identifiers(), key=len, reverse=True)
    return re.compile(r"(?<![\w/.\-])(" + "|".join(re.escape(n) for n in names)
                      + r")(?![\w])")


_IDS = _identifier_pattern()
_LOWER_START = re.compile(r"(?:^|(?<=[.!?:;]\s)|(?<=[.!?]\u201d\s))([a-z]\w*)")
_SENTENCE_BREAK = re.compile(r"(\S+)([.!?])\s+([a-z][\w-]*)")


def lowercase_starts(run: str) -> list[str]:
    """Sentences of ``run`` that start with a lower-case letter (after ". ", "! ", "? ")."""
    out = []
    for m in _SENTENCE_BREAK.finditer(run):
        before = m.group(1)
        word = before.rstrip(".").split("(")[-1]
        if before.endswith(("..", "\u2026")):
            continue  # an ellipsis inside a quotation
        if m.group(2) == "!" and before[-1:].isdigit():
            continue  # a factorial ("3! orders")
        if word in ABBREVIATIONS or re.fullmatch(r"[A-Za-z]", word) \
                or re.search(r"\d\.$", before + m.group(2)) and m.group(2) == "." \
                and re.fullmatch(r"[\d.]+", before):
            continue
        out.append(f"...{before}{m.group(2)} {m.group(3)}...")
    return out


def problems(runs: list[str], *, first_lower: bool = True) -> list[str]:
    """Code names, lower-case sentence starts and glued numbers in the prose ``runs``."""
    out = []
    for run in runs:
        for m in _IDS.finditer(run):
            out.append(f"code name {m.group(1)!r} in: {run[:140]!r}")
        for m in _KEY_VALUE.finditer(run):
            out.append(f"code name=value {m.group(0)!r} in: {run[:140]!r}")
        for s in lowercase_starts(run):
            out.append(f"sentence starts in lower case {s!r} in: {run[:140]!r}")
        for m in _GLUED.finditer(run):
            out.append(f"number glued to a word {m.group(0)!r} in: {run[:140]!r}")
    return out
