"""Claims ledger: does each number and shape of thesis chapters 4-5 reproduce?

``data/claims.csv`` lists the claims with their criteria, written before anything was
computed. This module holds the criterion language, :func:`evaluate` and :func:`summary`. The
checks, which pick curves out of the pipeline's tables, are catalogued in
:mod:`cyclimb.evidence.claims_checks` (profile shapes in
:mod:`~cyclimb.evidence.profile_checks`, averages in :mod:`~cyclimb.evidence.average_checks`);
the curve features they compute (peak angle,
circular zero crossings, crossing cadence, straight-line fit, shape tests) in
:mod:`cyclimb.evidence.curve_features`.

Glossary: ``angle_deg`` crank angle from TDC [deg]; ``y`` a joint moment or component
[N m] sampled over one revolution; ``rpm`` crank speed [rpm]; ``pct`` saddle height
[% of l_f + l_s + l_t].

Criterion language (column ``criterion``)::

    criterion := clauses ["; partly: " clauses] | "untestable: " reason | "needs: " data
    clauses   := clause (" and " clause)*
    clause    := name op number | name " within " tol " of " target

``op`` is one of ``< <= > >= ==``; a ``within`` clause on a name ending in ``_deg`` uses
the circular distance on 0-360 deg. A check returns, per name, one value per tested
condition; NaN marks a value that cannot be computed there.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from cyclimb.evidence.claim_values import format_values, substitution_text

# CheckValue and Tables, the checks' output and input, are public here too.
from cyclimb.evidence.claims_checks import CHECKS, SPECIAL_CHECKS, CheckValue, Tables  # noqa: F401
from cyclimb.evidence.curve_features import circular_distance

VERDICTS = ("reproduces", "partly", "does not", "at the grid edge", "not diagnostic",
            "cannot be tested here")
#: Verdicts counted apart from the others: the claim is not a test of the model here.
APART = ("not diagnostic", "cannot be tested here")
#: Name a check returns, per condition, 1 where an extremum lies at the edge of the heights
#: computed and the linkage closes beyond it (``data/claims_README.md``).
EDGE = "at_grid_edge"


# ------------------------------------------------------------------------- criteria
_CLAUSE = re.compile(
    r"^(?P<name>[a-z][a-z0-9_]*)\s+(?:(?P<op><=|>=|==|<|>)\s+(?P<num>-?\d+(?:\.\d+)?)"
    r"|within\s+(?P<tol>\d+(?:\.\d+)?)\s+of\s+(?P<target>-?\d+(?:\.\d+)?))$")
_OPS = {"<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
        "==": np.isclose}


@dataclass(frozen=True)
class Clause:
    name: str
    op: str
    number: float
    tol: float = np.nan

    def holds(self, values) -> np.ndarray:
        """1.0 / 0.0 per value, NaN where the value is NaN."""
        v = np.atleast_1d(np.asarray(values, float))
        if self.op == "within":
            dist = circular_distance(v, self.number) if self.name.endswith("_deg") \
                else np.abs(v - self.number)
            ok = dist <= self.tol
        else:
            ok = _OPS[self.op](v, self.number)
        return np.where(np.isnan(v), np.nan, ok.astype(float))

    def __str__(self):
        if self.op == "within":
            return f"{self.name} within {self.tol:g} of {self.number:g}"
        return f"{self.name} {self.op} {self.number:g}"


@dataclass(frozen=True)
class Criterion:
    primary: tuple[Clause, ...] = ()
    partly: tuple[Clause, ...] = ()
    special: str = ""  # 'untestable: ...' or 'needs: ...'


def _clauses(text):
    out = []
    for part in text.split(" and "):
        m = _CLAUSE.match(part.strip())
        if not m:
            raise ValueError(f"cannot parse criterion clause {part.strip()!r}")
        if m["op"]:
            out.append(Clause(m["name"], m["op"], float(m["num"])))
        else:
            out.append(Clause(m["name"], "within", float(m["target"]), float(m["tol"])))
    return tuple(out)


def parse_criterion(text: str) -> Criterion:
    """Parse the ``criterion`` column (grammar in the module docstring)."""
    text = text.strip()
    if text.startswith(("untestable:", "needs:")):
        return Criterion(special=text)
    main, _, partly = text.partition("; partly:")
    return Criterion(_clauses(main), _clauses(partly) if partly else ())


def parse_arguments(text) -> dict:
    """``"joint=ankle; rpm=10,50"`` -> ``{'joint': 'ankle', 'rpm': [10.0, 50.0]}``."""
    out = {}
    for item in filter(None, (s.strip() for s in str(text or "").split(";"))):
        key, _, val = item.partition("=")
        vals = [_number(v.strip()) for v in val.split(",")]
        out[key.strip()] = vals if len(vals) > 1 else vals[0]
    return out


def _number(s):
    try:
        return float(s)
    except ValueError:
        return s


# ----------------------------------------------------------------------- evaluation
def load_claims(path) -> pd.DataFrame:
    return pd.read_csv(path, dtype=str, keep_default_na=False)


def outcomes(crit: Criterion, cv: CheckValue) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Per primary clause, 1 / 0 / NaN per condition, and the conditions at the grid edge.

    A condition whose check value ``at_grid_edge`` is 1 is not judged: its outcomes are NaN.
    """
    missing = [c.name for c in crit.primary + crit.partly if cv.labels and c.name not in cv.values]
    if missing:
        raise KeyError(f"the check computes no {missing}; it computes {sorted(cv.values)}")
    edge = np.asarray(cv.values.get(EDGE, np.zeros(len(cv.labels))), float) == 1
    res = {str(c): np.where(edge, np.nan, c.holds(cv.values.get(c.name, [])))
           for c in crit.primary}
    return res, edge


