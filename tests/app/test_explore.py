"""The explorer's update logic without a browser, and the animation's bytes."""

import hashlib
from dataclasses import replace

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from cyclimb.app import explore  # noqa: E402
from cyclimb.model.params import Options  # noqa: E402


def test_state_change_gives_new_curves():
    a = explore.update(explore.State(rpm=10.0))
    b = explore.update(explore.State(rpm=130.0))
    assert a.reachable and b.reachable and a.message is None
    # inertial terms scale with rpm^2: the curves differ by well over 1 N m somewhere
    assert np.max(np.abs(b.result.hip.total - a.result.hip.total)) > 1.0
    # the ankle torque component is the only part that depends on speed at the ankle
    assert not np.allclose(b.result.ankle.torque, a.result.ankle.torque)
    assert a.points.shape == (5, 2)


def test_stick_figure_segment_lengths():
    v = explore.update(explore.State(crank_angle_deg=135.0))
    from cyclimb import model as model_mod
    from cyclimb.model.params import thesis_bike, thesis_rider

    seg = model_mod.geometry(thesis_rider(), thesis_bike(), v.options)
    lengths = np.linalg.norm(np.diff(v.points, axis=0), axis=1)
    # crank, foot, shank, thigh: the loop closes to 1e-9 m
    np.testing.assert_allclose(lengths, [0.17, seg.l_f, seg.l_s, seg.l_t], atol=1e-9)


def test_unreachable_state_says_so():
    # hip_to_pedal (default): 100 % fails near bottom dead centre only
    v = explore.update(explore.State(saddle_pct=100.0, crank_angle_deg=180.0))
    assert not v.reachable and v.result is None
    assert v.message.startswith("not reachable") and "99.46" in v.message
    assert v.points is None and "cannot close" in v.stick_message


def test_printed_fixed_option_is_a_message():
    v = explore.update(explore.State(model="printed",
                                     options=Options(foot_reference="vertical")))
    assert not v.reachable and "cannot be used with model='printed'" in v.message


def test_explorer_redraws_without_browser():
    ex = explore.Explorer(explore.State())
    ex.set(saddle_pct=100.0)
    assert any(t.get_gid() == "not_reachable" for ax in ex.axes for t in ax.texts)
    ex.set(saddle_pct=75.0, knee_branch="minus")
    assert ex.view.options.knee_branch == "minus" and ex.view.reachable
    t = ex.time_changes("rpm", [20, 40, 60])
    # each change redraws (its time is measured, not asserted: speed lives in benchmarks/)
    assert t.shape == (3,) and np.all(np.isfinite(t) & (t > 0))
    assert ex.state.rpm == 60.0 and ex.image[:8] == b"\x89PNG\r\n\x1a\n"


def _artists(ex):
    return [list(ax.get_children()) for ax in ex.axes]


def _ydata(ex):
    return [np.array(line.get_ydata(), dtype=float) for ax in ex.axes for line in ax.lines]


#: One change per control, and the layer of the screen image it redraws from: a crank-angle
#: change moves only lines and titles, a new y limit redraws the moment axes' y axes, a new
#: limb length (rider height) the stick figure's axes too.
CHANGES = [({"rpm": 120.0}, "moments"), ({"accel": 4.0}, "moments"),
           ({"saddle_pct": 80.0}, "moments"), ({"mass": 110.0}, "moments"),
           ({"crank_angle_deg": 200.0}, "moving"), ({"height": 1.95}, "stick"),
           ({"model": "printed"}, "moments"), ({"knee_branch": "minus"}, "moments")]


@pytest.mark.parametrize("change,layer", CHANGES, ids=[next(iter(c)) for c, _ in CHANGES])
def test_each_control_change_moves_the_artists_without_clearing(change, layer):
    ex = explore.Explorer(explore.State())
    ex.set()
    children, ydata = _artists(ex), _ydata(ex)
    xlim0 = ex.axes[0].get_xlim()
    ex.set(**change)
    assert ex.view.reachable and ex.view.points is not None
    # the same artist objects in the same order: nothing cleared, made or removed
    assert all(len(a) == len(b) and all(x is y for x, y in zip(a, b, strict=True))
               for a, b in zip(children, _artists(ex), strict=True))
    moved = [not np.array_equal(a, b, equal_nan=True)
             for a, b in zip(ydata, _ydata(ex), strict=True)]
    stick = len(ex.axes[0].lines)
    if "crank_angle_deg" in change:
        # the stick figure and the crank-angle markers move, the curves stay
        assert any(moved[:stick]) and not any(moved[stick:])
        marks = [ax.lines[-2].get_xdata() for ax in ex.axes[1:]]
        assert all(np.all(np.asarray(m) == 200.0) for m in marks)
    else:
        assert sum(moved[stick:]) >= 3  # the moment curves take the new values
    if "height" in change:
        assert ex.axes[0].get_xlim() != xlim0  # limits follow the limb length
    assert ex.figure.redrawn == layer


