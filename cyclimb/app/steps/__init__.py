"""The pipeline's steps that are not notebooks, one module per set of studies they run.

Each step is a function ``step(settings, inputs, outputs)``: ``settings`` the rule's values
(from the configuration, with the job's wildcards), ``inputs`` and ``outputs`` the rule's
named files (a path, or a list of paths). :mod:`cyclimb.app.pipeline` runs them by name
(``python -m cyclimb.app.pipeline STEP JOB``). A rule's code inputs are the modules its
step's module imports, so each module imports only the studies its steps run.

Modules
-------
- :mod:`~cyclimb.app.steps.sweeps`: sweep tables and the model's tables.
- :mod:`~cyclimb.app.steps.constant_power`: the constant-power validation study.
- :mod:`~cyclimb.app.steps.measured`: the measured-load validation study.
- :mod:`~cyclimb.app.steps.published`: the published-values validation study.
- :mod:`~cyclimb.app.steps.animation`: the linkage over one revolution as a GIF.
- :mod:`~cyclimb.app.steps.uncertainty`: Monte Carlo chunks, their merge, Sobol indices.
- :mod:`~cyclimb.app.steps.uq_reference`: the rows the uncertainty figures are read against.
- :mod:`~cyclimb.app.steps.validation_verdicts`: the published verdicts, the reference
  comparison and the validation's status table.
- :mod:`~cyclimb.app.steps.claims`: the claims ledger judged.
- :mod:`~cyclimb.app.steps.subjects`: the statistics of Tables 3.1-3.6.
- :mod:`~cyclimb.app.steps.figures`: the both-models overlays, the figure index.
- :mod:`~cyclimb.app.steps.report`: the HTML and PDF report.
"""


def floats(values) -> list[float]:
    """A list of numbers as floats (the studies' conditions)."""
    return [float(v) for v in values]
