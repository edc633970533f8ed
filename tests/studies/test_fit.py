"""cyclimb fit end to end: riders, JSON keys, unreachable recommendations, bad riders."""

import json

import numpy as np
import pytest

from cyclimb.app import fit_command
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.studies import fit


def run(capsys, *argv):
    code = fit_command.main_fit(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize("height,mass", [(1.78, 75), (1.60, 55), (1.95, 95)])
def test_text_report_for_several_riders(capsys, height, mass):
    code, out, err = run(capsys, "--height", str(height), "--mass", str(mass),
                         "--use", "recreation", "--all-readings")
    assert code == 0 and err == ""
    assert "not medical advice" in out
    assert "Use: recreation" in out and "Holmes" in out and "Bini" in out
    # the inseam rules are named but need --inseam
    assert "needs --inseam" in out
    # the consistent model reaches about 1-83 % whatever the height (the geometry scales with H
    # except l_c and l_x, so the edge moves by a few %: allow 70-95 %)
    first = [line for line in out.splitlines()
             if line.split()[:3] == ["consistent", "vertical", "vertical"]][0]
    hi = float(first.split("-")[-1].rstrip(" %"))
    assert 70 < hi < 95


def test_thesis_rider_competition_top_unreachable_under_consistent(capsys):
    code, out, _ = run(capsys, "--height", "1.78", "--mass", "75", "--use", "competition",
                       "--format", "json")
    assert code == 0
    res = json.loads(out)
    use = res["uses"][0]
    assert use["thesis"]["saddle_pct"] == [90.0, 100.0]
    assert use["thesis"]["cadence_stated"] is False  # the thesis gives no competition speed
    cons = {m["saddle_pct"]: m for m in use["moments"] if m["model"] == "consistent"}
    # default hip_to_pedal reading closes 23.71-99.46 %: 90 % has moments, 100 % none
    assert cons[90.0]["reachable"] and cons[90.0]["knee_mean_abs_Nm"] > 0
    assert not cons[100.0]["reachable"] and cons[100.0]["knee_mean_abs_Nm"] is None
    printed = [m for m in use["moments"] if m["model"] == "printed"]
    assert all(m["reachable"] for m in printed)  # printed reaches 21.78-103.14 %
    rows = [r for r in use["recommended_reachable"] if r["model"] == "consistent"]
    assert rows and not any(r["recommended_reachable"] for r in rows)


def test_json_keys_and_inseam_rules(capsys):
    code, out, _ = run(capsys, "--height", "1.78", "--mass", "75", "--inseam", "0.84",
                       "--format", "json")
    assert code == 0
    res = json.loads(out)
    assert set(res) == {"rider", "disclaimer", "warnings", "summary", "reach", "uses"}
    assert res["warnings"] == []  # 0.84 m is plausible for 1.78 m
    assert [u["use"] for u in res["uses"]] == list(fit.USES)
    u = res["uses"][0]
    assert set(u) == {"use", "thesis", "recommended_reachable", "moments",
                      "knee_flexion_at_thesis_heights", "rules"}
    assert set(u["moments"][0]) == {"model", "saddle_pct", "reachable", "ankle_mean_abs_Nm",
                                    "knee_mean_abs_Nm", "hip_mean_abs_Nm"}
    lemond = [r for r in u["rules"] if r["rule_id"] == "inseam_lemond1987"
              and r["saddle_definition"] == "hypotenuse"][0]
    # 0.883 x 0.84 m along the seat tube over L = 0.644 x 1.78 m (eq. 3.116)
    assert lemond["saddle_pct"][0] == pytest.approx(100 * 0.883 * 0.84 / (0.644 * 1.78), abs=0.01)
    assert u["thesis"]["cadence_rpm"] == 64.0 and res["uses"][1]["thesis"]["cadence_rpm"] == 50.0


def test_knee_flexion_decreases_with_saddle_height_and_ignores_branch():
    rider, bike = thesis_rider(), thesis_bike()
    pct = np.array([60.0, 70.0, 80.0])
    plus = fit.knee_flexion_bdc(pct, opts=Options().resolve("consistent"), rider=rider,
                                bike=bike)
    minus = fit.knee_flexion_bdc(pct, opts=Options(knee_branch="minus").resolve("consistent"),
                                 rider=rider, bike=bike)
    assert np.all(np.diff(plus) < 0)  # a higher hip straightens the leg
    np.testing.assert_allclose(plus, minus, atol=1e-9)  # mirror image about hip-ankle line



def test_knee_straightens_at_the_reach_edge_and_cannot_close_beyond():
    # the leg is straight (flexion 0) where the hip-ankle distance reaches l_s + l_t: on the
    # 0.01 % scan the highest height that closes at BDC is within a few degrees of straight
    # (flexion ~ sqrt of the distance left, about 1.6 deg 0.01 % below the edge), and every
    # height above it cannot close (NaN), up to 200 %
    rider, bike = thesis_rider(), thesis_bike()
    flex = fit.knee_flexion_bdc(fit.SCAN_PCT, opts=Options().resolve("consistent"), rider=rider,
                                bike=bike)
    edge = np.flatnonzero(np.isfinite(flex))[-1]
    assert 0.0 < flex[edge] < 3.0
    assert np.all(np.diff(flex[edge - 50:edge + 1]) < 0)  # straightening towards the edge
    assert np.isnan(flex[edge + 1:]).all() and fit.SCAN_PCT[-1] == pytest.approx(200.0)
    assert np.isnan(fit.knee_flexion_bdc(200.0, opts=Options().resolve("consistent"),
                                         rider=rider, bike=bike))


@pytest.mark.parametrize("argv,option", [
    (["--height", "2.5", "--mass", "75"], "--height"),
    (["--height", "1.1", "--mass", "75"], "--height"),
    (["--height", "1.78", "--mass", "5"], "--mass"),
    (["--height", "1.78", "--mass", "75", "--inseam", "1.15"], "--inseam"),
    (["--height", "1.78", "--mass", "75", "--inseam", "-0.5"], "--inseam"),
])
def test_bad_riders_rejected(capsys, argv, option):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert option in err and "range" in err or "longer than the leg" in err


def test_plot_written_atomically(tmp_path, capsys):
    target = tmp_path / "fit.png"
    code, _, _ = run(capsys, "--height", "1.78", "--mass", "75", "--use", "recreation",
                     "--plot", str(target))
    assert code == 0 and target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["fit.png"]


def test_fit_uses_the_hip_to_pedal_reading_by_default(capsys):
    code, out, _ = run(capsys, "--height", "1.78", "--mass", "75", "--use", "competition",
                       "--format", "json")
    use = json.loads(out)["uses"][0]
    holmes = [r for r in use["rules"] if r["rule_id"] == "knee_flexion_holmes1994"
              and r["model"] == "consistent" and r["saddle_definition"] == "hip_to_pedal"
              and r["foot_reference"] == "vertical"][0]
    # 25-35 deg at BDC falls near 96-98 % of L, inside the thesis's 90-100 % for competition
    lo, hi = holmes["saddle_pct"]
    assert 95.5 < lo < hi < 98.0 and holmes["verdict"] == "agrees with the thesis range"


# --- the millimetre summary, checked against the geometry rebuilt by trigonometry ---------

H, M, INSEAM = 1.80, 80.0, 0.84
L_C, L_X = 0.17, 0.212  # crank length and horizontal hip offset [m], Table 4.1 rows 3-4
L_T, L_S, L_F = 0.245 * H, 0.246 * H, 0.153 * H  # eqs 3.113-3.115 (Drillis & Contini)
LEG = L_T + L_S + L_F  # eq. 3.117


@pytest.fixture(scope="module")
def result():
    return fit.analyse(H, M, inseam=INSEAM)


def _model(result, name):
    return next(m for m in result["summary"]["models"] if m["model"] == name)


def _hip(d_mm):
    """The hip on the seat tube at d [mm] from the crank axis, l_x ahead of it."""
    d = d_mm / 1000.0
    return np.array([L_X, np.sqrt(d**2 - L_X**2)])


def test_default_readings_are_the_models_defaults(result):
    cons, printed = _model(result, "consistent"), _model(result, "printed")
    assert (cons["saddle_definition"], cons["foot_reference"]) == ("hip_to_pedal", "vertical")
    assert (printed["saddle_definition"], printed["foot_reference"]) == ("vertical",
                                                                          "horizontal")


@pytest.mark.parametrize("name", ["consistent", "printed"])
def test_thesis_heights_in_mm_rebuild_the_saddle_height(result, name):
    m = _model(result, name)
    pedal_bdc = np.array([0.0, -L_C])  # crank at 6 o'clock
    for t in m["thesis"]:
        for pct, mm in zip(t["saddle_pct"], t["saddle_mm"], strict=True):
            hip = _hip(mm)
            if m["saddle_definition"] == "hip_to_pedal":  # section 3.1.7: hip to pedal
                measured = np.linalg.norm(hip - pedal_bdc)
            else:  # Table 4.1: vertical hip to crank axis
                measured = hip[1]
            # mm are rounded to 0.1 mm: 1e-4 m of 1.16 m is < 0.01 % of L
            assert 100 * measured / LEG == pytest.approx(pct, abs=0.01)
    # millimetres grow with the percentage, and the two readings place the hip differently
    rec = m["thesis"][0]["saddle_mm"]
    assert rec[0] < rec[1]


@pytest.mark.parametrize("name,ankle", [
    ("consistent", np.array([0.0, -L_C + L_F])),  # foot upright on the pedal (Fig 3.8)
    ("printed", np.array([L_F, -L_C])),           # foot horizontal (eq. 3.17)
])
def test_knee_flexion_mm_rebuilds_the_flexion_by_law_of_cosines(result, name, ankle):
    m = _model(result, name)
    for k in m["knee_flexion"]:
        flex_lo, flex_hi = k["knee_flexion_deg"]
        mm_lo, mm_hi = k["saddle_mm"]
        flexion = []
        for mm in (mm_lo, mm_hi):
            r = np.linalg.norm(_hip(mm) - ankle)  # hip to ankle with the crank at BDC
            included = np.degrees(np.arccos((L_T**2 + L_S**2 - r**2) / (2 * L_T * L_S)))
            flexion.append(180.0 - included)
        # the lower saddle bends the knee more; 0.01 % of L steps are about 0.1 deg
        assert flexion[0] == pytest.approx(flex_hi, abs=0.2)
        assert flexion[1] == pytest.approx(flex_lo, abs=0.2)


def test_inseam_rules_in_mm(result):
    rows = {r["rule_id"]: r["bb_to_saddle_mm"] for r in result["summary"]["inseam_rules"]}
    assert rows["inseam_lemond1987"] == pytest.approx(883 * INSEAM, abs=0.05)
    # 1.09 x inseam is saddle top to the pedal spindle with the crank along the seat tube
    assert rows["inseam_hamley_thomas1967"] + 1000 * L_C == pytest.approx(1090 * INSEAM,
                                                                          abs=0.05)


def test_text_opens_with_millimetres(capsys):
    code, out, err = run(capsys, "--height", "1.80", "--mass", "80", "--inseam", "0.84")
    assert code == 0 and err == ""
    lines = out.splitlines()
    first_number = next(i for i, line in enumerate(lines)
                        if any(c.isdigit() for c in line) and ("mm" in line or "%" in line)
                        and i > 2)
    assert "mm" in lines[first_number]
    assert "LeMond (0.883 x inseam, bottom-bracket centre to saddle top): 742 mm" in out
    assert "Hamley & Thomas" in out and "746 mm" in out
    assert len(lines) < 60  # one screen
    assert "--all-readings" in out and "saddle_def" not in out


def test_no_moments_where_the_leg_cannot_reach(capsys):
    code, out, _ = run(capsys, "--height", "1.78", "--mass", "75", "--use", "competition",
                       "--all-readings")
    assert code == 0
    assert "NOT REACHABLE" not in out
    cons = [line for line in out.splitlines()
            if line.strip().startswith("consistent") and "(" in line and "mm)" in line]
    at_100 = [line for line in cons if line.split()[1] == "100"]
    at_90 = [line for line in cons if line.split()[1] == "90"]
    assert at_100 and all("not computed" in line for line in at_100)
    assert at_90 and all("knee" in line for line in at_90)
    # the matrix names the unreachable height, not the whole range
    flat = " ".join(out.split())  # long lines are wrapped
    cannot = flat.split("cannot reach the pedal all round under: ")[1].split("(no moments")[0]
    assert "hip_to_pedal/vertical at 100 %" in cannot
    assert "hip_to_pedal/vertical at 90 %" not in cannot


@pytest.mark.parametrize("height,inseam,warns", [(1.95, 0.5, True), (1.80, 0.84, False),
                                                 (1.60, 0.75, False), (1.60, 0.95, True)])
def test_implausible_inseam_warns_naming_the_source(capsys, height, inseam, warns):
    code, out, err = run(capsys, "--height", str(height), "--mass", "70", "--inseam",
                         str(inseam), "--use", "recreation")
    assert code == 0
    assert ("implausible" in err) == warns
    if warns:
        assert "Drillis & Contini" in err and "15 %" in err
        lo, hi = 0.85 * 0.491 * height, 1.15 * 0.491 * height
        assert f"{lo:.2f}-{hi:.2f} m" in err


def test_plot_uses_the_style_and_its_legend_is_outside(result):
    import matplotlib.pyplot as plt

    from cyclimb.figures.fit import draw_fit_summary
    from cyclimb.figures.style import figure_problems

    fig = draw_fit_summary(result)
    try:
        assert figure_problems(fig) == []
        fig.canvas.draw()
        ax = fig.axes[0]
        renderer = fig.canvas.get_renderer()
        legend = ax.get_legend().get_window_extent(renderer)
        assert legend.x0 >= ax.get_window_extent(renderer).x1  # beside the axes, not on them
        bars = [p.get_bbox() for p in ax.patches]
        for i, a in enumerate(bars):  # one row per bar: no two bars share a row
            for b in bars[i + 1:]:
                overlap_y = min(a.y1, b.y1) - max(a.y0, b.y0)
                overlap_x = min(a.x1, b.x1) - max(a.x0, b.x0)
                assert overlap_y <= 1e-9 or overlap_x <= 1e-9
        marks = [tuple(line.get_xydata()[0]) for line in ax.lines]
        assert len({y for _, y in marks}) == len(marks)  # inseam rules on their own rows
    finally:
        plt.close(fig)
