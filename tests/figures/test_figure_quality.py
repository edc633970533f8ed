"""Journal-quality figures: 300 dpi, page-wide ones >= 1500 px, one style, words not code.

Unit tests draw figures here; the last tests read every figure the pipeline drew in this
checkout (``figures/index.csv``), and skip when the pipeline has not run.
"""

from __future__ import annotations

import re

import matplotlib
import numpy as np
import pandas as pd
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402

from cyclimb.figures import chapter4, get_figure, save_figure  # noqa: E402
from cyclimb.figures.style import (  # noqa: E402
    FULL_WIDTH_IN,
    STYLE_FONT,
    FigureStyleError,
    figure_problems,
)
from cyclimb.io.files import REPO_DIR  # noqa: E402

MIN_DPI = 299.5  # PNG pHYs stores dots per metre: 300 dpi reads back as 299.9994
FULL_WIDTH_PX = 1500
CODE_NAME = re.compile(r"\b[A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+\b")


@pytest.fixture(autouse=True)
def _paper_style():
    with plt.style.context("cyclimb.figures.paper"):
        yield
    plt.close("all")


def test_code_names_and_foreign_fonts_are_refused(tmp_path):
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="knee_mean_abs_Nm")
    ax.set_xlabel("Acceleration [m/s$^2$]")  # mathtext with _ or ^ is allowed
    ax.set_ylabel("$M_{a}$ [N m]")
    ax.legend()
    problems = figure_problems(fig)
    assert len(problems) == 1 and "knee_mean_abs_Nm" in problems[0]
    with pytest.raises(FigureStyleError, match="code name 'knee_mean_abs_Nm'"):
        save_figure(fig, "fig4_01a", tmp_path)
    assert list(tmp_path.iterdir()) == []
    with plt.style.context("default"):
        bare, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        ax.set_xlabel("Crank angle [deg]")
    with pytest.raises(FigureStyleError, match=STYLE_FONT):
        save_figure(bare, "fig4_01a", tmp_path)


def test_saved_png_is_300_dpi_and_full_width_is_1500_px(tmp_path):
    fig, axes = plt.subplots(1, 3, figsize=(FULL_WIDTH_IN, 2.6), layout="constrained")
    for ax in axes:
        ax.plot([0, 360], [0, 1])
        ax.set_xlabel("Crank angle [deg]")
    out = save_figure(fig, "fig3_01", tmp_path)
    with Image.open(out["png"]) as im:
        assert im.info["dpi"][0] >= MIN_DPI
        assert im.width >= FULL_WIDTH_PX


def _tables(model: str, scale: float) -> dict:
    """Sweep tables of the shape the sweep rule writes; ``scale`` sets the moment size."""
    angle = np.arange(0.0, 360.0, 5.0)
    rows = []
    for rpm in (10.0, 64.0):
        for a in angle:
            row = {"cadence_rpm": rpm, "saddle_pct": 75.0, "accel_m_s2": 0.0,
                   "friction_coeff": 0.0, "reachable": True, "crank_angle_deg": a,
                   "saddle_definition": "vertical", "model": model}
            for k, j in enumerate(("ankle", "knee", "hip")):
                value = scale * (k + 1) * np.sin(np.radians(a))
                row[f"{j}_Nm"] = value
                for comp in ("torque", "vertical", "horizontal"):
                    row[f"{j}_{comp}_Nm"] = value / 3
            row["knee_ankle_Nm"] = row["hip_knee_Nm"] = 0.0
            rows.append(row)
    prof = pd.DataFrame(rows)
    reach = pd.DataFrame([{"model": model, "saddle_definition": "vertical", "is_default": True,
                           "reachable": "1.00-82.89 %"}])
    return {"profiles": prof, "averages": pd.DataFrame(), "friction": pd.DataFrame(),
            "reach": reach}


