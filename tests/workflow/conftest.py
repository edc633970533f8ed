"""Helpers for the Snakemake tests: a copy of the tracked files, and snakemake runs in it.

Every pipeline test works in a copy (so the working tree's results are never touched),
with the measured-data mirror taken from ``$CYCLIMB_EXTERNAL_MIRROR`` or, on the
development machine and in CI, ``<repo>/../shared/data/external``.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from cyclimb import io

from . import forked, kernel_cache

REPO = io.REPO_DIR
BIN = Path(sys.executable).parent
_SHARED_MIRROR = REPO.parent / "shared" / "data" / "external"


def snakemake_env(**extra):
    """Environment of a test's snakemake: the venv's tools first, a fixed build date, the
    development mirror of the measured data if there is one."""
    env = dict(os.environ)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    env.setdefault("SOURCE_DATE_EPOCH", "1700000000")
    if "CYCLIMB_EXTERNAL_MIRROR" not in env and _SHARED_MIRROR.is_dir():
        env["CYCLIMB_EXTERNAL_MIRROR"] = str(_SHARED_MIRROR)
    env.pop("CYCLIMB_DATA", None)  # the Snakefile sets it to the copy's data/
    env.pop("CYCLIMB_CACHE", None)
    env.update(extra)
    return env


def snakemake(*args, cwd, check=True, env=None):
    """``snakemake ARGS`` in ``cwd``: its command line run as a new process would run it, in a
    child forked from one process that has imported Snakemake (tests/workflow/forked.py)."""
    proc = forked.run(args, cwd=cwd, env=env or snakemake_env())
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def job_counts(output: str) -> dict:
    """Parse the 'Job stats' table of a dry run into {rule: count}."""
    if "Job stats:" not in output:
        return {}
    block = output.split("Job stats:")[1].split("\n\n")[0]
    counts = {}
    for line in block.splitlines()[3:]:
        m = re.match(r"(\S+)\s+(\d+)$", line.strip())
        if m and m.group(1) != "total":
            counts[m.group(1)] = int(m.group(2))
    return counts


def tracked_copy(dest: Path) -> Path:
    """Copy the files git tracks (and new, not ignored ones) to ``dest``, and the compiled
    kernel's numba cache (tests/workflow/kernel_cache.py: valid in the copy, whose jobs
    then load the kernel instead of compiling it)."""
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"],
                           cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    for f in files:
        src = REPO / f
        if src.is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)
    kernel_cache.copy_into(REPO, dest)
    return dest


@pytest.fixture(scope="session")
def workdir(tmp_path_factory):
    """One copy of the tracked files for the dry-run tests of a session."""
    return tracked_copy(tmp_path_factory.mktemp("dry") / "main")


class CleanRun:
    """``snakemake ARGS`` in a fresh copy of the tracked files at ``dest``, started in the
    background at once (a child process with its own session, output in
    ``dest/../snakemake.log``); :meth:`wait` returns the copy when it has succeeded."""

    def __init__(self, dest: Path, *args: str):
        self.args = args
        self.root = tracked_copy(dest)
        self.log = dest.parent / "snakemake.log"
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen([str(BIN / "snakemake"), *args], cwd=self.root,
                                         env=snakemake_env(), stdout=log,
                                         stderr=subprocess.STDOUT, start_new_session=True)

    def wait(self) -> Path:
        if self.proc.wait() != 0:
            text = self.log.read_text(errors="replace")
            raise AssertionError(f"snakemake {' '.join(self.args)} failed (exit status "
                                 f"{self.proc.returncode}; {self.log}):\n{text[-20000:]}")
        return self.root

    def stop(self) -> None:
        """End the run and its jobs if it is still going (the session ended before it)."""
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            self.proc.wait()
