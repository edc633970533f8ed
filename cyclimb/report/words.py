"""Pipeline values in words, for the report's prose and claim rows.

The option and reading names come from `cyclimb.report.labels` (one place for every page
and control); this module turns the claim checks' measured values (the measures of
``results/claims/claims_results.csv`` column ``value``, as
`cyclimb.evidence.claim_values.parse_values` reads them) into a short phrase ("ratio
0.012 to 2 % over 5 conditions") and a detail list, with each measure named in words and
its unit written out.
"""

from __future__ import annotations

import re

from cyclimb.evidence.claim_values import parse_values

from . import labels

#: Measures of the claim checks whose words are not their name with the unit removed.
MEASURE_WORDS = {
    "n_crossings": "crossings",
    "n_shared": "shared crossings",
    "max_miss_deg": "largest miss",
    "rel_change_pct": "relative change",
    "abs_rel_change_pct": "size of the relative change",
    "max_rel_change_pct": "largest relative change",
    "min_rel_change_pct": "smallest relative change",
    "min_correlation": "lowest correlation",
    "nonlinearity_pct": "departure from a straight line",
    "spread_pct": "spread",
    "harmonic": "dominant harmonic",
    "angle_deg": "angle",
    "cadence_rpm": "crank speed",
    "saddle_pct": "saddle height",
    "max_deg": "largest angle",
    "min_deg": "smallest angle",
    "min_pct": "least",
    "start_pct": "start",
    "min_slope": "least slope",
    "change_lowering_pct": "change on lowering the saddle",
    "min_reachable_pct": "lowest reachable height",
    "excess_pct": "excess",
}
UNITS = {"pct": "%", "deg": "deg", "rpm": "rpm", "Nm": "N m", "N": "N", "s": "s"}


def measure_words(name: str) -> tuple[str, str]:
    """A measure name in words and its unit: ``"ratio_pct"`` -> ``("ratio", "%")``."""
    head, _, tail = name.rpartition("_")
    unit = UNITS.get(tail, "") if head else ""
    if name in MEASURE_WORDS:
        return MEASURE_WORDS[name], unit
    base = head if unit else name
    words = base.replace("_", " ")
    words = re.sub(r"^n ", "number of ", words)
    words = re.sub(r"^min ", "least ", words)
    words = re.sub(r"^max ", "largest ", words)
    words = re.sub(r"\babs rel\b", "size of relative", words)
    words = re.sub(r"\brel\b", "relative", words)
    return words, unit


def _number(text: str) -> float | None:
    try:
        x = float(text)
    except ValueError:
        return None
    return None if x != x else x  # NaN: not computed


def _fmt(x: float) -> str:
    return format(x, ".3g")


def _word_value(v: str) -> str:
    return {"True": "yes", "False": "no", "nan": "not computed"}.get(v, v)


def short_value(value: str, *, measures: int = 2) -> str:
    """The model's value in one phrase: each of the first ``measures`` measures in words
    with its value, or its range over the conditions tested."""
    parts = []
    for m in parse_values(value)[:measures]:
        words, unit = measure_words(m.name) if m.name else ("", "")
        unit = f" {unit}" if unit else ""
        vals = list(m.values)
        nums = [_number(v) for v in vals]
        n_cond = sum(m.n_conditions)
        if vals and all(x is not None for x in nums):
            lo, hi = min(nums), max(nums)
            shown = _fmt(lo) + unit if lo == hi else f"{_fmt(lo)} to {_fmt(hi)}{unit}"
            same = lo == hi
        else:
            distinct = list(dict.fromkeys(_word_value(v) for v in vals))
            shown, same = ", ".join(distinct), len(distinct) == 1
        over = "" if n_cond < 2 else f" at all {n_cond} conditions" if same else \
            f" over {n_cond} conditions"
        parts.append(f"{words} {shown}{over}".strip())
    return "; ".join(parts)


def detail_lines(value: str) -> list[str]:
    """Every measure of ``value`` in words, one line each, with each condition."""
    out = []
    for m in parse_values(value):
        words, unit = measure_words(m.name) if m.name else ("value", "")
        unit = f" {unit}" if unit else ""
        vals = ", ".join(f"{_word_value(v)}{unit if _number(v) is not None else ''}"
                         + (f" ({c})" if c else "") for v, c in zip(m.values, m.conditions,
                                                                    strict=True))
        out.append(f"{words[:1].upper()}{words[1:]}: {vals}")
    return out


def reading_words(reading: str) -> str:
    """A reading label in words (`cyclimb.model.labels.reading_words`)."""
    return labels.reading_words(reading)
