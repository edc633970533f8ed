"""``cyclimb fit``: the command line of :mod:`cyclimb.studies.fit` (one rider's reach, joint
moments and bike-fit rules), with the one-page summary of :mod:`cyclimb.figures.fit`.
"""

from __future__ import annotations

import argparse
import json
import sys

from cyclimb.studies import fit, fit_text


def build_parser():
    p = argparse.ArgumentParser(
        prog="cyclimb fit",
        description="One rider: saddle heights in millimetres (bottom-bracket centre to "
                    "saddle top along the seat tube) for the thesis's recommendations "
                    "(Table 5.1, section 5.3), the knee-flexion and inseam rules "
                    "(data/bikefit_rules.csv), and the joint moments there. A research "
                    "model, not medical advice.")
    p.add_argument("--height", type=float, required=True, help="rider height H [m], 1.2-2.2")
    p.add_argument("--mass", type=float, required=True, help="rider mass M_R [kg], 20-250")
    p.add_argument("--inseam", type=float, default=None,
                   help="inseam, floor to crotch standing [m]; needed by the inseam rules "
                        "(not estimated from height); warns when it is more than 15 %% from "
                        "the thigh + shank length 0.491 H (Drillis & Contini 1966)")
    p.add_argument("--use", choices=fit.USES + ("all",), default="all",
                   help="what the bicycle is for (default: all three)")
    p.add_argument("--format", choices=("text", "json"), default="text", dest="fmt",
                   help="output format (default text; json has stable keys)")
    p.add_argument("--all-readings", action="store_true",
                   help="after the summary, every reading of saddle height, foot angle and "
                        "knee branch with each rule's verdict (default: each model's default "
                        "reading only)")
    p.add_argument("--plot", default=None, help="write a one-page PNG summary to this path")
    return p


def main_fit(argv=None) -> int:
    """Entry point of ``cyclimb fit``; returns the exit code (2 for a bad rider)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    uses = fit.USES if args.use == "all" else (args.use,)
    try:
        result = fit.analyse(args.height, args.mass, inseam=args.inseam, uses=uses)
    except ValueError as err:
        print(f"cyclimb fit: error: {err}", file=sys.stderr)
        return 2
    for warning in result["warnings"]:
        print(f"cyclimb fit: warning: {warning}", file=sys.stderr)
    if args.plot:
        from cyclimb.figures.fit import write_fit_summary

        write_fit_summary(result, args.plot)
    if args.fmt == "json":
        text = json.dumps(result, indent=2, sort_keys=True, allow_nan=False) + "\n"
    else:
        text = fit_text.render(result, all_readings=args.all_readings)
    sys.stdout.write(text)
    return 0
