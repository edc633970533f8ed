"""The rendered report, read as a reader would: on a small fixture checkout.

The fixture has two drawn figures, one figure whose image is missing, a tiny figure index,
claims and stats tables and one executed notebook, and no validation, uncertainty or
animation outputs (those must show as "not built"). One build (HTML and PDF) is shared.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import shutil
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from cyclimb.io.files import REPO_DIR, sha256  # noqa: E402
from cyclimb.report import book, myst, pdf_glyphs, typst_doc  # noqa: E402
from cyclimb.report import build as report  # noqa: E402
from cyclimb.report.output import ReportBuildError  # noqa: E402
from tests.report import pdfcheck  # noqa: E402

EPOCH = 1700000000  # 2023-11-14 22:13:20 UTC
FIXTURE_FIGURES = ("fig3_01", "fig4_01a", "fig4_66", "fig7_01")


def _png(path: Path, label: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(2, 1.5), dpi=50)
    ax.plot([0, 1], [0, 1])
    ax.set_title(label)
    fig.savefig(path)
    plt.close(fig)


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def _verdict_tables(root: Path) -> None:
    """The verdict tables the claims step writes beside ``claims_results.csv``."""
    import pandas as pd

    from cyclimb import io as cio
    from cyclimb.evidence.claim_verdicts import verdict_tables

    res = pd.read_csv(root / "results/claims/claims_results.csv", dtype=str).fillna("")
    verdicts, differing = verdict_tables(res)
    cio.write_csv(verdicts, root / "results/claims/verdicts.csv")
    cio.write_csv(differing, root / "results/claims/differing_readings.csv")


def _claims_results(root: Path) -> dict:
    """Synthetic results for every claim of the real ledger: known verdict counts.

    printed: the first 30 claims reproduce, the rest do not (one reading, 100 %);
    consistent: 100 % cannot be tested; at 80 % (its default reading, marked
    ``default_reading``) the first 20 reproduce, the next 10 are partly, the rest do not;
    at 72 % claim 0 is partly (a reading that changes the verdict).
    """
    with (REPO_DIR / "data" / "claims.csv").open(newline="", encoding="utf-8") as fh:
        ids = [r["id"] for r in csv.DictReader(fh)]
    rows = ["claim_id,model,reading,options,figure_saddle_pct,default_reading,value,verdict,"
            "substitution"]
    for i, cid in enumerate(ids):
        rows.append(f"{cid},printed,defaults; saddle_pct=100,defaults,100,True,x=1 (all 5),"
                    + ("reproduces" if i < 30 else "does not") + ",")
        rows.append(f"{cid},consistent,defaults; saddle_pct=100,defaults,100,False,,"
                    "cannot be tested here,")
        v80 = "reproduces" if i < 20 else "partly" if i < 30 else "does not"
        rows.append(f"{cid},consistent,defaults; saddle_pct=80,defaults,80,True,x=2,{v80},")
        rows.append(f"{cid},consistent,defaults; saddle_pct=72,defaults,72,False,x=3,"
                    + ("partly" if i == 0 else v80) + ",")
    _write(root / "results/claims/claims_results.csv", "\n".join(rows) + "\n")
    _verdict_tables(root)
    return {"ids": ids, "printed": {"reproduces": 30, "does not": len(ids) - 30},
            "consistent": {"reproduces": 20, "partly": 10, "does not": len(ids) - 30}}


def make_fixture(root: Path) -> dict:
    """A checkout with a few pipeline outputs; returns what the tests expect to see."""
    with (REPO_DIR / "data" / "figures.csv").open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh) if r["figure"] in FIXTURE_FIGURES]
    (root / "data").mkdir(parents=True)
    (root / "figures").mkdir()
    with (root / "data/figures.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    for name in ("claims.csv", "thesis_quotes.csv", "thesis_equations.csv"):
        shutil.copyfile(REPO_DIR / "data" / name, root / "data" / name)
    _write(root / "data/errata.csv", "id,equations,printed,problem,consistent_model,"
           "printed_model\nE-1,3.1,a | b,sign of *x*,fixed,as printed\n"
           "E-2,3.2,$y$,θ ≥ 0 μ² theta2_d^2 l_t,fixed,as printed\n"
           "E-BAL,3.94-3.112 as printed,joint moments,residual 1.16 times the peak,"
           "passes,fails\n")
    _write(root / "data/equations.csv", "equation,status,errata_ids,consistent_model,"
           "printed_model\n3.1,erratum,E-1,a,b\n3.2,erratum,E-2,a,b\n3.3,checked: ok,,a,b\n")
    _write(root / "config/config.yaml", "models: [printed, consistent]\n"
           "sweep:\n  saddle_pct: [80, 90]\nfigures:\n  saddle_pct: 100\n")
    _write(root / "environment/requirements.in", "numpy\npandas\n")
    _write(root / "results/sweeps/reach.csv", "model,saddle_definition,foot_reference,"
           "knee_branch,is_default,low_pct,high_pct,reachable\n"
           "printed,vertical,horizontal,minus,True,21.78,103.14,21.78-103.14 %\n"
           "consistent,vertical,horizontal,plus,True,1,82.89,1.00-82.89 %\n")
    _write(root / "results/report/headline_conditions.csv",
           "model,saddle_pct,accel_m_s2,joint,claimed_rpm\nprinted,100,0,knee,50\n"
           "printed,100,0,hip,64\nconsistent,80,0,knee,50\nconsistent,80,0,hip,64\n")
    index = [
        ("fig4_01a", "printed", "ok"),
        ("fig4_01a", "consistent", "not_reachable: saddle 100 % cannot close the linkage"),
        ("fig4_66", "printed", "reference_pending"),
        ("fig4_66", "consistent", "reference_pending"),  # image left undrawn
        ("fig3_01", "printed", "ok"),
        ("fig3_01", "consistent", "ok"),
    ]
    caption = {r["figure"]: r["caption"] for r in rows}
    with (root / "figures/index.csv").open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["figure", "model", "file", "caption", "notebook", "parameters", "status"])
        for fid, model, status in index:
            w.writerow([fid, model, f"figures/{model}/{fid}.png", caption[fid], "x", "", status])
    drawn = {"figures/printed/fig4_01a.png", "figures/consistent/fig4_01a.png",
             "figures/printed/fig4_66.png", "figures/subjects/fig3_01.png",
             "figures/report/headline_fig4_36.png"}
    for rel in drawn:
        _png(root / rel, rel)
    claims = _claims_results(root)
    _write(root / "results/stats/friedman.csv", "joint,n_subjects,chi2,pvalue,kendalls_w,"
           "mean_ranks\nknee,10,4.2,0.12,0.3,95%: 2; 75%: 1; 40%: 3\n")
    nb = {"cells": [{"cell_type": "markdown", "metadata": {}, "source": "# Profiles notebook"},
                    {"cell_type": "code", "execution_count": 1, "metadata": {},
                     "source": "print(1 + 1)",
                     "outputs": [{"output_type": "stream", "name": "stdout", "text": "2\n"}]}],
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                      "language": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    _write(root / "results/notebooks/printed/profiles.ipynb", json.dumps(nb))
    return {"captions": caption, "drawn": drawn, "claims": claims,
            "missing_panel": "figures/consistent/fig4_66.png"}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("checkout")
    expect = make_fixture(root)
    old = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = str(EPOCH)
    try:
        made = report.build(root, strict=True)
    finally:
        if old is None:
            os.environ.pop("SOURCE_DATE_EPOCH")
        else:
            os.environ["SOURCE_DATE_EPOCH"] = old
    return root, made, expect


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[tuple[str, str]] = []  # (tag, url)
        self.imgs: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href"):
            self.links.append((tag, a["href"]))
        if tag in ("img", "script") and a.get("src"):
            self.links.append((tag, a["src"]))
            if tag == "img":
                self.imgs.append(a["src"])
        if tag == "link" and a.get("href"):
            self.links.append((tag, a["href"]))

    def handle_data(self, data):
        self.text.append(data)


def parse(path: Path) -> _Page:
    p = _Page()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def pages(html_dir: Path) -> dict[Path, _Page]:
    return {p: parse(p) for p in sorted(html_dir.rglob("*.html"))
            if "_static" not in p.relative_to(html_dir).parts}  # theme templates


def text_of(page: _Page) -> str:
    return " ".join("".join(page.text).split())


def test_build_outputs_exist(built):
    root, made, _ = built
    assert made["html"] == root / "report/_build/html/index.html"
    assert made["pdf"] == root / "report/_build/report.pdf"
    assert made["html"].is_file() and made["pdf"].stat().st_size > 1000


def test_every_internal_link_and_anchor_resolves(built):
    """Every local href/src (pages, anchors, images, scripts, styles) exists, relative."""
    root, made, _ = built
    html = made["html"].parent
    parsed = pages(html)
    checked = 0
    for path, page in parsed.items():
        for tag, url in page.links:
            parts = urlsplit(url)
            if parts.scheme in ("http", "https", "mailto") or url.startswith("javascript:"):
                assert tag == "a", f"{path.name} loads remote {url}"
                continue
            assert not parts.scheme and not url.startswith("/"), \
                f"{path.name}: {url} is not relative (would break from file://)"
            target = (path.parent / unquote(parts.path)).resolve() if parts.path else path
            assert target.exists(), f"{path.relative_to(html)}: {url} -> missing {target}"
            if parts.fragment and target.suffix == ".html":
                ids = parsed[target].ids if target in parsed else parse(target).ids
                assert unquote(parts.fragment) in ids, f"{path.name}: anchor {url} missing"
            checked += 1
    assert checked > 100  # the theme alone links dozens of files: the walk ran


def test_cross_references_resolve(built):
    """Every {ref} became a link (Sphinx leaves unresolved ones as plain spans)."""
    _, made, _ = built
    html = made["html"].parent
    for path in pages(html):
        assert 'class="xref std std-ref"' not in path.read_text().replace(
            '<a class="reference internal"', ""), f"unresolved reference in {path.name}"
    index = parse(html / "index.html")
    hrefs = {u for _, u in index.links}
    assert "claims.html#claims" in hrefs
    assert "model.html#sec-reach" in hrefs and "model.html#sec-errata" in hrefs


def test_every_figure_of_the_index_appears(built):
    """Each drawn image is in its page byte for byte; an undrawn one says so."""
    root, made, expect = built
    html = made["html"].parent
    found = {}
    for path, page in pages(html).items():
        for src in page.imgs:
            f = (path.parent / unquote(src)).resolve()
            if f.suffix == ".png" and "_images" in f.parts:
                found[sha256(f)] = (path.name, text_of(page))
    for rel in expect["drawn"]:
        assert sha256(root / rel) in found, f"{rel} is not shown in the HTML"
    page_name, text = found[sha256(root / "figures/printed/fig4_01a.png")]
    assert page_name == "figures-profiles.html"
    assert expect["captions"]["fig4_01a"] in text and "Figure 4.1a" in text
    assert "not reachable: saddle 100 % cannot close the linkage" in text
    # the thesis's text about the figure, quoted from data/thesis_quotes.csv
    assert "Figures 4.1a – 4.5a are the plots of the variation of ankle joint moments" in text
    assert found[sha256(root / "figures/report/headline_fig4_36.png")][0] == "index.html"
    validation = text_of(parse(html / "figures-validation.html"))
    assert "Not built: consistent model" in validation
    assert f"not built: {expect['missing_panel']} does not exist" in validation
    assert "published curve is not available" in validation
    stats = text_of(parse(html / "statistics.html"))
    assert expect["captions"]["fig3_01"] in stats and "Friedman" in stats


def test_missing_inputs_are_visible_not_silent(built):
    _, made, _ = built
    html = made["html"].parent
    summary = text_of(parse(html / "index.html"))
    for path in ("results/validation/*/constant_power_minima.csv",
                 "results/uncertainty/*/claims.csv", "figures/uncertainty/fig7_01.png",
                 "figures/animation/linkage_printed.gif"):
        assert path in summary, f"{path} not listed as not built"
    assert "Not built: Published values" in text_of(parse(html / "validation.html"))
    assert "Not built: printed model" in text_of(parse(html / "explorer.html"))


def test_first_page_states_the_verdict_from_the_tables(built):
    """Verdict sentences and counts per model under the default reading (fixture's known
    counts); findings linked to their evidence; the glossary defines each verdict."""
    _, made, expect = built
    html = made["html"].parent
    summary = text_of(parse(html / "index.html"))
    n = len(expect["claims"]["ids"])
    p, c = expect["claims"]["printed"], expect["claims"]["consistent"]
    assert summary.startswith("Does the thesis reproduce?")
    assert (f"fewer than half of its {n} claims hold under either model ({p['reproduces']} "
            f"under the printed model, {c['reproduces']} under the consistent model; "
            f"{p['does not']} and {c['does not']} are contradicted)") in summary
    # consistent at its default reading (80 %), not at 100 % where nothing is testable
    assert "consistent model at 80 %" in summary
    assert re.search(rf"partly {0} {c['partly']}", summary)
    assert "The printed moments (eqs 3.94-3.112 as printed) fail the power balance" in summary
    assert re.search(r"Read as the vertical hip height \(Table 4\.1\)"
                     r"(?: \(its default reading\))?, the consistent model closes the "
                     r"linkage of Table 4\.1 from 1 % to "
                     r"82\.89 % .* 90 % cannot be reached", summary)
    for word in ("reproduces:", "partly:", "does not:", "cannot be tested here:"):
        assert word in summary
    # markdown-special characters of the data come through literally; names as symbols
    model = text_of(parse(html / "model.html"))
    assert "a | b" in model and "sign of *x*" in model and "θ ≥ 0 μ² θ̇₂² lₜ" in model


def test_claims_page_has_every_claim_once_per_row(built):
    _, made, expect = built
    html = made["html"].parent
    text = text_of(parse(html / "claims.html"))
    for cid in expect["claims"]["ids"]:
        assert cid in text, f"claim {cid} is not on the claims page"
    assert len(expect["claims"]["ids"]) == 96  # the ledger of data/claims.csv
    # each row: a verdict badge and the value in words; the readings that change the
    # verdict counted in the row and named in its collapsed detail
    body = (html / "claims.html").read_text(encoding="utf-8")
    assert body.count(" sd-badge ") >= 2 * 96
    assert "2 of 2 other readings differ" in text
    assert "Cannot be tested here under the default reading at 100 %." in text
    assert "Partly under the default reading at 72 %." in text
    assert body.count("<details") >= 96
    # the verdicts that are no test of the model are counted apart
    assert "counted apart: 0 not diagnostic, 0 cannot be tested here" in text


def _tables(path: Path) -> list[int]:
    html = path.read_text(encoding="utf-8")
    return [len(re.findall(r"<tr\b", t)) - 1 for t in re.findall(r"<table.*?</table>", html, re.S)]


def test_page_shape_prose_first_short_tables_captioned_figures(built):
    """Every page: prose before its first table; no table over 40 rows; every figure
    with a caption (STYLE.md section 10)."""
    _, made, _ = built
    html = made["html"].parent
    checked = 0
    for path in sorted(html.glob("*.html")):
        if path.stem in ("genindex", "search"):
            continue
        body = path.read_text(encoding="utf-8")
        article = body[body.find("<article"):body.rfind("</article>")]
        rows = _tables(path)
        assert all(r <= 40 for r in rows), f"{path.name}: a table of {max(rows)} rows"
        first_table, first_p = article.find("<table"), article.find("<p>")
        if first_table >= 0:
            assert 0 <= first_p < first_table, f"{path.name}: a table before any prose"
        for fig in re.findall(r"<figure.*?</figure>", article, re.S):
            cap = re.search(r"<figcaption>(.*?)</figcaption>", fig, re.S)
            assert cap and re.sub(r"<[^>]+>", "", cap.group(1)).strip(), \
                f"{path.name}: a figure without a caption"
            checked += 1
    assert checked >= 5


def test_model_page_sets_equations_as_mathematics(built):
    _, made, _ = built
    model = (made["html"].parent / "model.html").read_text(encoding="utf-8")
    assert model.count("<math") >= 12  # the derivation summary, one per equation
    model_text = text_of(parse(made["html"].parent / "model.html"))
    assert "Eq. (3.17a): loop closure" in model_text and "thesis line" not in model_text


def test_executed_notebooks_are_titled_by_family_and_model(built):
    _, made, _ = built
    text = text_of(parse(made["html"].parent / "notebooks/printed/profiles.html"))
    assert text.startswith("Chapter 4 figures: moments over the crank cycle, printed model")


def test_colophon(built):
    root, made, _ = built
    text = text_of(parse(made["html"].parent / "colophon.html"))
    assert "2023-11-14 22:13:20 UTC; source: SOURCE_DATE_EPOCH" in text
    assert "not a git checkout" in text
    assert sha256(root / "data/figures.csv") in text
    inputs = (root / "results/report/inputs.csv").read_text()
    assert sha256(root / "figures/printed/fig4_01a.png") in inputs
    import numpy

    assert re.search(rf"numpy {re.escape(numpy.__version__)}\b", text)
    assert f"numpy,{numpy.__version__}" in (root / "results/report/packages.csv").read_text()
    assert "saddle_pct: [80, 90]" in text


def test_html_loads_nothing_remote(built):
    _, made, _ = built
    assert book.external_resources(made["html"].parent) == []


def _query(src: Path, root: Path, selector: str):
    import typst

    return json.loads(typst.query(str(src / "report.typ"), selector, root=str(root),
                                  ignore_system_fonts=True))


def test_pdf_pages_figures_and_glyphs(built):
    root, made, expect = built
    data = made["pdf"].read_bytes()
    src = root / "results/report_src"
    n_pages = pdfcheck.page_count(made["pdf"])
    (typst_pages,) = [m["value"] for m in _query(src, root, "<report-pages>")]
    assert n_pages == typst_pages
    sections = [m["value"] for m in _query(src, root, "<report-section>")]
    labels = [s["label"] for s in sections]
    html = made["html"].parent
    assert set(labels) == {p.stem for p in html.glob("*.html")} - {"genindex", "search"}
    starts = [s["page"] for s in sections]
    assert starts[0] == 2 and all(b > a for a, b in zip(starts, starts[1:], strict=False))
    # title + one page per section; the model page's errata and equations run longer
    assert len(sections) + 1 <= n_pages <= len(sections) + 20
    figures = {m["value"] for m in _query(src, root, "<report-figure>")}
    assert {f"fig-{f.replace('_', '-')}" for f in FIXTURE_FIGURES} <= figures
    images = [m["value"] for m in _query(src, root, "<report-image>")]
    assert sorted(images) == sorted("/" + r for r in expect["drawn"])
    assert pdf_glyphs.pdf_notdef(data) == 0
    assert {"model", "claims"} <= set(labels) and labels[0] == "index"
    if shutil.which("pdfinfo"):  # an independent reader, where poppler is installed
        import subprocess

        info = subprocess.run(["pdfinfo", str(made["pdf"])], capture_output=True, text=True)
        assert re.search(rf"Pages:\s+{n_pages}\b", info.stdout)


def test_pdf_has_no_overprinted_or_overfull_text(built):
    """Glyph boxes of every page: none printed over another, none off the page."""
    _, made, _ = built
    assert pdfcheck.overprinted(made["pdf"]) == []


def test_overprint_detector_finds_overprinted_and_overfull_text(tmp_path):
    """The check can fail: two texts placed on one spot, and a word run off the page."""
    import typst

    (tmp_path / "t.typ").write_text(
        '#set text(font: "Libertinus Serif")\nFirst line of text.\n'
        "#place(top + left, dx: 0pt, dy: 0pt)[First line of text.]\n\n"
        "#place(top + left, dx: 2pt, dy: 0pt)[Second line overprinted here]\n"
        "#place(top + left, dy: 3cm)[#text(size: 40pt)[Anunbreakablewordrunsoffthepage]]\n")
    bad = tmp_path / "bad.pdf"
    bad.write_bytes(typst.compile(str(tmp_path / "t.typ"), ignore_system_fonts=True))
    kinds = {p.kind for p in pdfcheck.overprinted(bad)}
    assert kinds == {"overlap", "off page"}
    (tmp_path / "g.typ").write_text('#set text(font: "Libertinus Serif")\n'
                                    'Kerned “quotes.” and $F_(f x) = F_R cos q_1$ are fine.\n')
    good = tmp_path / "good.pdf"
    good.write_bytes(typst.compile(str(tmp_path / "g.typ"), ignore_system_fonts=True))
    assert pdfcheck.overprinted(good) == []


def test_notdef_detector_finds_a_missing_glyph(tmp_path):
    """The glyph check can fail: a CJK character is in none of typst's embedded fonts."""
    import typst

    (tmp_path / "t.typ").write_text('#set text(font: "Libertinus Serif")\nok 中 ok\n')
    bad = typst.compile(str(tmp_path / "t.typ"), ignore_system_fonts=True)
    (tmp_path / "t.typ").write_text('#set text(font: "Libertinus Serif")\nok θ ≥ μ² ok\n')
    good = typst.compile(str(tmp_path / "t.typ"), ignore_system_fonts=True)
    assert pdf_glyphs.pdf_notdef(bad) == 1
    assert pdf_glyphs.pdf_notdef(good) == 0
    assert pdfcheck.page_count(io.BytesIO(good)) == 1


