"""Published values: the CSV's schema, the rule parser and the verdicts."""

import csv
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from cyclimb.evidence import published as pb
from cyclimb.io import data_dir

REPO = data_dir().parent


@pytest.fixture(scope="module")
def table():
    return pb.load_published()


def test_every_row_has_source_quote_conditions_and_rule(table):
    assert len(table) == table["id"].nunique() >= 20
    for rec in table.to_dict(orient="records"):
        for col in ("source", "quote", "quote_status", "conditions", "rule", "rule_basis",
                    "quantity", "model_conditions", "unit"):
            assert str(rec[col]).strip(), (rec["id"], col)
        pb.parse_rule(rec["rule"])
        assert rec["value_low"] <= rec["value"] <= rec["value_high"]
        if rec["quote_status"].startswith("re-read at source"):
            assert rec["source_url"].startswith("http"), rec["id"]


def test_quoted_values_appear_in_their_quotes(table):
    # a number the row compares must be printed in the sentence it quotes
    for rec in table.to_dict(orient="records"):
        if rec["model_quantity"] in ("knee_flexor_onset", "optimum_cadence_2d"):
            continue  # "half way through (0-180)"; "100 rpm" is in the crank-length sentence
        shown = {f"{v:g}" for v in (rec["value"], rec["value_low"], rec["value_high"])}
        assert any(s in rec["quote"] for s in shown), rec["id"]


@pytest.mark.parametrize(("text", "value", "interval"), [
    ("abs(model - value) <= 10", 105.0, (95.0, 115.0)),
    ("abs(model - value) <= 0.3 * value", 59.4, (41.58, 77.22)),
    ("90 <= model <= 105", 97.5, (90.0, 105.0)),
    ("  abs(model -  value)  <= 2.5", 3.0, (0.5, 5.5)),
])
def test_rule_parser(text, value, interval):
    lo, hi = pb.parse_rule(text).interval(value)
    np.testing.assert_allclose((lo, hi), interval)


@pytest.mark.parametrize("bad", ["model ~ 105", "abs(model - value) < 10", "105 <= model <= 90",
                                 "abs(model - value) <= -1", ""])
def test_rule_parser_rejects(bad):
    with pytest.raises(ValueError):
        pb.parse_rule(bad)


def test_verdicts():
    r = pb.parse_rule("abs(model - value) <= 10")
    assert pb.verdict(r, 105.0, 110.0)[0] == "reproduces"
    # a model optimum 40 rpm away must not pass
    assert pb.verdict(r, 105.0, 145.0)[0] == "does not reproduce"
    assert pb.verdict(r, 105.0, 94.9)[0] == "does not reproduce"
    # an optimum at the top of the grid (200 rpm) lies at or above 200: beyond 115
    assert pb.verdict(r, 105.0, 200.0, location="upper_bound")[0] == "does not reproduce"
    # at the bottom of a grid starting at 100 rpm the optimum may still be 95-100
    assert pb.verdict(r, 105.0, 100.0, location="lower_bound")[0] == "undetermined"
    assert pb.verdict(r, 105.0, 100.0, location="conditional")[0] == "undetermined"
    v, why = pb.verdict(r, 105.0, np.nan, location="undefined", reason="linkage not reachable")
    assert (v, why) == ("not computed", "linkage not reachable")
    rel = pb.parse_rule("abs(model - value) <= 0.3 * value")
    assert pb.verdict(rel, 110.1, 75.0)[0] == "does not reproduce"  # 32 % low
    assert pb.verdict(rel, 110.1, 80.0)[0] == "reproduces"  # 27 % low


def test_compare_joins_and_judges(table):
    r1 = {"reading": "r1", "foot_reference": "vertical", "saddle_definition": "vertical"}
    r2 = {"reading": "r2", "foot_reference": "horizontal", "saddle_definition": "vertical"}
    mv = pd.DataFrame([
        {"id": "macintosh_2000_200W", "load": "thesis", **r1, "model_value": 140.7,
         "location": "interior", "reason": np.nan},  # an empty CSV cell
        {"id": "macintosh_2000_200W", "load": "thesis", **r2, "model_value": 79.9,
         "location": "interior", "reason": ""},
        {"id": "gregor_1985_knee_flexor_onset", "load": "thesis", **r1,
         "model_value": np.nan, "location": "undefined", "reason": "never flexor"},
    ])
    out = pb.compare(table, mv)
    assert list(out["verdict"]) == ["does not reproduce", "reproduces", "not computed"]
    np.testing.assert_allclose(out["difference"][:2], [70.7, 9.9])
    assert out["why"].iloc[2] == "never flexor"
    with pytest.raises(KeyError, match="not_a_row"):
        pb.compare(table, mv.assign(id="not_a_row"))


