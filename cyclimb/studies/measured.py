"""Measured-load mode: drive the consistent model with measured pedal forces and angle.

Hull & Jorge (1985) drove their five-bar linkage with measured pedal loads; the thesis
uses a synthetic F_R = 500 N. Here the consistent model (:mod:`cyclimb.model.kinematics`,
:mod:`cyclimb.model.dynamics`) takes pedal force components and, where measured, the pedal
angle as periodic functions of crank angle, interpolated from data.

Glossary (SI units inside; degrees only in the loaders' inputs):

- ``q1``: crank angle from +y (top dead centre), clockwise, i.e. in the pedalling
  direction with the bicycle travelling towards +x [rad].
- ``alpha``: pedal (platform) angle from the horizontal, positive toe down [rad] (the
  sign of Park & Caldwell's data: their source code measures the calcaneus-to-toe line
  from the forward axis, positive when the toe is below the heel).
- ``q2, phi_f``: the model's foot angle and the direction of the pedal -> ankle vector,
  as in :mod:`cyclimb.model.kinematics`. Mapping (rigid foot on the pedal): q2 = -(alpha +
  offset), so q2 = 0 (the thesis's foot posture at top dead centre) when the pedal is
  level, and a toe-down (clockwise) pedal rotation turns the foot vector clockwise.
- ``F_on_pedal``: force the foot applies to the pedal [N]; the pedal load on the foot is
  ``F_P = -F_on_pedal`` (the ``F_P`` of :func:`cyclimb.model.dynamics.joint_loads`).
- Frames of measured force components: ``'bicycle'`` (x forward along travel, y up),
  ``'pedal'`` (tangential along the platform towards the toe t = (cos a, -sin a), normal
  out of the platform n = (sin a, cos a)), ``'crank'`` (tangential along the pedal
  velocity e_t = (cos q1, -sin q1), radial outward e_r = (sin q1, cos q1)).

Time derivatives of a measured angle f(q1(t)): f_d = f' q1_d, f_dd = f'' q1_d^2 + f' q1_dd,
with f', f'' the analytic derivatives of the periodic interpolant.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline

from cyclimb.model import kinematics
from cyclimb.model.params import Options, rpm_to_rad_s, thesis_bike, thesis_rider
from cyclimb.model.power import crank_power_at
from cyclimb.model.solver import JOINTS, Result, geometry, solve
from cyclimb.studies.measured_data import fetch_data_set

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class PeriodicSignal:
    """A periodic function of crank angle (period 2 pi) through measured samples.

    Attributes
    ----------
    theta : ndarray, shape (N,)
        Distinct sample angles in [0, 2 pi), increasing [rad].
    values : ndarray, shape (N,)
        Samples (any unit).
    method : {'fourier', 'spline'}
        Trigonometric interpolation through every sample (evenly spaced samples only;
        spectrally accurate for smooth data) or a periodic cubic spline
        (``scipy.interpolate.CubicSpline(bc_type='periodic')``).
    """

    theta: np.ndarray
    values: np.ndarray
    method: str = "fourier"

    def __post_init__(self):
        if self.method not in ("fourier", "spline"):
            raise ValueError(f"method={self.method!r} is not allowed; choose fourier or spline")
        if self.method == "fourier":
            n = self.theta.size
            if not np.allclose(self.theta, np.arange(n) * TWO_PI / n, rtol=0, atol=1e-9):
                raise ValueError("method='fourier' needs evenly spaced samples from 0; "
                                 "use method='spline'")
        # Studies evaluate one signal at the same crank angles thousands of times (every
        # power and cadence of the published-values study); the values are kept per
        # (angles, derivative order), see `__call__`.
        object.__setattr__(self, "_memo", {})

    #: Evaluations kept per signal (each a few crank-angle grids and derivative orders).
    MEMO_SIZE = 16

    def __call__(self, theta, nu: int = 0):
        """Value (``nu=0``) or ``nu``-th derivative with respect to crank angle at ``theta``.

        The result is a new array; the last `MEMO_SIZE` evaluations are remembered by the
        angles' bytes, so calling again at the same angles costs a copy (the value is the
        same bit for bit: it is the same computation's result).
        """
        theta = np.asarray(theta, dtype=float)
        key = (int(nu), theta.shape, theta.tobytes())
        memo = self._memo
        if key not in memo:
            if len(memo) >= self.MEMO_SIZE:
                memo.pop(next(iter(memo)))
            memo[key] = self._evaluate(theta, nu)
        return memo[key].copy()

    def _evaluate(self, theta, nu):
        if self.method == "spline":
            t0 = self.theta[0]  # the closing node is the first one a period later
            spl = CubicSpline(np.append(self.theta, t0 + TWO_PI), np.append(self.values,
                              self.values[0]), bc_type="periodic")
            return spl(t0 + np.mod(theta - t0, TWO_PI), nu)
        n = self.values.size
        c = np.fft.rfft(self.values) / n
        m = np.arange(c.size)
        w = np.full(c.size, 2.0)
        w[0] = 1.0
        if n % 2 == 0:
            w[-1] = 1.0  # Nyquist term: c_{N/2} cos(N theta / 2), counted once
        # Each distinct angle once (a (cadences, angles) grid repeats the same angles per
        # cadence); per angle the arithmetic is unchanged, so are the values.
        uniq, inverse = np.unique(theta, return_inverse=True)
        terms = (w * c * (1j * m) ** nu) * _phases(c.size, uniq)
        return np.real(terms.sum(axis=-1))[inverse].reshape(theta.shape)


#: How many exp(i m theta) tables (number of terms, angles) are kept: every signal with as
#: many Fourier terms shares them (a load scaled to a power is a new signal with the same
#: angles).
PHASES_SIZE = 16


def _phases(n_terms: int, theta: np.ndarray) -> np.ndarray:
    """``exp(1j * m * theta[:, None])`` for m = 0 .. n_terms - 1 (1-D ``theta`` [rad]; the
    last `PHASES_SIZE` tables are kept, read-only)."""
    return _phase_table(n_terms, np.ascontiguousarray(theta, dtype=float).tobytes())


@functools.lru_cache(maxsize=PHASES_SIZE)
def _phase_table(n_terms: int, theta_bytes: bytes) -> np.ndarray:
    theta = np.frombuffer(theta_bytes, dtype=float)
    table = np.exp(1j * np.arange(n_terms) * theta[:, None])
    table.flags.writeable = False
    return table


def periodic_signal(crank_angle_deg, values, *, method="fourier") -> PeriodicSignal:
    """Build a :class:`PeriodicSignal` from samples over one revolution.

    ``crank_angle_deg`` may include both 0 and 360 deg; the duplicate end sample must
    equal the first (within 1e-9 relative) and is dropped.
    """
    theta = np.mod(np.deg2rad(np.asarray(crank_angle_deg, dtype=float)), TWO_PI)
    theta = np.where(np.isclose(theta, TWO_PI, rtol=0, atol=1e-12), 0.0, theta)
    y = np.asarray(values, dtype=float)
    order = np.argsort(theta, kind="stable")
    theta, y = theta[order], y[order]
    dup = np.flatnonzero(np.diff(theta) < 1e-12)
    for i in dup:
        if not np.isclose(y[i], y[i + 1], rtol=1e-9, atol=1e-9):
            raise ValueError(f"samples at {np.rad2deg(theta[i]):g} deg (first and last of the "
                             f"cycle) differ: {y[i]:g} vs {y[i + 1]:g}")
    keep = np.ones(theta.size, bool)
    keep[dup + 1] = False
    return PeriodicSignal(theta=theta[keep], values=y[keep], method=method)


def foot_from_pedal_angle(q1, q1_d, q1_dd, alpha: PeriodicSignal, *, offset=0.0,
                          foot_reference="vertical") -> kinematics.FootAngle:
    """Foot angle q2 = -(alpha(q1) + offset) and its exact time derivatives.

    Parameters
    ----------
    q1, q1_d, q1_dd : array_like
        Crank angle [rad], speed [rad/s], acceleration [rad/s^2].
    alpha : PeriodicSignal
        Pedal angle [rad], positive toe down, as a function of crank angle.
    offset : float
        Constant angle added to alpha [rad] (e.g. the 13 deg of Park's source code).
    foot_reference : {'vertical', 'horizontal'}
        phi_f = q2 + pi/2 or q2, as in :func:`cyclimb.model.kinematics.foot_angle`.
    """
    q1 = np.asarray(q1, dtype=float)
    a0, a1, a2 = alpha(q1), alpha(q1, 1), alpha(q1, 2)
    q2 = -(a0 + offset)
    q2_d = -a1 * q1_d
    q2_dd = -(a2 * q1_d**2 + a1 * q1_dd)
    if foot_reference not in ("vertical", "horizontal"):
        raise ValueError(f"foot_reference={foot_reference!r} is not allowed")
    phi_f = q2 + np.pi / 2 if foot_reference == "vertical" else q2
    return kinematics.FootAngle(q2=q2, q2_d=q2_d, q2_dd=q2_dd, phi_f=phi_f)


def force_on_pedal(frame, c1, c2, *, q1=None, alpha=None):
    """Force of the foot on the pedal in the bicycle frame [N], shape (..., 2).

    Parameters
    ----------
    frame : {'bicycle', 'pedal', 'crank'}
        Frame of the components (c1, c2): (forward, up), (tangential, normal) of the pedal
        platform (needs ``alpha``), or (tangential, radial) of the crank (needs ``q1``).
    c1, c2 : array_like
        Components [N].
    """
    c1, c2 = np.asarray(c1, dtype=float), np.asarray(c2, dtype=float)
    if frame == "bicycle":
        return np.stack(np.broadcast_arrays(c1, c2), axis=-1)
    if frame == "pedal":
        ca, sa = np.cos(alpha), np.sin(alpha)
        return np.stack(np.broadcast_arrays(c1 * ca + c2 * sa, -c1 * sa + c2 * ca), axis=-1)
    if frame == "crank":
        cq, sq = np.cos(q1), np.sin(q1)
        return np.stack(np.broadcast_arrays(c1 * cq + c2 * sq, -c1 * sq + c2 * cq), axis=-1)
    raise ValueError(f"frame={frame!r} is not allowed; choose bicycle, pedal or crank")


@dataclass(frozen=True)
class MeasuredLoad:
    """A measured pedal load over one revolution.

    Attributes
    ----------
    label : str
    frame : {'bicycle', 'pedal', 'crank'}
        Frame of ``c1``, ``c2`` (see :func:`force_on_pedal`).
    c1, c2 : PeriodicSignal
        Force components the foot applies to the pedal [N].
    alpha : PeriodicSignal or None
        Measured pedal angle [rad, toe down positive]; None: the thesis's foot-angle
        constraint (eq. 3.72) sets the foot, and the pedal platform is taken level when
        q2 = 0, i.e. alpha = -q2.
    cadence_rpm : float
        Cadence of the measurement [rpm].
    cadence_source : str
        Where ``cadence_rpm`` comes from.
    pedal_rule : {'rigid_foot', 'level'}
        Pedal angle used to resolve pedal-frame forces when ``alpha`` is None:
        alpha = -q2 (the foot rigid on a pedal that is level when q2 = 0) or alpha = 0.
    offset : float
        Offset [rad] added to the measured pedal angle (0: as measured).

    A ``MeasuredLoad`` is a :class:`cyclimb.model.solver.PedalLoad`: ``solve(...,
    pedal=load)`` drives the consistent model with it.
    """

    label: str
    frame: str
    c1: PeriodicSignal
    c2: PeriodicSignal
    alpha: PeriodicSignal | None
    cadence_rpm: float
    cadence_source: str
    pedal_rule: str = "rigid_foot"
    offset: float = 0.0

    def foot(self, q1, q1_d, q1_dd, *, l_c, l_f, foot_reference="vertical"):
        """Foot angle: from the measured pedal angle, else eq. 3.72."""
        if self.alpha is None:
            return kinematics.foot_angle(q1, q1_d, q1_dd, l_c=l_c, l_f=l_f,
                                         foot_reference=foot_reference)
        return foot_from_pedal_angle(q1, q1_d, q1_dd, self.alpha, offset=self.offset,
                                     foot_reference=foot_reference)

    def on_pedal(self, q1, foot: kinematics.FootAngle):
        """Force of the foot on the pedal at ``q1`` in the bicycle frame [N], (..., 2)."""
        if self.alpha is not None:
            alpha = -foot.q2 - self.offset
        elif self.pedal_rule == "rigid_foot":
            alpha = -foot.q2
        elif self.pedal_rule == "level":
            alpha = np.zeros_like(foot.q2)
        else:
            raise ValueError(f"pedal_rule={self.pedal_rule!r}: choose rigid_foot or level")
        return force_on_pedal(self.frame, self.c1(q1), self.c2(q1), q1=q1, alpha=alpha)


def park_caldwell_load(frame: pd.DataFrame, *, method="fourier", seam="drop") -> MeasuredLoad:
    """Mean left-pedal load of Park & Caldwell (:func:`cyclimb.io.external.load_park_caldwell`).

    AP force positive forward and vertical force positive up, both applied by the foot to
    the pedal (the vertical force is negative through the downstroke); crank angle from the
    left crank's top dead centre. Cadence: one revolution of 1.914 s (tFinal in the
    source code that uses these data) = 31.35 rpm.

    ``seam='drop'`` (default) fits the pedal angle with a periodic cubic spline through
    1-359 deg only: the 0/360 deg sample breaks the slope (359 -> 0 deg changes by
    -0.27 deg, its neighbours by -0.42 deg), which the second derivative (in q2_dd)
    would turn into a spike at top dead centre. ``seam='keep'`` uses every sample.
    """
    deg = frame["crank_angle_deg"].to_numpy()
    sig = {c: periodic_signal(deg, frame[c].to_numpy(), method=method)
           for c in ("ap_force_mean_N", "vertical_force_mean_N")}
    angle = np.deg2rad(frame["pedal_angle_mean_deg"].to_numpy())
    if seam == "drop":
        inner = (deg > 0) & (deg < 360)
        alpha = periodic_signal(deg[inner], angle[inner], method="spline")
    elif seam == "keep":
        alpha = periodic_signal(deg, angle, method=method)
    else:
        raise ValueError(f"seam={seam!r} is not allowed; choose drop or keep")
    label = "park_caldwell" + ("" if seam == "drop" else "_seam_kept")
    return MeasuredLoad(label=label, frame="bicycle", c1=sig["ap_force_mean_N"],
                        c2=sig["vertical_force_mean_N"], alpha=alpha, cadence_rpm=60.0 / 1.914,
                        cadence_source="one revolution of 1.914 s (tFinal, pedaling_DC_Ipopt.m "
                        "of sangsoopark1739/pedaling_DC_OpenSim)")


def kautz_load(frame: pd.DataFrame, *, group, cadence_rpm, cadence_source,
               pedal_rule="rigid_foot", method="fourier") -> MeasuredLoad:
    """Mean pedal load of one Kautz et al. (1991) workload group (``'low'`` or ``'high'``).

    Components are the normal and tangential force of the pedal frame (the abstract of
    Kautz et al. 1991 lists "normal and tangential components of the applied force"; their
    means over the cycle, 2 N and 15 N tangential, are far too small to be the crank-
    tangential force that does the work). Signs: normal positive out of the platform
    (negative when pushing down), tangential positive towards the toe. The cycle is taken
    to start at top dead centre, crank angle = 360 deg x cycle_fraction (not stated in the
    copy; the peak normal force near 90-110 deg agrees). No pedal angle: the thesis's foot
    constraint is used. The cadence is not in the data: the caller states it.
    """
    sub = frame[frame["group"] == group]
    if sub.empty:
        raise ValueError(f"group={group!r} not in the Kautz table (low, high)")
    mean = sub.groupby("cycle_fraction", sort=True)[["tangential_force_N", "normal_force_N"]].mean()
    deg = 360.0 * mean.index.to_numpy()
    return MeasuredLoad(
        label=f"kautz_{group}" + ("" if pedal_rule == "rigid_foot" else f"_{pedal_rule}"),
        frame="pedal",
        c1=periodic_signal(deg, mean["tangential_force_N"].to_numpy(), method=method),
        c2=periodic_signal(deg, mean["normal_force_N"].to_numpy(), method=method),
        alpha=None, cadence_rpm=float(cadence_rpm), cadence_source=cadence_source,
        pedal_rule=pedal_rule)


def thesis_load(*, F_R=None) -> MeasuredLoad:
    """The thesis load F_R tangent to the crank (eq. 3.1) as a crank-frame MeasuredLoad."""
    F_R = thesis_bike().F_R if F_R is None else F_R
    n = 8  # a constant needs one Fourier coefficient; 8 samples represent it exactly
    theta_deg = np.arange(n) * 360.0 / n
    return MeasuredLoad(label="thesis_500N", frame="crank",
                        c1=periodic_signal(theta_deg, np.full(n, F_R)),
                        c2=periodic_signal(theta_deg, np.zeros(n)), alpha=None,
                        cadence_rpm=64.0, cadence_source="section 4.5 (64 rpm)")


def solve_measured(load: MeasuredLoad, *, saddle_pct, rpm=None, accel=0.0, offset=0.0,
                   options: Options | None = None, rider=None, bike=None,
                   n_angles=72) -> Result:
    """Joint moments of the consistent model under a measured load.

    Parameters
    ----------
    load : MeasuredLoad
    saddle_pct : array_like
        Saddle height [%]; broadcasts with ``rpm``.
    rpm : array_like, optional
        Crank speed [rpm]; default the load's own cadence.
    accel : float
        Bicycle acceleration [m/s^2] (eq. 3.11 gives q1_dd); measured loads are steady: 0.
    offset : float
        Pedal-angle offset [rad] added to the measured pedal angle.

    Returns
    -------
    Result
        ``model='consistent'``; ``mu`` is NaN (friction does not enter a measured load);
        ``reachable`` is False where the linkage with this foot angle cannot close.
    """
    rpm = load.cadence_rpm if rpm is None else rpm
    res = solve(rpm, accel, saddle_pct, 0.0, model="consistent", options=options, rider=rider,
                bike=bike, pedal=replace(load, offset=float(offset)), n_angles=n_angles,
                on_unreachable="mask")
    return replace(res, mu=np.full(res.rpm.shape, np.nan))


def mean_crank_power(load: MeasuredLoad, *, rpm=None, n_angles=360, l_c=None, l_f=None,
                     foot_reference="vertical"):
    """Mean power the measured load delivers to the crank [W] (F_on_pedal . v_P)."""
    bike = thesis_bike()
    l_c = bike.l_c if l_c is None else l_c
    if l_f is None:
        l_f = geometry(thesis_rider(), bike, Options().resolve("consistent")).l_f
    rpm = load.cadence_rpm if rpm is None else rpm
    q1 = np.arange(n_angles) * (TWO_PI / n_angles)
    q1_d = rpm_to_rad_s(rpm)
    foot = load.foot(q1, q1_d, 0.0, l_c=l_c, l_f=l_f, foot_reference=foot_reference)
    return float(np.mean(crank_power_at(q1, q1_d, load.on_pedal(q1, foot), l_c=l_c)))


def peak_table(res: Result, *, label) -> pd.DataFrame:
    """Peak (max, min), their crank angles and the thesis average per condition and joint."""
    rows = []
    deg = np.degrees(res.q1)
    for idx in np.ndindex(res.reachable.shape):
        for j in JOINTS:
            m = getattr(res, j).total[idx]
            ok = bool(res.reachable[idx])
            rows.append({
                "load": label, "cadence_rpm": float(res.rpm[idx]),
                "saddle_pct": float(res.saddle_pct[idx]), "reachable": ok, "joint": j,
                "max_Nm": float(np.max(m)) if ok else np.nan,
                "max_angle_deg": float(deg[np.argmax(m)]) if ok else np.nan,
                "min_Nm": float(np.min(m)) if ok else np.nan,
                "min_angle_deg": float(deg[np.argmin(m)]) if ok else np.nan,
                "mean_abs_Nm": float(np.mean(np.abs(m))) if ok else np.nan,
            })
    return pd.DataFrame(rows)


def measured_study(mirror, *, saddle_pct, kautz_cadence_rpm, kautz_cadence_source,
                   park_offsets_deg=(0.0, 13.0), n_angles=72):
    """Joint moments under the thesis load and every measured load that can be fetched.

    Runs: the thesis 500 N at 64 rpm; Park & Caldwell at their 31.35 rpm and at 64 rpm,
    with each pedal-angle offset; Kautz low/high at ``kautz_cadence_rpm`` with the
    rigid-foot and the level-pedal rule. Unavailable data (offline, no mirror) are skipped
    (:func:`cyclimb.studies.measured_data.fetch_data_set`).

    Returns
    -------
    profiles, peaks, status : DataFrame
        Tidy moments (``load`` column added), :func:`peak_table` rows with the load's mean
        crank power, and one row per data set: ``check, status, reason``.
    """
    runs, status = [(thesis_load(), 64.0, 0.0)], []
    frame, why = fetch_data_set("park_caldwell", mirror)
    if frame is None:
        status.append(("measured_park_caldwell", "skipped", why))
    else:
        park = park_caldwell_load(frame)
        runs += [(park, rpm, off) for rpm in (park.cadence_rpm, 64.0) for off in park_offsets_deg]
        kept = park_caldwell_load(frame, seam="keep")
        runs += [(kept, rpm, 0.0) for rpm in (park.cadence_rpm, 64.0)]
        status.append(("measured_park_caldwell", "ok", park.cadence_source))
    table, why = fetch_data_set("kautz", mirror)
    if table is None:
        status.append(("measured_kautz", "skipped", why))
    else:
        runs += [(kautz_load(table, group=g, cadence_rpm=kautz_cadence_rpm, pedal_rule=rule,
                             cadence_source=kautz_cadence_source), kautz_cadence_rpm, 0.0)
                 for g in ("low", "high") for rule in ("rigid_foot", "level")]
        status.append(("measured_kautz", "ok", f"cadence: {kautz_cadence_source}; no pedal "
                       f"angle: thesis foot constraint (eq. 3.72)"))
    profiles, peaks = [], []
    for load, rpm, off in runs:
        label = load.label + (f"_offset{off:g}deg" if load.alpha is not None else "")
        res = solve_measured(load, saddle_pct=saddle_pct, rpm=rpm, offset=np.deg2rad(off),
                             n_angles=n_angles)
        power = mean_crank_power(load, rpm=rpm)
        profiles.append(res.to_frame().drop(columns="friction_coeff").assign(
            load=label, pedal_offset_deg=off))
        peaks.append(peak_table(res, label=label).assign(pedal_offset_deg=off,
                                                          mean_crank_power_W=power))
    return (pd.concat(profiles, ignore_index=True), pd.concat(peaks, ignore_index=True),
            pd.DataFrame(status, columns=["check", "status", "reason"]))
