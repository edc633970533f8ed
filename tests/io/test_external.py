"""Tests of cyclimb.io.external: checksum-verified fetch and the measured-data loaders.

The mirror of the public files is found through ``CYCLIMB_EXTERNAL_MIRROR``, else
``<repo>/../shared/data/external``; tests that need it are skipped otherwise. No test
touches the network: downloads are replaced by monkeypatched ``urlopen``.
"""

import hashlib
import io
import os
import shutil
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cyclimb.io.external import (
    PARK_CALDWELL_COLUMNS,
    ChecksumError,
    ExternalDataUnavailable,
    MirrorError,
    check_mirror,
    default_cache,
    fetch,
    load_kautz,
    load_park_caldwell,
    resolve_mirror,
    sources,
)

_DEFAULT_MIRROR = Path(__file__).resolve().parents[3] / "shared" / "data" / "external"


@pytest.fixture(scope="module")
def mirror():
    path = Path(os.environ.get("CYCLIMB_EXTERNAL_MIRROR", _DEFAULT_MIRROR))
    if not path.is_dir():
        pytest.skip(f"no external-data mirror at {path} (set CYCLIMB_EXTERNAL_MIRROR)")
    return path


@pytest.fixture
def offline(monkeypatch):
    def refuse(*args, **kwargs):
        raise urllib.error.URLError("network disabled in tests")

    monkeypatch.setattr(urllib.request, "urlopen", refuse)


def fake_table(tmp_path, payload_sha):
    table = tmp_path / "sources.csv"
    pd.DataFrame([{"id": "fake", "relative_path": "sub/fake.bin",
                   "url": "https://example.invalid/fake.bin", "sha256": payload_sha,
                   "reference": "test", "licence": "test", "licence_note": "test"}]
                 ).to_csv(table, index=False)
    return table


def serve(monkeypatch, payload):
    monkeypatch.setattr(urllib.request, "urlopen", lambda *a, **k: io.BytesIO(payload))


def test_sources_table_lists_the_four_files_with_sha256():
    table = {s.id: s for s in sources()}
    assert set(table) == {"kautz1991_normal", "kautz1991_tangential", "park_caldwell_mat",
                          "park_caldwell_csv"}
    for s in table.values():
        assert len(s.sha256) == 64 and s.reference and s.licence and s.licence_note
        assert s.url == "" or "/" + s.relative_path.split("/")[-1] in s.url


def test_mirror_fetch_checks_sha256(mirror, offline):
    for s in sources():
        path = fetch(s.id, mirror=mirror)
        assert path == mirror / s.relative_path
        assert hashlib.sha256(path.read_bytes()).hexdigest() == s.sha256


def test_corrupted_mirror_copy_raises(mirror, tmp_path, offline):
    bad = tmp_path / "mirror"
    target = bad / "kautz1991" / "Kautz1991a.csv"
    target.parent.mkdir(parents=True)
    data = bytearray((mirror / "kautz1991" / "Kautz1991a.csv").read_bytes())
    data[10] ^= 1  # flip one bit
    target.write_bytes(bytes(data))
    with pytest.raises(MirrorError, match="sha256.*kautz1991_normal.*in the mirror"):
        fetch("kautz1991_normal", mirror=bad)
    with pytest.raises(MirrorError, match="given as X: .*Kautz1991a.csv: sha256"):
        check_mirror(bad, given_as="given as X")


def test_missing_file_in_mirror_stops(tmp_path, offline):
    with pytest.raises(MirrorError, match="has no kautz1991/Kautz1991a.csv"):
        fetch("kautz1991_normal", mirror=tmp_path)
    with pytest.raises(MirrorError, match="has no kautz1991/Kautz1991a.csv"):
        check_mirror(tmp_path)


def test_missing_mirror_folder_stops(tmp_path, offline):
    with pytest.raises(MirrorError, match="no/such/folder: no such folder"):
        fetch("kautz1991_normal", mirror=tmp_path / "no" / "such" / "folder")
    assert not issubclass(MirrorError, (ExternalDataUnavailable, ChecksumError, OSError))


