"""The first page: does the thesis reproduce? A verdict in sentences, the headline figure,
the verdict counts, the headline findings with links to their evidence, and a glossary.

Every number is read from a table: the claims (via `cyclimb.report.verdicts`), the
reachable saddle heights (``results/sweeps/reach.csv``), the errata ledger's power-balance
row (``data/errata.csv`` E-BAL), the headline figure's conditions and the subject
statistics' limitations. A finding whose table is missing is left out and listed as not
built.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from . import labels
from . import verdicts as vd
from .blocks import (
    Context,
    bullets,
    config_source_names,
    heading,
    image_figure,
    page,
    para,
    ref,
    table,
)
from .pages_validation import published_counts

#: Claims behind the headline findings (ids of ``data/claims.csv``).
OPTIMUM_CLAIMS = ("C4.5-02", "C4.5-03", "C4.5-06")  # knee at 50 rpm, hip at 64, optimum
SADDLE_CLAIMS = ("C4.7-10", "C4.7-11")  # knee least at 72 %, greatest at 95 %


def _verdicts_of(claims: pd.DataFrame, ids, models) -> dict[str, dict[str, str]]:
    rows = claims.set_index("id")
    return {i: {m: rows.loc[i, f"{m}_verdict"] for m in models} for i in ids if i in rows.index}


def _either(verdicts: dict[str, dict[str, str]], models) -> str:
    """How the claims fare: 'do not reproduce under either model', 'reproduce under both
    models', else 'get different verdicts under the two models'."""
    per = {m: set(v[m] for v in verdicts.values()) for m in models}
    if all(p == {"does not"} for p in per.values()):
        return "do not reproduce under either model"
    if all(p == {"reproduces"} for p in per.values()):
        return "reproduce under both models"
    return "get different verdicts under the two models"


def _verdict_list(verdicts, claims, models) -> str:
    """``C4.7-10, “knee least at 72 %”: printed model partly, consistent model
    reproduces. C4.7-11, ...``"""
    text = claims.set_index("id")["claim"]
    return " ".join(f"{i}, \u201c{text[i]}\u201d: "
                    + ", ".join(f"{m} model {v[m]}" for m in models) + "."
                    for i, v in verdicts.items())


def _range(text: str) -> tuple[float, float] | None:
    m = re.search(r"([\d.]+)-([\d.]+) %", str(text))
    return (float(m.group(1)), float(m.group(2))) if m else None


def reach_finding(ctx: Context) -> list | None:
    """Which saddle heights each model's linkage closes at: its default reading in a
    sentence (``model_default``), the other saddle-height definitions (rows
    ``is_default``: each definition with the other options at their defaults) after it."""
    reach = ctx.csv("results/sweeps/reach.csv")
    if reach is None:
        return None
    swept = [float(p) for p in (ctx.config.get("sweep") or {}).get("saddle_pct") or []]
    rows = reach[reach["is_default"].astype(str) == "True"].copy()
    rows["first"] = (rows["model_default"].astype(str) != "True") if "model_default" in rows \
        else False
    sentences = []
    for model, g in rows.groupby("model", sort=False):
        g = g.sort_values("first", kind="stable")
        lead, *rest = list(g.itertuples())
        ivs = [tuple(map(float, m))
               for m in re.findall(r"([\d.]+)-([\d.]+) %", str(lead.reachable))]
        out = [p for p in swept if not any(lo <= p <= hi for lo, hi in ivs)]
        rng = _range(lead.reachable)
        span = f"from {rng[0]:g} % to {rng[1]:g} %" if rng else str(lead.reachable)
        text = (f"Read as the {labels.value_words('saddle_definition', lead.saddle_definition)}"
                + (" (its default reading)" if "model_default" in rows else "")
                + f", the {model} model closes the linkage of Table 4.1 {span} of the "
                "lower-limb length"
                + (f", so the thesis's {', '.join(f'{p:g}' for p in out)} % cannot be reached"
                   if out else ", every height the thesis sweeps") + ".")
        others = [f"{_range(r.reachable)[1]:g} % as the "
                  f"{labels.short_words('saddle_definition', r.saddle_definition)}"
                  for r in rest if _range(r.reachable)]
        if others:
            text += " It closes up to " + " or ".join(others) + "."
        sentences.append(text)
    return ["Saddle heights. " + " ".join(sentences) + " ",
            ref("sec-reach", "Reachable heights.")]


