# Chapter-4 figures: one notebook per family and model, then figures/index.csv.

for _family in FAMILIES:

    rule:
        name:
            f"{_family}_figures"
        input:
            **step_inputs(notebook="chapter4"),
            nb="results/notebooks/src/chapter4.ipynb",
            profiles=rules.sweep.output.profiles,
            averages=rules.sweep.output.averages,
            # every model's tables: the two models' figures share axis limits
            compare=expand(rules.sweep.output, model=MODELS),
            friction=rules.friction_table.output.friction,
            reach=rules.reach_table.output.reach,
        output:
            nb=f"results/notebooks/{{model}}/{_family}.ipynb",
            status=f"results/figstatus/{{model}}/{_family}.csv",
            figs=expand(
                "figures/{{model}}/{fig}.{ext}", fig=FIGURES[_family], ext=FORMATS
            ),
        log:
            f"logs/{{model}}/{_family}.log",
        conda:
            CONDA_ENV
        params:
            family=_family,  # a value, bound now (the shell string is formatted later)
            sweeps_dir=lambda wc, input: folder(input.reach),
            fig_dir=lambda wc, output: folder(
                output.figs[0] if output.figs else output.nb
            ),
            saddle=config["figures"]["saddle_pct"],
            accel=config["figures"]["accel_m_s2"],
            friction=config["figures"]["friction_coeff"],
            only=",".join(FIGURES[_family]) if ONLY else "",  # the declared outputs
            compare=",".join(MODELS),
            formats=FORMATS_ARG,
        shell:
            papermill(
                "-p family {params.family} -p model {wildcards.model} "
                "-p sweeps_dir {params.sweeps_dir:q} -p fig_dir {params.fig_dir:q} "
                "-p status_csv {output.status:q} "
                "-p saddle_pct {params.saddle} -p accel_m_s2 {params.accel} "
                "-p friction_coeff {params.friction} -p only '{params.only}' "
                "-p compare_models {params.compare} -p formats {params.formats} "
                "> {log} 2>&1"
            )


# Both models on the same axes (figures/both/<id>.png): one rule per family, reading every
# model's sweep tables; the report shows these.
OVERLAY_FAMILIES = [f for f in [*FAMILIES, "validation"] if THESIS_FIGURES[f]]

for _family in OVERLAY_FAMILIES:

    rule:
        name:
            f"{_family}_overlay"
        input:
            **step_inputs("overlay"),
            profiles=expand(rules.sweep.output.profiles, model=MODELS),
            averages=expand(rules.sweep.output.averages, model=MODELS),
            friction=rules.friction_table.output.friction,
            reach=rules.reach_table.output.reach,
            claims="data/claims.csv",
            references="data/reference_curves/pending.csv",
        output:
            status=f"results/figstatus/both/{_family}.csv",
            figs=expand(
                "figures/both/{fig}.{ext}", fig=THESIS_FIGURES[_family], ext=FORMATS
            ),
        log:
            f"logs/both/{_family}.log",
        conda:
            CONDA_ENV
        params:
            job=step_job(
                {
                    "family": _family,
                    "models": MODELS,
                    "saddle_pct": config["figures"]["saddle_pct"],
                    "accel_m_s2": config["figures"]["accel_m_s2"],
                    "friction_coeff": config["figures"]["friction_coeff"],
                    "only": THESIS_FIGURES[_family],
                    "formats": FORMATS,
                }
            ),
        shell:
            step("overlay")


FIGURE_STATUS = expand(
    "results/figstatus/{model}/{family}.csv",
    model=MODELS,
    family=[f for f in FAMILIES if FIGURES[f]],
) + expand("results/figstatus/both/{family}.csv", family=OVERLAY_FAMILIES)


rule figure_index:
    input:
        **step_inputs("index"),
        status=lambda wc: FIGURE_STATUS,
        registry="data/figures.csv",
    output:
        index="figures/index.csv",
    log:
        "logs/figure_index.log",
    conda:
        CONDA_ENV
    params:
        job=step_job({"models": [*MODELS, "both"]}),
    shell:
        step("index")
