"""Benchmark of the joint-moment kernel: the numpy reference against the fused numba kernel.

Run on demand (``make bench`` or ``python benchmarks/bench_model.py``), never in the tests.
For each case (:data:`ENGINES`: ``solve(..., engine='numpy')``, the code before issue 14;
``solve``'s default kernel, on numba's threads from 2^20 points; the kernel on one thread;
``solve_reduced(..., reduce='mean_abs')``, the averages without the profiles) and model it
times 10^3 and 10^5 conditions x 72 crank angles in one
call and 10^6 conditions in chunks (``--chunk``, bounded memory), each case in a fresh
process so that its peak resident memory is its own. Conditions are drawn (seeded) from the
thesis ranges: 5-130 rpm, 0-5 m/s^2, 72-80 % saddle (reachable under both models),
friction 0-0.05. Times are the minimum of ``--repeat`` calls (the machine is shared), after
one warm-up call (numba's compile or cache load, reported separately as ``first_call_s``);
the best repeat's CPU time is split into user time (the arithmetic) and system time (mostly
the page faults of fresh output arrays, which vary with the machine's memory state).
Prints one JSON document with every case and the numpy/numba ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np

SIZES = (1_000, 100_000, 1_000_000)


def conditions(n, rng):
    return (rng.uniform(5, 130, n), rng.uniform(0, 5, n), rng.uniform(72, 80, n),
            rng.uniform(0, 0.05, n))


#: Cases: ``numpy`` the reference, ``numba`` ``solve``'s default (numba's threads from 2^20
#: points in the code that has them), ``numba-1t`` one thread, ``mean_abs`` the kernel's
#: averages without profiles (``solve_reduced``; only in code that has it).
ENGINES = ("numpy", "numba", "numba-1t", "mean_abs")
#: Also available (``--engines``): ``total-1t``, the three total moments on one thread
#: (``solve_reduced(reduce='total', parallel=False)``, what the uncertainty study calls).
EXTRA_ENGINES = ("total-1t",)


def case(engine, model, n, chunk, repeat):
    """One case in this process: first-call time and best time per crank-angle point."""
    t0 = time.perf_counter()
    from cyclimb.model import solve

    import_s = time.perf_counter() - t0
    if engine in ("mean_abs", "total-1t"):
        from cyclimb.model import solve_reduced

        kw1 = {"reduce": "mean_abs"} if engine == "mean_abs" else {"reduce": "total",
                                                                   "parallel": False}

        def call(*c, **kw):
            return solve_reduced(*c, **kw, **kw1)
    else:
        kw1 = {"parallel": False} if engine == "numba-1t" else {}

        def call(*c, **kw):
            return solve(*c, engine="numpy" if engine == "numpy" else "numba", **kw, **kw1)
    t0 = time.perf_counter()
    call(64.0, 0.0, 75.0, model=model)
    first = time.perf_counter() - t0
    best = best_cpu = np.inf
    for _ in range(repeat):
        rng = np.random.default_rng(0)
        r0 = resource.getrusage(resource.RUSAGE_SELF)
        t0, c0 = time.perf_counter(), time.process_time()
        for start in range(0, n, chunk):
            res = call(*conditions(min(chunk, n - start), rng), model=model,
                       on_unreachable="mask")
            if n > chunk and engine not in ("mean_abs", "total-1t"):
                np.nansum(res.mean_abs("knee"))  # keep only a reduction
            del res
        best = min(best, time.perf_counter() - t0)
        cpu = time.process_time() - c0
        if cpu < best_cpu:  # split of the best repeat: user (arithmetic) and system (page
            r1 = resource.getrusage(resource.RUSAGE_SELF)  # faults of the output arrays)
            user, system = r1.ru_utime - r0.ru_utime, r1.ru_stime - r0.ru_stime
        best_cpu = min(best_cpu, cpu)
    # CPU time of all the process's threads: on a shared machine the steadier figure.
    return {"engine": engine, "model": model, "conditions": n, "points": n * 72,
            "chunk": min(chunk, n), "import_s": import_s, "first_call_s": first,
            "seconds": best, "ns_per_point": 1e9 * best / (n * 72),
            "cpu_seconds": best_cpu, "cpu_ns_per_point": 1e9 * best_cpu / (n * 72),
            "user_ns_per_point": 1e9 * user / (n * 72),
            "system_ns_per_point": 1e9 * system / (n * 72),
            "peak_rss_MB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--models", nargs="+", default=["consistent", "printed"])
    p.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    p.add_argument("--chunk", type=int, default=20_000,
                   help="conditions per call above 10^5 (10^6 runs in chunks)")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--engines", nargs="+", default=list(ENGINES),
                   choices=ENGINES + EXTRA_ENGINES)
    p.add_argument("--case", nargs=3, metavar=("ENGINE", "MODEL", "N"), help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    np.seterr(all="ignore")
    if a.case:
        engine, model, n = a.case[0], a.case[1], int(a.case[2])
        chunk = n if n <= 100_000 else a.chunk
        print(json.dumps(case(engine, model, n, chunk, a.repeat if n < 10**6 else 1)))
        return
    rows = []
    for model in a.models:
        for n in a.sizes:
            for engine in a.engines:
                out = subprocess.run([sys.executable, __file__, "--case", engine, model, str(n),
                                      "--chunk", str(a.chunk), "--repeat", str(a.repeat)],
                                     capture_output=True, text=True, check=True,
                                     env=dict(os.environ))
                rows.append(json.loads(out.stdout.splitlines()[-1]))
                print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    ratios = []
    for model in a.models:
        for n in a.sizes:
            r = {x["engine"]: x for x in rows if x["model"] == model and x["conditions"] == n}
            row = {"model": model, "conditions": n}
            for e, x in r.items():
                row[f"{e}_ns_per_point"] = x["ns_per_point"]
                row[f"{e}_cpu_ns_per_point"] = x["cpu_ns_per_point"]
                row[f"{e}_peak_rss_MB"] = x["peak_rss_MB"]
                if "numpy" in r and e != "numpy":
                    row[f"{e}_speedup_vs_numpy"] = r["numpy"]["seconds"] / x["seconds"]
            ratios.append(row)
    json.dump({"load_average": os.getloadavg(), "cases": rows, "ratios": ratios}, sys.stdout,
              indent=1)
    print()


if __name__ == "__main__":
    main()