def optimum_finding(ctx: Context, claims, models) -> list | None:
    v = _verdicts_of(claims, OPTIMUM_CLAIMS, models)
    if not v:
        return None
    spans = [f"Optimum crank speed (section 4.5, Fig 4.36). The claimed crossings of the "
             f"ankle by the knee and the hip ({', '.join(v)}) {_either(v, models)}. "]
    cond = ctx.csv("results/report/headline_conditions.csv")
    words = vd.saddle_text(ctx, models)
    if cond is not None:
        above = []
        for row in cond.drop_duplicates("model").itertuples():
            avg = ctx.csv(f"results/sweeps/{row.model}/averages.csv")
            if avg is None:
                continue
            sel = avg[np.isclose(avg["saddle_pct"], row.saddle_pct)
                      & np.isclose(avg["accel_m_s2"], row.accel_m_s2)
                      & np.isclose(avg["friction_coeff"], 0.0)]
            if sel.empty:
                continue
            lo, hi = sel["cadence_rpm"].min(), sel["cadence_rpm"].max()
            joints = [j for j in ("knee", "hip")
                      if (sel[f"{j}_mean_abs_Nm"] > sel["ankle_mean_abs_Nm"]).all()]
            if joints:
                above.append(f"under the {row.model} model (saddle height "
                             f"{words.get(row.model, f'{row.saddle_pct:g} %')}) the "
                             + " and the ".join(joints) + " lie above the ankle at every "
                             f"speed from {lo:g} to {hi:g} rpm")
        if above:
            spans.append("In the sweep tables, " + "; ".join(above) + ". ")
    spans += [ref("fig-headline", "Headline figure."), " ",
              ref("explorer", "Explore any condition.")]
    return spans


def saddle_finding(claims, models) -> list | None:
    v = _verdicts_of(claims, SADDLE_CLAIMS, models)
    if not v:
        return None
    return [f"Saddle-height recommendations (section 4.7, conclusions 5.3). The knee optima "
            f"{_either(v, models)}. {_verdict_list(v, claims, models)} ",
            ref("figures-saddle", "Saddle-height figures.")]


def balance_finding(ctx: Context) -> list | None:
    """The power-balance erratum (E-BAL) in two sentences: the printed moments' residual
    and the consistent model's, read from the ledger's text (all of it where the numbers
    cannot be found there)."""
    errata = ctx.csv("data/errata.csv", dtype=str)
    if errata is None or "E-BAL" not in set(errata["id"]):
        return None
    row = errata.set_index("id").loc["E-BAL"]
    problem = str(row["problem"])
    printed = re.search(r"residual of ([\d.]+) times the peak pedal power", problem)
    consistent = re.search(r"consistent model's residual is ([\d.eE+-]+)", problem)
    detail = (f" Their residual is {printed.group(1)} times the peak pedal power; the "
              f"consistent model's is {consistent.group(1)}, the error of the finite "
              "differences. " if printed and consistent
              else f" {problem[:1].upper()}{problem[1:]} ")
    return [f"Power balance. The printed moments (eqs {row['equations']}) fail the power "
            "balance of the linkage they describe." + detail,
            ref("sec-errata", "Errata ledger, E-BAL.")]


def subjects_finding(ctx: Context) -> list | None:
    text = ctx.text("results/stats/limitations.txt")
    if not text:
        return None
    m = re.search(r"This can support: (.*?)\. It cannot support", text, re.S)
    if not m:
        return None
    return [f"Subject ratings (Tables 3.1-3.6). They can support {m.group(1).strip()}, and "
            "little else: ten subjects, on a rating scale the thesis never defines. ",
            ref("statistics", "Statistics.")]


def published_finding(ctx: Context) -> list | None:
    """The validation headline: primary comparisons only, analogues apart."""
    counts = published_counts(ctx)
    return None if counts is None else [f"Published values: {counts} ",
                                        ref("sec-published-values", "Validation.")]


def headline_figure(ctx: Context) -> dict:
    cond = ctx.csv("results/report/headline_conditions.csv")
    where = ""
    if cond is not None:
        firsts = cond.drop_duplicates("model")
        words = vd.saddle_text(ctx, list(firsts["model"]))
        where = "; ".join(f"the {r.model} model at saddle height {words[r.model]}"
                          for r in firsts.itertuples())
        claimed = ", ".join(f"{r.joint} at {r.claimed_rpm:g} rpm"
                            for r in cond.drop_duplicates("joint").itertuples())
        where = (f", at {cond['accel_m_s2'].iloc[0]:g} m/s^2: {where}. Dotted lines: where "
                 f"section 4.5 says each joint crosses the ankle ({claimed}).")
    return image_figure(
        "fig-headline", "Headline: Fig 4.36 under both models",
        "Average absolute joint moment over one revolution against crank speed" + where
        + " Where the knee or hip line never meets the ankle line, the claimed optimum "
        "does not exist in that model.",
        ctx.image("figures/report/headline_fig4_36.png"), model="both models",
        missing="figures/report/headline_fig4_36.png")


#: The section 4.4 claim that orders the joints at every crank speed (hip > knee > ankle).
ORDERING_CLAIM = "C4.4-01"
#: Monte Carlo claims of the headline (cyclimb.studies.uncertainty.CLAIMS): joint -> name.
CROSSING_CLAIMS = {"knee": "knee_crosses_ankle_near_claim", "hip": "hip_crosses_ankle_near_claim"}


