# Claims ledger: every testable claim of chapters 4-5 against both models.

EXTRA_TARGETS.append("results/notebooks/claims.ipynb")


rule reading_sweeps:
    input:
        **step_inputs("readings"),
    output:
        profiles="results/sweeps/{model}/readings/profiles.csv",
        averages="results/sweeps/{model}/readings/averages.csv",
        scan="results/sweeps/{model}/readings/scan.csv",
    log:
        "logs/{model}/reading_sweeps.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                **SWEEP_GRID,
                "friction_coeff": config["figures"]["friction_coeff"],
                "n_angles": config["n_angles"],
                "scan_rpm": config["claims"]["saddle_scan"]["rpm"],
                "scan_saddle_pct": config["claims"]["saddle_scan"]["saddle_pct"],
            }
        ),
    shell:
        step("readings")


rule claim_tables:
    input:
        **RESPONSES,
        **step_inputs("claim_tables"),
        profiles=expand(rules.sweep.output.profiles, model=MODELS),
        averages=expand(rules.sweep.output.averages, model=MODELS),
        saddle_scan=expand(rules.saddle_scan.output.scan, model=MODELS),
        segments=rules.segments_table.output.segments,
        readings=expand(rules.reading_sweeps.output, model=MODELS),
        friction=rules.friction_table.output.friction,
        reach=rules.reach_table.output.reach,
        ledger="data/claims.csv",
    output:
        results="results/claims/claims_results.csv",
        summary="results/claims/summary.csv",
        sensitivity="results/claims/reading_sensitivity.csv",
        diagnostic="results/claims/diagnostic.csv",
        verdicts="results/claims/verdicts.csv",
        differing="results/claims/differing_readings.csv",
    log:
        "logs/claim_tables.log",
    conda:
        CONDA_ENV
    params:
        # The default reading first: Figs 4.69-4.71 state 100 % (drawn at the nearest
        # reachable height where a model cannot close it); then claims.other_saddle_pct.
        job=step_job(
            {
                "models": MODELS,
                "figure_saddle_pct": [
                    config["figures"]["saddle_pct"],
                    *config["claims"]["other_saddle_pct"],
                ],
            }
        ),
    shell:
        step("claim_tables")


rule claims:
    input:
        **step_inputs(notebook="claims"),
        nb="results/notebooks/src/claims.ipynb",
        tables=rules.claim_tables.output,
    output:
        nb="results/notebooks/claims.ipynb",
    log:
        "logs/claims.log",
    conda:
        CONDA_ENV
    params:
        claims_dir=lambda wc, input: folder(input.tables[0]),
    shell:
        papermill("-p claims_dir {params.claims_dir:q} > {log} 2>&1")
