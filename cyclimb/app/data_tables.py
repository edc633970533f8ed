"""The schema of every data table, checked before any pipeline job starts.

:data:`SCHEMAS` holds one :class:`~cyclimb.io.schema.TableSchema` per file under ``data/``
(keyed by its path relative to ``data/``): the columns its readers need, each text with
allowed values or a pattern, or a number with its range. The ``Snakefile`` calls
:func:`check_tables` while Snakemake parses the workflow, so that a bad cell stops the run
with one line naming the file, line, column and value before any job starts (a job that
fails once started loses its previous outputs: Snakemake removes them before running it).
The schemas of ``data/subject_responses.csv`` and ``data/external_sources.csv`` are the
ones their readers use; the other readers keep their own checks of the cells they use.

A table with a ``sha256sum``-format file beside it (``data/subject_responses.sha256``) must
also match that digest: its numbers are transcribed from the thesis and fixed.

No pipeline step imports this module: a step's data inputs are the tables its modules name
(:mod:`cyclimb.app.code_inputs`), and this one names them all. Checks across rows
(duplicate ids, complete designs, one column against another) stay with each reader.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from cyclimb.evidence.subject_data import RESPONSES_SCHEMA
from cyclimb.io.external import SOURCES_SCHEMA
from cyclimb.io.files import DataTableError, sha256
from cyclimb.io.schema import Column, TableSchema

JOINTS = ("ankle", "knee", "hip")
TABLES_3 = ("3.1", "3.2", "3.3", "3.4", "3.5", "3.6")
NUMBER_LIST = r"-?[0-9.]+(;-?[0-9.]+)*"  # 10;80;130 (several conditions in one cell)
ERRATUM_ID = r"[A-Z]+-[0-9A-Za-z.-]+"  # E-3.17, SUBJ-01
SOURCE_LINES = r"[0-9]+(-[0-9]+)?(;[0-9]+(-[0-9]+)?)*"  # thesis.md lines: 802;1259-1260


SCHEMAS: dict[str, TableSchema] = {s.file.removeprefix("data/"): s for s in (
    TableSchema("data/table4_1_parameters.csv", (
        Column("parameter"), Column("symbol"), Column("value", "number"), Column("unit"),
        Column("source"), Column("note", empty=True),
    ), key="symbol"),
    TableSchema("data/table4_1_sweeps.csv", (
        Column("quantity"), Column("symbol"),
        Column("values", pattern=r"[0-9.]+([;-][0-9.]+)*"), Column("unit"), Column("source"),
    ), key="quantity"),
    TableSchema("data/drillis_contini_lengths.csv", (
        Column("segment"),
        Column("length_fraction_of_height", "number", low=0.0, high=1.0, low_open=True),
        Column("equation", pattern=r"3\.[0-9]+"), Column("source"),
    ), key="segment"),
    TableSchema("data/anthropometry.csv", (
        Column("table", pattern=r"[a-z0-9_]+"),
        Column("segment", allowed=("foot", "shank", "thigh")),
        *(Column(c, "number", low=0.0, high=1.0, low_open=True)
          for c in ("mass_fraction", "com_fraction_from_proximal",
                    "radius_of_gyration_fraction")),
        Column("proximal_end"), Column("source"),
    ), key="segment"),
    RESPONSES_SCHEMA,
    TableSchema("data/table_summary_rows.csv", (
        Column("table", allowed=TABLES_3),
        Column("column", allowed=("weight_kg", "height_m", *JOINTS)),
        Column("printed_mean", "number"), Column("printed_sd", "number", low=0.0),
    )),
    TableSchema("data/bikefit_rules.csv", (
        Column("rule_id", pattern=r"[a-z0-9_]+"), Column("kind"),
        Column("use", allowed=("all", "competition", "recreation", "rehabilitation")),
        Column("quantity"), Column("low", "number", empty=True),
        Column("high", "number", empty=True), Column("unit"),
        Column("measured_from", empty=True), Column("measured_to", empty=True),
        Column("crank_position", empty=True), Column("source"), Column("verified"),
        Column("note", empty=True),
    ), key="rule_id"),
    TableSchema("data/figures.csv", (
        Column("figure", pattern=r"fig[0-9a-z_]+"), Column("thesis_number", empty=True),
        Column("caption"), Column("caption_note", empty=True), Column("family"),
        Column("notebook", pattern=r"[a-z0-9_]+"), Column("kind"),
        Column("joint", allowed=("all", *JOINTS), empty=True),
        *(Column(c, pattern=NUMBER_LIST, empty=True)
          for c in ("cadence_rpm", "saddle_pct", "accel_m_s2")),
        Column("source_lines", pattern=SOURCE_LINES, empty=True),
        Column("parameter_source"),
    ), key="figure"),
    TableSchema("data/claims.csv", (
        Column("id"), Column("section"), Column("claim"), Column("quantity"),
        Column("check", pattern=r"[a-z0-9_]+"), Column("arguments", empty=True),
        Column("criterion"), Column("thesis_value", empty=True),
        Column("unstated_parameters", empty=True), Column("diagnostic", empty=True),
    ), key="id"),
    SOURCES_SCHEMA,
    TableSchema("data/published_values.csv", (
        Column("id", pattern=r"[A-Za-z0-9_]+"), Column("source"), Column("source_url"),
        Column("quote"), Column("quote_status"), Column("conditions"), Column("quantity"),
        Column("model_quantity", pattern=r"[a-z0-9_]+"), Column("joint_group"),
        Column("value", "number"), Column("value_low", "number"),
        Column("value_high", "number"), Column("unit"), Column("rule"),
        Column("rule_basis"),
        Column("model_power_W", "number", low=0.0, low_open=True, empty=True),
        Column("model_cadence_rpm", "number", low=0.0, low_open=True, empty=True),
        Column("model_conditions"),
    ), key="id"),
    TableSchema("data/validation_protocol.csv", (
        Column("id", pattern=r"[A-Za-z0-9_]+"), Column("verdict_unit"),
        Column("comparison_kind", allowed=("analogue", "same quantity")),
        Column("comparison_kind_reason"),
        Column("primary_foot_reference", allowed=("vertical", "horizontal")),
        Column("primary_saddle_definition", allowed=("vertical", "hypotenuse", "hip_to_pedal")),
        Column("primary_saddle_pct", "number", low=0.0, high=200.0, low_open=True),
        Column("reading_reason"), Column("primary_load"),
        Column("primary_power_W", "number", low=0.0, low_open=True, empty=True),
        Column("primary_cadence_rpm", "number", low=0.0, low_open=True, empty=True),
        Column("power_status", allowed=("not stated", "stated")), Column("load_reason"),
    ), key="id"),
    TableSchema("data/uncertainty_inputs.csv", (
        Column("name"), Column("distribution", allowed=("discrete", "uniform")),
        Column("parameters"), Column("unit", empty=True),
        Column("range_kind", allowed=("chosen", "cited")), Column("source"),
    ), key="name"),
    TableSchema("data/reference_curves/pending.csv", (
        Column("reference_id", pattern=r"[a-z0-9_]+"), Column("source"),
        Column("thesis_figure", pattern=r"fig[0-9a-z_]+"), Column("joint", allowed=JOINTS),
        Column("status", allowed=("pending",)), Column("how_to_add"),
    ), key="reference_id"),
    TableSchema("data/equations.csv", (
        Column("equation"),
        Column("status", allowed=("erratum", "inherits", "ok", "open", "unused")),
        Column("errata_ids", empty=True), Column("consistent_model"),
        Column("printed_model"),
    ), key="equation"),
    TableSchema("data/errata.csv", (
        Column("id", pattern=ERRATUM_ID), Column("equations"), Column("printed"),
        Column("problem"), Column("consistent_model"), Column("printed_model"),
    ), key="id"),
    TableSchema("data/errata_kinds.csv", (
        Column("id", pattern=ERRATUM_ID),
        Column("kind", allowed=("finding", "inherits", "note", "open", "table", "unused",
                                "wrong")),
        Column("why"),
    ), key="id"),
    TableSchema("data/thesis_equations.csv", (
        Column("equation"), Column("line", "integer", low=1.0), Column("latex"),
    ), key="equation"),
    TableSchema("data/thesis_quotes.csv", (
        Column("figure", pattern=r"fig[0-9a-z_]+"), Column("thesis_number"),
        Column("section"), Column("section_title"), Column("caption_line"),
        Column("caption"), Column("sentence_line", "integer", low=1.0, empty=True),
        Column("sentence", empty=True),
    ), key="figure"),
)}
"""One schema per data table, keyed by its path relative to ``data/``."""


def schema_of(path: str | Path, data_root: str | Path = "data") -> TableSchema | None:
    """The schema of the data table at ``path`` (under ``data_root``), or None."""
    path = Path(path)
    try:
        key = path.relative_to(data_root).as_posix()
    except ValueError:
        key = path.name
    return SCHEMAS.get(key)


def check_sha256(path: str | Path) -> None:
    """If ``<path stem>.sha256`` (``sha256sum`` format) is beside ``path``, match it."""
    path = Path(path)
    digest_file = path.with_suffix(".sha256")
    if not digest_file.is_file():
        return
    words = digest_file.read_text().split()
    expected = words[0].lower() if words else ""
    actual = sha256(path)
    if actual != expected:
        raise DataTableError(
            f"{path}: sha256 is {actual}, but {digest_file} expects {expected or 'a digest'} "
            f"(the file holds values transcribed from the thesis; restore it with "
            f"`git checkout -- {path}`, or state the correction and update {digest_file})")


def check_tables(paths: Iterable[str | Path] | None = None,
                 data_root: str | Path = "data") -> list[Path]:
    """Check each data table in ``paths`` (default: every table of :data:`SCHEMAS` under
    ``data_root``) that has a schema; return those checked.

    Paths without a schema (folders, JSON, a table named in a config that is not one of
    the project's) are skipped; a missing file is left to the caller.

    Raises
    ------
    DataTableError
        One line naming the file, line, column and value of the first bad cell (or the
        file, for a missing column, an empty or unreadable file, a wrong sha256).
    """
    if paths is None:
        paths = [Path(data_root, key) for key in SCHEMAS]
    checked = []
    for path in dict.fromkeys(Path(p) for p in paths):
        schema = schema_of(path, data_root)
        if schema is None or not path.is_file():
            continue
        schema.read(path, typed=False)
        check_sha256(path)
        checked.append(path)
    return checked
