"""Tests of cyclimb.figures.registry against data/figures.csv and the thesis text."""

from __future__ import annotations

import csv
import os
import re
from pathlib import Path

import pytest

from cyclimb.figures import registry as reg

THESIS = Path(os.environ.get("CYCLIMB_THESIS", "/work/shared/thesis/thesis.md"))
needs_thesis = pytest.mark.skipif(not THESIS.is_file(), reason=f"thesis text not at {THESIS}")

# Caption lines of chapter 4: "Figure 4.1a:", "Figure 4.21 (a):", "**Figure 4.43 (b): ..."
CAPTION = re.compile(r"^(?:\*\*)?Figure 4\.(\d+)\s*(?:\(([ab])\)|([ab]))?:\s*(.*)$")


def thesis_captions() -> dict[str, tuple[int, str]]:
    """Thesis number ("4.43b") to (1-based line, caption line text) for chapter 4."""
    out = {}
    for i, line in enumerate(THESIS.read_text(encoding="utf-8").splitlines(), start=1):
        m = CAPTION.match(line)
        if m:
            number = f"4.{m.group(1)}{m.group(2) or m.group(3) or ''}"
            assert number not in out, f"caption of Figure {number} printed twice"
            out[number] = (i, line)
    return out


@pytest.fixture(scope="module")
def registry():
    return reg.load_registry()


@needs_thesis
def test_every_chapter4_figure_part_is_registered(registry):
    captions = thesis_captions()
    numbers = {int(re.match(r"4\.(\d+)", n).group(1)) for n in captions}
    assert numbers == set(range(1, 72)), "thesis.md should caption Figures 4.1-4.71"
    registered = {s.thesis_number for s in registry.values() if s.thesis_number.startswith("4.")}
    missing, extra = sorted(set(captions) - registered), sorted(registered - set(captions))
    assert not missing and not extra, f"missing: {missing}; extra: {extra}"


@needs_thesis
def test_captions_are_verbatim_and_source_lines_point_at_them(registry):
    lines = THESIS.read_text(encoding="utf-8").splitlines()
    captions = thesis_captions()
    for spec in registry.values():
        if not spec.thesis_number:
            continue
        first, *rest = re.split(r"[-;]", spec.source_lines)
        line_no = int(first)
        assert captions[spec.thesis_number][0] == line_no, spec.figure
        last = int(rest[-1]) if rest else line_no
        printed = " ".join(x.strip() for x in lines[line_no - 1:last] if x.strip())
        printed = printed.replace("**", "")
        printed = re.sub(r"^Figure 4\.\d+\s*(\([ab]\)|[ab])?:\s*", "", printed)
        assert printed == spec.caption, spec.figure


def test_ids_unique_valid_and_named_after_thesis_number(registry):
    with reg.REGISTRY_CSV.open(newline="", encoding="utf-8") as fh:
        ids = [row["figure"] for row in csv.DictReader(fh)]
    assert len(ids) == len(set(ids)) == len(registry)
    for fid, spec in registry.items():
        assert reg.ID_PATTERN.fullmatch(fid)
        if spec.thesis_number:
            n, part = re.fullmatch(r"4\.(\d+)([ab]?)", spec.thesis_number).groups()
            assert fid == f"fig4_{int(n):02d}{part}"
    assert "fig3_01" in registry and registry["fig3_01"].notebook == "subjects"


def test_families_and_kinds(registry):
    counts = {nb: len(reg.figures_for(nb)) for nb in sorted(reg.NOTEBOOKS)}
    # profiles: 4.1-4.5, 4.11-4.15, 4.21-4.25 and 4.37-4.39, a and b parts (18 x 2);
    # acceleration: 4.6-4.10, 4.16-4.20, 4.26-4.35, 4.40; saddle: 4.41-4.47, 4.49-4.55,
    # 4.57-4.63 (a and b) plus 4.48, 4.56, 4.64; validation: 4.66-4.68, 4.69-4.71 (a and b)
    # and the compendium map fig8_01 (optimum cadence against power).
    assert counts == {"acceleration": 21, "cadence": 2, "friction": 1, "profiles": 36,
                      "saddle": 45, "subjects": 1, "uncertainty": 4, "validation": 10}
    for fid, spec in registry.items():
        if spec.family in ("profiles", "saddle") and spec.kind not in ("average_vs_saddle",):
            assert spec.kind == {"a": "moment", "b": "components"}[fid[-1]], fid
    assert registry["fig4_63b"].joint == "hip"  # mis-titled "Ankle" in the thesis
    assert "Ankle" in registry["fig4_63b"].caption and registry["fig4_63b"].caption_note
    assert {registry[f"fig4_{n}b"].kind for n in (69, 70, 71)} == {"validation_reference"}
    assert registry["fig4_66"].accel_m_s2 == (0.0, 3.0, 5.0)
    assert registry["fig4_70a"].cadence_rpm == (10.0, 80.0, 130.0)


