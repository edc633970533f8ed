"""The explorer page: the standalone interactive page of the pipeline, embedded, and the
animations of one revolution under each model.
"""

from __future__ import annotations

from .blocks import Context, heading, image_figure, page, para

#: The standalone explorer page the pipeline writes (workflow/rules/explore.smk).
EXPLORER_HTML = "results/explore/explorer.html"


def explorer_page(ctx: Context, notebooks: list[str]) -> dict:
    sweep = ctx.config.get("sweep", {})
    rpm = ", ".join(f"{v:g}" for v in sweep.get("profile_rpm", []))
    accel = ", ".join(f"{v:g}" for v in sweep.get("profile_accel_m_s2", []))
    saddle = ", ".join(f"{v:g}" for v in sweep.get("saddle_pct", []))
    grid = (f" The sliders step through the conditions of the sweep: crank speeds {rpm} rpm, "
            f"accelerations {accel} m/s^2 and saddle heights {saddle} %, the grid of the "
            "chapter 4 figures, so the page and the figures show the same numbers."
            if rpm and accel and saddle else "")
    blocks = [para(
        "Move a slider and the page redraws in the browser, with no Python and no network: "
        "the ankle, knee and hip moments over one crank revolution under both models (thick "
        "lines: the total, consistent model solid and printed model dashed; thin lines: the "
        "parts of the chosen model's moment), the average moments against crank speed with "
        "the crank speeds at which the thesis says the knee and the hip cross the ankle (50 "
        "and 64 rpm, Fig 4.36), and the linkage at the chosen crank angle. Every value is "
        "read from the pipeline's sweep tables, the moments from results/sweeps/consistent/"
        "profiles.csv and results/sweeps/printed/profiles.csv, the averages from the "
        "averages.csv beside them, the joint positions from results/explore/consistent/"
        "poses.csv and results/explore/printed/poses.csv." + grid + " A saddle height a "
        "model cannot reach is drawn at the nearest one it reaches, and the page says so "
        "in red above the plots; a height it cannot reach at all shows a message instead "
        "of curves.")]
    if ctx.exists(EXPLORER_HTML):
        ctx.read.add(EXPLORER_HTML)
        blocks.append({"kind": "embed", "file": EXPLORER_HTML, "title": "Explore the model",
                       "height": 1300, "link_text": "Open the explorer on a page of its own",
                       "pdf_text": "The explorer is interactive and lives in the HTML report "
                                   "(the page Explore the model)."})
    else:
        blocks.append(ctx.missing_block("Explore the model", EXPLORER_HTML))
    link = [{"doc": "notebooks/explore", "text": "the explorer notebook"}] \
        if "results/notebooks/explore.ipynb" in notebooks else ["the explorer notebook"]
    blocks += [heading("Every option, in Jupyter", "sec-explorer-notebook"), para(
        "The page above holds the grid the pipeline computed. To move any crank speed, "
        "acceleration, saddle height, rider size or open reading, run make lab in a clone "
        "and open notebooks/explore.py; the report shows ", *link,
        " as the pipeline ran it, without the sliders. Below: one revolution of the linkage "
        "under each model at 64 rpm, 2 m/s^2 and 75 % saddle height (Table 5.1's recreation "
        "setting); where the loop cannot close at a crank angle, that frame says so.")]
    for m in ctx.models():
        blocks.append(image_figure(
            f"fig-animation-{m}", f"Animation, {m} model",
            f"One revolution, {m} model: the stick figure (crank, foot, shank, thigh) and the "
            "ankle, knee and hip moments traced as the crank turns.",
            ctx.image(f"figures/animation/linkage_{m}.gif"), model=f"{m} model",
            missing=f"figures/animation/linkage_{m}.gif"))
    return page("explorer", "Explore the model", blocks)
