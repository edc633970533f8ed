"""A student in real JupyterLab leaves the pipeline's sources and outputs as they were.

In a copy of the checkout with its pipeline outputs (a built state), JupyterLab runs as
``make lab`` starts it (root ``notebooks/``, the ``cyclimb`` kernel, ``.py`` files opened
as notebooks through jupytext) and headless Chromium drives it as a student would: open
``chapter4.py``, change the family and the saddle height in the parameters cell, run all
cells, save. Then:

- the saved source differs from the committed one by the student's two lines only
  (JupyterLab and jupytext rewrote no header, kernel name or cell metadata);
- the run wrote its figures and status table under ``scratch/`` (git-ignored) and not one
  byte of the pipeline's declared outputs (``figures/``, ``results/``) changed;
- after the student deletes the two lines and saves again, ``git status --porcelain`` is
  empty and ``snakemake -n`` plans exactly what it planned before the session: nothing, on
  a checkout built with ``make``.

A second session runs ``explore.py``: the explorer's figure is shown once (inside the
widget, no copy below it), its controls read in words and its key names the colours drawn.

The built state is the checkout's own (``results/``, ``figures/``, ``.snakemake/`` ...,
copied); a checkout without outputs (a fresh clone in CI) first builds, in the copy, the
sweep tables chapter4 reads, on the reduced configuration ``config/ci.yaml``. Skips, saying
why, without Debian's chromium and chromium-driver.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.browser import chrome, skip_without_chromium

from .conftest import REPO, job_counts, snakemake, snakemake_env, tracked_copy

pytestmark = [pytest.mark.browser, pytest.mark.slow]

BIN = Path(sys.executable).parent
#: Pipeline outputs copied from the checkout (the built state), and those hashed.
BUILT = ["results", "figures", "logs", ".snakemake", "report/_build"]
DECLARED = ["figures", "results"]
#: What the student types at the end of chapter4's parameters cell.
EDIT = '\nfamily = "cadence"\nsaddle_pct = 75.0'
TOKEN = "cyclimb-test-token"
TIMEOUT_S = 300


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for d in DECLARED for p in sorted((root / d).rglob("*")) if p.is_file()}


def _git(root: Path, *args) -> str:
    return subprocess.run(["git", "-c", "user.name=test", "-c", "user.email=test@example.org",
                           *args], cwd=root, capture_output=True, text=True,
                          check=True).stdout


def _plan(root: Path, config_args) -> dict:
    """What ``snakemake -n`` would run: {rule: jobs}, empty when nothing is to be done."""
    proc = snakemake("-n", *config_args, cwd=root, env=snakemake_env(PYTHONPATH=str(root)))
    out = proc.stdout + proc.stderr
    counts = job_counts(out)
    assert counts or "Nothing to be done" in out, out[-3000:]
    return counts


#: What chapter4 reads (results/sweeps), built in the copy when the checkout has no outputs.
SWEEP_TARGETS = ["results/sweeps/consistent/profiles.csv",
                 "results/sweeps/consistent/averages.csv",
                 "results/sweeps/printed/profiles.csv", "results/sweeps/printed/averages.csv",
                 "results/sweeps/friction.csv", "results/sweeps/reach.csv"]


@pytest.fixture(scope="module")
def built_copy(tmp_path_factory):
    """A git repository of the tracked files with the checkout's pipeline outputs, and the
    snakemake dry-run plan there before the student's session."""
    skip_without_chromium()
    root = tracked_copy(tmp_path_factory.mktemp("lab") / "main")
    if (REPO / "results" / "sweeps" / "reach.csv").is_file():
        config_args = []
        for name in BUILT:
            if (REPO / name).exists():
                shutil.copytree(REPO / name, root / name, symlinks=True,
                                ignore=shutil.ignore_patterns("locks", "incomplete"),
                                dirs_exist_ok=True)
    else:  # a fresh clone: the sweep tables chapter4 reads, on the reduced config
        config_args = ["--configfile", "config/ci.yaml"]
        # targets before --configfile, which takes every following word as a config file
        snakemake("-j2", *SWEEP_TARGETS, *config_args, cwd=root,
                  env=snakemake_env(PYTHONPATH=str(root)))
    _git(root, "init", "-q")
    _git(root, "add", "-A")
    _git(root, "commit", "-q", "-m", "built state")
    assert _git(root, "status", "--porcelain") == ""
    return root, config_args, _plan(root, config_args)


