"""Model values for the published values of ``data/published_values.csv``.

Every published value is computed under each load the model can take
(:mod:`cyclimb.studies.published_loads`) and each saddle and foot reading
(:mod:`cyclimb.studies.published_readings`), as tidy tables (verdicts are
:mod:`cyclimb.evidence.published`'s job): optimum cadences against mean crank power and the
powers at which they cross the published cadences (:func:`optimum_cadence_map`,
:func:`band_powers`), the crank length and cadence minimising the summed averages, and
at fixed cadence the work and peak powers per muscle group and the knee's flexor onset
(:mod:`cyclimb.studies.joint_power`).

The printed model takes only the thesis load (its equations fix the pedal load) and has no
consistent power balance (E-BAL): for it only the cadence and crank-length optima are
computed (:func:`cyclimb.studies.constant_power.constant_power_curves`, ``power_load=
'force_balance'``); the work and moment-direction rows are ``not computed``.

:func:`run` makes every table; the pipeline's ``published`` step (rule ``published_study``)
writes them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from cyclimb.io import published_values
from cyclimb.model import JOINTS
from cyclimb.model.params import thesis_bike, with_values
from cyclimb.model.power import joint_powers
from cyclimb.studies import constant_power, joint_power, sweeps
from cyclimb.studies.published_loads import LoadSpec, loads_table, study_loads
from cyclimb.studies.published_readings import SaddleFootReading, readings, readings_table
from cyclimb.studies.scaled_loads import force_scale, load_family, scaled_load

#: P_ref: mean crank power of 500 N tangent to a 0.17 m crank at 64 rpm [W] (569.7 W).
P_REF = constant_power.reference_power()
COST_JOINTS = (*JOINTS, "sum")


def cadence_averages(model, spec: LoadSpec, reading: SaddleFootReading, *, power, rpm, bike=None,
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


def _reading_cols(model, r: SaddleFootReading, spec: LoadSpec):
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
    would pass or fail), and ``reference``, P_ref = 569.7 W (500 N at 64 rpm, the thesis
    load's own power), as sensitivity (the printed model only this one).
    """
    if np.isfinite(rec["model_power_W"]):
        return [(float(rec["model_power_W"]), "stated")]
    band = [] if model != "consistent" else [(float(p), "band") for p in unstated_powers]
    return [*band, (float(P_REF), "reference")]


def model_values(model, published: pd.DataFrame, specs, rs, *, rpm, crank_lengths_m,
                 n_angles=72, n_angles_work=360, unstated_powers=(), cache=None) -> pd.DataFrame:
    """One model value per published id, applicable load, reading and power.

    ``published``: the rows of ``data/published_values.csv`` with their numbers
    (:func:`cyclimb.io.published_values.with_numbers`).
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
    published = published_values.with_numbers(published_values.read_cells(published_csv))
    values = model_values(model, published, specs, rs, rpm=rpm,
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
