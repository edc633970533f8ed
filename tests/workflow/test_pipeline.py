"""The Snakemake pipeline: dry runs, config validation, the SLURM profile, and a reduced
end-to-end run that is byte-reproducible (tables, figures, executed notebooks, the report's
HTML and PDF) and reruns only what a config change touches."""

import filecmp
import shutil
from pathlib import Path

import pytest

from .conftest import job_counts, snakemake, tracked_copy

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


@pytest.mark.pipeline
def test_reduced_pipeline_is_byte_reproducible_and_incremental(tmp_path):
    src = tracked_copy(tmp_path / "src" / "main")
    runs = []
    for name in ("a", "b"):  # two clean runs of the same sources in different folders
        root = tmp_path / name / "main"
        shutil.copytree(src, root, symlinks=True)
        snakemake(*TARGETS, "-j2", "--configfile", "config/ci.yaml", cwd=root)
        runs.append(root)
    a, b = runs
    files = _outputs(a)
    assert files == _outputs(b)
    for suffix in (".png", ".pdf", ".ipynb", ".html"):
        assert any(f.suffix == suffix for f in files), suffix
    assert Path("report/_build/report.pdf") in files
    different = [str(f) for f in files if not filecmp.cmp(a / f, b / f, shallow=False)]
    assert not different, f"outputs differ between two clean runs: {different}"
    # No-op rerun: nothing to do.
    assert "Nothing to be done" in snakemake(*TARGETS, "-n", "--configfile", "config/ci.yaml",
                                             cwd=a).stdout
    # Changing the figures' saddle height reruns the figure notebooks, not the sweeps.
    cfg = (a / "config/ci.yaml").read_text().replace("saddle_pct: 100", "saddle_pct: 75", 1)
    (a / "config/ci2.yaml").write_text(cfg)
    proc = snakemake(*TARGETS, "-n", "--configfile", "config/ci2.yaml", cwd=a)
    jobs = job_counts(proc.stdout)
    assert "sweep" not in jobs and "model_averages" not in jobs and "subjects" not in jobs
    assert jobs.get("profiles_figures") == 2
    # ...and the report, which shows the figures, is rebuilt after them.
    assert jobs.get("report") == 1
    assert (a / "report/_build/html/index.html").exists()
    assert (a / "report/_build/report.pdf").exists()
