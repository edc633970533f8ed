"""The interactive explorer behind ``notebooks/explore.py``, testable without a browser.

:func:`update` turns an explorer :class:`State` (crank speed [rpm], acceleration [m/s^2],
saddle height [% of L], rider height [m] and mass [kg], crank angle [deg], model and
options) into a :class:`View`: the joint-moment curves with their components over one
revolution (:func:`cyclimb.model.solver.solve`) and the linkage positions at the chosen crank
angle (:func:`cyclimb.model.kinematics.linkage`, eq. 3.17), or a message saying why there are
none. :class:`Explorer` wires ipywidgets sliders to :func:`update` and the plot functions
of :mod:`cyclimb.figures.linkage`.

Run as ``python -m cyclimb.app.explore --out figures/animation/linkage_consistent.gif ...`` it
writes the animation of one revolution (see :func:`write_animation`).
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, field, replace

import numpy as np

from cyclimb import io
from cyclimb import model as model_mod
from cyclimb.model import kinematics, reach
from cyclimb.model.params import (
    MODELS,
    OPTION_CHOICES,
    Options,
    thesis_bike,
    thesis_rider,
    with_values,
)
from cyclimb.model.solver import Result

#: Slider ranges: Table 4.1 rows 5, 6, 12 widened to the model's allowed inputs
#: (cyclimb.model.solver.CONDITION_RANGES, cyclimb.model.params.RANGES) where a student
#: may want to look.
SLIDERS = {
    "rpm": (5.0, 130.0, 1.0, "crank speed [rpm]"),
    "accel": (0.0, 5.0, 0.1, "bicycle acceleration [m/s^2]"),
    "saddle_pct": (20.0, 105.0, 0.5, "saddle height [% of leg length]"),
    "height": (1.2, 2.2, 0.01, "rider height [m]"),
    "mass": (40.0, 150.0, 1.0, "rider mass [kg]"),
    "crank_angle_deg": (0.0, 355.0, 5.0, "crank angle of the figure [deg]"),
}

#: The model control: each value in words.
MODEL_WORDS = {"consistent": "consistent re-derivation", "printed": "equations as printed"}

#: Each option the thesis leaves open, in words: (control label, {value: words}). The code
#: names (``saddle_definition=hip_to_pedal``) are the controls' tooltips.
OPTION_WORDS: dict[str, tuple[str, dict[str, str]]] = {
    "foot_reference": ("foot angle measured from", {
        "horizontal": "the horizontal (eq. 3.17)", "vertical": "the vertical (Fig 3.8)"}),
    "saddle_definition": ("saddle height measured", {
        "vertical": "vertically, hip to crank axis (Table 4.1)",
        "hypotenuse": "straight, hip to crank axis (section 3.1.7)",
        "hip_to_pedal": "straight, hip to pedal at the bottom (section 3.1.7)"}),
    "pedal_load": ("horizontal pedal load", {
        "tangential": "the crank force's horizontal part",
        "propulsive": "what drives the bicycle (eq. 3.15)"}),
    "travel_direction": ("bicycle travels towards", {
        "+x": "+x (ahead of the crank axis)", "-x": "-x (behind it)"}),
    "knee_branch": ("knee bends", {"plus": "one way (eq. 3.44, + root)",
                                   "minus": "the other way (eq. 3.44, - root)"}),
    "com_location": ("segment centres of mass", {
        "midpoint": "at mid-length", "anthropometric": "from the body-segment table"}),
    "anthropometry": ("body-segment table", {
        "winter2009": "Winter (2009)", "deleva1996_male": "de Leva (1996), men"}),
    "quadratic_constant": ("printed knee equation", {
        "eq3.40": "constant of eq. 3.40", "eq3.39": "constant of eq. 3.39"}),
}
DEFAULT_WORDS = "the model's default"


def option_choices(name: str) -> list[tuple[str, str]]:
    """(words, value) pairs of option ``name`` for a dropdown, the model's default first."""
    words = OPTION_WORDS[name][1]
    return [(DEFAULT_WORDS, "default")] + [(words[v], v) for v in OPTION_CHOICES[name]]


def describe_options(opts) -> str:
    """The resolved options in words, e.g. 'saddle height measured straight, hip to ...'."""
    if opts is None:
        return "options not allowed for this model"
    parts = []
    for name in OPTION_CHOICES:
        value = getattr(opts, name)
        label, words = OPTION_WORDS[name]
        parts.append(f"{label} {words.get(value, 'as printed')}")
    return "; ".join(parts)


