"""One call from conditions to joint moments: :func:`solve`.

Every study goes through it: the sweeps, the measured pedal loads (``pedal=``: a load with
its own foot angle) and the uncertainty samples (``segments=``: per-sample segment data).

Conditions broadcast: ``solve(rpm=[10, 50], accel=[[0], [5]])`` gives a (2, 2) grid of
conditions, each over ``n_angles`` crank angles (last axis). Both models share the inputs
(Table 4.1, eqs 3.113-3.116, a cited anthropometric table) and differ in the equations:
``printed`` (:mod:`cyclimb.model.printed`) or ``consistent`` (:mod:`cyclimb.model.kinematics`,
:mod:`cyclimb.model.mass_centres`, :mod:`cyclimb.model.dynamics`).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Protocol

import numpy as np
import pandas as pd

from cyclimb.model import (
    anthropometry,
    bicycle,
    dynamics,
    kinematics,
    mass_centres,
    power,
    printed,
    reach,
)
from cyclimb.model.dynamics import JointLoads, JointMoment
from cyclimb.model.kinematics import Linkage
from cyclimb.model.mass_centres import MassCentres
from cyclimb.model.params import (
    Bike,
    Options,
    Rider,
    check_in_range,
    check_n_angles,
    rpm_to_rad_s,
    thesis_bike,
    thesis_rider,
)

#: Allowed ranges of the condition inputs: name -> (low, high, unit, low inclusive).
CONDITION_RANGES = {
    "rpm": (0.0, 300.0, "rpm", False),
    "accel": (-10.0, 10.0, "m/s^2", True),
    "saddle_pct": (0.0, 200.0, "% of l_f+l_s+l_t", False),
    "mu": (0.0, 1.0, "1", True),
}

JOINTS = ("ankle", "knee", "hip")
DISTAL = {"ankle": None, "knee": "ankle", "hip": "knee"}


class PedalLoad(Protocol):
    """A pedal load that sets its own foot angle (e.g. a measured load).

    ``foot`` gives the foot angle at the crank states (replacing eq. 3.72);
    ``on_pedal`` the force the foot applies to the pedal [N] in the bicycle frame,
    shape ``(..., 2)``. The pedal acts on the foot with the opposite force.
    """

    def foot(self, q1, q1_d, q1_dd, *, l_c, l_f, foot_reference): ...

    def on_pedal(self, q1, foot): ...


def check_condition(name, value):
    """Raise ``ValueError`` naming the condition and its allowed range if out of range/NaN."""
    lo, hi, unit, inclusive = CONDITION_RANGES[name]
    check_in_range(name, value, lo, hi, unit=unit, low_inclusive=inclusive)


@dataclass(frozen=True)
class State:
    """The linkage state :func:`solve` computed the moments from (``keep_state=True``).

    Arrays have the shape of the conditions plus the crank angles, ``S + (n,)``, and
    ``(2,)`` more for planar vectors. Where the linkage cannot close at a crank angle the
    entries are NaN (the moments of such a condition are NaN at every angle).

    Attributes
    ----------
    linkage : Linkage or PrintedKinematics
        Consistent model: positions [m], velocities [m/s] and accelerations [m/s^2] of
        pedal, ankle, knee and hip with the segment angles and rates (eqs 3.17-3.78, see
        :class:`cyclimb.model.kinematics.Linkage`). Printed model: the angles, rates and
        centre-of-mass accelerations of the printed equations
        (:class:`cyclimb.model.printed.PrintedKinematics`); they do not close the loop
        (erratum E-3.26), so there are no joint positions (use :func:`cyclimb.model.pose`).
    centres : MassCentres or None
        Consistent model: segment centres of mass and their rates (eqs 3.79-3.90).
        Printed model: None.
    loads : JointLoads or PrintedLoads
        Joint reaction forces [N] and moments [N m]. Consistent model: ``loads.F_P`` is the
        force of the pedal on the foot (the foot's force on the pedal is ``-F_P``).
    """

    linkage: Linkage | printed.PrintedKinematics
    centres: MassCentres | None
    loads: JointLoads | printed.PrintedLoads

    @property
    def pedal_velocity(self):
        """Velocity of the pedal point in the bicycle frame [m/s], ``S + (n, 2)``
        (consistent model only)."""
        if not isinstance(self.linkage, Linkage):
            raise ValueError("the printed equations give no pedal velocity; use the "
                             "consistent model's state")
        return self.linkage.P_d

    @property
    def crank_power(self):
        """Power the foot delivers to the pedal, ``-F_P . P_d`` [W], ``S + (n,)``
        (consistent model only; :func:`cyclimb.model.power.crank_power`)."""
        v = self.pedal_velocity  # raises for the printed model
        return power.crank_power(-np.asarray(self.loads.F_P), v)


@dataclass(frozen=True)
class Result:
    """Joint moments over crank angle for a grid of conditions.

    Attributes
    ----------
    model : str
    options : Options
        Resolved options (every model default filled in).
    q1 : ndarray, shape (n,)
        Crank angles [rad], from +y clockwise, 0 (TDC) to 2 pi (excluded).
    rpm, accel, saddle_pct, mu : ndarray, shape S
        Conditions: crank speed [rpm], bicycle acceleration [m/s^2], saddle height [%],
        friction coefficient [1].
    l_y : ndarray, shape S
        Hip height above the crank axis [m].
    reachable : ndarray of bool, shape S
        False where the linkage cannot close at some crank angle (moments are NaN there).
    ankle, knee, hip : JointMoment
        Moments and components [N m], each of shape S + (n,).
    state : State or None
        The linkage state the moments come from, if ``solve(..., keep_state=True)``.
    """

    model: str
    options: Options
    q1: np.ndarray
    rpm: np.ndarray
    accel: np.ndarray
    saddle_pct: np.ndarray
    mu: np.ndarray
    l_y: np.ndarray
    reachable: np.ndarray
    ankle: JointMoment
    knee: JointMoment
    hip: JointMoment
    state: State | None = None

    @property
    def crank_angle_deg(self):
        """Crank angles [deg], exact multiples of 360/n (no round-off in the tables)."""
        n = len(self.q1)
        return np.arange(n) * (360.0 / n)

    def mean_abs(self, joint):
        """Thesis average: sum of |M| over the crank angles divided by their number [N m]
        (section 4.1: 72 points)."""
        return np.mean(np.abs(getattr(self, joint).total), axis=-1)

    def to_frame(self) -> pd.DataFrame:
        """Tidy table: one row per condition and crank angle, unit-suffixed columns."""
        shape = self.ankle.total.shape
        cols = {
            "cadence_rpm": np.broadcast_to(self.rpm[..., None], shape),
            "accel_m_s2": np.broadcast_to(self.accel[..., None], shape),
            "saddle_pct": np.broadcast_to(self.saddle_pct[..., None], shape),
            "friction_coeff": np.broadcast_to(self.mu[..., None], shape),
            "reachable": np.broadcast_to(self.reachable[..., None], shape),
            "crank_angle_deg": np.broadcast_to(self.crank_angle_deg, shape),
        }
        for j in JOINTS:
            m = getattr(self, j)
            cols[f"{j}_Nm"] = m.total
            cols[f"{j}_torque_Nm"] = m.torque
            cols[f"{j}_vertical_Nm"] = m.vertical
            cols[f"{j}_horizontal_Nm"] = m.horizontal
            if DISTAL[j]:
                cols[f"{j}_{DISTAL[j]}_Nm"] = m.distal
        df = pd.DataFrame({k: np.ravel(v) for k, v in cols.items()})
        df.insert(0, "model", self.model)
        return df


def _col(x):
    return np.asarray(x, dtype=float)[..., None]


def geometry(rider: Rider, bike: Bike, opts: Options):
    """Segment parameters for the rider under the resolved options."""
    return anthropometry.segments(rider.H, rider.M_R, anthropometry=opts.anthropometry,
                                  com_location=opts.com_location or "midpoint")


def reachable_saddle(model: str, opts: Options, rider: Rider | None = None,
                     bike: Bike | None = None, *, n_angles: int = 72) -> reach.ReachRange:
    """Saddle heights [% of L] at which the linkage closes, for one rider and bicycle.

    ``opts`` are resolved options. Array-valued rider or bike fields are reduced to their
    largest value (the range is then that of the largest rider).
    """
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    seg = geometry(rider, bike, opts)
    top = lambda x: float(np.max(x))  # noqa: E731
    return reach.reachable_range(model, l_c=top(bike.l_c), l_f=top(seg.l_f), l_s=top(seg.l_s),
                                 l_t=top(seg.l_t), l_x=top(bike.l_x), L=top(seg.L), opts=opts,
                                 n_angles=n_angles)


def usable_saddle(model: str, opts: Options, rider: Rider | None = None,
                  bike: Bike | None = None, *, n_angles: int = 72) -> reach.ReachRange:
    """Saddle heights [% of L] a rider can ride: the linkage closes and the hip is above
    the crank circle.

    :func:`reachable_saddle` clipped from below at
    :func:`cyclimb.model.reach.crank_circle_saddle_pct` (l_y > l_c). This is the one range
    ``cyclimb reach`` states, ``cyclimb moments --saddle`` accepts, its ``--help`` quotes
    and the pipeline's config check allows.
    """
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    seg = geometry(rider, bike, opts)
    low = np.max(reach.crank_circle_saddle_pct(L=seg.L, l_c=bike.l_c, l_x=bike.l_x,
                                               saddle_definition=opts.saddle_definition))
    return reach.above(reachable_saddle(model, opts, rider, bike, n_angles=n_angles), low)


#: Engines of :func:`solve`: the fused compiled kernel (:mod:`cyclimb.model.kernel`) or the
#: numpy reference (the per-section modules); they agree to 1e-12 (tests/model/test_kernel.py).
ENGINES = ("numba", "numpy")


def solve(rpm=64.0, accel=0.0, saddle_pct=100.0, mu=0.0, *, model="consistent",
          options: Options | None = None, rider: Rider | None = None, bike: Bike | None = None,
          segments: anthropometry.Segments | None = None, pedal: PedalLoad | None = None,
          n_angles: int = 72, on_unreachable: str = "raise", engine: str = "numba",
          keep_state: bool = False, parallel: bool | None = None) -> Result:
    """Joint moments over one revolution for every combination of the conditions.

    Parameters
    ----------
    rpm : array_like
        Crank speed q1_d [rpm] (Table 4.1 row 12: 5-130).
    accel : array_like
        Bicycle horizontal acceleration xdd [m/s^2] (Table 4.1 row 6: 0-5); the crank
        acceleration follows from eq. 3.11.
    saddle_pct : array_like
        Saddle height [% of l_f + l_s + l_t] (Table 4.1 row 5: 72-100).
    mu : array_like
        Friction coefficient [1] (eqs 3.13-3.15; not given in the thesis).
    model : {'consistent', 'printed'}
    options : Options, optional
        Choices the thesis leaves open; defaults per model (:mod:`cyclimb.model.params`).
    rider, bike : optional
        Default: Table 4.1. Fields may be arrays broadcasting with the conditions.
    segments : Segments, optional
        Segment lengths, masses, centres of mass and inertias (fields may be arrays
        broadcasting with the conditions); default from ``rider`` by eqs 3.113-3.116 and
        the options' anthropometric table (:func:`geometry`).
    pedal : PedalLoad, optional
        Consistent model only: a load with its own foot angle (a measured load) instead of
        the thesis load F_R of eqs 3.1-3.2 / 3.15.
    n_angles : int
        Crank angles per revolution, evenly spaced from TDC (thesis: 72).
    on_unreachable : {'raise', 'mask'}
        Raise :class:`~cyclimb.model.reach.SaddleHeightUnreachable` before any computation, or
        return NaN moments and ``reachable=False`` for those conditions.
    engine : {'numba', 'numpy'}
        The fused compiled kernel (:mod:`cyclimb.model.kernel`, one pass per crank-angle
        point, no temporaries) or the numpy reference that evaluates the per-section modules
        in cache-sized blocks. Same equations; results agree to round-off. With ``pedal``
        the numpy engine is used (the kernel has the thesis load and foot angle only).
    keep_state : bool
        Also return the linkage state the moments are computed from (:class:`State`:
        positions, velocities, centres of mass, pedal force, joint loads) as
        ``Result.state``. Uses the numpy engine over all conditions at once: memory grows
        with conditions x angles (about 1 kB per point), so keep it for small grids.
    parallel : bool, optional
        Kernel only: spread the conditions over numba's threads (both cores). Default: for
        at least :data:`PARALLEL_POINTS` crank-angle points. Callers that already run in
        parallel processes pass False. The results do not depend on it.
    """
    prep = _prepare(rpm, accel, saddle_pct, mu, model=model, options=options, rider=rider,
                    bike=bike, segments=segments, pedal=pedal, n_angles=n_angles,
                    on_unreachable=on_unreachable, engine=engine, keep_state=keep_state)
    S, N, keep = prep.S, prep.N, prep.reachable.ravel()
    if prep.engine == "numba":
        out = _kernel_moments(model, prep, keep, parallel)
        out = {j: {f.name: out[a, b] for b, f in enumerate(fields(JointMoment))}
               for a, j in enumerate(JOINTS)}
    elif keep_state:
        out, state = _moments_with_state(model, prep.opts, prep.q1, prep.per, N, keep, pedal, S)
    else:
        out = _moments_blocks(model, prep.opts, prep.q1, prep.per, N, keep, pedal)
    return _result(model, prep, out, state if keep_state else None)


def _result(model, prep, out, state=None) -> Result:
    """The :class:`Result` of moments ``out`` ({joint: {field: (N, n)}}) for ``prep``."""
    S, n_angles = prep.S, prep.q1.size
    moments = {j: JointMoment(**{k: v.reshape(S + (n_angles,)) for k, v in out[j].items()})
               for j in JOINTS}
    return Result(model=model, options=prep.opts, q1=prep.q1, rpm=np.broadcast_to(prep.rpm, S),
                  accel=np.broadcast_to(prep.accel, S),
                  saddle_pct=np.broadcast_to(prep.saddle_pct, S),
                  mu=np.broadcast_to(prep.mu, S), l_y=np.broadcast_to(prep.l_y, S),
                  reachable=prep.reachable, state=state, **moments)


def solve_forces(rpm=64.0, accel=0.0, saddle_pct=100.0, mu=0.0, *, pedal: PedalLoad,
                 forces, options: Options | None = None, rider: Rider | None = None,
                 bike: Bike | None = None, segments: anthropometry.Segments | None = None,
                 n_angles: int = 72, on_unreachable: str = "raise") -> list[Result]:
    """:func:`solve` (consistent model, numpy engine) under several pedal forces at the one
    foot angle ``pedal`` sets: one reach check and one linkage for all of them.

    Result ``i`` holds the moments under the force ``forces[i].on_pedal`` applies at the
    foot angle of ``pedal.foot``. For loads that set the same foot angle as ``pedal`` (a
    measured load with its forces scaled, :func:`cyclimb.studies.scaled_loads.scaled_load`)
    result ``i`` is ``solve(..., pedal=forces[i])`` bit for bit (the same computation, its
    kinematics done once). The other parameters are :func:`solve`'s.
    """
    forces = list(forces)
    if not forces:
        raise ValueError("forces is empty: give at least one pedal load")
    prep = _prepare(rpm, accel, saddle_pct, mu, model="consistent", options=options,
                    rider=rider, bike=bike, segments=segments, pedal=pedal, n_angles=n_angles,
                    on_unreachable=on_unreachable, engine="numpy", keep_state=False)
    outs = _moments_blocks("consistent", prep.opts, prep.q1, prep.per, prep.N,
                           prep.reachable.ravel(), pedal, forces=forces)
    return [_result("consistent", prep, out) for out in outs]


#: Crank-angle points from which :func:`solve` and :func:`solve_reduced` use numba's
#: threads by default: about 15,000 conditions of 72 angles, so a study's grid (the
#: pipeline's largest is about 5,000 conditions, run beside other jobs) stays on one thread
#: and needs no compiled threaded kernel, while a large one-off call uses both cores.
PARALLEL_POINTS = 1 << 20

#: What :func:`solve_reduced` returns (see :func:`cyclimb.model.kernel.moments`).
REDUCTIONS = ("total", "mean_abs")


@dataclass(frozen=True)
class Reduced:
    """Joint moments of :func:`solve_reduced`: the totals, or their thesis averages.

    Attributes
    ----------
    model : str
    options : Options
        Resolved options.
    reduce : {'total', 'mean_abs'}
    values : ndarray
        Ankle, knee and hip stacked: ``reduce='total'``: the total moments [N m], shape
        (3,) + S + (n,) (as ``Result.ankle.total`` etc.); ``reduce='mean_abs'``: their
        thesis averages [N m], shape (3,) + S (as ``Result.mean_abs``). NaN where the
        condition is unreachable.
    reachable : ndarray of bool, shape S
    """

    model: str
    options: Options
    reduce: str
    values: np.ndarray
    reachable: np.ndarray


def solve_reduced(rpm=64.0, accel=0.0, saddle_pct=100.0, mu=0.0, *, reduce="mean_abs",
                  model="consistent", options: Options | None = None,
                  rider: Rider | None = None, bike: Bike | None = None,
                  segments: anthropometry.Segments | None = None, n_angles: int = 72,
                  on_unreachable: str = "raise", engine: str = "numba",
                  parallel: bool | None = None) -> Reduced:
    """:func:`solve` for callers that need only the total moments or their averages.

    Same conditions, checks and errors as :func:`solve` (the parameters are its own);
    ``reduce='total'`` returns the three totals, ``reduce='mean_abs'`` their thesis
    averages (section 4.1) without storing the profiles. The numba engine writes only what
    is asked for; the numpy engine (the reference) computes every field and reduces them.
    Both give what :func:`solve` gives bit for bit under the same engine
    (``tests/model/test_kernel.py``).
    """
    if reduce not in REDUCTIONS:
        raise ValueError(f"reduce={reduce!r} is not allowed; choose {' or '.join(REDUCTIONS)}")
    prep = _prepare(rpm, accel, saddle_pct, mu, model=model, options=options, rider=rider,
                    bike=bike, segments=segments, pedal=None, n_angles=n_angles,
                    on_unreachable=on_unreachable, engine=engine, keep_state=False)
    S, N, keep = prep.S, prep.N, prep.reachable.ravel()
    if prep.engine == "numba":
        out = _kernel_moments(model, prep, keep, parallel, reduce=reduce)
    else:
        blocks = _moments_blocks(model, prep.opts, prep.q1, prep.per, N, keep)
        out = np.stack([blocks[j]["total"] for j in JOINTS])
        if reduce == "mean_abs":
            out = np.mean(np.abs(out), axis=-1)
    tail = (n_angles,) if reduce == "total" else ()
    return Reduced(model=model, options=prep.opts, reduce=reduce,
                   values=out.reshape((3,) + S + tail), reachable=prep.reachable)


def _kernel_moments(model, prep, keep, parallel, reduce=None):
    """The compiled kernel's moments for :func:`solve` and :func:`solve_reduced`
    (:func:`cyclimb.model.kernel.moments`), on numba's threads from
    :data:`PARALLEL_POINTS` crank-angle points unless ``parallel`` says otherwise."""
    from cyclimb.model import kernel

    points = prep.N * prep.q1.size
    threads = points >= PARALLEL_POINTS if parallel is None else bool(parallel)
    with np.errstate(invalid="ignore", divide="ignore"):
        return kernel.moments(model, prep.opts, prep.q1, prep.P, keep, reduce=reduce,
                              parallel=threads)


@dataclass(frozen=True)
class _Prepared:
    """Checked, broadcast inputs of one :func:`solve` call and their reachability."""

    opts: Options
    engine: str
    q1: np.ndarray
    rpm: np.ndarray
    accel: np.ndarray
    saddle_pct: np.ndarray
    mu: np.ndarray
    l_y: np.ndarray
    S: tuple
    N: int
    per: dict
    P: np.ndarray | None
    reachable: np.ndarray


def _prepare(rpm, accel, saddle_pct, mu, *, model, options, rider, bike, segments, pedal,
             n_angles, on_unreachable, engine, keep_state) -> _Prepared:
    """Check the inputs, broadcast them, and find which conditions close (raising for an
    unreachable one if ``on_unreachable='raise'``), before any dynamics."""
    for name, value in (("rpm", rpm), ("accel", accel), ("saddle_pct", saddle_pct), ("mu", mu)):
        check_condition(name, value)
    check_n_angles(n_angles)
    if on_unreachable not in ("raise", "mask"):
        raise ValueError(f"on_unreachable={on_unreachable!r} is not allowed; choose raise or mask")
    if engine not in ENGINES:
        raise ValueError(f"engine={engine!r} is not allowed; choose {' or '.join(ENGINES)}")
    opts = (options or Options()).resolve(model)
    if pedal is not None and model != "consistent":
        raise ValueError(f"pedal= needs model='consistent'; the printed equations fix the pedal "
                         f"load (eqs 3.94, 3.96, 3.104), got model={model!r}")
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    seg = segments if segments is not None else geometry(rider, bike, opts)
    rpm, accel, saddle_pct, mu = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                                        for v in (rpm, accel, saddle_pct, mu)))
    q1 = np.arange(n_angles) * (2.0 * np.pi / n_angles)
    l_y = reach.hip_height_or_nan(saddle_pct, L=seg.L, l_x=bike.l_x, l_c=bike.l_c,
                                  saddle_definition=opts.saddle_definition)
    S = np.broadcast_shapes(rpm.shape, np.shape(l_y), np.shape(rider.M_R),
                            *(np.shape(getattr(o, f.name)) for o in (seg, bike) for f in fields(o)))
    flat = lambda x: x if np.ndim(x) == 0 else np.broadcast_to(x, S).ravel()  # noqa: E731
    per = dict(rpm=rpm, accel=accel, mu=mu, l_y=l_y, M_R=rider.M_R,
               **{f.name: getattr(seg, f.name) for f in fields(seg)},
               **{f.name: getattr(bike, f.name) for f in fields(bike)})
    per = {k: flat(np.asarray(v, dtype=float)) for k, v in per.items()}
    N = int(np.prod(S, dtype=int))
    if pedal is not None or keep_state:
        engine = "numpy"  # a load with its own foot angle, or the state, needs the modules
    P = None
    if engine == "numba":
        from cyclimb.model import kernel  # compiles (or loads the cache) on first use

        P = kernel.parameter_matrix(per, N)
        has_hip = ~np.isnan(np.broadcast_to(per["l_y"], (N,)))[:, None]
        ok_angle = has_hip & kernel.closes(model, opts, q1, P)
    else:
        ok_angle = _closes_blocks(model, opts, q1, per, N, pedal)
    # Reachability of every condition first: a bad height fails before any dynamics.
    ok_angle = ok_angle.reshape(S + (n_angles,))
    reachable = ok_angle.all(axis=-1)
    if on_unreachable == "raise" and not reachable.all():
        raise _unreachable_error(model, opts, q1, ok_angle, reachable, saddle_pct, l_y, rider,
                                 bike)
    return _Prepared(opts=opts, engine=engine, q1=q1, rpm=rpm, accel=accel,
                     saddle_pct=saddle_pct, mu=mu, l_y=l_y, S=S, N=N, per=per, P=P,
                     reachable=reachable)


#: Crank-angle points per computation block: large enough to amortise Python overhead,
#: small enough that the temporaries stay in cache (see benchmarks/bench_model.py).
BLOCK_POINTS = 1 << 15


def _blocks(N, n_angles):
    step = max(1, BLOCK_POINTS // n_angles)  # cache-sized blocks of conditions
    return [slice(i, min(N, i + step)) for i in range(0, N, step)]


def _part(per, sl):
    return {k: (v if np.ndim(v) == 0 else v[sl]) for k, v in per.items()}


def _closes_blocks(model, opts, q1, per, N, pedal=None):
    """numpy engine: (N, n) reach mask of :func:`cyclimb.model.reach.closes`, in blocks."""
    ok_angle = np.empty((N, len(q1)), dtype=bool)
    for sl in _blocks(N, len(q1)):
        p = _part(per, sl)
        has_hip = ~np.isnan(_col(p["l_y"]))  # below the reading's lowest height: no hip
        foot = None if pedal is None else _pedal_foot(pedal, opts, q1, p)
        ok_angle[sl] = has_hip & reach.closes(model, q1, opts=opts, foot=foot, **{
            k: _col(p[k]) for k in ("l_c", "l_f", "l_s", "l_t", "l_x", "l_y")})
    return ok_angle


def _moments_blocks(model, opts, q1, per, N, keep, pedal=None, *, forces=None):
    """numpy engine: {joint: {field: (N, n)}} moments, NaN where ``keep`` is False; with
    ``forces``, a list of them, one per load of ``forces`` at the foot angle of ``pedal``
    (:func:`solve_forces`)."""
    outs = [{j: {f.name: np.empty((N, len(q1))) for f in fields(JointMoment)}  # NaN-filled
             for j in JOINTS} for _ in (forces or [pedal])]
    with np.errstate(invalid="ignore", divide="ignore"):
        for sl in _blocks(N, len(q1)):
            if not keep[sl].any():
                continue
            p = _part(per, sl)
            if forces is None:
                block = [_compute(model, opts, q1, p, pedal)]
            else:
                block = _compute_forces(opts, q1, p, pedal, forces)
            for out, loads in zip(outs, block, strict=True):
                for j in JOINTS:
                    m = getattr(loads, j)
                    for f in fields(JointMoment):
                        out[j][f.name][sl] = getattr(m, f.name)
    for out in outs:
        for j in JOINTS:
            for v in out[j].values():
                v[~keep] = np.nan  # in place: no second copy of the outputs
    return outs[0] if forces is None else outs


def _moments_with_state(model, opts, q1, per, N, keep, pedal, S):
    """numpy engine over all conditions at once: the moments of :func:`_moments_blocks`
    (NaN where ``keep`` is False) and the :class:`State` they come from, shaped S + (n,)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        state = _compute(model, opts, q1, per, pedal, full_state=True)
    loads = state.loads
    out = {j: {f.name: np.array(np.broadcast_to(getattr(getattr(loads, j), f.name),
                                                (N, len(q1))))
               for f in fields(JointMoment)} for j in JOINTS}
    for j in JOINTS:
        for v in out[j].values():
            v[~keep] = np.nan

    n = len(q1)

    def shaped(obj):
        """Every array field broadcast to S + (n,), planar vectors to S + (n, 2).

        In :class:`Linkage`, :class:`MassCentres` and :class:`JointLoads` the capitalised
        fields (points P, A, K, Hp, centres G_*, forces F_*) are the planar vectors; the
        printed model's fields are all scalars per crank angle.
        """
        if obj is None:
            return None
        parts = {}
        for f in fields(obj):
            v = getattr(obj, f.name)
            if isinstance(v, JointMoment):
                parts[f.name] = shaped(v)
            else:
                vector = isinstance(obj, (Linkage, MassCentres, JointLoads)) and f.name[0].isupper()
                tail = (2,) if vector else ()
                parts[f.name] = np.broadcast_to(v, (N, n) + tail).reshape(S + (n,) + tail)
        return type(obj)(**parts)

    return out, State(linkage=shaped(state.linkage), centres=shaped(state.centres),
                      loads=shaped(state.loads))


def _crank_states(p):
    """Crank speed and acceleration [rad/s, rad/s^2] of a block, as columns (eq. 3.11)."""
    q1_d = _col(rpm_to_rad_s(p["rpm"]))
    q1_dd = _col(bicycle.crank_acceleration(p["accel"], r_bw=p["r_bw"], T_wheel=p["T_wheel"],
                                            T_cog=p["T_cog"]))
    return q1_d, q1_dd


def _pedal_foot(pedal, opts, q1, p):
    """Foot angle a :class:`PedalLoad` sets over a block, broadcast to (conditions, angles)."""
    q1_d, q1_dd = _crank_states(p)
    shape = np.broadcast_shapes(np.shape(q1_d), np.shape(_col(p["l_y"])), (len(q1),))
    fa = pedal.foot(np.broadcast_to(q1, shape), q1_d, q1_dd, l_c=_col(p["l_c"]),
                    l_f=_col(p["l_f"]), foot_reference=opts.foot_reference)
    return kinematics.FootAngle(*(np.broadcast_to(v, shape) for v in
                                  (fa.q2, fa.q2_d, fa.q2_dd, fa.phi_f)))


def _consistent_linkage(opts, q1, p, pedal):
    """Consistent model, one block: the foot angle (``pedal``'s, else eq. 3.72 in the
    linkage), the linkage and the centres of mass."""
    c = lambda name: _col(p[name])  # noqa: E731
    q1_d, q1_dd = _crank_states(p)
    foot = None if pedal is None else _pedal_foot(pedal, opts, q1, p)
    lk = kinematics.linkage(q1, q1_d, q1_dd, l_y=c("l_y"), foot_reference=opts.foot_reference,
                            knee_branch=opts.knee_branch, foot=foot, l_c=c("l_c"),
                            l_f=c("l_f"), l_s=c("l_s"), l_t=c("l_t"), l_x=c("l_x"))
    mc = mass_centres.mass_centres(lk, c_f=c("c_f"), c_s=c("c_s"), c_t=c("c_t"))
    return foot, lk, mc


def _consistent_loads(opts, q1, p, pedal, foot, lk, mc):
    """Consistent model, one block: the joint loads of the linkage ``lk`` under the thesis
    load (``pedal`` None) or the force ``pedal`` applies at the foot angle ``foot``."""
    c = lambda name: _col(p[name])  # noqa: E731
    xdd, g = c("accel"), c("g")
    if pedal is None:
        M_BR = _col(bicycle.bicycle_rider_mass(p["M_B"], p["M_R"]))
        F_P = dynamics.pedal_load(q1, xdd, c("mu"), F_R=c("F_R"), M_BR=M_BR, g=g,
                                  pedal_load=opts.pedal_load)
    else:  # the pedal pushes the foot back: minus the foot's force on the pedal
        F_P = -pedal.on_pedal(np.broadcast_to(q1, foot.q2.shape), foot)
    return dynamics.joint_loads(lk, mc, F_P, xdd, g=g, travel_direction=opts.travel_direction,
                                m_f=c("m_f"), m_s=c("m_s"), m_t=c("m_t"), I_fcg=c("I_fcg"),
                                I_scg=c("I_scg"), I_tcg=c("I_tcg"))


def _compute_forces(opts, q1, p, pedal, forces):
    """Consistent model, one block: the joint loads under each load of ``forces`` at the
    foot angle and linkage of ``pedal`` (computed once)."""
    foot, lk, mc = _consistent_linkage(opts, q1, p, pedal)
    return [_consistent_loads(opts, q1, p, f, foot, lk, mc) for f in forces]


def _compute(model, opts, q1, p, pedal=None, *, full_state=False):
    """Joint loads for one block of conditions (1-D per-condition arrays or scalars);
    with ``full_state`` the :class:`State` (linkage, centres of mass, loads) instead."""
    if model == "consistent":
        foot, lk, mc = _consistent_linkage(opts, q1, p, pedal)
        loads = _consistent_loads(opts, q1, p, pedal, foot, lk, mc)
        return State(linkage=lk, centres=mc, loads=loads) if full_state else loads
    c = lambda name: _col(p[name])  # noqa: E731
    q1_d, q1_dd = _crank_states(p)
    xdd, muc, g = c("accel"), c("mu"), c("g")
    M_BR = _col(bicycle.bicycle_rider_mass(p["M_B"], p["M_R"]))
    geo = dict(l_c=c("l_c"), l_f=c("l_f"), l_s=c("l_s"), l_t=c("l_t"), l_x=c("l_x"))
    mass = dict(m_f=c("m_f"), m_s=c("m_s"), m_t=c("m_t"), I_fcg=c("I_fcg"), I_scg=c("I_scg"),
                I_tcg=c("I_tcg"))
    kin = printed.printed_kinematics(q1, q1_d, q1_dd, l_y=c("l_y"), knee_branch=opts.knee_branch,
                                     quadratic_constant=opts.quadratic_constant, **geo)
    loads = printed.printed_loads(q1, xdd, muc, kin, l_f=geo["l_f"], l_s=geo["l_s"],
                                  l_t=geo["l_t"], F_R=c("F_R"), M_BR=M_BR, g=g, **mass)
    return State(linkage=kin, centres=None, loads=loads) if full_state else loads


def _unreachable_error(model, opts, q1, ok_angle, reachable, saddle_pct, l_y, rider, bike):
    idx = tuple(np.argwhere(~reachable)[0])
    pct = float(np.broadcast_to(saddle_pct, reachable.shape)[idx])
    ly = float(np.broadcast_to(l_y, reachable.shape)[idx])
    failing = np.degrees(q1[~ok_angle[idx]])
    rng = reachable_saddle(model, opts, rider, bike, n_angles=len(q1))
    definition = reach.SADDLE_DEFINITIONS[opts.saddle_definition][0]
    head = f"saddle height {pct:g} % (saddle_definition='{opts.saddle_definition}': {definition}"
    if np.isnan(ly):
        return reach.SaddleHeightUnreachable(
            f"{head}) puts the hip below the crank axis (no l_y >= 0 has this saddle height) "
            f"under model='{model}'. Reachable range under these options: {rng}")
    why = ("the hip-ankle distance exceeds l_s + l_t or falls below |l_s - l_t|"
           if model == "consistent" else "the discriminant of eq. 3.44 is negative")
    return reach.SaddleHeightUnreachable(
        f"{head}, l_y = {ly:.4f} m) cannot close the linkage under model='{model}' at crank "
        f"angles {reach.angle_ranges(failing)}: {why}. Reachable range under these options: "
        f"{rng}"
    )
