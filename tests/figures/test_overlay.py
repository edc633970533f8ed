"""Both models on one set of axes, the claimed features marked, substitutions said."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from cyclimb.figures import chapter4, claimed, overlay, registry  # noqa: E402

from .sweep_tables import small_tables  # noqa: E402

SADDLES = [72.0, 75.0, 80.0, 85.0, 90.0, 95.0, 100.0]


@pytest.fixture(scope="module")
def tables():
    return small_tables(SADDLES, [5.0, 40.0, 64.0, 130.0], [0.0, 1.0, 2.0, 3.0, 4.0, 5.0])


def _texts(fig, gid):
    return [t for ax in fig.axes for t in ax.texts if t.get_gid() == gid]


def test_fig_4_36_overlays_both_models_and_marks_the_claimed_crossings(tables):
    spec = registry.get_figure("fig4_36a")
    fig, status = overlay.draw_overlay(spec, tables, chapter4.Defaults(100.0, 0.0))
    (ax,) = fig.axes
    labels = [ln.get_label() for ln in ax.lines if not ln.get_label().startswith("_")]
    assert {lab.rsplit(", ", 1)[1] for lab in labels} == {"printed", "consistent"}
    assert len(labels) == 6  # three joints per model
    # the thesis's 50 and 64 rpm (claims C4.5-02, C4.5-03) as dotted lines
    marked = {ln.get_xdata()[0] for ln in ax.lines if (ln.get_gid() or "").startswith("claim")}
    assert marked == {50.0, 64.0}
    assert status == "substituted: consistent: 99.4 % for 100 % (E-REACH)"
    assert any("drawn at 99.4 %" in t.get_text() for t in _texts(fig, "substituted"))
    plt.close(fig)


def test_components_get_one_panel_per_model_with_identical_axes(tables):
    spec = registry.get_figure("fig4_43b")  # components at 90 %: both models reach it
    fig, status = overlay.draw_overlay(spec, tables, chapter4.Defaults(100.0, 0.0))
    a, b = fig.axes
    assert a.get_ylim() == b.get_ylim() and a.get_xlim() == b.get_xlim()
    assert [a.get_title().split(":")[0], b.get_title().split(":")[0]] == ["printed",
                                                                         "consistent"]
    # one legend, right of the last panel, outside both axes
    assert a.get_legend() is None
    assert [t.get_text() for t in b.get_legend().get_texts()] == [
        "inertial torque", "vertical force", "horizontal force", "ankle moment"]
    _assert_outside(fig, b)
    assert status == "ok"
    plt.close(fig)


def _assert_outside(fig, ax):
    """The axes' legend is drawn right of the axes, so it covers no curve."""
    renderer = fig.canvas.get_renderer()
    assert ax.get_legend().get_window_extent(renderer).x0 > ax.get_window_extent(renderer).x1


def test_both_models_on_one_axes_have_their_legend_beside_it(tables):
    fig, _ = overlay.draw_overlay(registry.get_figure("fig4_36b"), tables,
                                  chapter4.Defaults(100.0, 0.0))
    (ax,) = fig.axes
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "Knee, printed" in labels and "Knee, consistent" in labels
    _assert_outside(fig, ax)
    plt.close(fig)


def test_single_model_figure_says_substituted_on_its_face(tables):
    spec = registry.get_figure("fig4_41a")  # 100 %
    fig, status = chapter4.draw(spec, "consistent", tables["consistent"],
                                chapter4.Defaults(100.0, 0.0))
    assert status.startswith("substituted: 99.4 % for 100 %")
    assert fig.axes[0].lines and _texts(fig, "substituted")
    plt.close(fig)
    fig, status = chapter4.draw(spec, "printed", tables["printed"], chapter4.Defaults(100.0, 0.0))
    assert status == "ok" and not _texts(fig, "substituted")
    plt.close(fig)


def test_claims_name_their_figures():
    assert claimed.figure_numbers("4.1, Figs 4.1b-4.5b") == {f"4.{n}b" for n in range(1, 6)}
    assert claimed.figure_numbers("4.5, Fig 4.36") == {"4.36", "4.36a", "4.36b"}
    marks = claimed.marks_for(registry.get_figure("fig4_01a"))
    # C4.1-06 (max 30), C4.1-07 (min 150), C4.1-08 (crossings 90, 270) of data/claims.csv
    assert {m.x for m in marks} == {30.0, 90.0, 150.0, 270.0}
    assert claimed.marks_for(registry.get_figure("fig4_06")) == ()


def test_index_accepts_the_substituted_status(tmp_path):
    out = tmp_path / "index.csv"
    registry.write_index(["consistent", "both"], out,
                         {("consistent", "fig4_41a"): "substituted: 99.4 % for 100 % (E-REACH)",
                          ("both", "fig4_41a"): "ok"}, figures=["fig4_41a"])
    text = out.read_text()
    assert "figures/both/fig4_41a.png" in text and "substituted: 99.4 %" in text


def test_index_figures_per_model(tmp_path):
    out = tmp_path / "index.csv"
    registry.write_index(["consistent", "both"], out, {},
                         figures={"consistent": ["fig4_41a", "fig8_01"], "both": ["fig4_41a"]})
    rows = out.read_text().splitlines()[1:]
    assert sorted(r.split(",")[:2] == ["fig4_41a", "both"] for r in rows).count(True) == 1
    assert not any(r.startswith("fig8_01,both") for r in rows) and len(rows) == 3
