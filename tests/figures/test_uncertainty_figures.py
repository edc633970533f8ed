"""The uncertainty notebook's whole figures and its hinge table."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from cyclimb.figures import uncertainty as fu  # noqa: E402
from cyclimb.figures.style import figure_problems  # noqa: E402

MODELS = ("consistent", "printed")


@pytest.fixture(autouse=True)
def _paper_style():
    with plt.style.context("cyclimb.figures.paper"):
        yield
    plt.close("all")


def _samples(n=200):
    rng = np.random.default_rng(1)
    dtype = [("knee_mean_abs_Nm_ref", float), ("hip_mean_abs_Nm_ref", float),
             ("knee_argmin_saddle_pct", float), ("knee_argmax_saddle_pct", float)]
    out = {}
    for k, m in enumerate(MODELS):
        arr = np.zeros(n, dtype=dtype)
        arr["knee_mean_abs_Nm_ref"] = rng.normal(20 + k, 1, n)
        arr["hip_mean_abs_Nm_ref"] = rng.normal(40 + k, 1, n)
        arr["knee_argmin_saddle_pct"] = rng.choice([72.0, 75.0], n)
        arr["knee_argmax_saddle_pct"] = 100.0
        out[m] = arr
    return out


def _sobol():
    rows = []
    for m in MODELS:
        for output in (*fu.SOBOL_OUTPUTS, *fu.HINGE_OUTPUTS[:2]):
            for i, (name, st) in enumerate((("H", 0.6), ("mu", 0.3), ("l_x", 0.01))):
                rows.append({"model": m, "output": output, "input": name, "ST": st,
                             "ST_conf": 0.001, "S1": st / 2, "S1_conf": 0.001,
                             "constant": False, "mean": 1.0 + i, "min": 0.0, "max": 2.0})
    return pd.DataFrame(rows)


def test_distributions_figure_marks_each_models_nominal_value():
    nominal = pd.DataFrame({"model": list(MODELS), "knee_mean_abs_Nm": [21.5, 22.5],
                            "hip_mean_abs_Nm": [41.5, 42.5]})
    fig = fu.distributions_figure(_samples(), nominal)
    knee, hip = fig.axes
    assert [ln.get_xdata()[0] for ln in knee.lines if ln.get_linestyle() == "--"] == [21.5, 22.5]
    assert [ln.get_xdata()[0] for ln in hip.lines if ln.get_linestyle() == "--"] == [41.5, 42.5]
    assert len(knee.patches) == 2  # one histogram per model
    assert "n = 200" in fig.legends[0].get_texts()[0].get_text()
    assert figure_problems(fig) == []


def test_sobol_figure_has_a_row_per_model_and_a_column_per_output():
    fig = fu.sobol_figure(_sobol(), MODELS)
    assert len(fig.axes) == len(MODELS) * len(fu.SOBOL_OUTPUTS)
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0].startswith("consistent model: ") and titles[-1].startswith("printed model")
    assert figure_problems(fig) == []


def test_saddle_optima_and_claim_figures_draw_one_panel_per_model():
    fig = fu.saddle_optima_figure(_samples(), ["72", "75", "100"])
    assert len(fig.axes) == 2
    least = fig.axes[0].containers[0]  # the fractions at 72, 75, 100 % sum to 1
    assert sum(p.get_height() for p in least) == pytest.approx(1.0)
    claims = pd.DataFrame({"model": ["consistent", "printed"], "claim": ["c1", "c1"],
                           "probability": [0.25, np.nan], "ci_low": [0.2, np.nan],
                           "ci_high": [0.3, np.nan]})
    fig = fu.claim_probability_figure(claims)
    assert [t.get_text() for t in fig.axes[0].texts] == ["0.25", "undefined"]


def test_hinge_table_names_the_input_of_largest_total_index():
    table = fu.hinge_table(_sobol())
    assert list(table.index.get_level_values("output").unique()) == sorted(fu.HINGE_OUTPUTS[:2])
    assert set(table["input"]) == {"H"}
    assert (table["ST"] == 0.6).all()
