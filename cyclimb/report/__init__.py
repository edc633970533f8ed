"""Layer 5, the report: pipeline outputs assembled into the HTML and PDF report.

May import: :mod:`cyclimb.figures`, :mod:`cyclimb.evidence`, :mod:`cyclimb.io`. Never the
model or a study: the report reads tables.

Modules
-------
- :mod:`~cyclimb.report.build`: collects the pages and runs both compilers.
- :mod:`~cyclimb.report.blocks`: the checkout being read and the page blocks.
- :mod:`~cyclimb.report.pages_front`: the first page, the verdict in sentences.
- :mod:`~cyclimb.report.pages_model`: the model, its equations and errata.
- :mod:`~cyclimb.report.pages_figures`: one page per thesis-figure family.
- :mod:`~cyclimb.report.pages_statistics`: the subjects' ratings of Tables 3.1-3.6.
- :mod:`~cyclimb.report.pages_validation`: published values beside the model.
- :mod:`~cyclimb.report.pages_uncertainty`: uncertainty and sensitivity.
- :mod:`~cyclimb.report.pages_explorer`: the embedded explorer and the animations.
- :mod:`~cyclimb.report.pages_claims`: every claim, one row each.
- :mod:`~cyclimb.report.verdicts`: one verdict per claim and model, in words; the glossary.
- :mod:`~cyclimb.report.words`: a claim check's measured values in words.
- :mod:`~cyclimb.report.labels`: the model's options and readings in words.
- :mod:`~cyclimb.report.refs`: figure references in thesis text.
- :mod:`~cyclimb.report.maths`: LaTeX as MathML (a Sphinx extension) and as typst.
- :mod:`~cyclimb.report.interactive`: the standalone offline explorer page.
- :mod:`~cyclimb.report.myst`: the pages as MyST for Jupyter Book.
- :mod:`~cyclimb.report.book`: the Jupyter Book build and its offline check (HTML).
- :mod:`~cyclimb.report.typst_doc`: the pages as JSON for typst, compiled (PDF).
- :mod:`~cyclimb.report.pdf_glyphs`: missing glyphs in the PDF.
- :mod:`~cyclimb.report.output`: report files written only when their content changes.
- :mod:`~cyclimb.report.colophon`: what built the report (commit, configuration,
  packages, input hashes).
"""
