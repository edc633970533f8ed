"""The HTML report: Jupyter Book 1's configuration, its build, and the offline check.

Jupyter Book 1 (Sphinx, myst-nb with notebook execution off) builds the MyST pages that
`cyclimb.report.myst` wrote. Only local extensions are loaded (no intersphinx, no thebe,
no widget or MathJax CDN), so the book builds offline and opens from the file system;
`external_resources` finds any page that still loads a remote resource.
"""

from __future__ import annotations

import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

from .output import ReportBuildError

EXTENSIONS = ["myst_nb", "jupyter_book", "sphinx_comments", "sphinx_external_toc",
              "sphinx_design", "sphinx_book_theme", "cyclimb.report.maths"]


#: The Jupyter Book command line, run in a child process. jsonschema is imported first
#: without its optional rfc3987-syntax "iri" checker (:mod:`cyclimb.io.json_schema`:
#: about 1.4 CPU-s of grammar compiling at import); the book's configuration is checked
#: against a schema all the same.
BOOK_MAIN = ("from cyclimb.io.json_schema import import_jsonschema; import_jsonschema(); "
             "from jupyter_book.cli.main import main; main()")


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


def jupyter_book(src: Path, out_dir: Path, *, strict: bool = True) -> Path:
    """``jupyter-book build src --path-output out_dir``; returns the HTML index."""
    cmd = [sys.executable, "-c", BOOK_MAIN, "build", str(src), "--path-output", str(out_dir),
           "--builder", "html"]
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
