"""Model values for the published values of ``data/published_values.csv`` (issue 16).

Every published value is computed under each load the model can take and each saddle and
foot reading, as tidy tables (verdicts are :mod:`cyclimb.evidence.published`'s job):

- loads: ``thesis_500N`` (F_R = 500 N tangent to the crank, Table 4.1 row 11, eq. 3.1, at
  the study's cadence: fixed-cadence rows only), ``thesis`` (the same shape scaled to the
  study's power), and the measured shapes ``park_caldwell``, ``kautz_low``, ``kautz_high``
  scaled to the study's power at the study's cadence (:mod:`cyclimb.studies.scaled_loads`);
- readings: foot reference (vertical, Fig 3.8; horizontal, eq. 3.17) x saddle definition
  (vertical l_y, hypotenuse), each at a saddle height the linkage reaches, with the knee on
  the crank-axis side of the hip-ankle line (``knee_branch='plus'`` for the vertical foot,
  ``'minus'`` for the horizontal one at the Table 4.1 geometry, found by
  :func:`cyclimb.model.crank_side_branch`).

The measured data's own cadence and power, before scaling (``published_loads.csv``):
Park & Caldwell: 60 / 1.914 s = 31.35 rpm (tFinal of the source code that uses the data);
no power is stated in the data or the sources available here. Kautz et al. (1991): the
abstract says "constant cadence" without a value and gives the workloads only as "similar
to an easy training ride" and "similar to a 40-km competition". The mean crank power each
shape delivers at its own (or assumed) cadence is computed and listed, not assumed.

The printed model takes only the thesis load (its equations fix the pedal load) and has no
consistent power balance (E-BAL): for it only the cadence and crank-length optima are
computed (:func:`cyclimb.studies.constant_power.constant_power_curves`, ``power_load=
'force_balance'``); the work and moment-direction rows are ``not computed``.

:func:`run` makes every table; the pipeline step ``python -m cyclimb.app.pipeline published``
(rule ``published_study``) writes them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.io import external
from cyclimb.model import JOINTS, crank_side_branch, geometry
from cyclimb.model.params import Options, thesis_bike, thesis_rider, with_values
from cyclimb.model.power import facing, joint_powers
from cyclimb.model.reach import hip_height
from cyclimb.model.solver import reachable_saddle
from cyclimb.studies import constant_power, joint_power, measured, sweeps
from cyclimb.studies.scaled_loads import (
    force_scale,
    load_family,
    scaled_load,
    shape_power,
)

#: P_ref: mean crank power of 500 N tangent to a 0.17 m crank at 64 rpm [W] (569.7 W).
P_REF = constant_power.reference_power()
COST_JOINTS = (*JOINTS, "sum")


@dataclass(frozen=True)
class Reading:
    """One saddle and foot reading.

    Attributes
    ----------
    foot_reference : {'vertical', 'horizontal'}
    saddle_definition : {'vertical', 'hypotenuse', 'hip_to_pedal'}
    saddle_pct : float
        Saddle height computed [% of l_f + l_s + l_t].
    knee_branch : {'plus', 'minus'}
    saddle_requested_pct : float
        The height asked for [%]; ``saddle_pct`` is the nearest one the linkage closes at
        (:meth:`cyclimb.model.reach.ReachRange.nearest`), equal where it closes.
    """

    foot_reference: str
    saddle_definition: str
    saddle_pct: float
    knee_branch: str
    saddle_requested_pct: float = np.nan

    @property
    def label(self) -> str:
        return (f"foot {self.foot_reference}, saddle {self.saddle_definition} "
                f"{self.saddle_pct:g} %")

    def options(self, model="consistent") -> Options:
        if model == "printed":  # the printed equations fix the foot reference (horizontal)
            return Options(saddle_definition=self.saddle_definition,
                           knee_branch=self.knee_branch)
        return Options(foot_reference=self.foot_reference,
                       saddle_definition=self.saddle_definition, knee_branch=self.knee_branch)


def readings(model, specs, *, rider=None, bike=None) -> list[Reading]:
    """Readings from config entries ``{foot_reference, saddle_definition, saddle_pct}``.

    A height the linkage does not close at is computed at the nearest one it closes at
    (0.1 % grid; e.g. 100 % -> 99.4 % with the hip-to-pedal saddle, erratum E-REACH).
    consistent: knee branch on the crank side (:func:`cyclimb.model.crank_side_branch`).
    printed: only entries with the horizontal foot (fixed by its equations), with its
    default branch.

    Raises
    ------
    ValueError
        If the linkage closes at no height under an entry's reading.
    """
    out = []
    for s in specs:
        if model == "printed" and s["foot_reference"] != "horizontal":
            continue
        opts = (Options(saddle_definition=s["saddle_definition"]) if model == "printed" else
                Options(foot_reference=s["foot_reference"],
                        saddle_definition=s["saddle_definition"])).resolve(model)
        asked = float(s["saddle_pct"])
        pct = reachable_saddle(model, opts, rider, bike).nearest(asked)
        if not np.isfinite(pct):
            raise ValueError(f"published.readings: the {model} linkage closes at no saddle "
                             f"height with foot {s['foot_reference']}, saddle "
                             f"{s['saddle_definition']}")
        if model == "printed":
            branch = Options().resolve("printed").knee_branch
        else:
            branch = crank_side_branch(pct, foot_reference=s["foot_reference"],
                                       saddle_definition=s["saddle_definition"],
                                       rider=rider, bike=bike)
        out.append(Reading(s["foot_reference"], s["saddle_definition"], pct, branch, asked))
    return out


@dataclass(frozen=True)
class LoadSpec:
    """A load shape with where its own cadence and power come from.

    Attributes
    ----------
    label : str
    load : MeasuredLoad
    scaled : bool
        True: scaled to the study's power; False: taken as specified (thesis 500 N).
    own_cadence_rpm : float
        The data's own cadence [rpm] (NaN if not stated).
    own_cadence_source, own_power_source : str
    """

    label: str
    load: measured.MeasuredLoad
    scaled: bool
    own_cadence_rpm: float
    own_cadence_source: str
    own_power_source: str


def study_loads(model, mirror, *, kautz_cadence_rpm=64.0, include_measured=True):
    """The loads of the study and one ``check, status, reason`` row per external data set.

    ``mirror``: external-data folder (``None`` or ``''``: ``$CYCLIMB_EXTERNAL_MIRROR``, else
    download; :func:`cyclimb.io.external.resolve_mirror`, :func:`cyclimb.io.external.fetch`);
    ``include_measured=False`` gives the thesis loads only.
    """
    mirror = external.resolve_mirror(mirror)
    thesis = measured.thesis_load()
    specs = [LoadSpec("thesis_500N", thesis, False, 64.0, "section 4.5 (64 rpm)",
                      "500 N x 0.17 m x 64 rpm = 569.7 W (Table 4.1 rows 3 and 11)"),
             LoadSpec("thesis", thesis, True, 64.0, "section 4.5 (64 rpm)",
                      "as thesis_500N, then scaled")]
    status = []
    if model != "consistent" or not include_measured:
        return specs, status
    try:
        park = measured.park_caldwell_load(external.load_park_caldwell(
            external.fetch("park_caldwell_mat", mirror=mirror)))
        specs.append(LoadSpec("park_caldwell", park, True, park.cadence_rpm, park.cadence_source,
                              "not stated in the data or in the sources available here"))
        status.append(("published_park_caldwell", "ok", park.cadence_source))
    except (external.ExternalDataUnavailable, external.ChecksumError, OSError) as err:
        status.append(("published_park_caldwell", "skipped", str(err)))
    try:
        table = external.load_kautz(external.fetch("kautz1991_normal", mirror=mirror),
                                    external.fetch("kautz1991_tangential", mirror=mirror))
        for g, words in (("low", "similar to an easy training ride"),
                         ("high", "similar to a 40-km competition")):
            load = measured.kautz_load(table, group=g, cadence_rpm=kautz_cadence_rpm,
                                       cadence_source="not stated (abstract: 'constant cadence')")
            specs.append(LoadSpec(f"kautz_{g}", load, True, np.nan,
                                  "not stated (abstract: 'rode at constant cadence')",
                                  f"not stated (abstract: workload '{words}')"))
        status.append(("published_kautz", "ok", "cadence and power not stated in the abstract"))
    except (external.ExternalDataUnavailable, external.ChecksumError, OSError) as err:
        status.append(("published_kautz", "skipped", str(err)))
    return specs, status


def loads_table(specs, *, kautz_cadence_rpm=64.0) -> pd.DataFrame:
    """Own cadence and power of each load before scaling, and its computed mean power."""
    rows = []
    for s in specs:
        rpm = s.own_cadence_rpm if np.isfinite(s.own_cadence_rpm) else kautz_cadence_rpm
        rows.append({"load": s.label, "scaled_to_study_power": s.scaled,
                     "own_cadence_rpm": s.own_cadence_rpm,
                     "own_cadence_source": s.own_cadence_source,
                     "own_power_source": s.own_power_source,
                     "power_computed_at_rpm": rpm,
                     "mean_crank_power_computed_W": float(shape_power(s.load, rpm)),
                     "power_computed_note": (
                         "mean of F_on_pedal . v_P over 72 angles, one leg, consistent defaults, "
                         + ("at the load's own cadence" if np.isfinite(s.own_cadence_rpm) else
                            f"at {rpm:g} rpm (the thesis's 64 rpm: the source states no "
                            f"cadence)"))})
    return pd.DataFrame(rows)


def readings_table(model, rs, *, rider=None, bike=None) -> pd.DataFrame:
    """Each reading's options, hip height and the direction the rider faces."""
    rider = rider or thesis_rider()
    bike = bike or thesis_bike()
    rows = []
    for r in rs:
        opts = r.options(model).resolve(model)
        seg = geometry(rider, bike, opts)
        l_y = float(hip_height(r.saddle_pct, L=seg.L, l_x=bike.l_x, l_c=bike.l_c,
                               saddle_definition=r.saddle_definition))
        row = {"model": model, "reading": r.label, "foot_reference": opts.foot_reference,
               "saddle_definition": r.saddle_definition, "saddle_pct": r.saddle_pct,
               "knee_branch": opts.knee_branch, "hip_height_m": l_y,
               "hip_height_over_L": l_y / float(seg.L)}
        if model == "consistent":
            st = joint_power.leg(measured.thesis_load(), saddle_pct=r.saddle_pct, rpm=64.0,
                                 options=r.options(model), rider=rider, bike=bike)
            f = float(facing(st.linkage))
            row.update(reachable=bool(st.reachable), rider_faces="+x" if f > 0 else "-x",
                       pedalling="forward" if f > 0 else "backward (crank clockwise from +y, "
                       "the rider facing -x)")
        rows.append(row)
    return pd.DataFrame(rows)


