"""Notebook parameters: every notebook checks its parameters first, one line naming each."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

from cyclimb.app.notebook_params import NotebookParameterError, check_parameters

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.py"))


@pytest.fixture
def sweeps(tmp_path):
    d = tmp_path / "sweeps" / "consistent"
    d.mkdir(parents=True)
    (d / "averages.csv").write_text("model,saddle_pct\nconsistent,72\nconsistent,100\n")
    return tmp_path / "sweeps"


def chapter4(sweeps, **changes):
    return {"family": "profiles", "model": "consistent", "sweeps_dir": str(sweeps),
            "saddle_pct": 100.0, "accel_m_s2": 0.0, "friction_coeff": 0.0,
            "compare_models": "printed,consistent", "formats": "png", "only": "", **changes}


def test_good_parameters_pass(sweeps):
    check_parameters("chapter4", chapter4(sweeps))


@pytest.mark.parametrize("name,value,words", [
    ("family", "nonsense", "choose one of profiles, acceleration, cadence, saddle, friction"),
    ("model", "nonsense", "choose one of printed, consistent"),
    ("saddle_pct", -5, "a number in (0, 200] %"),
    ("saddle_pct", "abc", "a number in (0, 200] %"),
    ("saddle_pct", 80.0, "not a saddle height of"),
    ("accel_m_s2", float("nan"), "a number in [-10, 10] m/s^2"),
    ("friction_coeff", 2, "a number in [0, 1]"),
    ("formats", "png,jpg", "('jpg' is not one)"),
    ("compare_models", "printed,guessed", "('guessed' is not one)"),
    ("sweeps_dir", "no/such/folder", "no such folder"),
    ("bootstrap_resamples", 5, "a whole number in [20, 100000]"),
    ("bootstrap_resamples", 99.5, "a whole number in [20, 100000]"),
    ("bootstrap_resamples", "many", "a whole number in [20, 100000]"),
])
def test_bad_parameter_is_one_line_naming_it(sweeps, name, value, words):
    with pytest.raises(NotebookParameterError) as info:
        check_parameters("chapter4", chapter4(sweeps, **{name: value}))
    text = str(info.value)
    assert text.startswith(f"parameter {name}={value!r}: ") and words in text
    assert "\n" not in text
    assert info.value._render_traceback_() == [f"error: {text}"]  # IPython: no traceback


def test_missing_saddle_height_lists_the_heights_and_how_to_add_one(sweeps):
    with pytest.raises(NotebookParameterError, match=re.escape("(72, 100 %); to add a height, "
                                                               "list it under sweep.saddle_pct")):
        check_parameters("chapter4", chapter4(sweeps, saddle_pct=80))


@pytest.mark.parametrize("name,value,words", [
    ("saddle_pct", -5, "a number in (0, 200] %"),
    ("family", "nonsense", "choose one of profiles"),
    ("accel_m_s2", 99, "a number in [-10, 10] m/s^2"),
])
def test_a_bad_value_is_named_before_a_missing_table(tmp_path, name, value, words):
    """A fresh clone has no sweep tables yet: the bad value is still the one reported."""
    with pytest.raises(NotebookParameterError, match=re.escape(words)):
        check_parameters("chapter4", chapter4(tmp_path / "not-built", **{name: value}))


def test_uncertainty_takes_a_list_of_heights():
    check_parameters("uncertainty", {"saddle_pct": "72,75,100", "models": "consistent"})
    with pytest.raises(NotebookParameterError, match="comma-separated list of numbers"):
        check_parameters("uncertainty", {"saddle_pct": "72,-1"})


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_each_notebook_checks_its_parameters_first(path):
    """The cell after the parameters cell starts with the check (before any import)."""
    import jupytext

    cells = jupytext.read(path, fmt="py:percent").cells
    i = next(i for i, c in enumerate(cells) if "parameters" in c.metadata.get("tags", []))
    code = cells[i + 1].source.splitlines()
    assert code[:3] == ["from cyclimb.app.notebook_params import check_parameters", "",
                        f'check_parameters("{path.stem}", globals())  # a bad value stops '
                        f"here, named in one line"]


@pytest.fixture(scope="module")
def chapter4_ipynb(tmp_path_factory):
    """chapter4.py as the notebook the pipeline runs (the notebook_source step), made once
    for the papermill tests below (each only reads it)."""
    nb = tmp_path_factory.mktemp("source") / "chapter4.ipynb"
    subprocess.run([sys.executable, "-m", "cyclimb.app.notebook_engine", "source",
                    str(ROOT / "notebooks" / "chapter4.py"), str(nb)], check=True, cwd=ROOT)
    return nb


@pytest.mark.slow
@pytest.mark.subprocess
@pytest.mark.parametrize("argv,words", [
    (["-p", "family", "nonsense"], "parameter family='nonsense': choose one of profiles"),
    (["-p", "model", "nonsense"], "parameter model='nonsense': choose one of printed"),
    (["-p", "saddle_pct", "-5"], "parameter saddle_pct=-5: a number in (0, 200] %"),
])
def test_papermill_with_a_bad_parameter_ends_with_one_line(chapter4_ipynb, tmp_path, argv,
                                                           words):
    nb = chapter4_ipynb
    proc = subprocess.run(
        [sys.executable, "-m", "cyclimb.app.notebook_engine", "run", str(nb),
         str(tmp_path / "out.ipynb"), "-k", "cyclimb", "--engine", "cyclimb", "--cwd",
         str(ROOT / "notebooks"), "--log-level", "WARNING", *argv],
        capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 1
    lines = [ln for ln in proc.stderr.splitlines() if "Executing:" not in ln and ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"error: {nb} cell "), proc.stderr
    assert words in lines[0]
    assert "Traceback" not in proc.stderr


@pytest.mark.slow
@pytest.mark.subprocess
def test_plain_papermill_with_a_bad_parameter_prints_one_line(chapter4_ipynb, tmp_path):
    """papermill's command line does not catch PapermillExecutionError; the engine module
    it loads at start-up shows a bad parameter as one line (papermill_shows_one_line), and
    the executed notebook's error is that line, with no traceback of the notebook's code
    (``NotebookParameterError._render_traceback_``)."""
    nb = chapter4_ipynb
    out = tmp_path / "out.ipynb"
    proc = subprocess.run(
        [str(Path(sys.executable).parent / "papermill"), str(nb), str(out), "-k", "cyclimb",
         "--cwd", str(ROOT / "notebooks"), "-p", "family", "nonsense"],
        capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    message = ("parameter family='nonsense': choose one of profiles, acceleration, cadence, "
               "saddle, friction")
    assert proc.stderr.rstrip().splitlines()[-1] == f"error: {nb} cell 3: {message}"
    import nbformat

    errors = [o for c in nbformat.read(out, as_version=4).cells if c.cell_type == "code"
              for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert len(errors) == 1 and errors[0]["ename"] == "NotebookParameterError"
    assert errors[0]["traceback"] == [f"error: {message}"]


class _ExecutionError(Exception):
    """What papermill raises for a failed cell (ename, evalue, exec_count)."""

    def __init__(self, ename, evalue):
        super().__init__(evalue)
        self.ename, self.evalue, self.exec_count = ename, evalue, 3


@pytest.mark.parametrize("argv,installed", [
    (["/venv/bin/papermill", "in.ipynb", "out.ipynb", "-p", "family", "x"], True),
    (["/venv/lib/python3.11/site-packages/papermill/__main__.py", "in.ipynb"], True),
    (["/venv/lib/python3.11/site-packages/cyclimb/app/notebook_engine.py", "run"], False),
    (["/venv/bin/jupyter-lab"], False),
])
def test_papermill_hook_only_in_papermill(monkeypatch, argv, installed):
    from cyclimb.app.notebook_params import papermill_shows_one_line

    monkeypatch.setattr(sys, "excepthook", sys.__excepthook__)
    assert papermill_shows_one_line(argv) is installed
    assert (sys.excepthook is not sys.__excepthook__) is installed


def test_papermill_hook_prints_one_line_for_a_parameter_only(monkeypatch, capsys):
    from cyclimb.app.notebook_params import papermill_shows_one_line

    seen = []
    monkeypatch.setattr(sys, "excepthook", lambda *exc: seen.append(exc[1]))
    papermill_shows_one_line(["/venv/bin/papermill", "in.ipynb", "out.ipynb"])
    sys.excepthook(_ExecutionError, _ExecutionError("NotebookParameterError",
                                                    "parameter model='x': choose one of a"), None)
    err = capsys.readouterr().err
    assert err == "error: in.ipynb cell 3: parameter model='x': choose one of a\n"
    other = _ExecutionError("KeyError", "'x'")
    sys.excepthook(_ExecutionError, other, None)
    assert seen == [other]  # every other error keeps Python's report
