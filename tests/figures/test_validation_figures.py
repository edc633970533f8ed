"""The validation notebook's whole figures: what each panel draws, and the status table."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from cyclimb.figures import validation_figures as vf  # noqa: E402
from cyclimb.figures.style import figure_problems  # noqa: E402

ANGLES = np.arange(0.0, 360.0, 30.0)


@pytest.fixture(autouse=True)
def _paper_style():
    with plt.style.context("cyclimb.figures.paper"):
        yield
    plt.close("all")


def _cadence_map():
    rows = []
    for joint in ("knee", "hip", "sum"):
        for load in ("thesis", "park_caldwell"):
            for foot in ("vertical", "horizontal"):
                for k, power in enumerate((100.0, 200.0, 300.0)):
                    rows.append({"joint": joint, "saddle_definition": "vertical", "load": load,
                                 "foot_reference": foot, "power_W": power,
                                 "min_cadence_rpm": 60.0 + 10 * k,
                                 "min_location": "interior" if k < 2 else "upper_edge"})
    return pd.DataFrame(rows)


def _published():
    return pd.DataFrame({"id": ["macintosh_2000_100W", "macintosh_2000_200W", "other_1"],
                         "model_power_W": [50.0, 100.0, 300.0], "value": [57.0, 76.0, 90.0]})


def _measured_profiles():
    rows = []
    for load, rpm in (("thesis_500N", 64.0), ("park_caldwell", 90.0),
                      ("park_caldwell_seam_kept", 90.0), ("kautz_low_level", 64.0)):
        for cadence in (rpm, rpm + 10):
            for saddle, reachable in ((95.0, True), (100.0, False), (75.0, True)):
                for a in ANGLES:
                    rows.append({"load": load, "cadence_rpm": cadence, "saddle_pct": saddle,
                                 "reachable": reachable, "pedal_offset_deg": 0.0,
                                 "crank_angle_deg": a, "ankle_Nm": 1.0, "knee_Nm": 2.0,
                                 "hip_Nm": saddle + cadence})
    return pd.DataFrame(rows)


def _constant_power():
    rows = []
    for variant in ("default", "other"):
        for saddle, reachable in ((72.0, True), (95.0, True), (100.0, False)):
            for factor in (0.5, 1.0):
                for rpm in (40.0, 80.0, 120.0):
                    rows.append({"variant": variant, "saddle_pct": saddle, "reachable": reachable,
                                 "power_factor": factor, "power_W": 570.0 * factor,
                                 "cadence_rpm": rpm, "knee_mean_abs_Nm": saddle + rpm,
                                 "hip_mean_abs_Nm": saddle - rpm})
    minima = pd.DataFrame({"joint": ["knee", "hip", "ankle"], "variant": "default",
                           "saddle_pct": 95.0, "reachable": True, "power_factor": 1.0,
                           "min_cadence_rpm": [80.0, 120.0, 40.0], "published_rpm": 105.0})
    return pd.DataFrame(rows), minima


def test_optimum_cadence_figure_marks_only_macintosh_and_drops_grid_edge_optima():
    fig = vf.optimum_cadence_figure({"optimum_cadence_vs_power": _cadence_map(),
                                     "published": _published()})
    assert isinstance(fig, Figure)
    assert len(fig.axes) == 3
    for ax in fig.axes:
        marks = [ln for ln in ax.lines if ln.get_marker() == "o"]
        assert len(marks) == 1
        np.testing.assert_array_equal(marks[0].get_xdata(), [50.0, 100.0])  # not other_1
        curves = [ln for ln in ax.lines if ln.get_marker() != "o" and len(ln.get_xdata()) == 3]
        assert len(curves) == 4  # two loads x two foot readings
        for ln in curves:  # the optimum at the power grid's edge is not drawn
            assert np.isnan(np.asarray(ln.get_ydata(), float)[-1])
    assert len(fig.legends) == 1 and not any(ax.get_legend() for ax in fig.axes)
    assert figure_problems(fig) == []


def test_constant_power_figure_draws_the_highest_reachable_default_height():
    curves, minima = _constant_power()
    fig = vf.constant_power_figure("consistent", {"constant_power_curves": curves,
                                                  "constant_power_minima": minima})
    assert len(fig.axes) == 2
    knee, hip = fig.axes
    lines = [ln for ln in knee.lines if len(ln.get_xdata()) == 3]
    assert len(lines) == 2  # one per power factor
    # 95 % is the highest reachable height: knee = saddle + rpm
    np.testing.assert_allclose(lines[0].get_ydata(), [135.0, 175.0, 215.0])
    np.testing.assert_allclose([ln for ln in hip.lines if len(ln.get_xdata()) == 3][0]
                               .get_ydata(), [55.0, 15.0, -25.0])
    published = [ln for ln in knee.lines if ln.get_linestyle() == ":"]
    assert len(published) == 1 and published[0].get_xdata()[0] == 105.0
    assert "saddle 95 %" in fig.legends[0].get_title().get_text()
    assert figure_problems(fig) == []


def test_minima_table_keeps_knee_and_hip_of_reachable_rows():
    _, minima = _constant_power()
    table = vf.minima_table(minima)
    assert set(table.columns.get_level_values("joint")) == {"knee", "hip"}
    assert table.loc[("default", 95.0), ("knee", 1.0)] == 80.0


def test_measured_loads_figure_draws_main_loads_at_own_cadence_and_highest_height():
    fig = vf.measured_loads_figure("consistent", {"measured_profiles": _measured_profiles()})
    assert len(fig.axes) == 3
    hip = fig.axes[2]
    data = [ln for ln in hip.lines if len(ln.get_xdata()) == len(ANGLES)]
    labels = [ln.get_label() for ln in data]
    assert len(data) == 2  # the seam-kept and level-pedal variants are left out
    assert labels[0].startswith("thesis: 500 N") and labels[1].startswith("Park & Caldwell")
    # 95 % (100 % is unreachable) at each load's own, lowest, cadence: hip = saddle + rpm
    np.testing.assert_allclose(data[0].get_ydata(), 95.0 + 64.0)
    np.testing.assert_allclose(data[1].get_ydata(), 95.0 + 90.0)
    assert figure_problems(fig) == []


def test_measured_loads_figure_of_the_printed_model_says_why_it_is_empty():
    fig = vf.measured_loads_figure("printed", {"measured_profiles": pd.DataFrame()})
    (ax,) = fig.axes
    assert not ax.lines
    texts = [t.get_text() for t in ax.texts if t.get_gid() == "not_reachable"]
    assert texts and "consistent model only" in texts[0].replace("\n", " ")


def test_make_figures_saves_fig8_01_first_and_writes_its_status(tmp_path):
    tables = {"optimum_cadence_vs_power": _cadence_map(), "published": _published()}
    defaults = vf.Defaults(100.0, 0.0)
    status = vf.make_figures("consistent", tables, defaults, tmp_path / "figs", only="fig8_01",
                             status_csv=tmp_path / "status.csv")
    assert status.to_dict(orient="records") == [{"figure": "fig8_01", "status": "ok"}]
    assert (tmp_path / "figs" / "fig8_01.png").is_file()
    assert pd.read_csv(tmp_path / "status.csv").equals(status)
    none = vf.make_figures("consistent", tables, defaults, tmp_path / "none", only="none")
    assert none.empty and list(none.columns) == ["figure", "status"]
