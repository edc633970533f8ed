"""Layer 2, studies: the model run over the thesis's conditions, written as tidy tables.

Sweeps over crank speed, acceleration, saddle height and friction
(:mod:`~cyclimb.studies.sweeps`), constant mean crank power
(:mod:`~cyclimb.studies.constant_power`), measured pedal loads
(:mod:`~cyclimb.studies.measured`), loads scaled to a power
(:mod:`~cyclimb.studies.scaled_loads`), joint powers and work
(:mod:`~cyclimb.studies.joint_power`), the model's values for published studies
(:mod:`~cyclimb.studies.published_study`), input uncertainty and sensitivity
(:mod:`~cyclimb.studies.uncertainty`, :mod:`~cyclimb.studies.sensitivity`, with the rows
they are read against, :mod:`~cyclimb.studies.uncertainty_reference`) and the
one-rider fit (:mod:`~cyclimb.studies.fit`). Every study calls :func:`cyclimb.model.solve`.

May import: :mod:`cyclimb.model`, :mod:`cyclimb.io`.
"""
