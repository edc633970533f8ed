"""numba's on-disk cache of the compiled functions, shared by a test session and its copies.

The compiled functions (``@njit(cache=True)``: :mod:`cyclimb.model.kernel`,
:mod:`cyclimb.studies.affine`, :mod:`cyclimb.studies.sensitivity`) are kept in
``__pycache__`` beside their sources, an index ``.nbi`` and code ``.nbc`` per function; a
later process loads them instead of compiling. numba keys an entry on the sha256 of the
source file and the function's bytecode, not on the file's path, so the entries of the
working tree are valid in a copy of its tracked files, and stale ones are ignored
(compiled again). In a fresh clone the cache is empty: without :func:`start_warming` the
test session and every job of the background pipeline that starts before another has
written an entry would each compile the same functions.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

#: Where numba keeps the compiled functions, relative to the project root.
CACHE_GLOB = "cyclimb/**/__pycache__/*.nb[ic]"


def start_warming(root: Path, env: dict) -> subprocess.Popen:
    """Fill the cache of the project at ``root`` (``python -m cyclimb.studies.warm``, one
    thread, as the pipeline and ``make test`` call the kernel) in a child process."""
    return subprocess.Popen([sys.executable, "-m", "cyclimb.studies.warm"], cwd=root,
                            env={**env, "PYTHONPATH": str(root)}, stdout=subprocess.DEVNULL)


def copy_into(src: Path, dest: Path) -> int:
    """Copy the cache files of the project at ``src`` into the copy at ``dest`` (same
    relative paths); returns how many."""
    files = sorted(src.glob(CACHE_GLOB))
    for f in files:
        target = dest / f.relative_to(src)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(f, target)
    return len(files)