def test_studies_stop_on_a_bad_mirror_instead_of_skipping(tmp_path, offline):
    from cyclimb.studies import measured

    with pytest.raises(MirrorError, match="no such folder"):
        measured.measured_study(str(tmp_path / "missing"), saddle_pct=np.array([75.0]),
                                kautz_cadence_rpm=64.0, kautz_cadence_source="test")


def test_corrupt_cached_copy_is_named_removed_and_fetched_again(tmp_path, monkeypatch,
                                                                offline):
    payload = b"measured pedal forces"
    table = fake_table(tmp_path, hashlib.sha256(payload).hexdigest())
    cached = tmp_path / "cache" / "external" / "sub" / "fake.bin"
    cached.parent.mkdir(parents=True)
    cached.write_bytes(b"measured pedal forceZ")  # one byte changed
    with pytest.raises(ExternalDataUnavailable,
                       match=r"'fake': cached copy .*fake.bin corrupt \(sha256 .* does not "
                             r"match .*\), removed; cannot download"):
        fetch("fake", cache_dir=tmp_path / "cache", table=table)
    assert not cached.exists()
    cached.write_bytes(b"measured pedal forceZ")
    serve(monkeypatch, payload)
    assert fetch("fake", cache_dir=tmp_path / "cache", table=table).read_bytes() == payload


def test_offline_without_mirror_raises_unavailable(tmp_path, offline):
    with pytest.raises(ExternalDataUnavailable, match="cannot download"):
        fetch("park_caldwell_mat", cache_dir=tmp_path)
    assert not any(p.is_file() for p in tmp_path.rglob("*"))  # nothing half-written


def test_derived_csv_has_no_address(tmp_path, offline):
    with pytest.raises(ExternalDataUnavailable, match="no public address"):
        fetch("park_caldwell_csv", cache_dir=tmp_path)


def test_download_is_verified_then_cached(tmp_path, monkeypatch):
    payload = b"measured pedal forces"
    table = fake_table(tmp_path, hashlib.sha256(payload).hexdigest())
    serve(monkeypatch, payload)
    path = fetch("fake", cache_dir=tmp_path / "cache", table=table)
    assert path == tmp_path / "cache" / "external" / "sub" / "fake.bin"
    assert path.read_bytes() == payload
    assert [p.name for p in path.parent.iterdir()] == ["fake.bin"]  # temp file renamed
    # a second call uses the verified cache and never reaches the network
    monkeypatch.setattr(urllib.request, "urlopen", None)
    assert fetch("fake", cache_dir=tmp_path / "cache", table=table) == path


def test_bad_download_leaves_no_file(tmp_path, monkeypatch):
    table = fake_table(tmp_path, hashlib.sha256(b"the right bytes").hexdigest())
    serve(monkeypatch, b"the wrong bytes")
    with pytest.raises(ChecksumError):
        fetch("fake", cache_dir=tmp_path / "cache", table=table)
    assert not (tmp_path / "cache").exists()  # not even the folders it made for it


def test_failed_download_removes_only_the_folders_it_made(tmp_path, offline):
    cache = tmp_path / "cache"
    (cache / "external").mkdir(parents=True)
    (cache / "external" / "keep.txt").write_text("a file of someone else")
    with pytest.raises(ExternalDataUnavailable):
        fetch("park_caldwell_mat", cache_dir=cache)
    assert sorted(p.relative_to(cache).as_posix() for p in cache.rglob("*")) == [
        "external", "external/keep.txt"]


def test_default_cache_is_inside_the_project(monkeypatch, tmp_path):
    monkeypatch.delenv("CYCLIMB_CACHE", raising=False)
    monkeypatch.delenv("CYCLIMB_DATA", raising=False)
    from cyclimb.io.files import REPO_DIR

    assert default_cache() == REPO_DIR / ".cache"  # not ~/.cache
    monkeypatch.setenv("CYCLIMB_DATA", str(tmp_path / "proj" / "data"))
    assert default_cache() == tmp_path / "proj" / ".cache"  # beside the data the run reads
    monkeypatch.setenv("CYCLIMB_CACHE", str(tmp_path / "elsewhere"))
    assert default_cache() == tmp_path / "elsewhere"