@dataclass(frozen=True)
class State:
    """What the explorer's controls set. Defaults: Table 4.1 rider, 64 rpm, 75 % saddle."""

    rpm: float = 64.0
    accel: float = 0.0
    saddle_pct: float = 75.0
    height: float = 1.78
    mass: float = 75.0
    crank_angle_deg: float = 90.0
    mu: float = 0.0
    model: str = "consistent"
    options: Options = field(default_factory=Options)
    n_angles: int = 72


@dataclass(frozen=True)
class View:
    """What the explorer draws.

    Attributes
    ----------
    state : State
    options : Options or None
        Resolved options (None if the options are not allowed for the model).
    result : Result or None
        Moments over one revolution; None when nothing can be computed.
    message : str or None
        Why there are no curves (unreachable saddle height, bad option, bad input).
    points : ndarray, shape (5, 2) or None
        Crank axis O, pedal P, ankle A, knee K, hip Hp [m] at the chosen crank angle.
    stick_message : str or None
        Why there is no stick figure (the linkage cannot close at that angle).
    limb_length_m : float
        L = l_f + l_s + l_t [m] (eq. 3.117), for fixed axis limits.
    """

    state: State
    options: Options | None
    result: Result | None
    message: str | None
    points: np.ndarray | None
    stick_message: str | None
    limb_length_m: float

    @property
    def reachable(self) -> bool:
        return self.result is not None and bool(np.all(self.result.reachable))

    def describe(self) -> str:
        """In words: the model, the mean |M| of each joint (or why there is none) and the
        options in force."""
        s = self.state
        head = f"{MODEL_WORDS[s.model]}"
        if not self.reachable:
            what = self.message
        else:
            what = "mean joint moment over a revolution: " + ", ".join(
                f"{j} {float(self.result.mean_abs(j)):.1f} N m" for j in model_mod.JOINTS)
        return f"{head}: {what}. Options in force: {describe_options(self.options)}."

    def summary(self) -> str:
        """One line: model, resolved options (code names) and the mean |M| (or the message)."""
        s = self.state
        head = f"model={s.model} {_options_text(self.options)}"
        if not self.reachable:
            return f"{head} | {self.message}"
        m = "  ".join(f"{j} {float(self.result.mean_abs(j)):.1f}" for j in model_mod.JOINTS)
        return f"{head} | mean |M| [N m]: {m}"


def _options_text(opts):
    if opts is None:
        return "(options not allowed)"
    return " ".join(f"{k}={getattr(opts, k) or 'as_printed'}" for k in OPTION_CHOICES)


def stick_points(l_y, q1, *, seg, bike, opts):
    """O, P, A, K, Hp [m] at crank angles ``q1`` from eq. 3.17, shape q1.shape + (5, 2).

    NaN where the hip-ankle distance is outside [|l_s - l_t|, l_s + l_t].
    """
    q1 = np.asarray(q1, dtype=float)
    with np.errstate(invalid="ignore"):
        lk = kinematics.linkage(q1, 0.0, 0.0, l_c=bike.l_c, l_f=float(seg.l_f),
                                l_s=float(seg.l_s), l_t=float(seg.l_t), l_x=bike.l_x, l_y=l_y,
                                foot_reference=opts.foot_reference or "horizontal",
                                knee_branch=opts.knee_branch)
    shape = np.shape(lk.K)
    origin = np.zeros(shape)
    return np.stack([origin, np.broadcast_to(lk.P, shape), np.broadcast_to(lk.A, shape), lk.K,
                     np.broadcast_to(lk.Hp, shape)], axis=-2)


