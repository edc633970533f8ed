"""The published-values and reading-sweep steps (rules ``published_study`` and
``reading_sweeps``), before and after.

``python benchmarks/bench_steps.py [--baseline 3bc8fde] [--models consistent printed]
[--repeat 2]``

Each step runs as a pipeline job does, ``python -m cyclimb.app.pipeline STEP JOB``, with
the default config's settings (``config/config.yaml``, read as the rules read it), once
with ``cyclimb/`` and ``data/`` of commit ``--baseline`` (``git archive`` into a temporary
folder) and once with this checkout, each writing its tables to a temporary folder.
Timed: the process from start to exit, wall and CPU (user + sys of the child, imports
included; the best of ``--repeat`` runs: the first run in a fresh tree also compiles
numba's kernels into its cache). The tables the two versions write are compared
byte for byte (``differing_tables``). A ``--baseline`` without the step modules (before
the step contract) is measured at 3bc8fde instead; ``baseline_used`` says which.

The measured data's mirror is ``$CYCLIMB_EXTERNAL_MIRROR`` (else the steps download into
``.cache/``). The table goes to stderr; stdout gets one JSON object (``rows``: before and
after, as ``benchmarks/run_all.py`` reads it). On a shared machine the CPU times are the
steadier figures.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from before_after import export, print_table

ROOT = Path(__file__).resolve().parents[1]
#: The first commit measured here with both steps as ``cyclimb.app.steps`` functions.
FIRST_WITH_STEPS = "3bc8fde"
STEP_MODULES = ("cyclimb/app/steps/published.py", "cyclimb/app/steps/sweeps.py")
PUBLISHED = ("model_values", "cadence_map", "bands", "work", "loads", "readings")


def jobs(config: dict, model: str, out: Path) -> dict:
    """``{step: job}`` of one model, the settings as workflow/rules/{validation,claims}.smk
    write them."""
    sweep = config["sweep"]
    mirror = os.environ.get("CYCLIMB_EXTERNAL_MIRROR", "")
    return {
        "published": {
            "settings": {"model": model, "published": config["published"], "mirror": mirror,
                         "n_angles": config["n_angles"]},
            "input": {"published": "data/published_values.csv",
                      "sources": "data/external_sources.csv"},
            "output": {k: str(out / f"published_{k}.csv") for k in PUBLISHED}},
        "readings": {
            "settings": {"model": model,
                         **{k: sweep[k] for k in ("profile_rpm", "profile_accel_m_s2",
                                                  "accel_m_s2", "saddle_pct", "cadence_rpm")},
                         "friction_coeff": config["figures"]["friction_coeff"],
                         "n_angles": config["n_angles"],
                         "scan_rpm": config["claims"]["saddle_scan"]["rpm"],
                         "scan_saddle_pct": config["claims"]["saddle_scan"]["saddle_pct"]},
            "input": {},
            "output": {k: str(out / f"readings_{k}.csv")
                       for k in ("profiles", "averages", "scan")}},
    }


def run_step(tree: Path, step: str, job: dict, repeat: int) -> dict:
    """Best wall and CPU of ``repeat`` runs of one step process with ``tree``'s code."""
    env = {**os.environ, "PYTHONPATH": str(tree), "CYCLIMB_DATA": str(tree / "data")}
    best = None
    for _ in range(repeat):
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "cyclimb.app.pipeline", step, json.dumps(job)],
                       env=env, cwd=tree, check=True, capture_output=True)
        wall = time.perf_counter() - t0
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
        if best is None or cpu < best["cpu_s"]:
            best = {"wall_s": wall, "cpu_s": cpu}
    return best


def has_steps(rev: str) -> bool:
    return all(subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{rev}:{m}"],
                              capture_output=True).returncode == 0 for m in STEP_MODULES)


def main(argv=None) -> int:
    import yaml

    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--baseline", "--before", default=FIRST_WITH_STEPS,
                   help="commit to compare with")
    p.add_argument("--models", nargs="+", default=["consistent", "printed"])
    p.add_argument("--repeat", type=int, default=2, help="runs per step and version (best)")
    args = p.parse_args(argv)
    used = args.baseline if has_steps(args.baseline) else FIRST_WITH_STEPS
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    load = os.getloadavg()
    rows, differing, measured = {}, [], {}
    with tempfile.TemporaryDirectory(prefix="bench_steps_") as tmp:
        tmp = Path(tmp)
        before_tree = export(used, tmp / "before_tree")
        for model in args.models:
            for step in ("published", "readings"):
                got = {}
                for version, tree in (("before", before_tree), ("after", ROOT)):
                    out = tmp / f"{version}_{model}"
                    out.mkdir(exist_ok=True)
                    got[version] = run_step(tree, step, jobs(config, model, out)[step],
                                            args.repeat)
                measured[f"{step} {model}"] = got
                for key, unit in (("cpu_s", "CPU-s"), ("wall_s", "s")):
                    rows[f"{step} {model} {key[:-2]}"] = {"before": got["before"][key],
                                                          "after": got["after"][key],
                                                          "unit": unit}
            for f in sorted((tmp / f"after_{model}").iterdir()):
                twin = tmp / f"before_{model}" / f.name
                if not twin.is_file() or twin.read_bytes() != f.read_bytes():
                    differing.append(f"{model}/{f.name}")
    doc = {"baseline": args.baseline, "baseline_used": used, "repeat": args.repeat,
           "load_average_start": load, "load_average_end": os.getloadavg(),
           "steps": measured, "differing_tables": differing, "rows": rows}
    err = sys.stderr
    print(f"published and reading-sweep steps, default config; load average {load[0]:.1f} at "
          f"the start, {doc['load_average_end'][0]:.1f} at the end", file=err)
    print_table("step process", used, rows, differing, ratio=".2f")
    json.dump(doc, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
