"""External measured pedal data: fetch with checksum, load as tidy tables.

Public data sets of measured pedal loads (listed with address, sha256 and licence in
``data/external_sources.csv``) for driving the five-bar model with real pedal forces,
as Hull & Jorge (1985) drove theirs, instead of the thesis's synthetic 500 N force.
They are never copied into the repository: :func:`fetch` downloads them from their
pinned public address into a cache inside the project (``.cache/external/``, see
:func:`default_cache`), or takes them from a local mirror folder (:func:`resolve_mirror`:
the config value ``external_mirror`` or the environment variable
``CYCLIMB_EXTERNAL_MIRROR``, which CI and the tests set), and always checks the sha256.

Glossary
--------
crank_angle_deg : crank angle [deg], 0-360 at 1 deg (Park & Caldwell).
cycle_fraction : fraction of one crank cycle [-], 0-1 in 101 samples (Kautz et al.);
    where the cycle starts (top dead centre or not) is not stated in the source.
ap_force_*_N, vertical_force_*_N : left-pedal anterior-posterior and vertical force [N].
pedal_angle_*_deg : pedal angle [deg].
normal_force_N, tangential_force_N : pedal force normal / tangential to the pedal [N].
"""

from __future__ import annotations

import os
import tempfile
import urllib.error
import urllib.request
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.io.files import REPO_DIR, data_dir, sha256
from cyclimb.io.schema import Column, TableSchema

MIRROR_ENV = "CYCLIMB_EXTERNAL_MIRROR"
"""Environment variable naming a local mirror folder (set by ``.ci/run`` and the tests)."""


def default_cache() -> Path:
    """Download cache inside the project: ``$CYCLIMB_CACHE``, else ``<project>/.cache``.

    The project is the folder holding ``data/`` (:func:`cyclimb.io.files.data_dir`; the
    Snakefile points both at its own folder). Files go to ``<cache>/external/<relative_path>``;
    nothing is written to the home folder.
    """
    env = os.environ.get("CYCLIMB_CACHE", "").strip()
    if env:
        return Path(env)
    data = data_dir()
    return data.parent / ".cache" if data.name == "data" else REPO_DIR / ".cache"


def resolve_mirror(value: str | os.PathLike | None = None, *,
                   root: str | os.PathLike = ".") -> Path | None:
    """The mirror folder to read external files from, or None to download them.

    ``value`` (the config's ``external_mirror``, relative to ``root``) if it is not empty,
    else ``$CYCLIMB_EXTERNAL_MIRROR`` if set, else None. The path is made absolute, since
    the notebooks run in another folder.
    """
    text = "" if value is None else str(value).strip()
    if not text:
        text = os.environ.get(MIRROR_ENV, "").strip()
        root = "."
    if not text:
        return None
    return (Path(root) / text).resolve()

PARK_CALDWELL_COLUMNS = (
    "crank_angle_deg",
    "ap_force_mean_N", "ap_force_sd_N",
    "vertical_force_mean_N", "vertical_force_sd_N",
    "pedal_angle_mean_deg", "pedal_angle_sd_deg",
)
"""Column names of :func:`load_park_caldwell`, as in the mirror's CSV copy."""

_PARK_CALDWELL_FIELDS = (("ap_force", "APF_Two_L", "N"), ("vertical_force", "VF_Two_L", "N"),
                         ("pedal_angle", "Ang_Two_L", "deg"))


class ExternalDataUnavailable(RuntimeError):  # noqa: N818 (a public name the pipeline catches)
    """An external file cannot be obtained (offline, no mirror, or no public address).

    The pipeline catches this to skip validation against measured data and report why.
    """


class ChecksumError(ValueError):
    """A file's sha256 differs from the one recorded in ``external_sources.csv``."""


class MirrorError(ValueError):
    """A mirror folder was given and cannot serve a file: the folder does not exist, lacks
    the file, or holds it with another sha256. Never a reason to skip: the run stops."""


