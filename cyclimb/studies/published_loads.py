"""The pedal loads of the published-values study, with where their cadence and power come from.

- ``thesis_500N``: F_R = 500 N tangent to the crank (Table 4.1 row 11, eq. 3.1) at the
  study's cadence (fixed-cadence rows only);
- ``thesis``: the same shape scaled to the study's power;
- ``park_caldwell``, ``kautz_low``, ``kautz_high``: the measured shapes
  (:mod:`cyclimb.studies.measured_data`) scaled to the study's power at the study's cadence
  (:mod:`cyclimb.studies.scaled_loads`).

The measured data's own cadence and power, before scaling (``published_loads.csv``):
Park & Caldwell: 60 / 1.914 s = 31.35 rpm (tFinal of the source code that uses the data);
no power is stated in the data or the sources available here. Kautz et al. (1991): the
abstract says "constant cadence" without a value and gives the workloads only as "similar
to an easy training ride" and "similar to a 40-km competition". The mean crank power each
shape delivers at its own (or assumed) cadence is computed and listed
(:func:`loads_table`), not assumed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.studies import measured
from cyclimb.studies.measured_data import fetch_data_set
from cyclimb.studies.scaled_loads import shape_power


@dataclass(frozen=True)
class LoadSpec:
    """A load shape with where its own cadence and power come from.

    Attributes
    ----------
    label : str
    load : MeasuredLoad
    scaled : bool
        True: scaled to the study's power; False: taken as specified (thesis 500 N).
    own_cadence_rpm : float
        The data's own cadence [rpm] (NaN if not stated).
    own_cadence_source, own_power_source : str
    """

    label: str
    load: measured.MeasuredLoad
    scaled: bool
    own_cadence_rpm: float
    own_cadence_source: str
    own_power_source: str


def study_loads(model, mirror, *, kautz_cadence_rpm=64.0, include_measured=True):
    """The loads of the study and one ``check, status, reason`` row per external data set.

    ``mirror``: external-data folder (``None`` or ``''``: ``$CYCLIMB_EXTERNAL_MIRROR``, else
    download; :func:`cyclimb.studies.measured_data.fetch_data_set`);
    ``include_measured=False`` gives the thesis loads only.
    """
    thesis = measured.thesis_load()
    specs = [LoadSpec("thesis_500N", thesis, False, 64.0, "section 4.5 (64 rpm)",
                      "500 N x 0.17 m x 64 rpm = 569.7 W (Table 4.1 rows 3 and 11)"),
             LoadSpec("thesis", thesis, True, 64.0, "section 4.5 (64 rpm)",
                      "as thesis_500N, then scaled")]
    status = []
    if model != "consistent" or not include_measured:
        return specs, status
    frame, why = fetch_data_set("park_caldwell", mirror)
    if frame is None:
        status.append(("published_park_caldwell", "skipped", why))
    else:
        park = measured.park_caldwell_load(frame)
        specs.append(LoadSpec("park_caldwell", park, True, park.cadence_rpm, park.cadence_source,
                              "not stated in the data or in the sources available here"))
        status.append(("published_park_caldwell", "ok", park.cadence_source))
    table, why = fetch_data_set("kautz", mirror)
    if table is None:
        status.append(("published_kautz", "skipped", why))
    else:
        for g, words in (("low", "similar to an easy training ride"),
                         ("high", "similar to a 40-km competition")):
            load = measured.kautz_load(table, group=g, cadence_rpm=kautz_cadence_rpm,
                                       cadence_source="not stated (abstract: 'constant cadence')")
            specs.append(LoadSpec(f"kautz_{g}", load, True, np.nan,
                                  "not stated (abstract: 'rode at constant cadence')",
                                  f"not stated (abstract: workload '{words}')"))
        status.append(("published_kautz", "ok", "cadence and power not stated in the abstract"))
    return specs, status


def loads_table(specs, *, kautz_cadence_rpm=64.0) -> pd.DataFrame:
    """Own cadence and power of each load before scaling, and its computed mean power."""
    rows = []
    for s in specs:
        rpm = s.own_cadence_rpm if np.isfinite(s.own_cadence_rpm) else kautz_cadence_rpm
        rows.append({"load": s.label, "scaled_to_study_power": s.scaled,
                     "own_cadence_rpm": s.own_cadence_rpm,
                     "own_cadence_source": s.own_cadence_source,
                     "own_power_source": s.own_power_source,
                     "power_computed_at_rpm": rpm,
                     "mean_crank_power_computed_W": float(shape_power(s.load, rpm)),
                     "power_computed_note": (
                         "mean of F_on_pedal . v_P over 72 angles, one leg, consistent defaults, "
                         + ("at the load's own cadence" if np.isfinite(s.own_cadence_rpm) else
                            f"at {rpm:g} rpm (the thesis's 64 rpm: the source states no "
                            f"cadence)"))})
    return pd.DataFrame(rows)
