"""Published values and their comparison rules: ``data/published_values.csv`` -> verdicts.

Each row of ``data/published_values.csv`` (columns in ``data/published_values_README.md``)
is a number a published cycling study states, with the sentence that states it, the
study's conditions and a comparison rule written before any model value was computed.
This module reads and checks that file, parses the rules and turns model values (from
:mod:`cyclimb.studies.published_study`) into verdicts. It never runs the model.

Rules (``rule`` column), with ``value`` the published value and ``model`` the model's:

- ``abs(model - value) <= X``: within X (in the row's unit) of the published value;
- ``abs(model - value) <= X * value``: within the fraction X of it;
- ``LOW <= model <= HIGH``: inside a band.

Verdicts:

- ``reproduces``: the model value satisfies the rule;
- ``does not reproduce``: it does not, or the model's optimum lies beyond the edge of the
  grid searched on the side away from the accepted interval;
- ``undetermined``: the model's optimum is at a grid edge and the accepted interval lies
  partly beyond that edge, or (``conditional``) an optimum over crank length and cadence
  is interior in one variable while the other's is at its grid's edge;
- ``not computed``: the model gives no value (linkage not reachable, the quantity does not
  exist, e.g. no knee flexor moment in the propulsive phase); the reason is given.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.io import data_dir, published_values

COLUMNS = ("id", "source", "source_url", "quote", "quote_status", "conditions", "quantity",
           "model_quantity", "joint_group", "value", "value_low", "value_high", "unit", "rule",
           "rule_basis", "model_power_W", "model_cadence_rpm", "model_conditions")
#: Columns every row must fill.
REQUIRED = ("id", "source", "quote", "quote_status", "conditions", "quantity",
            "model_quantity", "joint_group", "value", "unit", "rule", "rule_basis",
            "model_conditions")
MODEL_QUANTITIES = ("optimum_cadence", "optimum_cadence_2d", "optimum_crank_length",
                    "positive_work_share", "peak_concentric_power", "peak_eccentric_power",
                    "eccentric_work", "knee_flexor_onset")
QUOTE_STATUS = re.compile(r"re-read at source: \S.*|from the issue's transcription, not "
                          r"re-read at source")
VERDICTS = ("reproduces", "does not reproduce", "undetermined", "not computed")


class PublishedValuesError(ValueError):
    """``published_values.csv`` is malformed (names the row and the column)."""


_NUM = r"[-+]?\d+(?:\.\d+)?"
_ABS = re.compile(rf"abs\(model - value\) <= ({_NUM})")
_REL = re.compile(rf"abs\(model - value\) <= ({_NUM}) \* value")
_BAND = re.compile(rf"({_NUM}) <= model <= ({_NUM})")


@dataclass(frozen=True)
class Rule:
    """A parsed comparison rule.

    Attributes
    ----------
    kind : {'abs', 'rel', 'band'}
    a, b : float
        Tolerance (``abs``: in the unit; ``rel``: fraction, ``b`` unused) or band ends.
    text : str
        The rule as written.
    """

    kind: str
    a: float
    b: float
    text: str

    def interval(self, value: float) -> tuple[float, float]:
        """Accepted model values ``[low, high]`` for the published ``value``."""
        if self.kind == "abs":
            return value - self.a, value + self.a
        if self.kind == "rel":
            return value - self.a * abs(value), value + self.a * abs(value)
        return self.a, self.b


def parse_rule(text: str) -> Rule:
    """Parse a ``rule`` cell (grammar in the module docstring); raise ``ValueError`` else."""
    t = " ".join(str(text).split())
    for kind, pattern in (("rel", _REL), ("abs", _ABS), ("band", _BAND)):
        m = pattern.fullmatch(t)
        if m:
            a = float(m.group(1))
            b = float(m.group(2)) if kind == "band" else np.nan
            if kind == "band" and not a <= b:
                raise ValueError(f"rule {text!r}: band low {a:g} above high {b:g}")
            if kind != "band" and a < 0:
                raise ValueError(f"rule {text!r}: negative tolerance")
            return Rule(kind=kind, a=a, b=b, text=t)
    raise ValueError(f"rule {text!r} is not one of 'abs(model - value) <= X', "
                     f"'abs(model - value) <= X * value', 'LOW <= model <= HIGH'")



def _read_table(df: pd.DataFrame, path: Path, columns):
    """The table ``df`` (text cells, read from ``path``), and ``fail(i, col, problem)``, which
    makes the error naming the file, row (1 = header), id and column; raises if a column is
    missing."""
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise PublishedValuesError(f"{path.name}: missing column(s) {missing}")

    def fail(i, col, problem):
        return PublishedValuesError(f"{path.name} row {i + 2} ({df['id'].iloc[i]}), column "
                                    f"{col!r}: {problem}")

    return df, fail

def load_published(path: str | Path | None = None) -> pd.DataFrame:
    """Read and check ``published_values.csv``; numeric columns as floats.

    Raises
    ------
    PublishedValuesError
        Naming the row (1 = header) and column of the first problem: a missing column, an
        empty required cell, an unknown ``model_quantity``, a ``quote_status`` that is not
        one of the two allowed forms, an unparsable rule, a non-numeric number, a
        duplicate id, or a value outside [value_low, value_high].
    """
    path = published_values.path_of(path)
    df, fail = _read_table(published_values.read_cells(path), path, COLUMNS)

    for i, rec in enumerate(df.to_dict(orient="records")):
        for col in REQUIRED:
            if not rec[col].strip():
                raise fail(i, col, "empty")
        if rec["model_quantity"] not in MODEL_QUANTITIES:
            raise fail(i, "model_quantity", f"{rec['model_quantity']!r} not one of "
                                            f"{MODEL_QUANTITIES}")
        if not QUOTE_STATUS.fullmatch(rec["quote_status"]):
            raise fail(i, "quote_status", "say 're-read at source: <where>' or \"from the "
                                          "issue's transcription, not re-read at source\"")
        try:
            parse_rule(rec["rule"])
        except ValueError as err:
            raise fail(i, "rule", str(err)) from None
        for col in published_values.NUMBER_COLUMNS:
            if rec[col].strip():
                try:
                    float(rec[col])
                except ValueError:
                    raise fail(i, col, f"{rec[col]!r} is not a number") from None
    if df["id"].duplicated().any():
        dup = df["id"][df["id"].duplicated()].iloc[0]
        raise PublishedValuesError(f"{path.name}: duplicate id {dup!r}")
    df = published_values.with_numbers(df)
    df["value_low"] = df["value_low"].fillna(df["value"])
    df["value_high"] = df["value_high"].fillna(df["value"])
    bad = ~((df["value_low"] <= df["value"]) & (df["value"] <= df["value_high"]))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise fail(i, "value", "outside [value_low, value_high]")
    return df


def verdict(rule: Rule, value: float, model_value: float, *, location: str = "interior",
            reason: str = "") -> tuple[str, str]:
    """Verdict and why, for one model value against one published value.

    Parameters
    ----------
    location : {'interior', 'lower_bound', 'upper_bound', 'conditional', 'undefined'}
        Where an optimum was found (:class:`cyclimb.studies.constant_power.CadenceMinimum`); a
        bound means the true optimum is at or beyond ``model_value``. Other quantities:
        ``'interior'``.
    reason : str
        Why the model gives no value (used when ``model_value`` is NaN).
    """
    lo, hi = rule.interval(value)
    if not np.isfinite(model_value) or location == "undefined":
        return "not computed", reason or "the model gives no value"
    if location == "conditional":
        return "undetermined", (f"{model_value:.4g} minimises a cost cut off where the other "
                                f"variable's optimum is at its grid's edge")
    if location == "lower_bound":  # the true optimum is <= model_value
        if model_value < lo:
            return "does not reproduce", (f"optimum at or below the grid's lowest value "
                                          f"{model_value:g}, under the accepted {lo:g}-{hi:g}")
        return "undetermined", (f"optimum at the grid's lowest value {model_value:g}: it may "
                                f"lie below, and the accepted range {lo:g}-{hi:g} reaches it")
    if location == "upper_bound":  # the true optimum is >= model_value
        if model_value > hi:
            return "does not reproduce", (f"optimum at or above the grid's highest value "
                                          f"{model_value:g}, over the accepted {lo:g}-{hi:g}")
        return "undetermined", (f"optimum at the grid's highest value {model_value:g}: it may "
                                f"lie above, and the accepted range {lo:g}-{hi:g} reaches it")
    if lo <= model_value <= hi:
        return "reproduces", f"{model_value:.4g} within {lo:g}-{hi:g}"
    return "does not reproduce", f"{model_value:.4g} outside {lo:g}-{hi:g}"


def _text(rec: dict, key: str, default: str) -> str:
    """A text cell, or ``default`` where it is empty (NaN from a CSV's empty cell)."""
    value = rec.get(key)
    return value if isinstance(value, str) and value else default


def compare(published: pd.DataFrame, model_values: pd.DataFrame) -> pd.DataFrame:
    """Published value beside each model value, with difference and verdict.

    Parameters
    ----------
    published : DataFrame
        :func:`load_published`.
    model_values : DataFrame
        One row per published ``id``, load and reading with ``model_value``, ``location``
        and ``reason`` (:func:`cyclimb.studies.published_study.model_values`).

    Returns
    -------
    DataFrame
        ``model_values`` joined with the published columns, plus ``difference``
        (model - published value; NaN where not computed), ``verdict`` and ``why``.
    """
    pub = published.set_index("id")
    unknown = sorted(set(model_values["id"]) - set(pub.index))
    if unknown:
        raise KeyError(f"model values for ids not in published_values.csv: {unknown}")
    rows = []
    for rec in model_values.to_dict(orient="records"):
        p = pub.loc[rec["id"]]
        rule = parse_rule(p["rule"])
        v, why = verdict(rule, float(p["value"]), float(rec["model_value"]),
                         location=_text(rec, "location", "interior"),
                         reason=_text(rec, "reason", ""))
        lo, hi = rule.interval(float(p["value"]))
        rows.append({**rec, "source": p["source"], "quantity": p["quantity"],
                     "published_value": float(p["value"]),
                     "published_low": float(p["value_low"]),
                     "published_high": float(p["value_high"]), "unit": p["unit"],
                     "rule": p["rule"],
                     "accepted_low": lo, "accepted_high": hi,
                     "difference": float(rec["model_value"]) - float(p["value"]),
                     "verdict": v, "why": why})
    out = pd.DataFrame(rows)
    first = ["id", "quantity", "published_value", "unit", "load", "reading", "model_value",
             "difference", "verdict", "why"]
    return out[first + [c for c in out.columns if c not in first]]


def _cell(value, location, verdict_) -> str:
    """A model value for a reader: 4 digits, >= / <= at a grid edge, * if it reproduces."""
    if not np.isfinite(value) or location == "undefined":
        return "n.c."
    text = format(value, ".4g")
    text = {"upper_bound": ">=", "lower_bound": "<="}.get(location, "") + text
    text += " (c)" if location == "conditional" else ""
    return text + ("*" if verdict_ == "reproduces" else "")


# -- the declared protocol: one primary comparison per published value ---------------------

PROTOCOL_COLUMNS = ("id", "verdict_unit", "comparison_kind", "comparison_kind_reason",
                    "primary_foot_reference", "primary_saddle_definition",
                    "primary_saddle_pct", "reading_reason", "primary_load",
                    "primary_power_W", "primary_cadence_rpm", "power_status", "load_reason")
COMPARISON_KINDS = ("same quantity", "analogue")
POWER_STATUS = ("stated", "not stated")
#: Verdict of a value whose source states no power (the rule is still evaluated over a band).
NO_POWER = "undetermined: the source states no power"
#: The three words of the headline counts; ``not computed`` counts as undetermined.
HEADLINE = ("reproduces", "does not reproduce", "undetermined")
FOOT_WORDS = {"vertical": "foot angle from the vertical (Fig 3.8)",
              "horizontal": "foot angle from the horizontal (eq. 3.17)"}
SADDLE_WORDS = {"hip_to_pedal": "hip to pedal surface (section 3.1.7)",
                "vertical": "vertical hip height (Table 4.1)",
                "hypotenuse": "hip to crank axis (section 3.1.7)"}
LOAD_WORDS = {"thesis": "the thesis load, F_R tangent to the crank (eq. 3.1)",
              "thesis_500N": "thesis 500 N",
              "park_caldwell": "Park and Caldwell, scaled", "kautz_low": "Kautz et al. low, "
              "scaled", "kautz_high": "Kautz et al. high, scaled"}


def load_protocol(path: str | Path | None = None,
                  published: pd.DataFrame | None = None) -> pd.DataFrame:
    """Read and check ``validation_protocol.csv`` (columns in ``data/validation_README.md``).

    Raises
    ------
    PublishedValuesError
        Naming the row and column of the first problem: a missing column or required cell,
        an unknown comparison kind or power status, a power given where it is "not stated"
        (or missing where "stated"), rows of one verdict unit that disagree on the kind or
        the power, or ids that are not exactly those of ``published`` (when given).
    """
    path = Path(path) if path is not None else data_dir() / "validation_protocol.csv"
    df, fail = _read_table(pd.read_csv(path, dtype=str, keep_default_na=False), path,
                           PROTOCOL_COLUMNS)

    for i, rec in enumerate(df.to_dict(orient="records")):
        for col in PROTOCOL_COLUMNS:
            if col not in ("primary_power_W", "primary_cadence_rpm") and not rec[col].strip():
                raise fail(i, col, "empty")
        if rec["comparison_kind"] not in COMPARISON_KINDS:
            raise fail(i, "comparison_kind", f"{rec['comparison_kind']!r} not one of "
                                             f"{COMPARISON_KINDS}")
        if rec["power_status"] not in POWER_STATUS:
            raise fail(i, "power_status", f"{rec['power_status']!r} not one of {POWER_STATUS}")
        if (rec["power_status"] == "stated") != bool(rec["primary_power_W"].strip()):
            raise fail(i, "primary_power_W", "give the power exactly where it is 'stated'")
    for unit, g in df.groupby("verdict_unit"):
        for col in ("comparison_kind", "power_status", "primary_power_W"):
            if g[col].nunique() > 1:
                raise PublishedValuesError(f"{path.name}: verdict unit {unit!r} mixes "
                                           f"{col} values {sorted(g[col].unique())}")
    if df["id"].duplicated().any():
        raise PublishedValuesError(f"{path.name}: duplicate id "
                                   f"{df['id'][df['id'].duplicated()].iloc[0]!r}")
    if published is not None and set(df["id"]) != set(published["id"]):
        raise PublishedValuesError(
            f"{path.name}: ids differ from published_values.csv: missing "
            f"{sorted(set(published['id']) - set(df['id']))}, extra "
            f"{sorted(set(df['id']) - set(published['id']))}")
    for col in ("primary_saddle_pct", "primary_power_W", "primary_cadence_rpm"):
        df[col] = pd.to_numeric(df[col].replace("", np.nan))
    return df


def reading_words(foot_reference: str, saddle_definition: str, saddle_pct: float,
                  requested_pct: float | None = None) -> str:
    """A reading in words, e.g. 'foot angle from the vertical (Fig 3.8), hip to pedal
    surface (section 3.1.7) at 100 % (computed at 99.4 %)'."""
    at = f"{saddle_pct:g} %"
    if requested_pct is not None and np.isfinite(requested_pct) and requested_pct != saddle_pct:
        at = f"{requested_pct:g} % (computed at {saddle_pct:g} %)"
    return (f"{FOOT_WORDS.get(foot_reference, foot_reference)}, "
            f"{SADDLE_WORDS.get(saddle_definition, saddle_definition)} at {at}")


def joint_verdict(verdicts) -> str:
    """One verdict for values stated as one optimum: reproduces only if every one does;
    does not reproduce if any does not; else not computed if any is, else undetermined."""
    v = list(verdicts)
    if all(x == "reproduces" for x in v):
        return "reproduces"
    if any(x == "does not reproduce" for x in v):
        return "does not reproduce"
    if any(x == "not computed" for x in v):
        return "not computed"
    return "undetermined"


def power_runs(powers, ok) -> str:
    """Grid powers where ``ok`` holds, as runs: '25-150, 300 W'; 'none' if none."""
    P = np.asarray(powers, dtype=float)
    ok = np.asarray(ok, dtype=bool)
    order = np.argsort(P)
    P, ok = P[order], ok[order]
    runs, start = [], None
    for i in range(len(P)):
        if ok[i] and start is None:
            start = i
        if start is not None and (i == len(P) - 1 or not ok[i + 1]):
            runs.append(f"{P[start]:g}" if start == i else f"{P[start]:g}-{P[i]:g}")
            start = None
    return ", ".join(runs) + " W" if runs else "none"


def _with_reading_key(comparison: pd.DataFrame) -> pd.DataFrame:
    req = comparison.get("saddle_requested_pct", comparison["saddle_pct"])
    req = pd.to_numeric(req).fillna(comparison["saddle_pct"])
    return comparison.assign(_req=req, power_role=comparison.get(
        "power_role", pd.Series("stated", index=comparison.index)).fillna("stated"))


def _unit_rows(comparison: pd.DataFrame, protocol: pd.DataFrame):
    """(unit, its protocol rows, its comparison rows) in protocol order."""
    for unit, prot in protocol.groupby("verdict_unit", sort=False):
        yield unit, prot, comparison[comparison["id"].isin(prot["id"])]


def _value_text(g: pd.DataFrame) -> str:
    """Model value(s) of one (load, reading, power) of a unit: '>=200 rpm' or
    '170 mm, 100 rpm'; 'n.c.' where not computed."""
    out = []
    for rec in g.to_dict(orient="records"):
        loc = rec.get("location") if isinstance(rec.get("location"), str) else "interior"
        out.append(_cell(float(rec["model_value"]), loc, "").rstrip("*")
                   + ("" if not np.isfinite(rec["model_value"]) else f" {rec['unit']}"))
    return ", ".join(out)


def _verdict_at(g: pd.DataFrame) -> tuple[str, str]:
    """Verdict and why of one unit at one (load, reading, power)."""
    if len(g) == 1:
        return str(g["verdict"].iloc[0]), str(g["why"].iloc[0])
    why = "; ".join(f"{i}: {v} ({w})" for i, v, w in zip(g["id"], g["verdict"], g["why"],
                                                         strict=True))
    return joint_verdict(g["verdict"]), "one optimum, judged jointly: " + why


def _published_text(g: pd.DataFrame) -> str:
    pub = g.drop_duplicates("id")
    return ", ".join((f"{lo:g}-{hi:g}" if lo != hi else f"{v:g}") + f" {u}" for v, lo, hi, u in
                     zip(pub["published_value"], pub["published_low"], pub["published_high"],
                         pub["unit"], strict=True))


def _band(g: pd.DataFrame) -> tuple[str, str, str]:
    """Powers at which a unit would pass, fail, and stay undecided over its band rows."""
    per = [(P, _verdict_at(x)[0]) for P, x in g.groupby("model_power_W", sort=True)]
    P = [p for p, _ in per]
    v = [x for _, x in per]
    return (power_runs(P, [x == "reproduces" for x in v]),
            power_runs(P, [x == "does not reproduce" for x in v]),
            power_runs(P, [x not in ("reproduces", "does not reproduce") for x in v]))


def _select(rows: pd.DataFrame, foot, saddle_def, req_pct, load) -> pd.DataFrame:
    return rows[(rows["foot_reference"] == foot) & (rows["saddle_definition"] == saddle_def)
                & np.isclose(rows["_req"].astype(float), float(req_pct))
                & (rows["load"] == load)]


def primary(comparison: pd.DataFrame, protocol: pd.DataFrame) -> pd.DataFrame:
    """One row per verdict unit: the primary comparison of ``validation_protocol.csv``.

    Parameters
    ----------
    comparison : DataFrame
        :func:`compare` (columns ``power_role``, ``saddle_requested_pct`` where the study
        wrote them).
    protocol : DataFrame
        :func:`load_protocol`.

    Returns
    -------
    DataFrame
        ``verdict_unit, ids, quantity, comparison_kind, published, reading, load, power,
        model_value, verdict, why, passes_at_W, fails_at_W`` (the last two: where the
        source states no power, the powers per leg at which the rule would pass and fail;
        else empty). A source that states no power gets :data:`NO_POWER`; a primary
        comparison the study did not compute gets ``not computed``.
    """
    comp = _with_reading_key(comparison)
    rows = []
    for unit, prot, g in _unit_rows(comp, protocol):
        p = prot.iloc[0]
        sel = _select(g, p["primary_foot_reference"], p["primary_saddle_definition"],
                      p["primary_saddle_pct"], p["primary_load"])
        stated = p["power_status"] == "stated"
        sel = sel[sel["power_role"] == ("stated" if stated else "band")]
        computed = sel["saddle_pct"].iloc[0] if len(sel) else np.nan
        row = {"verdict_unit": unit, "ids": ", ".join(prot["id"]),
               "quantity": "; ".join(dict.fromkeys(g["quantity"])) if len(g) else "",
               "comparison_kind": p["comparison_kind"],
               "published": _published_text(g) if len(g) else "",
               "reading": reading_words(p["primary_foot_reference"],
                                        p["primary_saddle_definition"],
                                        computed if np.isfinite(computed) else
                                        p["primary_saddle_pct"], p["primary_saddle_pct"]),
               "load": LOAD_WORDS.get(p["primary_load"], p["primary_load"]),
               "power": (f"{p['primary_power_W']:g} W per leg" if stated else
                         "not stated"),
               "model_value": "", "verdict": "", "why": "", "passes_at_W": "",
               "fails_at_W": ""}
        if sel.empty:
            printed = "model" in comp and len(comp) and (comp["model"] == "printed").all()
            row.update(verdict="not computed", why=(
                "the printed equations fix the foot angle from the horizontal (eq. 3.17), so "
                "the primary reading cannot be computed with them" if printed else
                "the study computed no value under the primary reading and load"))
        elif stated:
            row["model_value"] = _value_text(sel)
            row["verdict"], row["why"] = _verdict_at(sel)
        else:
            passes, fails, neither = _band(sel)
            P = sel["model_power_W"].astype(float)
            row.update(verdict=NO_POWER, passes_at_W=passes, fails_at_W=fails,
                       why=(f"over {P.min():g}-{P.max():g} W per leg the rule would pass at "
                            f"{passes} and fail at {fails}"
                            + (f" (undecided at {neither})" if neither != "none" else "")))
        rows.append(row)
    return pd.DataFrame(rows)


def headline_counts(primary_table: pd.DataFrame, kind: str = "same quantity") -> dict:
    """Verdict units of ``kind`` per headline word (``not computed`` and every
    ``undetermined: ...`` count as undetermined)."""
    sel = primary_table[primary_table["comparison_kind"] == kind]["verdict"].astype(str)
    word = sel.where(sel.isin(HEADLINE[:2]), "undetermined")
    return {w: int((word == w).sum()) for w in HEADLINE}


def sensitivity(comparison: pd.DataFrame, protocol: pd.DataFrame) -> pd.DataFrame:
    """Every other load, reading and power of each verdict unit, and whether it flips.

    One row per unit and (load, reading) at the study's stated power, or, where the source
    states none, at the reference power (``power_role == 'reference'``, 569.7 W) with the
    powers of the band at which that load and reading would pass. ``flips``: the verdict is
    decided (reproduces or does not reproduce) and differs from the primary verdict.
    """
    comp = _with_reading_key(comparison)
    prim = primary(comparison, protocol).set_index("verdict_unit")
    rows = []
    for unit, prot, g in _unit_rows(comp, protocol):
        p = prot.iloc[0]
        stated = p["power_status"] == "stated"
        alt = g[g["power_role"].isin(["stated", "as specified"] if stated else
                                     ["reference", "as specified"])]
        keys = ["load", "foot_reference", "saddle_definition", "_req", "model_power_W"]
        for key, x in alt.groupby(keys, sort=False, dropna=False):
            load, foot, sdef, req, P = key
            is_primary = (stated and load == p["primary_load"] and foot ==
                          p["primary_foot_reference"] and sdef == p["primary_saddle_definition"]
                          and np.isclose(req, p["primary_saddle_pct"]))
            if is_primary:
                continue
            v, why = _verdict_at(x)
            passes = ""
            if not stated:
                band = g[(g["power_role"] == "band") & (g["load"] == load)
                         & (g["foot_reference"] == foot) & (g["saddle_definition"] == sdef)
                         & np.isclose(g["_req"].astype(float), req)]
                passes = _band(band)[0] if len(band) else ""
            pv = str(prim.loc[unit, "verdict"])
            rows.append({"verdict_unit": unit, "comparison_kind": p["comparison_kind"],
                         "load": LOAD_WORDS.get(load, load),
                         "reading": reading_words(foot, sdef, float(x["saddle_pct"].iloc[0]),
                                                  req),
                         "power": ("as specified (500 N)" if not np.isfinite(P) else
                                   f"{P:g} W per leg" + ("" if stated else
                                                         " (reference, not stated)")),
                         "model_value": _value_text(x), "verdict": v, "why": why,
                         "passes_at_W": passes, "primary_verdict": pv,
                         "flips": v in HEADLINE[:2] and v != pv})
    return pd.DataFrame(rows)