def verdict(crit: Criterion, cv: CheckValue) -> tuple[str, str]:
    """Verdict and reason from the clause x condition outcomes.

    All testable outcomes hold -> reproduces; none hold -> does not (or partly if the
    ``partly`` clauses all hold); a mix -> partly; nothing testable -> cannot be tested.
    Conditions whose extremum lies at the grid edge are not judged; if no judged
    condition fails and some lie at the edge, the verdict is "at the grid edge".
    """
    if crit.special:
        return "cannot be tested here", crit.special
    res, edge = outcomes(crit, cv)
    flat = np.concatenate(list(res.values())) if res else np.array([])
    n_true, n_false = int(np.sum(flat == 1)), int(np.sum(flat == 0))
    at_edge = ("extremum at the grid edge (the linkage closes beyond the heights computed) at "
               f"{_which(cv.labels, edge)}"
               if edge.any() else "")
    if at_edge and n_false == 0:
        held = f"{n_true} clause-conditions hold where the extremum is found; " if n_true else ""
        return "at the grid edge", held + at_edge
    if n_true + n_false == 0:
        return "cannot be tested here", "; ".join(cv.untested) or "no testable condition"
    fails = [f"{name} fails at {_which(cv.labels, r == 0)}" for name, r in res.items()
             if np.any(r == 0)] + ([at_edge] if at_edge else [])
    n_nan = int(np.sum(np.isnan(flat))) - int(edge.sum()) * len(res)
    if n_false == 0 and n_nan:
        return "partly", f"{n_true} clause-conditions hold, {n_nan} cannot be computed"
    if n_false == 0:
        return "reproduces", f"all {n_true} clause-conditions hold"
    if n_true == 0:
        if crit.partly and all(np.all(c.holds(cv.values.get(c.name, [np.nan])) == 1)
                               for c in crit.partly):
            return "partly", "; ".join(fails) + f"; but {' and '.join(map(str, crit.partly))}"
        return "does not", "; ".join(fails)
    return "partly", f"{n_true} of {n_true + n_false} clause-conditions hold; " + "; ".join(fails)


def ledger_verdict(mark: str, check_verdict: str, why: str) -> tuple[str, str]:
    """The verdict of record from the ledger's ``diagnostic`` mark and the check's verdict.

    ``not diagnostic: reason`` -> "not diagnostic"; ``needs: data`` -> "cannot be tested
    here"; an empty mark leaves the check's verdict.
    """
    mark = str(mark or "").strip()
    if mark.startswith("not diagnostic:"):
        return "not diagnostic", mark.partition(":")[2].strip() + f" (the check: {check_verdict})"
    if mark.startswith("needs:"):
        return "cannot be tested here", mark + f" (the check: {check_verdict})"
    if mark:
        raise ValueError(f"diagnostic mark {mark!r}: expected '', 'not diagnostic: ...' or "
                         "'needs: ...'")
    return check_verdict, why


def _which(labels, mask):
    mask = np.asarray(mask, bool)
    if mask.all() and len(labels) > 1:
        return "all tested conditions"
    return ", ".join(lab for lab, m in zip(labels, mask, strict=True) if m)


#: Label of each model's default options in ``tables_by_model_and_reading``.
DEFAULTS_LABEL = "defaults"


