"""Layer 6, applications: the command line, the pipeline steps and the explorer.

:mod:`~cyclimb.app.cli` (``cyclimb moments|reach|fit|digitise``),
:mod:`~cyclimb.app.pipeline` (``python -m cyclimb.app.pipeline STEP JOB``: the one interface
of the steps the Snakemake rules run, each a function of settings, named inputs and named
outputs, most in :mod:`~cyclimb.app.steps`), :mod:`~cyclimb.app.code_inputs` (the code and
data files a step can read, from its imports), :mod:`~cyclimb.app.explore` (the interactive
explorer, the one reader-facing place that runs the model live:
:mod:`~cyclimb.app.explore_view` what it shows, :mod:`~cyclimb.app.explore_widgets` its
controls, :mod:`~cyclimb.app.explore_animation` the one-revolution GIF) and
:mod:`~cyclimb.app.notebook_engine` (papermill's IPC kernel engine).

May import every layer below it. Nothing imports it.
"""
