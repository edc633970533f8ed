"""Notebook sources are papermill-ready jupytext percent scripts (STYLE.md section 7).

The notebooks in notebooks/ are committed as ``.py`` files in jupytext's percent format,
with outputs stripped; executed copies exist only as pipeline outputs. papermill needs a
kernelspec in the notebook metadata and one cell tagged ``parameters`` to inject the
Snakefile's ``-p``/``-r`` values after.
"""

import shutil
import subprocess
from pathlib import Path

import jupytext
import nbformat
import papermill
import pytest
from jupytext.formats import guess_format

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"
SOURCES = sorted(NOTEBOOKS.glob("*.py"))
#: The kernel `make` registers (display name "Python (cyclimb)").
KERNEL_NAMES = {"cyclimb"}

if SOURCES:
    SOURCE_PARAMS = [pytest.param(path, id=path.name) for path in SOURCES]
else:
    SOURCE_PARAMS = [
        pytest.param(None, marks=pytest.mark.skip(reason="no notebooks/*.py sources yet"))
    ]


def test_no_ipynb_committed_under_notebooks():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: cannot list committed files")
    listed = subprocess.run(
        ["git", "ls-files", "--", "notebooks"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    ipynb = [name for name in listed if name.endswith(".ipynb")]
    assert not ipynb, f"commit notebooks as jupytext .py sources, not {ipynb}"


@pytest.mark.parametrize("path", SOURCE_PARAMS)
def test_source_is_jupytext_percent_with_kernelspec(path):
    text = path.read_text()
    assert text.startswith("# ---\n"), f"{path.name}: no jupytext YAML header on line 1"
    assert guess_format(text, ".py")[0] == "percent", f"{path.name}: not in percent format"
    metadata = jupytext.reads(text, fmt="py:percent").metadata
    assert metadata["jupytext"]["text_representation"]["format_name"] == "percent"
    kernelspec = metadata.get("kernelspec")
    assert kernelspec, f"{path.name}: the header has no kernelspec, which papermill needs"
    assert kernelspec.get("name") in KERNEL_NAMES, (
        f"{path.name}: kernelspec name {kernelspec.get('name')!r} not in {sorted(KERNEL_NAMES)}"
    )
    assert kernelspec.get("language") == "python"
    assert kernelspec.get("display_name") == "Python (cyclimb)", path.name


@pytest.mark.parametrize("path", SOURCE_PARAMS)
def test_source_has_one_parameters_cell(path):
    nb = jupytext.read(path, fmt="py:percent")
    tagged = [cell for cell in nb.cells if "parameters" in cell.metadata.get("tags", [])]
    assert len(tagged) == 1, f"{path.name}: {len(tagged)} cells tagged parameters, want 1"
    assert tagged[0].cell_type == "code"


@pytest.mark.parametrize("path", SOURCE_PARAMS)
def test_source_converts_to_a_clean_ipynb(path, tmp_path):
    nb = jupytext.read(path, fmt="py:percent")
    ipynb = tmp_path / f"{path.stem}.ipynb"
    ipynb.write_text(jupytext.writes(nb, fmt="ipynb"))
    converted = nbformat.read(ipynb, as_version=4)
    nbformat.validate(converted)
    for cell in converted.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [], f"{path.name}: a code cell carries outputs"
            assert cell.execution_count is None
    # papermill reads the parameters cell the way the pipeline will use it.
    papermill.inspect_notebook(str(ipynb))


#: STYLE.md section 7: verdicts, tables and multi-panel figures live in the package.
MAX_CODE_LINES = 30


def code_lines(nb) -> list[str]:
    """The lines of the code cells (the parameters cell included) that are neither blank
    nor a comment."""
    return [line for cell in nb.cells if cell.cell_type == "code"
            for line in cell.source.splitlines()
            if line.strip() and not line.strip().startswith("#")]


def test_code_lines_counts_code_not_comments_or_markdown():
    nb = jupytext.reads('# %% [markdown]\n# x = 1\n\n# %%\n# a comment\nx = 1\n\n'
                        'y = (x,\n     2)  # two lines\n', fmt="py:percent")
    assert code_lines(nb) == ["x = 1", "y = (x,", "     2)  # two lines"]


@pytest.mark.parametrize("path", SOURCE_PARAMS)
def test_notebook_has_at_most_30_code_lines(path):
    """A notebook reads tables, calls figure functions and explains: at most
    `MAX_CODE_LINES` non-blank, non-comment lines of code."""
    lines = code_lines(jupytext.read(path, fmt="py:percent"))
    assert len(lines) <= MAX_CODE_LINES, (
        f"{path.name}: {len(lines)} code lines (at most {MAX_CODE_LINES}); move verdicts, "
        "tables and multi-panel figures into cyclimb")


@pytest.mark.parametrize("path", SOURCE_PARAMS)
def test_notebook_writes_only_through_the_package(path):
    """No ``.to_csv``, ``.savefig``, ``write_text`` or ``open(`` in a notebook: tables go
    through cyclimb.io.write_csv, figures through cyclimb.figures.save_figure."""
    text = "\n".join(code_lines(jupytext.read(path, fmt="py:percent")))
    for call in (".to_csv(", ".savefig(", ".write_text(", "open("):
        assert call not in text, f"{path.name} writes with {call}"


def test_every_reader_of_the_subject_responses_checks_their_sha256():
    """One check for all: a notebook or pipeline step that reads data/subject_responses.csv
    loads it with load_responses(..., sha256_path=...), and its rule declares the .sha256
    file (a notebook's rule passes it with -p, a step's job names every input)."""
    readers = [p for p in SOURCES if "subject_responses" in p.read_text()]
    assert {p.stem for p in readers} >= {"subjects"}
    for path in readers:
        text = path.read_text()
        assert "load_responses(responses_csv, sha256_path=responses_sha256)" in text, path.name
        assert "read_csv(responses_csv" not in text, path.name
    steps = [p for p in sorted((ROOT / "cyclimb" / "app" / "steps").glob("*.py"))
             if 'inputs["responses"]' in p.read_text()]
    assert {p.stem for p in steps} >= {"claims", "subjects"}
    for path in steps:
        assert ('load_responses(inputs["responses"], sha256_path=inputs["responses_sha256"])'
                in path.read_text()), path.name
    rules = "\n".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))
    assert rules.count("**RESPONSES") == len(readers) + len(steps)
    assert rules.count("-p responses_sha256 {input.responses_sha256:q}") == len(readers)


