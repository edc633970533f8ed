"""The explorer page in a real browser: headless Chromium, opened from file://, no server.

On the report the pipeline built (skipped when there is none): the page Explore the model
shows the explorer in an iframe; each control is moved and the plotted data read back
from the page's data sources must equal the sweep tables at those conditions
(``results/sweeps/<model>/profiles.csv``, ``averages.csv``, ``results/explore/<model>/
poses.csv``); the substituted height is labelled; no request leaves the file system
(Chrome's performance log). On a page built from a small grid with a height the
consistent model cannot reach: that height shows its message and no curve.

The time from a slider move to the next painted frame is logged (``redraw ... ms``), not
asserted. Skips, saying why, without Debian's chromium and chromium-driver.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pandas as pd
import pytest

from cyclimb.io.files import REPO_DIR
from tests.browser import chrome

# Each module starts headless Chromium and builds a report to open in it (10-25 CPU-s):
# CI runs it, make test does not.
pytestmark = [pytest.mark.browser, pytest.mark.slow]

SHOTS = REPO_DIR / "results" / "report"
MODELS = ("consistent", "printed")


@pytest.fixture(scope="module")
def driver(tmp_path_factory):
    drv = chrome(tmp_path_factory.mktemp("chromium-profile"), window="1400,1600",
                 logging=("browser", "performance"))
    drv.set_script_timeout(30)
    yield drv
    drv.quit()


READY_JS = "return typeof Bokeh !== 'undefined' && Bokeh.documents.length > 0;"
MOVE_JS = """
const [name, attr, value, done] = arguments;
const w = Bokeh.documents[0].get_model_by_name(name);
if (w[attr] === value) { done({ms: null, updated: 0, unchanged: true}); return; }
const before = window.cyclimbExplorerUpdated || 0;
const t0 = performance.now();
w[attr] = value;
const count = () => (window.cyclimbExplorerUpdated || 0) - before;
// the callback runs asynchronously; then the next two frames include the repaint
const wait = () => count() > 0 || performance.now() - t0 > 5000 ?
    requestAnimationFrame(() => requestAnimationFrame(() => done(
        {ms: performance.now() - t0, updated: count()}))) : setTimeout(wait, 0);
