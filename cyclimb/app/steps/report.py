"""The report step: the HTML and PDF report (:func:`cyclimb.report.build.build`)."""

from __future__ import annotations

from collections.abc import Mapping


def report(settings, inputs, outputs) -> None:
    """Build the report of the checkout ``root`` (default ".").

    Settings (all optional): ``src`` (folder for the generated sources), ``out`` (the
    folder holding ``_build/``; default the folder of the ``html`` output's ``_build``, else
    ``ROOT/report``), ``html`` and ``pdf`` (build each, default true), ``strict`` (warnings
    are errors, default true), ``config`` (the pipeline's effective configuration) and
    ``config_files`` (its sources in merge order); without ``config`` the report reads
    ``config/config.yaml`` and says so.
    """
    from pathlib import Path

    from cyclimb.report import build

    config, files = settings.get("config"), settings.get("config_files")
    if config is not None and not isinstance(config, Mapping):
        raise ValueError(f"settings config is not a mapping: {str(config)[:80]}")
    if files is not None and not (isinstance(files, list)
                                  and all(isinstance(f, str) for f in files)):
        raise ValueError(f"settings config_files is not a list of paths: {files}")
    out = settings.get("out")
    if out is None and "pdf" in outputs:
        out = str(Path(outputs["pdf"]).parent.parent)
    made = build.build(settings.get("root", "."), src=settings.get("src"), out=out,
                       html=settings.get("html", True), pdf=settings.get("pdf", True),
                       strict=settings.get("strict", True),
                       config=None if config is None else dict(config), config_files=files)
    for kind, path in made.items():
        print(f"{kind}: {path}")
