# Model validation (thesis section 4.10): Figs 4.66-4.71, constant-power cadence check,
# measured pedal loads, and the published values of data/published_values.csv:
# rule published_study computes the model's values (cyclimb.studies.published_study), rule
# validation_tables judges them (cyclimb.evidence.published) and writes the status table,
# the validation notebook shows those tables and draws fig8_01 and Figs 4.66-4.71.
# Figures come from the registry (notebook "validation").

import json

EXTRA_TARGETS.extend(expand("results/validation/{model}/status.csv", model=MODELS))
# figures/index.csv reads every notebook's figure-status table (FIGURE_STATUS is a lazy input)
FIGURE_STATUS.extend(expand("results/figstatus/{model}/validation.csv", model=MODELS))


rule measured_loads:
    input:
        **step_inputs("measured"),
        sources="data/external_sources.csv",
    output:
        profiles=f"results/validation/{MEASURED_MODEL}/measured_profiles.csv",
        peaks=f"results/validation/{MEASURED_MODEL}/measured_peaks.csv",
        status=f"results/validation/{MEASURED_MODEL}/measured_status.csv",
    log:
        f"logs/{MEASURED_MODEL}/measured_loads.log",
    conda:
        CONDA_ENV
    params:
        # mirror: config external_mirror, else $CYCLIMB_EXTERNAL_MIRROR, else "" (download)
        job=step_job(
            {
                **config["measured_loads"],
                "kautz_cadence_rpm": config["published"]["kautz_cadence_rpm"],
                "mirror": external_mirror(),
            }
        ),
    shell:
        step("measured")


rule published_study:
    input:
        **step_inputs("published"),
        published="data/published_values.csv",
        sources="data/external_sources.csv",
    output:
        model_values="results/validation/{model}/published_model_values.csv",
        cadence_map="results/validation/{model}/optimum_cadence_vs_power.csv",
        bands="results/validation/{model}/optimum_cadence_bands.csv",
        work="results/validation/{model}/joint_work.csv",
        loads="results/validation/{model}/published_loads.csv",
        readings="results/validation/{model}/published_readings.csv",
    log:
        "logs/{model}/published_study.log",
    conda:
        CONDA_ENV
    params:
        # mirror: config external_mirror, else $CYCLIMB_EXTERNAL_MIRROR, else "" (download)
        job=step_job(
            {
                "published": config["published"],
                "mirror": external_mirror(),
                "n_angles": config["n_angles"],
            }
        ),
    shell:
        step("published")


rule constant_power:
    input:
        **step_inputs("constant_power"),
    output:
        curves="results/validation/{model}/constant_power_curves.csv",
        minima="results/validation/{model}/constant_power_minima.csv",
    log:
        "logs/{model}/constant_power.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(config["constant_power"]),
    shell:
        step("constant_power")


rule validation_tables:
    input:
        **step_inputs("validation_tables"),
        profiles=rules.sweep.output.profiles,
        published="data/published_values.csv",
        protocol="data/validation_protocol.csv",
        model_values=rules.published_study.output.model_values,
        measured_status=measured_status,
        references="data/reference_curves/pending.csv",
        reference_schema="data/reference_curves/schema.json",
        digitised=sorted(
            str(p) for p in Path("data/reference_curves").glob("digitised/*.csv")
        ),
    output:
        published_values="results/validation/{model}/published_values.csv",
        published_summary="results/validation/{model}/published_summary.csv",
        published_sensitivity="results/validation/{model}/published_sensitivity.csv",
        reference_comparison="results/validation/{model}/reference_comparison.csv",
        status="results/validation/{model}/status.csv",
    log:
        "logs/{model}/validation_tables.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                k: config["figures"][k]
                for k in ("saddle_pct", "accel_m_s2", "friction_coeff")
            }
        ),
    shell:
        step("validation_tables")


rule validation:
    input:
        **step_inputs(notebook="validation"),
        nb="results/notebooks/src/validation.ipynb",
        profiles=rules.sweep.output.profiles,
        reach=rules.reach_table.output.reach,
        published="data/published_values.csv",
        tables=rules.validation_tables.output,
        cp_curves=rules.constant_power.output.curves,
        cp_minima=rules.constant_power.output.minima,
        cadence_map=rules.published_study.output.cadence_map,
        bands=rules.published_study.output.bands,
        measured=measured_inputs,
        references="data/reference_curves/pending.csv",
        reference_schema="data/reference_curves/schema.json",
        digitised=sorted(
            str(p) for p in Path("data/reference_curves").glob("digitised/*.csv")
        ),
    output:
        nb="results/notebooks/{model}/validation.ipynb",
        plots=expand(
            "results/validation/{{model}}/{p}.png",
            p=["constant_power", "measured_loads"],
        ),
        figstatus="results/figstatus/{model}/validation.csv",
        figs=expand(
            "figures/{{model}}/{fig}.{ext}", fig=FIGURES["validation"], ext=FORMATS
        ),
    log:
        "logs/{model}/validation.log",
    conda:
        CONDA_ENV
    params:
        sweeps_dir=lambda wc, input: folder(input.reach),
        tables_dir=lambda wc, input: folder(input.tables[0]),
        out_dir=lambda wc, output: folder(output.plots[0]),
        # the declared figures' folder (none declared: nothing is drawn, "none" below)
        fig_dir=lambda wc, output: folder(output.figs[0] if output.figs else output.nb),
        # the declared figures ("none" when a reduced run selects none of them)
        only=(
            ",".join(FIGURES["validation"])
            if ONLY and FIGURES["validation"]
            else ("none" if ONLY else "")
        ),
        saddle=config["figures"]["saddle_pct"],
        accel=config["figures"]["accel_m_s2"],
        friction=config["figures"]["friction_coeff"],
        formats=FORMATS_ARG,
    shell:
        papermill(
            "-p model {wildcards.model} -p sweeps_dir {params.sweeps_dir:q} "
            "-p tables_dir {params.tables_dir:q} -p published_csv {input.published:q} "
            "-p out_dir {params.out_dir:q} -p fig_dir {params.fig_dir:q} "
            "-p status_csv {output.figstatus:q} -p only '{params.only}' "
            "-p saddle_pct {params.saddle} -p accel_m_s2 {params.accel} "
            "-p friction_coeff {params.friction} -p formats {params.formats} > {log} 2>&1"
        )
