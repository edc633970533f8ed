"""``cyclimb fit``: one rider's reach, joint moments and bike-fit rules (thesis chapter 5).

For a rider of height ``H`` [m] and mass ``M_R`` [kg] (and optionally the inseam [m]) it
opens with a summary under each model's default reading (:func:`summary`): the saddle
height in millimetres, bottom-bracket centre to saddle top along the seat tube
(:func:`saddle_mm`), for the thesis's recommendations, the knee-flexion rules and the
inseam rules, and warns about an inseam implausible for the height (:func:`inseam_warning`).
Behind ``--all-readings`` it reports, for each use (recreation, rehabilitation, competition):

- the reachable saddle heights [% of L = l_f + l_s + l_t] under each model and each option
  that changes the geometry (``saddle_definition``, ``foot_reference``, ``knee_branch``);
- the thesis's recommendation (Table 5.1; section 5.3) and the mean |M| of ankle, knee and
  hip at it (:func:`cyclimb.model.solver.solve`, model defaults);
- the bike-fit rules of ``data/bikefit_rules.csv`` converted to the thesis's saddle height,
  the model's knee flexion at bottom dead centre (BDC) at every candidate height, and where
  rules and thesis agree or conflict.

Glossary: ``L`` lower-limb length [m] (eq. 3.117); ``d`` crank axis to saddle top along the
seat tube [m]; ``l_x`` horizontal hip offset [m] (Table 4.1 row 4); knee flexion [deg] is the
angle between thigh (hip -> knee) and shank (knee -> ankle), 0 for a straight leg.

The text report is :func:`cyclimb.studies.fit_text.render`'s. This is a research model,
not medical advice.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cyclimb import io
from cyclimb import model as model_mod
from cyclimb.model import params, reach
from cyclimb.model.params import MODELS, Options, thesis_bike, thesis_rider, with_values
from cyclimb.model.readings import GEOMETRY_OPTIONS

USES = ("recreation", "rehabilitation", "competition")
DISCLAIMER = ("cyclimb is a research model of one planar leg (thesis chapter 3), not a clinical "
              "tool: this is not medical advice. Ask a qualified bike fitter or clinician.")
#: Options of the readings the fit reports, for both models: those that change the loop
#: equation's geometry (the fit's knee flexion is the loop equation's for both models; the
#: printed model keeps its default quadratic constant).
FIT_OPTIONS = GEOMETRY_OPTIONS["consistent"]
#: Saddle heights scanned for the knee-flexion rules [% of L] (the reach scan's range and step).
SCAN_PCT = np.arange(1.0, 200.0 + 1e-9, 0.01)
#: Allowed inseam [m]: positive, and shorter than the leg (checked against H too).
INSEAM_RANGE = (0.3, 1.2)


def rules():
    """``data/bikefit_rules.csv`` as a DataFrame indexed by ``rule_id``.

    ``low`` and ``high`` are numbers or empty (not stated); anything else raises
    :class:`cyclimb.io.DataTableError` naming the file, line and value.
    """
    path = io.data_dir() / "bikefit_rules.csv"
    t = io.read_csv("bikefit_rules.csv", dtype=str, keep_default_na=False)
    for column in ("low", "high"):
        t[column] = io.numeric_column(t, column, path, key="rule_id", allow_empty=True)
    return t.set_index("rule_id")


@dataclass(frozen=True)
class Recommendation:
    """The thesis's recommendation for one use (rows ``thesis_*`` of the rules table)."""

    use: str
    cadence_rpm: float
    cadence_stated: bool
    saddle_pct: tuple[float, float]
    accel_m_s2: float
    sources: tuple[str, ...]


def recommendation(use: str) -> Recommendation:
    """Thesis recommendation for ``use`` (Table 5.1; section 5.3 ii-iv)."""
    t = rules()
    cad = t.loc[f"thesis_cadence_{use}"]
    stated = not np.isnan(cad["low"])
    if not stated:  # competition: no cadence in the thesis; evaluate at the recreation value
        cad_value = float(t.loc["thesis_cadence_recreation", "low"])
    else:
        cad_value = float(cad["low"])
    sad = t.loc[f"thesis_saddle_{use}"]
    acc = t.loc["thesis_accel_all"]
    return Recommendation(use=use, cadence_rpm=cad_value, cadence_stated=stated,
                          saddle_pct=(float(sad["low"]), float(sad["high"])),
                          accel_m_s2=float(acc["low"]),
                          sources=(cad["source"], sad["source"], acc["source"]))


