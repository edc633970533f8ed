"""The report's explorer page: two steps of ``workflow/rules/explore.smk``.

:func:`poses` writes the linkage's joint positions over one revolution
(:func:`cyclimb.studies.poses.poses`, with the sweeps' saddle-height substitution);
:func:`explorer_page` writes the standalone page (:mod:`cyclimb.report.interactive`) from
the sweep tables and those positions, with the thesis's claimed crossings of Fig 4.36 from
the claims ledger. Both are run by ``python -m cyclimb.app.pipeline`` (the step contract:
settings, named inputs, named outputs).
"""

from __future__ import annotations

import pandas as pd

from cyclimb import io


def reach_ranges(reach: pd.DataFrame) -> dict[str, str]:
    """Model -> the saddle heights its default reading closes at (``reach.csv``)."""
    rows = reach[reach["model_default"].astype(str) == "True"]
    return {str(r.model): str(r.reachable) for r in rows.itertuples()}


def poses(settings, inputs, outputs) -> None:
    """Joint positions of model ``model`` at the thesis heights ``saddle_pct`` [%] over
    ``n_angles`` crank angles."""
    from cyclimb.studies.poses import poses as poses_of

    table = poses_of(settings["model"], [float(v) for v in settings["saddle_pct"]],
                     n_angles=int(settings["n_angles"]))
    io.write_csv(table, outputs["poses"])


def explorer_page(settings, inputs, outputs) -> None:
    """The standalone page of the ``models`` (in table order; the inputs ``profiles``,
    ``averages`` and ``poses`` hold one table per model in that order), opening at ``rpm``,
    ``accel_m_s2``, ``saddle_pct``, crank angle ``angle_deg`` and model ``model``."""
    from cyclimb.app.report_figures import claimed_crossings
    from cyclimb.report import interactive

    models = list(settings["models"])
    tables = {}
    for name in ("profiles", "averages", "poses"):
        paths = inputs[name]
        if len(paths) != len(models):
            raise ValueError(f"input {name} needs one table per model ({len(models)}: "
                             f"{', '.join(models)}), got {len(paths)}")
        tables[name] = {m: pd.read_csv(p) for m, p in zip(models, paths, strict=True)}
    claims = pd.read_csv(inputs["claims"], dtype=str, keep_default_na=False)
    data = interactive.page_data(tables["profiles"], tables["averages"], tables["poses"],
                                 reach_ranges=reach_ranges(pd.read_csv(inputs["reach"])))
    start = {"rpm": float(settings["rpm"]), "accel": float(settings["accel_m_s2"]),
             "saddle": float(settings["saddle_pct"]), "angle": float(settings["angle_deg"]),
             "model": settings["model"]}
    doc = interactive.explorer_document(data, claimed=claimed_crossings(claims), start=start)
    out = interactive.write_page(doc, outputs["page"])
    print(f"grid: {interactive.grid_summary(data)}")
    print(f"wrote {out} ({out.stat().st_size / 1e6:.2f} MB)")
