# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# environment/requirements-slurm.txt: pip install -r environment/requirements-slurm.txt;
# make test installs it). Use: snakemake --profile profiles/slurm
# Adjust the account/partition to your site (or pass --default-resources on the CLI).
# On a cluster without an accounting database (no sacct), add
#   --slurm-status-command squeue
# (tests/workflow/test_slurm.py runs the uncertainty split/merge this way on the one-node
# cluster of .ci/slurm-up and compares it byte for byte with a local run).
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
printshellcmds: true
rerun-incomplete: true
default-resources:
  slurm_account: ""
  slurm_partition: ""
  runtime: 30        # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-resources:
  sweep:
    mem_mb: 8000
# Monte Carlo chunks of workflow/rules/uncertainty.smk run as grouped jobs.
group-components:
  uq_chunks: 8