def option_grid(model: str):
    """Every resolved Options of ``model`` over the geometry options it leaves open."""
    return params.option_grid(model, FIT_OPTIONS)


def knee_flexion_bdc(saddle_pct, *, opts: Options, rider, bike):
    """Knee flexion at bottom dead centre [deg] from the linkage of eq. 3.17.

    Parameters
    ----------
    saddle_pct : array_like
        Saddle height [% of L] under ``opts.saddle_definition`` (for ``hip_to_pedal`` the
        hip to pedal-surface line at BDC, section 3.1.7).
    opts : Options
        Resolved options (foot_reference, knee_branch, saddle_definition).

    Returns
    -------
    ndarray
        Angle between thigh and shank [deg]; NaN where the linkage cannot close at BDC.

    Notes
    -----
    :attr:`cyclimb.model.Pose.knee_flexion_deg` of the loop equation 3.17 at q1 = pi (crank
    at 6 o'clock) for both models: the printed angle equations do not close the loop
    (erratum E-3.26), so they give no joint positions.
    """
    leg = model_mod.pose(180.0, saddle_pct=saddle_pct, options=opts, rider=rider, bike=bike)
    return leg.knee_flexion_deg[..., 0]


def pct_for_flexion(low_deg, high_deg, *, opts, rider, bike):
    """Saddle heights [% of L] whose BDC knee flexion lies in [low, high] deg, or None."""
    flex = knee_flexion_bdc(SCAN_PCT, opts=opts, rider=rider, bike=bike)
    ok = (flex >= low_deg) & (flex <= high_deg)
    if not ok.any():
        return None
    return float(SCAN_PCT[ok].min()), float(SCAN_PCT[ok].max())


def pct_for_distance(d, *, opts, rider, bike):
    """Thesis saddle height [% of L] of a hip at distance ``d`` [m] from the crank axis
    along the seat tube (hip at horizontal offset l_x; see data/bikefit_rules_README.md)."""
    L = float(model_mod.geometry(rider, bike, opts).L)
    if d <= abs(bike.l_x):
        return None
    l_y = float(np.sqrt(d**2 - bike.l_x**2))
    return float(reach.saddle_pct_of_hip(l_y, L=L, l_x=bike.l_x, l_c=bike.l_c,
                                         saddle_definition=opts.saddle_definition))


def inseam_distance(rule, inseam, l_c):
    """Crank axis to saddle top along the seat tube [m] for an inseam rule."""
    if rule["quantity"] == "bb_to_saddle_over_inseam":
        return float(rule["low"]) * inseam
    if rule["quantity"] == "saddle_to_pedal_over_inseam":
        return float(rule["low"]) * inseam - l_c
    raise ValueError(f"unknown inseam rule quantity {rule['quantity']!r}")


def _range_text(r):
    if r is None:
        return "none"
    return f"{r[0]:.2f} %" if r[0] == r[1] else f"{r[0]:.2f}-{r[1]:.2f} %"


def _overlap(a, b):
    return a is not None and b is not None and a[0] <= b[1] and b[0] <= a[1]


#: Tolerance of the inseam plausibility check [fraction]: an inseam further than this from
#: the hip-to-ankle length l_t + l_s of the rider's height warns (a screening band, not a
#: population percentile).
INSEAM_TOLERANCE = 0.15
#: Knee-flexion rules shown in the summary (the full matrix shows every rule).
SUMMARY_FLEXION_RULES = ("knee_flexion_holmes1994", "knee_flexion_bini2011")
def saddle_mm(saddle_pct, *, opts: Options, rider, bike):
    """Bottom-bracket centre to saddle top along the seat tube [mm] of a saddle height.

    The model puts the hip joint at the saddle top, at (l_x, l_y) from the crank axis
    (eq. 3.17; Table 4.1 rows 4-5), and the seat tube runs from the crank axis through it,
    so the distance is ``d = sqrt(l_x^2 + l_y^2)`` with l_y from
    :func:`cyclimb.model.reach.hip_height_or_nan` under ``opts.saddle_definition``.

    Parameters
    ----------
    saddle_pct : array_like
        Saddle height [% of L = l_f + l_s + l_t] (eq. 3.117).

    Returns
    -------
    ndarray
        d [mm]; NaN where the reading puts the hip below the crank axis.
    """
    L = model_mod.geometry(rider, bike, opts).L
    l_y = reach.hip_height_or_nan(saddle_pct, L=L, l_x=bike.l_x, l_c=bike.l_c,
                                  saddle_definition=opts.saddle_definition)
    return 1000.0 * np.hypot(bike.l_x, l_y)