def evaluate(claims: pd.DataFrame, tables_by_model_and_reading: dict,
             *, readings: dict | None = None) -> pd.DataFrame:
    """One row per claim x model x reading with value, verdict and why.

    Parameters
    ----------
    claims : DataFrame
        ``data/claims.csv`` (:func:`load_claims`).
    tables_by_model_and_reading : dict
        ``(model, options_label) -> Tables``; label :data:`DEFAULTS_LABEL` holds the
        model's default options, any other label one other reading of the options.
    readings : dict, optional
        Values tried for each unstated parameter written ``=reading`` in a claim's
        arguments, the first being the default reading. Default: saddle_pct of the
        crank-speed figures 100 (Figs 4.69-4.71), then 72, 75 and 80 %.

    Returns
    -------
    DataFrame
        Columns ``claim_id, section, check, model, reading, options, figure_saddle_pct,
        default_reading, value, thesis_value, criterion, verdict, why, check_verdict,
        n_failing, coverage, substitution``. ``check_verdict`` is the criterion's own
        verdict, before the ledger's ``diagnostic`` mark (:func:`ledger_verdict`);
        ``n_failing`` counts the clause-conditions that fail. ``default_reading`` is True
        on the one row per claim and model that uses the model's default options and the
        first value of every reading;
        ``substitution`` names the thesis saddle heights the check read at the nearest
        reachable height instead.
    """

    readings = readings or {"saddle_pct": (100.0, 72.0, 75.0, 80.0)}
    rows = []
    for _, c in claims.iterrows():
        crit = parse_criterion(c["criterion"])
        args = parse_arguments(c["arguments"])
        keys = [k for k, v in args.items() if v == "reading"]
        variants = [{}] if not keys else [{keys[0]: r} for r in readings[keys[0]]]
        for (model, label), tables in tables_by_model_and_reading.items():
            for i, var in enumerate(variants):
                reading = label + ("; " + "; ".join(f"{k}={v:g}" for k, v in var.items())
                                   if var else "; as stated")
                tables.substituted.clear()
                if crit.special:
                    cv = CheckValue(())
                else:
                    cv = CHECKS[c["check"]](tables, **{**args, **var})
                check_verdict, why = verdict(crit, cv)
                v, why = ledger_verdict(c.get("diagnostic", ""), check_verdict, why)
                fails = 0 if crit.special else int(sum(
                    np.sum(r == 0) for r in outcomes(crit, cv)[0].values()))
                rows.append({
                    "claim_id": c["id"], "section": c["section"], "check": c["check"],
                    "model": model, "reading": reading, "options": label,
                    "figure_saddle_pct": var.get("saddle_pct", np.nan),
                    "default_reading": label == DEFAULTS_LABEL and i == 0,
                    "value": format_values(cv), "thesis_value": c["thesis_value"],
                    "criterion": c["criterion"], "verdict": v, "why": why,
                    "check_verdict": check_verdict, "n_failing": fails,
                    "coverage": _coverage(crit, cv),
                    "substitution": substitution_text(tables.substituted)})
    return pd.DataFrame(rows)


def load_tables(sweeps_dir, models, *, responses: pd.DataFrame | None = None) -> dict:
    """``(model, reading) -> Tables`` from the pipeline's sweep tables.

    ``<sweeps_dir>/<model>/readings/{profiles,averages,scan}.csv`` hold every reading
    (column ``reading``); the default reading takes the tables the figures draw
    (``<model>/profiles.csv``, ``averages.csv``: thesis heights a model cannot close
    computed at the nearest reachable one) and ``<model>/saddle_scan.csv``.
    ``segments.csv`` (segment masses and inertias) is shared.
    """
    from pathlib import Path

    d = Path(sweeps_dir)
    shared = dict(friction=pd.read_csv(d / "friction.csv"), reach=pd.read_csv(d / "reach.csv"),
                  segments=pd.read_csv(d / "segments.csv"), responses=responses)
    out = {}
    for m in models:
        other = {k: pd.read_csv(d / m / "readings" / f"{k}.csv")
                 for k in ("profiles", "averages", "scan")}
        for label in other["profiles"]["reading"].unique():
            pick = {k: v[v["reading"] == label].drop(columns="reading").reset_index(drop=True)
                    for k, v in other.items()}
            if label == DEFAULTS_LABEL:
                for key, name in (("profiles", "profiles"), ("averages", "averages"),
                                  ("scan", "saddle_scan")):
                    pick[key] = pd.read_csv(d / m / f"{name}.csv")
            # copies hold one block per dtype (read_csv gives one per column): the
            # checks select thousands of row sets, each a take over every block
            out[(m, label)] = Tables(m, pick["profiles"].copy(), pick["averages"].copy(),
                                     saddle_scan=pick["scan"], **shared)
    return out


def _coverage(crit, cv):
    if crit.special:
        return "none"
    if not cv.untested:
        return "full"
    return ("partial: untested " if cv.labels else "none: ") + "; ".join(cv.untested)


