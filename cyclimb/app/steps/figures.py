"""Steps of the figures drawn outside the notebooks: both models on the same axes, and
``figures/index.csv``."""

from __future__ import annotations

import os
from pathlib import Path

from cyclimb import io


def overlay(settings, inputs, outputs) -> None:
    """``figures/both/<id>.png``: both models on the same axes for one figure family, from
    the sweep tables of ``models`` in the folder of the ``friction`` input."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from cyclimb.figures import chapter4
    from cyclimb.figures import overlay as overlays

    plt.style.use("cyclimb.figures.paper")
    sweeps_dir = os.path.dirname(inputs["friction"])
    tables = {m: chapter4.load_tables(sweeps_dir, m) for m in settings["models"]}
    defaults = chapter4.Defaults(float(settings["saddle_pct"]), float(settings["accel_m_s2"]),
                                 float(settings["friction_coeff"]))
    status = overlays.make_overlays(settings["family"], tables, defaults,
                                    os.path.dirname(outputs["figs"][0]),
                                    only=",".join(settings["only"]),
                                    formats=list(settings["formats"]))
    io.write_csv(status, outputs["status"])


def index(settings, inputs, outputs) -> None:
    """figures/index.csv from the registry and the notebooks' figure-status tables (each
    ``status`` input is ``results/figstatus/<model>/<family>.csv``)."""
    import pandas as pd

    from cyclimb.figures.registry import write_index

    status = {}
    for path in inputs["status"]:
        model = Path(path).parent.name
        for row in pd.read_csv(path).itertuples():
            status[(model, row.figure)] = row.status
    models = list(settings["models"])
    built = {m: {fid for (mm, fid) in status if mm == m} for m in models}
    write_index(models, outputs["index"], status, figures=built)