def inseam_reference(height):
    """Hip-to-ankle length l_t + l_s [m] of a rider of height ``height`` [m], the length the
    inseam (floor to crotch) is checked against, and its source.

    Fractions of height from ``data/drillis_contini_lengths.csv`` (Drillis & Contini 1966,
    thesis eqs 3.113-3.114: thigh 0.245 H, shank 0.246 H).
    """
    t = io.read_csv("drillis_contini_lengths.csv").set_index("segment")
    fraction = float(t.loc["thigh", "length_fraction_of_height"]
                     + t.loc["shank", "length_fraction_of_height"])
    return fraction * height, fraction


def inseam_warning(height, inseam):
    """A warning (str) when ``inseam`` [m] is implausible for ``height`` [m], else None.

    Plausible: within :data:`INSEAM_TOLERANCE` of the hip-to-ankle length l_t + l_s =
    0.491 H (Drillis & Contini 1966; :func:`inseam_reference`). A standing rider's crotch
    sits near the hip joint and the floor near the ankle, so the inseam is close to that
    length (0.84 m for 1.80 m is 0.467 H).
    """
    if inseam is None:
        return None
    ref, fraction = inseam_reference(height)
    lo, hi = (1 - INSEAM_TOLERANCE) * ref, (1 + INSEAM_TOLERANCE) * ref
    if lo <= inseam <= hi:
        return None
    return (f"--inseam {inseam:g} m is implausible for --height {height:g} m: expected "
            f"{lo:.2f}-{hi:.2f} m, the thigh + shank length {fraction:.3f} H = {ref:.3f} m "
            f"(Drillis & Contini 1966, data/drillis_contini_lengths.csv) "
            f"+/- {100 * INSEAM_TOLERANCE:.0f} %; check the measurement (floor to crotch, "
            "standing, barefoot)")


def _mm_range(pcts, *, opts, rider, bike):
    mm = saddle_mm(np.asarray(pcts, dtype=float), opts=opts, rider=rider, bike=bike)
    return [None if np.isnan(v) else round(float(v), 1) for v in mm]


