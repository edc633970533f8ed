"""numba's on-disk cache of the compiled kernel, shared by a test session and its copies.

:mod:`cyclimb.model.kernel` is compiled with ``@njit(cache=True)``: numba writes each
compiled function to ``cyclimb/model/__pycache__`` (an index ``.nbi`` and code ``.nbc``
per function) and a later process loads it instead of compiling (about 0.7 CPU-s instead
of about 20 CPU-s for the four kernels). numba keys an entry on the sha256 of the source
file and the function's bytecode, not on the file's path, so the entries of the working
tree are valid in a copy of its tracked files and stale ones are ignored (compiled
again). In a fresh clone the cache is empty: without :func:`warm` the test session and
every job of the background pipeline that starts before another has written an entry
would each compile the same functions.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

#: Where numba keeps the kernel's compiled functions, relative to the project root.
CACHE_GLOB = "cyclimb/**/__pycache__/*.nb[ic]"


#: The kernels the reduced pipeline's jobs compile, per model: one condition and several
#: (numba compiles each array layout apart: a (1, n) parameter matrix is C-contiguous, an
#: (N, n) one Fortran-ordered), on one thread.
CONDITIONS = ([64.0], [50.0, 64.0])


def warm(model: str) -> None:
    """Compile (or load from the cache) the kernels of ``model`` that the pipeline runs,
    in this process: numba writes them to the cache of the tree ``cyclimb`` is
    imported from."""
    from cyclimb.model import solve

    for rpm in CONDITIONS:
        solve(rpm, saddle_pct=80.0, model=model, n_angles=8, parallel=False)


def start_warming(root: Path, env: dict) -> list[subprocess.Popen]:
    """Warm the cache of the project at ``root``: one child process per model (the two
    compile on both cores at once, about 10 s; a warm cache loads in about 1 s)."""
    code = "import sys; from tests.workflow.kernel_cache import warm; warm(sys.argv[1])"
    return [subprocess.Popen([sys.executable, "-c", code, model], cwd=root,
                             env={**env, "PYTHONPATH": str(root)})
            for model in ("printed", "consistent")]


def copy_into(src: Path, dest: Path) -> int:
    """Copy the cache files of the project at ``src`` into the copy at ``dest`` (same
    relative paths); returns how many."""
    files = sorted(src.glob(CACHE_GLOB))
    for f in files:
        target = dest / f.relative_to(src)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(f, target)
    return len(files)
