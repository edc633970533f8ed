"""The plain-text report of ``cyclimb fit`` (:func:`render`): the millimetre summary and the
joint moments under each model's default reading first, every reading's reach, knee
flexion and rule verdicts behind ``--all-readings``. The numbers are
:func:`cyclimb.studies.fit.analyse`'s; the readings are named in the words of
:mod:`cyclimb.studies.option_words`.
"""

from __future__ import annotations

import textwrap

from cyclimb.studies.fit import rules
from cyclimb.studies.option_words import VALUE_WORDS

#: How the summary names an inseam rule.
INSEAM_RULE_WORDS = {
    "inseam_lemond1987": "LeMond (0.883 x inseam, bottom-bracket centre to saddle top)",
    "inseam_hamley_thomas1967": "Hamley & Thomas (1.09 x inseam, saddle top to pedal spindle)",
}


def _mm_text(mm):
    lo, hi = mm
    if lo is None or hi is None:
        return "none"
    return f"{lo:.0f} mm" if round(lo) == round(hi) else f"{lo:.0f}-{hi:.0f} mm"


def _pct_text(pct):
    lo, hi = pct
    return f"{lo:g} %" if lo == hi else f"{lo:g}-{hi:g} %"


def _summary_lines(result) -> list[str]:
    s = result["summary"]
    r = result["rider"]
    lines = ["Saddle height, bottom-bracket centre to saddle top along the seat tube [mm]",
             f"(crank {s['crank_length_mm']:.0f} mm; the model's hip joint sits at the saddle "
             f"top, {s['hip_offset_mm']:.0f} mm ahead of the crank axis, Table 4.1; "
             f"lower-limb length L = foot + shank + thigh = {r['lower_limb_length_m']:.3f} m, "
             "eq. 3.117):"]
    for m in s["models"]:
        reach_mm = ", ".join(_mm_text(iv) for iv in m["reachable_mm"]) or "nowhere"
        reach_pct = ", ".join(f"{a:.2f}-{b:.2f} %" for a, b in m["reachable_pct"])
        top = m["reachable_pct"][-1][1] if m["reachable_pct"] else None
        lines += ["", f"  {m['model'].capitalize()} model; its default reading of saddle height: "
                      f"{VALUE_WORDS['saddle_definition'][m['saddle_definition']]}",
                  f"    {'the leg reaches the pedal all round':<50}{reach_mm} "
                  f"({reach_pct} of L)"]
        groups = {}
        for t in m["thesis"]:
            groups.setdefault(tuple(t["saddle_pct"]), []).append(t)
        for pct, ts in groups.items():
            label = f"thesis, {' and '.join(t['use'] for t in ts)} ({_pct_text(pct)})"
            note = ""
            if not all(ts[0]["reachable"]):
                note = (f" (the leg cannot reach the pedal all round above {top:.2f} %)"
                        if top is not None and pct[0] <= top else
                        " (the leg cannot reach the pedal all round there)")
            lines.append(f"    {label:<50}{_mm_text(ts[0]['saddle_mm'])}{note}")
        for k in m["knee_flexion"]:
            lo, hi = k["knee_flexion_deg"]
            label = f"knee flexion {lo:g}-{hi:g} deg, crank at 6 o'clock"
            if k["saddle_mm"] is None:
                val = "no saddle height gives it"
            else:
                val = f"{_mm_text(k['saddle_mm'])} ({_pct_text(k['saddle_pct'])})"
                if not k["reachable"]:
                    val += ", but the leg cannot reach the pedal all round there"
            lines.append(f"    {label:<50}{val}")
    lines += ["", "  Inseam rules (from the inseam alone; the same for both models):"]
    order = list(INSEAM_RULE_WORDS)
    for row in sorted(s["inseam_rules"], key=lambda x: order.index(x["rule_id"])
                      if x["rule_id"] in order else len(order)):
        words = INSEAM_RULE_WORDS.get(row["rule_id"], row["rule_id"])
        if row["bb_to_saddle_mm"] is None:
            val = "needs --inseam"
        else:
            val = f"{row['bb_to_saddle_mm']:.0f} mm"
            if row["quantity"] == "saddle_to_pedal_over_inseam":
                val += (f" ({1000 * row['ratio'] * r['inseam_m']:.0f} mm to the pedal "
                        f"spindle minus the {s['crank_length_mm']:.0f} mm crank)")
        lines.append(f"    {words}: {val}")
    foot_mm = r["foot_m"] * 1000
    lines += ["", f"  The model's foot runs from the pedal to the ankle ({foot_mm:.0f} mm, "
              "0.153 H, eq. 3.115), longer than a rider's ankle sits above the pedal, so its "
              "knee-flexion heights lie above what the same flexion needs on a real bicycle."]
    return lines


