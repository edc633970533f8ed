"""After a kill: remove the lock a killed Snakemake left, once nothing of its run is left.

A ``snakemake`` killed with SIGKILL (or by a power loss) leaves ``.snakemake/locks/`` behind,
and the next run stops ("Directory cannot be locked"); its jobs (papermill, their kernels,
``python -m cyclimb...`` steps) keep running as orphans until they end. ``make`` runs
``python -m cyclimb.app.unlock`` before Snakemake: with no lock it does nothing; with a lock
it looks at the processes working in this folder (Linux ``/proc``) and

- if a ``snakemake`` runs here, stops: the lock is real;
- if orphaned jobs of a killed run are still running, stops and names them and the command
  that ends them (``kill PID ...``), since a rerun would race them for the same files;
- otherwise runs ``snakemake --unlock``. The interrupted jobs are then rerun by the
  ``--rerun-incomplete`` that ``make`` passes.

Without ``/proc`` it cannot tell, and says which command to run if no snakemake runs here.
First of all, the config files it is given (``--configfile``) are checked
(:func:`cyclimb.app.config_check.check_config_files`): a missing, empty, broken or
non-mapping one stops ``make`` with one line naming it.

Exit status 0 when the way is clear, 1 otherwise, with one line on stderr.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

#: Words in a command line that mark a job of this pipeline (see workflow/rules/*.smk).
JOB_MARKERS = ("papermill", "ipykernel_launcher", "cyclimb.app.", "cyclimb.studies.",
               "cyclimb.report.")


@dataclass(frozen=True)
class Proc:
    """One process: id, parent id, working folder and command line."""

    pid: int
    ppid: int
    cwd: str
    argv: tuple[str, ...]

    @property
    def command(self) -> str:
        return " ".join(self.argv)

    def is_snakemake(self) -> bool:
        return any(Path(a).name == "snakemake" for a in self.argv[:3])


def processes(proc_dir: str = "/proc") -> dict[int, Proc]:
    """Every readable process of ``proc_dir`` (Linux), by pid."""
    out = {}
    for entry in os.scandir(proc_dir):
        if not entry.name.isdigit():
            continue
        try:
            with open(os.path.join(entry.path, "cmdline"), "rb") as fh:
                argv = tuple(a.decode(errors="replace") for a in fh.read().split(b"\0") if a)
            with open(os.path.join(entry.path, "stat")) as fh:
                ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
            cwd = os.readlink(os.path.join(entry.path, "cwd"))
        except (OSError, ValueError, IndexError):
            continue  # gone, or not ours to read
        out[int(entry.name)] = Proc(int(entry.name), ppid, cwd, argv)
    return out


def _inside(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip("/") + "/")


def classify(procs: dict[int, Proc], root: str, *, me: int) -> tuple[list[Proc], list[Proc]]:
    """Snakemake processes working in ``root``, and orphaned jobs of a killed run there.

    An orphaned job works in ``root`` (or below), has a job marker in its command line, and
    no ``snakemake`` or Jupyter server among its ancestors (a kernel of ``make lab`` is not
    a leftover). ``me`` and its ancestors (make, its shell) are never counted.
    """
    mine = set()
    pid = me
    while pid in procs and pid not in mine:
        mine.add(pid)
        pid = procs[pid].ppid

    def ancestors(p):
        seen, q = set(), procs.get(p.ppid)
        while q is not None and q.pid not in seen:
            seen.add(q.pid)
            yield q
            q = procs.get(q.ppid)

    here = [p for p in procs.values() if p.pid not in mine and _inside(p.cwd, root)]
    snakes = [p for p in here if p.is_snakemake()]
    orphans = [p for p in here if not p.is_snakemake()
               and any(m in p.command for m in JOB_MARKERS)
               and not any(a.is_snakemake() or "jupyter" in a.command for a in ancestors(p))]
    return snakes, orphans


def main(argv=None) -> int:
    """``python -m cyclimb.app.unlock [--snakemake PATH] [SNAKEMAKE ARGS...]``."""
    args = list(sys.argv[1:] if argv is None else argv)
    snakemake = "snakemake"
    if args[:1] == ["--snakemake"]:
        snakemake, args = args[1], args[2:]
    from cyclimb.app.config_check import ConfigError, check_config_files

    try:  # Snakemake would answer a bad --configfile with a traceback
        check_config_files(args, default=None)  # the Snakefile checks config/config.yaml
    except ConfigError as err:
        print(f"make: error: {err}", file=sys.stderr)
        return 1
    root = os.path.realpath(".")
    locks = Path(root, ".snakemake", "locks")
    if not locks.is_dir() or not any(locks.iterdir()):
        return 0
    if not os.path.isdir("/proc/self"):
        print(f"make: .snakemake/locks holds a lock; if no snakemake runs in {root}, run: "
              f"{snakemake} --unlock", file=sys.stderr)
        return 1
    snakes, orphans = classify(processes(), root, me=os.getpid())
    if snakes:
        p = snakes[0]
        print(f"make: snakemake (pid {p.pid}) is running in this folder; wait for it to "
              f"finish or stop it (kill {p.pid})", file=sys.stderr)
        return 1
    if orphans:
        pids = " ".join(str(p.pid) for p in orphans)
        first = orphans[0].command
        print(f"make: {len(orphans)} job process(es) of a killed snakemake still run in this "
              f"folder (pid {orphans[0].pid}: {first[:80]}); wait for them to end or stop "
              f"them with: kill {pids}", file=sys.stderr)
        return 1
    proc = subprocess.run([snakemake, "--unlock", *args], capture_output=True, text=True)
    if proc.returncode != 0:
        print(f"make: {snakemake} --unlock failed: {proc.stderr.strip().splitlines()[-1:]}",
              file=sys.stderr)
        return 1
    print("make: removed the lock of a snakemake that was killed (snakemake --unlock); "
          "its interrupted jobs run again (--rerun-incomplete)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
