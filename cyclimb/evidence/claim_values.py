"""The text forms of a claim check's values in ``results/claims/claims_results.csv``,
written and read back in one place.

Column ``value``: each measure a check returns, with its value per tested condition
(:func:`format_values`, read back by :func:`parse_values` as `Measure` records);
``"ratio_pct=0.01187 (ankle 10 rpm, 0 m/s^2, 100 %), 0.2968 (...); spread_pct=2 (all 5)"``.
Column ``substitution``: the thesis saddle heights a check read at the nearest reachable
height instead (:func:`substitution_text`, read back by :func:`substitution_pairs`);
``"saddle 100 % computed at 99.4 % (nearest reachable height, E-REACH)"``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

#: Condition text of a value shared by every tested condition: ``"all 5"``.
_ALL = re.compile(r"all (\d+)")
_MEASURE = re.compile(r"(?:^|;\s*)([A-Za-z_][A-Za-z_0-9]*)=")
_ITEM = re.compile(r"([^,()]+?)\s*(?:\(([^()]*)\))?\s*(?:,|$)")
_PAIR = re.compile(r"([\d.]+) % computed at ([\d.]+) %")


@dataclass(frozen=True)
class Measure:
    """One measure of a check's value: its name (``"ratio_pct"``; empty for text that is
    not ``name=...``) and, per tested condition, the value as written (4 significant
    digits) and the condition's label; ``n_conditions`` counts the conditions each
    value stands for (a value shared by every condition is written once)."""

    name: str
    values: tuple[str, ...]
    conditions: tuple[str, ...]
    n_conditions: tuple[int, ...]


def format_values(cv, digits=4) -> str:
    """``name=v (label), ...``; a value shared by every condition is written once.

    ``cv`` is a `cyclimb.evidence.claim_tables.CheckValue`.
    """
    parts = []
    for name, v in cv.values.items():
        v = np.atleast_1d(np.asarray(v, float))
        txt = [f"{x:.{digits}g}" for x in v]
        if len(set(txt)) == 1 and len(txt) > 1:
            parts.append(f"{name}={txt[0]} (all {len(txt)})")
        else:
            pairs = zip(txt, cv.labels, strict=True)
            parts.append(f"{name}=" + ", ".join(f"{t} ({lab})" for t, lab in pairs))
    return "; ".join(parts)


def parse_values(value: str) -> list[Measure]:
    """The measures of a ``value`` written by :func:`format_values`.

    ``"a_pct=1 (x), 2 (y); b=3 (all 5)"`` -> ``[Measure("a_pct", ("1", "2"), ("x", "y"),
    (1, 1)), Measure("b", ("3",), ("all 5",), (5,))]``. Text that is not ``name=...`` is
    one unnamed measure.
    """
    text = str(value or "").strip()
    if not text:
        return []
    starts = list(_MEASURE.finditer(text))
    if not starts or starts[0].start() != 0:
        return [Measure("", (text,), ("",), (1,))]
    out = []
    for k, m in enumerate(starts):
        end = starts[k + 1].start() if k + 1 < len(starts) else len(text)
        body = text[m.end():end].strip().rstrip(";").strip()
        items = [(v.strip(), cond.strip()) for v, cond in _ITEM.findall(body)
                 if v.strip() or cond.strip()]
        out.append(Measure(
            m.group(1), tuple(v for v, _ in items), tuple(c for _, c in items),
            tuple(int(a.group(1)) if (a := _ALL.fullmatch(c)) else 1 for _, c in items)))
    return out


def substitution_text(pairs) -> str:
    """``saddle 100 % computed at 99.4 % (nearest reachable height, E-REACH)`` or ``""``.

    ``pairs``: (thesis height, height computed) [%] pairs.
    """
    if not pairs:
        return ""
    return ("saddle " + ", ".join(f"{t:g} % computed at {c:g} %" for t, c in sorted(pairs))
            + " (nearest reachable height, E-REACH)")


def substitution_pairs(text: str) -> list[tuple[float, float]]:
    """The (thesis height, height computed) [%] pairs of a :func:`substitution_text`,
    in its order; empty for ``""``."""
    return [(float(t), float(c)) for t, c in _PAIR.findall(str(text or ""))]