wait();
"""
READ_JS = """
const doc = Bokeh.documents[0], out = {};
for (const name of arguments[0]) {
  const d = doc.get_model_by_name(name).data, cols = {};
  for (const k of Object.keys(d)) cols[k] = Array.from(d[k], v => Number.isFinite(v) ? v : null);
  out[name] = cols;
}
out.status = doc.get_model_by_name('status').text;
return JSON.stringify(out);
"""


def wait_ready(driver):
    from selenium.webdriver.support.ui import WebDriverWait

    WebDriverWait(driver, 30).until(lambda d: d.execute_script(READY_JS))


def move(driver, name, value, attr="value") -> float | None:
    """Set a control as a reader would; the time to the next painted frame [ms], or None
    if it already had that value."""
    got = driver.execute_async_script(MOVE_JS, name, attr, value)
    if got.get("unchanged"):
        return None
    assert got["updated"] >= 1, f"moving {name} to {value} did not redraw"
    return got["ms"]


def read(driver) -> dict:
    names = [f"{k}_{m}" for k in ("cycle", "averages") for m in MODELS] + ["linkage"]
    out = json.loads(driver.execute_script(READ_JS, names))
    return {k: {c: np.array([np.nan if v is None else v for v in vs]) for c, vs in d.items()}
            if isinstance(d, dict) else d for k, d in out.items()}


def grid_of(profiles: pd.DataFrame) -> dict[str, list[float]]:
    return {k: sorted(profiles[c].unique()) for k, c in
            (("rpm", "cadence_rpm"), ("accel", "accel_m_s2"), ("saddle", "saddle_pct"))}


NETWORK = ("http:", "https:", "ws:", "wss:", "ftp:")


def requests(driver) -> list[str]:
    """Every URL the browser requested since the last call (Chrome's performance log)."""
    urls = []
    for entry in driver.get_log("performance"):
        msg = json.loads(entry["message"])["message"]
        if msg["method"] == "Network.requestWillBeSent":
            urls.append(msg["params"]["request"]["url"])
    return urls


def check_against_tables(page, tables, rpm, accel, saddle, angle, model):
    for m in MODELS:
        prof = tables["profiles"][m]
        rows = prof[np.isclose(prof["cadence_rpm"], rpm) & np.isclose(prof["accel_m_s2"], accel)
                    & np.isclose(prof["saddle_pct"], saddle)
                    & np.isclose(prof["friction_coeff"], prof["friction_coeff"].min())]
        rows = rows.sort_values("crank_angle_deg")
        assert len(rows) == len(page[f"cycle_{m}"]["crank_angle_deg"])
        for col in page[f"cycle_{m}"]:
            np.testing.assert_array_equal(page[f"cycle_{m}"][col], rows[col].to_numpy(),
                                          err_msg=f"{m} {col} at {rpm} rpm, {accel} m/s^2, "
                                                  f"{saddle} %")
        avg = tables["averages"][m]
        rows = avg[np.isclose(avg["accel_m_s2"], accel) & np.isclose(avg["saddle_pct"], saddle)
                   & np.isclose(avg["friction_coeff"], avg["friction_coeff"].min())]
        rows = rows.sort_values("cadence_rpm")
        for col in page[f"averages_{m}"]:
            np.testing.assert_array_equal(page[f"averages_{m}"][col], rows[col].to_numpy())
    pose = tables["poses"][model]
    row = pose[np.isclose(pose["saddle_pct"], saddle) & np.isclose(pose["crank_angle_deg"], angle)]
    assert len(row) == 1
    for k, p in enumerate(("crank", "pedal", "ankle", "knee", "hip")):
        assert page["linkage"]["x"][k] == pytest.approx(row[f"{p}_x_m"].iloc[0], nan_ok=True)
        assert page["linkage"]["y"][k] == pytest.approx(row[f"{p}_y_m"].iloc[0], nan_ok=True)


def test_built_report_explorer_moves_with_the_tables(driver, capsys, reduced_build):
    """The explorer page of the session's reduced pipeline build (config/ci.yaml) shows
    that build's tables."""
    html = reduced_build / "report" / "_build" / "html"
    page = html / "explorer.html"
    tables = {
        "profiles": {m: pd.read_csv(reduced_build / f"results/sweeps/{m}/profiles.csv")
                     for m in MODELS},
        "averages": {m: pd.read_csv(reduced_build / f"results/sweeps/{m}/averages.csv")
                     for m in MODELS},
        "poses": {m: pd.read_csv(reduced_build / f"results/explore/{m}/poses.csv")
                  for m in MODELS},
    }
    from selenium.webdriver.common.by import By

    driver.get_log("performance")  # drop what came before
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": 1400, "height": 1000, "deviceScaleFactor": 1,
                            "mobile": False})
    driver.get(page.as_uri())
    frame = driver.find_element(By.CSS_SELECTOR, "article iframe")
    driver.execute_script("arguments[0].scrollIntoView()", frame)
    SHOTS.mkdir(parents=True, exist_ok=True)
    driver.save_screenshot(str(SHOTS / "explorer_page.png"))
    driver.switch_to.frame(frame)
    wait_ready(driver)
    grid = grid_of(tables["profiles"]["consistent"])
    order = [t.removesuffix(" model") for t in driver.execute_script(
        "return Bokeh.documents[0].get_model_by_name('model').labels")]  # config models
    assert sorted(order) == sorted(MODELS)
    times = []
    # the model whose parts and linkage the page shows first (config explore, not index 0)
    first = driver.execute_script("return Bokeh.documents[0].get_model_by_name('model').active")
    state = {"rpm": 0, "accel": 0, "saddle": 0, "angle": 0.0, "model": first}
    moves = [("rpm", len(grid["rpm"]) - 1), ("accel", len(grid["accel"]) - 1),
             ("saddle", 2), ("angle", 135.0), ("model", 1 - first), ("rpm", 1),
             ("saddle", len(grid["saddle"]) - 1), ("angle", 300.0), ("model", first)]
    move(driver, "saddle", 0)
    for name, value in [("rpm", 0), ("accel", 0), ("angle", 0.0)]:
        move(driver, name, value)
    for name, value in moves:
        attr = "active" if name == "model" else "value"
        ms = move(driver, name, value, attr)
        assert ms is not None, f"{name} = {value} is not a move"
        times.append(ms)
        state[name] = value
        got = read(driver)
        check_against_tables(got, tables, grid["rpm"][state["rpm"]],
                             grid["accel"][state["accel"]], grid["saddle"][state["saddle"]],
                             state["angle"], order[state["model"]])
    # the highest thesis height: labelled where a model draws it at another height
    computed = tables["profiles"]["consistent"].query(f"saddle_pct == {grid['saddle'][-1]}")
    drawn = float(computed["saddle_computed_pct"].iloc[0])
    if not math.isclose(drawn, grid["saddle"][-1]):
        assert (f"drawn at {drawn:g} %, the nearest the linkage reaches to "
                f"{grid['saddle'][-1]:g} %") in got["status"]
    driver.switch_to.default_content()
    driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    urls = requests(driver)
    assert any(u.endswith("results/explore/explorer.html") for u in urls), urls
    assert [u for u in urls if u.lower().startswith(NETWORK)] == []
    with capsys.disabled():
        print(f"\nexplorer redraw after a control move [ms]: median {np.median(times):.1f}, "
              f"max {np.max(times):.1f} over {len(times)} moves; page "
              f"{(html / '_static/results/explore/explorer.html').stat().st_size / 1e6:.2f} MB")


