"""Sweep tables: a thesis saddle height the linkage cannot close is computed at the
nearest reachable height, and the table says so."""

import numpy as np
import pytest

from cyclimb.model.params import Options
from cyclimb.model.solver import reachable_saddle, solve
from cyclimb.studies import reading_sweeps, sweeps


def test_unreachable_thesis_height_is_computed_at_the_nearest_reachable_one():
    df = sweeps.sweep("consistent", rpm=[64.0], accel=[0.0, 2.0], saddle_pct=[72.0, 100.0],
                      substitute=True)
    pairs = df[["saddle_pct", "saddle_computed_pct"]].drop_duplicates()
    assert pairs.values.tolist() == [[72.0, 72.0], [100.0, 99.4]]
    assert df["reachable"].all()
    # the rows standing for 100 % are the moments at 99.4 %, bit for bit
    sub = df[(df["saddle_pct"] == 100.0) & (df["accel_m_s2"] == 2.0)]
    direct = solve(64.0, 2.0, 99.4).knee.total
    np.testing.assert_array_equal(sub["knee_Nm"].to_numpy(), direct)


def test_substitute_comes_from_the_reach_range_rounded_inside_it():
    rng = reachable_saddle("consistent", Options().resolve("consistent"))
    hi = rng.intervals[-1][1]
    got = sweeps.substitutes("consistent", [100.0, 85.0])
    assert got[1] == 85.0 and got[0] <= hi < got[0] + 0.1  # floor to the 0.1 % grid
    # printed reaches 21.78-103.14 %: nothing to substitute
    assert sweeps.substitutes("printed", [72.0, 100.0]).tolist() == [72.0, 100.0]


def test_without_substitution_the_height_stays_unreachable():
    df = sweeps.sweep("consistent", rpm=[64.0], accel=[0.0], saddle_pct=[100.0])
    assert not df["reachable"].any() and (df["saddle_computed_pct"] == 100.0).all()
    avg = sweeps.averages(df)
    assert np.isnan(avg["knee_mean_abs_Nm"]).all()


@pytest.mark.parametrize("model,n", [("consistent", 8), ("printed", 5)])
def test_other_readings_move_one_option_each(model, n):
    readings = reading_sweeps.other_readings(model)
    default = Options().resolve(model)
    assert len(readings) == n
    for label, opts in readings.items():
        name, value = label.split("=")
        changed = [f for f in ("foot_reference", "saddle_definition", "pedal_load",
                               "travel_direction", "knee_branch", "com_location",
                               "anthropometry", "quadratic_constant")
                   if getattr(opts, f) != getattr(default, f)]
        assert changed == [name] and getattr(opts, name) == value


def test_a_computed_height_stands_for_one_thesis_height_only():
    from cyclimb.model.params import Options

    # vertical reading closes 1.00-82.89 %: 85 % takes 82.8 %, 90-100 % stay unreachable
    got = sweeps.substitutes("consistent", [72.0, 85.0, 90.0, 95.0, 100.0],
                             options=Options(saddle_definition="vertical"))
    assert got[:2].tolist() == [72.0, 82.8] and np.isnan(got[2:]).all()
    # horizontal foot closes 23.71-72.06 %: 75 % would be 72.0 %, which 72 % already is
    got = sweeps.substitutes("consistent", [72.0, 75.0],
                             options=Options(foot_reference="horizontal"))
    assert got[0] == 72.0 and np.isnan(got[1])


def _grouped_by_every_key(df):
    """The averages grouped by every key column, the text columns included."""
    keys = ["model", "options", "saddle_definition", "cadence_rpm", "accel_m_s2", "saddle_pct",
            "saddle_computed_pct", "friction_coeff", "reachable"]
    cols = {f"{j}_mean_abs_Nm": df[f"{j}_Nm"].abs() for j in ("ankle", "knee", "hip")}
    out = df[keys].assign(**cols).groupby(keys, sort=True, dropna=False).mean().reset_index()
    for j in ("ankle", "knee", "hip"):
        out.loc[~out["reachable"], f"{j}_mean_abs_Nm"] = np.nan
    return out


@pytest.mark.parametrize("tables", ["one sweep", "two models stacked"])
def test_averages_equal_grouping_by_every_key_bit_for_bit(tables):
    import pandas as pd

    kw = dict(rpm=[5.0, 64.0, 130.0], accel=[0.0, 5.0], saddle_pct=[72.0, 100.0],
              substitute=True)
    df = sweeps.sweep("consistent", **kw)
    if tables != "one sweep":  # the text keys then take two values and split the groups
        df = pd.concat([sweeps.sweep("printed", **kw), df], ignore_index=True)
    got, want = sweeps.averages(df), _grouped_by_every_key(df)
    pd.testing.assert_frame_equal(got, want, check_exact=True)
    assert len(got) == (12 if tables == "one sweep" else 24)