def summary(height, mass, *, inseam=None, uses=USES) -> dict:
    """The one-screen answer of ``cyclimb fit``: each model's default reading in millimetres.

    For each model (its default options, :class:`cyclimb.model.params.Options`): the
    reachable saddle heights, the thesis's recommended heights per use, and the heights
    giving the knee-flexion rules at bottom dead centre, each as % of L and as the
    bottom-bracket centre to saddle top distance along the seat tube [mm]
    (:func:`saddle_mm`); and the inseam rules in millimetres (rider measures, the same for
    both models).
    """
    rider = with_values(thesis_rider(), H=height, M_R=mass)
    bike = thesis_bike()
    table = rules()
    models = []
    for model in MODELS:
        opts = Options().resolve(model)
        rng = model_mod.reachable_saddle(model, opts, rider, bike)
        row = {"model": model, "saddle_definition": opts.saddle_definition,
               "foot_reference": opts.foot_reference or "horizontal",
               "knee_branch": opts.knee_branch,
               "reachable_pct": [list(iv) for iv in rng.intervals],
               "reachable_mm": [_mm_range(iv, opts=opts, rider=rider, bike=bike)
                                for iv in rng.intervals],
               "thesis": [], "knee_flexion": []}
        for use in uses:
            lo, hi = recommendation(use).saddle_pct
            row["thesis"].append({"use": use, "saddle_pct": [lo, hi],
                                  "saddle_mm": _mm_range([lo, hi], opts=opts, rider=rider,
                                                         bike=bike),
                                  "reachable": [bool(rng.contains(lo)),
                                                bool(rng.contains(hi))]})
        for rule_id in SUMMARY_FLEXION_RULES:
            rule = table.loc[rule_id]
            r = pct_for_flexion(rule["low"], rule["high"], opts=opts, rider=rider, bike=bike)
            row["knee_flexion"].append({
                "rule_id": rule_id, "knee_flexion_deg": [float(rule["low"]),
                                                         float(rule["high"])],
                "saddle_pct": None if r is None else [round(r[0], 2), round(r[1], 2)],
                "saddle_mm": None if r is None else _mm_range(r, opts=opts, rider=rider,
                                                              bike=bike),
                "reachable": None if r is None else bool(rng.contains(r[0])
                                                         and rng.contains(r[1]))})
        models.append(row)
    inseam_rows = []
    for rule_id, rule in table[table["kind"] == "inseam_ratio"].iterrows():
        d = None if inseam is None else inseam_distance(rule, inseam, bike.l_c)
        inseam_rows.append({"rule_id": rule_id, "ratio": float(rule["low"]),
                            "quantity": rule["quantity"],
                            "bb_to_saddle_mm": None if d is None else round(1000 * d, 1)})
    return {"crank_length_mm": round(1000 * bike.l_c, 1),
            "hip_offset_mm": round(1000 * bike.l_x, 1),
            "models": models, "inseam_rules": inseam_rows}


def analyse(height, mass, *, inseam=None, uses=USES) -> dict:
    """Everything ``cyclimb fit`` reports, as a JSON-ready dict with stable keys.

    Raises
    ------
    ValueError
        For a rider outside the allowed ranges (message names the option and range).
    """
    check_rider(height, mass, inseam)
    rider = with_values(thesis_rider(), H=height, M_R=mass)
    bike = thesis_bike()
    table = rules()
    configs = []
    for model in MODELS:
        for opts in option_grid(model):
            rng = model_mod.reachable_saddle(model, opts, rider, bike)
            configs.append({"model": model, "saddle_definition": opts.saddle_definition,
                            "foot_reference": opts.foot_reference or "horizontal",
                            "knee_branch": opts.knee_branch,
                            "reachable_pct": [list(iv) for iv in rng.intervals],
                            "_opts": opts, "_range": rng})
    seg0 = model_mod.geometry(rider, bike, Options().resolve("consistent"))
    out = {
        "rider": {"height_m": height, "mass_kg": mass, "inseam_m": inseam,
                  "lower_limb_length_m": round(float(seg0.L), 6),
                  "thigh_m": round(float(seg0.l_t), 6), "shank_m": round(float(seg0.l_s), 6),
                  "foot_m": round(float(seg0.l_f), 6),
                  "source": "eqs 3.113-3.117 (Drillis & Contini 1966); bike: Table 4.1"},
        "disclaimer": DISCLAIMER,
        "warnings": [w for w in (inseam_warning(height, inseam),) if w],
        "summary": summary(height, mass, inseam=inseam, uses=uses),
        "reach": [{k: v for k, v in c.items() if not k.startswith("_")} for c in configs],
        "uses": [],
    }
    for use in uses:
        out["uses"].append(_analyse_use(use, configs, table, rider, bike, inseam))
    return out


