"""The column writer gives pandas's ``to_csv`` bytes, and declines what it does not know."""

from __future__ import annotations

import io as _io

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cyclimb import io
from cyclimb.io import csv_text

FMT = "%.10g"


def pandas_text(df, float_format=FMT):
    return df.to_csv(index=False, float_format=float_format, lineterminator="\n")


def column_text(df, float_format=FMT):
    buf = _io.StringIO()
    return buf.getvalue() if csv_text.write_rows(df, buf, float_format=float_format) else None


def sweep_like(n=50, seed=0):
    """A table shaped like the sweep tables: labels, grid columns, moments with NaN."""
    rng = np.random.default_rng(seed)
    moments = rng.normal(scale=100.0, size=n)
    moments[::7] = np.nan
    return pd.DataFrame({
        "reading": ["defaults"] * (n // 2) + ["knee_branch=minus"] * (n - n // 2),
        "options": "foot_reference=vertical;saddle_definition=hip_to_pedal",
        "cadence_rpm": np.repeat(np.arange(5.0, 5.0 + n), 1),
        "saddle_pct": np.full(n, 72.0),
        "reachable": ~np.isnan(moments),
        "n_angles": np.arange(n, dtype=np.int64),
        "ankle_Nm": moments,
        "tiny": rng.normal(size=n) * 1e-300,
        "huge": rng.normal(size=n) * 1e300,
        "signed_zero": np.where(np.arange(n) % 2, -0.0, 0.0),
        "inf": np.where(np.arange(n) % 3, np.inf, -np.inf),
    })


@pytest.mark.parametrize("fmt", ["%.10g", "%.6g", "%.3f"])
def test_a_sweep_like_table_is_written_as_pandas_writes_it(fmt):
    df = sweep_like()
    assert column_text(df, fmt) == pandas_text(df, fmt)


def test_more_rows_than_one_block(monkeypatch):
    monkeypatch.setattr(csv_text, "BLOCK_ROWS", 7)
    df = sweep_like(n=50)
    assert column_text(df) == pandas_text(df)


def test_strings_with_missing_values_and_object_columns():
    df = pd.DataFrame({"label": pd.array(["a", None, "c"], dtype="str"),
                       "obj": pd.Series(["x", np.nan, "z"], dtype=object),
                       "value": [1.0, 2.5, np.nan]})
    assert column_text(df) == pandas_text(df)


@given(st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=1,
                max_size=40),
       st.sampled_from(["%.10g", "%.17g", "%g", "%.4e"]))
@settings(max_examples=200, deadline=None)
def test_any_float64_value_is_formatted_as_pandas_formats_it(values, fmt):
    df = pd.DataFrame({"x": np.asarray(values, dtype=np.float64), "k": range(len(values))})
    assert column_text(df, fmt) == pandas_text(df, fmt)


def test_integer_and_bool_columns():
    df = pd.DataFrame({"i8": np.array([-128, 0, 127], dtype=np.int8),
                       "u64": np.array([0, 1, 2**64 - 1], dtype=np.uint64),
                       "i64": np.array([-(2**63), 0, 2**63 - 1]),
                       "b": [True, False, True]})
    assert column_text(df) == pandas_text(df)


@pytest.mark.parametrize("df", [
    pd.DataFrame({"a": ["x,y", "z"], "b": [1.0, 2.0]}),          # a comma: quoted
    pd.DataFrame({"a": ['say "hi"', "z"], "b": [1.0, 2.0]}),      # a quote
    pd.DataFrame({"a": ["line\nbreak", "z"], "b": [1.0, 2.0]}),   # a line break
    pd.DataFrame({"a,b": [1.0], "c": [2.0]}),                      # a quoted name
    pd.DataFrame({0: [1.0], 1: [2.0]}),                            # names not strings
    pd.DataFrame({"a": [1.0, np.nan]}),                            # one column
    pd.DataFrame({"a": [], "b": []}),                              # no rows
    pd.DataFrame({"a": np.float32([1.1, 2.2]), "b": [1.0, 2.0]}),  # float32
    pd.DataFrame({"a": pd.array([1, None], dtype="Int64"), "b": [1.0, 2.0]}),
    pd.DataFrame({"a": pd.Categorical(["u", "v"]), "b": [1.0, 2.0]}),
    pd.DataFrame({"a": pd.to_datetime(["2026-01-01", "2026-01-02"]), "b": [1.0, 2.0]}),
    pd.DataFrame({"a": pd.Series([1.5, "x"], dtype=object), "b": [1.0, 2.0]}),
], ids=["comma", "quote", "newline", "quoted-name", "int-names", "one-column", "no-rows",
        "float32", "Int64", "categorical", "datetime", "mixed-object"])
def test_declines_what_it_does_not_know_and_write_csv_still_matches_pandas(df, tmp_path):
    assert column_text(df) is None
    out = tmp_path / "t.csv"
    io.write_csv(df, out)
    assert out.read_bytes() == pandas_text(df).encode()


def test_declines_without_a_float_format():
    assert column_text(sweep_like(), float_format=None) is None


def test_write_csv_writes_the_pandas_bytes(tmp_path):
    df = sweep_like(n=200, seed=3)
    out = tmp_path / "t.csv"
    io.write_csv(df, out)
    assert out.read_bytes() == pandas_text(df).encode()
    assert [p.name for p in tmp_path.iterdir()] == ["t.csv"]


def test_duplicate_column_names():
    df = pd.DataFrame([[1.0, 2.0, 3.0]], columns=["a", "a", "b"])
    assert column_text(df) == pandas_text(df)
