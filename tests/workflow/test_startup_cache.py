"""Snakemake's start-up checks through their cache (cyclimb.app.startup): a data table
spoiled after a run that passed still stops the next run with one line, before any job."""

from .conftest import snakemake


def test_a_table_spoiled_after_a_passing_start_stops_the_run(workdir):
    assert snakemake("-n", cwd=workdir).returncode == 0  # fills .snakemake/cyclimb/
    assert (workdir / ".snakemake/cyclimb/startup.json").is_file()
    path = workdir / "data/published_values.csv"
    good = path.read_text()
    header, first, rest = good.split("\n", 2)
    try:
        path.write_text("\n".join([header, "-" + first[1:], rest]))  # ids match [A-Za-z0-9_]+
        proc = snakemake("-n", cwd=workdir, check=False)
    finally:
        path.write_text(good)
    assert proc.returncode == 1
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, proc.stderr[-2000:]
    assert all(w in lines[0] for w in ("published_values.csv", "line 2", "id")), lines[0]
    assert "Traceback" not in proc.stderr
    assert snakemake("-n", cwd=workdir).returncode == 0  # restored: passes again
