"""Small sweep tables of both models for the figure tests: profiles at 10 and 64 rpm,
averages on a few crank speeds and accelerations, and the friction table."""

from cyclimb.studies import sweeps


def small_tables(saddles, average_rpm, average_accel):
    """``{model: {"profiles", "averages", "friction"}}`` at the given saddle heights [%],
    with averages at ``average_rpm`` [rpm] x ``average_accel`` [m/s^2]."""
    fr = sweeps.friction_table(mu=[0.0, 0.05], accel=[0.0, 5.0])
    out = {}
    for m in ("printed", "consistent"):
        prof = sweeps.sweep(m, rpm=[10.0, 64.0], accel=[0.0], saddle_pct=saddles,
                            substitute=True)
        avg = sweeps.averages(sweeps.sweep(m, rpm=average_rpm, accel=average_accel,
                                           saddle_pct=saddles, substitute=True))
        out[m] = {"profiles": prof, "averages": avg, "friction": fr}
    return out