def _write(tmp_path, edit):
    with (data_dir() / "published_values.csv").open(newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    edit(rows)
    out = tmp_path / "published_values.csv"
    with out.open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=pb.COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return out


@pytest.mark.parametrize(("edit", "match"), [
    (lambda rows: rows[0].update(quote=""), r"row 2 .*'quote': empty"),
    (lambda rows: rows[1].update(rule="close to 105"), r"row 3 .*'rule'"),
    (lambda rows: rows[2].update(quote_status="checked"), r"'quote_status'"),
    (lambda rows: rows[3].update(model_quantity="vibes"), r"'model_quantity'"),
    (lambda rows: rows[4].update(value="fast"), r"'value'"),
    (lambda rows: rows[5].update(conditions=" "), r"'conditions': empty"),
    (lambda rows: rows[6].update(id=rows[5]["id"]), r"duplicate id"),
])
def test_malformed_rows_are_named(tmp_path, edit, match):
    with pytest.raises(pb.PublishedValuesError, match=match):
        pb.load_published(_write(tmp_path, edit))


# -- the declared protocol ------------------------------------------------------------------

@pytest.fixture(scope="module")
def protocol(table):
    return pb.load_protocol(published=table)


def test_protocol_declares_every_value_once(protocol, table):
    assert list(protocol["id"]) == list(table["id"])
    assert set(protocol["comparison_kind"]) == set(pb.COMPARISON_KINDS)
    # EMG and muscle stress are analogues; joint moments and joint powers the same quantity
    kind = protocol.set_index("id")["comparison_kind"]
    assert (kind[kind.index.str.startswith("macintosh")] == "analogue").all()
    assert kind["hull_gonzalez_redfield_1988"] == "analogue"
    assert (kind[kind.index.str.startswith("ericson")] == "same quantity").all()
    # Hull & Gonzalez's crank length and cadence are one optimum, one verdict
    units = protocol.set_index("id")["verdict_unit"]
    assert units["hull_gonzalez_1988_crank_length"] == units["hull_gonzalez_1988_cadence"]
    assert protocol["verdict_unit"].nunique() == len(protocol) - 1
    # the power is stated exactly where the published row gives the model a power
    stated = protocol.set_index("id")["power_status"] == "stated"
    given = table.set_index("id")["model_power_W"].notna()
    assert (stated == given).all()
    # the primary reading is the consistent model's default reading
    from cyclimb.model.params import CONSISTENT_DEFAULTS
    assert (protocol["primary_foot_reference"] == CONSISTENT_DEFAULTS["foot_reference"][0]).all()
    assert (protocol["primary_saddle_definition"]
            == CONSISTENT_DEFAULTS["saddle_definition"][0]).all()


def _git(*args):
    return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True,
                          check=False)


def test_protocol_committed_before_the_code_it_drives():
    """data/validation_protocol.csv was first committed on its own, before any commit that
    made the results code read it (the verdicts were declared before they were computed)."""
    if shutil.which("git") is None or not (REPO / ".git").exists():
        pytest.skip("no git history here (not a clone): the order of the protocol and the "
                    "code cannot be read; data/validation_README.md states it")
    if _git("rev-parse", "--is-shallow-repository").stdout.strip() == "true":
        pytest.skip("a shallow clone holds only part of the history: fetch it all "
                    "(git fetch --unshallow) to check the order of the protocol and the code")
    added = _git("log", "--diff-filter=A", "--format=%H", "--",
                 "data/validation_protocol.csv").stdout.split()
    if not added:
        pytest.skip("data/validation_protocol.csv is not committed yet")
    first = added[-1]
    files = _git("show", "--name-only", "--format=", first).stdout.split()
    assert set(files) <= {"data/validation_protocol.csv", "data/validation_README.md"}, (
        f"the protocol's first commit {first[:8]} also changes {files}")
    code = ["cyclimb/evidence/published.py", "notebooks/validation.py"]
    readers = _git("log", "--format=%H", "-S", "validation_protocol", "--", *code).stdout.split()
    assert readers, "no commit makes the results code read the protocol"
    for c in readers:
        assert c != first
        assert _git("merge-base", "--is-ancestor", first, c).returncode == 0, (
            f"commit {c[:8]} reads the protocol but does not descend from its first "
            f"commit {first[:8]}")


def _comparison(table, rows):
    """A constructed comparison: ``rows`` of (id, load, foot, saddle definition, requested
    height, power, role, model value, location)."""
    mv = pd.DataFrame([{"id": i, "load": ld, "reading": f"{f} {d} {h}", "foot_reference": f,
                        "saddle_definition": d, "saddle_pct": 99.4 if h == 100 else h,
                        "saddle_requested_pct": h, "model_power_W": P, "power_role": role,
                        "model_value": v, "location": loc, "reason": ""}
                       for i, ld, f, d, h, P, role, v, loc in rows])
    return pb.compare(table, mv)


PRIMARY = ("thesis", "vertical", "hip_to_pedal", 100)