@pytest.fixture(scope="module")
def lab(built_copy, tmp_path_factory):
    """JupyterLab on the copy's notebooks/, as `make lab` starts it; yields its URL."""
    root = built_copy[0]
    home = tmp_path_factory.mktemp("lab-home")
    settings = home / "settings"
    # The setting `make lab` writes with jupytext-config: .py files open as notebooks;
    # no news or update checks (no network, no pop-up over the notebook).
    docmanager = settings / "@jupyterlab" / "docmanager-extension"
    docmanager.mkdir(parents=True)
    (docmanager / "plugin.jupyterlab-settings").write_text(
        json.dumps({"defaultViewers": {"python": "Jupytext Notebook"}}))
    notification = settings / "@jupyterlab" / "apputils-extension"
    notification.mkdir(parents=True)
    (notification / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    env = dict(os.environ, PYTHONPATH=str(root), JUPYTER_CONFIG_DIR=str(home / "config"),
               JUPYTER_RUNTIME_DIR=str(home / "runtime"), IPYTHONDIR=str(home / "ipython"),
               MPLCONFIGDIR=str(home / "mpl"), HOME=str(home))
    port = _free_port()
    log = (home / "lab.log").open("w")
    proc = subprocess.Popen(
        [str(BIN / "jupyter"), "lab", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
         f"--ServerApp.root_dir={root / 'notebooks'}", f"--IdentityProvider.token={TOKEN}",
         "--MappingKernelManager.default_kernel_name=cyclimb",
         f"--LabApp.user_settings_dir={settings}",
         f"--LabApp.workspaces_dir={home / 'workspaces'}", "--allow-root"],
        cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                break
        except OSError:
            if proc.poll() is not None:
                raise AssertionError("jupyter lab exited:\n"
                                     + (home / "lab.log").read_text()) from None
            time.sleep(0.5)
    try:
        yield url, home / "lab.log"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


@pytest.fixture(scope="module")
def driver(tmp_path_factory):
    drv = chrome(tmp_path_factory.mktemp("chromium-profile"), window="1400,1000",
                 page_load_timeout_s=120)
    yield drv
    drv.quit()


def _wait(driver, condition, what, timeout=TIMEOUT_S):
    from selenium.webdriver.support.ui import WebDriverWait

    try:
        return WebDriverWait(driver, timeout, poll_frequency=0.5).until(condition)
    except Exception as err:  # the page as it was, for the failure message
        shot = REPO / "results" / "jupyterlab_failure.png"
        shot.parent.mkdir(parents=True, exist_ok=True)
        driver.save_screenshot(str(shot))
        raise AssertionError(f"JupyterLab: timed out waiting for {what} "
                             f"(screenshot {shot})") from err


def _js(driver, script):
    return driver.execute_script(script)


_PROMPTS = """return Array.from(document.querySelectorAll(
    '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell .jp-InputPrompt'))
    .map(e => e.textContent.trim());"""
_DIRTY = """return !!document.querySelector('.lm-TabBar-tab.jp-mod-current.jp-mod-dirty');"""


def _menu(driver, menu, label):
    """Click menu bar item ``menu``, then its entry whose label ``label`` matches."""
    import re

    from selenium.webdriver.common.by import By

    items = driver.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-item")
    next(i for i in items if i.text.strip() == menu).click()

    def entry(d):
        for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-item"):
            text = e.find_element(By.CSS_SELECTOR, ".lm-Menu-itemLabel").text.strip()
            if e.is_displayed() and re.fullmatch(label, text):
                return e
        return None

    _wait(driver, entry, f"the menu entry {menu} > {label}", timeout=15).click()


def _parameters_editor(driver):
    from selenium.webdriver.common.by import By

    for editor in driver.find_elements(By.CSS_SELECTOR, ".jp-CodeCell .cm-content"):
        if "family = " in editor.text and "sweeps_dir" in editor.text:
            return editor
    raise AssertionError("no parameters cell with `family = ` in chapter4")


def _save(driver, path: Path, before: float):
    _menu(driver, "File", r"Save( Notebook| Python File)?")
    _wait(driver, lambda d: not _js(d, _DIRTY) and path.stat().st_mtime > before, "the save")


_KERNEL_NAME = """return document.querySelector(
    '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-KernelName, '
    + '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Toolbar-kernelName')?.textContent;"""


def test_student_session_leaves_sources_and_outputs_alone(built_copy, lab, driver):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    root, config_args, plan_before = built_copy
    url, log = lab
    source = root / "notebooks" / "chapter4.py"
    committed = source.read_text()
    declared = _hashes(root)
    start = time.monotonic()

    driver.get(f"{url}/lab/tree/chapter4.py?token={TOKEN}")
    _wait(driver, lambda d: len(_js(d, _PROMPTS)) >= 3, "chapter4 to open as a notebook")
    # The toolbar reads "No Kernel" (and idle) until the session starts: wait for the name.
    _wait(driver, lambda d: "Python (cyclimb)" in (_js(d, _KERNEL_NAME) or ""),
          "the notebook's kernel to be Python (cyclimb)")
    _wait(driver, lambda d: _js(d, """return document.querySelector(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator')
        ?.getAttribute('data-status');""") == "idle", "the kernel to start")

    # The student changes two parameters at the end of the parameters cell.
    editor = _parameters_editor(driver)
    editor.click()
    ActionChains(driver).key_down(Keys.CONTROL).send_keys(Keys.END).key_up(Keys.CONTROL) \
        .perform()
    ActionChains(driver).send_keys(EDIT).perform()
    _wait(driver, lambda d: 'saddle_pct = 75.0' in _parameters_editor(d).text, "the edit")

    _menu(driver, "Run", "Run All Cells")
    _wait(driver, lambda d: (p := _js(d, _PROMPTS)) and all(
        x.strip("[]:").isdigit() for x in p), "every cell to run")
    outputs = _js(driver, """return Array.from(document.querySelectorAll(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output'))
        .map(e => e.textContent).join('\\n');""")
    assert "Traceback" not in outputs, outputs[-2000:]
    before = source.stat().st_mtime
    _save(driver, source, before)

    # Only the student's lines changed, the run went to scratch/, the pipeline's outputs
    # are byte for byte what they were.
    saved = source.read_text()
    assert saved.replace(EDIT, "", 1) == committed, (
        _git(root, "diff", "--", "notebooks/chapter4.py"))
    assert [line[:2] for line in _git(root, "status", "--porcelain").splitlines()] == [" M"]
    assert (root / "scratch" / "figures" / "consistent" / "fig4_36a.png").is_file()
    assert (root / "scratch" / "figstatus" / "consistent" / "profiles.csv").is_file()
    assert _hashes(root) == declared, "the notebook wrote into the pipeline's outputs"
    assert not list((root / "notebooks").glob("*.ipynb")), "a paired .ipynb was written"

    # The student deletes the two lines again and saves: nothing is left behind.
    editor = _parameters_editor(driver)
    editor.click()
    ActionChains(driver).key_down(Keys.CONTROL).send_keys(Keys.END).key_up(Keys.CONTROL) \
        .perform()
    ActionChains(driver).send_keys(Keys.BACKSPACE * len(EDIT)).perform()
    _wait(driver, lambda d: 'saddle_pct = 75.0' not in _parameters_editor(d).text, "undo")
    before = source.stat().st_mtime
    _save(driver, source, before)
    elapsed = time.monotonic() - start
    assert source.read_text() == committed
    assert _git(root, "status", "--porcelain") == "", "git status is not clean"
    # The session planned no job; on a checkout whose outputs are up to date (`make`
    # first) that is "Nothing to be done".
    assert _plan(root, config_args) == plan_before
    print(f"JupyterLab session (open, edit, run all, save, revert, save): {elapsed:.0f} s")


def test_explorer_shows_one_figure_and_its_key_in_words(built_copy, lab, driver):
    """notebooks/explore.py in JupyterLab: the widget shows the figure once (no second copy
    below it), the controls read in words, and the key names the colours drawn."""
    from selenium.webdriver.common.by import By

    url, _ = lab
    driver.get(f"{url}/lab/tree/explore.py?token={TOKEN}")
    _wait(driver, lambda d: len(_js(d, _PROMPTS)) >= 3, "explore to open as a notebook")
    _wait(driver, lambda d: _js(d, """return document.querySelector(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator')
        ?.getAttribute('data-status');""") == "idle", "the kernel to start")
    _menu(driver, "Run", "Run All Cells")
    _wait(driver, lambda d: (p := _js(d, _PROMPTS)) and all(
        x.strip("[]:").isdigit() for x in p), "every cell to run")
    panel = ".jp-NotebookPanel:not(.lm-mod-hidden)"
    _wait(driver, lambda d: d.find_elements(By.CSS_SELECTOR, f"{panel} .widget-dropdown"),
          "the explorer's controls")
    _wait(driver, lambda d: d.find_elements(By.CSS_SELECTOR, f"{panel} .jp-OutputArea img"),
          "the explorer's figure")
    time.sleep(2)  # any second copy would be rendered by now
    images = driver.find_elements(By.CSS_SELECTOR, f"{panel} .jp-OutputArea img")
    assert len(images) == 1, f"{len(images)} figures drawn"
    text = driver.find_element(By.CSS_SELECTOR, panel).text
    assert "foot (orange)" in text and "foot (green)" not in text
    assert "saddle-height definition" in text and "quadratic_constant=" not in text
