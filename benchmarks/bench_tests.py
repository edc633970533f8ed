"""The test suite's default tier (``make test``) in a fresh clone, before and after.

``python benchmarks/bench_tests.py [--baseline cdc3cb0] [--pytest-args '-m "not slow"']``

Without ``--pytest-args`` each version runs with the ``PYTEST_ARGS`` of its own Makefile
(``-m "not slow"``); ``--pytest-args '-m "not slow" -n 2 --dist loadfile'`` times the tier
in two pytest-xdist workers (a version from before the workers shared the clean run starts
it in each worker).

Each version is a fresh ``git clone`` of this repository checked out at ``--baseline`` and at
``HEAD`` (no pipeline outputs, no caches), beside a link to ``../shared`` when there is one;
its tests run with this environment's pytest, with the clone's ``cyclimb`` first on
``PYTHONPATH`` (the tests' snakemake runs import the clone's package too) and this
environment's tools first on ``PATH``, as ``make test`` runs them once ``.venv`` exists
(building ``.venv`` is measured by the set-up rows of ``benchmarks/README.md``). Prints
JSON: wall time, CPU time of pytest and every process it waited for (user + sys, the
pipeline's jobs included), the pytest summary line, the load average before and after, and
before/after ratios. On a shared machine, say what else was running.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from before_after import clone

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def make_test_args(root: Path) -> list[str]:
    """``make test``'s pytest arguments in the clone at ``root`` (its Makefile's
    ``PYTEST_ARGS ?=`` line)."""
    for line in (root / "Makefile").read_text().splitlines():
        if line.startswith("PYTEST_ARGS ?="):
            return shlex.split(line.split("?=", 1)[1])
    return ["-m", "not slow"]


def run_tests(root: Path, pytest_args: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(root), PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    env.pop("CYCLIMB_DATA", None)
    env.pop("CYCLIMB_CACHE", None)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load = os.getloadavg()
    t0 = time.perf_counter()
    proc = subprocess.run([str(BIN / "pytest"), "-p", "no:cacheprovider", *pytest_args],
                          cwd=root, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    lines = [ln for ln in proc.stdout.splitlines() if ln.strip()]
    return {"wall_s": wall,
            "cpu_s": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
            "pytest_args": pytest_args,
            "exit_status": proc.returncode, "summary": lines[-1] if lines else "",
            "load_average_start": load, "load_average_end": os.getloadavg()}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--baseline", default="cdc3cb0",
                   help="git ref of the code before (default: cdc3cb0, the start of issue 26)")
    p.add_argument("--no-baseline", action="store_true", help="time this checkout only")
    p.add_argument("--pytest-args", default=None,
                   help="pytest's arguments (default: make test's in each version)")
    a = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="cyclimb-bench-tests-"))
    result = {"load_average_start": os.getloadavg()}
    try:
        versions = {"after": "HEAD"} if a.no_baseline else {"before": a.baseline,
                                                            "after": "HEAD"}
        for name, ref in versions.items():
            root = clone(ref, tmp / name / "main")
            args = (shlex.split(a.pytest_args) if a.pytest_args is not None
                    else make_test_args(root))
            result[name] = run_tests(root, args)
            print(json.dumps({name: result[name]}), file=sys.stderr, flush=True)
        rows = {}
        for key, label in (("wall_s", "make test wall"), ("cpu_s", "make test CPU")):
            rows[label] = {"after": result["after"][key], "unit": "s"}
            if "before" in result:
                rows[label]["before"] = result["before"][key]
        result["rows"] = rows
        if "before" in result:
            result["ratios"] = {k: result["before"][k] / result["after"][k]
                                for k in ("wall_s", "cpu_s")}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    result["load_average_end"] = os.getloadavg()
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
