"""A chapter-4 figure prints the saddle height its curves were computed at.

Under the consistent model's default reading 100 % cannot close the linkage, so its
rows at the thesis's 100 % are computed at 99.4 % (``saddle_computed_pct``, erratum
E-REACH). Every saddle height a figure prints (axes titles, legend entries, the note under
the axes, the x values of the averages against saddle height) must be the height of the
rows it draws, for one model and for both models on one axes.
"""

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from cyclimb.figures import chapter4, overlay, registry  # noqa: E402

from .sweep_tables import small_tables  # noqa: E402

SADDLES = [72.0, 75.0, 80.0, 85.0, 90.0, 95.0, 100.0]
#: One figure of each kind whose conditions the small tables hold (profiles at 10 and
#: 64 rpm), drawn where the thesis states no height at 100 %; fig4_41a/b and fig4_43b
#: state 100 % and 90 % (a height both models close) themselves.
FIGURES = ["fig4_01a", "fig4_01b", "fig4_37a", "fig4_41a", "fig4_41b", "fig4_43b",
           "fig4_06", "fig4_36a", "fig4_36b", "fig4_48"]
MODELS = ("printed", "consistent")


@pytest.fixture(scope="module")
def tables():
    return small_tables(SADDLES, [5.0, 10.0, 64.0, 130.0], [0.0, 1.0, 2.0, 3.0, 4.0, 5.0])


def _texts(fig) -> list[str]:
    """Every text of a figure a reader sees: titles, legend entries and titles, notes."""
    out = []
    for ax in fig.axes:
        out += [ax.get_title(loc) for loc in ("left", "center", "right")]
        out += [t.get_text() for t in ax.texts]
        leg = ax.get_legend()
        if leg is not None:
            out += [leg.get_title().get_text()] + [t.get_text() for t in leg.get_texts()]
    out += [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    return [" ".join(t.split()) for t in out if t]  # wrapped text read as one line


def _computed(sel) -> set[float]:
    """Saddle heights [%] the selection's rows were computed at."""
    return {round(float(h), 6) for h in sel.rows["saddle_computed_pct"]}


def _printed_for_one_model(texts) -> set[float]:
    """Heights printed as "saddle X %" or "drawn at X %" (the drawn height), one model."""
    found = set()
    for t in texts:
        found |= {float(x) for x in re.findall(r"(?:saddle|drawn at) (\d+(?:\.\d+)?) %", t)}
    return found


@pytest.mark.parametrize("saddle", [100.0])
@pytest.mark.parametrize("fid", FIGURES)
@pytest.mark.parametrize("model", MODELS)
def test_one_model_figure_prints_the_height_its_rows_were_computed_at(tables, fid, model,
                                                                      saddle):
    spec = registry.get_figure(fid)
    defaults = chapter4.Defaults(saddle, 0.0)
    sel = chapter4.select(spec, model, tables[model], defaults)
    fig, _ = chapter4.draw(spec, model, tables[model], defaults)
    try:
        if spec.kind == "average_vs_saddle":  # heights are the x values
            xs = {round(float(x), 6) for ln in fig.axes[0].lines for x in ln.get_xdata()}
            assert xs == _computed(sel)
            printed = _printed_for_one_model(_texts(fig))
            assert printed <= _computed(sel)
        else:
            assert _printed_for_one_model(_texts(fig)) == _computed(sel)
    finally:
        plt.close(fig)


def _printed_per_model(texts, models) -> dict[str, set[float]]:
    """Heights each model is printed at where the models share a figure. A text that
    starts with "<model>:" (a panel title, the note under the axes) is that model's; in
    any other text "<model> model: X %" names a model's height, and a "saddle X %" holds
    for every model the text does not name."""
    out: dict[str, set[float]] = {m: set() for m in models}
    for t in texts:
        head = next((m for m in models if t.startswith(f"{m}:")), None)
        if head is not None:
            out[head] |= _printed_for_one_model([t])
            continue
        plain = _printed_for_one_model([t])
        for m in models:
            named = {float(x) for x in re.findall(rf"\b{m} model: (\d+(?:\.\d+)?) %", t)}
            out[m] |= named or plain
    return out


@pytest.mark.parametrize("saddle", [100.0])
@pytest.mark.parametrize("fid", [f for f in FIGURES if f != "fig4_48"])
def test_overlay_prints_each_model_at_the_height_its_rows_were_computed_at(tables, fid,
                                                                           saddle):
    spec = registry.get_figure(fid)
    defaults = chapter4.Defaults(saddle, 0.0)
    fig, _ = overlay.draw_overlay(spec, tables, defaults)
    try:
        want = {m: _computed(chapter4.select(spec, m, tables[m], defaults)) for m in MODELS}
        assert _printed_per_model(_texts(fig), MODELS) == want
    finally:
        plt.close(fig)


def test_the_consistent_model_is_drawn_at_99_4_for_100(tables):
    """The case the test above guards: the data say 99.4 %, and so must the title."""
    spec = registry.get_figure("fig4_36a")
    sel = chapter4.select(spec, "consistent", tables["consistent"], chapter4.Defaults(100, 0))
    assert _computed(sel) == {99.4}
    assert sel.title == "saddle 99.4 % (100 % does not close), 0 m/s$^2$"
    both = [chapter4.select(spec, m, tables[m], chapter4.Defaults(100, 0)) for m in MODELS]
    assert overlay.shared_title(both) == ("saddle 100 % (consistent model: 99.4 %, 100 % "
                                          "does not close), 0 m/s$^2$")


@pytest.mark.parametrize("thesis, drawn, words", [
    (75.0, {"printed": 75.0}, "saddle 75 %"),
    (100.0, {"consistent": 99.4}, "saddle 99.4 % (100 % does not close)"),
    (100.0, {"printed": 100.0, "consistent": 99.4},
     "saddle 100 % (consistent model: 99.4 %, 100 % does not close)"),
    (100.0, {"printed": 99.5, "consistent": 99.4},
     "saddle 100 % (printed model: 99.5 %; consistent model: 99.4 %, 100 % does not close)"),
    (100.0, None, "saddle 100 %"),
])
def test_saddle_title_words(thesis, drawn, words):
    assert chapter4.saddle_title(thesis, drawn) == words
