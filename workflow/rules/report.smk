# The report: "does the thesis reproduce?" as an HTML book and a PDF, built from
# every table, figure and executed notebook the pipeline makes. `snakemake -j2 report`.

REPORT_SOURCES = sorted(
    str(p) for p in Path("report").iterdir() if p.is_file() and p.name != "README.md"
)

EXTRA_TARGETS.extend(["report/_build/html/index.html", "report/_build/report.pdf"])


# The figures the report leads with: Fig 4.36 under every model with the thesis's claimed
# crossings marked (the first screen), and the labelled linkage of section 3.1 (model page).
rule report_figures:
    input:
        **step_inputs(modules=["cyclimb.app.report_figures"]),
        averages=expand(rules.sweep.output.averages, model=MODELS),
        reach=rules.reach_table.output.reach,
        claims="data/claims.csv",
        # the labelled linkage is drawn from the model's geometry (model data)
    output:
        figs=expand(
            "figures/report/{f}.{ext}",
            f=["headline_fig4_36", "linkage_diagram"],
            ext=FORMATS,
        ),
        conditions="results/report/headline_conditions.csv",
    log:
        "logs/report_figures.log",
    conda:
        CONDA_ENV
    params:
        out_dir=lambda wildcards, output: os.path.dirname(output.figs[0]),
        formats=FORMATS_ARG,
        saddle=config["figures"]["saddle_pct"],
        angle=config["report"]["diagram_crank_angle_deg"],
        diagram_saddle=config["report"]["diagram_saddle_pct"],
    shell:
        "python -m cyclimb.app.report_figures --claims {input.claims:q} "
        "--reach {input.reach:q} --saddle {params.saddle} --diagram-angle {params.angle} "
        "--diagram-saddle {params.diagram_saddle} --out-dir {params.out_dir:q} "
        "--formats {params.formats} "
        "--conditions {output.conditions:q} {input.averages:q} > {log} 2>&1"


rule report:
    input:
        products=report_products,
        data=sorted(str(p) for p in Path("data").glob("*.csv")),
        citation="CITATION.cff",  # the colophon says how to cite it
        config=sorted(str(p) for p in Path("config").glob("*.yaml")),
        sources=REPORT_SOURCES,
        code=step_inputs("report")["code"],
    output:
        html="report/_build/html/index.html",
        pdf="report/_build/report.pdf",
    log:
        "logs/report.log",
    conda:
        CONDA_ENV
    params:
        # the configuration this run used, for the colophon (and a rerun when it changes)
        job=step_job(
            {
                "src": "results/report_src",
                "config": config,
                "config_files": config_sources(),
            },
            skip=("code", "data", "products", "citation", "config", "sources"),
        ),
    shell:
        step("report")
