"""The report in a real browser: headless Chromium opens it from file://, no server.

Checks, on every page of the fixture report (see test_report.py): each <img> loaded
(naturalWidth > 0), nothing was fetched from outside the file system, and no console
error; then follows the sidebar link to the claims ledger as a reader would and saves a
screenshot. The first screen of the front page at 1400 x 900 px must show the verdict
sentences and the headline figure (fixture, and the real report when it is built);
screenshots go to ``results/report/``. Skips, saying why, without Debian's chromium and
chromium-driver.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from cyclimb.io.files import REPO_DIR
from tests.browser import chrome

# Each module starts headless Chromium and builds a report to open in it (10-25 CPU-s):
# CI runs it, make test does not.
pytestmark = [pytest.mark.browser, pytest.mark.slow]
SHOTS = REPO_DIR / "results" / "report"

@pytest.fixture(scope="module")
def driver(tmp_path_factory):
    drv = chrome(tmp_path_factory.mktemp("chromium-profile"), window="1280,1600")
    yield drv
    drv.quit()


@pytest.fixture(scope="module")
def html_dir(tmp_path_factory):
    from cyclimb.report import build as report

    from .test_report import EPOCH, make_fixture

    root = tmp_path_factory.mktemp("browser-checkout")
    make_fixture(root)
    os.environ["SOURCE_DATE_EPOCH"] = str(EPOCH)
    try:
        made = report.build(root, pdf=False, strict=True)
    finally:
        os.environ.pop("SOURCE_DATE_EPOCH")
    return made["html"].parent


IMAGES_JS = """return Array.from(document.images).map(
    i => [i.getAttribute('src'), i.complete, i.naturalWidth]);"""
RESOURCES_JS = """return performance.getEntriesByType('resource').map(e => e.name);"""


def test_every_image_loads_from_file_url(driver, html_dir, tmp_path):
    pages = sorted(p for p in html_dir.rglob("*.html") if "_static" not in p.parts)
    n_images = 0
    for page in pages:
        driver.get(page.as_uri())
        driver.execute_script("document.querySelectorAll('img').forEach("
                              "i => i.loading = 'eager'); window.scrollTo(0, 1e6);")
        for src, complete, width in driver.execute_script(IMAGES_JS):
            assert complete and width > 0, f"{page.name}: image {src} did not load"
            n_images += 1
        remote = [u for u in driver.execute_script(RESOURCES_JS)
                  if not u.startswith("file://")]
        assert remote == [], f"{page.name} fetched {remote}"
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        assert errors == [], f"{page.name}: console errors {errors}"
    assert n_images >= 4  # the fixture's four drawn figures at least


def test_reader_follows_the_sidebar_to_the_claims(driver, html_dir, tmp_path):
    from selenium.webdriver.common.by import By

    driver.get((html_dir / "index.html").as_uri())
    title = driver.find_element(By.CSS_SELECTOR, "article h1").text
    assert title.startswith("Does the thesis reproduce")
    link = driver.find_element(By.LINK_TEXT, "Claims ledger")
    link.click()
    assert driver.current_url.endswith("/claims.html")
    body = driver.find_element(By.TAG_NAME, "article").text
    assert "C4.5-02" in body and "partly" in body
    shot = Path(tmp_path) / "claims.png"
    driver.save_screenshot(str(shot))
    assert shot.stat().st_size > 10_000  # a rendered page, not a blank one


FIRST_SCREEN_JS = """
const para = document.querySelector('article p');
const img = document.querySelector('#fig-headline img, [id="fig-headline"] ~ * img');
const box = e => e ? e.getBoundingClientRect() : null;
return {para: para ? para.innerText : '', paraBox: box(para), imgBox: box(img),
        imgLoaded: img ? img.complete && img.naturalWidth > 0 : false,
        width: window.innerWidth, height: window.innerHeight};
