"""After a kill: `make` removes a stale Snakemake lock only when nothing of the run is left."""

import os
import subprocess
import sys
import time

import pytest

from cyclimb.app.unlock import Proc, classify

pytestmark = [pytest.mark.subprocess,
              pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux /proc")]


def test_classify_tells_snakemake_orphans_and_others_apart():
    root = "/proj"
    procs = {p.pid: p for p in [
        Proc(1, 0, "/", ("init",)),
        Proc(10, 1, "/home", ("bash",)),                         # the user's shell
        Proc(11, 10, root, ("make", "all")),                      # make, and
        Proc(12, 11, root, ("/bin/bash", "-c", "python -m cyclimb.app.unlock")),
        Proc(13, 12, root, ("python", "-m", "cyclimb.app.unlock")),  # this check
        Proc(20, 1, root, ("bash", "-c", "papermill a.ipynb b.ipynb")),  # orphaned job
        Proc(21, 20, root, ("python", "/v/bin/papermill", "a.ipynb")),
        Proc(22, 21, root + "/notebooks", ("python", "-m", "ipykernel_launcher")),
        Proc(30, 10, root, ("python", "/v/bin/jupyter-lab")),      # make lab and its kernel
        Proc(31, 30, root + "/notebooks", ("python", "-m", "ipykernel_launcher")),
        Proc(40, 1, "/other", ("python", "/v/bin/snakemake", "-j2")),  # another project
        Proc(41, 40, "/other", ("papermill",)),
        Proc(50, 10, root, ("vim", "Snakefile")),                  # an editor here
    ]}
    snakes, orphans = classify(procs, root, me=13)
    assert snakes == []
    assert [p.pid for p in orphans] == [20, 21, 22]
    procs[60] = Proc(60, 10, root, ("python", "/v/bin/snakemake", "-j2"))
    procs[61] = Proc(61, 60, root, ("papermill",))
    snakes, orphans = classify(procs, root, me=13)
    assert [p.pid for p in snakes] == [60] and 61 not in [p.pid for p in orphans]


@pytest.fixture
def project(tmp_path):
    """A folder with a stale lock and a stand-in snakemake whose --unlock removes it."""
    (tmp_path / ".snakemake" / "locks").mkdir(parents=True)
    (tmp_path / ".snakemake" / "locks" / "0.input.lock").write_text("x")
    fake = tmp_path / "bin" / "snakemake"
    fake.parent.mkdir()
    fake.write_text("#!/bin/sh\n[ \"$1\" = --unlock ] && rm -rf .snakemake/locks\n")
    fake.chmod(0o755)
    return tmp_path, fake


def unlock(root, fake):
    return subprocess.run([sys.executable, "-m", "cyclimb.app.unlock", "--snakemake", str(fake)],
                          cwd=root, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})


def test_stale_lock_is_removed(project):
    root, fake = project
    proc = unlock(root, fake)
    assert proc.returncode == 0, proc.stderr
    assert "removed the lock" in proc.stdout
    assert not (root / ".snakemake" / "locks").exists()
    assert unlock(root, fake).returncode == 0  # no lock: nothing to do


def _start(root, argv):
    child = subprocess.Popen(argv, cwd=root)
    time.sleep(0.3)
    return child


def test_orphaned_job_is_named_with_the_command_that_stops_it(project):
    root, fake = project
    child = _start(root, [sys.executable, "-c", "import time; time.sleep(30)", "papermill"])
    try:
        proc = unlock(root, fake)
    finally:
        child.kill()
        child.wait()
    assert proc.returncode == 1
    assert proc.stderr.count("\n") == 1 and f"kill {child.pid}" in proc.stderr
    assert (root / ".snakemake" / "locks" / "0.input.lock").exists()


def test_running_snakemake_keeps_its_lock(project):
    root, fake = project
    running = root / "run" / "snakemake"  # a process whose argv[1] is .../snakemake
    running.parent.mkdir()
    running.write_text("import time\ntime.sleep(30)\n")
    child = _start(root, [sys.executable, str(running)])
    try:
        proc = unlock(root, fake)
    finally:
        child.kill()
        child.wait()
    assert proc.returncode == 1 and f"snakemake (pid {child.pid}) is running" in proc.stderr
    assert (root / ".snakemake" / "locks" / "0.input.lock").exists()
