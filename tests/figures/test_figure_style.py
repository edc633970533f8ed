"""Tests of the packaged style and cyclimb.figures.style (byte-stable saving, helpers)."""

from __future__ import annotations

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from cyclimb.figures import (
    UnknownFigureError,
    crank_angle_axis,
    not_reachable_panel,
    pending_panel,
    save_figure,
)


def test_style_loads_by_dotted_package_name():
    with plt.style.context("cyclimb.figures.paper"):
        assert list(mpl.rcParams["figure.figsize"]) == [3.5, 2.625]
        assert mpl.rcParams["legend.frameon"] is False
        assert mpl.rcParams["savefig.bbox"] == "tight"
        assert mpl.rcParams["text.usetex"] is False
        assert mpl.rcParams["savefig.dpi"] == 300
        assert mpl.rcParams["svg.hashsalt"] == "cyclimb"
        assert mpl.rcParams["axes.grid"] is True
        assert len(mpl.rcParams["axes.prop_cycle"]) == 7
    plt.style.use("cyclimb.figures.paper")  # the notebooks' call
    plt.style.use("default")


def _figure() -> Figure:
    with plt.style.context("cyclimb.figures.paper"):
        fig = Figure()
        ax = fig.subplots()
        angle = np.arange(0.0, 360.0, 5.0)  # 72 points per revolution, as in section 4.1
        ax.plot(angle, np.sin(np.radians(angle)), label="moment")
        ax.set_ylabel("Ankle joint moment [N m]")
        ax.legend()
        crank_angle_axis(ax)
    return fig


@pytest.fixture(autouse=True)
def _paper_style():
    """The notebooks' ``plt.style.use("cyclimb.figures.paper")``, undone after each test."""
    with plt.style.context("cyclimb.figures.paper"):
        yield


def test_save_figure_is_byte_stable(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    fig = _figure()
    both = ("png", "pdf")
    first = save_figure(fig, "fig4_01a", tmp_path / "one", formats=both)
    again = save_figure(fig, "fig4_01a", tmp_path / "two", formats=both)
    other = save_figure(_figure(), "fig4_01a", tmp_path / "three", formats=both)  # rebuilt
    for fmt in ("png", "pdf"):
        data = first[fmt].read_bytes()
        assert first[fmt].name == f"fig4_01a.{fmt}"
        assert data == again[fmt].read_bytes() == other[fmt].read_bytes()
        assert str(tmp_path).encode() not in data  # no absolute paths inside
        assert b"Matplotlib" not in data and b"matplotlib" not in data  # no software stamp
    assert first["pdf"].read_bytes().startswith(b"%PDF")
    assert b"CreationDate" not in first["pdf"].read_bytes()
    assert sorted(p.name for p in (tmp_path / "one").iterdir()) == ["fig4_01a.pdf",
                                                                   "fig4_01a.png"]
    assert list(save_figure(fig, "fig4_01a", tmp_path / "four")) == ["png"]  # the default


def test_bad_figure_id_raises_naming_it(tmp_path):
    with pytest.raises(UnknownFigureError, match="fig4_99z"):
        save_figure(_figure(), "fig4_99z", tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_failure_during_save_leaves_no_file(tmp_path, monkeypatch):
    fig = _figure()
    real = fig.savefig

    def savefig(fname, *, format, **kw):
        if format == "pdf":
            raise RuntimeError("disk full")
        return real(fname, format=format, **kw)

    monkeypatch.setattr(fig, "savefig", savefig)
    with pytest.raises(RuntimeError, match="disk full"):
        save_figure(fig, "fig4_43b", tmp_path, formats=("png", "pdf"))
    assert list(tmp_path.iterdir()) == []  # neither the PNG nor a temp file


def test_crank_angle_axis():
    ax = Figure().subplots()
    assert crank_angle_axis(ax) is ax
    assert ax.get_xlabel() == "Crank angle [deg]"
    assert ax.get_xlim() == (0.0, 360.0)
    assert list(ax.get_xticks()) == [0, 90, 180, 270, 360]
    crank_angle_axis(ax, step=45)
    assert list(ax.get_xticks()) == list(range(0, 361, 45))
    with pytest.raises(ValueError, match="45 or 90"):
        crank_angle_axis(ax, step=30)


def test_placeholder_panels_say_so_on_their_face(tmp_path):
    plt.style.use("cyclimb.figures.paper")  # as the notebooks do: the style is in force
    fig = Figure()
    ax1, ax2 = fig.subplots(1, 2)
    not_reachable_panel(ax1, "under the Table 4.1 geometry at 72 % saddle height")
    pending_panel(ax2, "Redfield and Hull (1986) curve not digitised")
    (t1,), (t2,) = ax1.texts, ax2.texts
    assert t1.get_text().startswith("not reachable") and t1.get_visible()
    assert "72 % saddle" in " ".join(t1.get_text().split())
    assert t2.get_text().startswith("reference pending")
    assert not ax1.lines and not ax2.lines
    save_figure(fig, "fig4_69b", tmp_path)
    with pytest.raises(ValueError, match="no curve"):
        ax = Figure().subplots()
        ax.plot([0, 1], [0, 1])
        not_reachable_panel(ax, "x")


def _idat_zlib_header(png: bytes) -> bytes:
    """The first two bytes of the zlib stream of a PNG's first IDAT chunk."""
    return png[png.index(b"IDAT") + 4:][:2]


def test_png_holds_the_rendered_pixels_at_the_fixed_compress_level(tmp_path):
    """The saved PNG decodes to exactly the RGBA image the figure renders (the level packs,
    never changes, the pixels), and its zlib stream says level PNG_COMPRESS_LEVEL."""
    import io
    import zlib

    from PIL import Image

    from cyclimb.figures.style import PNG_COMPRESS_LEVEL

    fig = _figure()
    png = save_figure(fig, "fig4_01a", tmp_path)["png"].read_bytes()
    decoded = np.asarray(Image.open(io.BytesIO(png)))
    buf = io.BytesIO()
    fig.savefig(buf, format="rgba")  # a fresh render at the style's dpi and tight bbox
    assert decoded.shape[-1] == 4
    rendered = np.frombuffer(buf.getvalue(), dtype=np.uint8).reshape(decoded.shape)
    assert np.array_equal(decoded, rendered)
    # the zlib header's FLEVEL bits (RFC 1950) name the level class the stream was packed at
    assert _idat_zlib_header(png) == zlib.compress(b"x", PNG_COMPRESS_LEVEL)[:2]
    assert _idat_zlib_header(png) != zlib.compress(b"x", 6)[:2]  # not Pillow's default
