"""What the explorer shows for one set of control values, computed without drawing.

:func:`update` turns an explorer :class:`State` (crank speed [rpm], acceleration [m/s^2],
saddle height [% of L], rider height [m] and mass [kg], crank angle [deg], model and
options) into a :class:`View`: the joint-moment curves with their components over one
revolution (:func:`cyclimb.model.solver.solve`, solved for that one condition) and the
joint positions at the chosen crank angle (:func:`cyclimb.model.pose.pose`, eq. 3.17), or
a message saying why there are none. The controls' words (sliders, model, options) are
here too (the options' words are the shared ones of :mod:`cyclimb.studies.option_words`):
the widgets (:mod:`cyclimb.app.explore_widgets`) and the text under the figure read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cyclimb import model as model_mod
from cyclimb.model import reach
from cyclimb.model.params import OPTION_CHOICES, Options, thesis_bike, thesis_rider, with_values
from cyclimb.model.pose import pose
from cyclimb.model.solver import Result
from cyclimb.studies.option_words import OPTION_WORDS, VALUE_WORDS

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

#: What the option dropdowns offer first: the model's own value.
DEFAULT_WORDS = "the model's default"


def option_choices(name: str) -> list[tuple[str, str]]:
    """(words, value) pairs of option ``name`` for a dropdown, the model's default first."""
    words = VALUE_WORDS[name]
    return [(DEFAULT_WORDS, "default")] + [(words[v], v) for v in OPTION_CHOICES[name]]


def describe_options(opts) -> str:
    """The resolved options in the shared words (:mod:`cyclimb.studies.option_words`), e.g.
    'saddle-height definition: hip to pedal surface (section 3.1.7); ...'."""
    if opts is None:
        return "options not allowed for this model"
    parts = []
    for name in OPTION_CHOICES:
        value = getattr(opts, name)
        words = VALUE_WORDS[name].get(value or "as_printed", "as printed")
        parts.append(f"{OPTION_WORDS[name]}: {words}")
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


def update(state: State) -> View:
    """Recompute everything the explorer shows for ``state`` (no drawing).

    Never raises for a bad state: an unreachable saddle height, an option the printed
    model fixes, or an input out of range comes back as ``View.message``.
    """
    try:
        opts = state.options.resolve(state.model)
        rider = rider_of(state)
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
        reach.hip_height(state.saddle_pct, L=L, l_x=bike.l_x, l_c=bike.l_c,
                         saddle_definition=opts.saddle_definition)
    except reach.SaddleHeightUnreachable as err:
        return View(state, opts, result, message, None, f"not reachable: {err}", L)
    at = pose(state.crank_angle_deg, saddle_pct=state.saddle_pct, model=state.model,
              options=opts, rider=rider, bike=bike)
    pts = at.points[0]
    stick_message = None
    if not at.closes[0]:
        pts = None
        stick_message = (f"not reachable: the linkage (eq. 3.17) cannot close at crank angle "
                         f"{state.crank_angle_deg:g} deg, saddle height {state.saddle_pct:g} %")
    return View(state, opts, result, message, pts, stick_message, L)


def revolution_points(state: State, n_frames: int, *, open_frames: bool = False):
    """Crank angles [rad] of ``n_frames`` evenly spaced frames from top dead centre and the
    joint positions O, P, A, K, H at each (:func:`cyclimb.model.pose.pose`), shape
    (n_frames, 5, 2) [m].

    ``open_frames=True``: a crank angle at which the linkage cannot close gets NaN points
    (the animation says so on that frame) instead of an error.

    Raises
    ------
    SaddleHeightUnreachable
        If the saddle height has no hip position under the options, or the linkage cannot
        close at some crank angle (names the angles) unless ``open_frames``.
    """
    opts = state.options.resolve(state.model)
    rider = rider_of(state)
    bike = thesis_bike()
    seg = model_mod.geometry(rider, bike, opts)
    reach.hip_height(state.saddle_pct, L=float(seg.L), l_x=bike.l_x, l_c=bike.l_c,
                     saddle_definition=opts.saddle_definition)
    q1 = np.arange(n_frames) * (2.0 * np.pi / n_frames)
    at = pose(np.degrees(q1), saddle_pct=state.saddle_pct, model=state.model, options=opts,
              rider=rider, bike=bike)
    if not at.closes.all() and not open_frames:
        raise reach.SaddleHeightUnreachable(
            f"saddle height {state.saddle_pct:g} % under model='{state.model}': the linkage "
            f"(eq. 3.17) cannot close at crank angles "
            f"{reach.angle_ranges(np.degrees(q1[~at.closes]))}")
    return q1, at.points


def rider_of(state: State):
    """Table 4.1's rider with the state's height [m] and mass [kg]."""
    return with_values(thesis_rider(), H=state.height, M_R=state.mass)


__all__ = ["DEFAULT_WORDS", "MODEL_WORDS", "OPTION_WORDS", "SLIDERS", "VALUE_WORDS", "State",
           "View", "describe_options", "option_choices", "revolution_points", "rider_of",
           "update"]
