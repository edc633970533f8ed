"""Benchmark of the Snakemake pipeline, before and after (run on demand).

    python benchmarks/bench_pipeline.py [--baseline REF] [--jobs 2] [--configfile FILE]

For the code of ``--baseline`` (a git ref, exported with ``git archive``) and of this
checkout (its tracked files), each in its own temporary folder with ``../shared`` beside
it, it times

1. a clean ``snakemake -jJOBS`` of the default target (everything, report included),
2. a no-op rerun,
3. a one-value config change (``sweep.profile_rpm`` gains 120 rpm): which jobs rerun and
   how long the rerun takes,

and prints JSON with the times, the CPU time of each run (user + system of every process
snakemake waited for, jobs included), the before/after ratios and the per-rule job time of
the clean run (from Snakemake's benchmark-free log: wall time of each job), with the figure
jobs (``*_figures``, ``*_overlay``, ``linkage_animation``, ``figure_index``) before and after
in one table, ``figure_jobs``. Numba's cache is per checkout, so the clean run of this
checkout includes compiling the kernel once.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
#: The rules that draw figures: ``figure_jobs`` compares their job time before and after.
FIGURE_RULES = re.compile(r"_figures$|_overlay$|^linkage_animation$|^figure_index$")
CHANGE = ("profile_rpm: [10, 50, 64, 80, 110, 130]", "profile_rpm: [10, 50, 64, 80, 110, 120, 130]")


def _children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(args, cwd, cpu=None, key=""):
    """Run snakemake ``args`` in ``cwd``; returns (wall seconds, output). With ``cpu`` (a
    dict), ``cpu[key]`` gets the run's CPU seconds (its processes and their children)."""
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    env.pop("PYTHONPATH", None)  # each copy imports its own cyclimb (see _pth below)
    env["PYTHONPATH"] = str(cwd)
    t0, c0 = time.perf_counter(), _children_cpu_s()
    proc = subprocess.run([str(BIN / "snakemake"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if cpu is not None:
        cpu[key] = round(_children_cpu_s() - c0, 1)
    if proc.returncode != 0:
        logs = sorted(set(re.findall(r"log: (\S+) \(check log", proc.stdout + proc.stderr)))
        tails = "".join(f"\n== {f}\n" + (Path(cwd) / f).read_text(errors="replace")[-3000:]
                        for f in logs if (Path(cwd) / f).exists())
        raise SystemExit(f"snakemake {' '.join(args)} in {cwd} failed:\n"
                         f"{proc.stderr[-3000:]}{tails}")
    return dt, proc.stdout + proc.stderr


def jobs(text):
    block = text.split("Job stats:")[1].split("\n\n")[0] if "Job stats:" in text else ""
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", block, re.M)
            if m.group(1) != "total"}


def job_seconds(text: str) -> dict:
    """Summed wall time of the jobs of each rule [s], from Snakemake's timestamped output
    ("[date]" then "rule NAME:" ... "jobid: N" at the start, "Finished jobid: N" at the end;
    1 s resolution)."""
    from datetime import datetime

    now, rule, start, total = None, None, {}, {}
    for line in text.splitlines():
        s = line.strip()
        m = re.match(r"^\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]$", s)
        if m:
            now = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
            continue
        m = re.match(r"^(?:local)?rule (\w+):$", s)
        if m:
            rule = m.group(1)
            continue
        m = re.match(r"^jobid: (\d+)$", s)
        if m and rule and now:
            start[m.group(1)] = (rule, now)
            rule = None
            continue
        m = re.match(r"^Finished jobid: (\d+)", s)
        if m and m.group(1) in start and now:
            name, t0 = start.pop(m.group(1))
            total[name] = total.get(name, 0.0) + (now - t0).total_seconds()
    return dict(sorted(total.items(), key=lambda kv: -kv[1]))


def tracked_copy(dest: Path) -> Path:
    files = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout.split()
    for f in files:
        if (REPO / f).is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / f, dest / f)
    return dest


def export(ref: str, dest: Path) -> Path:
    dest.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", ref], cwd=REPO, capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    return dest


def bench(root: Path, j: int, extra) -> dict:
    out, cpu = {}, {}
    out["clean_s"], text = run([f"-j{j}", *extra], root, cpu, "clean_cpu_s")
    out["clean_job_seconds"] = job_seconds(text)
    out["noop_s"], _ = run([f"-j{j}", *extra], root, cpu, "noop_cpu_s")
    cfg = root / "config/config.yaml"
    text = cfg.read_text()
    if CHANGE[0] not in text:
        raise SystemExit(f"{cfg} has no '{CHANGE[0]}' to change")
    (root / "config/changed.yaml").write_text(text.replace(*CHANGE))
    _, dry = run(["-n", "--configfile", "config/changed.yaml", *extra], root)
    out["one_value_change_jobs"] = jobs(dry)
    out["one_value_change_s"], _ = run([f"-j{j}", "--configfile", "config/changed.yaml", *extra],
                                       root, cpu, "one_value_change_cpu_s")
    out.update(cpu)
    return out


def figure_jobs(result: dict) -> dict:
    """Job time of each figure rule in the clean runs [s]: ``{rule: {before, after,
    ratio}}`` and their ``total`` (``before``/``ratio`` only when there is a baseline)."""
    runs = {k: result[k]["clean_job_seconds"] for k in ("before", "after") if k in result}
    rules = sorted({r for secs in runs.values() for r in secs if FIGURE_RULES.search(r)})
    table = {}
    for rule in [*rules, "total"]:
        row = {k: (sum(v for r, v in secs.items() if r in rules) if rule == "total"
                   else secs.get(rule, 0.0)) for k, secs in runs.items()}
        if row.get("before") is not None and row.get("after"):
            row["ratio"] = round(row["before"] / row["after"], 2)
        table[rule] = row
    return table


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--baseline", default="94b9d9e",
                   help="git ref of the code before (default: 94b9d9e, the landing before "
                        "the issue-14 pipeline work; benchmarks/README.md)")
    p.add_argument("--no-baseline", action="store_true", help="time this checkout only")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--configfile", help="extra --configfile for every run (e.g. a full-scale one)")
    p.add_argument("--omit-from", nargs="*", default=[],
                   help="rules left out with their dependants (e.g. report, when it cannot build)")
    a = p.parse_args(argv)
    extra = ["--configfile", a.configfile] if a.configfile else []
    if a.omit_from:
        extra += ["--omit-from", *a.omit_from]
    tmp = Path(tempfile.mkdtemp(prefix="cyclimb-bench-"))
    shared = (REPO.parent / "shared").resolve()
    result = {"load_average_start": os.getloadavg()}
    try:
        versions = {"after": tracked_copy(tmp / "after" / "main")}
        if not a.no_baseline:
            versions["before"] = export(a.baseline, tmp / "before" / "main")
        for name, root in versions.items():
            if shared.exists():
                (root.parent / "shared").symlink_to(shared)
            result[name] = bench(root, a.jobs, extra)
            print(json.dumps({name: result[name]}), file=sys.stderr, flush=True)
        if "before" in result:
            result["ratios"] = {k: result["before"][k] / result["after"][k]
                                for k in ("clean_s", "noop_s", "one_value_change_s",
                                          "clean_cpu_s")}
        result["figure_jobs"] = figure_jobs(result)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    result["load_average_end"] = os.getloadavg()
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