@dataclass(frozen=True)
class ExternalSource:
    """One row of ``data/external_sources.csv``.

    Attributes
    ----------
    id : str
        Identifier passed to :func:`fetch`.
    relative_path : str
        Path below the mirror (and the cache) folder.
    url : str
        Pinned public address; empty when the file is derived and has none.
    sha256 : str
        Expected lower-case hex sha256 of the file.
    reference : str
        Citation of the data.
    licence : str
        The licence the source states for the file (an SPDX identifier and how it applies),
        or ``"none stated"``; never inferred.
    licence_note : str
        Where the copy comes from and under which terms.
    """

    id: str
    relative_path: str
    url: str
    sha256: str
    reference: str
    licence: str
    licence_note: str


#: The columns of ``data/external_sources.csv``, checked when it is read.
SOURCES_SCHEMA = TableSchema("data/external_sources.csv", (
    Column("id", pattern=r"[a-z0-9_]+"),
    Column("relative_path"),
    Column("url", pattern=r"(https://\S+)?", empty=True),
    Column("sha256", pattern=r"[0-9a-f]{64}"),
    Column("reference"),
    Column("licence"),
    Column("licence_note"),
))


def sources(path: str | Path | None = None) -> tuple[ExternalSource, ...]:
    """Read the table of external files (default ``data/external_sources.csv``).

    Raises
    ------
    DataTableError
        Naming the file, line, column and value of a bad cell (:data:`SOURCES_SCHEMA`).
    """
    path = data_dir() / "external_sources.csv" if path is None else path
    frame = SOURCES_SCHEMA.read(path)
    names = [f.name for f in fields(ExternalSource)]
    return tuple(ExternalSource(**{k: rec[k] for k in names})
                 for rec in frame.to_dict(orient="records"))


def source(id: str, *, table: str | Path | None = None) -> ExternalSource:
    """Look up one external file by id; ``KeyError`` lists the known ids."""
    found = {s.id: s for s in sources(table)}
    if id not in found:
        raise KeyError(f"unknown external data id {id!r}; known: {', '.join(found)}")
    return found[id]


def _check(path: Path, src: ExternalSource) -> Path:
    actual = sha256(path)
    if actual != src.sha256:
        raise ChecksumError(
            f"{path}: sha256 {actual} does not match {src.sha256} recorded for "
            f"{src.id!r} in external_sources.csv; the file is corrupt or a different version"
        )
    return path


def check_mirror(mirror: str | os.PathLike, *, table: str | Path | None = None,
                 given_as: str = "mirror") -> None:
    """Every file of ``table`` is in ``mirror`` with its recorded sha256 (a derived file,
    one without a public address, may be absent).

    Raises
    ------
    MirrorError
        One line naming ``given_as`` (how the mirror was given, e.g. the config key) and
        the first folder or file that is missing or whose sha256 differs.
    """
    mirror = Path(mirror)
    if not mirror.is_dir():
        raise MirrorError(f"{given_as} {mirror}: no such folder; fix the path, or leave it "
                          f"empty (unset) to download the files")
    for src in sources(table):
        path = mirror / src.relative_path
        if not path.is_file():
            if not src.url:
                continue  # derived, never fetched by the pipeline: optional in a mirror
            raise MirrorError(f"{given_as} {mirror} has no {src.relative_path} ({src.id})")
        actual = sha256(path)
        if actual != src.sha256:
            raise MirrorError(f"{given_as}: {path}: sha256 {actual} does not match "
                              f"{src.sha256} recorded for {src.id!r} in external_sources.csv; "
                              f"the mirror's copy is corrupt or a different version")