def test_typst_warning_fails_a_strict_build(tmp_path):
    (tmp_path / "report.typ").write_text('#set text(font: "No Such Font")\nx\n')
    with pytest.raises(ReportBuildError, match="unknown font"):
        typst_doc.typst_pdf(tmp_path, tmp_path, tmp_path / "r.pdf", epoch=0)
    assert not (tmp_path / "r.pdf").exists()


def test_rebuild_is_byte_stable_and_touches_nothing(built):
    """Same inputs: no source file rewritten (Sphinx rereads nothing), same PDF bytes."""
    root, made, _ = built
    src = root / "results/report_src"
    before = {p: p.stat().st_mtime_ns for p in src.rglob("*") if p.is_file()}
    pdf = made["pdf"].read_bytes()
    os.environ["SOURCE_DATE_EPOCH"] = str(EPOCH)
    try:
        again = report.build(root, html=False, strict=True)
    finally:
        os.environ.pop("SOURCE_DATE_EPOCH")
    after = {p: p.stat().st_mtime_ns for p in src.rglob("*") if p.is_file()}
    assert after == before
    assert again["pdf"].read_bytes() == pdf


@pytest.mark.slow
def test_markdown_escape_round_trips():
    """Any text escaped by `esc` renders as exactly that text (CommonMark inline)."""
    from hypothesis import given, settings
    from hypothesis import strategies as st
    from markdown_it import MarkdownIt

    md = MarkdownIt("commonmark")

    @settings(max_examples=300, deadline=None)
    @given(st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs", "Cc")),
                   min_size=1, max_size=40))
    def check(s):
        s = " ".join(s.split())
        if not s:
            return
        import html

        out = md.renderInline(myst.esc(s))
        assert html.unescape(out) == s

    check()