def test_unreachable_height_shows_its_message(driver, tmp_path):
    """101 % under the consistent default: 100 % takes the nearest reachable height, so
    101 % stays unreachable (cyclimb.studies.sweeps.substitutes)."""
    from cyclimb.report import interactive

    from .test_explorer_page import small_tables

    prof, avg, pose = small_tables()
    data = interactive.page_data(prof, avg, pose, reach_ranges={"consistent": "23.71-99.46 %"})
    out = interactive.write_page(interactive.explorer_document(data), tmp_path / "explorer.html")
    driver.get_log("performance")
    driver.get(out.as_uri())
    wait_ready(driver)
    move(driver, "saddle", data["grid"]["saddle"].index(75.0))
    move(driver, "saddle", data["grid"]["saddle"].index(101.0))
    got = read(driver)
    assert "Consistent model: 101 % is not reachable" in got["status"]
    assert "23.71-99.46 %" in got["status"]
    assert np.isnan(got["cycle_consistent"]["knee_Nm"]).all()
    assert np.isfinite(got["cycle_printed"]["knee_Nm"]).all()  # printed closes to 103 %
    move(driver, "saddle", data["grid"]["saddle"].index(100.0))
    got = read(driver)
    assert "drawn at 99.4 %, the nearest the linkage reaches to 100 %" in got["status"]
    assert np.isfinite(got["cycle_consistent"]["knee_Nm"]).all()
    move(driver, "saddle", data["grid"]["saddle"].index(75.0))
    assert read(driver)["status"] == "<p>Every model is drawn at the chosen conditions.</p>"
    urls = requests(driver)
    assert urls and [u for u in urls if u.lower().startswith(NETWORK)] == []


def test_report_embeds_the_page_and_it_opens_offline(driver, tmp_path):
    """A fixture report (test_report.py) with an explorer page: the page Explore the model
    holds it in an iframe from the book's static files, it draws, and nothing is fetched
    from the network; the link from the first page leads there."""
    from selenium.webdriver.common.by import By

    from cyclimb.report import build as report
    from cyclimb.report import interactive

    from .test_explorer_page import small_tables
    from .test_report import EPOCH, make_fixture

    root = tmp_path / "checkout"
    make_fixture(root)
    data = interactive.page_data(*small_tables())
    interactive.write_page(interactive.explorer_document(data),
                           root / "results/explore/explorer.html")
    os.environ["SOURCE_DATE_EPOCH"] = str(EPOCH)
    try:
        html = report.build(root, pdf=False, strict=True)["html"].parent
    finally:
        os.environ.pop("SOURCE_DATE_EPOCH")
    assert (html / "_static/results/explore/explorer.html").is_file()
    driver.get_log("performance")
    driver.get((html / "index.html").as_uri())
    driver.find_element(By.LINK_TEXT, "Explore any condition.").click()
    assert driver.current_url.split("#")[0].endswith("/explorer.html")
    frame = driver.find_element(By.CSS_SELECTOR, "article iframe")
    driver.switch_to.frame(frame)
    wait_ready(driver)
    move(driver, "rpm", 0)
    assert "Crank speed: 50 rpm" in driver.execute_script(
        "return Bokeh.documents[0].get_model_by_name('rpm').title")
    driver.switch_to.default_content()
    urls = requests(driver)
    assert any(u.endswith("_static/results/explore/explorer.html") for u in urls), urls
    assert [u for u in urls if u.lower().startswith(NETWORK)] == []