def cadence_averages(model, spec: LoadSpec, reading: Reading, *, power, rpm, bike=None,
                     n_angles=72, cache=None) -> dict:
    """Thesis averages [N m] over ``rpm`` at mean crank power ``power``, per joint and sum.

    consistent: from the load's :class:`~cyclimb.studies.scaled_loads.LoadFamily` (two
    solves per load, reading and crank length, kept in ``cache`` if a dict is given).
    """
    if model == "consistent":
        l_c = float((bike or thesis_bike()).l_c)
        key = ("family", spec.label, reading.label, l_c, len(rpm), float(rpm[0]),
               float(rpm[-1]), n_angles)
        cache = {} if cache is None else cache
        if key not in cache:
            cache[key] = load_family(spec.load, rpm=rpm, saddle_pct=reading.saddle_pct,
                                     options=reading.options(model), bike=bike,
                                     n_angles=n_angles)
        return cache[key].averages(power)
    if spec.label != "thesis":
        raise ValueError("the printed model takes only the thesis load")
    c = constant_power.constant_power_curves(model, power=power, rpm=rpm,
                                             saddle_pct=[reading.saddle_pct],
                                             options=reading.options(model), bike=bike,
                                             n_angles=n_angles)
    out = {j: getattr(c, j)[0] for j in JOINTS}
    out["sum"] = out["ankle"] + out["knee"] + out["hip"]
    return out