def test_notdef_count_skips_image_pixels():
    import zlib

    fake = zlib.compress(b"BT (\0\0\0A) Tj ET")  # glyph 0 then glyph 0x0041
    image = b"5 0 obj\n<</Type/XObject/Subtype/Image/Length 9>>\nstream\n" + fake + \
        b"\nendstream\nendobj\n"
    content = b"6 0 obj\n<</Length 9>>\nstream\n" + fake + b"\nendstream\nendobj\n"
    # raw pixels can hold "BT", "(" and zero bytes; only page content counts
    assert pdf_glyphs.pdf_notdef(image) == 0
    assert pdf_glyphs.pdf_notdef(content) == 1


def test_published_values_lead_and_closing_note(tmp_path):
    """The validation page leads with primary-only counts (analogues apart), fig8_01, one
    verdict per value and the sensitivity counts; its closing note lists each value with
    its verdict and how many other comparisons would flip it (from the tables)."""
    with (REPO_DIR / "data" / "figures.csv").open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh) if r["figure"] == "fig8_01"]
    (tmp_path / "data").mkdir()
    base = tmp_path / "results/validation/consistent"
    cols = ("verdict_unit,ids,quantity,comparison_kind,published,reading,load,power,"
            "model_value,verdict,why,passes_at_W,fails_at_W\n")
    _write(base / "published_summary.csv", cols
           + "a,a,cadence of least knee moment,same quantity,105 rpm,R,L,not stated,,"
             "undetermined: the source states no power,w,75-100 W,\"25-50, 125-600 W\"\n"
           + "b,b,share of knee extensors,same quantity,39 %,R,L,60 W per leg,41.5 %,"
             "reproduces,w,,\n"
           + "c,c,share of knee flexors,same quantity,10 %,R,L,60 W per leg,47 %,"
             "does not reproduce,w,,\n"
           + "d,d,cadence of least EMG,analogue,57 rpm,R,L,50 W per leg,97 rpm,"
             "does not reproduce,w,,\n")
    _write(base / "published_sensitivity.csv",
           "verdict_unit,comparison_kind,load,reading,power,model_value,verdict,why,"
           "passes_at_W,primary_verdict,flips\n"
           "b,same quantity,L2,R2,60 W per leg,12 %,does not reproduce,w,,reproduces,True\n"
           "b,same quantity,L3,R2,60 W per leg,40 %,reproduces,w,,reproduces,False\n")
    with (tmp_path / "data/figures.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    ctx = report.Context(tmp_path)
    lead, closing = report.published_blocks(ctx, report.figure_table(ctx))
    kinds = [b["kind"] for b in lead]
    assert kinds[:4] == ["heading", "para", "figure", "table"]
    text = lead[1]["spans"][0]
    assert "Of 3 published values" in text and "1 reproduce, 1 do not and 1 cannot be decided" \
        in text
    assert "the 1 analogues (muscle activity or muscle stress against joint moments): 0 " \
        "reproduces, 1 does not reproduce, 0 undetermined" in text
    assert lead[2]["title"] == "Figure 8.1 (compendium)"
    assert lead[3]["rows"][0][:3] == ["cadence of least knee moment", "same quantity", "105 rpm"]
    assert "2 other comparisons" in " ".join(lead[4]["spans"]) and "1 of them" in " ".join(
        lead[4]["spans"])
    items = [" ".join(i) for i in closing[1]["items"]]
    assert items[0].startswith("cadence of least knee moment (same quantity): published 105")
    assert "would pass at 75-100 W" in items[0]
    assert "of 2 other comparisons, 0 would reproduce and 1 would not" in items[1]
    # without the tables the lead says what is not built, and there is no closing note
    lead, closing = report.published_blocks(report.Context(tmp_path / "empty"),
                                            report.figure_table(ctx))
    assert lead[-1]["kind"] == "missing" and closing == []


def test_pdf_tables_fit_the_text_block(built):
    """No table rule or cell text of the PDF reaches past the text block."""
    _, made, _ = built
    assert pdfcheck.past_text_block(made["pdf"]) == []


def test_text_block_check_finds_a_table_wider_than_the_text(tmp_path):
    """The width check can fail: a three-column table of 8 cm columns on an A4 page with the
    report's margins; the same table in fractional columns passes."""
    import typst

    head = '#set page(paper: "a4", margin: (x: 1.8cm, y: 2cm))\n' \
        '#set text(font: "Libertinus Serif")\n'
    for name, cols in (("wide", "(8cm, 8cm, 8cm)"), ("fits", "(1fr, 1fr, 1fr)")):
        (tmp_path / f"{name}.typ").write_text(
            head + f"#table(columns: {cols}, [first cell], [second cell], [third cell])\n")
        (tmp_path / f"{name}.pdf").write_bytes(
            typst.compile(str(tmp_path / f"{name}.typ"), ignore_system_fonts=True))
    wide = pdfcheck.past_text_block(tmp_path / "wide.pdf")
    assert wide and {p.kind for p in wide} == {"past the text block"}
    assert pdfcheck.past_text_block(tmp_path / "fits.pdf") == []


def _html_pages(html_dir: Path) -> list[Path]:
    return [p for p in sorted(html_dir.rglob("*.html"))
            if "_static" not in p.relative_to(html_dir).parts
            and p.name not in ("genindex.html", "search.html")]


def _prose_problems(html_dir: Path) -> list[str]:
    from .prose import problems, prose_of

    out = []
    for page in _html_pages(html_dir):
        out += [f"{page.relative_to(html_dir)}: {p}"
                for p in problems(prose_of(page.read_text(encoding="utf-8")))]
    return out


def test_prose_reads_as_prose_on_every_page(built):
    """Every page of the fixture report: no code names of the model's options, no sentence
    in lower case, no number glued to a word."""
    _, made, _ = built
    assert _prose_problems(made["html"].parent) == []


def test_prose_of_the_built_report(reduced_build):
    """The same on the report of the session's reduced pipeline build (config/ci.yaml)."""
    html = reduced_build / "report" / "_build" / "html"
    assert (html / "index.html").exists()
    found = _prose_problems(html)
    assert found == [], f"{len(found)} problems, first: " + "\n".join(found[:15])


def test_prose_check_finds_what_it_should():
    """The text check can fail: a code name, a name=value, a lower-case sentence start and
    a number glued to a word are each found; quotations, abbreviations and paths pass."""
    from .prose import problems, prose_of

    bad = prose_of("<article><p>Read as hip_to_pedal. consistent model: 3 of 7.</p>"
                   "<li>at ratio_pct=0.01 and 95, 75Ten subjects</li></article>")
    kinds = sorted(p.split(" ")[0] + " " + p.split(" ")[1] for p in problems(bad))
    assert kinds == ["code name", "code name=value", "number glued", "sentence starts"], kinds
    good = prose_of("<article><p>See eq. 3.40 and Fig. 4 for e.g. the knee. The thesis says "
                    "\u201cit was. the end\u201d. Saddle heights: the printed model. Read "
                    "<code>saddle_pct</code> in results/sweeps/reach_table.csv.</p>"
                    "<pre>hip_to_pedal</pre></article>")
    assert problems(good) == []


def test_every_registered_png_of_the_build_is_at_least_1000_px_wide(reduced_build):
    """Every figure the session's reduced pipeline build drew (its figures/index.csv) is
    at least 1,000 px wide, so that it stays sharp at the report's column width."""
    from PIL import Image

    index = reduced_build / "figures" / "index.csv"
    with index.open(newline="", encoding="utf-8") as fh:
        files = [reduced_build / r["file"] for r in csv.DictReader(fh)
                 if r["file"].endswith(".png")]
    drawn = [f for f in files if f.exists()]
    assert drawn, "figures/index.csv lists no drawn PNG"
    narrow = {f.relative_to(reduced_build).as_posix(): Image.open(f).size[0] for f in drawn
              if Image.open(f).size[0] < 1000}
    assert narrow == {}
