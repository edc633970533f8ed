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
        **step_inputs("report_figures"),
        averages=expand(rules.sweep.output.averages, model=MODELS),
        reach=rules.reach_table.output.reach,
        claims="data/claims.csv",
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
        job=step_job(
            {
                "saddle_pct": config["figures"]["saddle_pct"],
                "formats": FORMATS,
                **config["report"],
            }
        ),
    shell:
        step("report_figures")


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
