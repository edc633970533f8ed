"""cyclimb.model.power: the one pedal velocity and crank power, with or without a solved leg."""

import numpy as np

from cyclimb.model import power, solve
from cyclimb.model.params import rpm_to_rad_s, thesis_bike


def test_pedal_velocity_is_tangent_to_the_crank_circle():
    q1 = np.linspace(0.0, 2 * np.pi, 37)
    l_c, q1_d = 0.17, rpm_to_rad_s(90.0)
    v = power.pedal_velocity(q1, q1_d, l_c=l_c)
    P = l_c * np.stack([np.sin(q1), np.cos(q1)], axis=-1)  # eq. 3.17, crank term
    np.testing.assert_allclose(np.sum(v * P, axis=-1), 0.0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(v, axis=-1), l_c * q1_d, rtol=1e-14)
    # clockwise from +y: at top dead centre the pedal moves forward (+x)
    assert v[0, 0] > 0 and abs(v[0, 1]) < 1e-15


def test_crank_power_before_solving_equals_the_solved_states():
    res = solve([40.0, 90.0], [[0.0], [3.0]], 80.0, keep_state=True, n_angles=36)
    st = res.state
    q1_d = rpm_to_rad_s(res.rpm)[..., None]
    before = power.crank_power_at(res.q1, q1_d, -st.loads.F_P, l_c=thesis_bike().l_c)
    np.testing.assert_array_equal(before, st.crank_power)
    # the thesis load is tangent to the crank: F_R l_c q1_d at every angle (eq. 3.1)
    expected = np.broadcast_to(thesis_bike().F_R * 0.17 * q1_d, st.crank_power.shape)
    np.testing.assert_allclose(st.crank_power, expected, rtol=1e-12)
