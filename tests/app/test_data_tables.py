"""One schema per data table: the shipped tables pass, a spoiled cell is named, and no
pipeline step imports the module that names them all."""

import csv
import shutil
from pathlib import Path

import pytest

from cyclimb import io
from cyclimb.app.data_tables import SCHEMAS, check_tables
from cyclimb.io.files import DataTableError

DATA = Path(io.data_dir())


def test_every_data_table_has_a_schema():
    tables = {p.relative_to(DATA).as_posix() for p in DATA.rglob("*.csv")
              if "digitised" not in p.parts}
    assert tables == set(SCHEMAS)


def test_every_shipped_table_passes_its_schema():
    assert len(check_tables(data_root=DATA)) == len(SCHEMAS)


@pytest.fixture
def data_copy(tmp_path):
    dest = tmp_path / "data"
    shutil.copytree(DATA, dest)
    return dest


def spoil(path, line, column, value):
    """Set ``column`` of file line ``line`` (the header is line 1) to ``value``."""
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    rows[line - 1][rows[0].index(column)] = value
    with open(path, "w", newline="") as fh:
        csv.writer(fh, lineterminator="\n").writerows(rows)


@pytest.mark.parametrize("name,line,column,value,words", [
    ("table4_1_parameters.csv", 5, "value", "nan",
     "line 5 (l_x), column value: value 'nan' is not a finite number"),
    ("figures.csv", 3, "cadence_rpm", "ten", "line 3 (fig"),
    ("claims.csv", 4, "check", "", "column check: value ''"),
    ("validation_protocol.csv", 2, "primary_saddle_pct", "-5",
     "column primary_saddle_pct: value '-5' is not a number in (0, 200]"),
    ("uncertainty_inputs.csv", 2, "distribution", "normal",
     "column distribution: value 'normal' is not one of discrete, uniform"),
    ("reference_curves/pending.csv", 2, "joint", "elbow", "column joint: value 'elbow'"),
    ("table_summary_rows.csv", 2, "printed_sd", "-1", "is not a number in [0, inf]"),
    ("subject_responses.csv", 7, "response", "nan",
     "line 7, column response: value 'nan' is not an integer in (0, inf]"),
])
def test_a_spoiled_cell_is_named_by_file_line_column_and_value(data_copy, name, line, column,
                                                              value, words):
    spoil(data_copy / name, line, column, value)
    with pytest.raises(DataTableError) as err:
        check_tables(data_root=data_copy)
    message = str(err.value)
    assert message.startswith(str(data_copy / name)) and words in message, message
    assert "\n" not in message


def test_an_edit_that_fits_the_schema_fails_the_sha256(data_copy):
    spoil(data_copy / "subject_responses.csv", 7, "response", "3")
    with pytest.raises(DataTableError, match=r"subject_responses.csv: sha256 is [0-9a-f]{64}, "
                                             r"but .*subject_responses.sha256 expects"):
        check_tables(data_root=data_copy)


def test_paths_without_a_schema_are_skipped(tmp_path):
    other = tmp_path / "data" / "mine.csv"
    other.parent.mkdir()
    other.write_text("a\n1\n")
    assert check_tables([other, tmp_path / "data" / "figures.csv"],
                        data_root=tmp_path / "data") == []


def test_no_pipeline_step_imports_the_schemas():
    """A step's data inputs are the tables its modules name; this module names them all."""
    from cyclimb.app import code_inputs, pipeline

    root = Path(__file__).resolve().parents[2]
    modules = {pipeline.module_of(step) for step in pipeline.STEPS}
    for nb in (root / "notebooks").glob("*.py"):
        modules |= set(code_inputs.notebook_modules(nb))
    assert "cyclimb.app.data_tables" not in code_inputs.imported_modules(modules)
