"""Steps of the uncertainty study: Monte Carlo chunks, their merge, Sobol indices
(settings: :func:`cyclimb.app.config_check.uncertainty_settings`, with the model)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cyclimb import io
from cyclimb.studies import uncertainty


def _save(array, path) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    np.save(path, array, allow_pickle=False)


def uq_chunk(settings, inputs, outputs) -> None:
    """One chunk of Monte Carlo samples (:func:`cyclimb.studies.uncertainty.run`)."""
    mc = settings["monte_carlo"]
    start, stop = uncertainty.chunk_bounds(mc["n_samples"], mc["n_chunks"],
                                           int(settings["chunk"]))
    arr = uncertainty.run(uncertainty.read_inputs(settings["inputs"]),
                          uncertainty.conditions_from_config(settings), settings["claims"],
                          model=settings["model"], seed=mc["seed"], start=start, stop=stop,
                          batch=mc["batch"], progress=True)
    _save(arr, outputs["samples"])


def uq_merge(settings, inputs, outputs) -> None:
    """Merge the chunks; write the claims and distributions tables and the samples."""
    model = settings["model"]
    arr = uncertainty.merge(np.load(f, allow_pickle=False) for f in inputs["chunks"])
    _save(arr, outputs["samples"])
    io.write_csv(uncertainty.summarise_claims(arr, model=model), outputs["claims"])
    io.write_csv(uncertainty.summarise_distributions(arr, model=model),
                 outputs["distributions"])


def uq_sobol(settings, inputs, outputs) -> None:
    """Sobol indices of the averages and optima (:func:`cyclimb.studies.sensitivity.sobol`),
    on ``threads`` worker processes (the results do not depend on it)."""
    from cyclimb.studies import sensitivity

    s = settings["sensitivity"]
    res = sensitivity.sobol(uncertainty.read_inputs(settings["inputs"]),
                            uncertainty.conditions_from_config(settings),
                            model=settings["model"], n_base=s["base_samples"], seed=s["seed"],
                            fixed=s["fixed"].get(settings["model"], {}),
                            num_resamples=s["num_resamples"], conf_level=s["conf_level"],
                            batch=settings["monte_carlo"]["batch"],
                            jobs=int(settings.get("threads", 1)), progress=True)
    io.write_csv(res.to_frame(), outputs["sobol"])
