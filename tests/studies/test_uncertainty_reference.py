"""The uncertainty figures' reference rows: the nominal rider and the sampling exclusions."""

import numpy as np
import pandas as pd
import pytest

from cyclimb.studies import uncertainty
from cyclimb.studies import uncertainty_reference as ur

CONDITIONS = {"claim_rpm": 64, "sobol_saddle_pct": 75, "cadence_accel_m_s2": 0.0}


def _averages(offset=0.0):
    rows = [{"cadence_rpm": rpm, "accel_m_s2": a, "saddle_pct": s, "friction_coeff": mu,
             "knee_mean_abs_Nm": rpm + s + a + offset}
            for rpm in (50.0, 64.0) for a in (0.0, 2.0) for s in (72.0, 75.0)
            for mu in (0.0, 0.05)]
    return pd.DataFrame(rows)


def test_nominal_table_picks_the_reference_condition_of_each_model():
    table = ur.nominal_table({"consistent": _averages(), "printed": _averages(100.0)},
                             CONDITIONS)
    assert list(table["knee_mean_abs_Nm"]) == [64.0 + 75.0, 64.0 + 75.0 + 100.0]
    assert (table["friction_coeff"] == 0.0).all() and (table["accel_m_s2"] == 0.0).all()


def test_nominal_table_names_a_missing_condition():
    with pytest.raises(ValueError, match=r"0 rows at cadence_rpm=64.*saddle_pct=80"):
        ur.nominal_table({"consistent": _averages()}, {**CONDITIONS, "sobol_saddle_pct": 80})


def test_excluded_table_counts_the_samples_still_undefined():
    specs = uncertainty.read_inputs()
    samples = {"printed": np.array([(True,), (False,), (True,), (True,)],
                                   dtype=[("reachable_cad", bool)])}
    table = ur.excluded_table(specs, samples)
    assert set(table["model"]) == {"printed"}
    assert (table["share_undefined_samples"] == 0.25).all()
    assert table["kept"].any()


def test_reference_condition_is_the_nominal_tables_own():
    table = ur.nominal_table({"consistent": _averages(), "printed": _averages(100.0)},
                             {**CONDITIONS, "claim_rpm": 50, "sobol_saddle_pct": 72})
    assert ur.reference_condition(table) == {"cadence_rpm": 50.0, "accel_m_s2": 0.0,
                                             "saddle_pct": 72.0}


def test_reference_condition_refuses_rows_that_disagree():
    a = ur.nominal_table({"consistent": _averages()}, CONDITIONS)
    b = ur.nominal_table({"printed": _averages()}, {**CONDITIONS, "sobol_saddle_pct": 72})
    with pytest.raises(ValueError, match="different reference conditions"):
        ur.reference_condition(pd.concat([a, b], ignore_index=True))
    with pytest.raises(ValueError, match="no row"):
        ur.reference_condition(a.iloc[:0])


def test_captions_name_the_runs_condition():
    table = ur.nominal_table({"consistent": _averages()},
                             {**CONDITIONS, "claim_rpm": 50, "sobol_saddle_pct": 72})
    text = ur.captions(table)
    assert set(text) == {"fig7_02", "fig7_03", "fig7_04"}
    assert "at 50 rpm, 72 % saddle height" in text["fig7_02"]
    assert "at 50 rpm, 72 % saddle height" in text["fig7_03"]
    assert text["fig7_04"].endswith("at 50 rpm.")
    assert not any("64" in t or "75 %" in t for t in text.values())


def test_uncertainty_notebook_takes_its_captions_from_the_run():
    """Figures 7.2-7.4's captions are :func:`captions` of the run's nominal table."""
    from pathlib import Path

    src = (Path(__file__).parents[2] / "notebooks" / "uncertainty.py").read_text()
    assert 'caption = captions(uq["nominal"])' in src
    for fig in ("fig7_02", "fig7_03", "fig7_04"):
        assert f'Markdown(caption["{fig}"])' in src
    assert "at 64 rpm" not in src
