"""Every benchmark in one run, before and after, with one table of ratios (run on demand).

    python benchmarks/run_all.py [--baseline cdc3cb0] [--sections kernel uncertainty ...]
        [--kernel-sizes 1000 100000 1000000] [--uq-sizes 10000 100000 1000000]
        [--uq-baseline-sizes 10000 100000] [--out results/benchmarks/run_all.json]

Sections (each one script in its own processes; ``benchmarks/README.md`` has the tables):

- ``kernel``: ``bench_model.py`` cases, ``solve``'s default kernel in the code of
  ``--baseline`` and of this checkout, plus this checkout's one-thread kernel, its averages
  without profiles (``solve_reduced``) and the numpy reference (not at 10^6); ns per
  crank-angle point and peak memory at each size (10^6 in chunks of 2x10^4 conditions).
- ``uncertainty``: ``bench_uncertainty.py --baseline``: Monte Carlo and Sobol at each size.
- ``pipeline``: ``bench_pipeline.py --baseline``: clean run, no-op, one-value change.
- every other ``benchmarks/bench_*.py`` that takes ``--baseline`` and prints JSON with a
  ``ratios`` block (the explorer redraw, the test suite, a fresh clone's ``make venv``,
  ``make`` and no-op: ``bench_fresh.py``, about 10 minutes), run as it is.

Prints the JSON of every section and then a table: row, before, after, before/after.
Each section's own JSON also has the load average at its start and end: on a shared
machine, say what else was running.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
OWN = {"bench_model.py", "bench_uncertainty.py", "bench_pipeline.py", "bench_engine.py"}


def _json(proc_args, env=None, cwd=REPO) -> dict:
    t0 = time.perf_counter()
    out = subprocess.run(proc_args, capture_output=True, text=True, env=env, cwd=cwd)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, proc_args))} failed:\n{out.stderr[-3000:]}")
    text = out.stdout
    doc = json.loads(text[text.index("{"):])
    doc["section_wall_s"] = time.perf_counter() - t0
    return doc


def export(ref: str, dest: Path) -> Path:
    archive = subprocess.run(["git", "archive", ref], cwd=REPO, capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    return dest


def kernel(before: Path, sizes, models) -> dict:
    """bench_model.py cases with each version's cyclimb on PYTHONPATH."""
    rows = []
    for root, version, engines in ((before, "before", ["numba"]),
                                   (REPO, "after", ["numba", "numba-1t", "mean_abs", "numpy"])):
        for model in models:
            for n in sizes:
                for engine in engines:
                    if engine == "numpy" and n >= 1_000_000:
                        continue  # the reference at 10^6 takes minutes: README's earlier value
                    env = dict(os.environ, PYTHONPATH=str(root))
                    out = subprocess.run([sys.executable, str(HERE / "bench_model.py"), "--case",
                                          engine, model, str(n), "--repeat", "2"],
                                         capture_output=True, text=True, env=env, cwd=root)
                    if out.returncode != 0:
                        raise SystemExit(f"kernel {version} {engine} {model} {n}:\n"
                                         f"{out.stderr[-2000:]}")
                    row = json.loads(out.stdout.splitlines()[-1]) | {"version": version}
                    rows.append(row)
                    print(json.dumps(row), file=sys.stderr, flush=True)
    return {"load_average_end": os.getloadavg(), "cases": rows}


def table(results: dict) -> list[tuple]:
    """(row, before, after, unit) for the combined table."""
    out = []
    k = results.get("kernel")
    if k:
        by = {(c["version"], c["engine"], c["model"], c["conditions"]): c for c in k["cases"]}
        for (version, engine, model, n), c in by.items():
            if version != "after":
                continue
            b = by.get(("before", "numba", model, n)) if engine != "numpy" else None
            name = f"kernel {model} 10^{len(str(n)) - 1} ({engine})"
            out.append((name, b["ns_per_point"] if b else None, c["ns_per_point"], "ns/point"))
            out.append((name + " peak RSS", b["peak_rss_MB"] if b else None, c["peak_rss_MB"],
                        "MB"))
    u = results.get("uncertainty")
    if u:
        for r in u["rows"]:
            out.append((f"{r['task']} {r['model']} n={r['n']}", r.get("before_s"), r["after_s"],
                        "s"))
    p = results.get("pipeline")
    if p:
        for key in ("clean_s", "noop_s", "one_value_change_s"):
            out.append((f"pipeline {key[:-2]}", p.get("before", {}).get(key),
                        p["after"][key], "s"))
    for name, doc in results.items():  # other scripts: a "rows" mapping of before/after
        if name in ("kernel", "uncertainty", "pipeline") or not isinstance(doc, dict):
            continue
        rows = doc.get("rows")
        for key, v in rows.items() if isinstance(rows, dict) else ():
            if isinstance(v, dict) and "after" in v:
                out.append((f"{name} {key}", v.get("before"), v["after"], v.get("unit", "")))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--baseline", default="cdc3cb0",
                   help="git ref of the code before (default: cdc3cb0, the start of issue 26)")
    p.add_argument("--sections", nargs="+", default=["kernel", "uncertainty", "pipeline",
                                                     "others"])
    p.add_argument("--models", nargs="+", default=["consistent", "printed"])
    p.add_argument("--kernel-sizes", type=int, nargs="+", default=[1_000, 100_000, 1_000_000])
    p.add_argument("--uq-sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    p.add_argument("--uq-baseline-sizes", type=int, nargs="*", default=[10_000, 100_000])
    p.add_argument("--out", default="results/benchmarks/run_all.json")
    a = p.parse_args(argv)
    results = {"baseline": a.baseline, "load_average_start": os.getloadavg()}
    with tempfile.TemporaryDirectory(prefix="cyclimb-run-all-") as tmp:
        before = export(a.baseline, Path(tmp))
        if "kernel" in a.sections:
            results["kernel"] = kernel(before, a.kernel_sizes, a.models)
        if "uncertainty" in a.sections:
            results["uncertainty"] = _json(
                [sys.executable, str(HERE / "bench_uncertainty.py"), "--baseline", a.baseline,
                 "--sizes", *map(str, a.uq_sizes), "--baseline-sizes",
                 *map(str, a.uq_baseline_sizes)])
        if "pipeline" in a.sections:
            results["pipeline"] = _json([sys.executable, str(HERE / "bench_pipeline.py"),
                                         "--baseline", a.baseline])
        if "others" in a.sections:
            for script in sorted(HERE.glob("bench_*.py")):
                if script.name in OWN or "--baseline" not in script.read_text():
                    continue
                results[script.stem.removeprefix("bench_")] = _json(
                    [sys.executable, str(script), "--baseline", a.baseline])
    results["load_average_end"] = os.getloadavg()
    out = REPO / a.out
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=1) + "\n")
    json.dump(results, sys.stdout, indent=1)
    print()
    print(f"\n{'row':58s} {'before':>10s} {'after':>10s} {'ratio':>7s}")
    for name, b, af, unit in table(results):
        ratio = f"{b / af:7.2f}" if b and af else "       "
        bs = f"{b:10.4g}" if b is not None else f"{'-':>10s}"
        print(f"{name:58s} {bs} {af:10.4g} {ratio} {unit}")


if __name__ == "__main__":
    main()
