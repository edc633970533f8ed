"""The validation's verdict tables and status table."""

import pandas as pd

from cyclimb.evidence import published
from cyclimb.evidence import validation_status as vs


def _summary():
    return pd.DataFrame({"comparison_kind": ["same quantity"] * 4 + ["analogue"],
                         "verdict": ["reproduces", "does not reproduce", "reproduces",
                                     published.NO_POWER, "not computed"]})


def test_status_rows_count_verdicts_per_kind_in_the_explained_order():
    comparison = pd.DataFrame({"status": ["pending", "ok", "skipped"]})
    measured = pd.DataFrame({"check": ["measured_kautz"], "status": ["ok"], "reason": ["r"],
                             "extra": [1]})
    table = vs.status_table(_summary(), comparison, measured)
    assert list(table.columns) == vs.STATUS_COLUMNS
    assert list(table["check"]) == ["published_values", "reference_comparison",
                                    "constant_power", "measured_kautz"]
    assert table["reason"][0] == ("primary comparison, same quantity: 2 reproduces, "
                                  "1 does not reproduce, 1 undetermined; analogues: "
                                  "0 reproduces, 0 does not reproduce, 1 undetermined")
    assert tuple(table.iloc[1]) == ("reference_comparison", "ok", "1 of 3 references "
                                    "compared; no digitised curve for the rest")


def test_no_compared_curve_is_pending_and_no_measured_loads_is_skipped():
    table = vs.status_table(_summary(), pd.DataFrame({"status": ["pending"]}), None)
    assert table.set_index("check").loc["reference_comparison", "status"] == "pending"
    assert tuple(table.iloc[-1]) == vs.MEASURED_SKIPPED
