"""Headless Chromium for the browser tests (Debian's chromium and chromium-driver).

One place for the binaries, the flags this machine needs (no background networking: the
network is closed) and the skip when they are absent; each test module keeps its own
window size, logging and time-outs.
"""

from __future__ import annotations

import os
import shutil

import pytest

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--disable-dev-shm-usage"]


def skip_without_chromium() -> None:
    """Skip the calling test, saying how to install, without Chromium or selenium."""
    if not (os.access(CHROMIUM, os.X_OK) and os.access(CHROMEDRIVER, os.X_OK)):
        pytest.skip(f"headless Chromium not installed ({CHROMIUM}, {CHROMEDRIVER}): "
                    "apt-get install -y --no-install-recommends chromium chromium-driver")
    pytest.importorskip("selenium.webdriver")


def chrome(profile_dir, *, window: str, logging: tuple[str, ...] = ("browser",),
           page_load_timeout_s: float = 60):
    """A headless Chromium driver with a fresh profile in ``profile_dir``.

    ``window`` is ``"width,height"`` in pixels; ``logging`` the Chrome log types to keep
    (``"browser"``, ``"performance"``). The caller quits it.
    """
    skip_without_chromium()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for flag in (*FLAGS, f"--window-size={window}", f"--user-data-dir={profile_dir}"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {kind: "ALL" for kind in logging})
    drv = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    drv.set_page_load_timeout(page_load_timeout_s)
    return drv