def fetch(id: str, *, mirror: str | Path | None = None, cache_dir: str | Path | None = None,
          table: str | Path | None = None, timeout: float = 30.0) -> Path:
    """Return a local, checksum-verified path to an external data file.

    Parameters
    ----------
    id : str
        Identifier in ``external_sources.csv`` (e.g. ``"park_caldwell_mat"``).
    mirror : str or Path, optional
        Folder holding the files at their ``relative_path``. If given, the file is
        taken from there (not copied) and the network is never used.
    cache_dir : str or Path, optional
        Where downloads are kept, at ``cache_dir/external/<relative_path>``; default
        :func:`default_cache`. A cached file with the right sha256 is reused without
        downloading.
    table : str or Path, optional
        The table of external files; default ``data/external_sources.csv``.
    timeout : float, default 30
        Network timeout [s].

    Returns
    -------
    Path

    Raises
    ------
    MirrorError
        A mirror was given and its folder does not exist, it lacks the file, or its copy has
        a different sha256: the caller must stop, not skip.
    ChecksumError
        The downloaded file has a different sha256. A bad download is deleted: it is
        written to a temporary file in the cache folder and renamed into place only after
        the check passes; folders this call created for a download that failed are removed
        again.
    ExternalDataUnavailable
        No mirror was given and the file has no public address, or the download fails
        (e.g. offline). A cached copy whose sha256 does not match is removed first and the
        message says so ("cached copy ... corrupt").
    """
    src = source(id, table=table)
    if mirror is not None:
        if not Path(mirror).is_dir():
            raise MirrorError(f"mirror {mirror}: no such folder; fix the path (config "
                              f"external_mirror or ${MIRROR_ENV}), or leave both empty to "
                              f"download the files")
        path = Path(mirror) / src.relative_path
        if not path.is_file():
            raise MirrorError(f"{id!r}: mirror {mirror} has no {src.relative_path}")
        try:
            return _check(path, src)
        except ChecksumError as err:
            raise MirrorError(f"{err} (in the mirror)") from None

    cache_dir = default_cache() if cache_dir is None else Path(cache_dir)
    target = cache_dir / "external" / src.relative_path
    corrupt = ""
    if target.is_file():
        actual = sha256(target)
        if actual == src.sha256:
            return target
        target.unlink()  # never kept: a later run must not trust it
        corrupt = (f"cached copy {target} corrupt (sha256 {actual} does not match "
                   f"{src.sha256}), removed; ")
    if not src.url:
        raise ExternalDataUnavailable(
            f"{id!r}: {corrupt}no public address (it is derived, see licence_note in "
            f"external_sources.csv) and no mirror was given"
        )
    created = [d for d in (target.parent, *target.parent.parents) if not d.exists()]
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".part")
    tmp = Path(tmp_name)
    done = False
    try:
        with os.fdopen(fd, "wb") as out:
            try:
                with urllib.request.urlopen(src.url, timeout=timeout) as response:
                    for block in iter(lambda: response.read(1 << 20), b""):
                        out.write(block)
            except (urllib.error.URLError, OSError) as err:
                raise ExternalDataUnavailable(
                    f"{id!r}: {corrupt}cannot download {src.url} ({err}); give a mirror folder "
                    f"(config external_mirror or ${MIRROR_ENV}) or go online"
                ) from err
        _check(tmp, src)
        os.replace(tmp, target)
        done = True
    finally:
        tmp.unlink(missing_ok=True)
        if not done:
            _remove_empty(created)
    return target


def _remove_empty(folders) -> None:
    """Remove the folders (deepest first) that are empty; leave any that are not."""
    for d in folders:  # target.parent first, then its parents
        try:
            d.rmdir()
        except OSError:
            return