def update(state: State) -> View:
    """Recompute everything the explorer shows for ``state`` (no drawing).

    Never raises for a bad state: an unreachable saddle height, an option the printed
    model fixes, or an input out of range comes back as ``View.message``.
    """
    try:
        opts = state.options.resolve(state.model)
        rider = with_values(thesis_rider(), H=state.height, M_R=state.mass)
    except ValueError as err:
        return View(state, None, None, str(err), None, str(err), float("nan"))
    bike = thesis_bike()
    seg = model_mod.geometry(rider, bike, opts)
    L = float(seg.L)
    try:
        result = model_mod.solve(state.rpm, state.accel, state.saddle_pct, state.mu,
                                 model=state.model, options=opts, rider=rider, bike=bike,
                                 n_angles=state.n_angles, on_unreachable="raise")
        message = None
    except reach.SaddleHeightUnreachable as err:
        rng = str(err).rpartition("Reachable range under these options: ")[2]
        result = None
        message = (f"not reachable: saddle height {state.saddle_pct:g} % under "
                   f"model='{state.model}' ({opts.saddle_definition} definition); "
                   f"reachable: {rng}")
    except ValueError as err:
        return View(state, opts, None, str(err), None, str(err), L)
    try:
        l_y = float(reach.hip_height(state.saddle_pct, L=L, l_x=bike.l_x, l_c=bike.l_c,
                                     saddle_definition=opts.saddle_definition))
    except reach.SaddleHeightUnreachable as err:
        return View(state, opts, result, message, None, f"not reachable: {err}", L)
    pts = stick_points(l_y, np.radians(state.crank_angle_deg), seg=seg, bike=bike, opts=opts)
    stick_message = None
    if not np.all(np.isfinite(pts)):
        pts = None
        stick_message = (f"not reachable: the linkage (eq. 3.17) cannot close at crank angle "
                         f"{state.crank_angle_deg:g} deg, saddle height {state.saddle_pct:g} %")
    return View(state, opts, result, message, pts, stick_message, L)


def revolution_points(state: State, n_frames: int, *, open_frames: bool = False):
    """Stick-figure points for ``n_frames`` crank angles, shape (n_frames, 5, 2) [m].

    ``open_frames=True``: a crank angle at which the linkage cannot close gets NaN points
    (the animation says so on that frame) instead of an error.

    Raises
    ------
    SaddleHeightUnreachable
        If the linkage cannot close at some crank angle (names the angles), unless
        ``open_frames``.
    """
    opts = state.options.resolve(state.model)
    rider = with_values(thesis_rider(), H=state.height, M_R=state.mass)
    bike = thesis_bike()
    seg = model_mod.geometry(rider, bike, opts)
    l_y = float(reach.hip_height(state.saddle_pct, L=float(seg.L), l_x=bike.l_x, l_c=bike.l_c,
                                 saddle_definition=opts.saddle_definition))
    q1 = np.arange(n_frames) * (2.0 * np.pi / n_frames)
    pts = stick_points(l_y, q1, seg=seg, bike=bike, opts=opts)
    bad = ~np.all(np.isfinite(pts), axis=(-2, -1))
    if bad.any() and not open_frames:
        raise reach.SaddleHeightUnreachable(
            f"saddle height {state.saddle_pct:g} % under model='{state.model}': the linkage "
            f"(eq. 3.17) cannot close at crank angles {reach.angle_ranges(np.degrees(q1[bad]))}")
    return q1, pts


def time_updates(states, *, draw=None) -> np.ndarray:
    """Wall time [s] of ``update`` (and ``draw(view)`` if given) for each state."""
    out = []
    for s in states:
        t0 = time.perf_counter()
        view = update(s)
        if draw is not None:
            draw(view)
        out.append(time.perf_counter() - t0)
    return np.asarray(out)