def _rule_blocks():
    """(notebook name, text of the rule that runs it) for every notebook rule."""
    import re

    text = "\n".join(p.read_text() for p in sorted((ROOT / "workflow" / "rules").glob("*.smk")))
    blocks = re.split(r"\n(?=\s*rule\b)", text)
    for block in blocks:
        m = re.search(r'nb="results/notebooks/src/(\w+)\.ipynb"', block)
        if m:
            yield m.group(1), block


def test_rules_pass_every_path_parameter():
    """The pipeline runs papermill in the project folder (common.smk: --cwd .), so a path
    parameter left at its notebook default (../results/...) would point outside it: every
    parameter whose default is a relative path must be passed by the notebook's rule."""
    import ast
    import re

    found = dict(_rule_blocks())
    assert set(found) >= {"chapter4", "claims", "subjects", "uncertainty", "validation",
                          "explore"}
    for name, block in found.items():
        source = jupytext.read(NOTEBOOKS / f"{name}.py")
        cell = next(c for c in source.cells if "parameters" in c.metadata.get("tags", []))
        paths = set()
        for node in ast.parse(cell.source).body:
            target = getattr(node, "target", None) or (node.targets[0] if hasattr(node, "targets")
                                                       else None)
            value = getattr(node, "value", None)
            if isinstance(value, ast.Constant) and isinstance(value.value, str) and \
                    value.value.startswith("../"):
                paths.add(target.id)
        passed = set(re.findall(r"-p (\w+) ", block))
        assert paths <= passed, f"{name}: the rule does not pass {sorted(paths - passed)}"


def _output_parameters(block: str) -> set[str]:
    """Notebook parameters a rule fills from its outputs: ``-p name {output...}``, or
    ``-p name {params.x}`` with ``x=lambda wc, output: ...``."""
    import re

    from_output = {m.group(1) for m in re.finditer(r"-p (\w+) \{output\.", block)}
    params = {m.group(1) for m in re.finditer(r"(\w+)=lambda wc, output:", block)}
    from_params = {m.group(1) for m in re.finditer(r"-p (\w+) \{params\.(\w+)", block)
                   if m.group(2) in params}
    return from_output | from_params


def test_notebooks_run_by_hand_write_to_scratch_only():
    """Every parameter a rule fills from its declared outputs defaults to a path under
    ../scratch/ (git-ignored, read by no rule): a notebook run from JupyterLab cannot
    overwrite the pipeline's figures or tables; only the rule's -p values point there."""
    import ast

    ignored = (ROOT / ".gitignore").read_text().split()
    assert "/scratch/" in ignored
    rules = "\n".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))
    assert "scratch" not in rules + (ROOT / "Snakefile").read_text()
    checked = 0
    for name, block in _rule_blocks():
        cell = next(c for c in jupytext.read(NOTEBOOKS / f"{name}.py").cells
                    if "parameters" in c.metadata.get("tags", []))
        defaults = {}
        for node in ast.parse(cell.source).body:
            target = getattr(node, "target", None) or getattr(node, "targets", [None])[0]
            if isinstance(getattr(node, "value", None), ast.Constant):
                defaults[target.id] = node.value.value
        for param in _output_parameters(block):
            if param in defaults:
                assert str(defaults[param]).startswith("../scratch/"), (
                    f"{name}.py: {param} = {defaults[param]!r} writes where the pipeline does")
                checked += 1
    assert checked >= 8  # validation 3, chapter4 2, subjects, uncertainty, explore 1 each


def test_jupytext_configuration_keeps_the_sources_as_committed(tmp_path):
    """Read and written back through jupytext with what JupyterLab adds on running and
    saving (language_info, widget state, cell execution metadata, outputs), every source
    comes back byte for byte (notebooks/jupytext.toml and the headers' filters)."""
    from jupytext.config import load_jupytext_configuration_file

    config = load_jupytext_configuration_file(str(NOTEBOOKS / "jupytext.toml"))
    for path in SOURCES:
        text = path.read_text()
        nb = jupytext.reads(text, fmt="py:percent")
        nb.metadata["language_info"] = {"name": "python", "version": "3.11.2"}
        nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {}}
        nb.metadata["kernelspec"] = {"display_name": "Python (cyclimb)", "language": "python",
                                     "name": "cyclimb"}
        for cell in nb.cells:
            cell.metadata["execution"] = {"iopub.status.busy": "2026-01-01T00:00:00Z"}
            cell.metadata["scrolled"] = True
            if cell.cell_type == "code":
                cell.execution_count = 1
                cell.outputs = [nbformat.v4.new_output("stream", text="x")]
        assert jupytext.writes(nb, fmt="py:percent", config=config) == text, path.name
