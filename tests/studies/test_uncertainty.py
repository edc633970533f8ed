"""Monte Carlo, chunking, claims and Sobol indices (cyclimb.studies.uncertainty, sensitivity)."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cyclimb import io
from cyclimb.model.params import (
    CONSISTENT_DEFAULTS,
    PRINTED_DEFAULTS,
    Options,
    thesis_bike,
    thesis_rider,
)
from cyclimb.model.solver import solve
from cyclimb.studies import sensitivity as sa
from cyclimb.studies import uncertainty as uq

KAUTZ = Path(__file__).resolve().parents[3] / "shared" / "data" / "external" / "kautz1991"
CLAIMS = {"cadence_tolerance_rpm": 5, "knee_crossing_rpm": 50, "hip_crossing_rpm": 64,
          "recreation_saddle_pct": [72, 75], "competition_saddle_pct": [90, 100]}


def small_conditions(step=5):
    cfg = {"n_angles": 72, "conditions": {
        "claim_rpm": 64, "cadence_rpm": {"start": 5, "stop": 130, "step": step},
        "accel_m_s2": [0, 1, 2, 3, 4, 5], "saddle_pct": [72, 75, 80, 85, 90, 95, 100],
        "saddle_accel_m_s2": 0, "cadence_accel_m_s2": 0, "sobol_saddle_pct": 75}}
    return uq.conditions_from_config(cfg)


def thesis_point(model, specs, *, saddle=75.0):
    """Inputs of the Table 4.1 rider with Winter (2009) fractions and the model defaults."""
    w = io.anthropometry_table("winter2009")
    x = {"H": [thesis_rider().H], "M_R": [thesis_rider().M_R], "mu": [0.0],
         "l_x": [thesis_bike().l_x], "F_R": [thesis_bike().F_R], "cadence_saddle_pct": [saddle]}
    for seg in ("foot", "shank", "thigh"):
        x[f"mass_fraction_{seg}"] = [w.loc[seg, "mass_fraction"]]
        x[f"com_fraction_{seg}"] = [w.loc[seg, "com_fraction_from_proximal"]]
        x[f"gyration_fraction_{seg}"] = [w.loc[seg, "radius_of_gyration_fraction"]]
    defaults = CONSISTENT_DEFAULTS if model == "consistent" else PRINTED_DEFAULTS
    for s in specs:
        if s.distribution == "discrete":
            x[s.name] = [s.parameters.index(defaults[s.name][0])]
    return {k: np.asarray(v) for k, v in x.items()}


@pytest.fixture(scope="module")
def specs():
    return uq.read_inputs()


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_moments_match_solve_at_thesis_point(model, specs):
    s = uq.model_inputs(specs, model)
    x = thesis_point(model, s)
    rpm, accel = np.array([[10.0, 64.0, 130.0]]), np.array([[0.0, 2.0, 5.0]])
    pct = np.array([[72.0, 75.0, 80.0]])
    M, ok = uq.moments(s, x, model=model, rpm=rpm, accel=accel, saddle_pct=pct)
    r = solve(rpm[0], accel[0], pct[0], 0.0, model=model)
    assert ok.all()
    for j, name in enumerate(("ankle", "knee", "hip")):
        # same equations, same inputs: agreement to rounding (1e-9 N m of ~100 N m moments)
        np.testing.assert_allclose(M[j, 0], getattr(r, name).total, rtol=0, atol=1e-9)


def test_moments_of_mixed_centre_of_mass_choices_match_solve(specs):
    """Samples of both centre-of-mass choices are solved in one group: each must get the
    moments solve gives it under its own choice (Winter 2009 fractions, Table 4.1 rider)."""
    s = uq.model_inputs(specs, "consistent")
    one = thesis_point("consistent", s)
    x = {k: np.repeat(v, 4) for k, v in one.items()}
    choices = next(p.parameters for p in s if p.name == "com_location")
    x["com_location"] = np.array([choices.index(c) for c in
                                  ("anthropometric", "midpoint", "midpoint", "anthropometric")])
    x["H"] = np.array([1.70, 1.78, 1.86, 1.90])
    rpm, accel, pct = np.array([[64.0, 100.0]]), np.array([[0.0, 3.0]]), np.array([[75.0, 78.0]])
    M, ok = uq.moments(s, x, model="consistent", rpm=rpm, accel=accel, saddle_pct=pct)
    assert ok.all()
    for i in range(4):
        opts = Options(com_location=choices[x["com_location"][i]])
        r = solve(rpm[0], accel[0], pct[0], 0.0, model="consistent", options=opts,
                  rider=replace(thesis_rider(), H=float(x["H"][i])))
        for j, name in enumerate(("ankle", "knee", "hip")):
            np.testing.assert_allclose(M[j, i], getattr(r, name).total, rtol=0, atol=1e-9)
    # the choice matters, so a sample given the other choice's moments would fail above
    mid = solve(rpm[0], accel[0], pct[0], 0.0, model="consistent",
                options=Options(com_location="midpoint"),
                rider=replace(thesis_rider(), H=float(x["H"][0])))
    assert np.abs(M[1, 0] - mid.knee.total).max() > 0.01  # N m


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_affine_reconstruction_matches_direct_sweep(model, specs):
    """Averages from three solves (affine in q1_d^2 and xdd) equal a direct solve."""
    s = uq.model_inputs(specs, model)
    x = thesis_point(model, s, saddle=75.0)
    out = uq.outcomes(s, x, small_conditions(), model=model)
    r = solve(64.0, np.array([0.0, 5.0]), 75.0, 0.0, model=model)
    knee = r.mean_abs("knee")
    np.testing.assert_allclose(out["knee_mean_abs_Nm_cad"], knee[0], atol=1e-9)
    np.testing.assert_allclose(out["knee_accel_slope_Nm_per_m_s2_cad"], (knee[1] - knee[0]) / 5,
                               atol=1e-9)
    sweep = solve(np.arange(5.0, 131.0, 5.0), 0.0, 75.0, 0.0, model=model)
    d = sweep.mean_abs("hip") - sweep.mean_abs("ankle")
    expect = np.nan if not ((d[:-1] < 0) & (d[1:] >= 0)).any() else None
    if expect is not None:
        assert np.isnan(out["hip_crossing_rpm_cad"][0])


def test_unit_samples_do_not_depend_on_chunking():
    full = uq.unit_samples(3, 0, 2500, seed=7)
    assert full.shape == (2500, 3)
    np.testing.assert_array_equal(uq.unit_samples(3, 1000, 2100, seed=7), full[1000:2100])
    assert not np.array_equal(uq.unit_samples(3, 0, 10, seed=8), full[:10])


def test_seeded_run_is_reproducible(specs):
    cond = small_conditions()
    a = uq.run(specs, cond, CLAIMS, model="consistent", seed=11, start=0, stop=300, batch=128)
    b = uq.run(specs, cond, CLAIMS, model="consistent", seed=11, start=0, stop=300, batch=300)
    c = uq.run(specs, cond, CLAIMS, model="consistent", seed=12, start=0, stop=300, batch=128)
    for name in a.dtype.names:
        np.testing.assert_array_equal(a[name], b[name])
    assert not np.array_equal(a["H"], c["H"])


def test_chunked_equals_unchunked(specs, tmp_path):
    """Split-and-merge through the CLI gives byte-identical tables to a single job."""
    cfg = {"inputs": "uncertainty_inputs.csv", "n_angles": 72,
           "conditions": {"claim_rpm": 64, "cadence_rpm": {"start": 5, "stop": 130, "step": 5},
                          "accel_m_s2": [0, 1, 2, 3, 4, 5], "saddle_pct": [72, 75, 80, 85],
                          "saddle_accel_m_s2": 0, "cadence_accel_m_s2": 0, "sobol_saddle_pct": 75},
           "claims": CLAIMS, "monte_carlo": {"seed": 5, "n_samples": 1100, "batch": 256}}
    import json

    from cyclimb.app import pipeline

    outs = {}
    for n_chunks in (1, 3):
        cfg["monte_carlo"]["n_chunks"] = n_chunks
        chunks = []
        for k in range(n_chunks):
            f = tmp_path / f"{n_chunks}_{k}.npy"
            job = {"settings": {**cfg, "model": "printed", "chunk": str(k)},
                   "output": {"samples": str(f)}}
            assert pipeline.main(["uq_chunk", json.dumps(job)]) == 0
            chunks.append(str(f))
        c, d, s = (tmp_path / f"{n}_{n_chunks}.csv" for n in ("claims", "dist", "samples"))
        job = {"settings": {"model": "printed"}, "input": {"chunks": chunks[::-1]},
               "output": {"claims": str(c), "distributions": str(d),
                          "samples": str(s.with_suffix(".npy"))}}
        assert pipeline.main(["uq_merge", json.dumps(job)]) == 0
        outs[n_chunks] = (c.read_bytes(), d.read_bytes(), s.with_suffix(".npy").read_bytes())
    assert outs[1] == outs[3]


def test_merge_rejects_missing_chunk(specs):
    cond = small_conditions()
    a = uq.run(specs, cond, CLAIMS, model="printed", seed=1, start=0, stop=10)
    b = uq.run(specs, cond, CLAIMS, model="printed", seed=1, start=20, stop=30)
    with pytest.raises(ValueError, match="exactly once"):
        uq.merge([a, b])


def test_claim_probability_on_toy_case():
    """Crossings uniform on 40-60 rpm, tolerance 5: P(|x - 50| <= 5) = 1/2; 10 % unreachable."""
    rng = np.random.default_rng(0)
    n = 20000
    reach = rng.random(n) >= 0.1
    out = {"reachable_cad": reach, "knee_crossing_rpm_cad": rng.uniform(40, 60, n),
           "hip_crossing_rpm_cad": np.full(n, np.nan), "knee_argmin_saddle_pct": np.full(n, 72.0),
           "knee_argmax_saddle_pct": np.full(n, 80.0), "hip_rises_with_saddle": np.ones(n),
           "accel_increases_knee_hip_cad": np.zeros(n)}
    flags = uq.claims(out, CLAIMS)
    arr = uq._structured({"sample": np.arange(n)} | flags)
    t = uq.summarise_claims(arr, model="toy").set_index("claim")
    row = t.loc["knee_crosses_ankle_near_claim"]
    assert row.n_undefined == int((~reach).sum())
    # sd of the estimate is sqrt(0.25 / 18000) = 0.0037; 0.02 is over 5 sd
    assert abs(row.probability - 0.5) < 0.02
    assert row.ci_low < 0.5 < row.ci_high
    assert t.loc["hip_crosses_ankle_near_claim"].n_holds == 0  # no hip crossing at all
    assert t.loc["knee_crosses_before_hip"].probability == 0.0  # needs both: hip never crosses
    assert t.loc["knee_min_saddle_in_recreation_range"].probability == 1.0
    assert t.loc["knee_max_saddle_in_competition_range"].probability == 0.0


def test_ishigami_sobol_indices_within_ci():
    prob = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-np.pi, np.pi]] * 3}
    from SALib.sample import sobol as sobol_sample

    X = sobol_sample.sample(prob, 4096, calc_second_order=False, seed=1)
    t = sa.analyze(prob, sa.ishigami(X), num_resamples=200, seed=1)
    S1, ST = sa.ishigami_indices()
    # within twice the 95 % bootstrap half-width (about 4 standard errors), or 0.01
    assert np.all(np.abs(t["S1"] - S1) <= np.maximum(2 * t["S1_conf"], 0.01))
    assert np.all(np.abs(t["ST"] - ST) <= np.maximum(2 * t["ST_conf"], 0.01))
    np.testing.assert_allclose(S1, [0.3139, 0.4424, 0.0], atol=1e-4)  # Saltelli et al. (2010)


@pytest.mark.parametrize("d", [3, 7])
def test_sobol_indices_are_salib_s_bit_for_bit(d):
    """saltelli_indices hoists the input-independent bootstrap work out of SALib's loop; the
    indices and their confidence half-widths must stay SALib's own, for a smooth output and
    for a 0/1 claim indicator."""
    from SALib.analyze import sobol as sobol_analyze
    from SALib.sample import sobol as sobol_sample

    prob = {"num_vars": d, "names": [f"x{i}" for i in range(d)], "bounds": [[-np.pi, np.pi]] * d}
    X = sobol_sample.sample(prob, 512, calc_second_order=False, seed=3)
    smooth = sa.ishigami(X[:, :3]) + 0.1 * X[:, -1]
    for Y in (smooth, (smooth > 3.0).astype(float)):
        ref = sobol_analyze.analyze(prob, Y, calc_second_order=False, num_resamples=50,
                                    conf_level=0.9, seed=11)
        got = sa.saltelli_indices(prob, Y, num_resamples=50, conf_level=0.9, seed=11)
        for k in ("S1", "S1_conf", "ST", "ST_conf"):
            np.testing.assert_array_equal(got[k], ref[k])
        assert np.any(got["ST_conf"] > 0)


@pytest.mark.parametrize(("d", "n_base"), [(1, 8), (3, 64), (19, 256)])
def test_saltelli_design_is_salib_s_bit_for_bit(d, n_base):
    """saltelli_sample lays out SALib's Saltelli design without its row loop: same rows in
    the same order, on bounds other than the unit interval too."""
    from SALib.sample import sobol as sobol_sample

    prob = {"num_vars": d, "names": [f"x{i}" for i in range(d)],
            "bounds": [[-1.0 - i, 2.0 + 0.5 * i] for i in range(d)]}
    ref = sobol_sample.sample(prob, n_base, calc_second_order=False, seed=5)
    got = sa.saltelli_sample(prob, n_base, seed=5)
    assert got.shape == (n_base * (d + 2), d)
    np.testing.assert_array_equal(got, ref)


def test_sobol_on_model_finds_inert_input(specs):
    """mu enters only through pedal_load='propulsive'; with it fixed tangential, ST(mu) ~ 0."""
    res = sa.sobol(specs, small_conditions(), model="consistent", n_base=64, seed=2,
                   fixed={"foot_reference": "vertical", "pedal_load": "tangential"},
                   outputs=("knee_mean_abs_Nm_ref",), num_resamples=50)
    t = res.table.set_index("input")
    assert res.n_runs == 64 * (len(t) + 2)
    assert (t["n_nan"] == 0).all()
    assert abs(t.loc["mu", "ST"]) < 1e-12  # exactly no effect
    assert t.loc["F_R", "ST"] > 0.5  # the pedal force drives the knee moment


def test_sobol_model_runs_do_not_depend_on_worker_processes(specs):
    """Design rows are independent: two worker processes give the same outputs bit for bit."""
    model = "consistent"
    s = sa.fix_inputs(uq.model_inputs(specs, model), {"foot_reference": "vertical"})
    _, _, x = sa.design(s, 16, seed=3)
    one = sa.evaluate(s, x, small_conditions(), model=model, batch=64, jobs=1)
    two = sa.evaluate(s, x, small_conditions(), model=model, batch=64, jobs=2)
    assert one.shape == (len(x["H"]), len(sa.OUTPUTS))
    np.testing.assert_array_equal(one, two)


def test_sobol_table_does_not_depend_on_worker_processes(specs):
    kw = dict(model="consistent", n_base=16, seed=4, fixed={"foot_reference": "vertical"},
              num_resamples=20, outputs=("knee_mean_abs_Nm_ref", "hip_mean_abs_Nm_ref"))
    one = sa.sobol(specs, small_conditions(), jobs=1, **kw).table
    two = sa.sobol(specs, small_conditions(), jobs=2, **kw).table
    pd.testing.assert_frame_equal(one, two, check_exact=True)


def test_inputs_are_sourced_and_contain_table_4_1(specs):
    by = {s.name: s for s in specs}
    assert all(s.source.strip() for s in specs)
    for name, value in (("H", 1.78), ("M_R", 75.0), ("l_x", 0.212), ("F_R", 500.0)):
        lo, hi = by[name].parameters
        assert lo <= value <= hi, name
    subj = io.read_csv("subject_responses.csv")
    assert by["H"].parameters == (subj.height_m.min(), subj.height_m.max())
    assert by["M_R"].parameters == (subj.weight_kg.min(), subj.weight_kg.max())
    t = io.read_csv("anthropometry.csv").set_index(["table", "segment"])
    cols = {"mass": "mass_fraction", "com": "com_fraction_from_proximal",
            "gyration": "radius_of_gyration_fraction"}
    for kind, col in cols.items():
        for seg in ("foot", "shank", "thigh"):
            v = sorted(t.xs(seg, level="segment")[col])
            assert by[f"{kind}_fraction_{seg}"].parameters == tuple(v)


@pytest.mark.skipif(not KAUTZ.exists(), reason="shared Kautz (1991) mirror not present")
def test_pedal_force_range_is_kautz_peak_range(specs):
    a = np.loadtxt(KAUTZ / "Kautz1991a.csv", delimiter=",")[:, 1:]
    b = np.loadtxt(KAUTZ / "Kautz1991b.csv", delimiter=",")[:, 1:]
    peak = np.hypot(a, b).max(axis=1)
    lo, hi = {s.name: s for s in specs}["F_R"].parameters
    assert (lo, hi) == (round(peak.min(), 1), round(peak.max(), 1))


def test_distribution_summary_counts_nan(specs):
    arr = uq.run(specs, small_conditions(), CLAIMS, model="consistent", seed=3, start=0, stop=200)
    d = uq.summarise_distributions(arr, model="consistent").set_index("output")
    assert (d["n_finite"] + d["n_nan"] == 200).all()
    assert isinstance(d, pd.DataFrame)


# ------------------------------------------------------------------ sampling rule
def test_admissible_excludes_the_choices_that_cannot_close(specs):
    """Consistent: the horizontal foot does not reach 75 % under any saddle reading (at most
    72.06 %, with hip_to_pedal), so half of the equal-weight option grid (every combination
    with it) is left out; printed: eq. 3.39 reaches at most 71.37 %, again half."""
    for model, option, dropped in (("consistent", "foot_reference", "horizontal"),
                                   ("printed", "quadratic_constant", "eq3.39")):
        a = uq.admissible(specs, model)
        t = a.table.set_index(["option", "choice"])
        n_grid = int(np.prod([len(s.parameters) for s in uq.model_inputs(specs, model)
                              if s.name in uq.MODEL_OPTIONS[model]]))
        assert t["n_combinations"].iloc[0] == n_grid
        assert not t.loc[(option, dropped), "kept"]
        assert t.loc[(option, dropped), "highest_closing_pct"] < 75
        assert a.share_excluded == pytest.approx(0.5, abs=1e-12)
        assert t["n_excluded"].iloc[0] == n_grid // 2
        cut = {s.name: s for s in a.specs}
        assert dropped not in cut[option].parameters
        # every kept combination reaches the heights; its top is capped at 100 %
        assert all(75 <= v <= 100 for v in a.top_pct.values())


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_reach_does_not_depend_on_the_reach_free_options(model):
    """admissible computes one reach per choice of the other options: every combination's
    reachable heights must equal those with the REACH_FREE_OPTIONS at the model's default."""
    from itertools import product

    from cyclimb.model.params import OPTION_CHOICES
    from cyclimb.model.solver import reachable_saddle

    default = Options().resolve(model)
    free = {o: getattr(default, o) for o in uq.REACH_FREE_OPTIONS}
    names = list(uq.MODEL_OPTIONS[model])  # the printed model fixes the reach-free ones
    seen = 0
    for combo in product(*(OPTION_CHOICES[o] for o in names)):
        try:
            opts = Options(**dict(zip(names, combo, strict=True))).resolve(model)
        except ValueError:  # an option the printed model fixes
            continue
        got = reachable_saddle(model, opts).intervals
        assert got == reachable_saddle(model, replace(opts, **free)).intervals, opts
        seen += 1
    assert seen >= (48 if model == "consistent" else 6)