class Explorer:
    """ipywidgets controls bound to :func:`update` and the linkage figure.

    ``Explorer(state).widget()`` returns the box to display in Jupyter; every change of a
    control calls :meth:`set` which recomputes the view and redraws the figure in place.
    """

    def __init__(self, state: State | None = None):
        from cyclimb.figures.linkage import draw_explorer, explorer_figure

        self.state = state or State()
        self.fig, self.axes = explorer_figure()
        # Shown only through the widget (or saved): a figure left open in pyplot would be
        # drawn a second time below the widget by the inline backend at the end of the cell.
        _forget_in_pyplot(self.fig)
        self._draw = draw_explorer
        self.view = update(self.state)
        self._artists = self._draw(self.axes, self.view)
        self.last_seconds = float("nan")

    def set(self, *, render=True, **changes) -> View:
        """Apply control values (option names, 'model', or State fields) and redraw.

        ``render=False`` skips rendering the canvas (when the figure is then shown as an
        image, which renders it anyway).
        """
        t0 = time.perf_counter()
        opt = {k: (None if v == "default" else v) for k, v in changes.items()
               if k in OPTION_CHOICES}
        rest = {k: v for k, v in changes.items() if k not in OPTION_CHOICES}
        new_opts = replace(self.state.options, **opt) if opt else self.state.options
        self.state = replace(self.state, options=new_opts, **rest)
        self.view = update(self.state)
        self._artists = self._draw(self.axes, self.view, self._artists)
        if render:
            self.fig.canvas.draw()
        self.last_seconds = time.perf_counter() - t0
        return self.view

    def time_changes(self, name, values, *, render=True) -> np.ndarray:
        """Wall time [s] of :meth:`set` for each value of control ``name``."""
        out = []
        for v in values:
            self.set(render=render, **{name: float(v) if name in SLIDERS else v})
            out.append(self.last_seconds)
        return np.asarray(out)

    def widget(self):
        """The controls and the figure as one ipywidgets box."""
        import html

        import ipywidgets as w
        from IPython.display import display

        controls = {}
        for name, (lo, hi, step, desc) in SLIDERS.items():
            controls[name] = w.FloatSlider(value=getattr(self.state, name), min=lo, max=hi,
                                           step=step, description=desc, tooltip=name,
                                           continuous_update=False,
                                           style={"description_width": "initial"})
        controls["model"] = w.Dropdown(options=[(MODEL_WORDS[m], m) for m in MODELS],
                                       value=self.state.model, description="model",
                                       tooltip="model", style={"description_width": "initial"})
        for name in OPTION_CHOICES:
            controls[name] = w.Dropdown(options=option_choices(name), value="default",
                                        description=OPTION_WORDS[name][0], tooltip=name,
                                        style={"description_width": "initial"})
        out = w.Output()
        label = w.HTML()

        def show(_=None):
            t0 = time.perf_counter()
            self.set(render=False, **{k: c.value for k, c in controls.items()})
            with out:
                out.clear_output(wait=True)
                display(self.fig)
            label.value = (f"{html.escape(self.view.describe())} "
                           f"(update and redraw {1000 * (time.perf_counter() - t0):.0f} ms)")

        for c in controls.values():
            c.observe(show, names="value")
        show()
        return w.VBox([w.HBox([w.VBox(list(controls.values())[:6]),
                               w.VBox(list(controls.values())[6:])]), label, out])


def _forget_in_pyplot(fig) -> None:
    """Remove ``fig`` from pyplot's figure manager; it stays drawable and savable."""
    import matplotlib.pyplot as plt

    plt.close(fig)


#: How the figure key names a matplotlib colour (hue bands [deg], from HSV).
_HUE_NAMES = ((15, "red"), (45, "orange"), (70, "yellow"), (170, "green"), (260, "blue"),
              (330, "purple"), (360, "red"))


def colour_name(color) -> str:
    """Plain name of a matplotlib colour: grey or black for unsaturated ones, else its hue."""
    import colorsys

    from matplotlib.colors import to_rgb

    h, s, v = colorsys.rgb_to_hsv(*to_rgb(color))
    if s < 0.2:
        return "black" if v < 0.2 else "grey"
    deg = 360 * h
    return next(name for top, name in _HUE_NAMES if deg < top)


def figure_key() -> str:
    """The explorer's figure in words, colours named from the colours drawn."""
    from matplotlib.colors import to_rgb

    from cyclimb.figures.linkage import SEGMENTS

    segs = ", ".join(f"{name} ({colour_name(to_rgb(c))})" for name, _, _, c in SEGMENTS)
    return (f"**Explorer.** Left: the leg and crank at the chosen crank angle: {segs}; the "
            "cross is the crank axis, the square the hip, the dots the pedal, ankle and knee. "
            "Right: ankle, knee and hip moments over one revolution, the total in black and "
            "its parts as the legend below names them (crank torque, vertical and horizontal "
            "pedal load, the joint below); the grey vertical line is the crank angle of the "
            "figure on the left.")


