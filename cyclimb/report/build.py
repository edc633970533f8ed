"""The rendered report: "does the thesis reproduce?", built from the pipeline's tables.

`collect` reads whatever the pipeline has made under a checkout ``root`` into pages of
plain blocks (`cyclimb.report.blocks`): the first page with the verdict
(`cyclimb.report.pages_front`), the model (`pages_model`), one page per figure family
(`pages_figures`), statistics, validation, uncertainty and the explorer (`pages_statistics`,
`pages_validation`, `pages_uncertainty`, `pages_explorer`),
the claims (`pages_claims`), the executed notebooks and the colophon. `build_sources`
writes them as MyST (Jupyter Book, HTML) and as JSON for the typst template
``report/report.typ`` (PDF); `build` runs both compilers. No result is typed in here:
every number and verdict is read from a table, and an input that does not exist becomes a
visible "not built" block naming the file. The report reads only ``data/``, ``config/``,
``figures/`` and ``results/``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from cyclimb.report import colophon as colophon_mod

from . import labels, verdicts
from .blocks import Context, bullets, config_source_names, heading, page, para, table
from .book import jupyter_book
from .myst import write_myst
from .output import write_if_changed
from .pages_claims import claims_page
from .pages_explorer import explorer_page
from .pages_figures import family_pages, figure_blocks, figure_table
from .pages_front import summary_page
from .pages_model import model_page
from .pages_statistics import statistics_page
from .pages_uncertainty import uncertainty_page
from .pages_validation import published_blocks, validation_page
from .typst_doc import typst_pdf, write_typst

REPORT_DIR = "report"
__all__ = ["Context", "build", "build_sources", "collect", "figure_table", "published_blocks"]
#: Titles of the executed notebooks (each names its family and model).
NOTEBOOK_TITLES = {
    "profiles": "Chapter 4 figures: moments over the crank cycle",
    "acceleration": "Chapter 4 figures: averages against acceleration",
    "cadence": "Chapter 4 figures: averages against crank speed",
    "saddle": "Chapter 4 figures: saddle height",
    "friction": "Chapter 4 figures: friction",
    "validation": "Validation (section 4.10)",
    "claims": "Claims ledger, both models",
    "subjects": "Subject statistics (Tables 3.1-3.6)",
    "uncertainty": "Uncertainty and sensitivity, both models",
    "explore": "Explorer (consistent model, default state)",
}


def notebook_paths(ctx: Context) -> list[str]:
    return [p for p in ctx.glob("results/notebooks/*/*.ipynb") + ctx.glob(
        "results/notebooks/*.ipynb") if not p.startswith("results/notebooks/src/")]


def notebook_title(rel: str) -> str:
    """Title of an executed notebook: its family (file name) and model (folder)."""
    parts = Path(rel).parts
    name = Path(rel).stem
    title = NOTEBOOK_TITLES.get(name, name.replace("_", " ").capitalize())
    return f"{title}, {parts[-2]} model" if len(parts) >= 4 else title


def notebooks_page(ctx: Context, nbs: list[str]) -> dict:
    if not nbs:
        return page("notebooks", "Executed notebooks",
                    [para("No executed notebook was found."),
                     ctx.missing_block("Executed notebooks", "results/notebooks/")],
                    notebooks=[])
    return page("notebooks", "Executed notebooks", [
        para(f"The {len(nbs)} notebooks as the pipeline ran them, outputs kept and not "
             "re-run (in the HTML report only): each is a chapter of the computation behind "
             "the pages above. To change a parameter and rerun one, open it with make lab.")],
        notebooks=nbs, notebook_titles=[notebook_title(n) for n in nbs])


def _labels(pages: list[dict]) -> set[str]:
    out = set()
    for p in pages:
        out.add(p["label"])
        out.update(b["label"] for b in p["blocks"] if b.get("label"))
    return out


#: Pages every report gets after `collect` (`build_sources` adds the colophon last).
ALWAYS_LABELS = ("colophon",)


def unlink_missing(pages: list[dict]) -> None:
    """A link to a page or anchor this report does not have becomes plain text (a figure
    family the pipeline has not drawn, say), so the book never links to nothing."""
    known = set(_labels(pages)) | set(ALWAYS_LABELS)

    def fix(spans):
        return [s["text"] if isinstance(s, dict) and "ref" in s and s["ref"] not in known
                else s for s in spans]

    for p in pages:
        for b in p["blocks"]:
            if b["kind"] == "para":
                b["spans"] = fix(b["spans"])
            elif b["kind"] in ("list", "details"):
                b["items"] = [fix(i) for i in b["items"]]
            elif b["kind"] == "figure":
                b["claims"] = [fix(c) for c in b["claims"]]
            elif b["kind"] == "table":
                b["rows"] = [[fix(c) if isinstance(c, list) else c for c in r]
                             for r in b["rows"]]


def in_words(pages: list[dict]) -> None:
    """Every text a reader meets names the model's options in words
    (`cyclimb.model.labels.plain`: ``saddle_definition=hip_to_pedal`` -> "hip to pedal
    surface"): paragraphs, lists, details, headings, table cells, figure captions, notes and
    claims. Code blocks and the paths of missing inputs keep their names."""
    def fix(spans):
        return [labels.plain(s) if isinstance(s, str) else s for s in spans]

    def cell(c):
        return fix(c) if isinstance(c, list) else labels.plain(c)

    for p in pages:
        for b in p["blocks"]:
            kind = b["kind"]
            if kind == "para":
                b["spans"] = fix(b["spans"])
            elif kind in ("list", "details"):
                b["items"] = [fix(i) for i in b["items"]]
                if kind == "details":
                    b["title"] = labels.plain(b["title"])
            elif kind == "heading":
                b["text"] = labels.plain(b["text"])
            elif kind == "table":
                b["title"] = labels.plain(b["title"])
                b["columns"] = [labels.plain(c) for c in b["columns"]]
                b["rows"] = [[cell(c) for c in r] for r in b["rows"]]
            elif kind == "figure":
                for key in ("title", "caption", "note"):
                    b[key] = labels.plain(b[key] or "")
                b["claims"] = [fix(c) for c in b["claims"]]
                b["panels"] = [{**q, "status": labels.plain(q["status"])}
                               if q.get("file") else q for q in b["panels"]]


def collect(root: str | os.PathLike, *, config: Mapping | None = None,
            config_files: Sequence[str] | None = None) -> tuple[list[dict], Context]:
    """All pages of the report (the summary first) and the context that read them.

    ``config`` and ``config_files``: the configuration the pipeline ran with and its
    sources (`Context`; default: ``config/config.yaml`` as read from ``root``).
    """
    ctx = Context(root, config=config, config_files=config_files)
    figures = figure_table(ctx)
    got = verdicts.claim_table(ctx)
    claims, models = got if got is not None else (None, [])
    registered = set(figures["figure"]) if len(figures) else set()
    families = family_pages(ctx, figures, claims, models)
    subjects = figure_blocks(ctx, figures[figures["family"] == "subjects"], claims, models) \
        if len(figures) else []
    for b in subjects:  # model-free: one image, drawn once
        drawn = [p for p in b["panels"] if isinstance(p["file"], str)]
        b["panels"] = [{**(drawn or b["panels"])[0], "model": "measured ratings"}]
    nbs = notebook_paths(ctx)
    body = [model_page(ctx), *families, statistics_page(ctx, subjects),
            validation_page(ctx, figures), uncertainty_page(ctx), explorer_page(ctx, nbs),
            claims_page(ctx, registered, {p["label"] for p in families}),
            notebooks_page(ctx, nbs)]
    summary = summary_page(ctx)  # last: it lists what the others missed
    for p in [summary, *body]:  # images a page wanted and the pipeline has not drawn
        for b in p["blocks"]:
            for panel in b.get("panels") or []:
                if panel["file"] is None and panel["status"].startswith("not built: "):
                    path = panel["status"].removeprefix("not built: ").split(" does not")[0]
                    ctx.missing.append({"kind": "missing", "what": b["title"], "path": path})
    if ctx.missing:
        seen = list(dict.fromkeys((m["what"], m["path"]) for m in ctx.missing))
        summary["blocks"] += [heading("Not built", "sec-not-built"),
                              para(f"{len(seen)} inputs of this report do not exist yet; "
                                   "each is marked where it would appear:"),
                              bullets([f"{what}: {path}" for what, path in seen])]
    pages = [summary, *body]
    unlink_missing(pages)
    in_words(pages)
    return pages, ctx


def config_blocks(col: colophon_mod.Colophon) -> list[dict]:
    """Which configuration built the report: its sources in order, then its values."""
    names = config_source_names(col.config_files)
    if not col.config_given:
        lead = [para("No configuration was passed to this build (it was not run by the "
                     "pipeline's report rule), so this is "
                     + (f"{names[0]} as read from the checkout" if names else
                        "empty: config/config.yaml does not exist")
                     + "; a pipeline run with --configfile or --config may have used other "
                     "values.")]
    elif names:
        lead = [para("The configuration the pipeline ran with, merged from these sources in "
                     "this order (each overrides the ones before it, key by key):"),
                bullets(names)]
    else:
        lead = [para("The configuration the pipeline ran with (it named no source file):")]
    return [heading("Configuration", "sec-config"), *lead,
            para("The effective configuration, keys sorted:" if col.config_given else
                 "Its values, keys sorted:"),
            {"kind": "code", "language": "yaml", "text": col.config_yaml or "{}\n"}]


def citation_blocks(ctx: Context, col: colophon_mod.Colophon) -> list[dict]:
    """How to cite the software and the thesis, read from ``CITATION.cff``, and the licences."""
    text = ctx.text("CITATION.cff")
    if text is None:
        return [heading("How to cite", "sec-cite"),
                para("CITATION.cff is missing from this checkout, so this build cannot say "
                     "how to cite it.")]
    cite = colophon_mod.citation(text)
    software = cite.software + (f" Commit {col.commit}." if col.commit else "")
    return [heading("How to cite", "sec-cite"), para(cite.message),
            bullets([software, *cite.references]),
            para("From CITATION.cff (Citation File Format 1.2.0). Licences: the code "
                 f"{cite.licence} (LICENSE); this report's text, figures and tables "
                 f"{colophon_mod.OUTPUT_LICENCE}; quotations of the thesis remain quotations, "
                 "with their source; measured data keep their sources' licences "
                 "(data/external_sources.csv).")]


def colophon_page(ctx: Context, col: colophon_mod.Colophon) -> dict:
    """Commit, build date, configuration, key package versions and input hashes.

    The full package list and every input's sha256 go to ``results/report/packages.csv``
    and ``inputs.csv`` (linked); the page shows the top-level packages
    (``environment/requirements.in``) and the data and configuration files.
    """
    dirty = (f"{len(col.dirty)} tracked files differed from that commit: "
             + ", ".join(col.dirty) + "." if col.dirty else "The working tree matched it.")
    for name, df in (("packages", col.packages), ("inputs", col.inputs)):
        write_if_changed(ctx.root / f"results/report/{name}.csv",
                         df.to_csv(index=False, lineterminator="\n"))
    wanted = ctx.text("environment/requirements.in") or ""
    top = {ln.split("<")[0].split("=")[0].strip().lower().replace("_", "-")
           for ln in wanted.splitlines() if ln.strip() and not ln.startswith("#")}
    pk = col.packages[col.packages["package"].isin(top)] if top else col.packages.head(30)
    ins = col.inputs[col.inputs["file"].str.match(r"(data|config)/")
                     | col.inputs["file"].isin(col.config_files)]
    return page("colophon", "Colophon", [
        para(f"Built from git commit {col.commit or '(not a git checkout)'}. "
             + (dirty if col.commit else "")),
        para(f"Build date: {col.date}; source: {col.epoch_source}."),
        *citation_blocks(ctx, col),
        *config_blocks(col),
        heading("Packages", "sec-packages"),
        para(f"{len(col.packages)} installed packages; the top-level ones are listed, all of "
             "them in the linked CSV."),
        table(ctx, pk, "Top-level packages", label="tab-packages",
              source="results/report/packages.csv", widths=[2, 1], max_rows=40),
        heading("Inputs", "sec-inputs"),
        para(f"The report read {len(col.inputs)} files; the data and configuration files are "
             "listed with their sha256, every file in the linked CSV."),
        table(ctx, ins, "Data and configuration inputs", label="tab-inputs",
              source="results/report/inputs.csv", widths=[2.2, 0.6, 3.2], max_rows=40),
    ])


def input_files(ctx: Context) -> list[str]:
    """Every file the report read, plus the data ledgers, the configuration files (those
    of the build inside the checkout, and ``config/*.yaml``) and the report's sources."""
    extra = ctx.glob("data/*.csv") + ctx.glob("config/*.yaml") + ctx.glob(f"{REPORT_DIR}/*")
    for f in ctx.config_files:
        full = (ctx.root / f).resolve()
        if full.is_file() and full.is_relative_to(ctx.root):
            extra.append(full.relative_to(ctx.root).as_posix())
    return sorted(ctx.read | set(extra) | set(notebook_paths(ctx)))


def build_sources(root: str | os.PathLike, src: str | os.PathLike, *,
                  config: Mapping | None = None,
                  config_files: Sequence[str] | None = None) -> dict:
    """Write the MyST book and the typst document for ``root`` into ``src``.

    ``config`` and ``config_files`` are as in `collect`. Returns the pages (with the
    colophon) as written to ``src/report.json``.
    """
    pages, ctx = collect(root, config=config, config_files=config_files)
    col = colophon_mod.colophon(ctx.root, input_files(ctx), config=ctx.config,
                                config_files=ctx.config_files,
                                config_given=ctx.config_given)
    pages.append(colophon_page(ctx, col))
    meta = {"title": "Does the thesis reproduce?", "date": col.date,
            "commit": col.commit or "not a git checkout"}
    src = Path(src)
    write_myst(ctx, pages, src, meta)
    write_typst(ctx, pages, src, meta)
    return {"meta": meta, "pages": pages, "epoch": col.epoch}


def build(root: str | os.PathLike = ".", *, src: str | os.PathLike | None = None,
          out: str | os.PathLike | None = None, html: bool = True, pdf: bool = True,
          strict: bool = True, config: Mapping | None = None,
          config_files: Sequence[str] | None = None) -> dict[str, Path]:
    """Build the HTML book (Jupyter Book 1) and the PDF (typst) of the checkout ``root``.

    Sources go to ``src`` (default ``root/results/report_src``); the HTML to
    ``out/_build/html/index.html`` and the PDF to ``out/_build/report.pdf`` (default
    ``out`` is ``root/report``). ``strict`` turns Sphinx and typst warnings, remote
    resources and missing glyphs into errors. ``config`` is the configuration the
    pipeline ran with and ``config_files`` its sources in merge order (the report rule
    passes both); without ``config`` the report uses ``config/config.yaml`` and says so.
    """
    root = Path(root).resolve()
    src = Path(src).resolve() if src else root / "results" / "report_src"
    out = Path(out).resolve() if out else root / REPORT_DIR
    info = build_sources(root, src, config=config, config_files=config_files)
    made = {}
    if html:
        made["html"] = jupyter_book(src, out, strict=strict)
    if pdf:
        made["pdf"] = typst_pdf(root, src, out / "_build" / "report.pdf",
                                epoch=info["epoch"], strict=strict)
    return made