def load_park_caldwell(path: str | Path) -> pd.DataFrame:
    """Load Park & Caldwell's mean left-pedal forces and pedal angle from the .mat file.

    Parameters
    ----------
    path : str or Path
        ``TwoL_Tracking_Data.mat`` (MATLAB v7.3, i.e. HDF5), e.g. from
        ``fetch("park_caldwell_mat")``.

    Returns
    -------
    DataFrame, 361 rows
        Columns :data:`PARK_CALDWELL_COLUMNS`: crank angle 0-360 deg at 1 deg, and
        mean and SD (over fifteen recreational cyclists) of the left-pedal
        anterior-posterior force [N], vertical force [N] and pedal angle [deg].

    Notes
    -----
    Struct ``Two_L`` holds ``APF_Two_L``, ``VF_Two_L`` and ``Ang_Two_L``; h5py reads
    each as shape (2, 361), row 0 the mean and row 1 the SD. The file stores no crank
    angle; the source states 0-360 deg at 1 deg (``../shared/data/external/README.md``).
    The source code that uses these data states one revolution of 1.914 s and an
    offset of 13 deg between its model's pedal angle and these pedal angles; neither
    is applied here.
    """
    import h5py  # optional: only this loader needs it

    columns = {"crank_angle_deg": np.arange(361, dtype=float)}
    with h5py.File(path, "r") as mat:
        for name, key, unit in _PARK_CALDWELL_FIELDS:
            data = np.asarray(mat["Two_L"][key], dtype=float)
            if data.shape != (2, 361):
                raise ValueError(f"{path}: Two_L/{key} has shape {data.shape}, expected (2, 361)")
            columns[f"{name}_mean_{unit}"] = data[0]
            columns[f"{name}_sd_{unit}"] = data[1]
    return pd.DataFrame(columns)[list(PARK_CALDWELL_COLUMNS)]


def load_kautz(normal_path: str | Path, tangential_path: str | Path) -> pd.DataFrame:
    """Load Kautz et al. (1991) normal and tangential pedal forces as a long table.

    Parameters
    ----------
    normal_path, tangential_path : str or Path
        ``Kautz1991a.csv`` (normal force) and ``Kautz1991b.csv`` (tangential force),
        e.g. from ``fetch("kautz1991_normal")`` and ``fetch("kautz1991_tangential")``.
        Each has 20 rows (one per subject-condition) and no header: the group code
        (0 = low workload, 1 = high workload) then 101 samples over one crank cycle.

    Returns
    -------
    DataFrame, 2020 rows (20 subject rows x 101 samples)
        Columns ``group`` ("low"/"high"), ``subject_row`` (0-19, the row of the source
        file), ``sample`` (0-100), ``cycle_fraction`` (sample/100) [-],
        ``normal_force_N`` [N], ``tangential_force_N`` [N].

    Notes
    -----
    Where the cycle starts (top dead centre or not) is not stated in the redistributed
    copy, so ``cycle_fraction`` is not converted to a crank angle; check against
    Kautz et al. (1991) before relying on phase. The first and last samples are equal
    (both ends of one cycle).

    Raises
    ------
    ValueError
        If the files are not 20 x 102, or their group columns differ.
    """
    normal = np.loadtxt(normal_path, delimiter=",", ndmin=2)
    tangential = np.loadtxt(tangential_path, delimiter=",", ndmin=2)
    for path, arr in ((normal_path, normal), (tangential_path, tangential)):
        if arr.shape != (20, 102):
            raise ValueError(f"{path}: shape {arr.shape}, expected (20, 102)")
        if not np.isin(arr[:, 0], (0, 1)).all():
            raise ValueError(f"{path}: group column must be 0 (low) or 1 (high)")
    if not np.array_equal(normal[:, 0], tangential[:, 0]):
        raise ValueError("normal and tangential files disagree on the group of some rows")
    n_rows, n_samples = normal[:, 1:].shape
    sample = np.tile(np.arange(n_samples), n_rows)
    return pd.DataFrame({
        "group": np.repeat(np.where(normal[:, 0] == 0, "low", "high"), n_samples),
        "subject_row": np.repeat(np.arange(n_rows), n_samples),
        "sample": sample,
        "cycle_fraction": sample / (n_samples - 1),
        "normal_force_N": normal[:, 1:].ravel(),
        "tangential_force_N": tangential[:, 1:].ravel(),
    })
