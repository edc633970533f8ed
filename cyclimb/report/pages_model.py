"""The model page: what the model is, the equations the results rest on (as printed, set
as mathematics), a labelled diagram of the linkage, and the errata ledger.

Equations come from ``data/thesis_equations.csv`` (extracted verbatim from the thesis by
``cyclimb.app.extract_quotes``), each with the errata that concern it
(``data/equations.csv``); errata text is written with the thesis's symbols
(`cyclimb.report.maths.symbols`).
"""

from __future__ import annotations

from . import labels
from .blocks import (
    Context,
    heading,
    image_figure,
    math_span,
    page,
    para,
    ref,
    table,
)
from .maths import symbols, to_typst

#: What each equation of the derivation summary does (thesis section 3.1).
ROLE = {
    "3.1": "horizontal component of the pedal force F_R at crank angle q1",
    "3.2": "vertical component",
    "3.15": "the pedal force that propels the bicycle and rider against acceleration and "
            "rolling friction",
    "3.17a": "loop closure of the five-bar linkage, horizontal",
    "3.17b": "loop closure, vertical: crank, foot, shank and thigh reach the hip",
    "3.29": "the thigh angle from the loop closure (A, B, C of eqs 3.26-3.28)",
    "3.72": "foot angle from the crank angle (the foot constraint of eq. 3.71)",
    "3.94": "vertical force at the ankle (free body of the foot, Fig 3.9)",
    "3.103": "ankle moment",
    "3.106": "knee moment (shank free body)",
    "3.110": "hip moment (thigh free body)",
    "3.117": "the saddle height the results are scaled by",
}


def equation_blocks(ctx: Context) -> list[dict]:
    eqs = ctx.csv("data/thesis_equations.csv", dtype=str)
    if eqs is None:
        return [ctx.missing_block("Thesis equations", "data/thesis_equations.csv")]
    ledger = ctx.csv("data/equations.csv", dtype=str)
    errata = {}
    if ledger is not None:
        ledger = ledger.fillna("")
        errata = dict(zip(ledger["equation"], ledger["errata_ids"], strict=True))
    blocks = []
    for row in eqs.itertuples():
        ids = errata.get(row.equation) or errata.get(row.equation.rstrip("ab"), "")
        role = f"Eq. ({row.equation}): {symbols(ROLE.get(row.equation, ''))}."
        blocks.append(para(role, " Errata: ", ref("sec-errata", ids.replace(";", ", ")), ".")
                      if ids else para(role, " No erratum."))
        blocks.append({"kind": "math", "equation": row.equation, "latex": row.latex,
                       "typst": to_typst(row.latex),
                       "label": "eq-" + row.equation.replace(".", "-")})
    return blocks


def errata_tables(ctx: Context) -> list[dict]:
    errata = ctx.csv("data/errata.csv", dtype=str)
    if errata is None:
        return [ctx.missing_block("Errata ledger", "data/errata.csv")]
    errata = errata.fillna("")
    cols = ["id", "equations", "printed", "problem", "consistent_model", "printed_model"]
    errata = errata[cols].map(symbols)
    errata.columns = ["erratum", "equations", "as printed", "problem", "consistent model",
                      "printed model"]
    groups = [("Chapter 3 equations", errata["erratum"].str.match(r"E-3\.")),
              ("Other errata of the model and figures",
               ~errata["erratum"].str.match(r"E-3\.") & ~errata["erratum"].str.startswith("SUBJ")),
              ("Subject tables (3.1-3.6)", errata["erratum"].str.startswith("SUBJ"))]
    out = []
    for k, (title, mask) in enumerate(groups):
        sub = errata[mask]
        if sub.empty:
            continue
        out.append(table(ctx, sub, f"Errata: {title.lower()}", label=f"tab-errata-{k}",
                         source="data/errata.csv", widths=[0.9, 1.1, 2, 3, 1.8, 1.5],
                         max_rows=40))
    return out


def reach_table(ctx: Context) -> dict:
    reach = ctx.csv("results/sweeps/reach.csv", dtype=str)
    if reach is None:
        return ctx.missing_block("Reachable saddle heights", "results/sweeps/reach.csv")
    reach = reach.fillna("")
    cols = [c for c in ("model", "saddle_definition", "foot_reference", "knee_branch",
                        "quadratic_constant", "is_default", "reachable") if c in reach]
    t = reach[cols].copy()
    for c in cols:
        if c in labels.VALUE_WORDS:
            t[c] = [labels.short_words(c, v) if v else "\u2014" for v in t[c]]
    t.columns = [labels.OPTION_WORDS.get(c, c).capitalize() if c in labels.OPTION_WORDS else
                 {"is_default": "Other options at their defaults",
                  "reachable": "Reachable"}.get(c, c.capitalize()) for c in cols]
    return table(ctx, t, "Reachable saddle heights [% of lower-limb length]", label="tab-reach",
                 source="results/sweeps/reach.csv")