def test_chapter4_figures_share_axes_name_the_model_and_keep_legends_off_the_data():
    spec = get_figure("fig4_01a")
    defaults = chapter4.Defaults(saddle_pct=75.0, accel_m_s2=0.0)
    small, large = _tables("consistent", 1.0), _tables("printed", 10.0)
    fig_c, status = chapter4.draw(spec, "consistent", small, defaults,
                                  others={"printed": large})
    fig_p, _ = chapter4.draw(spec, "printed", large, defaults, others={"consistent": small})
    assert status == "ok"
    (ax_c,), (ax_p,) = fig_c.axes, fig_p.axes
    assert ax_c.get_ylim() == pytest.approx(ax_p.get_ylim())  # identical axes
    assert ax_c.get_ylim()[1] >= 10.0  # the printed curve (peak 10 N m) fits on both
    for fig, ax, model in ((fig_c, ax_c, "consistent"), (fig_p, ax_p, "printed")):
        legend = ax.get_legend()
        assert legend.get_title().get_text() == f"{model} model"
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        assert legend.get_window_extent(renderer).x0 >= ax.get_window_extent(renderer).x1
        assert figure_problems(fig) == []


def _drawn(root):
    """The figures a pipeline build in ``root`` drew: those of its figures/index.csv that
    exist, and the subject, uncertainty and report figures."""
    df = pd.read_csv(root / "figures" / "index.csv", dtype=str)
    files = [root / f for f in df["file"] if (root / f).exists()]
    files += sorted((root / "figures").glob("subjects/*.png"))
    files += sorted((root / "figures").glob("uncertainty/*.png"))
    files += sorted((root / "figures").glob("report/*.png"))
    return sorted(set(files))


#: Page-wide figures (rows of panels, FULL_WIDTH_IN).
FULL_WIDTH = ("fig3_01", "fig7_02", "fig7_03", "fig7_04", "headline_fig4_36")


def test_every_drawn_figure_is_300_dpi_and_page_wide_ones_1500_px(reduced_build):
    """Every figure of the session's reduced pipeline build."""
    files = _drawn(reduced_build)
    assert len(files) >= 30  # ci.yaml's 16 figures per model and their overlays, and more
    for png in files:
        with Image.open(png) as im:
            assert im.info.get("dpi", (0, 0))[0] >= MIN_DPI, f"{png}: {im.info.get('dpi')}"
            if png.stem in FULL_WIDTH:
                assert im.width >= FULL_WIDTH_PX, f"{png}: {im.width} px wide"


def test_every_drawn_figure_uses_the_style_font_and_words_not_code():
    """The vector copies: only the style's serif font embedded, no code name in any text.

    Only a build whose ``figures.formats`` holds pdf draws them (config/full.yaml); the
    session's reduced build (config/ci.yaml) and the default build draw PNG only, so this
    reads a build in this checkout."""
    import pdfplumber

    built = (REPO_DIR / "figures" / "index.csv").exists()
    files = [p.with_suffix(".pdf") for p in (_drawn(REPO_DIR) if built else [])
             if p.with_suffix(".pdf").exists()]
    if not files:
        pytest.skip("needs the figures' PDF copies in this checkout, which only a build "
                    "with figures.formats [png, pdf] draws: snakemake -j2 --configfile "
                    "config/full.yaml (the default and the reduced config/ci.yaml builds "
                    "draw PNG only)")
    for pdf in files:
        data = pdf.read_bytes()
        fonts = set(re.findall(rb"/BaseFont /(?:[A-Z]{6}\+)?([A-Za-z-]+)", data))
        assert fonts and all(f.startswith(b"DejaVuSerif") for f in fonts), f"{pdf}: {fonts}"
    for pdf in files[:: max(1, len(files) // 40)]:  # a spread of 40: text extraction is slow
        with pdfplumber.open(pdf) as doc:
            words = " ".join(w["text"] for w in doc.pages[0].extract_words())
        assert not CODE_NAME.findall(words), f"{pdf}: {CODE_NAME.findall(words)}"
