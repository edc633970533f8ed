"""Tests of cyclimb.evidence.digitise on figures drawn here with known curves.

Each test draws its own figure with matplotlib (fixed size and dpi, known axis
limits), takes the axis calibration from the axes transform, digitises the saved PNG
and checks the known curve is recovered within 1 % of the axis range.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from cyclimb.evidence.digitise import (  # noqa: E402
    AxisCalibration,
    digitise_colour,
    read_image,
)

DPI = 100
XLIM = (0.0, 360.0)
SINE_YLIM = (-150.0, 150.0)
POLY_YLIM = (1.0, 1e4)  # log axis: 4 decades


def sine(x_deg):
    return 100.0 * np.sin(np.deg2rad(x_deg))


def poly(x_deg):
    # positive on 0-360, spanning about 10 to 1.3e3: 2-3 decades on the log axis
    return 10.0 + (x_deg / 10.0) ** 2


def draw(path, *, yscale="linear", ylim=SINE_YLIM, curves=((sine, "red"),)):
    """Save a figure of known curves; return (x_cal, y_cal) from its axes transform.

    Calibration maps pixel centres (col, row; row 0 at the top) as cyclimb.evidence.digitise
    defines them: display pixel j spans [j, j+1), so its centre is at j + 0.5, and
    display y runs upward from the bottom of the image.
    """
    fig = plt.figure(figsize=(6.0, 4.0), dpi=DPI)
    ax = fig.add_axes((0.12, 0.1, 0.84, 0.85))
    x = np.linspace(*XLIM, 4001)
    for func, colour in curves:
        ax.plot(x, func(x), color=colour, linewidth=1.5)
    ax.set_yscale(yscale)
    ax.set_xlim(*XLIM)
    ax.set_ylim(*ylim)
    fig.savefig(path, dpi=DPI)
    height = fig.canvas.get_width_height()[1]
    (x0, y0), (x1, y1) = ax.transData.transform([(XLIM[0], ylim[0]), (XLIM[1], ylim[1])])
    plt.close(fig)
    x_cal = AxisCalibration(pixel=(x0 - 0.5, x1 - 0.5), data=XLIM)
    y_cal = AxisCalibration(pixel=(height - y0 - 0.5, height - y1 - 0.5), data=ylim,
                            scale=yscale)
    return x_cal, y_cal


def test_axis_calibration_linear_and_log():
    lin = AxisCalibration(pixel=(10.0, 110.0), data=(0.0, 360.0))
    np.testing.assert_allclose(lin.to_data([10.0, 60.0, 110.0]), [0.0, 180.0, 360.0])
    log = AxisCalibration(pixel=(300.0, 0.0), data=(1.0, 1e4), scale="log")
    # halfway in pixels is halfway in decades: 10**2
    np.testing.assert_allclose(log.to_data([300.0, 150.0, 0.0]), [1.0, 1e2, 1e4], rtol=1e-12)
    with pytest.raises(ValueError, match="positive"):
        AxisCalibration(pixel=(0.0, 1.0), data=(0.0, 10.0), scale="log")
    for bad in ((np.nan, 1.0), (0.0, np.inf)):
        with pytest.raises(ValueError, match="finite"):
            AxisCalibration(pixel=(0.0, 1.0), data=bad)


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_axis_calibration_broadcasts(ndim):
    cal = AxisCalibration(pixel=(5.0, 405.0), data=(-150.0, 150.0))
    pixels = np.random.default_rng(0).uniform(0, 400, size=(3,) * ndim)
    out = cal.to_data(pixels)
    assert out.shape == pixels.shape
    loop = np.array([cal.to_data(p) for p in pixels.ravel()]).reshape(pixels.shape)
    np.testing.assert_allclose(out, loop, rtol=0, atol=1e-12)


def test_colour_mode_recovers_sine_beside_a_second_curve(tmp_path):
    png = tmp_path / "sine.png"
    x_cal, y_cal = draw(png, curves=((sine, "red"), (lambda x: -sine(x) / 2, "blue")))
    x, y = digitise_colour(read_image(png), x_cal=x_cal, y_cal=y_cal, rgb=(255, 0, 0))
    y_range = SINE_YLIM[1] - SINE_YLIM[0]
    # 1 % of the axis range, the digitiser's accepted error (the line is ~2 px wide on a
    # ~340 px tall axis, so pixel quantisation alone is ~0.3 %)
    assert np.max(np.abs(y - sine(x))) < 0.01 * y_range
    # the curve is found across the whole axis, not only where it is far from the blue one
    assert x.min() < 2.0 and x.max() > 358.0
    assert np.all(np.diff(x) > 0)


def test_colour_mode_recovers_polynomial_on_log_axis(tmp_path):
    png = tmp_path / "poly.png"
    x_cal, y_cal = draw(png, yscale="log", ylim=POLY_YLIM, curves=((poly, "green"),))
    green = np.round(np.array(matplotlib.colors.to_rgb("green")) * 255)
    x, y = digitise_colour(read_image(png), x_cal=x_cal, y_cal=y_cal, rgb=green)
    decades = np.log10(POLY_YLIM[1] / POLY_YLIM[0])
    # 1 % of the axis range, measured in decades on a log axis
    assert np.max(np.abs(np.log10(y) - np.log10(poly(x)))) < 0.01 * decades
    assert x.min() < 2.0 and x.max() > 358.0


def test_crop_excludes_pixels_outside_window(tmp_path):
    png = tmp_path / "sine.png"
    x_cal, y_cal = draw(png)
    image = read_image(png)
    full_x, _ = digitise_colour(image, x_cal=x_cal, y_cal=y_cal, rgb=(255, 0, 0))
    width = image.shape[1]
    x, _ = digitise_colour(image, x_cal=x_cal, y_cal=y_cal, rgb=(255, 0, 0),
                           crop=(0, 0, width // 2, image.shape[0]))
    assert x.max() < x_cal.to_data(width // 2)
    assert x.size < full_x.size


def test_colour_mode_without_matching_pixels_raises(tmp_path):
    png = tmp_path / "sine.png"
    x_cal, y_cal = draw(png)
    with pytest.raises(ValueError, match="no pixel"):
        digitise_colour(read_image(png), x_cal=x_cal, y_cal=y_cal, rgb=(0, 255, 0),
                        tolerance=10)
