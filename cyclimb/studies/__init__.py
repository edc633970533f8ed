"""Layer 2, studies: the model run over the thesis's conditions, written as tidy tables.

Sweeps over crank speed, acceleration, saddle height and friction
(:mod:`~cyclimb.studies.sweeps`), constant mean crank power
(:mod:`~cyclimb.studies.constant_power`), measured pedal loads
(:mod:`~cyclimb.studies.measured`; the data sets: :mod:`~cyclimb.studies.measured_data`),
loads scaled to a power
(:mod:`~cyclimb.studies.scaled_loads`), joint powers and work
(:mod:`~cyclimb.studies.joint_power`), the model's values for published studies
(:mod:`~cyclimb.studies.published_study`, with its loads and readings:
:mod:`~cyclimb.studies.published_loads`, :mod:`~cyclimb.studies.published_readings`), input
uncertainty and sensitivity
(:mod:`~cyclimb.studies.uncertainty`, :mod:`~cyclimb.studies.sensitivity`, with the rows
they are read against, :mod:`~cyclimb.studies.uncertainty_reference`) and the
one-rider fit (:mod:`~cyclimb.studies.fit`); the options in words
(:mod:`~cyclimb.studies.option_words`). Every study calls :func:`cyclimb.model.solve`.

May import: :mod:`cyclimb.model`, :mod:`cyclimb.io`.
"""
