"""The verdict of record per claim and model, and the text forms of the check values."""

import numpy as np
import pandas as pd
import pytest

from cyclimb.evidence.claim_tables import CheckValue
from cyclimb.evidence.claim_values import (
    format_values,
    parse_values,
    substitution_pairs,
    substitution_text,
)
from cyclimb.evidence.claim_verdicts import claim_verdicts, differing_readings


def test_values_read_back_as_written():
    cv = CheckValue(("ankle 10 rpm", "knee 10 rpm", "hip 10 rpm"),
                    {"ratio_pct": np.array([0.011874, 0.2968, np.nan]),
                     "spread_pct": np.array([2.0, 2.0, 2.0])})
    text = format_values(cv)
    assert text == ("ratio_pct=0.01187 (ankle 10 rpm), 0.2968 (knee 10 rpm), nan (hip 10 "
                    "rpm); spread_pct=2 (all 3)")
    ratio, spread = parse_values(text)
    assert ratio.name == "ratio_pct" and ratio.values == ("0.01187", "0.2968", "nan")
    assert ratio.conditions == cv.labels and ratio.n_conditions == (1, 1, 1)
    assert (spread.name, spread.values, spread.n_conditions) == ("spread_pct", ("2",), (3,))
    # text that is not name=... is one unnamed measure; nothing is no measure
    (whole,) = parse_values("no value")
    assert (whole.name, whole.values) == ("", ("no value",)) and parse_values("") == []


def test_substitution_pairs_read_back_as_written():
    pairs = [(100.0, 99.4), (80.0, 80.5)]
    text = substitution_text(pairs)
    assert text.startswith("saddle 80 % computed at 80.5 %, 100 % computed at 99.4 %")
    assert substitution_pairs(text) == sorted(pairs)
    assert substitution_text([]) == "" and substitution_pairs("") == []


def _results():
    rows = [  # claim, model, reading, options, figure saddle, default, verdict
        ("C1", "m", "defaults; saddle_pct=100", "defaults", 100, True, "reproduces"),
        ("C1", "m", "defaults; saddle_pct=72", "defaults", 72, False, "does not"),
        ("C1", "m", "defaults; saddle_pct=75", "defaults", 75, False, "reproduces"),
        ("C1", "m", "other; saddle_pct=100", "other", 100, False, "does not"),
        ("C2", "m", "other; as stated", "other", np.nan, False, "partly"),
        ("C2", "m", "defaults; as stated", "defaults", np.nan, True, "partly"),
        ("C3", "m", "defaults; as stated", "defaults", np.nan, False, "does not"),
    ]
    df = pd.DataFrame(rows, columns=["claim_id", "model", "reading", "options",
                                     "figure_saddle_pct", "default_reading", "verdict"])
    df["value"] = [f"x={i}" for i in range(len(df))]
    df["substitution"] = ["saddle 100 % computed at 99.4 % (nearest reachable height, "
                          "E-REACH)"] + [""] * (len(df) - 1)
    return df


@pytest.mark.parametrize("as_text", [False, True])
def test_the_default_reading_is_the_verdict_of_record(as_text):
    res = _results()
    if as_text:  # as the report reads the CSV: every cell a string, empty for NaN
        res = res.astype(str).replace("nan", "")
    v = claim_verdicts(res).set_index("claim_id")
    assert list(v["verdict"]) == ["reproduces", "partly", "does not"]
    assert list(v["value"]) == ["x=0", "x=5", "x=6"]  # C2's marked row, not its first
    assert list(v["n_other_readings"]) == [3, 1, 0]
    assert (v.loc["C1", "saddle_thesis_pct"], v.loc["C1", "saddle_computed_pct"]) \
        == (100.0, 99.4)
    assert v.loc[["C2", "C3"], "saddle_thesis_pct"].isna().all()
    d = differing_readings(res)
    assert list(zip(d["claim_id"], d["verdict"], d["options"], strict=True)) == [
        ("C1", "does not", "defaults"), ("C1", "does not", "other")]
    assert list(d["figure_saddle_pct"]) == [72.0, 100.0]