def _analyse_use(use, configs, table, rider, bike, inseam):
    rec = recommendation(use)
    lo, hi = rec.saddle_pct
    moments = []
    for model in MODELS:
        res = model_mod.solve(rec.cadence_rpm, rec.accel_m_s2, np.array([lo, hi]), 0.0,
                              model=model, rider=rider, bike=bike, on_unreachable="mask")
        for i, pct in enumerate((lo, hi)):
            ok = bool(res.reachable[i])
            row = {"model": model, "saddle_pct": pct, "reachable": ok}
            for j in model_mod.JOINTS:
                row[f"{j}_mean_abs_Nm"] = round(float(res.mean_abs(j)[i]), 4) if ok else None
            moments.append(row)
    rule_rows = []
    for rule_id, rule in table[table["kind"] != "thesis"].iterrows():
        for c in configs:
            opts = c["_opts"]
            row = {"rule_id": rule_id, "model": c["model"],
                   "saddle_definition": c["saddle_definition"],
                   "foot_reference": c["foot_reference"], "knee_branch": c["knee_branch"]}
            if rule["kind"] == "knee_flexion":
                r = pct_for_flexion(rule["low"], rule["high"], opts=opts, rider=rider, bike=bike)
                row["saddle_pct"] = None if r is None else [round(r[0], 2), round(r[1], 2)]
                row["status"] = "ok" if r is not None else "no height gives this knee flexion"
            elif inseam is None:
                row["saddle_pct"] = None
                row["status"] = "needs --inseam"
            else:
                p = pct_for_distance(inseam_distance(rule, inseam, bike.l_c), opts=opts,
                                     rider=rider, bike=bike)
                row["saddle_pct"] = None if p is None else [round(p, 2), round(p, 2)]
                row["status"] = "ok" if p is not None else "shorter than the hip offset l_x"
            r = row["saddle_pct"]
            row["reachable"] = None if r is None else bool(
                c["_range"].contains(r[0]) and c["_range"].contains(r[1]))
            row["verdict"] = _verdict(r, (lo, hi), row["status"])
            rule_rows.append(row)
    flex = []
    for c in configs:
        for pct in sorted({lo, hi}):
            f = knee_flexion_bdc(pct, opts=c["_opts"], rider=rider, bike=bike)
            flex.append({"model": c["model"], "saddle_definition": c["saddle_definition"],
                         "foot_reference": c["foot_reference"], "knee_branch": c["knee_branch"],
                         "saddle_pct": pct, "reachable": bool(c["_range"].contains(pct)),
                         "knee_flexion_bdc_deg": None if np.isnan(f) else round(float(f), 2)})
    reach_rows = [{"model": c["model"], "saddle_definition": c["saddle_definition"],
                   "foot_reference": c["foot_reference"], "knee_branch": c["knee_branch"],
                   "recommended_reachable": bool(c["_range"].contains(lo)
                                                 and c["_range"].contains(hi))}
                  for c in configs]
    return {
        "use": use,
        "thesis": {"cadence_rpm": rec.cadence_rpm, "cadence_stated": rec.cadence_stated,
                   "saddle_pct": [lo, hi], "accel_m_s2": rec.accel_m_s2,
                   "sources": list(rec.sources)},
        "recommended_reachable": reach_rows,
        "moments": moments,
        "knee_flexion_at_thesis_heights": flex,
        "rules": rule_rows,
    }


def _verdict(rule_pct, thesis_pct, status):
    if rule_pct is None:
        return status
    if _overlap(rule_pct, thesis_pct):
        return "agrees with the thesis range"
    side = "below" if rule_pct[1] < thesis_pct[0] else "above"
    return f"conflicts: rule gives {_range_text(rule_pct)}, {side} the thesis range"


def check_rider(height, mass, inseam):
    """Raise ``ValueError`` naming the option and its allowed range."""
    from cyclimb.model.params import RANGES

    for opt, value, key, unit in (("--height", height, "H", "m"), ("--mass", mass, "M_R", "kg")):
        lo, hi, _ = RANGES[key]
        if not np.isfinite(value) or not lo <= value <= hi:
            raise ValueError(f"{opt} {value:g} {unit} is outside the allowed range "
                             f"[{lo:g}, {hi:g}] {unit}")
    if inseam is not None:
        lo, hi = INSEAM_RANGE
        if not np.isfinite(inseam) or not lo <= inseam <= hi:
            raise ValueError(f"--inseam {inseam:g} m is outside the allowed range "
                             f"[{lo:g}, {hi:g}] m")
        L = float(model_mod.geometry(with_values(thesis_rider(), H=height, M_R=mass),
                                     thesis_bike(), Options().resolve("consistent")).L)
        if inseam >= L:
            raise ValueError(f"--inseam {inseam:g} m is longer than the leg: it must be below "
                             f"l_f + l_s + l_t = 0.644 H = {L:.3f} m (eq. 3.116) for "
                             f"--height {height:g} m")
