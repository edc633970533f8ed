# Uncertainty, sensitivity and scale-out: Monte Carlo over sample chunks, a merge,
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

UQ = config_check.uncertainty_settings(config)
UQ_TABLES = ["claims", "distributions", "sobol"]

EXTRA_TARGETS.append("results/notebooks/uncertainty.ipynb")


wildcard_constraints:
    chunk=r"\d+",


rule uq_chunk:
    input:
        **step_inputs("uq_chunk"),
        inputs=f"data/{UQ['inputs']}",
    output:
        samples="results/uncertainty/{model}/chunks/{chunk}.npy",
    log:
        "logs/uncertainty/{model}/chunk_{chunk}.log",
    group:
        "uq_chunks"
    conda:
        CONDA_ENV
    resources:
        **config["resources"]["uq_chunk"],
    params:
        job=step_job(UQ),
    shell:
        step("uq_chunk")


rule uq_merge:
    input:
        **step_inputs("uq_merge"),
        chunks=lambda wc: expand(
            rules.uq_chunk.output.samples,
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
    params:
        job=step_job(),
    shell:
        step("uq_merge")


rule uq_sobol:
    input:
        **step_inputs("uq_sobol"),
        inputs=f"data/{UQ['inputs']}",
    output:
        sobol="results/uncertainty/{model}/sobol.csv",
    log:
        "logs/uncertainty/{model}/sobol.log",
    conda:
        CONDA_ENV
    threads: config["resources"]["uq_sobol"]["threads"]
    resources:
        mem_mb=config["resources"]["uq_sobol"]["mem_mb"],
    params:
        job=step_job(UQ),
    shell:
        step("uq_sobol", threads=True)


rule uq_reference:
    input:
        **step_inputs("uq_reference"),
        inputs=f"data/{UQ['inputs']}",
        samples=expand(rules.uq_merge.output.samples, model=UQ["models"]),
        averages=expand(rules.sweep.output.averages, model=UQ["models"]),
    output:
        excluded="results/uncertainty/excluded.csv",
        nominal="results/uncertainty/nominal.csv",
    log:
        "logs/uncertainty/reference.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(UQ),
    shell:
        step("uq_reference")


rule uncertainty:
    input:
        **step_inputs(notebook="uncertainty"),
        nb="results/notebooks/src/uncertainty.ipynb",
        tables=expand(
            "results/uncertainty/{model}/{t}.csv", model=UQ["models"], t=UQ_TABLES
        ),
        samples=expand(rules.uq_merge.output.samples, model=UQ["models"]),
        reference=rules.uq_reference.output,
    output:
        nb="results/notebooks/uncertainty.ipynb",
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
        uq_dir=lambda wc, input: folder(input.reference[0]),
        fig_dir=lambda wc, output: folder(output.figs[0]),
        models=",".join(UQ["models"]),
        saddle=",".join(str(s) for s in UQ["conditions"]["saddle_pct"]),
        formats=FORMATS_ARG,
    shell:
        papermill(
            "-p uq_dir {params.uq_dir:q} -p fig_dir {params.fig_dir:q} "
            "-p models {params.models} -p saddle_pct {params.saddle} "
            "-p formats {params.formats} > {log} 2>&1"
        )
