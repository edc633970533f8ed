# Reduced configuration for CI and the pipeline tests: a few figures of each family,
# coarser sweeps. Values keep their thesis sources (see config/config.yaml).
models: [printed, consistent]
n_angles: 72
figures:
  saddle_pct: 100
  accel_m_s2: 0
  friction_coeff: 0
  only: [fig4_01a, fig4_12b, fig4_23a, fig4_08, fig4_32, fig4_36a, fig4_36b, fig4_43b,
         fig4_54a, fig4_56, fig4_64, fig4_65, fig4_67, fig4_70a, fig4_70b, fig8_01]
sweep:
  profile_rpm: [10, 50, 64, 80, 110, 130]
  profile_accel_m_s2: [0, 3, 5]
  accel_m_s2: [0, 1, 2, 3, 4, 5]
  saddle_pct: [72, 75, 80, 85, 90, 95, 100]
  cadence_rpm: {start: 5, stop: 130, step: 5}
  friction_coeff: [0, 0.05]
published:
  readings:
    - {foot_reference: vertical, saddle_definition: hip_to_pedal, saddle_pct: 100}
    - {foot_reference: vertical, saddle_definition: vertical, saddle_pct: 80}
    - {foot_reference: horizontal, saddle_definition: vertical, saddle_pct: 50}
  cadence_rpm: {start: 30, stop: 200, step: 5}
  power_W: {start: 50, stop: 600, step: 50}
  unstated_power_W: {start: 25, stop: 600, step: 25}
  crank_length_mm: {start: 150, stop: 190, step: 10}
  n_angles_work: 360
  kautz_cadence_rpm: 64
  ericson_condition: {power_W: 60, cadence_rpm: 60}
# The pipeline tests run everything (CI twice): smaller uncertainty runs in one chunk per
# model (tests/studies/test_uncertainty.py checks that chunks merge to the unchunked
# tables), a shorter animation (one frame per 45 deg of crank) and fewer subject-bootstrap
# resamples keep every stage in it at a fraction of the cost.
explore:
  frames: 8
uncertainty:
  monte_carlo:
    n_samples: 2000
    n_chunks: 1
  sensitivity:
    base_samples: 256
subjects:
  bootstrap_resamples: 20
