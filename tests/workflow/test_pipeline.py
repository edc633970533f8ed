"""The Snakemake pipeline: dry runs, config validation, the SLURM profile, and a reduced
end-to-end run (one per session, shared) that builds every stage and reruns only what a
config change touches; the slow tier (CI) runs it a second time in another folder and
checks that the tables, figures, executed notebooks and the report's HTML and PDF are
byte-identical. Both clean runs start in the background as the session starts
(``clean_runs`` in tests/conftest.py); their fixtures here wait for them."""

import filecmp
from pathlib import Path

import pytest

from .conftest import job_counts, snakemake

TARGETS = ["all"]  # everything, report included, on the reduced config


def test_dry_run_is_clean(workdir):
    proc = snakemake("-n", "--configfile", "config/ci.yaml", cwd=workdir)
    assert "sweep" in job_counts(proc.stdout + proc.stderr)


def test_bad_config_value_is_rejected_before_anything_runs(workdir):
    proc = snakemake("-n", "--config", "n_angles=2", check=False, cwd=workdir)
    assert proc.returncode != 0
    assert "error: config n_angles=2: 2 is less than the minimum of 4" in proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr


def test_slurm_profile_dry_run(workdir):
    pytest.importorskip("snakemake_executor_plugin_slurm",
                        reason="pip install -r environment/requirements-slurm.txt")
    proc = snakemake("-n", "--profile", "profiles/slurm", "--configfile", "config/ci.yaml",
                     cwd=workdir)
    assert "sweep" in job_counts(proc.stdout + proc.stderr)


#: What two clean runs must reproduce byte for byte: every table, figure and animation, the
#: executed notebooks (no run times, numbered cell ids) and the report (HTML and PDF).
REPRODUCED = {
    "figures": (".csv", ".png", ".pdf", ".gif", ".svg"),
    "results/sweeps": (".csv",),
    "results/stats": (".csv",),
    "results/figstatus": (".csv",),
    "results/claims": (".csv",),
    "results/validation": (".csv", ".png"),
    "results/uncertainty": (".csv", ".npy"),
    "results/notebooks": (".ipynb",),
    "report/_build/html": (".html",),
    "report/_build": (".pdf",),
}


def _outputs(root: Path):
    return sorted({p.relative_to(root) for d, suffixes in REPRODUCED.items()
                   for p in (root / d).rglob("*") if p.is_file() and p.suffix in suffixes})


@pytest.fixture(scope="session")
def built(clean_runs):
    """One clean run of the reduced pipeline (every rule, notebook and the report on
    config/ci.yaml) in a copy of the tracked files, shared by the tests below."""
    return clean_runs.wait("built")


@pytest.fixture(scope="session")
def built_again(clean_runs):
    """The same clean run from the same sources in another folder (the slow tier)."""
    return clean_runs.wait("built_again")


@pytest.mark.pipeline
def test_reduced_pipeline_builds_every_stage(built):
    files = _outputs(built)
    for suffix in (".png", ".pdf", ".ipynb", ".html"):
        assert any(f.suffix == suffix for f in files), suffix
    assert Path("report/_build/report.pdf") in files
    assert (built / "report/_build/html/index.html").exists()


@pytest.mark.pipeline
def test_rerun_after_a_clean_run_has_nothing_to_do(built):
    assert "Nothing to be done" in snakemake(*TARGETS, "-n", "--configfile", "config/ci.yaml",
                                             cwd=built).stdout


@pytest.mark.pipeline
def test_config_change_reruns_what_it_touches_and_the_report(built):
    # Changing the figures' saddle height reruns the figure notebooks, not the sweeps...
    cfg = (built / "config/ci.yaml").read_text().replace("saddle_pct: 100", "saddle_pct: 75", 1)
    (built / "config/ci2.yaml").write_text(cfg)
    proc = snakemake(*TARGETS, "-n", "--configfile", "config/ci2.yaml", cwd=built)
    jobs = job_counts(proc.stdout)
    assert "sweep" not in jobs and "model_averages" not in jobs and "subjects" not in jobs
    assert jobs.get("profiles_figures") == 2
    # ...and the report, which shows the figures, is rebuilt after them.
    assert jobs.get("report") == 1


@pytest.mark.pipeline
@pytest.mark.slow
def test_second_clean_run_in_another_folder_is_byte_identical(built, built_again):
    """CI (make test PYTEST_ARGS=) runs the pipeline a second time, from the same sources in
    a different folder, and every reproduced output must match byte for byte."""
    other = built_again
    files = _outputs(built)
    assert files == _outputs(other)
    different = [str(f) for f in files if not filecmp.cmp(built / f, other / f, shallow=False)]
    assert not different, f"outputs differ between two clean runs: {different}"