def summary(results: pd.DataFrame) -> pd.DataFrame:
    """Verdict counts per model and per saddle height of the crank-speed figures, under
    each model's default options.

    Each scenario counts every claim once: the claims at stated conditions plus the
    reading-dependent claims evaluated at that saddle height. ``default_reading`` marks
    the scenario of the default reading (the first saddle height).
    """
    if "options" in results:
        results = results[results["options"] == DEFAULTS_LABEL]
    default = results.loc[results["default_reading"].astype(bool), "figure_saddle_pct"] \
        if "default_reading" in results else pd.Series(dtype=float)
    default = default.dropna()
    first = float(default.iloc[0]) if len(default) else np.nan
    out = []
    for model, g in results.groupby("model", sort=True):
        for s in sorted(g["figure_saddle_pct"].dropna().unique()):
            sel = g[g["figure_saddle_pct"].isna() | (g["figure_saddle_pct"] == s)]
            counts = sel["verdict"].value_counts()
            for v in VERDICTS:
                out.append({"model": model, "figure_saddle_pct": s,
                            "default_reading": bool(s == first), "verdict": v,
                            "n_claims": int(counts.get(v, 0))})
    return pd.DataFrame(out)


def default_verdicts(results: pd.DataFrame) -> pd.DataFrame:
    """One row per claim and model: the verdict under the model's default reading."""
    return results[results["default_reading"].astype(bool)].reset_index(drop=True)


def reading_sensitivity(results: pd.DataFrame) -> pd.DataFrame:
    """Per claim and model: the verdict under the default reading, under every other
    reading (the saddle height of the crank-speed figures, and each other reading of the
    options), and whether a testable verdict changes across them.

    ``verdicts`` lists ``reading: verdict`` pairs, the default first.
    """
    rows = []
    for (cid, model), g in results.groupby(["claim_id", "model"], sort=True):
        g = g.sort_values("default_reading", ascending=False, kind="stable")
        if len(g) == 1:
            continue  # a claim at stated conditions under one reading only
        by = dict(zip(g["reading"].str.replace("; as stated", "", regex=False),
                      g["verdict"], strict=True))
        tested = {v for v in by.values() if v != "cannot be tested here"}
        default = g[g["default_reading"].astype(bool)]["verdict"]
        rows.append({"claim_id": cid, "model": model,
                     "default_verdict": default.iloc[0] if len(default) else "",
                     "verdicts": "; ".join(f"{k}: {v}" for k, v in by.items()),
                     "n_readings": len(by), "changes": len(tested) > 1})
    return pd.DataFrame(rows)


def diagnostic_table(results: pd.DataFrame, claims: pd.DataFrame) -> pd.DataFrame:
    """Per claim: can its check come out false over every model and reading evaluated?

    Columns ``claim_id, check, diagnostic`` (the ledger's mark), ``n_evaluations``
    (model x reading rows), ``n_tested`` (rows the check could test), ``n_failing`` (rows
    with a failing clause-condition), ``n_values`` (distinct values the check returned)
    and ``finding`` in words.
    """
    marks = dict(zip(claims["id"], claims.get("diagnostic", pd.Series([""] * len(claims))),
                     strict=True))
    rows = []
    for cid, g in results.groupby("claim_id", sort=False):
        mark = str(marks.get(cid, "") or "")
        tested = g["check_verdict"] != "cannot be tested here"
        failing = int((g["n_failing"].astype(int) > 0).sum())
        n_values = g.loc[tested, "value"].fillna("").nunique()
        if g["check"].iloc[0] in SPECIAL_CHECKS:
            finding = "no check: " + g["criterion"].iloc[0]
        elif mark.startswith("not diagnostic:"):
            finding = ("contradicted: the check fails under some evaluation" if failing else
                       "not diagnostic: never fails on the grid; " + mark.partition(":")[2].strip())
        elif not tested.any():
            finding = "never testable on the grid"
        elif failing:
            finding = f"can fail: fails under {failing} of {int(tested.sum())} evaluations"
        else:
            finding = ("holds on the whole grid (no reason that it must: stays diagnostic)"
                       + ("; needs data: " + mark if mark else ""))
        rows.append({"claim_id": cid, "check": g["check"].iloc[0], "diagnostic": mark,
                     "n_evaluations": len(g), "n_tested": int(tested.sum()),
                     "n_failing": failing, "n_values": int(n_values), "finding": finding})
    return pd.DataFrame(rows)


def check_marks(table: pd.DataFrame) -> None:
    """Raise if a claim the ledger marks not diagnostic fails under some evaluation."""
    bad = table.loc[table["finding"].str.startswith("contradicted"), "claim_id"].tolist()
    if bad:
        raise ValueError(f"claims marked not diagnostic in data/claims.csv fail on the grid: "
                         f"{bad}; the mark is wrong")
