"""Every data file a rule reads is its declared input: editing one reruns exactly its readers.

``READERS`` names, for each file of ``data/``, the rules whose code can read it (the report
hashes every ``data/*.csv`` in its colophon); documentation files are read by no rule.
One ``snakemake -n --forceall`` lists every job's inputs: the rules that declare each file
must be exactly its readers. Then, on a copy made to look built (every output of the
reduced config created, one time stamp newer than the sources, ``snakemake --touch``),
representative files are edited one at a time and the dry run's reasons read: the readers
must all be planned, the jobs planned because of the file itself must be readers, every
other job must be there only because an upstream job reruns. Deleting a file that rules
read stops the run with one line naming it (Snakemake alone would keep the outputs: it
takes an existing output whose input is gone for a source file). Those dry runs take about
3 s each, hence ``slow``.
"""

import os
import re
import time

import pytest

from .conftest import REPO, snakemake, tracked_copy

#: The rules whose code can read the model's tables (Table 4.1, the segment lengths of eqs
#: 3.113-3.116, the anthropometric tables): every step that imports the model, and every
#: notebook, whose parameter check imports cyclimb.model.params for the model names.
NOTEBOOK_FIGURES = {f"{family}_figures" for family in ("profiles", "acceleration", "cadence",
                                                       "saddle", "friction")}
#: The steps of one module, cyclimb.app.steps.sweeps (whose reach table reads Table 4.1's
#: stated saddle range).
SWEEP_STEPS = {"sweep", "friction_table", "reach_table", "model_averages", "saddle_scan",
               "segments_table", "reading_sweeps"}
MODEL_STEPS = {*SWEEP_STEPS, "measured_loads", "published_study", "constant_power"}
MODEL_READERS = {*MODEL_STEPS, "uq_chunk", "uq_merge", "uq_sobol", "uq_reference",
                 "uncertainty",
                 "explore_notebook", "linkage_animation", "linkage_poses", "explorer_page",
                 "report_figures", "report", "claims", "subjects", "validation",
                 *NOTEBOOK_FIGURES}
#: Both models on one figure, per family (the reduced config selects figures of each).
OVERLAYS = {f"{family}_overlay" for family in ("profiles", "acceleration", "cadence", "saddle",
                                               "friction", "validation")}
FIGURE_READERS = {*NOTEBOOK_FIGURES, "figure_index", "subjects", "validation", "uncertainty",
                  "validation_tables",
                  "explore_notebook", "linkage_animation", "linkage_poses", "explorer_page",
                  "report_figures", "report", *OVERLAYS}

#: data/ file -> the rules whose code can read it (cyclimb.app.code_inputs: the tables the
#: modules a step imports name; the report hashes every data/*.csv in its colophon).
READERS = {
    "data/table4_1_parameters.csv": MODEL_READERS,
    "data/drillis_contini_lengths.csv": MODEL_READERS,
    "data/anthropometry.csv": MODEL_READERS,
    # Table 4.1's stated saddle range (cyclimb.model.readings), for the reach table's coverage
    "data/table4_1_sweeps.csv": {*SWEEP_STEPS, "report"},
    "data/figures.csv": FIGURE_READERS,
    "data/claims.csv": {"claim_tables", "report", "report_figures", "explorer_page",
                        "figure_index", *OVERLAYS},
    "data/subject_responses.csv": {"subjects", "subject_tables", "claim_tables", "report"},
    "data/subject_responses.sha256": {"subjects", "subject_tables", "claim_tables"},
    "data/table_summary_rows.csv": {"subject_tables", "report"},
    "data/external_sources.csv": {"measured_loads", "published_study", "report"},
    "data/published_values.csv": {"published_study", "validation", "validation_tables",
                                  "report"},
    "data/validation_protocol.csv": {"validation", "validation_tables", "report"},
    # the uncertainty notebook's captions come from cyclimb.studies.uncertainty_reference,
    # which imports cyclimb.studies.uncertainty, the module that reads the table
    "data/uncertainty_inputs.csv": {"uq_chunk", "uq_merge", "uq_sobol", "uq_reference",
                                    "uncertainty", "report"},
    "data/reference_curves/pending.csv": {"validation", "validation_tables", "figure_index",
                                          *OVERLAYS},
    "data/reference_curves/schema.json": {"validation", "validation_tables", "figure_index",
                                          *OVERLAYS},
    "data/errata.csv": {"report"},
    "data/equations.csv": {"report"},
    "data/errata_kinds.csv": {"report"},
    "data/bikefit_rules.csv": {"report"},  # read by `cyclimb fit`, not by a rule
    "data/thesis_quotes.csv": {"report"},  # figure captions and sentences, with line numbers
    "data/thesis_equations.csv": {"report"},  # the model page's equations
}
#: Documentation: read by people, by no rule.
DOCS = {"data/bikefit_rules_README.md", "data/claims_README.md",
        "data/subject_responses.README.md", "data/uncertainty_README.md",
        "data/validation_README.md", "data/reference_curves/README.md",
        "data/published_values_README.md", "data/equations_README.md",
        "data/thesis_quotes_README.md"}

