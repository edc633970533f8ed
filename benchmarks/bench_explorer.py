"""The Jupyter explorer's redraw per control change, before and after (Agg backend).

``python benchmarks/bench_explorer.py [--baseline 5803c77] [--repeat 9]``

For each control (the six sliders, the model, one option) the explorer is moved back and
forth between two values ``--repeat`` times; each change is timed from the control value
to the PNG image the widget shows (``Explorer.set``: the view recomputed for that one
condition, the artists moved, the image drawn and encoded). Printed: the median wall time
and the median CPU time of the process per change [ms], and before/after ratios.

"Before" is the code of commit ``--baseline`` (``cyclimb/`` taken with ``git archive`` into a
temporary folder and run in a subprocess), whose widget recomputed the view, moved the
artists and then showed the figure with IPython's ``display``; the inline backend drew the
whole figure for that with ``print_figure(fig, "png", bbox_inches="tight")``, which is timed
here in its place. On a shared machine the CPU time is the steadier of the two figures.

The table goes to stderr; stdout gets one JSON object (``rows``: each control's before and
after CPU time, as ``benchmarks/run_all.py`` reads it, and ``wall``, ``cpu`` in full).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: Each control and the two values it moves between (defaults in between: 64 rpm, 75 %).
CONTROLS = {
    "rpm": (40.0, 90.0),
    "accel": (1.0, 3.0),
    "saddle_pct": (72.0, 78.0),
    "height": (1.7, 1.9),
    "mass": (60.0, 90.0),
    "crank_angle_deg": (45.0, 135.0),
    "model": ("printed", "consistent"),
    "knee_branch": ("minus", "plus"),
}


def measure(repeat: int, legacy: bool) -> dict:
    """Median wall and CPU time [ms] per change of each control, in this process."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.style.use("cyclimb.figures.paper")
    from cyclimb.app import explore

    ex = explore.Explorer(explore.State())
    if legacy:
        from IPython.core.pylabtools import print_figure

        def change(**values):
            ex.set(render=False, **values)
            print_figure(ex.fig, "png", bbox_inches="tight")
    else:
        def change(**values):
            ex.set(**values)

    change(rpm=64.0)  # the first image (and the first draw's caches) outside the timing
    out = {}
    for name, values in CONTROLS.items():
        change(**{name: values[1]})
        wall, cpu, layers = [], [], set()
        for i in range(repeat):
            t0, c0 = time.perf_counter(), time.process_time()
            change(**{name: values[i % 2]})
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
            if not legacy:
                layers.add(ex.figure.redrawn)
        change(**{name: getattr(explore.State(), name, "default")})
        out[name] = {"wall_ms": 1e3 * statistics.median(wall),
                     "cpu_ms": 1e3 * statistics.median(cpu),
                     "redrawn": ",".join(sorted(layers))}
    return out


def measure_commit(rev: str, repeat: int) -> dict:
    """:func:`measure` on commit ``rev``'s ``cyclimb/``, in a subprocess."""
    with tempfile.TemporaryDirectory(prefix="bench_explorer_") as tmp:
        archive = Path(tmp) / "src.tar"
        with archive.open("wb") as fh:
            subprocess.run(["git", "-C", str(ROOT), "archive", rev, "cyclimb"], stdout=fh,
                           check=True)
        with tarfile.open(archive) as tar:
            tar.extractall(tmp, filter="data")
        env = {**os.environ, "PYTHONPATH": tmp}
        res = subprocess.run([sys.executable, __file__, "--measure", "--legacy",
                              "--repeat", str(repeat)], env=env, check=True,
                             capture_output=True, text=True, cwd=ROOT)
    return json.loads(res.stdout)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--baseline", "--before", default="5803c77", help="commit to compare with")
    p.add_argument("--repeat", type=int, default=9, help="changes timed per control")
    p.add_argument("--measure", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--legacy", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.measure:
        print(json.dumps(measure(args.repeat, args.legacy)))
        return 0
    load = os.getloadavg()
    before = measure_commit(args.baseline, args.repeat)
    after = measure(args.repeat, legacy=False)
    doc = {"baseline": args.baseline, "repeat": args.repeat, "load_average_start": load,
           "load_average_end": os.getloadavg(), "before": before, "after": after,
           "rows": {f"{name} CPU": {"before": before[name]["cpu_ms"],
                                    "after": after[name]["cpu_ms"], "unit": "ms"}
                    for name in CONTROLS}}
    err = sys.stderr
    print(f"explorer redraw per control change, median of {args.repeat} [ms]; load average "
          f"{load[0]:.1f} at the start, {doc['load_average_end'][0]:.1f} at the end", file=err)
    print(f"| control | before {args.baseline} wall / CPU | after wall / CPU | ratio (CPU) "
          "| layers redrawn |", file=err)
    print("| --- | --- | --- | --- | --- |", file=err)
    for name in CONTROLS:
        b, a = before[name], after[name]
        print(f"| {name} | {b['wall_ms']:.0f} / {b['cpu_ms']:.0f} | {a['wall_ms']:.0f} / "
              f"{a['cpu_ms']:.0f} | {b['cpu_ms'] / a['cpu_ms']:.1f} x | {a['redrawn']} |",
              file=err)
    json.dump(doc, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