def test_primary_verdicts_one_per_unit(table, protocol):
    rows = [("ericson_1986_share_knee_extensor", *PRIMARY, 60.0, "stated", 41.0, "interior"),
            # another reading that would reproduce differently: sensitivity only
            ("ericson_1986_share_hip_flexor", *PRIMARY, 60.0, "stated", 30.0, "interior"),
            ("ericson_1986_share_hip_flexor", "thesis", "vertical", "vertical", 80, 60.0,
             "stated", 5.0, "interior"),
            # one optimum: crank length reproduces, cadence does not -> does not
            ("hull_gonzalez_1988_crank_length", *PRIMARY, 100.0, "band", 172.0, "interior"),
            ("hull_gonzalez_1988_cadence", *PRIMARY, 100.0, "band", 140.0, "interior"),
            ("hull_gonzalez_1988_crank_length", *PRIMARY, 200.0, "band", 168.0, "interior"),
            ("hull_gonzalez_1988_cadence", *PRIMARY, 200.0, "band", 95.0, "interior"),
            ("hull_gonzalez_1988_crank_length", *PRIMARY, ps_ref(), "reference", 168.0,
             "interior"),
            ("hull_gonzalez_1988_cadence", *PRIMARY, ps_ref(), "reference", 95.0, "interior"),
            ("macintosh_2000_200W", *PRIMARY, 100.0, "stated", 75.0, "interior")]
    c = _comparison(table, rows)
    p = pb.primary(c, protocol).set_index("verdict_unit")
    assert p.loc["ericson_1986_share_knee_extensor", "verdict"] == "reproduces"  # 41 vs 39+-10
    assert p.loc["ericson_1986_share_hip_flexor", "verdict"] == "does not reproduce"
    hg = p.loc["hull_gonzalez_1988_optimum"]
    # no power decides it, whatever the model gives at a fixed power
    assert hg["verdict"] == pb.NO_POWER
    assert hg["passes_at_W"] == "200 W" and hg["fails_at_W"] == "100 W"
    assert p.loc["macintosh_2000_200W", "comparison_kind"] == "analogue"
    assert "computed at 99.4 %" in p.loc["ericson_1986_share_knee_extensor", "reading"]
    # a unit the study did not compute under the primary reading is not computed
    assert p.loc["gregor_1985_knee_flexor_onset", "verdict"] == "not computed"
    assert "no value" in p.loc["gregor_1985_knee_flexor_onset", "why"]
    pr = pb.primary(c[c["saddle_definition"] == "vertical"].assign(model="printed"), protocol)
    assert pr["why"].str.contains("printed equations fix the foot angle").all()
    # the headline counts the same quantity only; analogues apart
    same = pb.headline_counts(p.reset_index())
    assert same["reproduces"] == 1 and same["does not reproduce"] == 1
    assert same["undetermined"] == sum(
        1 for u, k in zip(p.index, p["comparison_kind"], strict=True)
        if k == "same quantity") - 2
    assert pb.headline_counts(p.reset_index(), "analogue")["reproduces"] == 1
    s = pb.sensitivity(c, protocol)
    hf = s[s["verdict_unit"] == "ericson_1986_share_hip_flexor"]
    assert len(hf) == 1 and hf["verdict"].iloc[0] == "reproduces" and hf["flips"].iloc[0]
    # the old fixed power decided Hull & Gonzalez; now it is a sensitivity row
    hgs = s[s["verdict_unit"] == "hull_gonzalez_1988_optimum"]
    assert list(hgs["verdict"]) == ["reproduces"] and hgs["flips"].iloc[0]
    assert hgs["passes_at_W"].iloc[0] == "200 W"
    # the primary comparison itself is never a sensitivity row
    assert not (s["verdict_unit"] == "ericson_1986_share_knee_extensor").any()


def ps_ref():
    return 500.0 * 0.17 * 2 * np.pi * 64 / 60


def test_joint_verdict_and_power_runs():
    assert pb.joint_verdict(["reproduces", "reproduces"]) == "reproduces"
    assert pb.joint_verdict(["reproduces", "does not reproduce"]) == "does not reproduce"
    assert pb.joint_verdict(["reproduces", "undetermined"]) == "undetermined"
    assert pb.power_runs([25, 50, 75, 100, 125], [True, True, False, True, False]) == \
        "25-50, 100 W"
    assert pb.power_runs([25, 50], [False, False]) == "none"


def test_protocol_errors_are_named(tmp_path):
    src = data_dir() / "validation_protocol.csv"
    rows = list(csv.DictReader(src.open(newline="", encoding="utf-8")))
    for edit, match in ((lambda r: r[0].update(comparison_kind="similar"), "comparison_kind"),
                        (lambda r: r[0].update(primary_power_W="100"), "primary_power_W"),
                        (lambda r: r[4].update(comparison_kind="analogue"), "mixes")):
        rs = [dict(r) for r in rows]
        edit(rs)
        out = tmp_path / "p.csv"
        with out.open("w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
            w.writeheader()
            w.writerows(rs)
        with pytest.raises(pb.PublishedValuesError, match=match):
            pb.load_protocol(out)
    with pytest.raises(pb.PublishedValuesError, match="ids differ"):
        pb.load_protocol(src, pb.load_published().iloc[:-1])
