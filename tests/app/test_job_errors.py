"""The terminal shows each failed job's one-line cause next to Snakemake's report."""

import io

from cyclimb.app.job_errors import cause, failed_jobs, report

SNAKEMAKE_LOG = """\
[Mon Dec 21 11:37:44 2026]
Error in rule subjects:
    message: None
    jobid: 30
    input: data/subject_responses.csv
    output: results/stats/summary.csv
    log: logs/subjects.log (check log file(s) for error details)
    shell:
        python -m cyclimb.app.notebook_engine run ... > {log} 2>&1
        (command exited with non-zero exit code)
Error in rule linkage_animation:
    jobid: 57
    log: {other} (check log file(s) for error details)
Shutting down, this might take some time.
"""


def test_each_failed_job_gets_its_cause(tmp_path):
    subjects = tmp_path / "subjects.log"
    subjects.write_text("Executing: 50%|   | 4/8\rExecuting: 60%\n"
                        "error: old line\nerror: results/notebooks/src/subjects.ipynb cell 3: "
                        "data/subject_responses.csv line 7, column response: value 'nan' is "
                        "not an integer in (0, inf]\n")
    other = tmp_path / "animation.log"
    other.write_text("Traceback (most recent call last):\n  File x\n"
                     "ModuleNotFoundError: No module named 'pandas'\n\n")
    log = tmp_path / "snakemake.log"
    log.write_text(SNAKEMAKE_LOG.replace("logs/subjects.log", str(subjects))
                   .replace("{other}", str(other)))
    assert failed_jobs(log.read_text()) == [("subjects", [str(subjects)]),
                                            ("linkage_animation", [str(other)])]
    out = io.StringIO()
    lines = report(log, stream=out)
    assert lines == [
        f"Error in rule subjects: results/notebooks/src/subjects.ipynb cell 3: "
        f"data/subject_responses.csv line 7, column response: value 'nan' is not an integer "
        f"in (0, inf] (log: {subjects})",
        f"Error in rule linkage_animation: ModuleNotFoundError: No module named 'pandas' "
        f"(log: {other})"]
    assert out.getvalue() == "\n".join(lines) + "\n"


def test_missing_or_empty_logs_and_no_log(tmp_path):
    assert cause(tmp_path / "none.log") == "(no log written)"
    (tmp_path / "empty.log").write_text("")
    assert cause(tmp_path / "empty.log") == "(the log is empty)"
    assert report(None, stream=io.StringIO()) == []
