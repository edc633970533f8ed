"""The package's layers (pyproject.toml, [tool.importlinter]): no upward import, no cycle.

import-linter builds the import graph of ``cyclimb`` and checks three contracts: the layer
order app > report > figures > evidence > studies > model > io, that evidence, figures and
the report never import the model or a study, and no cycle between a layer's modules.
The negative controls plant an upward import and a cycle in a copy of the package and
check that the contracts then fail, so the check cannot pass vacuously.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LINT = Path(sys.executable).with_name("lint-imports")

pytestmark = [pytest.mark.subprocess,  # import-linter in a child process, on copies
              pytest.mark.skipif(not LINT.exists(), reason="import-linter is not installed "
                                 "(environment/requirements.txt pins it)")]


def lint(root: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(root)}
    return subprocess.run([str(LINT), "--config", str(root / "pyproject.toml"), "--no-cache"],
                          cwd=root, env=env, capture_output=True, text=True, timeout=120)


def copy_package(tmp_path: Path) -> Path:
    shutil.copytree(ROOT / "cyclimb", tmp_path / "cyclimb",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    return tmp_path


def test_the_layer_contracts_hold():
    out = lint(ROOT)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "3 kept, 0 broken" in out.stdout


def test_an_upward_import_breaks_the_layers(tmp_path):
    root = copy_package(tmp_path)
    (root / "cyclimb" / "model" / "upward.py").write_text("from cyclimb.figures import style\n")
    out = lint(root)
    assert out.returncode != 0
    assert "cyclimb.model is not allowed to import cyclimb.figures" in out.stdout


def test_evidence_importing_the_model_is_forbidden(tmp_path):
    root = copy_package(tmp_path)
    (root / "cyclimb" / "evidence" / "solves.py").write_text("from cyclimb.model import solve\n")
    out = lint(root)
    assert out.returncode != 0
    assert "cyclimb.evidence is not allowed to import cyclimb.model" in out.stdout


def test_a_cycle_inside_a_layer_is_found(tmp_path):
    root = copy_package(tmp_path)
    studies = root / "cyclimb" / "studies"
    (studies / "cycle_a.py").write_text("from cyclimb.studies import cycle_b\n")
    (studies / "cycle_b.py").write_text("from cyclimb.studies import cycle_a\n")
    out = lint(root)
    assert out.returncode != 0
    assert "No cycles are allowed in cyclimb.studies" in out.stdout
