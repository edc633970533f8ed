# cyclimb pipeline configuration. Every value names its thesis source; values the thesis
# does not state are marked "not stated" with the reason for the choice.
# Validated against workflow/schemas/config.schema.yaml before anything runs.

models: [printed, consistent]

# Crank angles per revolution: section 4.1 ("seventy two ... points considered").
n_angles: 72

# Conditions the crank-speed figures are drawn at (Figs 4.1-4.40, 4.66-4.71).
figures:
  # Not stated for Figs 4.1-4.40; Figs 4.69-4.71 (which re-plot 10/80/130 rpm) say 100 %.
  saddle_pct: 100
  # Not stated for Figs 4.1-4.39; 0 m/s^2 is the constant-speed case of Hull & Jorge (1985).
  accel_m_s2: 0
  # Not stated anywhere (E-MU): friction neglected unless swept.
  friction_coeff: 0
  # Files per figure: PNG (300 dpi; the report shows these). config/full.yaml adds a PDF
  # vector copy of every figure, which about doubles the figures' drawing time.
  formats: [png]

sweep:
  # Figs 4.1-4.5, 4.11-4.15, 4.21-4.25 (10 50 80 110 130 rpm), 4.37-4.64 (64 rpm).
  profile_rpm: [10, 50, 64, 80, 110, 130]
  # Figs 4.66-4.68 (0, 3, 5 m/s^2); the full Table 4.1 list for the averages below.
  profile_accel_m_s2: [0, 3, 5]
  # Table 4.1 row 6.
  accel_m_s2: [0, 1, 2, 3, 4, 5]
  # Section 4.6: 100 95 90 85 80 75 72 % (Table 4.1 row 5: 72-100 %).
  saddle_pct: [72, 75, 80, 85, 90, 95, 100]
  # Table 4.1 row 12 and Fig 4.36: 5-130 rpm; the step is not stated (1 rpm resolves
  # the 50 and 64 rpm crossings of section 4.5).
  cadence_rpm: {start: 5, stop: 130, step: 1}
  # Fig 4.65: range not stated (E-MU); 0-0.05 spans bicycle rolling-resistance values
  # and up, and the relation is linear by eq. 3.15 whatever the range.
  friction_coeff: [0, 0.01, 0.02, 0.03, 0.04, 0.05]
  # E-REACH: a thesis saddle height the linkage cannot close under a model's default
  # reading is computed at the nearest reachable height (0.1 % grid) and the tables say so
  # (saddle_computed_pct); false leaves it unreachable (no moments).
  substitute_unreachable: true

# The explorer notebook run by the pipeline and the one-revolution animation
# (figures/animation/linkage_<model>.gif): the Table 5.1 / section 5.3 recommendation for
# recreation, 64 rpm, 2 m/s^2 and saddle 72-75 % (75 %: the most favourable height of
# section 4.10). 36 frames = one per 10 deg of crank; 80 dpi and 12 frames per second are
# display choices (not from the thesis).
explore:
  rpm: 64
  accel_m_s2: 2
  saddle_pct: 75
  frames: 36
  dpi: 80
  fps: 12
  # The report's explorer page (results/explore/explorer.html) steps through the sweep's
  # grid above; it opens at rpm, at figures.saddle_pct and figures.accel_m_s2, with the
  # linkage at this crank angle (60 deg, as the report's linkage diagram: every segment
  # and angle of Fig 3.4 distinct).
  page_crank_angle_deg: 60
  # The model whose parts and linkage the page shows first: the physically consistent one.
  page_model: consistent

# Claim checks (data/claims.csv) beyond the sweep grid.
claims:
  # Averages at heights off the sweep grid for the 40 % and "below 50 %" claims (sections
  # 4.10, 5.1), at the crank speed of sections 4.6-4.10 (64 rpm, section 4.5).
  saddle_scan:
    rpm: 64
    # constant crank speed, as Figs 4.40-4.64
    accel_m_s2: 0
    saddle_pct: [30, 35, 40, 45, 50, 55, 60, 65, 72, 75, 80, 85, 90, 95, 100]
  # Figs 4.69-4.71 state 100 % (figures.saddle_pct, the default reading); the claims are
  # also read at these section-4.6 heights [%].
  other_saddle_pct: [72, 75, 80]

