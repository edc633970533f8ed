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
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        "results/stats/model_averages.csv",
    log:
        "logs/model_averages.log",
    conda:
        CONDA_ENV
    params:
        # Tables 3.1-3.2 state 64 rpm; heights of Tables 3.1-3.6 (95, 75, 40 %).
        rpm=64,
        accel=0,
        saddle="95,75,40",
        angles=config["n_angles"],
    shell:
        "python -m cyclimb.app.pipeline model-averages --rpm {params.rpm} --accel {params.accel} "
        "--saddle {params.saddle} --angles {params.angles} --out {output:q} > {log} 2>&1"


rule subjects:
    input:
        **RESPONSES,
        nb="results/notebooks/src/subjects.ipynb",
        summary_rows="data/table_summary_rows.csv",
        averages="results/stats/model_averages.csv",
        code=[*EVIDENCE_CODE, *FIGURE_CODE],
    output:
        nb="results/notebooks/subjects.ipynb",
        tables=expand("results/stats/{t}.csv", t=STATS_TABLES),
        figs=expand(
            "figures/subjects/{fig}.{ext}", fig=REGISTERED["subjects"], ext=FORMATS
        ),
    log:
        "logs/subjects.log",
    conda:
        CONDA_ENV
    params:
        out_dir=lambda wc, output: folder(output.tables[0]),
        fig_dir=lambda wc, output: folder(output.figs[0]),
        formats=FORMATS_ARG,
    shell:
        papermill(
            "-p responses_csv {input.responses:q} "
            "-p responses_sha256 {input.responses_sha256:q} "
            "-p summary_rows_csv {input.summary_rows:q} -p out_dir {params.out_dir:q} "
            "-p fig_dir {params.fig_dir:q} -p model_averages_csv {input.averages:q} "
            "-p formats {params.formats} "
            "> {log} 2>&1"
        )
