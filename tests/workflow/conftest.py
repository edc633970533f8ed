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
import time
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


def session_folder(tmp_path_factory) -> Path:
    """The temporary folder of this test session, the same in every pytest-xdist worker
    (each worker's own base folder is a ``popen-gw<N>`` inside it)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def claim(path: Path) -> bool:
    """Create ``path``; True for the one process of the session that did (the others
    found it made)."""
    try:
        os.close(os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
    except FileExistsError:
        return False
    return True


def wait_for(path: Path, what: str, timeout: float = 3600.0) -> None:
    """Wait until ``path`` exists (another process of the session writes it)."""
    deadline = time.monotonic() + timeout
    while not path.exists():
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}: {path} not written in {timeout:.0f} s")
        time.sleep(0.2)


class CleanRun:
    """``snakemake ARGS`` in a fresh copy of the tracked files at ``folder/main``, once per
    test session, in the background (a child with its own process group; output in
    ``folder/snakemake.log``, exit status in ``folder/status`` when it ends).
    pytest-xdist's workers share ``folder``: the first to claim it starts the run, and
    :meth:`wait` in any of them returns the copy when the run has succeeded."""

    def __init__(self, folder: Path, *args: str):
        self.args, self.proc = args, None
        self.root = folder / "main"
        self.log, self.status = folder / "snakemake.log", folder / "status"
        folder.mkdir(parents=True, exist_ok=True)
        if not claim(folder / "claimed"):
            return
        tracked_copy(self.root)
        # sh writes snakemake's exit status where every worker can read it.
        script = '"$@"; echo $? > "$0.part" && mv "$0.part" "$0"'
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(["/bin/sh", "-c", script, str(self.status),
                                          str(BIN / "snakemake"), *args], cwd=self.root,
                                         env=snakemake_env(), stdout=log,
                                         stderr=subprocess.STDOUT, start_new_session=True)

    def wait(self) -> Path:
        if self.proc is not None:
            self.proc.wait()
        wait_for(self.status, f"snakemake {' '.join(self.args)}")
        code = int(self.status.read_text())
        if code != 0:
            text = self.log.read_text(errors="replace")
            raise AssertionError(f"snakemake {' '.join(self.args)} failed (exit status "
                                 f"{code}; {self.log}):\n{text[-20000:]}")
        return self.root

    def stop(self, *, finish: bool = False) -> None:
        """End the run and its jobs if this process started it and it is still going (the
        session ended before it), or with ``finish`` (another worker may still wait for
        it) let it end first."""
        if self.proc is None or self.proc.poll() is not None:
            return
        if finish:
            self.proc.wait()
        else:
            os.killpg(self.proc.pid, signal.SIGTERM)
            self.proc.wait()