def _moment_lines(result) -> list[str]:
    """Mean |M| under each model's default reading, only where the leg reaches."""
    by_model = {m["model"]: m for m in result["summary"]["models"]}
    lines = ["", "Joint moments (the turning effect the muscles must supply about ankle, knee "
             "and hip), mean magnitude over one revolution [N m], default readings "
             "(section 4.1 average):"]
    for u in result["uses"]:
        t = u["thesis"]
        cad = (f"{t['cadence_rpm']:g} rpm" if t["cadence_stated"] else
               f"{t['cadence_rpm']:g} rpm (the thesis states no crank speed for it; the "
               "recreation value)")
        lines.append(f"  {u['use']}: {cad}, {t['accel_m_s2']:g} m/s^2")
        for m in u["moments"]:
            summ = by_model[m["model"]]
            th = next(x for x in summ["thesis"] if x["use"] == u["use"])
            mm = th["saddle_mm"][th["saddle_pct"].index(m["saddle_pct"])]
            where = f"{m['saddle_pct']:>5g} % ({mm:.0f} mm)" if mm is not None else (
                f"{m['saddle_pct']:>5g} %")
            if m["reachable"]:
                vals = "  ".join(f"{j} {m[f'{j}_mean_abs_Nm']:7.2f}"
                                 for j in ("ankle", "knee", "hip"))
            else:
                vals = "not computed: the leg cannot reach the pedal all round there"
            lines.append(f"    {m['model']:<11}{where:<20}{vals}")
    return lines


