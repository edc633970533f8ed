# The student explorer (notebooks/explore.py) run once without widgets, and the animated
# linkage of one revolution (issue 8).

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
        **step_inputs(modules=["cyclimb.app.explore"]),
    output:
        "figures/animation/linkage_{model}.gif",
    log:
        "logs/animation/linkage_{model}.log",
    conda:
        CONDA_ENV
    params:
        rpm=EXPLORE["rpm"],
        accel=EXPLORE["accel_m_s2"],
        saddle=EXPLORE["saddle_pct"],
        frames=EXPLORE["frames"],
        dpi=EXPLORE["dpi"],
        fps=EXPLORE["fps"],
    shell:
        "python -m cyclimb.app.explore --out {output:q} --model {wildcards.model} "
        "--rpm {params.rpm} --accel {params.accel} --saddle {params.saddle} "
        "--frames {params.frames} --dpi {params.dpi} --fps {params.fps} > {log} 2>&1"


# The report's explorer page: the sweep tables and the linkage's joint positions as one
# standalone HTML file (BokehJS inline), opened by the report in an iframe. Its grid is
# the sweep's (config "sweep"); it opens at the explorer's crank speed, the figures' saddle
# height and acceleration, and config explore.page_crank_angle_deg.
rule linkage_poses:
    input:
        **step_inputs(modules=["cyclimb.app.explore_page"]),
    output:
        "results/explore/{model}/poses.csv",
    log:
        "logs/{model}/linkage_poses.log",
    conda:
        CONDA_ENV
    params:
        saddle=_csv(config["sweep"]["saddle_pct"]),
        angles=config["n_angles"],
    shell:
        "python -m cyclimb.app.explore_page poses --model {wildcards.model} "
        "--saddle {params.saddle} --angles {params.angles} --out {output:q} > {log} 2>&1"


rule explorer_page:
    input:
        **step_inputs(modules=["cyclimb.app.explore_page"]),
        profiles=expand(rules.sweep.output.profiles, model=MODELS),
        averages=expand(rules.sweep.output.averages, model=MODELS),
        poses=expand(rules.linkage_poses.output, model=MODELS),
        reach=rules.reach_table.output.reach,
        claims="data/claims.csv",
    output:
        "results/explore/explorer.html",
    log:
        "logs/explorer_page.log",
    conda:
        CONDA_ENV
    params:
        models=",".join(MODELS),
        rpm=EXPLORE["rpm"],
        saddle=config["figures"]["saddle_pct"],
        accel=config["figures"]["accel_m_s2"],
        angle=EXPLORE["page_crank_angle_deg"],
        # the model whose parts and linkage show first
        model=EXPLORE["page_model"],
    shell:
        "python -m cyclimb.app.explore_page page --models {params.models} "
        "--profiles {input.profiles:q} --averages {input.averages:q} --poses {input.poses:q} "
        "--reach {input.reach:q} --claims {input.claims:q} --rpm {params.rpm} --accel {params.accel} "
        "--saddle {params.saddle} --angle {params.angle} --model {params.model} "
        "--out {output:q} > {log} 2>&1"
