# The student explorer (notebooks/explore.py) run once without widgets, and the animated
# linkage of one revolution (issue 8).

# The conditions and the animation's frames, dpi and speed: config "explore".
EXPLORE = config["explore"]

EXTRA_TARGETS.append("results/notebooks/explore.ipynb")
EXTRA_TARGETS.extend(expand("figures/animation/linkage_{model}.gif", model=MODELS))


rule explore_notebook:
    input:
        nb="results/notebooks/src/explore.ipynb",
        data=MODEL_DATA,
        code=["cyclimb/app/explore.py", *STUDY_CODE, *FIGURE_CODE],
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
        data=MODEL_DATA,
        code=["cyclimb/app/explore.py", *STUDY_CODE, *FIGURE_CODE],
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