# Constant mean crank power against cadence (section 4.5 against Redfield & Hull 1986).
constant_power:
  # Not stated: wide enough to hold the optima at every height and power below.
  cadence_rpm: {start: 40, stop: 140, step: 1}
  # Section 4.6 heights (Table 4.1 row 5).
  saddle_pct: [72, 75, 80, 85, 90, 95, 100]
  # Multiples of P_ref = 500 N x 0.17 m x 64 rpm (Table 4.1, section 4.5).
  power_factors: [0.5, 1, 2]

# The consistent model under measured pedal loads: the section-4.6 heights it
# reaches [%]. The Kautz et al. cadence is published.kautz_cadence_rpm below.
measured_loads:
  saddle_pct: [72, 75, 80]
  # Where the Kautz et al. cadence comes from, written beside it in the tables.
  kautz_cadence_source: "not in the data or the available abstract; the thesis's 64 rpm"

# The model's averages the subjects' ratings are compared with (Tables 3.1-3.6, section
# 4.10; cyclimb.evidence.model_agreement): at the 64 rpm Tables 3.1-3.2 state, at constant
# speed (0 m/s^2, the case of Hull & Jorge 1985), at the three heights of Tables 3.1-3.6.
subjects:
  model_averages:
    rpm: 64
    accel_m_s2: 0
    saddle_pct: [95, 75, 40]
  # Subject-bootstrap resamples behind the 95 % percentile intervals of the Firth odds
  # ratios (not stated in the thesis: 999, a customary count for a 95 % interval; about
  # 5 ms of CPU each). The report states the number used; the resampling seed is 0.
  bootstrap_resamples: 999

# The report's own figures: the labelled linkage of section 3.1 (Fig 3.4) at a crank angle
# where every segment and angle is distinct (60 deg) and at the thesis's most favourable
# height (75 %, section 4.10), which the consistent model (the diagram's) reaches.
report:
  diagram_crank_angle_deg: 60
  diagram_saddle_pct: 75

# External measured pedal data: "" (the default) downloads them from the pinned
# public addresses of data/external_sources.csv, checks their sha256 and keeps them in
# .cache/external/ inside the project; offline, the validation says it skipped them and
# why. A local copy of the files (a folder with their relative paths) is used instead when
# named here (relative to the project) or in the environment variable
# CYCLIMB_EXTERNAL_MIRROR, which CI and the tests set.
external_mirror: ""

# Uncertainty, sensitivity and scale-out. The cadence grid, accelerations,
# saddle heights, crank angles and the acceleration of the saddle and cadence families
# are not repeated here: they are those of sweep, n_angles and figures.accel_m_s2 above
# (cyclimb.app.config_check.uncertainty_settings). The defaults run in well under a
# minute; data/uncertainty_README.md shows bigger runs, e.g.
#   snakemake -j2 --config 'uncertainty={"monte_carlo": {"n_samples": 100000, "n_chunks": 8}}'
# or a second file: snakemake -j2 --configfile big.yaml (later files win, key by key).
uncertainty:
  # Input distributions, each with its source: data/uncertainty_inputs.csv.
  inputs: uncertainty_inputs.csv
  models: [consistent, printed]
  conditions:
    # Section 4.5: the claimed optimum crank speed, at which the saddle and acceleration
    # figures are drawn (Figs 4.40-4.64).
    claim_rpm: 64
    # Reference height of the sensitivity analysis: 75 %, the "most favourable" height of
    # section 4.10 and Tables 3.2/3.5; every option the Sobol analysis varies must reach it.
    sobol_saddle_pct: 75
  claims:
    # Section 4.5 readings of Fig 4.36.
    knee_crossing_rpm: 50
    hip_crossing_rpm: 64
    # data/claims.csv C4.5-02/C4.5-03: "within 5 of" the claimed cadence (fixed before computing).
    cadence_tolerance_rpm: 5
    # Conclusions (iii): 72-75 % for fitness/recreation, 90-100 % for competition.
    recreation_saddle_pct: [72, 75]
    competition_saddle_pct: [90, 100]
  monte_carlo:
    seed: 20250107
    n_samples: 10000
    # Snakemake jobs (one chunk rule per chunk and model, at most 1000); results do not
    # depend on it.
    n_chunks: 4
    # Samples evaluated at once inside a job: bounds memory (about 100 MB at 1024).
    batch: 1024
  sensitivity:
    seed: 20250108
    # Saltelli base samples N (a power of 2, at most 2^16): N (d + 2) model runs.
    base_samples: 1024
    num_resamples: 200
    conf_level: 0.95
    # Options held at one choice for the Sobol analysis. Both the Monte Carlo and the Sobol
    # analysis already sample only option combinations under which the Table 4.1 rider's
    # linkage closes at 72 and 75 % (data/uncertainty_README.md, sampling rule), which
    # leaves out these same choices: consistent foot_reference=horizontal (closes at most
    # up to 72.06 %), printed quadratic_constant=eq3.39 (at most 71.37 %).
    fixed:
      consistent: {foot_reference: vertical}
      printed: {quadratic_constant: eq3.40}

