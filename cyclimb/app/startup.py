"""What Snakemake checks and derives while it parses the workflow, kept between runs.

Every Snakemake start (a run, a dry run, a rerun with nothing to do) parses the
``Snakefile``, which refuses an unusable ``config/config.yaml`` and checks the merged
configuration (:mod:`cyclimb.app.config_check`), derives each rule's code and data inputs
from the import graph (:mod:`cyclimb.app.code_inputs`) and checks every data table against
its schema (:mod:`cyclimb.app.data_tables`). Each is a function of files and values that
rarely change, so :class:`Startup` keeps what passed in ``.snakemake/cyclimb/startup.json``,
keyed on the sha256 of what it depends on:

- the code inputs: the content of every file of the ``cyclimb`` package and of
  ``notebooks/*.py``, and the names of the files under ``data/``;
- each data table's check: the table's content (and the ``.sha256`` file beside it), and
  the package's code (the schemas are code);
- the config file's check: its content and the package's code;
- the config check: the configuration (after :func:`~cyclimb.app.config_schema.coerce`),
  the schema file, the package's code, every file under ``data/``, the folders the
  measured-data mirror can be (config ``external_mirror`` and ``$CYCLIMB_EXTERNAL_MIRROR``:
  each file's path, size and modification time), the working folder and the memory limit.

Only what passed is kept, so a bad table, file or value stops every run with its one line,
before any job starts. Hashing what the keys cover (about 1.4 MB) takes about 15 ms, against
about 0.6 s of CPU for the checks and the import scan (and on a hit pandas, jsonschema,
grimp and the model stay unloaded). A missing or unreadable cache file is an empty cache.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path

__all__ = ["CACHE_FILE", "MIRROR_ENV", "Startup"]

CACHE_FILE = ".snakemake/cyclimb/startup.json"
"""Where :class:`Startup` keeps its results, relative to the project folder."""

MIRROR_ENV = "CYCLIMB_EXTERNAL_MIRROR"
"""The environment variable naming the measured-data mirror
(:data:`cyclimb.io.external.MIRROR_ENV`, not imported: it would load pandas)."""

_VERSION = 1  # of the cache file's layout
_CONFIGS_KEPT = 8  # configurations remembered (the default, the CI one, a few overrides)
_PACKAGE_SUFFIXES = (".py", ".mplstyle")  # the package's code and data (code_inputs)


def _digest(parts: Iterable[bytes]) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(len(part).to_bytes(8, "little"))
        h.update(part)
    return h.hexdigest()


def _files(folder: Path, suffixes: tuple[str, ...] | None = None) -> list[Path]:
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts
                  and (suffixes is None or p.suffix in suffixes))


def _content(paths: Iterable[Path], root: Path) -> Iterable[bytes]:
    for p in paths:
        yield p.relative_to(root).as_posix().encode()
        yield p.read_bytes()


class Startup:
    """The cached start-up checks of one project folder (``root``, the working folder).

    Call :meth:`save` once the ``Snakefile`` has passed every check.
    """

    def __init__(self, root: str | os.PathLike = ".", cache_file: str = CACHE_FILE):
        self.root = Path(root)
        self.path = self.root / cache_file
        try:
            old = json.loads(self.path.read_text())
        except (OSError, ValueError):
            old = {}
        self._old = old if isinstance(old, dict) and old.get("version") == _VERSION else {}
        self._new: dict = {"version": _VERSION}
        #: The measured-data mirror of the checked configuration ("" to download), as
        #: :func:`cyclimb.io.external.resolve_mirror` gives it; set by :meth:`load_config`.
        self.mirror = ""

    # ------------------------------------------------------------------ the keys
    @functools.cached_property
    def code_key(self) -> str:
        """sha256 of the package's files, the notebooks and the names of data/'s files."""
        import cyclimb

        folders = {Path(cyclimb.__file__).resolve().parent, (self.root / "cyclimb").resolve()}
        parts = []
        for folder in sorted(folders):
            parts += [str(folder).encode(), *_content(_files(folder, _PACKAGE_SUFFIXES), folder)]
        parts += _content(_files(self.root / "notebooks", (".py",)), self.root)
        parts += [p.relative_to(self.root).as_posix().encode()
                  for p in _files(self.root / "data")]
        return _digest(parts)

    @functools.cached_property
    def data_key(self) -> str:
        """sha256 of every file under data/."""
        return _digest(_content(_files(self.root / "data"), self.root))

    def _file_key(self, path: Path) -> str:
        """sha256 of a data table, the ``.sha256`` file beside it and the package's code."""
        parts = [self.code_key.encode(), path.read_bytes()]
        side = path.with_suffix(".sha256")
        if side != path and side.is_file():
            parts.append(side.read_bytes())
        return _digest(parts)

    def _mirror_key(self, config: Mapping) -> str:
        """sha256 of the files of every folder the mirror can be (path, size, mtime)."""
        parts = []
        for value in (config.get("external_mirror"), os.environ.get(MIRROR_ENV)):
            text = str(value or "").strip()
            folder = (self.root / text) if text else None
            parts.append(text.encode())
            for p in _files(folder) if folder is not None else []:
                st = p.stat()
                parts.append(f"{p} {st.st_size} {st.st_mtime_ns}".encode())
        return _digest(parts)

    def _section(self, name: str, key: str) -> dict:
        """This run's section ``name``: the cached one when its key is ``key``."""
        if name not in self._new:
            old = self._old.get(name, {})
            self._new[name] = old if old.get("key") == key else {"key": key}
        return self._new[name]

    # ------------------------------------------------------------------ the checks
    def check_config_file(self, path: str | os.PathLike) -> None:
        """:func:`cyclimb.app.config_check.read_config_file` unless the file passed before.

        Raises
        ------
        ConfigError
            One line naming the file and what is wrong with it.
        """
        path = self.root / path
        passed = self._section("config_files", self.code_key).setdefault("passed", [])
        key = _digest([path.read_bytes()]) if path.is_file() else None
        if key is not None and key in passed:
            return
        from cyclimb.app.config_check import read_config_file

        read_config_file(path)
        passed[:] = [key, *passed][:_CONFIGS_KEPT]

    def load_config(self, config: dict, schema_path: str | os.PathLike,
                    registry_csv: str | os.PathLike) -> dict:
        """:func:`cyclimb.app.config_check.load` (coerce, validate, check ``config`` in
        place) unless the same configuration passed before: then only coerce it.

        Also sets :attr:`mirror`.

        Raises
        ------
        ConfigError
            One line naming the first bad key and value.
        """
        schema_file = self.root / schema_path
        schema = self._schema(schema_file)
        from cyclimb.app.config_schema import coerce

        coerced = coerce(config, schema)
        key = _digest([
            json.dumps(coerced, sort_keys=True, default=repr).encode(),
            schema_file.read_bytes(),
            str(Path(registry_csv)).encode(),
            self.code_key.encode(), self.data_key.encode(), self._mirror_key(coerced).encode(),
            str(self.root.resolve()).encode(), str(_memory_limit()).encode(),
        ])
        seen = self._old.get("config", {}).get("passed", [])
        hit = next((entry for entry in seen if entry["key"] == key), None)
        if hit is None:
            from cyclimb.app import config_check
            from cyclimb.io.external import resolve_mirror

            config_check.load(config, schema_file, self.root / registry_csv, root=self.root)
            mirror = resolve_mirror(config.get("external_mirror"), root=self.root)
            hit = {"key": key, "mirror": "" if mirror is None else str(mirror)}
        else:
            config.clear()
            config.update(coerced)
        kept = [hit, *(entry for entry in seen if entry["key"] != key)][:_CONFIGS_KEPT]
        self._new["config"] = {"passed": kept}
        self.mirror = hit["mirror"]
        return config

    def _schema(self, schema_file: Path) -> dict:
        """The parsed YAML schema (kept as JSON, keyed on the file's content)."""
        text = schema_file.read_bytes()
        section = self._section("schema", _digest([text]))
        if "schema" not in section:
            import yaml

            section["schema"] = yaml.safe_load(text)
        return section["schema"]

    def step_inputs(self, *modules: str, notebook: str | None = None) -> dict[str, list[str]]:
        """:func:`cyclimb.app.code_inputs.step_inputs`, from the cache when the code, the
        notebooks and data/'s file names are unchanged."""
        steps = self._section("code_inputs", self.code_key).setdefault("steps", {})
        name = json.dumps([sorted(set(modules)), notebook])
        if name not in steps:
            from cyclimb.app import code_inputs

            steps[name] = code_inputs.step_inputs(*modules, notebook=notebook)
        return {k: list(v) for k, v in steps[name].items()}

    def check_tables(self, data_root: str | os.PathLike = "data") -> None:
        """:func:`cyclimb.app.data_tables.check_tables` of the tables that changed since
        they last passed (all of them after a code change).

        Raises
        ------
        DataTableError
            One line naming the file, line, column and value of the first bad cell.
        """
        section = self._section("tables", self.code_key)
        data_root = self.root / data_root
        if "tables" not in section:
            from cyclimb.app.data_tables import SCHEMAS

            section["tables"] = list(SCHEMAS)
        passed = section.setdefault("passed", {})
        todo = {}
        for name in section["tables"]:
            path = data_root / name
            if not path.is_file():
                continue  # a missing table is the rules' to name (check_data_inputs)
            key = self._file_key(path)
            if passed.get(name) != key:
                todo[name] = (path, key)
        if todo:
            from cyclimb.app.data_tables import check_tables

            for name, (path, key) in todo.items():  # in SCHEMAS order: the first bad one
                check_tables([path], data_root=data_root)
                passed[name] = key

    def save(self) -> None:
        """Write what passed (atomically; nothing when it is unchanged or unwritable)."""
        if self._new == self._old:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".startup-", suffix=".json",
                                       dir=self.path.parent)
            with os.fdopen(fd, "w") as fh:
                json.dump(self._new, fh, sort_keys=True)
            os.replace(tmp, self.path)
        except OSError:
            return  # a read-only project: the checks run again next time


def _memory_limit() -> int:
    from cyclimb.app.config_check import memory_limit

    return memory_limit()