"""


def _first_screen(driver, index: Path, shot: Path) -> dict:
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": 1400, "height": 900, "deviceScaleFactor": 1,
                            "mobile": False})
    driver.get(index.as_uri())
    info = driver.execute_script(FIRST_SCREEN_JS)
    shot.parent.mkdir(parents=True, exist_ok=True)
    driver.save_screenshot(str(shot))
    driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    return info


def _assert_first_screen(info: dict, where: str) -> None:
    assert (info["width"], info["height"]) == (1400, 900)
    assert "does not reproduce" in info["para"] or "reproduce under" in info["para"], \
        f"{where}: the first paragraph is not the verdict: {info['para'][:120]!r}"
    assert info["paraBox"]["bottom"] <= 900, f"{where}: the verdict runs below the fold"
    assert info["imgBox"] is not None and info["imgLoaded"], f"{where}: no headline figure"
    visible = min(info["imgBox"]["bottom"], 900) - info["imgBox"]["top"]
    assert visible >= 0.8 * info["imgBox"]["height"], \
        f"{where}: the headline figure is not on the first screen ({info['imgBox']})"


def test_first_screen_shows_the_verdict_and_the_headline_figure(driver, html_dir):
    info = _first_screen(driver, html_dir / "index.html", SHOTS / "first_screen_fixture.png")
    _assert_first_screen(info, "fixture report")
    assert (SHOTS / "first_screen_fixture.png").stat().st_size > 10_000


def test_first_screen_of_the_built_report(driver, reduced_build):
    """The report of the session's reduced pipeline build (config/ci.yaml)."""
    index = reduced_build / "report" / "_build" / "html" / "index.html"
    info = _first_screen(driver, index, SHOTS / "first_screen.png")
    _assert_first_screen(info, str(index))


#: Elements of the article whose right edge lies past the article's, unless a scrolling
#: ancestor inside the article clips them (a notebook's wide output scrolls in its box).
OVERFLOW_JS = """
const art = document.querySelector('article.bd-article') || document.querySelector('article');
if (!art) return {width: 0, over: ['no article']};
const right = art.getBoundingClientRect().right + 1;
const clipped = e => {
  for (let a = e.parentElement; a && a !== art; a = a.parentElement) {
    const ox = getComputedStyle(a).overflowX;
    if (ox === 'auto' || ox === 'scroll' || ox === 'hidden') return true;
  }
  return false;
};
const over = [];
for (const e of art.querySelectorAll('*')) {
  const r = e.getBoundingClientRect();
  if (r.width > 0 && r.right > right && !clipped(e))
    over.push(e.tagName + (e.className ? '.' + String(e.className).split(' ')[0] : '')
              + ' ' + Math.round(r.width) + ' px to x = ' + Math.round(r.right));
}
return {width: Math.round(art.getBoundingClientRect().width), over: over.slice(0, 5)};
"""


def _overflowing_pages(driver, html_dir: Path) -> dict[str, list[str]]:
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": 1400, "height": 900, "deviceScaleFactor": 1,
                            "mobile": False})
    out = {}
    try:
        for page in sorted(p for p in html_dir.rglob("*.html") if "_static" not in p.parts
                           and p.name not in ("genindex.html", "search.html")):
            driver.get(page.as_uri())
            info = driver.execute_script(OVERFLOW_JS)
            if info["over"]:
                out[str(page.relative_to(html_dir))] = info["over"]
    finally:
        driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    return out


def test_no_page_overflows_its_main_column(driver, html_dir):
    """At 1,400 px no table, image, formula or code block of any page reaches past the
    main text column (a wide notebook output scrolls inside its own box)."""
    assert _overflowing_pages(driver, html_dir) == {}


def test_no_page_of_the_built_report_overflows(driver, reduced_build):
    """The same on the report of the session's reduced pipeline build (config/ci.yaml)."""
    html = reduced_build / "report" / "_build" / "html"
    assert (html / "index.html").exists()
    assert _overflowing_pages(driver, html) == {}


def test_overflow_check_finds_a_table_wider_than_the_column(driver, tmp_path):
    """The check can fail: a page whose article holds a 2,000 px table."""
    page = tmp_path / "wide.html"
    page.write_text('<html><body><article class="bd-article" style="width: 700px">'
                    '<p>text</p><table style="width: 2000px"><tr><td>wide</td></tr></table>'
                    '<div style="overflow-x: auto"><table style="width: 2000px"><tr>'
                    '<td>scrolls</td></tr></table></div></article></body></html>')
    found = _overflowing_pages(driver, tmp_path)
    assert list(found) == ["wide.html"] and len(found["wide.html"]) >= 1
    assert all("2000 px" in x for x in found["wide.html"][:1])
