"""Each rule's code and data inputs follow from what its step imports (cyclimb.app.code_inputs).

A step whose module imports a study at any depth, or inside a function, declares that
study's file; the io layer's readers count for a step only where its code uses them; every
step the pipeline runs by name has a module the import graph knows.
"""

import pytest

from cyclimb.app import code_inputs, pipeline

from .conftest import REPO


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch):
    monkeypatch.chdir(REPO)


def test_a_function_level_import_is_a_code_input():
    # cyclimb.app.report_figures imports cyclimb.evidence.claims inside claimed_crossings
    files = code_inputs.step_inputs("cyclimb.app.report_figures")["code"]
    assert "cyclimb/evidence/claims.py" in files
    assert "cyclimb/figures/paper.mplstyle" in files  # the style the figures load
    assert {"cyclimb/__init__.py", "cyclimb/evidence/__init__.py"} <= set(files)


def test_steps_declare_only_what_they_import():
    sweep = set(code_inputs.step_inputs("cyclimb.app.pipeline",
                                        pipeline.module_of("sweep"))["code"])
    assert "cyclimb/studies/sweeps.py" in sweep and "cyclimb/model/solver.py" in sweep
    assert not any(f.startswith(("cyclimb/report/", "cyclimb/figures/")) for f in sweep)
    index = code_inputs.step_inputs("cyclimb.app.pipeline", pipeline.module_of("index"))
    assert not any(f.startswith("cyclimb/model/") for f in index["code"])


def test_data_a_step_can_read_is_a_data_input():
    reach = code_inputs.step_inputs("cyclimb.app.pipeline", pipeline.module_of("reach"))
    # Table 4.1's saddle range (model.readings.stated_saddle_range) and the rider's tables
    assert {"data/table4_1_sweeps.csv", "data/table4_1_parameters.csv",
            "data/anthropometry.csv"} <= set(reach["data"])
    index = code_inputs.step_inputs("cyclimb.app.pipeline", pipeline.module_of("index"))
    # io.files names the model's tables, but the index step never calls those readers
    assert "data/figures.csv" in index["data"]
    assert "data/anthropometry.csv" not in index["data"]


def test_notebook_imports_are_code_inputs():
    files = code_inputs.step_inputs(notebook="notebooks/subjects.py")["code"]
    assert "cyclimb/app/notebook_params.py" in files
    assert any(f.startswith("cyclimb/evidence/") for f in files)


def test_every_step_has_a_module_in_the_graph():
    for step in pipeline.STEPS:
        module = pipeline.module_of(step)
        assert code_inputs.step_inputs(module)["code"], step
    with pytest.raises(ValueError, match="not a module of cyclimb"):
        code_inputs.imported_modules(["cyclimb.app.no_such_module"])