def default_rule_tables(ctx: Context) -> list[dict]:
    out = []
    for rel, title, label in (("results/sweeps/default_rule.csv", "The rule",
                               "tab-default-rule"),
                              ("results/sweeps/defaults.csv", "Each model's defaults and why",
                               "tab-defaults")):
        df = ctx.csv(rel, dtype=str)
        if df is not None:
            df = df.fillna("")
            if {"option", "value"} <= set(df.columns):
                df["value"] = [labels.short_words(o, v) if o in labels.VALUE_WORDS
                               and v in labels.VALUE_WORDS[o] else v
                               for o, v in zip(df["option"], df["value"], strict=True)]
                df["option"] = [labels.OPTION_WORDS.get(o, o) for o in df["option"]]
            for c in df.columns:  # the rule by its name on this page, the thesis by section
                df[c] = df[c].str.replace("DEFAULT_RULE step", "rule step", regex=False) \
                    .str.replace(r"\s*\(thesis\.md line \d+\)", "", regex=True)
            df.columns = [str(c).capitalize() for c in df.columns]
        out.append(table(ctx, df, title, label=label, source=rel))
    return out


def model_page(ctx: Context) -> dict:
    eqs = ctx.csv("data/equations.csv", dtype=str)
    errata = ctx.csv("data/errata.csv", dtype=str)
    counts = ""
    if eqs is not None and errata is not None:
        status = eqs["status"].astype(str).str.split(":").str[0].value_counts()
        counts = (f" The errata ledger lists {len(errata)} errata; of the {len(eqs)} equations "
                  "of chapter 3 and the appendix, " + ", ".join(
                      f"{n} are '{s}'" for s, n in status.items()) + " (full ledger: "
                  "data/equations.csv).")
    blocks = [
        para("The thesis models the rider's foot, shank and thigh and the crank as a planar "
             "five-bar linkage (after Hull & Jorge 1985): the crank angle ", math_span("q_1"),
             " and the foot constraint fix the foot angle ", math_span("q_2"), "; closing the "
             "loop to the hip gives the shank and thigh angles ", math_span(r"\theta_1"), ", ",
             math_span(r"\theta_2"), "; inverse dynamics, foot to thigh, gives the ankle, "
             "knee and hip moments ", math_span("M_a, M_k, M_h"), ". The compendium "
             "implements it twice: the printed model evaluates the equations as printed; the "
             "consistent model re-derives them from the same linkage and assumptions and "
             "resolves each erratum." + counts),
        {**image_figure("fig-linkage-diagram", "The linkage of section 3.1", symbols(
                     "The five-bar linkage (Fig 3.4) at a crank angle of 60 deg, Table 4.1 "
                     "rider, 75 % saddle height, consistent model: crank l_c from the crank "
                     "axis O to the pedal P, foot l_f to the ankle A, shank l_s to the knee "
                     "K, thigh l_t to the hip H at (l_x, l_y). Angles: q1 of the crank from "
                     "the vertical; q2 of the foot; theta1 and theta2 of shank and thigh from "
                     "the horizontal."),
                     ctx.image("figures/report/linkage_diagram.png"), model="consistent model",
                     missing="figures/report/linkage_diagram.png"), "width": "60%"},
        heading("Derivation summary", "sec-derivation"),
        para("The equations the results rest on, as printed in the thesis, in the order of "
             "the derivation; the errata against each are in the ", ref("sec-errata",
                                                                        "errata ledger"),
             "."),
        *equation_blocks(ctx),
        heading("Errata", "sec-errata"),
        para("Each erratum: the equation, what is printed, what is wrong, and what each "
             "model does about it."),
        *errata_tables(ctx),
        heading("Reachable saddle heights", "sec-reach"),
        para("A saddle height outside a range means the linkage cannot close at every crank "
             "angle, so no moment exists there. One row per model and reading of the open "
             "geometric choices (saddle-height definition, foot-angle reference, knee "
             "branch, and for the printed model the constant of eq. 3.44)."),
        reach_table(ctx),
        heading("How each model's default reading is chosen", "sec-default-rule"),
        para("Where the thesis can be read more than one way, each model takes the reading "
             "that this rule picks; every other reading stays an option, and the claims are "
             "repeated under each (results/claims/reading_sensitivity.csv)."),
        *default_rule_tables(ctx),
    ]
    return page("model", "The model and its errata", blocks)

