"""The code and data files a pipeline step can read, derived from what it imports.

Snakemake does not follow imports, so each rule declares the files its step runs: the
step's module (or the notebook's ``cyclimb`` imports) and every ``cyclimb`` module they
import, directly or not, at any depth and inside functions too (the import graph of
`grimp <https://github.com/python-grimp/grimp>`_, which import-linter uses), with the
``__init__`` of every package on the way (Python runs them on import) and the package
data beside them (``*.mplstyle``). Its data inputs are the files of ``data/`` that those
modules name in a string literal (``io.read_csv("table4_1_sweeps.csv")``,
``"data/claims.csv"``), or that a function of the io layer they use names
(:func:`data_files`): a module that can read a table names it, so editing a table reruns
every step whose code could read it.

``workflow/rules/common.smk`` calls :func:`step_inputs` while Snakemake parses the
workflow; the graph is built once per process (about 0.1 s).
"""

from __future__ import annotations

import ast
import functools
import re
from collections.abc import Iterable
from pathlib import Path

#: Files beside the modules that a package loads (the figure style).
PACKAGE_DATA = (".mplstyle",)

_LITERAL = re.compile(r"""["']([\w./-]+\.(?:csv|sha256|json))["']""")


@functools.cache
def _graph(package: str):
    import grimp

    return grimp.build_graph(package, cache_dir=None)


def _path(module: str, root: Path) -> Path:
    base = root.joinpath(*module.split("."))
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


@functools.cache
def _upstream(module: str, package: str) -> frozenset[str]:
    return frozenset(_graph(package).find_upstream_modules(module))


def imported_modules(modules: Iterable[str], package: str = "cyclimb") -> set[str]:
    """``modules``, every module of ``package`` they import (transitively) and the
    packages that contain them."""
    graph = _graph(package)
    found = set()
    for module in modules:
        if module not in graph.modules:
            raise ValueError(f"{module}: not a module of {package}")
        found |= {module, *_upstream(module, package)}
    parents = {".".join(m.split(".")[:i]) for m in found for i in range(1, m.count(".") + 1)}
    # a package's __init__ imports run too
    more = parents - found
    while more:
        found |= more
        new = set()
        for m in more:
            new |= _upstream(m, package)
        new |= {".".join(m.split(".")[:i]) for m in new for i in range(1, m.count(".") + 1)}
        more = new - found
    return found


def notebook_modules(path: str | Path, package: str = "cyclimb") -> list[str]:
    """The ``package`` modules a notebook (jupytext ``.py``) imports, as dotted names
    (``from cyclimb.figures import chapter4`` gives ``cyclimb.figures.chapter4``)."""
    graph = _graph(package)
    tree = ast.parse(Path(path).read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == package}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0 \
                and node.module.split(".")[0] == package:
            found.add(node.module)
            found |= {f"{node.module}.{a.name}" for a in node.names
                      if f"{node.module}.{a.name}" in graph.modules}
    return sorted(found)


def code_files(modules: Iterable[str], root: str | Path = ".") -> list[str]:
    """Source files (and package data) of :func:`imported_modules`, relative to ``root``,
    sorted."""
    root = Path(root)
    files = set()
    for module in imported_modules(modules):
        path = _path(module, root)
        files.add(path)
        if path.name == "__init__.py":
            files |= {p for p in path.parent.iterdir() if p.suffix in PACKAGE_DATA}
    return sorted(p.as_posix() for p in files)


@functools.cache
def _data_names(data: Path) -> dict[str, str]:
    """File name or path under ``data`` -> the file's path, for the tables of ``data``."""
    by_name = {}
    for p in sorted(data.rglob("*")):
        if p.is_file() and p.suffix in (".csv", ".sha256", ".json"):
            by_name.setdefault(p.relative_to(data).as_posix(), p.as_posix())
            by_name.setdefault(p.name, p.as_posix())
    return by_name


def _named(text: str, by_name: dict[str, str], prefix: str) -> set[str]:
    return {by_name[n] for n in (lit.removeprefix(prefix) for lit in _LITERAL.findall(text))
            if n in by_name}


@functools.cache
def _scan(path: str, data: Path, reader: bool):
    """What the module at ``path`` names: ``(files, {function: files})``, the functions only
    for a module of readers (:func:`_reader_functions`)."""
    by_name, prefix = _data_names(data), f"{data.as_posix()}/"
    text = Path(path).read_text()
    if reader:
        return _reader_functions(text, by_name, prefix)
    return _named(text, by_name, prefix), {}


def _reader_functions(source: str, by_name: dict[str, str], prefix: str):
    """``(files named outside functions, {function: files it or the module's functions it
    calls name})`` of a module of readers."""
    tree = ast.parse(source)
    lines = source.splitlines(keepends=True)
    top, own, calls = set(), {}, {}
    for node in tree.body:
        text = "".join(lines[node.lineno - 1:node.end_lineno])
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            own[node.name] = _named(text, by_name, prefix)
            calls[node.name] = {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}
        else:
            top |= _named(text, by_name, prefix)
    names = {}
    for name in own:
        seen, todo = set(), [name]
        while todo:
            f = todo.pop()
            if f in seen or f not in own:
                continue
            seen.add(f)
            todo += calls[f]
        names[name] = set().union(*(own[f] for f in seen))
    return top, names


def data_files(code: Iterable[str], data: str | Path = "data",
               readers: str = "cyclimb/io/") -> list[str]:
    """The files under ``data`` that the source files ``code`` can read, sorted.

    A module names a table in a string literal, by its path under ``data`` or by its file
    name. The modules under ``readers`` (the io layer, imported by every step) are readers
    for others: a table named inside one of their functions counts for the steps whose
    other modules use that function's name (``io.anthropometry_table``), one named outside
    their functions whenever the module is imported.
    """
    data = Path(data)
    found, functions, users = set(), {}, []
    for path in code:
        if not path.endswith(".py"):
            continue
        reader = path.startswith(readers)
        files, names = _scan(path, data, reader)
        found |= files
        functions.update({f: files for f, files in names.items() if files})
        if not reader:
            users.append(path)
    for name, files in functions.items():
        if not files <= found and any(name in _words(path) for path in users):
            found |= files
    return sorted(found)


@functools.cache
def _words(path: str) -> frozenset[str]:
    """The identifiers in the source file ``path``."""
    return frozenset(re.findall(r"[A-Za-z_]\w*", Path(path).read_text()))


@functools.cache
def _inputs(modules: tuple[str, ...]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    code = code_files(modules)
    return tuple(code), tuple(data_files(code))


def step_inputs(*modules: str, notebook: str | None = None) -> dict[str, list[str]]:
    """``{"code": [...], "data": [...]}`` of a step that runs ``modules`` (dotted names)
    and, if given, the notebook ``notebook`` (its ``cyclimb`` imports)."""
    names = list(modules)
    if notebook is not None:
        names += notebook_modules(notebook)
    code, data = _inputs(tuple(sorted(set(names))))
    return {"code": list(code), "data": list(data)}
