"""Layer 0, files: the project's data tables, hashes, atomic writes, pinned downloads.

Modules
-------
- :mod:`~cyclimb.io.files`: ``data/`` tables (Table 4.1, eqs 3.113-3.116, anthropometry),
  sha256, write-then-rename (:func:`atomic_path`) and tidy CSV output.
- :mod:`~cyclimb.io.csv_text`: the CSV text of a tidy table, pandas's ``to_csv`` bytes
  written column by column.
- :mod:`~cyclimb.io.external`: the measured pedalling data, fetched from their pinned
  public addresses (or a local mirror) with sha256 checks.
- :mod:`~cyclimb.io.published_values`: ``data/published_values.csv``, the one reader of
  the published values' table.
- :mod:`~cyclimb.io.json_schema`: JSON-schema validators (config, reference curves),
  loaded without jsonschema's slow optional "iri" checker.
- :mod:`~cyclimb.io.schema`: declarative table schemas, one per data file, checked when
  the file is read.

May import: the standard library, numpy, pandas and jsonschema. No other ``cyclimb`` layer.
"""

# The names of .files load it (numpy, pandas) on first use, so that a module importing only
# json_schema (papermill's engine, the Snakefile's config check) does not pay for them.
__all__ = [
    "REPO_DIR",
    "PART_GLOB",
    "DataTableError",
    "UnsafeDestinationError",
    "anthropometry_table",
    "atomic_path",
    "check_destination",
    "data_dir",
    "drillis_contini",
    "numeric_column",
    "read_csv",
    "remove_stale_parts",
    "sha256",
    "table4_1",
    "table4_1_values",
    "write_csv",
]
_FILES = frozenset(__all__)


def __getattr__(name):
    if name in _FILES:
        from . import files

        value = getattr(files, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted({*globals(), *_FILES})
