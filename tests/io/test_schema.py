"""Declarative table schemas: a bad cell is named by file, line, column and value."""

import shutil
from pathlib import Path

import pytest

from cyclimb import io
from cyclimb.evidence.subject_data import RESPONSES_SCHEMA, load_responses

DATA = Path(io.data_dir())


@pytest.fixture
def responses(tmp_path):
    path = tmp_path / "subject_responses.csv"
    shutil.copy(DATA / "subject_responses.csv", path)
    return path


def spoil_line(path, line, column, value):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[line - 1].split(",")
    cells[header.index(column)] = value
    lines[line - 1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def test_the_shipped_table_passes():
    frame = RESPONSES_SCHEMA.read(DATA / "subject_responses.csv")
    assert frame["response"].dtype.kind == "i" and frame["weight_kg"].dtype.kind == "f"
    load_responses(DATA / "subject_responses.csv",
                   sha256_path=DATA / "subject_responses.sha256")


@pytest.mark.parametrize("column,value,words", [
    ("response", "nan", "value 'nan' is not an integer in (0, inf]"),
    ("response", "2.5", "value '2.5' is not an integer"),
    ("response", "", "value '' is not an integer"),
    ("weight_kg", "-78", "value '-78' is not a number in (0, inf]"),
    ("joint", "elbow", "value 'elbow' is not one of ankle, knee, hip"),
    ("sex", "", "value '' is not one of female, male, not_stated"),
])
def test_a_bad_cell_names_file_line_column_and_value(responses, column, value, words):
    spoil_line(responses, 7, column, value)
    with pytest.raises(io.DataTableError) as info:
        load_responses(responses)
    text = str(info.value)
    assert text == f"{responses} line 7, column {column}: {words}" or \
        (text.startswith(f"{responses} line 7, column {column}: ") and words in text), text


def test_empty_file_is_named_not_pandas_empty_data_error(responses):
    responses.write_text("")
    with pytest.raises(io.DataTableError, match="the file is empty; it must start with the "
                                                "header table,subject,group"):
        load_responses(responses)


def test_missing_column_and_header_only(responses):
    text = responses.read_text().replace("table,subject", "tabel,subject", 1)
    responses.write_text(text)
    with pytest.raises(io.DataTableError, match="no column\\(s\\) table"):
        load_responses(responses)
    responses.write_text(text.splitlines()[0].replace("tabel", "table") + "\n")
    with pytest.raises(io.DataTableError, match="a header and no rows"):
        load_responses(responses)


def test_cross_row_problems_name_the_file(responses):
    lines = responses.read_text().splitlines()
    responses.write_text("\n".join(lines + [lines[1]]) + "\n")  # a duplicated row
    with pytest.raises(ValueError, match=f"^{responses}: duplicate subject"):
        load_responses(responses)


@pytest.mark.parametrize("old,new,words", [
    (None, "", "the file is empty"),
    ("sha256", "sha", "no column(s) sha256"),
    (",https://", ",ftp://", "column url: value 'ftp://"),
])
def test_external_sources_table_is_checked(tmp_path, old, new, words):
    from cyclimb.io.external import sources

    path = tmp_path / "external_sources.csv"
    text = (DATA / "external_sources.csv").read_text()
    path.write_text(new if old is None else text.replace(old, new, 1))
    with pytest.raises(io.DataTableError) as info:
        sources(path)
    assert str(info.value).startswith(str(path)) and words in str(info.value)


def test_a_bad_sha256_cell_is_named(tmp_path):
    from cyclimb.io.external import sources

    path = tmp_path / "external_sources.csv"
    lines = (DATA / "external_sources.csv").read_text().splitlines()
    sha = next(c for c in lines[1].split(",") if len(c) == 64)
    lines[1] = lines[1].replace(sha, sha[:10])
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(io.DataTableError, match=f"line 2, column sha256: value '{sha[:10]}' "
                                                r"is not a text matching \[0-9a-f\]\{64\}"):
        sources(path)