def test_admissible_refuses_a_rule_that_excludes_everything(specs):
    with pytest.raises(ValueError, match="no option combination"):
        uq.admissible(specs, "consistent", heights=(5.0, 150.0))


def test_cadence_heights_stay_where_the_combination_closes(specs):
    a = uq.admissible(specs, "consistent")
    U = uq.unit_samples(len(a.specs), 0, 500, seed=9)
    x = uq.from_unit(a.specs, U)
    h = uq.cadence_heights(a.specs, U, x, a.top_pct, "consistent")
    names = [o for o in uq.MODEL_OPTIONS["consistent"] if o in x]
    top = np.array([a.top_pct[tuple(int(x[o][i]) for o in names)] for i in range(500)])
    assert np.all(h >= 72) and np.all(h <= top + 1e-12)
    # the vertical saddle reading closes up to 82.89 %: its samples stay below
    vert = x["saddle_definition"] == list(
        {s.name: s for s in a.specs}["saddle_definition"].parameters).index("vertical")
    assert vert.any() and h[vert].max() <= 82.9


def test_sampling_rule_leaves_few_samples_undefined(specs):
    arr = uq.run(specs, small_conditions(), CLAIMS, model="consistent", seed=3, start=0,
                 stop=200)
    # without the rule about 69 % were undefined; only sampled riders larger or smaller than
    # the Table 4.1 rider can still fail to close near the top height
    assert 1 - arr["reachable_cad"].mean() < 0.1
    assert arr["reachable_ref"].all()