def test_resolve_mirror(monkeypatch, tmp_path):
    monkeypatch.delenv("CYCLIMB_EXTERNAL_MIRROR", raising=False)
    assert resolve_mirror("") is None and resolve_mirror(None) is None  # download mode
    assert resolve_mirror("m", root=tmp_path) == tmp_path / "m"  # config: relative to project
    monkeypatch.setenv("CYCLIMB_EXTERNAL_MIRROR", str(tmp_path / "env"))
    assert resolve_mirror("") == tmp_path / "env"
    assert resolve_mirror("m", root=tmp_path) == tmp_path / "m"  # the config wins


def test_offline_measured_study_skips_with_the_reason(tmp_path, monkeypatch, offline):
    """Download mode with no network: the thesis load runs, each data set says why not."""
    import numpy as np

    from cyclimb.studies import measured

    monkeypatch.delenv("CYCLIMB_EXTERNAL_MIRROR", raising=False)
    monkeypatch.setenv("CYCLIMB_CACHE", str(tmp_path / "cache"))
    _, _, status = measured.measured_study("", saddle_pct=np.array([75.0]),
                                           kautz_cadence_rpm=64.0,
                                           kautz_cadence_source="test")
    assert set(status["status"]) == {"skipped"}
    assert status["reason"].str.contains("cannot download").all()
    assert not (tmp_path / "cache").exists()


def test_park_caldwell_loader_matches_csv_copy(mirror, offline):
    frame = load_park_caldwell(fetch("park_caldwell_mat", mirror=mirror))
    assert frame.shape == (361, 7) and tuple(frame.columns) == PARK_CALDWELL_COLUMNS
    np.testing.assert_array_equal(frame["crank_angle_deg"], np.arange(361.0))
    copy = pd.read_csv(fetch("park_caldwell_csv", mirror=mirror))
    assert tuple(copy.columns) == PARK_CALDWELL_COLUMNS
    # the CSV copy prints 6 significant digits: relative rounding error <= 5e-6
    np.testing.assert_allclose(frame.to_numpy(), copy.to_numpy(), rtol=5e-6, atol=1e-9)
    assert (frame["ap_force_sd_N"] > 0).all() and (frame["vertical_force_sd_N"] > 0).all()


def test_kautz_loader_long_table(mirror, offline):
    normal = fetch("kautz1991_normal", mirror=mirror)
    frame = load_kautz(normal, fetch("kautz1991_tangential", mirror=mirror))
    assert len(frame) == 20 * 101
    assert frame.groupby("subject_row").size().eq(101).all()
    assert frame.drop_duplicates("subject_row")["group"].value_counts().to_dict() == {
        "low": 10, "high": 10}
    np.testing.assert_allclose(frame.loc[frame["sample"] == 100, "cycle_fraction"], 1.0)
    raw = np.loadtxt(normal, delimiter=",")
    first = frame[frame["subject_row"] == 0]
    np.testing.assert_array_equal(first["normal_force_N"], raw[0, 1:])
    # documented property of the source: first and last sample of each cycle are equal
    ends = frame[frame["sample"].isin([0, 100])].groupby("subject_row")
    assert (ends["normal_force_N"].nunique() == 1).all()
    assert (ends["tangential_force_N"].nunique() == 1).all()


def test_kautz_loader_rejects_wrong_shape(tmp_path, mirror):
    short = tmp_path / "short.csv"
    shutil.copy(mirror / "kautz1991" / "Kautz1991a.csv", short)
    short.write_text("\n".join(short.read_text().splitlines()[:19]) + "\n")
    with pytest.raises(ValueError, match=r"expected \(20, 102\)"):
        load_kautz(short, mirror / "kautz1991" / "Kautz1991b.csv")


def test_a_mirror_may_lack_only_the_derived_files(mirror, tmp_path):
    copy = tmp_path / "mirror"
    shutil.copytree(mirror, copy)
    derived = [s for s in sources() if not s.url]
    assert derived
    for s in derived:
        (copy / s.relative_path).unlink()
    check_mirror(copy)
    fetched = next(s for s in sources() if s.url)
    (copy / fetched.relative_path).unlink()
    with pytest.raises(MirrorError, match=f"has no {fetched.relative_path}"):
        check_mirror(copy)
