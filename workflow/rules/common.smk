# Shared definitions: the figure registry, models, code that results depend on.

import os
import re
import sys
from pathlib import Path

import csv
import json

from cyclimb.app import pipeline as pipeline_steps

# figures.only (optional) restricts a run to some figure ids, e.g. the CI config.
ONLY = config["figures"].get("only", [])
# figures.formats (optional, default png): the files each figure is written as. The report
# shows the PNGs; config/full.yaml adds PDF vector copies.
FORMATS = config["figures"].get("formats", ["png"])
FORMATS_ARG = ",".join(FORMATS)  # as the figure steps take it: png,pdf
# Figure ids per notebook, read from the registry (cyclimb.figures.registry validates it;
# reading the CSV here keeps Snakemake's start-up free of matplotlib). REGISTERED holds
# every id; FIGURES the ids figures.only keeps (notebooks that draw a fixed set, subjects
# and uncertainty, use REGISTERED).
REGISTERED, FIGURES, THESIS_FIGURES = {}, {}, {}
with open("data/figures.csv", newline="") as _fh:
    for _row in csv.DictReader(_fh):
        REGISTERED.setdefault(_row["notebook"], []).append(_row["figure"])
        _thesis = THESIS_FIGURES.setdefault(_row["notebook"], [])
        if _row["thesis_number"] and (not ONLY or _row["figure"] in ONLY):
            _thesis.append(_row["figure"])  # the overlays pair thesis figures only
        _ids = FIGURES.setdefault(_row["notebook"], [])
        if not ONLY or _row["figure"] in ONLY:
            _ids.append(_row["figure"])
# The one software environment, for --software-deployment-method conda users.
CONDA_ENV = "../../environment/environment.yml"
MODELS = config["models"]
FAMILIES = ["profiles", "acceleration", "cadence", "saddle", "friction"]


# Data tables every model step reads (Table 4.1, the segment lengths of eqs 3.113-3.116,
# the anthropometric tables; cyclimb.io.files): the rules derive theirs (step_inputs).
MODEL_DATA = [
    "data/table4_1_parameters.csv",
    "data/drillis_contini_lengths.csv",
    "data/anthropometry.csv",
]
# The subject responses of Tables 3.1-3.6 and the sha256 every reader checks them against
# (cyclimb.evidence.subject_data.load_responses).
RESPONSES = {
    "responses": "data/subject_responses.csv",
    "responses_sha256": "data/subject_responses.sha256",
}
# Everything else a stage adds to rule all (stats, validation, claims, report ...).
EXTRA_TARGETS = []


# ------------------------------------------------------------------ the step contract
# Every step is a function of (settings, named inputs, named outputs). A rule that runs a
# step of cyclimb.app.steps writes its interface once:
#     input:  **step_inputs("sweep"), other=...,     (code and data derived from imports)
#     params: job=step_job({"n_angles": ...}),       (the settings, from config)
#     shell:  step("sweep")
# A notebook rule takes the same code and data inputs (step_inputs(notebook="name")) and
# passes its parameters with papermill -p (papermill() below).


def step_inputs(step=None, notebook=None, modules=()):
    """The code and data inputs of a step: the files of every ``cyclimb`` module the step's
    module (cyclimb.app.pipeline.STEPS) or the notebook notebooks/NAME.py imports, and the
    data/ files those modules name (cyclimb.app.code_inputs, through the start-up cache).
    """
    names = [*modules]
    if step is not None:
        names += ["cyclimb.app.pipeline", pipeline_steps.module_of(step)]
    path = None if notebook is None else f"notebooks/{notebook}.py"
    return STARTUP.step_inputs(*names, notebook=path)


def _named(files, skip):
    """A rule's named input or output files as {name: path or [paths]}."""
    return {
        name: str(value) if isinstance(value, str) else [str(v) for v in value]
        for name, value in files.items()
        if name not in skip
    }


def step_job(settings=None, skip=("code", "data")):
    """params.job of a step: one JSON object of the settings (``settings`` with the job's
    wildcards) and the rule's named inputs (but ``skip``, the ones the step reads through
    the package) and outputs, as cyclimb.app.pipeline reads it. Snakemake records it, so a
    changed value reruns the step."""

    def job(wildcards, input, output):
        values = {**(settings or {}), **dict(wildcards.items())}
        return json.dumps(
            {
                "settings": values,
                "input": _named(input, skip),
                "output": _named(output, ()),
            },
            sort_keys=True,
        )

    return job


