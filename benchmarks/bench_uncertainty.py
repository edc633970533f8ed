"""Benchmark of the Monte Carlo and the Sobol analysis, before and after (run on demand).

    python benchmarks/bench_uncertainty.py [--sizes 10000 100000 1000000]
        [--baseline REF] [--baseline-sizes 10000 100000] [--jobs 2] [--models consistent]

For each size n and each code version (``--baseline``, a git ref exported with ``git
archive`` into a temporary folder, and this checkout) it runs, in a fresh process with that
version on ``PYTHONPATH``:

- an n-sample Monte Carlo split over ``--jobs`` processes (chunks of at most 50,000
  samples), merged, with the claim probabilities;
- a Sobol analysis with about n model runs (base N = the power of 2 nearest n / (d + 2)),
  model runs over ``--jobs`` processes where the version supports it (``jobs=``).

It reports wall time, CPU time (all processes: the load-independent figure on a shared
machine), peak resident memory (the largest process) and the before/after ratios, and
checks that both versions give the same claim probabilities and Sobol indices (to 1e-9).
Sizes missing from ``--baseline-sizes`` are timed for this checkout only (the old
code takes 5 and 16 minutes at 10^6). Writes a CSV (``--out``) and prints JSON.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]



def _config(root: Path) -> dict:
    """The uncertainty settings of the checkout ``root``: config/uncertainty.yaml where it
    still exists (an older baseline), else the config.yaml block with the grids it shares
    with the sweeps (cyclimb.app.config_check.uncertainty_settings)."""
    import yaml

    old = root / "config" / "uncertainty.yaml"
    if old.exists():
        return yaml.safe_load(old.read_text())["uncertainty"]
    cfg = yaml.safe_load((root / "config" / "config.yaml").read_text())
    if "uncertainty" not in cfg:
        raise SystemExit(f"no uncertainty block in {root}/config")
    from cyclimb.app.config_check import uncertainty_settings

    return uncertainty_settings(cfg)


def _chunk(args):
    cfg, model, start, stop = args
    import numpy as np

    from cyclimb.studies import uncertainty as uq

    arr = uq.run(uq.read_inputs(cfg["inputs"]), uq.conditions_from_config(cfg), cfg["claims"],
                 model=model, seed=cfg["monte_carlo"]["seed"], start=start, stop=stop,
                 batch=cfg["monte_carlo"]["batch"])
    f = tempfile.NamedTemporaryFile(suffix=".npy", delete=False)
    np.save(f, arr, allow_pickle=False)
    f.close()
    return f.name, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def worker(root: Path, task: str, model: str, n: int, jobs: int) -> dict:
    """One measurement in this process (``cyclimb`` imported from ``root``)."""
    import numpy as np

    from cyclimb.studies import sensitivity as sa
    from cyclimb.studies import uncertainty as uq

    cfg = _config(root)
    t0 = time.perf_counter()
    if task == "monte_carlo":
        n_chunks = max(jobs, -(-n // 50_000))
        bounds = [uq.chunk_bounds(n, n_chunks, k) for k in range(n_chunks)]
        with ProcessPoolExecutor(jobs) as pool:
            done = list(pool.map(_chunk, [(cfg, model, a, b) for a, b in bounds]))
        arr = uq.merge(np.load(f) for f, _ in done)
        for f, _ in done:
            os.unlink(f)
        claims = uq.summarise_claims(arr, model=model)
        wall = time.perf_counter() - t0
        values = dict(zip(claims["claim"], claims["probability"], strict=True))
        rss = max(r for _, r in done)
        runs = n
    else:
        specs = uq.model_inputs(uq.read_inputs(cfg["inputs"]), model)
        fixed = cfg["sensitivity"]["fixed"].get(model, {})
        d = sum(s.varies for s in sa.fix_inputs(specs, fixed))
        n_base = int(2 ** round(np.log2(n / (d + 2))))
        kw = {"jobs": jobs} if "jobs" in inspect.signature(sa.sobol).parameters else {}
        res = sa.sobol(uq.read_inputs(cfg["inputs"]), uq.conditions_from_config(cfg),
                       model=model, n_base=n_base, seed=cfg["sensitivity"]["seed"], fixed=fixed,
                       num_resamples=cfg["sensitivity"]["num_resamples"], **kw)
        wall = time.perf_counter() - t0
        t = res.table
        values = {f"{r.output}:{r.input}:{k}": float(getattr(r, k))
                  for r in t.itertuples() for k in ("S1", "ST")}
        rss = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
                  resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss) / 1024
        runs = res.n_runs
        jobs = kw.get("jobs", 1)
    me, kids = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    cpu = me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime
    return {"task": task, "model": model, "n": n, "model_runs": runs, "jobs": jobs,
            "wall_s": wall, "cpu_s": cpu, "peak_rss_MiB": rss, "values": values}


def measure(root: Path, task, model, n, jobs) -> dict:
    env = dict(os.environ, PYTHONPATH=str(root))
    out = subprocess.run([sys.executable, __file__, "--worker", str(root), task, model, str(n),
                          str(jobs)], capture_output=True, text=True, env=env, cwd=root)
    if out.returncode != 0:
        raise SystemExit(f"{task} {model} {n} at {root} failed:\n{out.stderr[-3000:]}")
    return json.loads(out.stdout.splitlines()[-1])


def export(ref: str, dest: Path) -> Path:
    archive = subprocess.run(["git", "archive", ref], cwd=REPO, capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    return dest


def same(a: dict, b: dict, tol=1e-9) -> bool:
    import math

    return a.keys() == b.keys() and all(
        (math.isnan(a[k]) and math.isnan(b[k])) or abs(a[k] - b[k]) <= tol for k in a)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    p.add_argument("--baseline", default="63ed751",
                   help="git ref of the code before (default: 63ed751, before the kernel; "
                        "benchmarks/README.md)")
    p.add_argument("--baseline-sizes", type=int, nargs="*", default=[10_000, 100_000])
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--models", nargs="+", default=["consistent"])
    p.add_argument("--out", default="results/uncertainty/benchmark.csv")
    p.add_argument("--worker", nargs=5, help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if a.worker:
        root, task, model, n, jobs = a.worker
        print(json.dumps(worker(Path(root), task, model, int(n), int(jobs))))
        return
    rows = []
    with tempfile.TemporaryDirectory(prefix="cyclimb-baseline-") as tmp:
        versions = {"after": REPO}
        if a.baseline_sizes:
            versions["before"] = export(a.baseline, Path(tmp))
        for n in a.sizes:
            for model in a.models:
                for task in ("monte_carlo", "sobol"):
                    row = {}
                    for version, root in versions.items():
                        if version == "before" and n not in a.baseline_sizes:
                            continue
                        row[version] = measure(root, task, model, n, a.jobs)
                        print(json.dumps({k: v for k, v in row[version].items()
                                          if k != "values"} | {"version": version}),
                              file=sys.stderr, flush=True)
                    r = {"task": task, "model": model, "n": n,
                         "model_runs": row["after"]["model_runs"],
                         "after_s": row["after"]["wall_s"],
                         "after_cpu_s": row["after"]["cpu_s"],
                         "after_peak_rss_MiB": row["after"]["peak_rss_MiB"],
                         "after_jobs": row["after"]["jobs"]}
                    if "before" in row:
                        r |= {"before_s": row["before"]["wall_s"],
                              "before_cpu_s": row["before"]["cpu_s"],
                              "before_peak_rss_MiB": row["before"]["peak_rss_MiB"],
                              "before_jobs": row["before"]["jobs"],
                              "speedup": row["before"]["wall_s"] / row["after"]["wall_s"],
                              "same_results": same(row["before"]["values"],
                                                   row["after"]["values"])}
                    rows.append(r)
    import pandas as pd

    from cyclimb import io

    io.write_csv(pd.DataFrame(rows), REPO / a.out)
    json.dump({"load_average": os.getloadavg(), "rows": rows}, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
