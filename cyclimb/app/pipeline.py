"""The one interface of the pipeline's steps: ``python -m cyclimb.app.pipeline STEP [JOB]``.

Every step a Snakemake rule runs outside a notebook is a function
``step(settings, inputs, outputs)`` (:data:`STEPS` names its module: most are in
:mod:`cyclimb.app.steps`). ``JOB`` is one JSON object
``{"settings": {...}, "input": {...}, "output": {...}}`` (each key optional):
``settings`` the rule's values, ``input`` and ``output`` its named files (a path, or a
list of paths). The helper ``step_job`` of ``workflow/rules/common.smk`` writes it from
the rule's params, wildcards and input/output names, and Snakemake records it as a param,
so a step reruns exactly when one of its values changes. ``--threads N`` adds ``threads``
(the job's cores) to the settings.

By hand, e.g. the report without its PDF:
``python -m cyclimb.app.pipeline report '{"settings": {"pdf": false}}'``.

A bad value or table (``ValueError``) is one line, ``error: STEP: ...``, and exit status 1.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from collections.abc import Mapping

#: Step -> module (under :mod:`cyclimb.app`) defining the function of that name. The
#: module is imported only when its step runs (a job loads only the studies it uses), and
#: its imports are the rule's code inputs (workflow/rules/common.smk, ``step_inputs``).
STEPS = {
    "sweep": "steps.sweeps", "readings": "steps.sweeps", "friction": "steps.sweeps",
    "reach": "steps.sweeps", "model_averages": "steps.sweeps", "saddle_scan": "steps.sweeps",
    "segments": "steps.sweeps",
    "constant_power": "steps.constant_power", "measured": "steps.measured",
    "published": "steps.published",
    "uq_chunk": "steps.uncertainty", "uq_merge": "steps.uncertainty",
    "uq_sobol": "steps.uncertainty", "uq_reference": "steps.uq_reference",
    "validation_tables": "steps.validation_verdicts", "claim_tables": "steps.claims",
    "subject_tables": "steps.subjects",
    "overlay": "steps.figures", "index": "steps.figures",
    "animation": "steps.animation",
    "poses": "explore_page", "explorer_page": "explore_page",
    "report_figures": "report_figures",
    "report": "steps.report",
}


def module_of(step: str) -> str:
    """The module (dotted name) that defines ``step``."""
    if step not in STEPS:
        raise ValueError(f"no step {step!r}; steps: {', '.join(sorted(STEPS))}")
    return f"cyclimb.app.{STEPS[step]}"


def parse_job(text: str) -> tuple[dict, dict, dict]:
    """``(settings, inputs, outputs)`` of a JSON job (``@FILE`` reads it from FILE)."""
    if text.startswith("@"):
        with open(text[1:]) as fh:
            text = fh.read()
    try:
        job = json.loads(text)
    except json.JSONDecodeError as err:
        raise ValueError(f"the job is not JSON ({err}): {text[:80]}") from None
    if not isinstance(job, Mapping):
        raise ValueError(f"the job is not a JSON object: {text[:80]}")
    unknown = set(job) - {"settings", "input", "output"}
    if unknown:
        raise ValueError(f"the job has unknown keys {sorted(unknown)} (settings, input, "
                         f"output)")
    parts = [job.get(k, {}) for k in ("settings", "input", "output")]
    for key, part in zip(("settings", "input", "output"), parts, strict=True):
        if not isinstance(part, Mapping):
            raise ValueError(f"the job's {key} is not a JSON object")
    return dict(parts[0]), dict(parts[1]), dict(parts[2])


def run(step: str, settings: Mapping, inputs: Mapping, outputs: Mapping) -> None:
    """Run ``step`` with its settings and named files."""
    func = getattr(importlib.import_module(module_of(step)), step)
    func(dict(settings), dict(inputs), dict(outputs))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m cyclimb.app.pipeline",
                                description=__doc__.split("\n\n")[0])
    p.add_argument("step", choices=sorted(STEPS))
    p.add_argument("job", nargs="?", default="{}",
                   help='JSON {"settings": ..., "input": ..., "output": ...} or @FILE')
    p.add_argument("--threads", type=int, default=None, help="cores of the job")
    args = p.parse_args(argv)
    import numpy as np

    np.seterr(all="ignore")
    try:
        settings, inputs, outputs = parse_job(args.job)
        if args.threads is not None:
            settings["threads"] = args.threads
        run(args.step, settings, inputs, outputs)
    except ValueError as err:  # a bad value or table: one line in the rule's log, no output
        print(f"error: {args.step}: {' '.join(str(err).split())}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
