"""The measured pedal-load data sets the studies use: one catalogue that fetches them.

- ``park_caldwell``: Park & Caldwell's mean pedal forces and pedal angle over crank angle
  (external source ``park_caldwell_mat``, :func:`cyclimb.io.external.load_park_caldwell`);
- ``kautz``: Kautz et al. (1991), normal and tangential pedal forces of two workload
  groups (``kautz1991_normal``, ``kautz1991_tangential``,
  :func:`cyclimb.io.external.load_kautz`).

Each source is read from a local mirror or downloaded from its pinned public address with
its sha256 checked (:func:`cyclimb.io.external.fetch`; sources and hashes in
``data/external_sources.csv``). A data set that cannot be had (offline with no mirror, a
changed file) comes back as None with the reason, so a study runs with the data it has and
says what it skipped. :mod:`cyclimb.studies.measured` turns the tables into pedal loads.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import pandas as pd

from cyclimb.io import external

#: What makes a data set unavailable (it is skipped, with this error's text as the reason).
UNAVAILABLE = (external.ExternalDataUnavailable, external.ChecksumError, OSError)


@dataclass(frozen=True)
class DataSet:
    """A measured data set: its external sources and the reader of their files."""

    sources: tuple[str, ...]
    read: Callable[..., pd.DataFrame]


#: The catalogue, by name.
DATA_SETS = {
    "park_caldwell": DataSet(("park_caldwell_mat",), external.load_park_caldwell),
    "kautz": DataSet(("kautz1991_normal", "kautz1991_tangential"), external.load_kautz),
}


def fetch_data_set(name: str, mirror) -> tuple[pd.DataFrame | None, str]:
    """The table of data set ``name`` and ``''``, or None and why it cannot be had.

    ``mirror``: external-data folder (``None`` or ``''``: ``$CYCLIMB_EXTERNAL_MIRROR``, else
    download; :func:`cyclimb.io.external.resolve_mirror`).
    """
    if name not in DATA_SETS:
        raise ValueError(f"measured data set {name!r} is not in the catalogue; choose one of "
                         f"{', '.join(DATA_SETS)}")
    data = DATA_SETS[name]
    folder = external.resolve_mirror(mirror)
    try:
        return data.read(*(external.fetch(s, mirror=folder) for s in data.sources)), ""
    except UNAVAILABLE as err:
        return None, str(err)
