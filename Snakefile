# cyclimb: reproduce the thesis's chapter-4 figures, statistics, validation and report.
# `snakemake -j2` (or `make`) runs everything; `snakemake -n` shows what would run.
# Layout follows the Snakemake workflow template: config/, workflow/rules/, workflow/schemas/.

import os
import sys

from snakemake.utils import min_version

min_version("9.0")


# The start-up checks below keep what passed in .snakemake/cyclimb/ (cyclimb.app.startup),
# keyed on the sha256 of what each depends on: a rerun repeats only the checks whose
# inputs changed, and a bad file or value stops every run.
from cyclimb.app import config_check
from cyclimb.app.startup import Startup

STARTUP = Startup()

# A missing, empty, broken or non-mapping config file stops here with one line naming it
# (Snakemake itself checks the --configfile files first, without naming them; `make` checks
# those too, cyclimb.app.unlock).
try:
    STARTUP.check_config_file("config/config.yaml")
except config_check.ConfigError as err:
    sys.exit(f"error: {err}")


configfile: "config/config.yaml"


# The code the rules run reads data/ of this folder (the files the rules declare as
# inputs) and keeps downloads in .cache/ beside it, wherever the package is installed.
os.environ.update(
    CYCLIMB_DATA=os.path.abspath("data"), CYCLIMB_CACHE=os.path.abspath(".cache")
)

# Types (nested --config values arrive as strings), the schema, then what a schema cannot
# check (cyclimb.app.config_check); a bad value stops here with one line naming it.
try:
    STARTUP.load_config(
        config, "workflow/schemas/config.schema.yaml", "data/figures.csv"
    )
except config_check.ConfigError as err:
    sys.exit(f"error: {err}")


include: "workflow/rules/common.smk"
include: "workflow/rules/notebooks.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/stats.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/uncertainty.smk"
include: "workflow/rules/explore.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        final_targets(),


onstart:
    # Temporary files (.NAME...part) of a killed run: no writer is active now (this run holds
    # Snakemake's lock), so each is removed, never kept or renamed into place.
    from cyclimb.io.files import remove_stale_parts

    for _part in remove_stale_parts(
        "results", "figures", "report", ".cache/external"
    ):
        print(
            f"removed {_part}, a temporary file of an interrupted run",
            file=sys.stderr,
        )


onerror:
    # The one-line cause of each failed job, from its log, next to Snakemake's report.
    from cyclimb.app.job_errors import report

    report(log)


# A deleted data table stops the run here (Snakemake alone would keep stale outputs).
check_data_inputs()
# Every data table, against its schema (cyclimb.app.data_tables): a bad cell stops the run
# here with one line naming file, line, column and value, before any job (whose outputs
# Snakemake would remove) starts.
try:
    STARTUP.check_tables()
except ValueError as err:
    sys.exit(f"error: {err}")
STARTUP.save()
