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
- :func:`reference_condition`: that condition as the nominal table records it, and
  :func:`captions`: the notebook's figure captions that name it.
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


def reference_condition(nominal: pd.DataFrame) -> dict:
    """The reference condition of the uncertainty run, read from its :func:`nominal_table`.

    Returns
    -------
    dict
        ``cadence_rpm`` [rpm] (the claims' crank speed, ``claim_rpm``), ``accel_m_s2``
        [m/s^2] and ``saddle_pct`` [%] (the Sobol reference height, ``sobol_saddle_pct``).

    Raises
    ------
    ValueError
        The table is empty, or its rows disagree on the condition.
    """
    cols = ("cadence_rpm", "accel_m_s2", "saddle_pct")
    if nominal.empty:
        raise ValueError("the nominal table has no row: no reference condition to name")
    values = nominal.loc[:, list(cols)].drop_duplicates()
    if len(values) != 1:
        raise ValueError("the nominal table's rows name different reference conditions: "
                         + values.to_string(index=False))
    return {c: float(values[c].iloc[0]) for c in cols}


def captions(nominal: pd.DataFrame) -> dict:
    """Captions of Figures 7.2-7.4 (keys ``fig7_02`` ... ``fig7_04``) at the run's own
    reference condition (:func:`reference_condition`)."""
    ref = reference_condition(nominal)
    at_rpm = f"{ref['cadence_rpm']:g} rpm"
    at_ref = f"{at_rpm}, {ref['saddle_pct']:g} % saddle height"
    return {
        "fig7_02": f"**Figure 7.2.** Knee and hip averages at {at_ref} over the inputs; "
                   "dashed: the Table 4.1 rider under each model's defaults (`nominal.csv`).",
        "fig7_03": "**Figure 7.3.** Total- and first-order Sobol indices of the knee average, "
                   f"the hip average and the knee-ankle gap at {at_ref}.",
        "fig7_04": "**Figure 7.4.** Saddle height of the least and greatest knee average at "
                   f"{at_rpm}.",
    }