def has_frontend() -> bool:
    """True inside a Jupyter kernel (a frontend may show widgets), False in a script."""
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def write_animation(state, path, *, n_frames=36, dpi=80, fps=12):
    """Write one revolution as an animated GIF (matplotlib PillowWriter), byte-stably.

    The stick figure turns with the crank while the three moment curves trace alongside.
    At a crank angle where the loop equation 3.17 cannot close (the printed model's
    equations still give moments there, eq. 3.44), that frame says so in place of the
    stick figure; only when there are no moments at all is there a single frame saying why.
    Fixed size, dpi and frame count, no metadata: the same inputs give the same bytes.
    Written under a temporary name and renamed.
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from cyclimb.figures.linkage import (
        JOINTS,
        explorer_figure,
        move_stick_figure,
        plot_moments,
        plot_stick_figure,
    )
    from cyclimb.figures.style import not_reachable_panel

    view = update(state)
    try:
        if not view.reachable:
            raise reach.SaddleHeightUnreachable(view.message or "no result")
        q1, pts = revolution_points(state, n_frames, open_frames=True)
        result = model_mod.solve(state.rpm, state.accel, state.saddle_pct, state.mu,
                                 model=state.model, options=view.options,
                                 rider=_rider(state), n_angles=n_frames)
        message = None
    except reach.SaddleHeightUnreachable as err:
        message = str(err)
    fig, axes = explorer_figure()
    # Lines of the last fully drawn frame (stick figure; each joint's curve and dot), moved
    # in place while the linkage stays closed: clearing and redrawing the axes for every
    # frame made new ticks each time and took most of the animation's time.
    live = {}

    def title(deg):
        axes[0].set_title(f"{state.model} model: {deg:.0f} deg", fontsize="small")

    def redraw(i, deg, closed):
        for ax in axes:
            ax.clear()
        plot_stick_figure(axes[0], pts[i] if closed else None, limb_length_m=view.limb_length_m,
                          crank_radius_m=0.17,
                          message=f"the linkage (eq. 3.17) cannot close at {deg:.0f} deg "
                                  f"under the {state.model} model's options")
        title(deg)
        live.clear()
        if closed:
            live["stick"] = list(axes[0].lines)
        for ax, joint in zip(axes[1:], JOINTS, strict=True):
            plot_moments(ax, result, joint, components=False, upto=i)
            if joint != "hip":
                ax.set_xlabel("")
            (dot,) = ax.plot(deg, np.ravel(getattr(result, joint).total)[i], "o", color="C3",
                             ms=4)
            live[joint] = (ax.lines[0], dot)
        axes[1].set_title(f"{state.rpm:g} rpm, {state.accel:g} m/s^2, saddle "
                          f"{state.saddle_pct:g} %", fontsize="small")

    def frame(i):
        if message is not None:
            for ax in axes:
                ax.clear()
            not_reachable_panel(axes[0], message)
            for ax in axes[1:]:
                ax.set_axis_off()
            return []
        deg = np.degrees(q1[i])
        closed = bool(np.all(np.isfinite(pts[i])))
        if not (closed and "stick" in live):
            redraw(i, deg, closed)
            return []
        move_stick_figure(live["stick"], pts[i])
        title(deg)
        x = np.degrees(q1[: i + 1])
        for joint in JOINTS:
            curve, dot = live[joint]
            total = np.ravel(getattr(result, joint).total)
            curve.set_data(x, total[: i + 1])
            dot.set_data([deg], [total[i]])
        return []

    anim = FuncAnimation(fig, frame, frames=1 if message else n_frames, blit=False,
                         repeat=False)
    try:
        with io.atomic_path(path, parents=True) as tmp:
            anim.save(tmp, writer=PillowWriter(fps=fps), dpi=dpi)
    finally:
        plt.close(fig)
    return message


def _rider(state):
    return with_values(thesis_rider(), H=state.height, M_R=state.mass)


def main(argv=None) -> int:
    """``python -m cyclimb.app.explore --out x.gif``: write the one-revolution animation."""
    p = argparse.ArgumentParser(prog="python -m cyclimb.app.explore",
                                description="Animated linkage of one revolution (GIF).")
    p.add_argument("--out", required=True, help="output .gif path")
    p.add_argument("--model", choices=MODELS, default="consistent")
    p.add_argument("--rpm", type=float, default=State.rpm, help="crank speed [rpm]")
    p.add_argument("--accel", type=float, default=State.accel, help="acceleration [m/s^2]")
    p.add_argument("--saddle", type=float, default=State.saddle_pct,
                   help="saddle height [%% of L]")
    p.add_argument("--frames", type=int, default=36, help="frames per revolution")
    p.add_argument("--dpi", type=int, default=80, help="resolution [dots per inch]")
    p.add_argument("--fps", type=int, default=12, help="frames per second")
    args = p.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.style.use("cyclimb.figures.paper")
    state = State(rpm=args.rpm, accel=args.accel, saddle_pct=args.saddle, model=args.model)
    try:
        write_animation(state, args.out, n_frames=args.frames, dpi=args.dpi, fps=args.fps)
    except ValueError as err:
        print(f"cyclimb.app.explore: error: {err}", file=sys.stderr)
        return 2
    return 0


__all__ = ["MODEL_WORDS", "OPTION_WORDS", "SLIDERS", "Explorer", "State", "View",
           "colour_name", "describe_options", "figure_key", "has_frontend", "option_choices",
           "revolution_points", "stick_points", "time_updates", "update"]

if __name__ == "__main__":
    raise SystemExit(main())
