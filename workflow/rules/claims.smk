# Claims ledger (issue 6): every testable claim of chapters 4-5 against both models.

EXTRA_TARGETS.append("results/claims/summary.csv")


rule reading_sweeps:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        profiles="results/sweeps/{model}/readings/profiles.csv",
        averages="results/sweeps/{model}/readings/averages.csv",
        scan="results/sweeps/{model}/readings/scan.csv",
    log:
        "logs/{model}/reading_sweeps.log",
    conda:
        CONDA_ENV
    params:
        profile_rpm=_csv(config["sweep"]["profile_rpm"]),
        profile_accel=_csv(config["sweep"]["profile_accel_m_s2"]),
        accel=_csv(config["sweep"]["accel_m_s2"]),
        saddle=_csv(config["sweep"]["saddle_pct"]),
        # the grid by name (the order of the keys in a config file does not matter)
        cadence_start=config["sweep"]["cadence_rpm"]["start"],
        cadence_stop=config["sweep"]["cadence_rpm"]["stop"],
        cadence_step=config["sweep"]["cadence_rpm"]["step"],
        friction=config["figures"]["friction_coeff"],
        angles=config["n_angles"],
        scan_rpm=config["claims"]["saddle_scan"]["rpm"],
        scan_saddle=_csv(config["claims"]["saddle_scan"]["saddle_pct"]),
    shell:
        "python -m cyclimb.app.pipeline readings --model {wildcards.model} "
        "--profile-rpm {params.profile_rpm} --profile-accel {params.profile_accel} "
        "--accel {params.accel} --saddle {params.saddle} --cadence-start {params.cadence_start} "
        "--cadence-stop {params.cadence_stop} --cadence-step {params.cadence_step} "
        "--scan-rpm {params.scan_rpm} --scan-saddle {params.scan_saddle} "
        "--friction {params.friction} --angles {params.angles} "
        "--profiles {output.profiles:q} --averages {output.averages:q} --scan {output.scan:q} "
        "> {log} 2>&1"


rule claims:
    input:
        **RESPONSES,
        nb="results/notebooks/src/claims.ipynb",
        profiles=expand("results/sweeps/{model}/profiles.csv", model=MODELS),
        averages=expand("results/sweeps/{model}/averages.csv", model=MODELS),
        saddle_scan=expand("results/sweeps/{model}/saddle_scan.csv", model=MODELS),
        segments="results/sweeps/segments.csv",
        readings=expand(
            "results/sweeps/{model}/readings/{t}.csv",
            model=MODELS,
            t=["profiles", "averages", "scan"],
        ),
        friction="results/sweeps/friction.csv",
        reach="results/sweeps/reach.csv",
        ledger="data/claims.csv",
        code=EVIDENCE_CODE,
    output:
        nb="results/notebooks/claims.ipynb",
        results="results/claims/claims_results.csv",
        summary="results/claims/summary.csv",
        sensitivity="results/claims/reading_sensitivity.csv",
        diagnostic="results/claims/diagnostic.csv",
    log:
        "logs/claims.log",
    conda:
        CONDA_ENV
    params:
        sweeps_dir=lambda wc, input: folder(input.reach),
        out_dir=lambda wc, output: folder(output.results),
        models=",".join(MODELS),
        # The default reading first: Figs 4.69-4.71 state 100 % (drawn at the nearest
        # reachable height where a model cannot close it); then claims.other_saddle_pct.
        figure_saddle=_csv(
            [config["figures"]["saddle_pct"], *config["claims"]["other_saddle_pct"]]
        ),
    shell:
        papermill(
            "-p sweeps_dir {params.sweeps_dir:q} -p out_dir {params.out_dir:q} "
            "-p models {params.models} -p claims_csv {input.ledger:q} "
            "-p responses_csv {input.responses:q} "
            "-p responses_sha256 {input.responses_sha256:q} "
            "-p figure_saddle_pct {params.figure_saddle} > {log} 2>&1"
        )
