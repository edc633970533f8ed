"""The hostile-input battery, as tests: a refused run changes and deletes nothing.

Each case plants previous outputs (sweep tables, a figure) in a copy of the project, runs
``snakemake`` for real (not a dry run) with one bad input (a config value, a mirror, a
config file, a data table), and asserts exit status 1, one ``error:`` line naming the
input, no traceback, and every planted file byte for byte unchanged. The CLI, notebook,
mirror and data-table cases also run in-process in tests/app/test_bad_input.py,
tests/app/test_notebook_params.py, tests/io/ and tests/workflow/test_config.py.
"""

import hashlib
import shutil

import pytest

from .conftest import snakemake, snakemake_env, tracked_copy

PLANTED = {
    "results/sweeps/consistent/profiles.csv": "previous profiles\n",
    "results/sweeps/consistent/averages.csv": "previous averages\n",
    "figures/consistent/fig4_36a.png": "previous figure\n",
}


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    root = tracked_copy(tmp_path_factory.mktemp("battery") / "project")
    for rel, text in PLANTED.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


def _digest(root):
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and ".snakemake" not in p.parts}


@pytest.mark.parametrize("args,env,words", [
    (["--config", 'sweep={"cadence_rpm": {"start": 5, "stop": 130, "step": 0.000125}}'], {},
     "config sweep.cadence_rpm: the sweep computes 1,000,001 cadences"),
    (["--config", 'sweep={"saddle_pct": [30, 100]}'], {}, "sweep.saddle_pct[0]=30"),
    ([], {"CYCLIMB_EXTERNAL_MIRROR": "no/such/folder"},
     "$CYCLIMB_EXTERNAL_MIRROR"),
    (["--config", "external_mirror=no/such/folder"], {}, "external_mirror='no/such/folder'"),
], ids=["million_cadences", "saddle_below_crank_circle", "mirror_env_missing",
        "mirror_config_missing"])
def test_refused_run_leaves_every_output(project, args, env, words):
    before = _digest(project)
    proc = snakemake("-j1", *args, cwd=project, env=snakemake_env(**env), check=False)
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and words in lines[0], proc.stderr
    assert _digest(project) == before


def test_mirror_file_with_another_sha256_stops_the_run(project, tmp_path):
    source = snakemake_env().get("CYCLIMB_EXTERNAL_MIRROR")
    if not source:
        pytest.skip("no measured-data mirror on this machine to copy and spoil")
    mirror = tmp_path / "mirror"
    shutil.copytree(source, mirror)
    for p in [mirror, *mirror.rglob("*")]:  # the shared mirror is read-only
        p.chmod(0o755 if p.is_dir() else 0o644)
    spoiled = mirror / "kautz1991" / "Kautz1991a.csv"
    data = bytearray(spoiled.read_bytes())
    data[10] ^= 1  # one bit of one byte
    spoiled.write_bytes(bytes(data))
    before = _digest(project)
    proc = snakemake("-j1", cwd=project, check=False,
                     env=snakemake_env(CYCLIMB_EXTERNAL_MIRROR=str(mirror)))
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Kautz1991a.csv: sha256" in lines[0], proc.stderr
    assert "Error in rule" not in proc.stderr  # no job started
    assert _digest(project) == before


def test_bad_default_config_file_leaves_every_output(project):
    cfg = project / "config" / "config.yaml"
    original = cfg.read_bytes()
    before = _digest(project)
    cfg.write_text("- a list\n")
    try:
        proc = snakemake("-j1", cwd=project, check=False)
    finally:
        cfg.write_bytes(original)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert "error: config file config/config.yaml: holds a list" in proc.stderr
    assert _digest(project) == before


def _spoil_responses(text):
    lines = text.splitlines(keepends=True)
    return {"nan": "".join([*lines[:6], lines[6].replace(",2\n", ",nan\n"), *lines[7:]]),
            "no_column": text.replace(",response\n", ",rating\n", 1),
            "empty": "",
            "edited": "".join([*lines[:6], lines[6].replace(",2\n", ",3\n"), *lines[7:]])}


@pytest.mark.parametrize("case,words", [
    ("nan", "error: data/subject_responses.csv line 7, column response: value 'nan' is not "
            "an integer in (0, inf]"),
    ("no_column", "error: data/subject_responses.csv: no column(s) response"),
    ("empty", "error: data/subject_responses.csv: the file is empty"),
    ("edited", "error: data/subject_responses.csv: sha256 is "),
])
def test_bad_data_table_stops_the_run_before_any_job(project, case, words):
    """The subjects job would fail and Snakemake would remove its previous outputs: the
    Snakefile checks every data table first (cyclimb.io.data_tables)."""
    table = project / "data" / "subject_responses.csv"
    original = table.read_text()
    before = _digest(project)
    table.write_text(_spoil_responses(original)[case])
    try:
        proc = snakemake("-j1", cwd=project, check=False)
    finally:
        table.write_text(original)
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and lines[0].startswith(words), proc.stderr
    assert "Error in rule" not in proc.stderr  # no job started
    assert _digest(project) == before


@pytest.mark.slow
def test_next_run_removes_the_temporary_files_of_a_killed_run(project, tmp_path):
    """After kill -9, a figure's temporary file stays; the next run removes it."""
    root = tmp_path / "p"
    shutil.copytree(project, root)
    part = root / "figures" / "consistent" / ".fig4_36a.k2j3h1.png.part"
    part.write_text("")
    proc = snakemake("-j1", "results/sweeps/friction.csv", cwd=root, check=False)
    assert proc.returncode == 0, proc.stderr
    assert not part.exists()
    assert f"removed figures/consistent/{part.name}" in proc.stderr
    assert (root / "figures/consistent/fig4_36a.png").read_text() == "previous figure\n"
