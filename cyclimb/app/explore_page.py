"""The report's explorer page, run by ``workflow/rules/explore.smk``.

``python -m cyclimb.app.explore_page poses --model M --saddle 72,75,... --out poses.csv``
writes the linkage's joint positions over one revolution
(:func:`cyclimb.studies.poses.poses`, with the sweeps' saddle-height substitution).

``python -m cyclimb.app.explore_page page --models consistent,printed --profiles ...
--averages ... --poses ... --reach reach.csv --claims data/claims.csv --out page.html``
writes the standalone page (:mod:`cyclimb.report.interactive`) from those tables, with the
thesis's claimed crossings of Fig 4.36 from the claims ledger.
"""

from __future__ import annotations

import argparse
import sys

import pandas as pd

from cyclimb import io


def _floats(text: str) -> list[float]:
    return [float(v) for v in text.split(",") if v.strip()]


def _names(text: str) -> list[str]:
    return [v.strip() for v in text.split(",") if v.strip()]


def reach_ranges(reach: pd.DataFrame) -> dict[str, str]:
    """Model -> the saddle heights its default reading closes at (``reach.csv``)."""
    rows = reach[reach["model_default"].astype(str) == "True"]
    return {str(r.model): str(r.reachable) for r in rows.itertuples()}


def run_poses(args) -> None:
    from cyclimb.studies.poses import poses

    io.write_csv(poses(args.model, _floats(args.saddle), n_angles=args.angles), args.out)


def run_page(args) -> None:
    from cyclimb.app.report_figures import claimed_crossings
    from cyclimb.report import interactive

    models = _names(args.models)
    tables = {}
    for name in ("profiles", "averages", "poses"):
        paths = getattr(args, name)
        if len(paths) != len(models):
            raise SystemExit(f"error: --{name} needs one table per model ({len(models)}: "
                             f"{', '.join(models)}), got {len(paths)}")
        tables[name] = {m: pd.read_csv(p) for m, p in zip(models, paths, strict=True)}
    claims = pd.read_csv(args.claims, dtype=str, keep_default_na=False)
    data = interactive.page_data(tables["profiles"], tables["averages"], tables["poses"],
                                 reach_ranges=reach_ranges(pd.read_csv(args.reach)))
    start = {"rpm": args.rpm, "accel": args.accel, "saddle": args.saddle, "angle": args.angle,
             "model": args.model}
    doc = interactive.explorer_document(data, claimed=claimed_crossings(claims), start=start)
    out = interactive.write_page(doc, args.out)
    print(f"grid: {interactive.grid_summary(data)}")
    print(f"wrote {out} ({out.stat().st_size / 1e6:.2f} MB)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cyclimb.app.explore_page",
                                 description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("poses", help="joint positions over one revolution, per saddle height")
    p.add_argument("--model", required=True, choices=["consistent", "printed"])
    p.add_argument("--saddle", required=True, help="thesis saddle heights [%%], comma-separated")
    p.add_argument("--angles", type=int, default=72, help="crank angles per revolution")
    p.add_argument("--out", required=True)
    p.set_defaults(run=run_poses)
    q = sub.add_parser("page", help="the standalone explorer page")
    q.add_argument("--models", required=True, help="models, comma-separated, in table order")
    for name in ("profiles", "averages", "poses"):
        q.add_argument(f"--{name}", nargs="+", required=True, help=f"{name} table per model")
    q.add_argument("--reach", required=True, help="results/sweeps/reach.csv")
    q.add_argument("--claims", required=True, help="data/claims.csv")
    q.add_argument("--rpm", type=float, default=None, help="first crank speed shown [rpm]")
    q.add_argument("--accel", type=float, default=None, help="first acceleration [m/s^2]")
    q.add_argument("--saddle", type=float, default=None, help="first saddle height [%%]")
    q.add_argument("--angle", type=float, default=None, help="first crank angle [deg]")
    q.add_argument("--model", default=None, help="model whose parts and linkage show first")
    q.add_argument("--out", required=True)
    q.set_defaults(run=run_page)
    args = ap.parse_args(argv)
    try:
        args.run(args)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
