"""The claims' row look-up (claim_tables.rows_at) selects what np.isclose on every row
selects, at friction 0, and replays the same rows and substituted heights."""

import numpy as np
import pandas as pd

from cyclimb.evidence.claim_tables import Tables, memo, rows_at


def _table():
    rpm = [64.0, 64.0 + 1e-9, 64.001, 80.0, np.nan, 64.0]
    return pd.DataFrame({"cadence_rpm": rpm,
                         "saddle_pct": [100.0, 100.0, 100.0, 100.0, 100.0, 95.0],
                         "saddle_computed_pct": [99.4, 99.4, 99.4, 99.4, 99.4, 95.0],
                         "friction_coeff": [0.0, -0.0, 0.0, 0.0, 0.0, 0.1],
                         "value": np.arange(6.0)})


def _reference(df, cond):
    m = np.ones(len(df), bool)
    for k, v in cond.items():
        m &= np.isclose(df[k].to_numpy(float), v)
    return df[m & (df["friction_coeff"].to_numpy(float) == 0.0)]


def test_rows_match_isclose_on_every_row():
    df = _table()
    t = Tables("consistent", df, df)
    for cond in ({"cadence_rpm": 64.0}, {"cadence_rpm": 64.0, "saddle_pct": 100.0},
                 {"saddle_pct": 95.0}, {"cadence_rpm": 80.0}, {"cadence_rpm": 70.0}, {}):
        got = rows_at(t, df, cond)
        pd.testing.assert_frame_equal(got, _reference(df, cond))
        assert rows_at(t, df, cond) is got  # replayed
    assert list(rows_at(t, df, {"cadence_rpm": 64.0})["value"]) == [0.0, 1.0]


def test_replayed_rows_record_their_substituted_heights():
    df = _table()
    t = Tables("consistent", df, df)
    rows_at(t, df, {"saddle_pct": 100.0})
    assert t.substituted == {(100.0, 99.4)}
    t.substituted.clear()
    rows_at(t, df, {"saddle_pct": 100.0})
    assert t.substituted == {(100.0, 99.4)}


def test_memo_is_per_rows_object():
    df = _table()
    t = Tables("consistent", df, df)
    rows = rows_at(t, df, {"cadence_rpm": 64.0})
    calls = []
    first = memo(t, "n", rows, lambda r: calls.append(1) or len(r))
    assert memo(t, "n", rows, lambda r: calls.append(1) or len(r)) == first == 2
    other = rows_at(t, df, {"cadence_rpm": 80.0})
    assert memo(t, "n", other, lambda r: calls.append(1) or len(r)) == 1
    assert len(calls) == 2
