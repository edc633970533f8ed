# Sweep tables: every figure, statistic and claim reads these instead of recomputing.
# sweep.substitute_unreachable: a thesis saddle height that cannot close the linkage under
# the model's default reading is computed at the nearest reachable height (0.1 % grid, from
# the same reach computation as reach.csv) and the tables say so (saddle_computed_pct;
# E-REACH).


# The conditions of the sweep tables (config "sweep", the figures' friction coefficient).
SWEEP_GRID = {
    key: config["sweep"][key]
    for key in (
        "profile_rpm",
        "profile_accel_m_s2",
        "accel_m_s2",
        "saddle_pct",
        "cadence_rpm",
    )
}


rule sweep:
    input:
        **step_inputs("sweep"),
    output:
        profiles="results/sweeps/{model}/profiles.csv",
        averages="results/sweeps/{model}/averages.csv",
    log:
        "logs/{model}/sweep.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                **SWEEP_GRID,
                "friction_coeff": config["figures"]["friction_coeff"],
                "n_angles": config["n_angles"],
                "substitute": config["sweep"]["substitute_unreachable"],
            }
        ),
    shell:
        step("sweep")


rule friction_table:
    input:
        **step_inputs("friction"),
    output:
        friction="results/sweeps/friction.csv",
    log:
        "logs/friction_table.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                "friction_coeff": config["sweep"]["friction_coeff"],
                "accel_m_s2": config["sweep"]["accel_m_s2"],
            }
        ),
    shell:
        step("friction")


rule reach_table:
    input:
        **step_inputs("reach"),
    output:
        reach="results/sweeps/reach.csv",
        rule="results/sweeps/default_rule.csv",
        defaults="results/sweeps/defaults.csv",
    log:
        "logs/reach_table.log",
    conda:
        CONDA_ENV
    params:
        job=step_job({"models": MODELS, "n_angles": config["n_angles"]}),
    shell:
        step("reach")


rule saddle_scan:
    input:
        **step_inputs("saddle_scan"),
    output:
        scan="results/sweeps/{model}/saddle_scan.csv",
    log:
        "logs/{model}/saddle_scan.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {**config["claims"]["saddle_scan"], "n_angles": config["n_angles"]}
        ),
    shell:
        step("saddle_scan")


rule segments_table:
    input:
        **step_inputs("segments"),
    output:
        segments="results/sweeps/segments.csv",
    log:
        "logs/segments_table.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(),
    shell:
        step("segments")
