"""cyclimb.io loads its table readers (numpy, pandas) on first use: papermill's engine and
Snakemake's start-up import cyclimb.io.json_schema without them."""

import subprocess
import sys

import pytest

import cyclimb.io


def _modules_after(code: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", f"{code}\nimport sys\nprint(*sys.modules)"],
                         capture_output=True, text=True, check=True).stdout
    return set(out.split())


@pytest.mark.subprocess
def test_json_schema_alone_loads_no_pandas():
    loaded = _modules_after("from cyclimb.io import json_schema")
    assert "cyclimb.io.json_schema" in loaded
    assert "pandas" not in loaded and "cyclimb.io.files" not in loaded


def test_the_package_names_are_the_files_ones():
    from cyclimb.io import files

    for name in cyclimb.io.__all__:
        assert getattr(cyclimb.io, name) is getattr(files, name)
    assert set(cyclimb.io.__all__) <= set(dir(cyclimb.io))
