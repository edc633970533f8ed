"""Notebook parameters, checked before any work: one line naming the parameter.

Each notebook calls :func:`check_parameters` first, in the cell after its parameters cell
(papermill's injected values included), so that a run with a bad value -- from the
pipeline, from ``papermill -p family nonsense`` or from a student editing the parameters
cell -- stops with one line naming the parameter, its value and what is allowed, instead
of a ``KeyError`` or ``FileNotFoundError`` deep in the notebook.

A parameter is checked by its name, with the same meaning in every notebook
(:data:`CHECKS`): ``family``, ``model``, ``models``, ``compare_models``, ``formats``, the
numeric conditions, the saddle heights (which must be in the sweep tables the notebook
reads, see :func:`_saddle_in_sweep`), and the input tables and folders (which must exist).
Names a notebook has that are not in :data:`CHECKS` (output folders, free text) are left
alone.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from pathlib import Path

FAMILIES = ("profiles", "acceleration", "cadence", "saddle", "friction")
"""Figure families of the chapter-4 notebook (``family``), Figures 4.1-4.65."""

FORMATS = ("png", "pdf", "svg")
"""Figure file formats (``formats``, comma-separated; the report shows the PNG files)."""

HOW_TO_ADD_SADDLE = ("to add a height, list it under sweep.saddle_pct in config/config.yaml "
                     "(or --config) and rerun snakemake, which recomputes the sweep tables")


class NotebookParameterError(ValueError):
    """A notebook parameter that cannot be used; the message is one line naming it."""

    def _render_traceback_(self):  # IPython shows this instead of a traceback
        return [f"error: {self}"]


def _fail(name, value, allowed) -> None:
    raise NotebookParameterError(f"parameter {name}={value!r}: {allowed}")


def _choice(choices):
    def check(name, value, _):
        if value not in choices:
            _fail(name, value, f"choose one of {', '.join(choices)}")
    return check


def _choices(choices, *, allow_empty=False):
    def check(name, value, _):
        items = [s.strip() for s in str(value).split(",")]
        bad = [s for s in items if s not in choices and not (allow_empty and s == "")]
        if bad or not (allow_empty or items):
            _fail(name, value, f"a comma-separated list of {', '.join(choices)} "
                               f"({bad[0]!r} is not one)")
    return check


def _number(low, high, *, low_open=False, unit=""):
    def check(name, value, _):
        try:
            x = float(value)
        except (TypeError, ValueError):
            x = math.nan
        below = x <= low if low_open else x < low
        if isinstance(value, bool) or not math.isfinite(x) or below or x > high:
            bracket = "(" if low_open else "["
            _fail(name, value, f"a number in {bracket}{low:g}, {high:g}]{unit}")
    return check


def _numbers(low, high, *, unit=""):
    one = _number(low, high, low_open=True, unit=unit)

    def check(name, value, values):
        for item in str(value).split(","):
            try:
                one(name, item.strip(), values)
            except NotebookParameterError:
                _fail(name, value, f"a comma-separated list of numbers in ({low:g}, "
                                   f"{high:g}]{unit}")
    return check


def _integer(low, high):
    def check(name, value, _):
        try:
            ok = (not isinstance(value, bool) and float(value) == int(value)
                  and low <= int(value) <= high)
        except (TypeError, ValueError, OverflowError):
            ok = False
        if not ok:
            _fail(name, value, f"a whole number in [{low}, {high}]")
    return check


def _exists(kind):
    def check(name, value, _):
        path = Path(str(value))
        ok = path.is_dir() if kind == "folder" else path.is_file()
        if not ok:
            _fail(name, value, f"no such {kind} (from {Path.cwd()}); run the pipeline "
                               f"(snakemake) first, or point it at the {kind}")
    return check


def _sweep_heights(values) -> tuple[Path, list[float]] | None:
    """The saddle heights of the sweep table the notebook reads, if it names one."""
    import csv

    if "sweeps_dir" in values and "model" in values:
        table = Path(str(values["sweeps_dir"])) / str(values["model"]) / "averages.csv"
    elif "profiles_csv" in values:
        table = Path(str(values["profiles_csv"]))
    else:
        return None
    if not table.is_file():
        return None  # the path's own check names it
    with open(table, newline="") as fh:
        heights = sorted({float(row["saddle_pct"]) for row in csv.DictReader(fh)
                          if row.get("saddle_pct", "") != ""})
    return table, heights


def _saddle_in_sweep(name, value, values) -> None:
    _number(0.0, 200.0, low_open=True, unit=" %")(name, value, values)
    found = _sweep_heights(values)
    if found is None:
        return
    table, heights = found
    if float(value) not in heights:
        _fail(name, value, f"not a saddle height of {table} "
                           f"({', '.join(f'{h:g}' for h in heights)} %); {HOW_TO_ADD_SADDLE}")


def _models():
    from cyclimb.model.params import MODELS

    return tuple(MODELS)


CHECKS: dict[str, Callable] = {
    "family": _choice(FAMILIES),
    "formats": _choices(FORMATS),
    "saddle_pct": _saddle_in_sweep,
    "accel_m_s2": _number(-10.0, 10.0, unit=" m/s^2"),
    "friction_coeff": _number(0.0, 1.0),
    "rpm": _number(0.0, 300.0, low_open=True, unit=" rpm"),
    "height_m": _number(1.2, 2.2, unit=" m"),
    "mass_kg": _number(20.0, 250.0, unit=" kg"),
    "crank_angle_deg": _number(-360.0, 720.0, unit=" deg"),
    "bootstrap_resamples": _integer(20, 100_000),
    "sweeps_dir": _exists("folder"),
    "uq_dir": _exists("folder"),
    "tables_dir": _exists("folder"),
    "stats_dir": _exists("folder"),
    "claims_dir": _exists("folder"),
    "published_csv": _exists("file"),
    "profiles_csv": _exists("file"),
    "reach_csv": _exists("file"),
    "claims_csv": _exists("file"),
    "responses_csv": _exists("file"),
    "responses_sha256": _exists("file"),
    "summary_rows_csv": _exists("file"),
}
"""Checks by parameter name: ``check(name, value, all_values)`` raises
:class:`NotebookParameterError`."""

#: The parameters that name input tables or folders (checked after the plain values).
PATHS = frozenset(n for n in CHECKS if n.endswith(("_dir", "_csv", "_sha256")))

#: Per notebook, names whose meaning differs from :data:`CHECKS` (replacing its check).
SPECIAL: dict[str, dict[str, Callable]] = {
    "uncertainty": {"saddle_pct": _numbers(0.0, 200.0, unit=" %")},
    "explore": {"saddle_pct": _number(0.0, 200.0, low_open=True, unit=" %")},
}

#: Checks whose allowed values are read when called (the model list).
LATE: dict[str, Callable[[], Callable]] = {
    "model": lambda: _choice(_models()),
    "models": lambda: _choices(_models()),
    "compare_models": lambda: _choices(_models(), allow_empty=True),
}


def check_parameters(notebook: str, namespace: Mapping) -> None:
    """Check the parameters of ``notebook`` found in ``namespace`` (the notebook's
    ``globals()``), in an order where a table is checked before what is read from it.

    Raises
    ------
    NotebookParameterError
        ``parameter <name>=<value>: <what is allowed>`` for the first bad value. In a
        notebook, IPython shows this one line without a traceback.
    """
    special = SPECIAL.get(notebook, {})
    names = [n for n in (*LATE, *CHECKS) if n in namespace]
    if "saddle_pct" in names and "saddle_pct" not in special:  # its range needs no table
        _number(0.0, 200.0, low_open=True, unit=" %")("saddle_pct", namespace["saddle_pct"],
                                                      namespace)
    # values first, then the tables and folders, then the heights read from those tables
    order = sorted(names, key=lambda n: (n in PATHS, n == "saddle_pct"))
    for name in order:
        check = special.get(name) or (LATE[name]() if name in LATE else CHECKS[name])
        check(name, namespace[name], namespace)


def papermill_shows_one_line(argv: list[str] | None = None) -> bool:
    """In papermill's own command line, show a bad parameter as one line, not a traceback.

    ``papermill`` does not catch the ``PapermillExecutionError`` of a failed notebook, so
    Python prints papermill's traceback. papermill imports the ``cyclimb`` engine
    (:mod:`cyclimb.app.notebook_engine`, entry point ``papermill.engine``) when it starts,
    and that module calls this: when the program is ``papermill`` (``argv[0]``), the
    uncaught error of a :class:`NotebookParameterError` prints
    ``error: <notebook> cell <n>: parameter ...`` on stderr instead (exit status 1, as for
    any uncaught error); every other error keeps Python's report. Returns whether the hook
    was installed.
    """
    import sys

    argv = sys.argv if argv is None else argv
    program = Path(argv[0]) if argv else Path()
    if "papermill" not in (program.name, program.parent.name):
        return False
    previous = sys.excepthook
    notebook = next((a for a in argv[1:] if not a.startswith("-")), "notebook")

    def hook(kind, err, tb):
        if getattr(err, "ename", None) == NotebookParameterError.__name__:
            cause = " ".join(str(err.evalue).split())
            print(f"error: {notebook} cell {err.exec_count}: {cause}", file=sys.stderr)
            return
        previous(kind, err, tb)

    sys.excepthook = hook
    return True
