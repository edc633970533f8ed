"""The one writer (:func:`cyclimb.io.atomic_path`): what it refuses, what it leaves behind."""

import os
import socket

import pandas as pd
import pytest

from cyclimb import io


def test_writes_a_regular_file_and_leaves_no_temporary(tmp_path):
    out = tmp_path / "table.csv"
    io.write_csv(pd.DataFrame({"a": [1.5]}), out)
    assert out.read_text() == "a\n1.5\n"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]


@pytest.mark.parametrize("kind", ["folder", "device", "socket", "fifo"])
def test_refuses_a_destination_that_is_not_a_regular_file(tmp_path, kind):
    if kind == "device":
        dest = "/dev/null"
    else:
        dest = tmp_path / "dest"
        if kind == "folder":
            dest.mkdir()
        elif kind == "fifo":
            os.mkfifo(dest)
        else:
            sock = socket.socket(socket.AF_UNIX)
            sock.bind(str(dest))
    before = sorted(os.listdir(tmp_path))
    with pytest.raises(io.UnsafeDestinationError, match=f"cannot write {dest}: it exists and "):
        with io.atomic_path(dest) as tmp:
            tmp.write_text("x")
    assert sorted(os.listdir(tmp_path)) == before
    assert os.path.exists(dest)


def test_refuses_a_missing_folder_unless_asked_to_create_it(tmp_path):
    dest = tmp_path / "no" / "such" / "file.csv"
    with pytest.raises(io.UnsafeDestinationError, match="folder .*no/such does not exist"):
        with io.atomic_path(dest):
            pass
    assert not (tmp_path / "no").exists()
    with io.atomic_path(dest, parents=True) as tmp:
        tmp.write_text("x")
    assert dest.read_text() == "x"


def test_refuses_a_parent_that_is_a_file(tmp_path):
    (tmp_path / "f").write_text("keep")
    with pytest.raises(io.UnsafeDestinationError, match="is a file, not a folder"):
        io.check_destination(tmp_path / "f" / "x.csv")


def test_a_failed_block_keeps_the_previous_file(tmp_path):
    out = tmp_path / "t.csv"
    out.write_text("previous\n")
    with pytest.raises(RuntimeError), io.atomic_path(out) as tmp:
        tmp.write_text("half")
        raise RuntimeError
    assert out.read_text() == "previous\n" and sorted(os.listdir(tmp_path)) == ["t.csv"]


def test_stale_temporaries_of_a_killed_run_are_removed(tmp_path):
    figs = tmp_path / "figures" / "consistent"
    figs.mkdir(parents=True)
    stale = [figs / ".fig4_36a.k2j3h1.png.part", figs / ".table.part.csv",
             tmp_path / ".paper.pdf.x8d.part"]
    keep = [figs / "fig4_36a.png", figs / ".hidden", figs / "part.csv"]
    for p in stale + keep:
        p.write_text("")
    removed = io.remove_stale_parts(tmp_path / "figures", tmp_path, tmp_path / "missing")
    assert sorted(set(removed)) == sorted(stale)
    assert all(p.exists() for p in keep) and not any(p.exists() for p in stale)