def headline_evidence(ctx: Context, claims, models) -> list[dict]:
    """The evidence next to the headline figure: the Monte Carlo probability of each
    claimed crossing with its exact interval, and section 4.4's ordering, which already
    excludes section 4.5's crossings."""
    parts = []
    cond = ctx.csv("results/report/headline_conditions.csv")
    claimed = ({r.joint: r.claimed_rpm for r in cond.drop_duplicates("joint").itertuples()}
               if cond is not None else {})
    for model in models or ["consistent", "printed"]:
        t = ctx.csv(f"results/uncertainty/{model}/claims.csv")
        if t is None:
            continue
        t = t.set_index("claim")
        texts = []
        for joint, name in CROSSING_CLAIMS.items():
            if name not in t.index:
                continue
            r = t.loc[name]
            at = f" at {claimed[joint]:g} rpm" if joint in claimed else ""
            texts.append(f"the {joint} crossing{at} in {int(r.n_holds)} of {int(r.n_defined)} "
                         f"samples (probability {r.probability:.3g}, 95 % interval "
                         f"{r.ci_low:.3g}-{r.ci_high:.3g})")
        if texts:
            parts.append(f"{model} model: " + "; ".join(texts))
    blocks = []
    if parts:
        blocks.append(para(
            "How sure is the missing crossing? Over the Monte Carlo samples of every unstated "
            "input (rider size, segment fractions, friction, hip offset, pedal force and the "
            "open readings), the claimed crossing within the claims' tolerance appears for "
            + "; ".join(parts) + ". The intervals are exact (Clopper-Pearson). ",
            ref("uncertainty", "Uncertainty.")))
    if claims is not None and ORDERING_CLAIM in set(claims["id"]):
        v = _verdicts_of(claims, (ORDERING_CLAIM,), models)[ORDERING_CLAIM]
        blocks.append(para(
            f"The thesis contradicts itself here. Section 4.4 states that the hip moment is "
            f"the highest of the three, followed by the knee, at every crank speed of its "
            f"figures ({ORDERING_CLAIM}: " + ", ".join(f"{m} model {v[m]}" for m in models)
            + "). If the knee and hip averages stay above the ankle's at every speed, neither "
            "can cross it, so section 4.4 already rules out the crossings section 4.5 reads "
            "off Fig 4.36. ", ref("claims", "Every claim, by section.")))
    return blocks


def summary_page(ctx: Context) -> dict:
    """The first page. Its "not built" list is added by `cyclimb.report.build`."""
    blocks: list[dict] = []
    got = vd.claim_table(ctx)
    if got is None:
        blocks.append(para("The claims ledger is not built yet, so no verdict can be given."))
        blocks.append(ctx.missing_block("Claims ledger", "data/claims.csv"))
        claims, models = None, []
    else:
        claims, models = got
        n = len(claims)
        c = vd.counts(claims, models).set_index("verdict")
        rep = {m: int(c.loc["reproduces", m]) if "reproduces" in c.index else 0 for m in models}
        bad = {m: int(c.loc["does not", m]) if "does not" in c.index else 0 for m in models}
        best = max(rep.values()) if rep else 0
        bottom = ("The thesis does not reproduce as a whole: fewer than half of its "
                  f"{n} claims hold under either model" if best < n / 2 else
                  f"Most of the thesis's {n} claims reproduce under at least one model")
        blocks.append(para(
            bottom + " (" + ", ".join(f"{rep[m]} under the {m} model" for m in models)
            + "; " + " and ".join(f"{bad[m]}" for m in models) + " are contradicted). The "
            "printed model is the thesis's equations as printed; the consistent model "
            "re-derives the same linkage without the errata. The findings below, each "
            "linked to its evidence, say why."))
    findings = [f for f in (
        balance_finding(ctx), reach_finding(ctx),
        optimum_finding(ctx, claims, models) if claims is not None else None,
        saddle_finding(claims, models) if claims is not None else None,
        published_finding(ctx), subjects_finding(ctx)) if f]
    blocks.append(headline_figure(ctx))  # on the first screen, under the verdict
    blocks += headline_evidence(ctx, claims, models)
    if findings:
        blocks.append(heading("Headline findings", "sec-findings"))
        blocks.append(bullets(findings))
    if claims is not None:
        saddle = vd.saddle_text(ctx, models)
        blocks.append(heading("Verdicts per model", "sec-summary-claims"))
        blocks.append(para(
            "Claims per verdict under each model's default reading, where the thesis "
            "states no saddle height: "
            + "; ".join(f"{m} model at {saddle[m]}" for m in models) + ". Claims that are "
            "not diagnostic or cannot be tested here are counted apart: they are no test of "
            "the model. ",
            ref("claims", "Every claim, by section.")))
        counts = vd.counts(claims, models).rename(columns=str.capitalize)
        blocks.append(table(ctx, counts, "Claims per verdict", label="tab-claim-counts",
                            source="results/claims/verdicts.csv",
                            widths=[2, *[1] * len(models), 1]))
    names = config_source_names(ctx.config_files)
    blocks.append(para(
        ("Built with " + ", then ".join(names) + ". " if names else
         "Built without a configuration file. "),
        ref("colophon", "The colophon shows the configuration, commit and versions.")))
    blocks.append(heading("Glossary", "sec-glossary"))
    blocks.append(para("What the verdicts mean (criteria: data/claims_README.md):"))
    blocks.append(bullets([f"{word}: {meaning}" for word, meaning in vd.GLOSSARY.items()]))
    return page("index", "Does the thesis reproduce?", blocks)
