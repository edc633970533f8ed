"""Fill numba's on-disk cache with every compiled function the pipeline and the tests call.

``python -m cyclimb.studies.warm [--threads]``

The compiled functions (``@njit(cache=True)``: the joint-moment kernel of
:mod:`cyclimb.model.kernel`, :mod:`cyclimb.studies.affine`'s averages and
:mod:`cyclimb.studies.sensitivity`'s bootstrap sums) are compiled on first call and kept in
``__pycache__`` beside their sources. In a fresh clone that cache is empty, so without this
step the first process that solves pays the compile (several CPU-seconds), and the first
jobs of a clean pipeline or the first tests compile the same functions side by side. Each
function is called once here on a tiny input of the types its callers pass, so each has
its one specialisation in the cache afterwards; a later call only loads it. Running it again
with a full cache takes about a second (the loads).

``--threads`` also compiles the threaded kernels (``solve(..., parallel=True)``: the
benchmarks and the tests marked ``slow``); the pipeline's grids and ``make test`` stay on
one thread and do not need them.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from cyclimb.model import solve, solve_reduced
from cyclimb.studies import affine, sensitivity

#: Both models' kernels (each its own compiled functions).
MODELS = ("consistent", "printed")


def warm(threads: bool = False) -> list[tuple[str, float]]:
    """Call every cached compiled function once; returns (step, CPU seconds) per step."""
    steps = []

    def step(name, fn):
        t0 = time.process_time()
        fn()
        steps.append((name, time.process_time() - t0))

    for model in MODELS:
        # the reach checks, the kernel (every output mode shares one specialisation)
        step(f"kernel {model}", lambda m=model: (
            solve(64.0, 0.0, 75.0, model=m, parallel=False),
            solve_reduced(64.0, 0.0, 75.0, model=m, reduce="mean_abs", parallel=False)))
        if threads:
            step(f"threaded kernel {model}",
                 lambda m=model: solve(64.0, 0.0, 75.0, model=m, parallel=True))
    m = np.ones((2, 8))
    step("affine averages", lambda: (
        affine.mean_abs_affine(m, m, np.ones(3)),
        affine.first_upward_crossings(m, m, m[None], m[None], np.arange(3.0)),
        affine.mean_abs_columns(np.ones((1, 2, 3, 8)), [0, 2])))
    prob = {"num_vars": 2, "names": ["a", "b"], "bounds": [[0.0, 1.0]] * 2}
    y = np.arange(4.0 * 8)  # N = 8 model runs of N (d + 2)
    step("Sobol bootstrap", lambda: sensitivity.saltelli_indices(
        prob, y, num_resamples=4, conf_level=0.95, seed=1))
    return steps


def main(argv=None) -> None:
    p = argparse.ArgumentParser(prog="python -m cyclimb.studies.warm", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--threads", action="store_true",
                   help="also compile the threaded kernels (parallel=True)")
    a = p.parse_args(argv)
    steps = warm(threads=a.threads)
    total = sum(s for _, s in steps)
    print(f"numba cache filled: {len(steps)} steps, {total:.1f} CPU-s "
          f"({', '.join(f'{n} {s:.1f}' for n, s in steps)})")


if __name__ == "__main__":
    main()