# What the uncertainty jobs ask a cluster for (profiles/slurm; a local run uses the threads
# only): memory [MB] and run time [min] of a Monte Carlo chunk, memory and cores of the
# Sobol job. Results do not depend on them.
resources:
  uq_chunk: {mem_mb: 2000, runtime: 60}
  uq_sobol: {mem_mb: 2000, threads: 2}

# Validation against published values: data/published_values.csv.
published:
  # Saddle and foot readings every published value is computed under. Foot: Fig 3.8
  # (vertical) or eq. 3.17 (horizontal); saddle: l_y (vertical) or the hip-crank line
  # (hypotenuse). Heights: the highest section-4.6 height the vertical-foot linkage reaches
  # (80 %; it reaches 82.89 %), and half L for the horizontal foot (no section-4.6 height
  # is reachable with it, max 54.82 %). The knee is put on the crank side of the
  # hip-ankle line (cyclimb.model.crank_side_branch).
  #
  # First: the primary reading of data/validation_protocol.csv, the consistent model's
  # default (foot from the vertical, Fig 3.8; saddle from the hip to the pedal surface,
  # section 3.1.7) at the 100 % of the other pages (computed at 99.4 %, the nearest height
  # the linkage closes at). The others are sensitivity: the same reading at section 4.6's
  # 72, 75 and 80 %, then the four readings above. A height the linkage does not close at
  # is computed at the nearest one it does.
  readings:
    - {foot_reference: vertical, saddle_definition: hip_to_pedal, saddle_pct: 100}
    - {foot_reference: vertical, saddle_definition: hip_to_pedal, saddle_pct: 72}
    - {foot_reference: vertical, saddle_definition: hip_to_pedal, saddle_pct: 75}
    - {foot_reference: vertical, saddle_definition: hip_to_pedal, saddle_pct: 80}
    - {foot_reference: vertical, saddle_definition: vertical, saddle_pct: 80}
    - {foot_reference: vertical, saddle_definition: hypotenuse, saddle_pct: 80}
    - {foot_reference: horizontal, saddle_definition: vertical, saddle_pct: 50}
    - {foot_reference: horizontal, saddle_definition: hypotenuse, saddle_pct: 50}
  # Cadence grid of the optima [rpm]: not stated; wide enough to hold the published optima
  # (57-105 rpm) and most model optima (Table 4.1 row 12 spans 5-130 rpm).
  cadence_rpm: {start: 30, stop: 200, step: 1}
  # Mean crank power of the modelled leg [W]: 100-600 W, and from 50 W to hold MacIntosh
  # et al.'s 100 W (both legs) at half.
  power_W: {start: 50, stop: 600, step: 25}
  # Mean crank powers of the modelled leg [W] at which a value whose source states no
  # power is evaluated (data/validation_protocol.csv): the verdict is "undetermined: the
  # source states no power", with the powers at which its rule would pass and fail.
  unstated_power_W: {start: 25, stop: 600, step: 25}
  # Crank lengths for Hull & Gonzalez (1988) [mm]: around the thesis's 170 mm (Table 4.1 row 3).
  crank_length_mm: {start: 140, stop: 200, step: 5}
  # Crank angles per revolution for joint work (integrals of max(P, 0) need more than 72).
  n_angles_work: 360
  # Kautz et al. (1991) state no cadence: their own mean power is computed at the thesis's 64 rpm.
  kautz_cadence_rpm: 64
  # Ericson et al. (1986): 120 W (both legs) at 60 rpm -> 60 W for the modelled leg.
  ericson_condition: {power_W: 60, cadence_rpm: 60}
