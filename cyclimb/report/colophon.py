"""Provenance of a report build: commit, build date, configuration, packages, input hashes.

Everything here is read from the checkout and the running environment, or passed by the
pipeline (its effective configuration), never typed in, so the colophon of the report
states exactly what it was built from.
"""

from __future__ import annotations

import datetime as dt
import importlib.metadata
import os
import subprocess
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import yaml

from cyclimb import io


def _git(root: Path, *args: str, strip: bool = True) -> str | None:
    try:
        out = subprocess.run(["git", "-C", str(root), *args], capture_output=True,
                             text=True, check=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if strip else out.stdout


def git_commit(root: str | os.PathLike) -> str | None:
    """Full hash of ``HEAD`` of the checkout at ``root``; None outside a git checkout."""
    root = Path(root)
    top = _git(root, "rev-parse", "--show-toplevel")
    if top is None or Path(top).resolve() != root.resolve():
        return None  # a folder inside some other repository is not "this" checkout
    return _git(root, "rev-parse", "HEAD")


def git_dirty(root: str | os.PathLike, paths: Iterable[str] = ()) -> list[str]:
    """Tracked files under ``paths`` (all if empty) that differ from ``HEAD``."""
    # unstripped: each line is "XY path", and " M README.md" starts with a space
    out = _git(Path(root), "status", "--porcelain", "--untracked-files=no", "--", *paths,
               strip=False)
    return [line[3:] for line in (out or "").splitlines() if line.strip()]


def build_epoch(root: str | os.PathLike) -> tuple[int | None, str]:
    """Build time [s since 1970-01-01 UTC] and where it came from.

    ``SOURCE_DATE_EPOCH`` if set (reproducible-builds.org), else the commit date of
    ``HEAD`` (``git log -1 --format=%ct``), else None: the report says it is not known
    rather than stamping the wall clock, so rebuilding an unchanged tree is byte-stable.
    """
    env = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if env:
        return int(env), "SOURCE_DATE_EPOCH"
    if git_commit(root) is not None:
        ct = _git(Path(root), "log", "-1", "--format=%ct")
        if ct:
            return int(ct), "commit date of HEAD (git log -1 --format=%ct)"
    return None, "not known (no SOURCE_DATE_EPOCH and not a git checkout)"


def format_epoch(epoch: int | None) -> str:
    """ISO 8601 UTC date-time of ``epoch``, or ``'not known'``."""
    if epoch is None:
        return "not known"
    return dt.datetime.fromtimestamp(epoch, dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


def package_versions() -> pd.DataFrame:
    """Every installed distribution and its version (importlib.metadata), sorted by name."""
    seen: dict[str, str] = {}
    for dist in importlib.metadata.distributions():
        name = dist.metadata.get("Name")
        if name:
            seen.setdefault(name.lower().replace("_", "-"), dist.version)
    return pd.DataFrame(sorted(seen.items()), columns=["package", "version"])


def input_hashes(root: str | os.PathLike, paths: Iterable[str | os.PathLike]) -> pd.DataFrame:
    """sha256 and size of each file, with paths relative to ``root``, sorted by path."""
    root = Path(root)
    rows = []
    for p in sorted({Path(p) for p in paths}):
        full = p if p.is_absolute() else root / p
        rows.append({"file": full.relative_to(root).as_posix(), "bytes": full.stat().st_size,
                     "sha256": io.sha256(full)})
    return pd.DataFrame(rows, columns=["file", "bytes", "sha256"])


@dataclass(frozen=True)
class Colophon:
    """What a report was built from.

    Attributes
    ----------
    commit : str or None
        Git commit of the checkout (None outside git).
    dirty : tuple of str
        Tracked files differing from that commit when the report was built.
    epoch : int or None
        Build date [s since epoch, UTC]; see `build_epoch`.
    epoch_source : str
        Where ``epoch`` came from.
    config : dict
        The pipeline configuration the report was built with (empty if none): Snakemake's
        effective ``config`` when the pipeline passed it, else ``config/config.yaml``.
    config_files : tuple of str
        Where ``config`` came from, in the order they were merged (each overrides the
        ones before it, key by key): files relative to the checkout, and ``"--config"``
        for values given on Snakemake's command line.
    config_given : bool
        True if the pipeline passed ``config``; False if none was passed (`build` called
        by hand) and ``config/config.yaml`` was read instead.
    packages : pandas.DataFrame
        Columns ``package, version``.
    inputs : pandas.DataFrame
        Columns ``file, bytes, sha256``.
    """

    commit: str | None
    dirty: tuple[str, ...]
    epoch: int | None
    epoch_source: str
    config: dict
    config_files: tuple[str, ...]
    config_given: bool
    packages: pd.DataFrame
    inputs: pd.DataFrame

    @property
    def date(self) -> str:
        return format_epoch(self.epoch)

    @property
    def config_yaml(self) -> str:
        """``config`` as YAML, keys sorted (the same text for the same values)."""
        return config_yaml(self.config)


def config_yaml(config: Mapping) -> str:
    """``config`` as YAML with sorted keys, lists of plain values on one line."""
    return yaml.safe_dump(dict(config), sort_keys=True, default_flow_style=None,
                          allow_unicode=True, width=88) if config else ""


def colophon(root: str | os.PathLike, inputs: Iterable[str | os.PathLike], *,
             config: Mapping, config_files: Sequence[str] = (),
             config_given: bool = True) -> Colophon:
    """Collect the `Colophon` of a build of the checkout at ``root`` with ``config``.

    ``config``, ``config_files`` and ``config_given`` are as in `Colophon`
    (`cyclimb.report.blocks.Context` has them).
    """
    root = Path(root)
    epoch, source = build_epoch(root)
    commit = git_commit(root)
    return Colophon(
        commit=commit,
        dirty=tuple(git_dirty(root)) if commit else (),
        epoch=epoch,
        epoch_source=source,
        config=dict(config),
        config_files=tuple(config_files),
        config_given=config_given,
        packages=package_versions(),
        inputs=input_hashes(root, inputs),
    )


#: The licence of what the pipeline generates (figures, tables, the report's own text); the
#: code's is the ``license`` of CITATION.cff (LICENSE). Quotations of the thesis stay the
#: thesis's, measured data keep their sources' licences (data/external_sources.csv).
OUTPUT_LICENCE = "CC-BY-4.0"


@dataclass(frozen=True)
class Citation:
    """How to cite the software, as its ``CITATION.cff`` (Citation File Format 1.2.0) says.

    Attributes
    ----------
    message : str
        The file's ``message`` to the reader.
    software : str
        The software itself, one line: authors, title, version, type.
    references : tuple of str
        Each entry of ``references`` (the thesis it reproduces), one line each.
    licence : str
        The software's ``license`` (SPDX identifier), or ``"not stated"``.
    """

    message: str
    software: str
    references: tuple[str, ...]
    licence: str


def _names(authors: Sequence[Mapping] | None) -> str:
    """CFF persons as ``family, given`` and entities by ``name``, joined by semicolons."""
    names = []
    for a in authors or []:
        if a.get("family-names"):
            family = " ".join(p for p in (a.get("name-particle"), a["family-names"]) if p)
            names.append(f"{family}, {a['given-names']}" if a.get("given-names") else family)
        elif a.get("name"):
            names.append(str(a["name"]))
    return "; ".join(names) or "authors not stated"


def _entry(work: Mapping) -> str:
    """One CFF work (the root or a reference) as one line; only the fields it states.

    The title is quoted (it may start in lower case, as ``cyclimb`` does).
    """
    year = work.get("year") or str(work.get("date-released") or "")[:4]
    bits = [f"{_names(work.get('authors'))}" + (f" ({year})." if year else "."),
            f"\u201c{str(work['title']).rstrip('.')}.\u201d"]
    if work.get("version"):
        bits.append(f"Version {work['version']}.")
    kind = " ".join(str(k) for k in (work.get("thesis-type"), work.get("type")) if k)
    place = (work.get("institution") or {}).get("name")
    bits.append(f"[{kind}]" + (f", {place}." if place else "."))
    if work.get("doi"):
        bits.append(f"doi:{work['doi']}")
    elif work.get("url") or work.get("repository-code"):
        bits.append(str(work.get("url") or work["repository-code"]))
    return " ".join(bits)


def citation(text: str) -> Citation:
    """Read how to cite the software from the text of its ``CITATION.cff``.

    The software's line is built from the file's root fields (``authors``, ``title``,
    ``version``, ``type``, ``doi`` or ``url``), each reference's from its own; a field the
    file does not state is left out, never filled in.
    """
    cff = yaml.safe_load(text) or {}
    if not isinstance(cff, Mapping) or not cff.get("title"):
        raise ValueError("CITATION.cff has no title: not a Citation File Format file")
    root = {**cff, "type": cff.get("type", "software")}
    licence = cff.get("license")
    licences = [str(x) for x in ([licence] if isinstance(licence, str) else licence or [])]
    return Citation(
        message=str(cff.get("message", "")).strip(),
        software=_entry(root),
        references=tuple(_entry(ref) for ref in cff.get("references") or []),
        licence=" or ".join(licences) if licences else "not stated",
    )