def step(name, threads=False):
    """Shell command of a rule that runs step ``name`` with its params.job (and, with
    ``threads``, the job's cores)."""
    cores = " --threads {threads}" if threads else ""
    return (
        f"python -m cyclimb.app.pipeline {name} {{params.job:q}}{cores} > {{log}} 2>&1"
    )


def final_targets():
    return ["figures/index.csv", *EXTRA_TARGETS]


def papermill(arguments):
    """Shell command of a notebook rule: papermill (through cyclimb.app.notebook_engine, which
    loads it about 1 s faster) with IPC kernels (no port races when -j2 starts several at
    once), run in the project folder, so that the paths the rule passes
    (from its {input}, {output} and params) are the project's; a notebook's own defaults
    (../results/...) are for opening it in notebooks/."""
    return (
        "python -m cyclimb.app.notebook_engine run "
        "{input.nb:q} {output.nb:q} -k cyclimb --engine cyclimb "
        f"--cwd . --log-level WARNING {arguments}"
    )


def folder(path):
    """The folder of an input or output path (a notebook parameter for a set of files)."""
    return os.path.dirname(str(path))


def _csv(values):
    """Comma-separated numbers for a command line."""
    return ",".join(f"{v:g}" for v in values)


def report_products(wildcards):
    """Outputs of every other rule whose only wildcard is {model}, over MODELS.

    The report renders whatever the pipeline makes (a missing input is a visible "not
    built" note), so it depends on all of it: a stage added later needs no edit here.
    Outputs with other wildcards are intermediate (their rule's consumers are listed).
    """
    products = set()
    for r in workflow.rules:
        if r.name in ("report", "all"):
            continue
        for f in r.output:
            # drop wildcard constraints: {model,a|b} -> {model}
            pattern = re.sub(r"\{\s*(\w+)\s*,[^}]*\}", r"{\1}", str(f))
            if set(re.findall(r"\{(\w+)\}", pattern)) <= {"model"} and not f.is_temp:
                products.update(expand(pattern, model=MODELS))
    return sorted(products)


def external_mirror():
    """The measured-data mirror for the rules: config ``external_mirror`` (relative to the
    project), else $CYCLIMB_EXTERNAL_MIRROR, else "" (download into .cache/external/).
    """
    return STARTUP.mirror  # cyclimb.io.external.resolve_mirror of the checked config


def check_data_inputs():
    """Stop with one line if a declared input under data/ is missing.

    Snakemake keeps an existing output whose source input was deleted (it takes the output
    for a file without a producer), so a deleted data table would leave stale results.
    """
    readers = {}
    for r in workflow.rules:
        for f in r.input:
            if isinstance(f, str) and f.startswith("data/"):
                readers.setdefault(f, []).append(r.name)
    missing = sorted(f for f in readers if not os.path.exists(f))
    if missing:
        f = missing[0]
        sys.exit(
            f"error: {f} is missing; rules {', '.join(sorted(set(readers[f])))} read it "
            f"(restore it, e.g. git checkout -- {f})"
        )


# The model cyclimb.studies.measured drives with measured pedal loads (its only one).
MEASURED_MODEL = "consistent"


def measured_inputs(wildcards):
    """The measured-load tables (rule measured_loads), for the model they drive."""
    if wildcards.model != MEASURED_MODEL:
        return []
    return list(rules.measured_loads.output)


def measured_status(wildcards):
    """The status table of the measured-load checks, for MEASURED_MODEL only."""
    if wildcards.model != MEASURED_MODEL:
        return []
    return rules.measured_loads.output.status


def config_sources():
    """Where `config` came from, in the order Snakemake merged it (each overrides the ones
    before it, key by key): the Snakefile's `configfile:`, each --configfile, then
    "--config" for values given on the command line. Paths are relative to the project.

    Snakemake 9 lists the --configfile files first in `workflow.configfiles` (then the
    `configfile:` ones as they load) but merges them after, so the order is rebuilt here.
    """
    cli = [Path(f).absolute() for f in workflow.overwrite_configfiles]
    own = [f for f in workflow.configfiles if Path(f).absolute() not in cli]
    if workflow.config_settings.replace_workflow_config:
        own = []  # --replace-workflow-config discarded them
    files = [os.path.relpath(f) for f in [*own, *cli]]
    return files + (["--config"] if workflow.config_settings.config else [])