def render(result: dict, *, all_readings: bool = False) -> str:
    """Plain-text report of :func:`analyse`: the millimetre summary and the moments under
    each model's default reading first; with ``all_readings`` every reading's reach,
    knee flexion and rule verdicts after it."""
    r = result["rider"]
    ins = f"{r['inseam_m']:g} m" if r["inseam_m"] is not None else "not given"
    lines = [f"cyclimb fit: rider height {r['height_m']:g} m, mass {r['mass_kg']:g} kg, "
             f"inseam {ins}", result["disclaimer"]]
    lines += [f"Warning: {w}" for w in result["warnings"]]
    lines += [""] + _summary_lines(result) + _moment_lines(result)
    if not all_readings:
        lines += ["", "Every other reading of saddle height, foot angle and knee branch, with "
                  "each rule's verdict: add --all-readings."]
        return _wrap(lines)
    lines += ["", "== Every reading ==",
              f"Lower-limb length L = l_f + l_s + l_t = {r['lower_limb_length_m']:.3f} m "
              f"(thigh {r['thigh_m']:.3f}, shank {r['shank_m']:.3f}, foot {r['foot_m']:.3f} m; "
              f"{r['source']}).", "",
              "Reachable saddle height [% of L] (the linkage closes at all 72 crank angles, "
              "section 3.1.7):"]
    head = f"  {'model':<11}{'saddle_def':<14}{'foot_ref':<12}{'knee':<6}"
    lines.append(head + "reachable")
    for c in result["reach"]:
        rng = ", ".join(f"{a:.2f}-{b:.2f} %" for a, b in c["reachable_pct"]) or "none"
        lines.append(f"  {c['model']:<11}{c['saddle_definition']:<14}"
                     f"{c['foot_reference']:<12}{c['knee_branch']:<6}{rng}")
    for u in result["uses"]:
        t = u["thesis"]
        lo, hi = t["saddle_pct"]
        cad = (f"{t['cadence_rpm']:g} rpm" if t["cadence_stated"] else
               f"no crank speed stated (moments below at {t['cadence_rpm']:g} rpm, the "
               "recreation value)")
        lines += ["", f"== Use: {u['use']} ==",
                  f"Thesis recommends: {cad}, saddle {lo:g}-{hi:g} % of L, "
                  f"{t['accel_m_s2']:g} m/s^2 ({'; '.join(dict.fromkeys(t['sources']))})."]
        bad = []
        for c in u["recommended_reachable"]:
            if c["recommended_reachable"]:
                continue
            heights = [f"{f['saddle_pct']:g} %" for f in u["knee_flexion_at_thesis_heights"]
                       if (f["model"], f["saddle_definition"], f["foot_reference"],
                           f["knee_branch"]) == (c["model"], c["saddle_definition"],
                                                 c["foot_reference"], c["knee_branch"])
                       and not f["reachable"]]
            bad.append(f"{c['model']}/{c['saddle_definition']}/{c['foot_reference']} at "
                       f"{' and '.join(heights)}")
        bad = list(dict.fromkeys(bad))
        if bad:
            lines.append(f"  The leg cannot reach the pedal all round under: {'; '.join(bad)} "
                         "(no moments there).")
        lines.append("Knee flexion at bottom dead centre in the model [deg] at the thesis heights:")
        seen = set()
        for f in u["knee_flexion_at_thesis_heights"]:
            key = (f["model"], f["saddle_definition"], f["foot_reference"], f["saddle_pct"])
            if key in seen:  # the knee branch mirrors the knee, flexion is the same
                continue
            seen.add(key)
            val = ("cannot close" if f["knee_flexion_bdc_deg"] is None else
                   f"{f['knee_flexion_bdc_deg']:6.1f}" + ("" if f["reachable"] else
                                                          " (not reachable all round)"))
            lines.append(f"  {f['model']:<11}{f['saddle_definition']:<14}"
                         f"{f['foot_reference']:<12}{f['saddle_pct']:>5g} %  {val}")
        lines.append("Bike-fit rules as thesis saddle heights (data/bikefit_rules.csv):")
        rt = rules()
        for rule_id in dict.fromkeys(row["rule_id"] for row in u["rules"]):
            rule = rt.loc[rule_id]
            lines.append(f"  {rule_id}: {rule['quantity']} {rule['low']:g}"
                         + (f"-{rule['high']:g}" if rule["high"] != rule["low"] else "")
                         + f" {rule['unit']} ({rule['source'].split(';')[0]})")
            seen = set()
            for row in u["rules"]:
                key = (row["model"], row["saddle_definition"], row["foot_reference"])
                if row["rule_id"] != rule_id or key in seen:
                    continue
                seen.add(key)
                reach_note = ("" if row["reachable"] in (None, True)
                              else "; not reachable in the model")
                lines.append(f"    {row['model']:<11}{row['saddle_definition']:<14}"
                             f"{row['foot_reference']:<12}{row['verdict']}{reach_note}")
    lines += ["", "Notes: knee flexion comes from the loop equation 3.17 for both models (the "
              "printed angle equations do not close the loop, erratum E-3.26); the model's foot "
              "is the pedal-to-ankle segment l_f = 0.153 H, so its angles are the model's, not "
              "a rider's. Inseam rules assume the seat tube runs from the crank axis through "
              "the hip (data/bikefit_rules_README.md). " + result["disclaimer"]]
    return _wrap(lines)


def _wrap(lines, width=100) -> str:
    """Lines joined, each longer than ``width`` wrapped under its own indent."""
    out = []
    for line in lines:
        indent = " " * (len(line) - len(line.lstrip()))
        out.extend(textwrap.wrap(line, width, initial_indent="", subsequent_indent=indent + "  ",
                                 break_on_hyphens=False) or [""] if len(line) > width
                   else [line])
    return "\n".join(out) + "\n"
