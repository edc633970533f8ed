"""The other models' data limits (`chapter4.data_limits`, on one reused off-screen axes)
are those of the figure `chapter4.draw` gives them, so each figure's shared axes are the
same as if every model's figure were drawn in full."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from cyclimb.figures import chapter4, registry  # noqa: E402

from .sweep_tables import small_tables  # noqa: E402

SADDLES = [72.0, 75.0, 100.0]
FAMILIES = ("profiles", "acceleration", "cadence", "saddle", "friction")


@pytest.fixture(scope="module")
def tables():
    return small_tables(SADDLES, [5.0, 64.0, 130.0], [0.0, 5.0])


def _drawable_specs(tables):
    """Every chapter-4 figure the small tables hold the rows of."""
    d = chapter4.Defaults(100.0, 0.0)
    for fam in FAMILIES:
        for fid in registry.figures_for(fam):
            spec = registry.get_figure(fid)
            try:
                chapter4.select(spec, "consistent", tables["consistent"], d)
            except ValueError:  # a crank speed or height the small tables do not hold
                continue
            yield spec


def test_data_limits_are_those_of_the_fully_drawn_figure(tables):
    d = chapter4.Defaults(100.0, 0.0)
    kinds, none = set(), 0
    specs = list(_drawable_specs(tables))
    for spec in specs:
        for m in ("printed", "consistent"):
            fig, _ = chapter4.draw(spec, m, tables[m], d)
            (ax,) = fig.axes
            box = chapter4.data_limits(spec, m, tables[m], d)
            if not ax.lines:
                assert box is None, spec.figure
                none += 1
            else:
                assert tuple(box.bounds) == tuple(ax.dataLim.bounds), (spec.figure, m)
                kinds.add(spec.kind)
            plt.close(fig)
    # the case this test is about: every kind of chapter-4 figure, and unreachable ones
    assert kinds == {"moment", "components", "average_vs_accel", "average_vs_saddle",
                     "moment_vs_cadence", "friction"}
    assert none > 0 and len(specs) > 20


def test_shared_axes_hold_both_models(tables):
    """Each model's figure gets the same limits, holding the other model's curves."""
    d = chapter4.Defaults(100.0, 0.0)
    spec = registry.get_figure("fig4_36a")
    fig_p, _ = chapter4.draw(spec, "printed", tables["printed"], d,
                             others={"consistent": tables["consistent"]})
    fig_c, _ = chapter4.draw(spec, "consistent", tables["consistent"], d,
                             others={"printed": tables["printed"]})
    (ax_p,), (ax_c,) = fig_p.axes, fig_c.axes
    assert ax_p.get_ylim() == ax_c.get_ylim() and ax_p.get_xlim() == ax_c.get_xlim()
    for ax in (ax_p, ax_c):
        lo, hi = ax.get_ylim()
        for m in ("printed", "consistent"):
            box = chapter4.data_limits(spec, m, tables[m], d)
            assert lo < box.y0 and box.y1 < hi
    plt.close(fig_p)
    plt.close(fig_c)
