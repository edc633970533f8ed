# The student explorer (notebooks/explore.py) run once without widgets, and the animated
# linkage of one revolution.

# The conditions and the animation's frames, dpi and speed: config "explore".
EXPLORE = config["explore"]

EXTRA_TARGETS.append("results/notebooks/explore.ipynb")
EXTRA_TARGETS.extend(expand("figures/animation/linkage_{model}.gif", model=MODELS))


rule explore_notebook:
    input:
        **step_inputs(notebook="explore"),
        nb="results/notebooks/src/explore.ipynb",
    output:
        nb="results/notebooks/explore.ipynb",
        png="figures/explore/explorer.png",
    log:
        "logs/explore.log",
    conda:
        CONDA_ENV
    params:
        fig_dir=lambda wc, output: folder(output.png),
        rpm=EXPLORE["rpm"],
        saddle=EXPLORE["saddle_pct"],
    shell:
        papermill(
            "-p interactive False -p rpm {params.rpm} -p saddle_pct {params.saddle} "
            "-p fig_dir {params.fig_dir:q} > {log} 2>&1"
        )


rule linkage_animation:
    input:
        **step_inputs("animation"),
    output:
        gif="figures/animation/linkage_{model}.gif",
    log:
        "logs/animation/linkage_{model}.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                k: EXPLORE[k]
                for k in ("rpm", "accel_m_s2", "saddle_pct", "frames", "dpi", "fps")
            }
        ),
    shell:
        step("animation")


# The report's explorer page: the sweep tables and the linkage's joint positions as one
# standalone HTML file (BokehJS inline), opened by the report in an iframe. Its grid is
# the sweep's (config "sweep"); it opens at the explorer's crank speed, the figures' saddle
# height and acceleration, and config explore.page_crank_angle_deg.
rule linkage_poses:
    input:
        **step_inputs("poses"),
    output:
        poses="results/explore/{model}/poses.csv",
    log:
        "logs/{model}/linkage_poses.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                "saddle_pct": config["sweep"]["saddle_pct"],
                "n_angles": config["n_angles"],
            }
        ),
    shell:
        step("poses")


rule explorer_page:
    input:
        **step_inputs("explorer_page"),
        profiles=expand(rules.sweep.output.profiles, model=MODELS),
        averages=expand(rules.sweep.output.averages, model=MODELS),
        poses=expand(rules.linkage_poses.output.poses, model=MODELS),
        reach=rules.reach_table.output.reach,
        claims="data/claims.csv",
    output:
        page="results/explore/explorer.html",
    log:
        "logs/explorer_page.log",
    conda:
        CONDA_ENV
    params:
        job=step_job(
            {
                "models": MODELS,
                "rpm": EXPLORE["rpm"],
                "saddle_pct": config["figures"]["saddle_pct"],
                "accel_m_s2": config["figures"]["accel_m_s2"],
                "angle_deg": EXPLORE["page_crank_angle_deg"],
                "model": EXPLORE["page_model"],
            }
        ),
    shell:
        step("explorer_page")
