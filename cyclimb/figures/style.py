"""Saving figures byte-stably, and the shared axis and placeholder helpers.

`save_figure` writes ``<id>.png`` (and ``.pdf`` if asked) for a registered figure id
(STYLE.md section 6), after `figure_problems` has checked that the figure was drawn
under the packaged style ``plt.style.use("cyclimb.figures.paper")`` and labels nothing
with a name from code. The helpers take an ``ax``, return it and never set rcParams.

Widths follow two-column journal practice: `COLUMN_WIDTH_IN` (3.5 in, one panel) and
`FULL_WIDTH_IN` (7 in, a row of panels); at the style's 300 dpi a full-width figure is
2100 px wide.
"""

from __future__ import annotations

import os
import re
import tempfile
import textwrap
from collections.abc import Sequence
from pathlib import Path

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.text import Text

from .registry import get_figure

__all__ = [
    "COLUMN_WIDTH_IN",
    "FULL_WIDTH_IN",
    "METADATA",
    "PNG_COMPRESS_LEVEL",
    "STYLE_FONT",
    "FigureStyleError",
    "crank_angle_axis",
    "figure_problems",
    "legend_outside",
    "model_name",
    "not_reachable_panel",
    "note_under",
    "pending_panel",
    "save_figure",
    "savefig_kwargs",
    "substitution_note",
]

#: Metadata passed to ``savefig`` per format. ``None`` drops a key, so no matplotlib
#: version, software name or time stamp is written: PNG (Agg writes only "Software"),
#: PDF (``matplotlib/pytest-mpl README.rst``), SVG ("Date" would otherwise come from
#: SOURCE_DATE_EPOCH or the clock).
METADATA: dict[str, dict[str, None]] = {
    "png": {"Software": None},
    "pdf": {"Creator": None, "Producer": None, "CreationDate": None},
    "svg": {"Creator": None, "Date": None},
}

#: zlib level of every PNG (Pillow's ``compress_level``, 0-9; matplotlib otherwise leaves
#: Pillow's default, 6). The level decides only how the pixels are packed, never the
#: pixels, and the same level gives the same bytes on every run. Level 1 encodes a
#: compendium figure in about 39 ms instead of 71 ms at level 6, for files about 17 %
#: larger (141 kB instead of 121 kB; mean over 88 of the pipeline's 300-dpi figures):
#: the pipeline writes some 350 PNGs, so this is about 11 s of CPU for about 7 MB.
PNG_COMPRESS_LEVEL = 1


def savefig_kwargs(fmt: str) -> dict:
    """Keyword arguments of ``Figure.savefig`` for format ``fmt`` (``"png"``, ``"pdf"`` or
    ``"svg"``): the format, its `METADATA` and, for PNG, `PNG_COMPRESS_LEVEL`."""
    kwargs = {"format": fmt, "metadata": METADATA[fmt]}
    if fmt == "png":
        kwargs["pil_kwargs"] = {"compress_level": PNG_COMPRESS_LEVEL}
    return kwargs


#: Width of a one-panel figure and of a page-wide row of panels [in].
COLUMN_WIDTH_IN = 3.5
FULL_WIDTH_IN = 7.0
#: The serif font of ``paper.mplstyle``; a text drawn in any other font was not styled.
STYLE_FONT = "DejaVu Serif"
# A label from code: snake_case (knee_mean_abs_Nm, P_ref, l_f) outside $...$ mathtext.
_CODE_NAME = re.compile(r"\b[A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+\b")


class FigureStyleError(ValueError):
    """A figure was not drawn under the packaged style, or labels something in code."""


def model_name(model: str) -> str:
    """How a legend names a model: ``'printed'`` -> ``'printed model'``."""
    return f"{model} model"


def legend_outside(ax: Axes, *, title: str | None = None, ncol: int = 1,
                   entries_from: Axes | None = None, **kw):
    """Legend to the right of the axes, so it never covers a curve.

    ``entries_from``: the axes whose labelled curves it lists (default ``ax``), e.g. one
    legend beside the last of several panels that draw the same curves.
    ``savefig.bbox: tight`` widens the saved figure to hold it. Returns the legend
    (None when nothing is labelled).
    """
    handles, labels = (entries_from or ax).get_legend_handles_labels()
    if not handles:
        return None
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                     borderaxespad=0.0, title=title, ncol=ncol, **kw)


