"""Layer 6, applications: the command line, the pipeline steps and the explorer.

May import every layer below it. Nothing imports it.

Modules
-------
- :mod:`~cyclimb.app.cli`: ``cyclimb moments|reach|fit|digitise``.
- :mod:`~cyclimb.app.fit_command`: the command line of ``cyclimb fit``.
- :mod:`~cyclimb.app.digitise`: ``cyclimb digitise``, a published curve into a reference CSV.
- :mod:`~cyclimb.app.pipeline`: ``python -m cyclimb.app.pipeline STEP JOB``, the one
  interface of the steps the Snakemake rules run, each a function of settings, named
  inputs and named outputs.
- :mod:`~cyclimb.app.steps`: the pipeline's steps that are not notebooks, one module per
  set of studies they run.
- :mod:`~cyclimb.app.code_inputs`: the code and data files a step can read, derived from
  what it imports.
- :mod:`~cyclimb.app.config_schema`: the configuration's types and JSON schema.
- :mod:`~cyclimb.app.config_check`: what the schema cannot check in the configuration.
- :mod:`~cyclimb.app.startup`: Snakemake's start-up checks and import scan, kept between
  runs while what they depend on is unchanged.
- :mod:`~cyclimb.app.notebook_params`: notebook parameters, checked before any work.
- :mod:`~cyclimb.app.notebook_engine`: papermill's kernel engine, byte-reproducible
  notebooks.
- :mod:`~cyclimb.app.job_errors`: the one-line cause of each failed pipeline job.
- :mod:`~cyclimb.app.unlock`: removes the lock a killed Snakemake left.
- :mod:`~cyclimb.app.explore`: the interactive explorer, the one reader-facing place that
  runs the model live; its parts:
- :mod:`~cyclimb.app.explore_view`: what the explorer shows for one set of control values.
- :mod:`~cyclimb.app.explore_widgets`: its controls (ipywidgets) bound to the view.
- :mod:`~cyclimb.app.explore_animation`: the one-revolution GIF command.
- :mod:`~cyclimb.app.explore_page`: the report's explorer page (rule ``explore``).
- :mod:`~cyclimb.app.data_tables`: the schema of every data table, checked before any
  pipeline job starts.
- :mod:`~cyclimb.app.report_figures`: the report's own figures (rule ``report_figures``).
- :mod:`~cyclimb.app.extract_quotes`: what the thesis says about each figure, extracted
  once into ``data/thesis_quotes.csv``.
"""
