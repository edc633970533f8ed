# Thesis-scale run: snakemake -j2 --configfile config/full.yaml (or
# make SNAKEMAKE_ARGS="--configfile config/full.yaml"). Read after config/config.yaml, so
# only the keys below change, key by key; the report's colophon names the files a build
# read and shows the resulting configuration.
#
# What it adds to the default run, and what that costs on the 2-core development machine
# (benchmarks/README.md):
# - a PDF vector copy of every figure (journal use; the report shows the PNGs);
# - the Monte Carlo at 10^5 samples and the Sobol analysis at N = 2^13 base samples
#   (N (d + 2) = 172,032 model runs for 19 inputs), which narrow the default run's
#   confidence intervals about threefold (data/uncertainty_README.md).
figures:
  saddle_pct: 100
  accel_m_s2: 0
  friction_coeff: 0
  formats: [png, pdf]
uncertainty:
  monte_carlo:
    n_samples: 100000
    n_chunks: 8
  sensitivity:
    base_samples: 8192