def _texts(fig: Figure) -> list[Text]:
    return [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]


def figure_problems(fig: Figure) -> list[str]:
    """What keeps ``fig`` from being a compendium figure; empty when nothing does.

    Two checks: every visible text is set in `STYLE_FONT` (the figure was created under
    ``cyclimb.figures.paper``, not matplotlib's default sans-serif), and no label,
    title, tick label or legend entry is a name from code (``knee_mean_abs_Nm``,
    ``P_ref``) outside ``$...$`` mathtext.
    """
    problems = []
    for t in _texts(fig):
        text = t.get_text()
        if t.get_fontname() != STYLE_FONT:
            problems.append(f"text {text[:40]!r} is set in {t.get_fontname()!r}, not the "
                            f"style's {STYLE_FONT!r} (plt.style.use('cyclimb.figures.paper'))")
        plain = re.sub(r"\$[^$]*\$", " ", text)
        for name in _CODE_NAME.findall(plain):
            problems.append(f"text {text[:60]!r} uses the code name {name!r}; label in words "
                            "with units")
    return problems


def save_figure(
    fig: Figure,
    figure_id: str,
    out_dir: str | os.PathLike[str],
    *,
    formats: Sequence[str] = ("png",),
    registry: str | os.PathLike[str] | None = None,
    registered: bool = True,
) -> dict[str, Path]:
    """Write ``fig`` as ``out_dir/<figure_id>.png`` (and ``.pdf``, ``.svg``), byte-stably.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; it is not modified.
    figure_id : str
        A registry id, e.g. ``"fig4_43b"``.
    out_dir : path-like
        Directory, created if missing (e.g. ``figures/consistent``).
    formats : sequence of str, optional
        Any of ``"png"``, ``"pdf"`` (vector copy), ``"svg"``; default PNG only. The
        pipeline passes config ``figures.formats`` (PDF copies in ``config/full.yaml``):
        a PDF costs about as much again as the PNG (font subsetting).
    registry : path-like, optional
        Registry CSV to validate ``figure_id`` against; default ``data/figures.csv``.
    registered : bool, optional
        False for a pipeline plot that is no thesis figure (e.g. the validation's
        ``constant_power``): ``figure_id`` is then only the file stem.

    Returns
    -------
    dict of str to Path
        Format to the written file.

    Raises
    ------
    UnknownFigureError
        ``figure_id`` is not in the registry; nothing is written.
    FigureStyleError
        `figure_problems` found something (names each); nothing is written.

    Notes
    -----
    Identical figures give identical bytes: PNGs are packed at the fixed
    `PNG_COMPRESS_LEVEL`, the metadata of `METADATA` drops
    software names and dates (so SOURCE_DATE_EPOCH, which matplotlib honours for
    any date it writes, is never needed), the resolution comes from the style's
    fixed ``savefig.dpi``, and nothing path-dependent is embedded. Every file is
    first written under a temporary name in ``out_dir``; only when all formats
    are written are they renamed into place, so a failure leaves no file behind.
    """
    if registered:
        get_figure(figure_id, registry)  # raises naming the id
    elif not re.fullmatch(r"[a-z0-9_]+", figure_id):
        raise ValueError(f"figure_id={figure_id!r}: a file stem of a-z, 0-9 and _")
    problems = figure_problems(fig)
    if problems:
        raise FigureStyleError(f"{figure_id}: " + "; ".join(dict.fromkeys(problems)))
    formats = tuple(formats)
    unknown = [f for f in formats if f not in METADATA]
    if unknown or not formats:
        raise ValueError(f"formats {formats!r}: each must be one of {sorted(METADATA)}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: dict[str, Path] = {}
    temps: dict[str, Path] = {}
    try:
        for fmt in formats:
            fd, tmp = tempfile.mkstemp(prefix=f".{figure_id}.", suffix=f".{fmt}.part", dir=out)
            temps[fmt] = Path(tmp)
            with os.fdopen(fd, "wb") as fh:
                fig.savefig(fh, **savefig_kwargs(fmt))
            os.chmod(tmp, 0o644)
        for fmt, tmp in temps.items():
            final = out / f"{figure_id}.{fmt}"
            os.replace(tmp, final)
            written[fmt] = final
    except BaseException:
        for tmp in temps.values():
            tmp.unlink(missing_ok=True)
        raise
    return written


def crank_angle_axis(ax: Axes, *, step: int = 90) -> Axes:
    """Crank angle on the x axis: label ``Crank angle [deg]``, 0-360, a tick every ``step``.

    ``step`` is 45 or 90 degrees.
    """
    if step not in (45, 90):
        raise ValueError(f"step={step!r}: crank-angle ticks are every 45 or 90 deg")
    ax.set_xlim(0.0, 360.0)
    ax.set_xticks(range(0, 361, step))
    ax.set_xlabel("Crank angle [deg]")
    return ax


def _placeholder(ax: Axes, text: str, *, gid: str, color: str) -> Axes:
    if ax.lines or ax.collections:
        raise ValueError(f"{gid} panel must carry no curve; the axes already has data")
    # Wrapped by hand: matplotlib's wrap=True wraps at the figure edge, not the axes'.
    ax.text(
        0.5,
        0.5,
        textwrap.fill(text, width=26),
        transform=ax.transAxes,
        ha="center",
        va="center",
        fontsize="medium",
        fontweight="bold",
        color=color,
        gid=gid,
        bbox={"boxstyle": "round,pad=0.5", "facecolor": "white", "edgecolor": color,
              "linewidth": 1.5},
    )
    # No data, so no scale: ticks from 0 to 1 would suggest one.
    ax.set_xticks([])
    ax.set_yticks([])
    ax.minorticks_off()
    ax.grid(False)
    return ax


def not_reachable_panel(ax: Axes, message: str) -> Axes:
    """Say on the axes' face that the figure cannot be drawn, and draw no curve.

    ``message`` gives the reason, e.g. ``"not reachable under the Table 4.1 geometry:
    72 % saddle height"``; a leading "not reachable" is added when missing.
    """
    text = message.strip()
    if not text.lower().startswith("not reachable"):
        text = f"not reachable: {text}"
    return _placeholder(ax, text, gid="not_reachable", color="#B00020")


def substitution_note(ax: Axes, pairs, *, model: str = "", y: float = -0.2) -> Axes:
    """Say on the figure, under the axes (``y`` in axes fraction), that a thesis saddle
    height was drawn at another one.

    ``pairs``: (thesis height, drawn height) [%], e.g. ``[(100, 99.4)]`` gives
    "drawn at 99.4 %: 100 % cannot close the linkage, see E-REACH" (the errata entry that
    records the reachable range). ``model`` is prefixed when several models share axes.
    """
    text = "; ".join(f"drawn at {c:g} %: {t:g} % cannot close the linkage" for t, c in pairs)
    text = (f"{model}: " if model else "") + text + ", see E-REACH"
    ax.text(0.0, y, textwrap.fill(text, width=60), transform=ax.transAxes, ha="left",
            va="top", fontsize="x-small", color="#B00020", gid="substituted",
            bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": "#B00020",
                  "linewidth": 0.6, "alpha": 0.9})
    return ax


def note_under(ax: Axes, text: str, *, y: float = -0.2, color: str = "0.25",
               width: int = 80) -> Axes:
    """A wrapped note under the axes (``y`` in axes fraction), part of the saved figure."""
    ax.text(0.0, y, textwrap.fill(text, width=width), transform=ax.transAxes, ha="left",
            va="top", fontsize=5.5, color=color, gid="note")
    return ax


def pending_panel(ax: Axes, message: str) -> Axes:
    """Say on the axes' face that a reference (e.g. a published curve) is not available."""
    text = message.strip()
    if not text.lower().startswith("reference pending"):
        text = f"reference pending: {text}"
    return _placeholder(ax, text, gid="reference_pending", color="#474747")
