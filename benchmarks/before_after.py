"""What the step benchmarks share: the "before" version's tree, and the before/after table.

``export(rev, dest)`` writes a commit's ``cyclimb`` package and ``data/`` folder with ``git
archive`` into ``dest`` (created), so that a subprocess with ``PYTHONPATH=dest`` runs that
version's code on that version's data. ``clone(ref, dest)`` makes a fresh ``git clone`` at
``ref``, beside a link to ``../shared`` when there is one. ``print_table`` prints the
Markdown table of rows ``{name: {"before", "after", "unit"}}`` and the tables whose bytes
differ, to stderr.
"""

from __future__ import annotations

import subprocess
import sys
import tarfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def export(rev: str, dest: Path, paths: tuple[str, ...] = ("cyclimb", "data")) -> Path:
    """Extract ``paths`` of commit ``rev`` of this repository into the new folder ``dest``."""
    dest.mkdir(parents=True)
    archive = dest / "src.tar"
    with archive.open("wb") as fh:
        subprocess.run(["git", "-C", str(ROOT), "archive", rev, *paths], stdout=fh, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(dest, filter="data")
    return dest


def clone(ref: str, dest: Path) -> Path:
    """A fresh clone of this repository checked out at ``ref`` in ``dest``, with
    ``dest/../shared`` linked to this checkout's ``../shared`` when it exists."""
    subprocess.run(["git", "clone", "-q", "--no-checkout", str(ROOT), str(dest)], check=True)
    subprocess.run(["git", "-C", str(dest), "checkout", "-q", ref], check=True)
    shared = (ROOT.parent / "shared").resolve()
    if shared.exists():
        (dest.parent / "shared").symlink_to(shared)
    return dest


def print_table(first: str, used: str, rows: dict, differing: list[str] | None,
                ratio: str = ".2f"):
    """The before/after Markdown table (first column ``first``) and, unless ``differing``
    is None, the tables whose bytes differ."""
    err = sys.stderr
    print(f"| {first} | before {used} | after | before/after |", file=err)
    print("| --- | --- | --- | --- |", file=err)
    for name, r in rows.items():
        print(f"| {name} [{r['unit']}] | {r['before']:.3g} | {r['after']:.3g} | "
              f"{r['before'] / r['after']:{ratio}} x |", file=err)
    if differing is not None:
        print(f"tables whose bytes differ: {', '.join(differing) or 'none'}", file=err)