def _reading_cols(model, r: Reading, spec: LoadSpec):
    return {"model": model, "load": spec.label, "reading": r.label,
            "foot_reference": r.foot_reference, "saddle_definition": r.saddle_definition,
            "saddle_pct": r.saddle_pct, "saddle_requested_pct": r.saddle_requested_pct,
            "knee_branch": r.knee_branch}


def optimum_cadence_map(model, specs, rs, *, powers, rpm, n_angles=72,
                        cache=None) -> pd.DataFrame:
    """Cadence minimising each thesis average (and their sum) against mean crank power."""
    rows = []
    cache = {} if cache is None else cache
    for spec in (s for s in specs if s.scaled):
        for r in rs:
            for P in powers:
                av = cadence_averages(model, spec, r, power=P, rpm=rpm, n_angles=n_angles,
                                      cache=cache)
                for j in COST_JOINTS:
                    mn = constant_power.locate_minimum(rpm, av[j])
                    rows.append({**_reading_cols(model, r, spec), "power_W": float(P),
                                 "power_both_legs_W": 2.0 * float(P), "joint": j,
                                 "min_cadence_rpm": mn.refined_rpm,
                                 "min_location": mn.location, "min_value_Nm": mn.value,
                                 "rpm_low": float(rpm[0]), "rpm_high": float(rpm[-1])})
    return pd.DataFrame(rows)


