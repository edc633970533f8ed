"""Notebook files of the pipeline: a papermill engine, and byte-reproducible notebooks.

Several papermill kernels started at once (``snakemake -j2``) can race for the same TCP
port: jupyter_client picks free ports by binding and releasing them before the kernel
binds them again (papermill #511, snakemake #3689, "ZMQError: Address already in use").
Unix-domain (IPC) sockets are files named after each kernel's unique connection file, so
two kernels can never collide. Use with ``papermill --engine cyclimb``.

Two runs of the same notebook on the same inputs give the same bytes: the engine returns
the executed notebook through :func:`reproducible` (papermill writes what the engine
returns), which drops the run times papermill and nbclient record and numbers the cell
ids, which jupytext and papermill draw at random. ``python -m cyclimb.app.notebook_engine
source NOTEBOOK.py OUT.ipynb`` converts a jupytext source the same way.

The pipeline runs papermill through ``python -m cyclimb.app.notebook_engine run ARGS``
(papermill's own command line, ARGS unchanged): it loads jsonschema, which nbformat
imports, without the optional checker that costs each notebook job about 1 s
(:mod:`cyclimb.io.json_schema`).
"""

from __future__ import annotations

import os
import sys
import tempfile
import uuid

from cyclimb.io.json_schema import import_jsonschema

import_jsonschema()  # first, before nbformat imports it (papermill, jupytext)

from jupyter_client.manager import AsyncKernelManager  # noqa: E402
from papermill.engines import NBClientEngine  # noqa: E402

from cyclimb.app.notebook_params import papermill_shows_one_line  # noqa: E402

papermill_shows_one_line()  # plain `papermill -p family nonsense`: one line, no traceback


class IPCKernelManager(AsyncKernelManager):
    """Kernel manager defaulting to the ``ipc`` transport.

    The socket files get an absolute, unique prefix in the temporary directory, so the
    kernel finds them whatever its working directory (papermill ``--cwd``).
    """

    def __init__(self, **kwargs):
        kwargs.setdefault("transport", "ipc")
        kwargs.setdefault(
            "ip", os.path.join(tempfile.gettempdir(), f"cyclimb-kernel-{uuid.uuid4().hex[:12]}")
        )
        super().__init__(**kwargs)


class IPCEngine(NBClientEngine):
    """papermill's nbclient engine with :class:`IPCKernelManager`."""

    @classmethod
    def execute_managed_notebook(cls, nb_man, kernel_name, **kwargs):
        kwargs.setdefault("kernel_manager_class", IPCKernelManager)
        return super().execute_managed_notebook(nb_man, kernel_name, **kwargs)

    @classmethod
    def execute_notebook(cls, nb, kernel_name, **kwargs):
        return reproducible(super().execute_notebook(nb, kernel_name, **kwargs))


RUN_TIME_KEYS = ("start_time", "end_time", "duration")
"""papermill's per-notebook and per-cell timing metadata, dropped by :func:`reproducible`."""


def reproducible(nb):
    """``nb`` (an nbformat node, changed in place and returned) without run times.

    Drops ``metadata.papermill`` start/end times and duration, every cell's
    ``metadata.execution`` (nbclient's iopub timestamps) and its papermill times, and sets
    the cell ids to ``cell-0``, ``cell-1``, ... in order (nbformat 4.5 ids must be unique
    in the notebook; jupytext and papermill draw random ones).
    """
    for key in RUN_TIME_KEYS:
        nb.get("metadata", {}).get("papermill", {}).pop(key, None)
    for i, cell in enumerate(nb.get("cells", [])):
        if "id" in cell or nb.get("nbformat_minor", 0) >= 5:
            cell["id"] = f"cell-{i}"
        meta = cell.get("metadata", {})
        meta.pop("execution", None)
        for key in RUN_TIME_KEYS:
            meta.get("papermill", {}).pop(key, None)
    return nb


def write_source(py_path, ipynb_path) -> None:
    """Convert a jupytext percent-format source to ``.ipynb`` with numbered cell ids."""
    import jupytext
    import nbformat

    from cyclimb.io.files import atomic_path

    nb = reproducible(jupytext.read(py_path))
    with atomic_path(ipynb_path, parents=True) as tmp:
        nbformat.write(nb, str(tmp))


def failure_line(err) -> str:
    """One line for a notebook that failed: ``error: <notebook> (cell In [n]): <cause>``.

    ``err`` is papermill's ``PapermillExecutionError``; a bad parameter
    (:class:`cyclimb.app.notebook_params.NotebookParameterError`) gives its own message.
    """
    cause = " ".join(str(err.evalue).split()) or err.ename
    if err.ename != "NotebookParameterError":
        cause = f"{err.ename}: {cause}"
    return f"error: cell {err.exec_count}: {cause}"


def run_papermill(args) -> int:
    """papermill's command line (``args`` as for ``papermill``); a notebook that fails ends
    with its cause as the last line on stderr (:func:`failure_line`), exit status 1."""
    import click
    from papermill.cli import papermill
    from papermill.exceptions import PapermillExecutionError

    try:
        papermill.main(args=list(args), prog_name="papermill", standalone_mode=False)
    except PapermillExecutionError as err:
        source = next((a for a in args if not a.startswith("-")), "notebook")
        if err.ename != "NotebookParameterError":  # the log keeps the notebook's traceback
            print(str(err), file=sys.stderr)
        print(failure_line(err).replace("error: ", f"error: {source} ", 1), file=sys.stderr)
        return 1
    except click.ClickException as err:  # a bad papermill option
        print(f"error: papermill: {' '.join(err.format_message().split())}", file=sys.stderr)
        return 2
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else 1
    except Exception as err:  # noqa: BLE001 (papermill's other failures: missing file, ...)
        print(f"error: papermill: {type(err).__name__}: {' '.join(str(err).split())}",
              file=sys.stderr)
        return 1
    return 0


def main(argv=None) -> int:
    """``python -m cyclimb.app.notebook_engine source NOTEBOOK.py OUT.ipynb`` or
    ``... run PAPERMILL_ARGS`` (papermill's command line)."""
    import argparse

    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["run"]:
        return run_papermill(argv[1:])
    parser = argparse.ArgumentParser(prog="python -m cyclimb.app.notebook_engine")
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("source", help="jupytext source -> .ipynb with numbered cell ids")
    s.add_argument("py")
    s.add_argument("ipynb")
    sub.add_parser("run", help="papermill's command line (the arguments after run)")
    args = parser.parse_args(argv)
    write_source(args.py, args.ipynb)
    return 0


if __name__ == "__main__":
    sys.exit(main())
