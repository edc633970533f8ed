"""The subject-statistics step (rule ``subject_tables``) and its Firth fit per resample,
before and after.

``python benchmarks/bench_subjects.py [--baseline 0bf845f] [--resamples 999]
[--per-resample 100]``

Each version runs in its own Python process (``cyclimb/`` and ``data/`` of commit
``--baseline`` taken with ``git archive`` into a temporary folder; this checkout for
"after"):

- the step: ``cyclimb.app.steps.subjects.subject_tables`` with ``--resamples``
  subject-bootstrap resamples (config ``subjects.bootstrap_resamples``, 999 by default),
  every table written to a temporary folder (without ``model_averages``, a pipeline
  output, so ``ordering_agreement`` is left out). Timed: the process from start to exit
  (wall; CPU user + sys, imports included, as a snakemake job spends it) and the step
  call alone (CPU).
- the fit per resample: ``stats_ordinal.bootstrap_firth`` with ``--per-resample``
  resamples (seed 0), CPU time divided by their number.

The tables the two versions write are compared byte for byte (``differing_tables``).
A ``--baseline`` without this step (before commit 0bf845f the notebook computed the
tables) is measured at 0bf845f instead; ``baseline_used`` says which.

The table goes to stderr; stdout gets one JSON object (``rows``: before and after, as
``benchmarks/run_all.py`` reads it, and each version's measurements in full). On a shared
machine the CPU times are the steadier figures.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from before_after import export, print_table

ROOT = Path(__file__).resolve().parents[1]
#: The first commit with the step (cyclimb.app.steps.subjects) as measured here.
FIRST_WITH_STEP = "0bf845f"
STEP_MODULE = "cyclimb/app/steps/subjects.py"


def measure(resamples: int, per_resample: int, out: Path) -> dict:
    """Time the step and the bootstrap fits in this process (run as ``--measure``)."""
    import resource

    c0 = time.process_time()
    from cyclimb.app.steps.subjects import subject_tables
    from cyclimb.evidence import stats_ordinal
    from cyclimb.evidence.subject_data import load_responses
    from cyclimb.evidence.subject_tables import TABLES

    data = Path(os.environ["BENCH_DATA"])
    inputs = {"responses": data / "subject_responses.csv",
              "responses_sha256": data / "subject_responses.sha256",
              "summary_rows": data / "table_summary_rows.csv"}
    outputs = {**{t: out / f"{t}.csv" for t in TABLES}, "limitations": out / "limitations.txt"}
    imports = time.process_time() - c0
    c0 = time.process_time()
    subject_tables({"bootstrap_resamples": resamples}, inputs, outputs)
    step = time.process_time() - c0
    responses = load_responses(inputs["responses"], sha256_path=inputs["responses_sha256"])
    c0 = time.process_time()
    stats_ordinal.bootstrap_firth(responses, n_boot=per_resample)
    per = (time.process_time() - c0) / per_resample
    ru = resource.getrusage(resource.RUSAGE_SELF)
    return {"imports_cpu_s": imports, "step_cpu_s": step, "fit_per_resample_cpu_ms": 1e3 * per,
            "process_cpu_s": ru.ru_utime + ru.ru_stime}


def run(tree: Path, resamples: int, per_resample: int, out: Path) -> dict:
    """:func:`measure` with ``tree``'s cyclimb and data, in a subprocess."""
    env = {**os.environ, "PYTHONPATH": str(tree), "BENCH_DATA": str(tree / "data")}
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, __file__, "--measure", "--resamples", str(resamples),
                          "--per-resample", str(per_resample), "--out", str(out)], env=env,
                         check=True, capture_output=True, text=True, cwd=tree)
    doc = json.loads(res.stdout)
    doc["process_wall_s"] = time.perf_counter() - t0
    return doc


def has_step(rev: str) -> bool:
    return subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{rev}:{STEP_MODULE}"],
                          capture_output=True).returncode == 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--baseline", "--before", default=FIRST_WITH_STEP,
                   help="commit to compare with")
    p.add_argument("--resamples", type=int, default=999, help="bootstrap resamples of the step")
    p.add_argument("--per-resample", type=int, default=100,
                   help="resamples timed for the fit per resample")
    p.add_argument("--measure", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--out", type=Path, help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.measure:
        print(json.dumps(measure(args.resamples, args.per_resample, args.out)))
        return 0
    used = args.baseline if has_step(args.baseline) else FIRST_WITH_STEP
    load = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="bench_subjects_") as tmp:
        tmp = Path(tmp)
        (tmp / "before_out").mkdir()
        (tmp / "after_out").mkdir()
        before = run(export(used, tmp / "before_tree"), args.resamples, args.per_resample,
                     tmp / "before_out")
        after = run(ROOT, args.resamples, args.per_resample, tmp / "after_out")
        differing = sorted(f.name for f in (tmp / "after_out").iterdir()
                           if not (tmp / "before_out" / f.name).is_file()
                           or f.read_bytes() != (tmp / "before_out" / f.name).read_bytes())
    rows = {"step wall": ("process_wall_s", "s"), "step CPU": ("process_cpu_s", "s"),
            "step call CPU": ("step_cpu_s", "s"),
            "Firth fit per resample CPU": ("fit_per_resample_cpu_ms", "ms")}
    doc = {"baseline": args.baseline, "baseline_used": used, "resamples": args.resamples,
           "per_resample": args.per_resample, "load_average_start": load,
           "load_average_end": os.getloadavg(), "before": before, "after": after,
           "differing_tables": differing,
           "rows": {name: {"before": before[key], "after": after[key], "unit": unit}
                    for name, (key, unit) in rows.items()}}
    err = sys.stderr
    print(f"subject_tables step, {args.resamples} resamples; fit per resample over "
          f"{args.per_resample}; load average {load[0]:.1f} at the start, "
          f"{doc['load_average_end'][0]:.1f} at the end", file=err)
    print_table("measure", used, doc["rows"], differing, ratio=".1f")
    json.dump(doc, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