CONFIG = ["--configfile", "config/ci.yaml"]


def test_every_data_file_is_classified():
    files = {p.relative_to(REPO).as_posix() for p in (REPO / "data").rglob("*") if p.is_file()}
    assert files == set(READERS) | DOCS, "a new data file: add it to READERS or DOCS"


def _jobs(text: str) -> list[tuple[str, str]]:
    """(rule, reason) of every job of a dry run."""
    return re.findall(r"^\s*(?:local)?rule (\w+):\n(?:.*\n)*?\s+reason: (.*)$", text,
                      flags=re.M)  # grouped jobs (uq_chunk) are printed indented


def _inputs(text: str) -> list[tuple[str, list[str]]]:
    """(rule, input files) of every job of a dry run."""
    found = re.findall(r"^\s*(?:local)?rule (\w+):\n\s+input: (.*)$", text, flags=re.M)
    return [(rule, line.split(", ")) for rule, line in found]


@pytest.mark.subprocess
def test_declared_readers_are_exactly_the_readers(tmp_path):
    root = tracked_copy(tmp_path / "main")
    proc = snakemake("-n", "--forceall", *CONFIG, cwd=root)
    declared = {}
    for rule, files in _inputs(proc.stdout):
        for f in files:
            if f.startswith("data/"):
                declared.setdefault(f, set()).add(rule)
    for name in (*READERS, *DOCS):
        got, want = declared.get(name, set()), READERS.get(name, set())
        assert got == want, f"{name}: not in {sorted(want - got)}, extra {sorted(got - want)}"


#: One file per set of readers, for the dynamic checks (the others follow from the exact
#: declarations above and Snakemake's own input tracking).
EDITED = ["data/anthropometry.csv", "data/claims.csv", "data/subject_responses.sha256",
          "data/uncertainty_inputs.csv", "data/published_values.csv", "data/errata.csv",
          "data/claims_README.md"]
DELETED = ["data/drillis_contini_lengths.csv", "data/claims.csv", "data/figures.csv"]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tracked_copy(tmp_path_factory.mktemp("built") / "main")
    summary = snakemake("--summary", *CONFIG, cwd=root).stdout.splitlines()
    stamp = time.time()
    for line in summary[1:]:
        out = root / line.split("\t")[0]
        out.parent.mkdir(parents=True, exist_ok=True)
        out.touch()
        os.utime(out, (stamp, stamp))
    for f in (*READERS, *DOCS):  # the sources older than every output
        os.utime(root / f, (stamp - 3600, stamp - 3600))
    snakemake("--touch", "-j1", *CONFIG, cwd=root)  # records each job's inputs and params
    assert "Nothing to be done" in snakemake("-n", *CONFIG, cwd=root).stdout
    return root


@pytest.mark.slow
@pytest.mark.parametrize("name", EDITED)
def test_editing_a_data_file_reruns_exactly_its_readers(built, name):
    path = built / name
    original, st = path.read_bytes(), path.stat()
    try:
        path.write_bytes(original + b"\n")  # new content, same meaning
        proc = snakemake("-n", *CONFIG, cwd=built)
    finally:
        path.write_bytes(original)
        os.utime(path, (st.st_atime, st.st_mtime))
    jobs = _jobs(proc.stdout)
    readers = READERS.get(name, set())
    if not readers:
        assert "Nothing to be done" in proc.stdout, jobs
        return
    planned = {rule for rule, _ in jobs}
    assert readers <= planned, f"{name}: readers not rerun: {readers - planned}"
    for rule, reason in jobs:
        if f"Updated input files: {name}" in reason:
            assert rule in readers, f"{rule} reruns for {name}, which it does not read"
        else:
            assert reason.startswith("Input files updated by another job"), (rule, reason)


@pytest.mark.slow
@pytest.mark.parametrize("name", DELETED)
def test_deleting_a_data_file_stops_the_run_naming_it(built, name):
    path = built / name
    original, st = path.read_bytes(), path.stat()
    path.unlink()
    try:
        proc = snakemake("-n", *CONFIG, cwd=built, check=False)
    finally:
        path.write_bytes(original)
        os.utime(path, (st.st_atime, st.st_mtime))
    assert proc.returncode == 1
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and name in lines[0], proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
