"""The explorer page's data, without a browser: the joint positions it draws keep the
segment lengths of the linkage, and the page carries the sweep tables unchanged.

(The page in a real browser: test_explorer_browser.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from cyclimb.model import geometry
from cyclimb.model.params import Options, thesis_bike, thesis_rider
from cyclimb.report import interactive
from cyclimb.studies import sweeps
from cyclimb.studies.poses import POINT_NAMES, poses

POINTS = tuple(POINT_NAMES.values())


def small_tables(models=("consistent", "printed"), saddle=(75, 100, 101), rpm=(50, 64),
                 accel=(0, 3)):
    """Profiles, averages and poses of a small grid, from the pipeline's own functions."""
    prof, avg, pose = {}, {}, {}
    for m in models:
        df = sweeps.sweep(m, rpm=rpm, accel=accel, saddle_pct=saddle, substitute=True)
        prof[m], avg[m], pose[m] = df, sweeps.averages(df), poses(m, saddle)
    return prof, avg, pose


@pytest.mark.parametrize("model", ["consistent", "printed"])
def test_poses_keep_the_segment_lengths(model):
    """Crank, shank and thigh keep their lengths (eq. 3.17) at every angle that closes."""
    opts = Options().resolve(model)
    seg = geometry(thesis_rider(), thesis_bike(), opts)
    df = poses(model, [72, 85, 100])
    assert df["closes"].any()
    ok = df[df["closes"]]
    pt = {p: ok[[f"{p}_x_m", f"{p}_y_m"]].to_numpy() for p in POINTS}
    length = lambda a, b: np.hypot(*(pt[a] - pt[b]).T)  # noqa: E731
    np.testing.assert_allclose(length("pedal", "crank"), thesis_bike().l_c, rtol=1e-12)
    np.testing.assert_allclose(length("knee", "ankle"), float(seg.l_s), rtol=1e-9)
    np.testing.assert_allclose(length("hip", "knee"), float(seg.l_t), rtol=1e-9)
    np.testing.assert_allclose(length("ankle", "pedal"), float(seg.l_f), rtol=1e-9)
    # the hip does not move over a revolution
    for _, rows in ok.groupby("saddle_pct"):
        assert np.ptp(rows["hip_x_m"]) < 1e-12 and np.ptp(rows["hip_y_m"]) < 1e-12


def test_poses_use_the_sweeps_substitution():
    """100 % is drawn where the sweep computes it (99.4 % under the consistent default);
    a height that stays unreachable keeps NaN where the loop cannot close."""
    df = poses("consistent", [100, 101])
    sw = sweeps.substitutes("consistent", [100, 101])
    drawn = df.groupby("saddle_pct")["saddle_computed_pct"].first()
    assert drawn[100.0] == pytest.approx(sw[0]) and drawn[100.0] < 100
    assert np.isnan(sw[1]) and drawn[101.0] == 101.0
    assert not df.loc[df["saddle_pct"] == 101, "closes"].all()
    bad = df[~df["closes"]]
    assert bad[[f"{p}_x_m" for p in POINTS]].isna().all().all()


def test_page_data_is_the_tables_unchanged():
    prof, avg, pose = small_tables()
    data = interactive.page_data(prof, avg, pose)
    g = data["grid"]
    assert g["rpm"] == [50.0, 64.0] and g["saddle"] == [75.0, 100.0, 101.0]
    n, na, ns = len(g["angles"]), len(g["accel"]), len(g["saddle"])
    for m in prof:
        for ir, r in enumerate(g["rpm"]):
            for ia, a in enumerate(g["accel"]):
                for is_, s in enumerate(g["saddle"]):
                    p0 = ((ir * na + ia) * ns + is_) * n
                    rows = prof[m][(prof[m]["cadence_rpm"] == r) & (prof[m]["accel_m_s2"] == a)
                                   & (prof[m]["saddle_pct"] == s)].sort_values("crank_angle_deg")
                    for c in interactive.moment_columns():
                        np.testing.assert_array_equal(data["profiles"][m][c][p0:p0 + n],
                                                      rows[c].to_numpy())
    status = dict(zip(g["saddle"], data["status"]["consistent"], strict=True))
    assert status[75.0] == ""
    assert "drawn at 99.4 %, the nearest the linkage reaches to 100 %" in status[100.0]
    assert "101 % is not reachable" in status[101.0]


def test_page_data_refuses_a_grid_with_a_hole():
    prof, avg, pose = small_tables(models=("consistent",))
    holed = {"consistent": prof["consistent"].iloc[1:]}
    with pytest.raises(ValueError, match="consistent profiles: expected one row for each"):
        interactive.page_data(holed, avg, pose)


def test_page_data_refuses_models_on_different_grids():
    a = small_tables(models=("consistent",))
    b = small_tables(models=("printed",), rpm=(50, 80))
    merged = [{**x, **y} for x, y in zip(a, b, strict=True)]
    with pytest.raises(ValueError, match="printed: the tables' grid differs"):
        interactive.page_data(*merged)


def test_status_text_says_nothing_when_drawn_as_asked():
    assert interactive.status_text("printed", 75, 75, True) == ""
    text = interactive.status_text("printed", 110, 110, False, "21.78-103.14 %")
    assert text.startswith("Printed model: 110 % is not reachable") and "21.78-103.14 %" in text


def test_page_is_offline_and_byte_stable(tmp_path):
    prof, avg, pose = small_tables()
    data = interactive.page_data(prof, avg, pose)
    pages = []
    for k in range(2):
        layout = interactive.explorer_document(data, claimed={"knee": 50, "hip": 64})
        pages.append(interactive.write_page(layout, tmp_path / f"p{k}.html").read_bytes())
    assert pages[0] == pages[1]
    text = pages[0].decode()
    assert "<script src=" not in text and "cdn.bokeh.org" not in text.split("</head>")[0]
