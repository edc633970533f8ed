"""Every statistic of the subject responses as one table each, written and read back."""

import pandas as pd
import pytest

from cyclimb.evidence import subject_tables as st
from cyclimb.evidence.subject_data import load_responses
from cyclimb.io import data_dir, write_csv


@pytest.fixture(scope="module")
def computed():
    d = data_dir()
    responses = load_responses(d / "subject_responses.csv",
                               sha256_path=d / "subject_responses.sha256")
    printed = pd.read_csv(d / "table_summary_rows.csv", dtype=str)
    # The tables' shape and round trip do not depend on the resamples (config/ci.yaml's 20).
    return st.subject_tables(responses, printed, n_boot=20)


def test_one_table_per_analysis_and_no_agreement_without_model_averages(computed):
    tables, limitations = computed
    assert tuple(tables) == st.TABLES[:-1]
    assert set(tables["friedman"]["joint"]) == {"ankle", "knee", "hip"}
    assert (tables["friedman"]["pvalue"] < 0.05).all()  # Tables 3.1-3.6: heights differ
    assert tables["pairwise_wilcoxon"]["pvalue_holm"].ge(
        tables["pairwise_wilcoxon"]["pvalue"]).all()
    assert limitations and tables["po_check"]["verdict"].iloc[0] in limitations


def test_read_tables_gives_back_what_was_written(computed, tmp_path):
    tables, limitations = computed
    for name, table in tables.items():
        write_csv(table, tmp_path / f"{name}.csv", float_format=None)
    (tmp_path / "limitations.txt").write_text(limitations + "\n")
    back = st.read_tables(tmp_path)
    assert "ordering_agreement" not in back
    assert back["limitations"] == limitations
    pd.testing.assert_frame_equal(back["friedman"], tables["friedman"])
    (tmp_path / "friedman.csv").unlink()
    with pytest.raises(FileNotFoundError, match="friedman.csv"):
        st.read_tables(tmp_path)
