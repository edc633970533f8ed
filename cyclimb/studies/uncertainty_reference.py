"""What the uncertainty study's figures are read against: its sampling rule's exclusions
and the Table 4.1 rider at the reference condition.

- :func:`excluded_table`: the option choices the sampling rule leaves out (those under
  which the Table 4.1 rider's linkage does not close at 72 and 75 %,
  :func:`cyclimb.studies.uncertainty.admissible`), with the share of the samples still
  undefined at the claims' height.
- :func:`nominal_table`: the Table 4.1 rider under each model's default reading at the
  reference condition of the uncertainty settings (crank speed ``claim_rpm``, saddle
  height ``sobol_saddle_pct``, acceleration ``cadence_accel_m_s2``, no friction), read
  from the sweep averages: the dashed line of Figure 7.2.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from . import uncertainty


def excluded_table(specs, samples: Mapping[str, np.ndarray]) -> pd.DataFrame:
    """The sampling rule's table per model, with ``share_undefined_samples``.

    Parameters
    ----------
    specs : sequence of InputSpec
        :func:`cyclimb.studies.uncertainty.read_inputs`.
    samples : mapping of str to structured array
        Model to its merged Monte Carlo samples (``samples.npy``), in the order the rows
        are wanted; ``reachable_cad`` flags the samples whose linkage closes at the
        claims' height.

    Returns
    -------
    DataFrame
        :attr:`~cyclimb.studies.uncertainty.Admissible.table` of each model, and
        ``share_undefined_samples``: the model's share of samples with
        ``reachable_cad`` false [1].
    """
    table = pd.concat([uncertainty.admissible(specs, m).table for m in samples],
                      ignore_index=True)
    undefined = {m: float(1 - arr["reachable_cad"].mean()) for m, arr in samples.items()}
    table["share_undefined_samples"] = table["model"].map(undefined)
    return table


def nominal_table(averages: Mapping[str, pd.DataFrame], conditions: Mapping) -> pd.DataFrame:
    """The sweep-average row of each model at the reference condition.

    Parameters
    ----------
    averages : mapping of str to DataFrame
        Model to its sweep averages (``results/sweeps/<model>/averages.csv``).
    conditions : mapping
        The uncertainty conditions (``config_check.uncertainty_settings``):
        ``claim_rpm`` [rpm], ``sobol_saddle_pct`` [%], ``cadence_accel_m_s2`` [m/s^2].

    Returns
    -------
    DataFrame
        One row per model, the columns of the averages table.

    Raises
    ------
    ValueError
        A model's averages hold no row, or several, at the reference condition.
    """
    want = {"cadence_rpm": float(conditions["claim_rpm"]),
            "accel_m_s2": float(conditions["cadence_accel_m_s2"]),
            "saddle_pct": float(conditions["sobol_saddle_pct"]), "friction_coeff": 0.0}
    rows = []
    for model, table in averages.items():
        keep = np.logical_and.reduce([table[c].to_numpy(float) == v for c, v in want.items()])
        if keep.sum() != 1:
            raise ValueError(f"sweep averages of model {model}: {int(keep.sum())} rows at "
                             + ", ".join(f"{c}={v:g}" for c, v in want.items())
                             + "; expected 1 (list the condition in config sweep:)")
        rows.append(table[keep])
    return pd.concat(rows, ignore_index=True)
