# Statistics on the subject responses of Tables 3.1-3.6 (thesis section 3.2, 4.10).

STATS_TABLES = [
    "summary_row_check",
    "descriptives_by_table",
    "descriptives_by_saddle",
    "friedman",
    "pairwise_wilcoxon",
    "ordinal_fit",
    "po_check",
    "group_permutation",
    "power_knee_95_vs_75",
    "ordering_agreement",
]

EXTRA_TARGETS.append("results/notebooks/subjects.ipynb")


rule model_averages:
    input:
        **step_inputs("model_averages"),
    output:
        averages="results/stats/model_averages.csv",
    log:
        "logs/model_averages.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                **config["subjects"]["model_averages"],
                "models": MODELS,
                "n_angles": config["n_angles"],
            }
        ),
    shell:
        step("model_averages")


rule subject_tables:
    input:
        **RESPONSES,
        **step_inputs("subject_tables"),
        summary_rows="data/table_summary_rows.csv",
        model_averages=rules.model_averages.output.averages,
    output:
        **{t: f"results/stats/{t}.csv" for t in STATS_TABLES},
        limitations="results/stats/limitations.txt",
    log:
        "logs/subject_tables.log",
    conda:
        CONDA_ENV
    params:
        job=step_job({"bootstrap_resamples": config["subjects"]["bootstrap_resamples"]}),
    shell:
        step("subject_tables")


rule subjects:
    input:
        **RESPONSES,
        **step_inputs(notebook="subjects"),
        nb="results/notebooks/src/subjects.ipynb",
        tables=rules.subject_tables.output,
    output:
        nb="results/notebooks/subjects.ipynb",
        figs=expand(
            "figures/subjects/{fig}.{ext}", fig=REGISTERED["subjects"], ext=FORMATS
        ),
    log:
        "logs/subjects.log",
    conda:
        CONDA_ENV
    params:
        stats_dir=lambda wc, input: folder(input.tables[0]),
        fig_dir=lambda wc, output: folder(output.figs[0]),
        formats=FORMATS_ARG,
    shell:
        papermill(
            "-p responses_csv {input.responses:q} "
            "-p responses_sha256 {input.responses_sha256:q} "
            "-p stats_dir {params.stats_dir:q} -p fig_dir {params.fig_dir:q} "
            "-p formats {params.formats} > {log} 2>&1"
        )