def test_unstated_values_are_left_empty(registry):
    # Saddle height of the crank-speed profiles is not stated in the thesis.
    for fid in ("fig4_01a", "fig4_25b", "fig4_37a"):
        assert registry[fid].saddle_pct == ()
        assert "saddle_pct: not stated" in registry[fid].parameter_source
    for spec in registry.values():
        for col in reg.PARAMETER_COLUMNS:
            assert f"{col}:" in spec.parameter_source, spec.figure


def _write_registry(tmp_path: Path, edit) -> Path:
    with reg.REGISTRY_CSV.open(newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    edit(rows)
    out = tmp_path / "figures.csv"
    with out.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=reg.COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return out


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (lambda rows: rows[3].update(family="saddles"), r"row 5 \(fig4_02a\), column 'family'"),
        (lambda rows: rows[3].update(kind="curve"), r"row 5 \(fig4_02a\), column 'kind'"),
        (lambda rows: rows[3].update(notebook="saddle"), r"column 'notebook'"),
        (lambda rows: rows[3].update(figure="fig4_2a"), r"column 'figure'.*fig4_2a"),
        (lambda rows: rows[4].update(figure=rows[3]["figure"], thesis_number="4.2a"),
         r"row 6 \(fig4_02a\), column 'figure': duplicate"),
        (lambda rows: rows[3].update(cadence_rpm="fifty"), r"column 'cadence_rpm'"),
        (lambda rows: rows[3].update(thesis_number="4.3a"), r"column 'thesis_number'"),
    ],
)
def test_invalid_registry_names_row_and_column(tmp_path, edit, expected):
    path = _write_registry(tmp_path, edit)
    with pytest.raises(reg.FigureRegistryError, match=expected):
        reg.load_registry(path)


def test_unknown_figure_names_the_id():
    with pytest.raises(reg.UnknownFigureError, match="fig4_72"):
        reg.get_figure("fig4_72")
    with pytest.raises(reg.FigureRegistryError, match="notebook 'plots'"):
        reg.figures_for("plots")


def test_index_is_deterministic(tmp_path):
    status = {"fig4_47a": "not_reachable: 72 % saddle", ("thesis", "fig4_01a"): "ok"}
    params = {"fig4_01a": {"saddle_pct": 100}}
    a = reg.write_index(["thesis", "consistent"], tmp_path / "a" / "index.csv", status,
                        parameters=params)
    b = reg.write_index(["consistent", "thesis"], tmp_path / "b" / "index.csv", status,
                        parameters=params)
    assert a.read_bytes() == b.read_bytes()
    assert b"\r\n" not in a.read_bytes()
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["index.csv"]  # no temp file left
    with a.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        assert tuple(reader.fieldnames) == reg.INDEX_COLUMNS
        rows = list(reader)
    assert len(rows) == 2 * len(reg.load_registry())
    assert [(r["model"], r["figure"]) for r in rows] == sorted((r["model"], r["figure"])
                                                               for r in rows)
    by_key = {(r["model"], r["figure"]): r for r in rows}
    row = by_key[("consistent", "fig4_01a")]
    assert row["file"] == "figures/consistent/fig4_01a.png"
    assert row["parameters"] == "joint=ankle;cadence_rpm=10;saddle_pct=100"
    assert by_key[("thesis", "fig4_48")]["parameters"] == (
        "joint=ankle;cadence_rpm=64;saddle_pct=100,95,90,85,80,75,72;accel_m_s2=0,1,2,3,4,5")
    assert by_key[("thesis", "fig4_47a")]["status"] == "not_reachable: 72 % saddle"
    assert by_key[("thesis", "fig4_69b")]["status"] == "reference_pending"
    assert by_key[("thesis", "fig4_69a")]["status"] == "ok"


def test_index_rejects_bad_status_and_unknown_ids(tmp_path):
    with pytest.raises(reg.FigureRegistryError, match="status of fig4_01a"):
        reg.write_index(["thesis"], tmp_path / "i.csv", {"fig4_01a": "broken"})
    with pytest.raises(reg.UnknownFigureError, match="fig4_99"):
        reg.write_index(["thesis"], tmp_path / "i.csv", {"fig4_99": "ok"})
    assert not (tmp_path / "i.csv").exists()


def test_format_parameters_is_stable():
    assert reg.format_parameters({"accel_m_s2": (0, 3.0, 5), "joint": "knee",
                                  "cadence_rpm": 64.0, "zeta": 0.25, "saddle_pct": ()}) == (
        "joint=knee;cadence_rpm=64;accel_m_s2=0,3,5;zeta=0.25")
