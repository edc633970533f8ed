"""The report's files on disk, and the error a failed compile raises.

Files are rewritten only when their content changes, so Sphinx rereads only changed pages
and a rebuild from the same inputs touches nothing.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from cyclimb import io


class ReportBuildError(RuntimeError):
    """A compiler failed or warned (in strict mode)."""


def write_if_changed(path: Path, data: str | bytes) -> bool:
    """Write ``data`` to ``path`` unless it already holds exactly that; True if written."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if path.exists() and path.read_bytes() == raw:
        return False
    with io.atomic_path(path, parents=True) as tmp:
        tmp.write_bytes(raw)
    return True


def copy_if_changed(source: Path, target: Path) -> None:
    if target.exists() and target.stat().st_size == source.stat().st_size \
            and target.read_bytes() == source.read_bytes():
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, target)
