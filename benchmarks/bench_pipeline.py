"""Benchmark of the Snakemake pipeline, before and after (run on demand).

    python benchmarks/bench_pipeline.py [--baseline REF] [--jobs 2] [--configfile FILE]

For the code of ``--baseline`` (a git ref, exported with ``git archive``) and of this
checkout (its tracked files), each in its own temporary folder with ``../shared`` beside
it, it times

1. a clean ``snakemake -jJOBS`` of the default target (everything, report included),
2. a no-op rerun,
3. a one-value config change (``sweep.profile_rpm`` gains 120 rpm): which jobs rerun and
   how long the rerun takes,

and prints JSON with the times, the before/after ratios and the per-rule job time of the
clean run (from Snakemake's benchmark-free log: wall time of each job). Numba's cache is
per checkout, so the clean run of this checkout includes compiling the kernel once.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
CHANGE = ("profile_rpm: [10, 50, 64, 80, 110, 130]", "profile_rpm: [10, 50, 64, 80, 110, 120, 130]")


def run(args, cwd):
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    env.pop("PYTHONPATH", None)  # each copy imports its own cyclimb (see _pth below)
    env["PYTHONPATH"] = str(cwd)
    t0 = time.perf_counter()
    proc = subprocess.run([str(BIN / "snakemake"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True)
    dt = time.perf_counter() - t0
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
    out = {}
    out["clean_s"], text = run([f"-j{j}", *extra], root)
    out["clean_job_seconds"] = job_seconds(text)
    out["noop_s"], _ = run([f"-j{j}", *extra], root)
    cfg = root / "config/config.yaml"
    text = cfg.read_text()
    if CHANGE[0] not in text:
        raise SystemExit(f"{cfg} has no '{CHANGE[0]}' to change")
    (root / "config/changed.yaml").write_text(text.replace(*CHANGE))
    _, dry = run(["-n", "--configfile", "config/changed.yaml", *extra], root)
    out["one_value_change_jobs"] = jobs(dry)
    out["one_value_change_s"], _ = run([f"-j{j}", "--configfile", "config/changed.yaml", *extra],
                                       root)
    return out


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
                                for k in ("clean_s", "noop_s", "one_value_change_s")}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    result["load_average_end"] = os.getloadavg()
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
