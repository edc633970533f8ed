"""The one-page summary of ``cyclimb fit``: saddle heights in millimetres per model.

Drawn from the result dictionary of :func:`cyclimb.studies.fit.analyse` (no model call),
under the compendium style (``cyclimb.figures.paper``) and checked by
:func:`cyclimb.figures.style.figure_problems` before it is written.
"""

from __future__ import annotations

from pathlib import Path

from cyclimb import io

from .style import (
    FULL_WIDTH_IN,
    FigureStyleError,
    figure_problems,
    legend_outside,
    savefig_kwargs,
)

#: Colour of each kind of row (the style's colour cycle).
_COLOURS = {"reach": "0.8", "thesis": "C0", "flexion": "C2"}
_RULE_STYLES = {"inseam_lemond1987": ("C3", "D", "LeMond, 0.883 x inseam"),
                "inseam_hamley_thomas1967": ("C3", "s", "Hamley & Thomas, 1.09 x inseam")}


def _rows(result):
    """(label, kind, [(lo_mm, hi_mm), ...]) per bar, each model's default reading."""
    rows = []
    for m in result["summary"]["models"]:
        name = f"{m['model']} model"
        rows.append((f"{name}: leg reaches the pedal", "reach",
                     [tuple(iv) for iv in m["reachable_mm"]]))
        seen = set()
        for t in m["thesis"]:
            key = tuple(t["saddle_pct"])
            if key in seen or None in t["saddle_mm"]:
                continue
            seen.add(key)
            uses = " and ".join(x["use"] for x in m["thesis"] if tuple(x["saddle_pct"]) == key)
            lo, hi = key
            rows.append((f"{name}: thesis {uses}, {lo:g}-{hi:g} %", "thesis",
                         [tuple(t["saddle_mm"])]))
        for k in m["knee_flexion"]:
            if k["saddle_mm"] is None:
                continue
            lo, hi = k["knee_flexion_deg"]
            rows.append((f"{name}: knee flexion {lo:g}-{hi:g} deg", "flexion",
                         [tuple(k["saddle_mm"])]))
    return rows


def draw_fit_summary(result):
    """Figure of a ``cyclimb fit`` result: one bar per range, inseam rules as lines."""
    import matplotlib.pyplot as plt

    rows = _rows(result)
    n_inseam = sum(r["bb_to_saddle_mm"] is not None
                   for r in result["summary"]["inseam_rules"])
    with plt.style.context("cyclimb.figures.paper"):
        fig, ax = plt.subplots(figsize=(FULL_WIDTH_IN * 0.62, 0.28 * (len(rows) + n_inseam) + 1.2))
        labelled = set()
        for y, (_, kind, spans) in enumerate(rows):
            for lo, hi in spans:
                legend = {"reach": "the leg reaches the pedal all round",
                          "thesis": "thesis recommendation", "flexion": "knee-flexion rule"}
                ax.barh(y, hi - lo, left=lo, height=0.6, color=_COLOURS[kind],
                        edgecolor="0.3", linewidth=0.5,
                        label=None if kind in labelled else legend[kind])
                labelled.add(kind)
        # The inseam rules: one row each (their values are often a few mm apart).
        for rule in result["summary"]["inseam_rules"]:
            if rule["bb_to_saddle_mm"] is None or rule["rule_id"] not in _RULE_STYLES:
                continue
            colour, marker, name = _RULE_STYLES[rule["rule_id"]]
            rows.append((f"{name}: {rule['bb_to_saddle_mm']:.0f} mm", "inseam", []))
            ax.plot([rule["bb_to_saddle_mm"]], [len(rows) - 1], marker=marker, color=colour,
                    markersize=7, linestyle="none",
                    label=None if "inseam" in labelled else "inseam rule")
            labelled.add("inseam")
        spans = [v for _, _, sp in rows for iv in sp for v in iv]
        spans += [r["bb_to_saddle_mm"] for r in result["summary"]["inseam_rules"]
                  if r["bb_to_saddle_mm"] is not None]
        ax.set_xlim(100 * (min(spans) // 100), 100 * (max(spans) // 100 + 1))
        ax.set_yticks(range(len(rows)), [r[0] for r in rows])
        ax.invert_yaxis()
        ax.set_ylim(len(rows) - 0.4, -0.6)
        ax.set_xlabel("Bottom-bracket centre to saddle top along the seat tube [mm]")
        ax.grid(axis="x")
        r = result["rider"]
        ax.set_title(f"Rider {r['height_m']:g} m, {r['mass_kg']:g} kg: each model's default "
                     "reading", loc="left")
        legend_outside(ax)
    return fig


def write_fit_summary(result, path):
    """Write :func:`draw_fit_summary` as a PNG at ``path`` (write-then-rename)."""
    import matplotlib.pyplot as plt

    path = Path(path)
    fig = draw_fit_summary(result)
    try:
        problems = figure_problems(fig)
        if problems:
            raise FigureStyleError("; ".join(dict.fromkeys(problems)))
        with plt.style.context("cyclimb.figures.paper"), io.atomic_path(path) as tmp:
            fig.savefig(tmp, **savefig_kwargs("png"))
    finally:
        plt.close(fig)
    return path
