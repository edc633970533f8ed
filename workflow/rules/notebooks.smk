# Notebook sources (jupytext percent .py) converted to .ipynb for papermill, with
# numbered cell ids (cyclimb.app.notebook_engine) so the conversion is byte-stable.


wildcard_constraints:
    model="|".join(MODELS),
    name="[a-z0-9_]+",


rule notebook_source:
    input:
        py="notebooks/{name}.py",
        # the converter's code (cyclimb.app.notebook_engine and what it imports)
        code=step_inputs(modules=["cyclimb.app.notebook_engine"])["code"],
    output:
        "results/notebooks/src/{name}.ipynb",
    log:
        "logs/notebook_source/{name}.log",
    conda:
        CONDA_ENV
    shell:
        "python -m cyclimb.app.notebook_engine source {input.py:q} {output:q} > {log} 2>&1"