def band_powers(cadence_map: pd.DataFrame, *, cadences=(95.0, 100.0, 105.0)) -> pd.DataFrame:
    """Mean crank power at which each interior optimum-cadence curve crosses each cadence.

    Linear interpolation between the powers of the sweep where the optimum is interior;
    NaN where the curve does not reach that cadence inside the sweep.
    """
    keys = ["model", "load", "reading", "joint"]
    rows = []
    for key, g in cadence_map.groupby(keys, sort=False):
        g = g[g["min_location"] == "interior"].sort_values("power_W")
        P, c = g["power_W"].to_numpy(), g["min_cadence_rpm"].to_numpy()
        row = dict(zip(keys, key, strict=True))
        for target in cadences:
            hit = np.flatnonzero((c[:-1] - target) * (c[1:] - target) <= 0)
            if hit.size:
                i = hit[0]
                t = 0.0 if c[i + 1] == c[i] else (target - c[i]) / (c[i + 1] - c[i])
                row[f"power_at_{target:g}_rpm_W"] = float(P[i] + t * (P[i + 1] - P[i]))
            else:
                row[f"power_at_{target:g}_rpm_W"] = np.nan
        row["cadence_range_rpm"] = (f"{c.min():.0f}-{c.max():.0f}" if c.size else "")
        row["power_range_W"] = (f"{P.min():g}-{P.max():g}" if P.size else "")
        rows.append(row)
    return pd.DataFrame(rows)


def _optimum_2d(model, spec, r, *, power, rpm, crank_lengths_m, n_angles, cache=None):
    """(crank length, cadence) minimum of the summed averages; CadenceMinimum-like pairs."""
    bike = thesis_bike()
    best = np.full(len(crank_lengths_m), np.nan)
    minima = []
    for i, l_c in enumerate(crank_lengths_m):
        av = cadence_averages(model, spec, r, power=power, rpm=rpm,
                              bike=with_values(bike, l_c=float(l_c)), n_angles=n_angles,
                              cache=cache)
        mn = constant_power.locate_minimum(rpm, av["sum"])
        minima.append(mn)
        best[i] = mn.value
    lc = constant_power.locate_minimum(np.asarray(crank_lengths_m) * 1e3, best)
    if lc.location == "undefined":
        return lc, constant_power.CadenceMinimum(np.nan, np.nan, np.nan, "undefined")
    k = int(np.argmin(np.abs(np.asarray(crank_lengths_m) * 1e3 - lc.grid_rpm)))
    cad = minima[k]
    edge = ("lower_bound", "upper_bound")

    def conditional(m):
        return constant_power.CadenceMinimum(m.grid_rpm, m.refined_rpm, m.value, "conditional")

    # an interior optimum in one variable found where the other's is at its grid's edge
    # minimises a cost cut off by that edge: 'conditional'
    if cad.location in edge and lc.location == "interior":
        return conditional(lc), cad
    if lc.location in edge and cad.location == "interior":
        return lc, conditional(cad)
    return lc, cad


def _row(rec, spec, r, model, value, location="interior", reason="", **extra):
    return {"id": rec["id"], **_reading_cols(model, r, spec), "model_value": float(value),
            "location": location, "reason": reason, **extra}


def study_powers(model, rec, unstated_powers) -> list[tuple[float, str]]:
    """(mean crank power of the modelled leg [W], role) the row is computed at.

    ``stated``: the row's ``model_power_W``. Where the source states none: ``band``, each
    power of ``unstated_powers`` (consistent model; the powers at which the row's rule
    would pass or fail), and ``reference``, P_ref = 569.7 W (500 N at 64 rpm), the power
    earlier versions fixed (sensitivity; the printed model only this one).
    """
    if np.isfinite(rec["model_power_W"]):
        return [(float(rec["model_power_W"]), "stated")]
    band = [] if model != "consistent" else [(float(p), "band") for p in unstated_powers]
    return [*band, (float(P_REF), "reference")]


