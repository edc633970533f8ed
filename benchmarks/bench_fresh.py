"""A fresh clone's set-up and pipeline, before and after: what a reviewer's first ``make`` costs.

``python benchmarks/bench_fresh.py [--baseline cdc3cb0] [--cold-cache]``

Each version is a fresh ``git clone`` of this repository checked out at ``--baseline`` and at
``HEAD``, beside a link to ``../shared`` when there is one (no ``.venv``, no outputs, no
numba cache). In it, with this process's environment minus any other venv on ``PATH``:

- ``make venv``: the version's own Makefile builds ``.venv`` (its installer: pip before
  issue 26, uv after; ``--cold-cache`` points uv's and pip's download caches at empty
  folders, otherwise they are the user's);
- ``make``: the whole pipeline, clean (``snakemake -j2``, ending with the report);
- ``make`` again: nothing to do (the no-op, through make's stale-lock check).

Prints JSON: wall time and CPU time (user + system of every process waited for) of each
step, the load average before and after, and a ``rows`` block of before/after that
``run_all.py`` puts in its table. Takes about 10 minutes on 2 cores; on a shared machine,
say what else was running.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from before_after import clone, print_table

STEPS = (("make venv", ["make", "venv"]), ("make (clean pipeline)", ["make"]),
         ("make again (no-op)", ["make"]))


def fresh_env(tmp: Path, cold_cache: bool) -> dict:
    """This environment without another venv's tools first on ``PATH``."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join(d for d in env["PATH"].split(os.pathsep)
                                  if not (Path(d) / "activate").is_file())
    for key in ("VIRTUAL_ENV", "PYTHONPATH", "CYCLIMB_DATA", "CYCLIMB_CACHE"):
        env.pop(key, None)
    if cold_cache:
        env["UV_CACHE_DIR"] = str(tmp / "uv-cache")
        env["PIP_CACHE_DIR"] = str(tmp / "pip-cache")
    return env


def timed(cmd: list[str], cwd: Path, env: dict, log: Path) -> dict:
    """Wall and CPU seconds of ``cmd``; its output goes to ``log``. Stops on a failure."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    with log.open("w") as fh:
        proc = subprocess.run(cmd, cwd=cwd, env=env, stdout=fh, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} in {cwd} failed ({proc.returncode}):\n"
                         f"{log.read_text()[-3000:]}")
    return {"wall_s": wall,
            "cpu_s": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--baseline", default="cdc3cb0",
                   help="git ref of the code before (default: cdc3cb0, the start of issue 26)")
    p.add_argument("--cold-cache", action="store_true",
                   help="empty download caches for uv and pip (the downloads are timed too)")
    a = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="cyclimb-bench-fresh-"))
    load = os.getloadavg()
    measured = {}
    try:
        env = fresh_env(tmp, a.cold_cache)
        for name, ref in (("before", a.baseline), ("after", "HEAD")):
            root = clone(ref, tmp / name / "main")
            measured[name] = {step: timed(cmd, root, env, tmp / name / f"step{i}.log")
                              for i, (step, cmd) in enumerate(STEPS)}
            measured[name]["commit"] = subprocess.run(
                ["git", "-C", str(root), "rev-parse", "--short", "HEAD"], capture_output=True,
                text=True, check=True).stdout.strip()
            print(json.dumps({name: measured[name]}), file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    rows = {}
    for step, _ in STEPS:
        for key, unit, what in (("wall_s", "s", "wall"), ("cpu_s", "CPU-s", "CPU")):
            rows[f"{step}, {what}"] = {"before": measured["before"][step][key],
                                      "after": measured["after"][step][key], "unit": unit}
    doc = {"baseline": a.baseline, "cold_cache": a.cold_cache, "load_average_start": load,
           "load_average_end": os.getloadavg(), **measured, "rows": rows,
           "ratios": {k: r["before"] / r["after"] for k, r in rows.items()}}
    print(f"fresh clone: make venv, make, make again; load average {load[0]:.1f} at the start, "
          f"{doc['load_average_end'][0]:.1f} at the end", file=sys.stderr)
    print_table("step", measured["before"]["commit"], rows, None)
    json.dump(doc, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
