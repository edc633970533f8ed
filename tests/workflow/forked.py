"""Run the ``snakemake`` command line in a forked child of one preloaded process.

A test's ``snakemake -n`` spends about half its CPU time importing Snakemake and its
dependencies before it reads the Snakefile. This module, run as a script, is a fork server:
one single-threaded process, started once per test session, that imports them once and then
reads one request per line on standard input (JSON: the arguments, folder, environment,
module search path and two output files). For each it forks; the child sets the
environment and working folder, points file descriptors 1 and 2 at the files and calls
:func:`snakemake.cli.main`, what the installed ``snakemake`` script calls; the server
writes the child's exit status back. The Snakefile, ``cyclimb`` and the rules are read fresh
in every child (none of them is preloaded), so a run sees the copy's files as a new process
would, and its exit status, standard output and standard error are those of the command.
"""

from __future__ import annotations

import atexit
import json
import os
import subprocess
import sys
import tempfile

#: Imported once in the fork server: Snakemake and the third-party modules a dry run of the
#: Snakefile imports. Nothing of cyclimb (each run imports it as a fresh process would).
PRELOAD = ["snakemake.cli", "snakemake.api", "snakemake.dag", "snakemake.workflow",
           "snakemake.storage", "numpy", "pandas", "pandas.core.methods.to_dict", "yaml",
           "jsonschema", "requests", "grimp", "smart_open", "graphlib", "packaging.version",
           "ftplib", "socks"]


def _child(req: dict) -> int:
    """The child: the environment, folder, search path and streams of a new process, then
    the command line."""
    os.environ.clear()
    os.environ.update(req["env"])
    os.chdir(req["cwd"])
    for fd, path in ((0, os.devnull), (1, req["stdout"]), (2, req["stderr"])):
        f = os.open(path, os.O_RDONLY if fd == 0 else os.O_WRONLY | os.O_TRUNC)
        os.dup2(f, fd)
        os.close(f)
    sys.stdin = open(0, closefd=False)
    sys.stdout = open(1, "w", closefd=False, buffering=1)
    sys.stderr = open(2, "w", closefd=False, buffering=1)
    sys.dont_write_bytecode = bool(req["env"].get("PYTHONDONTWRITEBYTECODE"))
    sys.argv = [req["script"], *req["args"]]
    sys.path[:] = req["path"]
    code = 0
    try:
        from snakemake import workflow
        from snakemake.cli import main

        # The one value Snakemake takes from the process at import: its run folder.
        workflow.Workflow._rundir = os.getcwd()

        main(list(req["args"]))
    except SystemExit as exit_:  # what the interpreter does with sys.exit(x) at the top
        if exit_.code is None:
            code = 0
        elif isinstance(exit_.code, int):
            code = exit_.code
        else:
            print(exit_.code, file=sys.stderr)
            code = 1
    except BaseException:
        import traceback

        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    return code


def serve() -> None:
    """The fork server: preload, then one forked run per request line."""
    import importlib

    for name in PRELOAD:
        importlib.import_module(name)
    from snakemake.cli import get_argument_parser

    get_argument_parser()  # loads the plugin registries once
    requests, replies = sys.stdin, sys.stdout
    for line in requests:
        req = json.loads(line)
        pid = os.fork()
        if pid == 0:
            code = 1
            try:
                code = _child(req)
            finally:
                os._exit(code)
        _, status = os.waitpid(pid, 0)
        replies.write(f"{os.waitstatus_to_exitcode(status)}\n")
        replies.flush()


_server: subprocess.Popen | None = None
_search_paths: dict[str, list[str]] = {}


def _search_path(env) -> list[str]:
    """``sys.path`` of the installed ``snakemake`` script started with ``env``: its folder,
    then what a fresh interpreter of this venv searches (not the folders pytest added)."""
    key = env.get("PYTHONPATH", "")
    if key not in _search_paths:
        fresh = subprocess.run([sys.executable, "-c", "import json, sys; print(json.dumps("
                                "sys.path[1:]))"], env=env, capture_output=True, text=True,
                               check=True, cwd=tempfile.gettempdir()).stdout
        _search_paths[key] = [os.path.dirname(sys.executable), *json.loads(fresh)]
    return _search_paths[key]


def _start(env) -> subprocess.Popen:
    global _server
    if _server is None or _server.poll() is not None:
        _server = subprocess.Popen([sys.executable, "-P", os.path.abspath(__file__)],
                                   stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                   env=env, cwd=tempfile.gettempdir())
        atexit.register(stop)
    return _server


def stop() -> None:
    """End the fork server (it ends when its standard input closes)."""
    global _server
    if _server is not None:
        _server.stdin.close()
        _server.wait()
        _server.stdout.close()
        _server = None


def run(args, cwd, env) -> subprocess.CompletedProcess:
    """``snakemake ARGS`` in ``cwd`` with environment ``env``, as a forked child of the fork
    server; returns what :func:`subprocess.run` would (text output)."""
    server = _start(env)
    with tempfile.TemporaryDirectory(prefix="snakemake-") as tmp:
        out, err = os.path.join(tmp, "stdout"), os.path.join(tmp, "stderr")
        for p in (out, err):
            open(p, "w").close()
        req = {"args": [str(a) for a in args], "cwd": str(cwd), "env": dict(env),
               "path": _search_path(env),
               "script": os.path.join(os.path.dirname(sys.executable), "snakemake"),
               "stdout": out, "stderr": err}
        server.stdin.write(json.dumps(req) + "\n")
        server.stdin.flush()
        reply = server.stdout.readline()
        if not reply:
            raise RuntimeError(f"the snakemake fork server ended (status {server.wait()})")
        with open(out) as f_out, open(err) as f_err:
            stdout, stderr = f_out.read(), f_err.read()
    return subprocess.CompletedProcess(["snakemake", *args], int(reply), stdout, stderr)


if __name__ == "__main__":
    serve()