def test_signed_gap_and_indicator_at_claim(specs):
    """The signed gap at the claimed 50 rpm equals a direct solve's knee - ankle average,
    and the indicator is 1 exactly when the crossing lies within the tolerance."""
    s = uq.model_inputs(specs, "consistent")
    x = thesis_point("consistent", s)
    out = uq.outcomes(s, x, small_conditions(step=1), model="consistent")
    r = solve(50.0, 0.0, 75.0, 0.0, model="consistent")
    gap = r.mean_abs("knee") - r.mean_abs("ankle")
    np.testing.assert_allclose(out["knee_minus_ankle_at_claim_Nm_ref"], gap, atol=1e-9)
    kx = out["knee_crossing_rpm_ref"][0]
    expect = float(np.isfinite(kx) and abs(kx - 50) <= 5)
    assert out["knee_crosses_near_claim_ref"][0] == expect


def test_range_kind_is_required_and_checked(tmp_path, monkeypatch, specs):
    kinds = {s.name: s.range_kind for s in specs}
    assert set(kinds.values()) == {"cited", "chosen"}
    assert kinds["l_x"] == kinds["mu"] == "chosen" and kinds["F_R"] == "cited"
    t = io.read_csv("uncertainty_inputs.csv")
    t.loc[0, "range_kind"] = "guessed"
    monkeypatch.setattr(uq.io, "read_csv", lambda name: t)
    with pytest.raises(ValueError, match="range_kind"):
        uq.read_inputs()


def test_sobol_of_a_constant_indicator_is_zero_and_says_so(specs):
    res = sa.sobol(specs, small_conditions(), model="consistent", n_base=16, seed=5,
                   outputs=("knee_crosses_near_claim_ref", "knee_minus_ankle_at_claim_Nm_ref"),
                   num_resamples=20)
    t = res.table.set_index("output")
    ind = t.loc["knee_crosses_near_claim_ref"]
    assert ind["constant"].all() == (ind["ST"] == 0).all()
    assert not t.loc["knee_minus_ankle_at_claim_Nm_ref", "constant"].any()
