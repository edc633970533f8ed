# Sweep tables: every figure, statistic and claim reads these instead of recomputing.
# --substitute: a thesis saddle height that cannot close the linkage under the model's
# default reading is computed at the nearest reachable height (0.1 % grid, from the same
# reach computation as reach.csv) and the tables say so (saddle_computed_pct; E-REACH).


rule sweep:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        profiles="results/sweeps/{model}/profiles.csv",
        averages="results/sweeps/{model}/averages.csv",
    log:
        "logs/{model}/sweep.log",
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
    shell:
        "python -m cyclimb.app.pipeline sweep --model {wildcards.model} "
        "--profile-rpm {params.profile_rpm} --profile-accel {params.profile_accel} "
        "--accel {params.accel} --saddle {params.saddle} --cadence-start {params.cadence_start} "
        "--cadence-stop {params.cadence_stop} --cadence-step {params.cadence_step} "
        "--friction {params.friction} --angles {params.angles} --substitute "
        "--profiles {output.profiles:q} --averages {output.averages:q} > {log} 2>&1"


rule friction_table:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        "results/sweeps/friction.csv",
    log:
        "logs/friction_table.log",
    conda:
        CONDA_ENV
    params:
        friction=_csv(config["sweep"]["friction_coeff"]),
        accel=_csv(config["sweep"]["accel_m_s2"]),
    shell:
        "python -m cyclimb.app.pipeline friction --friction {params.friction} "
        "--accel {params.accel} --out {output:q} > {log} 2>&1"


rule reach_table:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        reach="results/sweeps/reach.csv",
        rule="results/sweeps/default_rule.csv",
        defaults="results/sweeps/defaults.csv",
    log:
        "logs/reach_table.log",
    conda:
        CONDA_ENV
    params:
        angles=config["n_angles"],
    shell:
        "python -m cyclimb.app.pipeline reach --angles {params.angles} --out {output.reach:q} "
        "--rule {output.rule:q} --defaults {output.defaults:q} > {log} 2>&1"


rule saddle_scan:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        "results/sweeps/{model}/saddle_scan.csv",
    log:
        "logs/{model}/saddle_scan.log",
    conda:
        CONDA_ENV
    params:
        saddle=_csv(config["claims"]["saddle_scan"]["saddle_pct"]),
        rpm=config["claims"]["saddle_scan"]["rpm"],
        angles=config["n_angles"],
    shell:
        "python -m cyclimb.app.pipeline saddle-scan --model {wildcards.model} "
        "--rpm {params.rpm} --saddle {params.saddle} --angles {params.angles} "
        "--out {output:q} > {log} 2>&1"


rule segments_table:
    input:
        code=STUDY_CODE,
        data=MODEL_DATA,
    output:
        "results/sweeps/segments.csv",
    log:
        "logs/segments_table.log",
    conda:
        CONDA_ENV
    shell:
        "python -m cyclimb.app.pipeline segments --out {output:q} > {log} 2>&1"