def model_values(model, published: pd.DataFrame, specs, rs, *, rpm, crank_lengths_m,
                 n_angles=72, n_angles_work=360, unstated_powers=(), cache=None) -> pd.DataFrame:
    """One model value per published id, applicable load, reading and power.

    ``published``: :func:`read_rows` (or :func:`cyclimb.evidence.published.load_published`).
    Optimum rows use the scaled loads at the powers of :func:`study_powers` (column
    ``power_role``); fixed-cadence rows also use ``thesis_500N`` unscaled. ``location``
    tells where an optimum is (``interior``, ``lower_bound``, ``upper_bound``); ``reason``
    why a value is NaN.
    """
    rows = []
    work_cache = {} if cache is None else cache
    for rec in published.to_dict(orient="records"):
        for P, role in study_powers(model, rec, unstated_powers):
            rows += _values_at(model, rec, specs, rs, P, role, rpm=rpm,
                               crank_lengths_m=crank_lengths_m, n_angles=n_angles,
                               n_angles_work=n_angles_work, work_cache=work_cache)
    return pd.DataFrame(rows)


def _values_at(model, rec, specs, rs, P, role, *, rpm, crank_lengths_m, n_angles,
               n_angles_work, work_cache) -> list[dict]:
    """The rows of :func:`model_values` for one published row at one power."""
    rows = []
    q, grp = rec["model_quantity"], rec["joint_group"]
    fixed = np.isfinite(rec["model_cadence_rpm"])
    for spec in specs:
        if not spec.scaled and not fixed:
            continue  # a fixed F_R cannot hold the power constant across cadences
        if not spec.scaled and role == "band":
            continue  # the unscaled 500 N has one power of its own
        for r in rs:
            extra = {"model_power_W": (P if spec.scaled else np.nan),
                     "power_role": role if spec.scaled else "as specified",
                     "model_cadence_rpm": rec["model_cadence_rpm"]}
            if q == "optimum_cadence":
                av = cadence_averages(model, spec, r, power=P, rpm=rpm, n_angles=n_angles,
                                      cache=work_cache)
                mn = constant_power.locate_minimum(rpm, av[grp])
                rows.append(_row(rec, spec, r, model, mn.refined_rpm, mn.location,
                                 "linkage not reachable" if mn.location == "undefined"
                                 else "", **extra))
            elif q in ("optimum_cadence_2d", "optimum_crank_length"):
                key = ("2d", spec.label, r.label, P)
                if key not in work_cache:
                    work_cache[key] = _optimum_2d(model, spec, r, power=P, rpm=rpm,
                                                  crank_lengths_m=crank_lengths_m,
                                                  n_angles=n_angles, cache=work_cache)
                lc, cad = work_cache[key]
                mn = lc if q == "optimum_crank_length" else cad
                rows.append(_row(rec, spec, r, model, mn.refined_rpm, mn.location,
                                 "linkage not reachable" if mn.location == "undefined"
                                 else "", **extra))
            elif model != "consistent":
                rows.append(_row(rec, spec, r, model, np.nan, "undefined",
                                 "printed model: its moments fail the linkage's power "
                                 "balance (errata E-BAL); joint powers are not defined",
                                 **extra))
            else:
                rows.append(_fixed_cadence_value(rec, spec, r, model, P, extra, work_cache,
                                                 n_angles_work))
    return rows


def _fixed_state(spec, r, P, rpm, n_angles) -> joint_power.Leg:
    """The leg at one cadence: the load scaled to ``P`` [W], or as specified."""
    load = spec.load
    if spec.scaled:
        k = float(force_scale(load, power=P, rpm=rpm, options=r.options(), n_angles=n_angles))
        load = scaled_load(load, k)
    return joint_power.leg(load, saddle_pct=r.saddle_pct, rpm=rpm, options=r.options(),
                           n_angles=n_angles)