def test_moved_artists_draw_the_figure_a_fresh_explorer_draws(tmp_path):
    """Saved after a run of control changes, the figure has the bytes of an explorer opened
    at the final state; on screen (the layered redraw) it differs in a few pixels at most."""
    import io

    from PIL import Image

    ex = explore.Explorer(explore.State())
    ex.set()
    for change, layer in CHANGES:
        if "model" not in change:  # the printed model's linkage does not close at 200 deg
            ex.set(**change)
            assert ex.figure.redrawn == layer  # moved in place, not drawn anew
    fresh = explore.Explorer(ex.state)
    saved = []
    for e in (ex, fresh):
        buf = io.BytesIO()
        e.fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
        saved.append(buf.getvalue())
    assert saved[0] == saved[1]
    fresh.set()
    a, b = (np.asarray(Image.open(io.BytesIO(e.image)), dtype=int) for e in (ex, fresh))
    assert a.shape == b.shape
    # where the moment axes' zero line crosses a crank-angle grid line (which is drawn first)
    assert np.count_nonzero(np.any(a != b, axis=-1)) < 100


def test_animation_bytes_deterministic(tmp_path):
    from cyclimb.app.explore import write_animation

    s = explore.State(n_angles=72)
    paths = [tmp_path / f"a{i}.gif" for i in range(2)]
    for p in paths:
        assert write_animation(s, p, n_frames=4, dpi=40) is None
    digests = {hashlib.sha256(p.read_bytes()).hexdigest() for p in paths}
    assert len(digests) == 1 and paths[0].read_bytes()[:6] == b"GIF89a"


def test_animation_of_unreachable_says_so(tmp_path):
    """No moments at all (consistent model above its reachable range): one frame saying why."""
    from PIL import Image

    from cyclimb.model.params import Options
    from cyclimb.model.solver import reachable_saddle

    high = reachable_saddle("consistent", Options().resolve("consistent")).intervals[-1][1]
    msg = explore.write_animation(replace(explore.State(), saddle_pct=high + 3.0),
                                  tmp_path / "c.gif", n_frames=4, dpi=40)
    assert "not reachable" in msg
    with Image.open(tmp_path / "c.gif") as im:
        assert im.n_frames == 1


def test_animation_draws_the_linkage_wherever_it_closes(tmp_path):
    """Printed model at 75 %: the printed equations give moments at every crank angle, the
    loop (eq. 3.17, its options) closes at some: every frame is drawn, not one placeholder."""
    from PIL import Image

    state = replace(explore.State(), model="printed")
    _, pts = explore.revolution_points(state, 4, open_frames=True)
    closed = np.isfinite(pts).all(axis=(-2, -1))
    assert closed.any() and not closed.all()  # the case this test is about
    with pytest.raises(ValueError, match="cannot close"):
        explore.revolution_points(state, 4)
    assert explore.write_animation(state, tmp_path / "p.gif", n_frames=4, dpi=40) is None
    with Image.open(tmp_path / "p.gif") as im:
        assert im.n_frames == 4


@pytest.mark.parametrize("argv", [["--out"]])
def test_cli_requires_output(argv):
    with pytest.raises(SystemExit):
        explore.main(argv)


def test_explorer_figure_is_drawn_once():
    """The widget shows the figure; none is left open in pyplot, which the inline backend
    would draw a second time below the widget."""
    import matplotlib.pyplot as plt

    plt.close("all")
    ex = explore.Explorer(explore.State())
    box = ex.widget()
    assert plt.get_fignums() == []
    assert box is not None and ex.fig.axes  # still drawable: the widget displays it
    plt.close("all")


@pytest.mark.parametrize("color,name", [("#00B945", "green"), ("#FF9500", "orange"),
                                        ("#0C5DA5", "blue"), ("#FF2C00", "red"),
                                        ("0.3", "grey"), ("k", "black")])
def test_colour_names(color, name):
    assert explore.colour_name(color) == name


def test_figure_key_names_the_colours_drawn():
    """The text under the explorer names each segment by the colour its line is drawn in
    (under the compendium style, whose colour cycle decides what C2 looks like)."""
    import matplotlib.pyplot as plt

    with plt.style.context("cyclimb.figures.paper"):
        ex = explore.Explorer(explore.State())
        key = explore.figure_key()
        drawn = {line.get_label(): explore.colour_name(line.get_color())
                 for line in ex.axes[0].lines if not line.get_label().startswith("_")}
    assert set(drawn) == {"crank", "foot", "shank", "thigh"}
    for segment, colour in drawn.items():
        assert f"{segment} ({colour})" in key
    assert drawn["foot"] == "orange" and "foot (green)" not in key


def test_controls_say_what_they_mean_in_words():
    import re

    import ipywidgets as w

    ex = explore.Explorer(explore.State())
    box = ex.widget()
    controls = [c for column in box.children[0].children for c in column.children]
    code_name = re.compile(r"\b[a-z]+_[a-z0-9_]+\b|=|\beq3\.\d+")
    tooltips = set()
    for c in controls:
        assert not code_name.search(c.description), c.description
        tooltips.add(c.tooltip)
        if isinstance(c, w.Dropdown):
            for label, _value in c.options:
                assert not code_name.search(label), (c.tooltip, label)
    # the code names are the tooltips
    assert {"saddle_definition", "quadratic_constant", "rpm", "model"} <= tooltips
    words = dict(next(c for c in controls if c.tooltip == "saddle_definition").options)
    assert words["hip to pedal surface (section 3.1.7)"] == "hip_to_pedal"
    assert not code_name.search(ex.view.describe().split("Options in force")[0])
