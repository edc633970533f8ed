"""Layer 2, studies: the model run over the thesis's conditions, written as tidy tables.

Every study calls :func:`cyclimb.model.solve`.

Modules
-------
- :mod:`~cyclimb.studies.sweeps`: sweeps over crank speed, acceleration, saddle height and
  friction.
- :mod:`~cyclimb.studies.reading_sweeps`: the sweep tables under every other reading of
  the options, for the claims.
- :mod:`~cyclimb.studies.affine`: thesis averages of a moment affine in a condition.
- :mod:`~cyclimb.studies.constant_power`: constant mean crank power (Redfield & Hull 1986).
- :mod:`~cyclimb.studies.measured`: the model driven by measured pedal loads.
- :mod:`~cyclimb.studies.measured_data`: the one catalogue of the measured pedal-load data
  sets, fetched.
- :mod:`~cyclimb.studies.scaled_loads`: pedal loads scaled to a mean crank power.
- :mod:`~cyclimb.studies.joint_power`: work per revolution of the joint powers
  (:mod:`cyclimb.model.power`) and their extensor/flexor split.
- :mod:`~cyclimb.studies.poses`: joint positions over one revolution, for drawings.
- :mod:`~cyclimb.studies.model_tables`: tables of the model itself: reachable saddle
  heights per reading, every option's default, the Table 4.1 rider's segments, the
  averages at the subjects' saddle heights.
- :mod:`~cyclimb.studies.published_study`: the model's values for published studies.
- :mod:`~cyclimb.studies.published_loads`: their pedal loads, with where their cadence and
  power come from.
- :mod:`~cyclimb.studies.published_readings`: their saddle and foot readings.
- :mod:`~cyclimb.studies.uncertainty`: Monte Carlo propagation of the unstated inputs.
- :mod:`~cyclimb.studies.sensitivity`: Sobol indices of the averages and optima.
- :mod:`~cyclimb.studies.uncertainty_reference`: the rows the uncertainty figures are read
  against: the sampling rule's exclusions and the Table 4.1 rider at the reference
  condition.
- :mod:`~cyclimb.studies.fit`: one rider's reach, joint moments and bike-fit rules.
- :mod:`~cyclimb.studies.fit_text`: the plain-text report of ``cyclimb fit``.
- :mod:`~cyclimb.studies.option_words`: the options the thesis leaves open, in words (one
  vocabulary for every reader).
- :mod:`~cyclimb.studies.warm`: fills numba's on-disk cache with every compiled function
  the pipeline and the tests call (``python -m cyclimb.studies.warm``).

May import: :mod:`cyclimb.model`, :mod:`cyclimb.io`.
"""
