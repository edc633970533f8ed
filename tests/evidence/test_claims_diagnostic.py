"""The reasons the ledger gives for "not diagnostic" hold (``data/claims.csv``, column
``diagnostic``; rule in ``data/claims_README.md``, "Claims that cannot fail").

- C4.10-01 and C4.4-02 read no model output: replacing every model table leaves the
  check's value unchanged.
- C4.6-04: the ankle moment of both models does not depend on the saddle height, under
  every combination of the options each model leaves open.
- C4.9-01: the eq. 3.15 force is a straight line in the friction coefficient with slope
  M_BR g, whatever the rider, bicycle and acceleration.
"""

import numpy as np
import pandas as pd
import pytest

from cyclimb.evidence.claims import parse_arguments
from cyclimb.evidence.claims_checks import CHECKS
from cyclimb.model import anthropometry, bicycle
from cyclimb.model.params import OPTION_CHOICES, option_grid
from cyclimb.studies import reading_sweeps, sweeps
from tests.evidence.test_claim_checks_fail import (
    averages,
    cos,
    profiles,
    responses,
    tables,
)
from tests.evidence.test_claims import LEDGER

MARKED = LEDGER.loc[LEDGER["diagnostic"].str.startswith("not diagnostic:"), "id"]


def test_the_marked_claims_are_the_ones_whose_reasons_are_tested_here():
    assert sorted(MARKED) == ["C4.10-01", "C4.4-02", "C4.6-04", "C4.9-01"]


@pytest.mark.parametrize("claim_id", ["C4.10-01", "C4.4-02"])
def test_a_check_that_reads_no_model_output_ignores_the_model_tables(claim_id):
    row = LEDGER.set_index("id").loc[claim_id]
    shared = dict(responses=responses([40.0, 95.0, 75.0]), segments=pd.DataFrame({
        "anthropometry": "winter2009", "segment": ["foot", "shank", "thigh"],
        "mass_kg": [1.1, 3.5, 7.5], "inertia_kg_m2": [0.02, 0.06, 0.15]}))
    one = tables(**shared)
    other = tables(prof=profiles(lambda j, c, a, r, x, s: 50 * cos(3 * a) + r * s),
                   avg=averages(lambda j, r, x, s: 1e3 - r * x), **shared)
    args = parse_arguments(row["arguments"])
    a, b = CHECKS[row["check"]](one, **args), CHECKS[row["check"]](other, **args)
    assert a.labels == b.labels
    assert {k: v.tolist() for k, v in a.values.items()} == \
        {k: v.tolist() for k, v in b.values.items()}


def _grid(model):
    """Every combination of the options the model leaves open (the full option grid)."""
    names = sorted({k.split("=")[0] for k in reading_sweeps.other_readings(model)})
    return option_grid(model, names)


@pytest.mark.parametrize("model", ["printed", "consistent"])
def test_the_ankle_moment_does_not_depend_on_the_saddle_height(model):
    tested = 0
    grid = _grid(model)
    for opts in grid:
        prof = sweeps.sweep(model, rpm=[64.0], accel=[0.0, 5.0],
                            saddle_pct=[30.0, 50.0, 72.0, 80.0, 95.0], options=opts)
        prof = prof[prof["reachable"].astype(bool)]
        heights = sorted(prof["saddle_pct"].unique())
        if len(heights) < 2:
            continue  # a combination that closes at one of the heights only
        w = prof.pivot_table(index=["accel_m_s2", "crank_angle_deg"], columns="saddle_pct",
                             values="ankle_Nm")
        for h in heights[1:]:
            np.testing.assert_allclose(w[h], w[heights[0]], rtol=1e-9,
                                       atol=1e-9 * w.abs().max().max(), err_msg=str(opts))
        tested += 1
    assert tested >= len(grid) // 2  # most combinations close at two heights or more


def test_the_friction_force_is_a_straight_line_in_the_friction_coefficient():
    rng = np.random.default_rng(7)
    mu = np.linspace(0.0, 0.05, 11)
    for M_BR, xdd, g in rng.uniform([50, 0, 9.7], [150, 5, 9.9], size=(20, 3)):
        F = bicycle.propulsive_force(xdd, mu, M_BR=M_BR, g=g)
        np.testing.assert_allclose(np.diff(F, 2), 0.0, atol=1e-9 * np.abs(F).max())
        np.testing.assert_allclose(np.diff(F) / np.diff(mu), M_BR * g, rtol=1e-9)


def test_the_thigh_is_heaviest_with_the_largest_inertia_in_every_table_for_any_rider():
    # the segment masses and inertias are fixed fractions of the rider's mass and height,
    # so the ordering of C4.4-02 is a property of the tables, not of a model output
    for table in OPTION_CHOICES["anthropometry"]:
        for H, M_R in ((1.5, 45.0), (1.75, 75.0), (2.05, 120.0)):
            s = anthropometry.segments(H, M_R, anthropometry=table)
            assert s.m_t > max(s.m_s, s.m_f), (table, H, M_R)
            assert s.I_tcg > max(s.I_scg, s.I_fcg), (table, H, M_R)
