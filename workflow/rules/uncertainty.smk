# Uncertainty, sensitivity and scale-out (issue 7): Monte Carlo over sample chunks, a merge,
# Sobol indices, and a notebook for the figures fig7_01-fig7_04.
#
# Chunks are independent jobs: sample i is drawn from the same stream whatever the number
# of chunks (cyclimb.studies.uncertainty.unit_samples), so split-and-merge equals a single job.
# On a cluster: `snakemake --profile profiles/slurm --config 'uncertainty={...}'`; the
# `group:` below lets the SLURM executor bundle several chunk jobs into one allocation
# (e.g. `--group-components uq_chunks=8`), see data/uncertainty_README.md.
#
# The settings are config["uncertainty"] (validated with the rest of the config by the
# Snakefile) plus the grids it shares with the sweeps (config_check.uncertainty_settings).

import json

UQ = config_check.uncertainty_settings(config)
UQ_SETTINGS = json.dumps(UQ, sort_keys=True)
UQ_CODE = STUDY_CODE
UQ_TABLES = ["claims", "distributions", "sobol"]

EXTRA_TARGETS.append("results/notebooks/uncertainty.ipynb")


wildcard_constraints:
    chunk=r"\d+",


rule uq_chunk:
    input:
        inputs=f"data/{UQ['inputs']}",
        data=MODEL_DATA,
        code=UQ_CODE,
    output:
        "results/uncertainty/{model}/chunks/{chunk}.npy",
    log:
        "logs/uncertainty/{model}/chunk_{chunk}.log",
    group:
        "uq_chunks"
    conda:
        CONDA_ENV
    resources:
        mem_mb=2000,
        runtime=60,
    params:
        settings=UQ_SETTINGS,
    shell:
        "python -m cyclimb.app.pipeline uq-chunk --settings {params.settings:q} "
        "--model {wildcards.model} --chunk {wildcards.chunk} --out {output:q} > {log} 2>&1"


rule uq_merge:
    input:
        lambda wc: expand(
            "results/uncertainty/{model}/chunks/{chunk}.npy",
            model=wc.model,
            chunk=range(UQ["monte_carlo"]["n_chunks"]),
        ),
    output:
        claims="results/uncertainty/{model}/claims.csv",
        distributions="results/uncertainty/{model}/distributions.csv",
        samples="results/uncertainty/{model}/samples.npy",
    log:
        "logs/uncertainty/{model}/merge.log",
    conda:
        CONDA_ENV
    shell:
        "python -m cyclimb.app.pipeline uq-merge --model {wildcards.model} "
        "--claims {output.claims:q} --distributions {output.distributions:q} "
        "--samples {output.samples:q} {input:q} > {log} 2>&1"


rule uq_sobol:
    input:
        inputs=f"data/{UQ['inputs']}",
        data=MODEL_DATA,
        code=UQ_CODE,
    output:
        "results/uncertainty/{model}/sobol.csv",
    log:
        "logs/uncertainty/{model}/sobol.log",
    conda:
        CONDA_ENV
    threads: 2
    resources:
        mem_mb=2000,
    params:
        settings=UQ_SETTINGS,
    shell:
        "python -m cyclimb.app.pipeline uq-sobol --settings {params.settings:q} "
        "--model {wildcards.model} --jobs {threads} --out {output:q} > {log} 2>&1"


rule uncertainty:
    input:
        nb="results/notebooks/src/uncertainty.ipynb",
        inputs=f"data/{UQ['inputs']}",
        data=MODEL_DATA,  # the sampling rule's table closes the Table 4.1 rider's linkage
        tables=expand(
            "results/uncertainty/{model}/{t}.csv", model=UQ["models"], t=UQ_TABLES
        ),
        samples=expand("results/uncertainty/{model}/samples.npy", model=UQ["models"]),
        averages=expand("results/sweeps/{model}/averages.csv", model=UQ["models"]),
        code=[*FIGURE_CODE, *UQ_CODE],
    output:
        nb="results/notebooks/uncertainty.ipynb",
        excluded="results/uncertainty/excluded.csv",
        figs=expand(
            "figures/uncertainty/{fig}.{ext}",
            fig=REGISTERED["uncertainty"],
            ext=FORMATS,
        ),
    log:
        "logs/uncertainty/notebook.log",
    conda:
        CONDA_ENV
    params:
        uq_dir=lambda wc, input: folder(folder(input.tables[0])),
        sweeps_dir=lambda wc, input: folder(folder(input.averages[0])),
        fig_dir=lambda wc, output: folder(output.figs[0]),
        models=",".join(UQ["models"]),
        inputs=UQ["inputs"],
        saddle=",".join(str(s) for s in UQ["conditions"]["saddle_pct"]),
        formats=FORMATS_ARG,
    shell:
        papermill(
            "-p uq_dir {params.uq_dir:q} -p sweeps_dir {params.sweeps_dir:q} "
            "-p fig_dir {params.fig_dir:q} "
            "-p models {params.models} -p saddle_pct {params.saddle} "
            "-p inputs {params.inputs} -p excluded_csv {output.excluded:q} "
            "-p formats {params.formats} > {log} 2>&1"
        )