def _fixed_cadence_value(rec, spec, r, model, P, extra, cache, n_angles):
    q, grp, rpm = rec["model_quantity"], rec["joint_group"], float(rec["model_cadence_rpm"])
    key = ("state", spec.label, r.label, P if spec.scaled else None, rpm)
    if key not in cache:
        st = _fixed_state(spec, r, P, rpm, n_angles)
        cache[key] = (st, joint_power.group_work(st))
    st, work = cache[key]
    if not bool(st.reachable):
        return _row(rec, spec, r, model, np.nan, "undefined", "linkage not reachable", **extra)
    extra = {**extra, "mean_crank_power_W": float(work["crank_work_J"].iloc[0] * rpm / 60.0)}
    if q == "knee_flexor_onset":
        jp = joint_powers(st.linkage, *st.moments())
        onset = float(joint_power.flexor_onset_deg(st.result.q1, jp.moment["knee"]))
        why = "" if np.isfinite(onset) else (
            "the knee moment does not turn from extensor to flexor within 0-180 deg")
        return _row(rec, spec, r, model, onset, "interior" if np.isfinite(onset) else
                    "undefined", why, **extra)
    g = work.set_index("group").loc[grp]
    value = {"positive_work_share": g["share_of_positive_work_pct"],
             "peak_concentric_power": g["peak_concentric_W"],
             "peak_eccentric_power": g["peak_eccentric_W"],
             "eccentric_work": 0.0 - g["negative_work_J"]}[q]
    return _row(rec, spec, r, model, value, **extra)


def work_table(model, specs, rs, *, power_W, rpm, n_angles=360) -> pd.DataFrame:
    """:func:`cyclimb.studies.joint_power.group_work` under every load and reading at one
    condition (``power_W`` for the scaled loads, ``rpm``)."""
    if model != "consistent":
        return pd.DataFrame(columns=["model", "load", "reading"])
    frames = []
    for spec in specs:
        for r in rs:
            st = _fixed_state(spec, r, power_W, rpm, n_angles)
            frames.append(joint_power.group_work(st).assign(**_reading_cols(model, r, spec)))
    out = pd.concat(frames, ignore_index=True)
    first = list(_reading_cols(model, rs[0], specs[0]))
    return out[first + [c for c in out.columns if c not in first]]


def read_rows(path) -> pd.DataFrame:
    """The columns of ``published_values.csv`` the model needs.

    The file's checks are :func:`cyclimb.evidence.published.load_published` (evidence, a
    layer above: run by the validation notebook and the tests).
    """
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    out = df[["id", "model_quantity", "joint_group"]].copy()
    for col in ("model_power_W", "model_cadence_rpm"):
        out[col] = pd.to_numeric(df[col].replace("", np.nan))
    return out


def grid(spec) -> np.ndarray:
    """Values ``start..stop`` inclusive in steps of ``step`` (a config grid, read by name)."""
    return sweeps.grid(start=spec["start"], stop=spec["stop"], step=spec["step"])


def run(model, settings: dict, *, published_csv, mirror="", n_angles=72) -> dict:
    """Every table of the study, keyed ``model_values, cadence_map, bands, work, loads,
    readings``; ``settings`` is the config's ``published`` block."""
    rpm = grid(settings["cadence_rpm"])
    specs, status = study_loads(model, mirror, kautz_cadence_rpm=settings["kautz_cadence_rpm"])
    rs = readings(model, settings["readings"])
    cache = {}
    values = model_values(model, read_rows(published_csv), specs, rs, rpm=rpm,
                          crank_lengths_m=grid(settings["crank_length_mm"]) / 1e3,
                          n_angles=n_angles, n_angles_work=settings["n_angles_work"],
                          unstated_powers=grid(settings["unstated_power_W"]), cache=cache)
    cmap = optimum_cadence_map(model, specs, rs, powers=grid(settings["power_W"]), rpm=rpm,
                               n_angles=n_angles, cache=cache)
    ew = settings["ericson_condition"]
    loads = loads_table(specs, kautz_cadence_rpm=settings["kautz_cadence_rpm"]).assign(
        status="; ".join(f"{c}: {s} ({r})" for c, s, r in status) or "thesis load only")
    return {"model_values": values, "cadence_map": cmap, "bands": band_powers(cmap),
            "work": work_table(model, specs, rs, power_W=ew["power_W"], rpm=ew["cadence_rpm"],
                               n_angles=settings["n_angles_work"]),
            "loads": loads, "readings": readings_table(model, rs)}
