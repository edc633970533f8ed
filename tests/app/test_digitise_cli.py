"""``cyclimb digitise``: good curves are written with provenance; every bad input exits 2.

The good cases digitise figures drawn by ``tests/evidence/test_digitise.py`` (known curves,
calibration from the axes transform). The battery spoils one input at a time: each must
exit with status 2, print one stderr line naming the input, print no traceback, and leave
the output file as it was (absent, or unchanged when it already existed).
"""

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cyclimb.app.digitise import build_parser, main_digitise
from cyclimb.evidence.reference import load_curve
from tests.app.capture import run_main
from tests.evidence.test_digitise import SINE_YLIM, XLIM, draw, sine


def run(argv):
    return run_main(main_digitise, argv)


def metadata_args(out, date="2024-01-02"):
    return ["--source", "Test figure drawn in tests/evidence/test_digitise.py", "--figure", "1",
            "--panel", "a", "--joint", "knee", "--condition", "analytic sine",
            "--units", "N m", "--sign-convention", "positive = extension",
            "--digitiser", "pytest", "--date", date, "-o", str(out)]


def cal_args(x_cal, y_cal):
    return ["--x-cal", str(x_cal.pixel[0]), str(x_cal.data[0]), str(x_cal.pixel[1]),
            str(x_cal.data[1]),
            "--y-cal", str(y_cal.pixel[0]), str(y_cal.data[0]), str(y_cal.pixel[1]),
            str(y_cal.data[1])]


@pytest.fixture(scope="module")
def figure(tmp_path_factory):
    """A sine figure, its calibration, and clicked points that a perfect click gives."""
    d = tmp_path_factory.mktemp("fig")
    png = d / "sine.png"
    x_cal, y_cal = draw(png)
    x_true = np.array([300.0, 10.0, 90.0, 200.0])  # out of order, as clicks may be
    col = x_cal.pixel[0] + (x_true - XLIM[0]) * np.diff(x_cal.pixel) / np.diff(XLIM)
    row = y_cal.pixel[0] + (sine(x_true) - SINE_YLIM[0]) * np.diff(y_cal.pixel) / np.diff(
        SINE_YLIM)
    clicks = d / "clicks.csv"
    pd.DataFrame({"col_px": col, "row_px": row}).to_csv(clicks, index=False)
    return {"png": png, "x_cal": x_cal, "y_cal": y_cal, "clicks": clicks, "x_true": x_true,
            "dir": d}


def colour_argv(fig, out, *, image=None, cal=None, rgb=("255", "0", "0"), extra=(),
                date="2024-01-02"):
    cal = cal_args(fig["x_cal"], fig["y_cal"]) if cal is None else cal
    return ["colour", str(image or fig["png"]), *cal, "--rgb", *rgb, *extra,
            *metadata_args(out, date)]


def points_argv(fig, out, points):
    return ["points", str(fig["png"]), *cal_args(fig["x_cal"], fig["y_cal"]), "--points",
            str(points), *metadata_args(out)]


def test_colour_writes_valid_curve_with_image_sha256(figure, tmp_path):
    out = tmp_path / "curve.csv"
    code, _, err = run(colour_argv(figure, out))
    assert code == 0 and err == ""
    curve = load_curve(out)  # validates against the schema
    png = figure["png"]
    assert curve.metadata.source_image_sha256 == hashlib.sha256(png.read_bytes()).hexdigest()
    assert curve.metadata.joint == "knee" and curve.metadata.date == "2024-01-02"
    assert curve.metadata.digitiser.startswith("pytest; cyclimb digitise colour")
    errs = np.abs(curve.value - sine(curve.crank_angle_deg))
    assert errs.max() < 0.01 * (SINE_YLIM[1] - SINE_YLIM[0])  # 1 % of the axis range


def test_points_maps_clicked_pixels_exactly(figure, tmp_path):
    out = tmp_path / "curve.csv"
    assert run(points_argv(figure, out, figure["clicks"]))[0] == 0
    curve = load_curve(out)
    x_true = figure["x_true"]
    order = np.argsort(x_true)
    # exact up to float rounding and the CSV's decimal round trip
    np.testing.assert_allclose(curve.crank_angle_deg, x_true[order], atol=1e-9)
    np.testing.assert_allclose(curve.value, sine(x_true[order]), atol=1e-9)


def test_help_states_units_and_defaults():
    parser = build_parser()
    colour_help = parser._subparsers._group_actions[0].choices["colour"].format_help()
    for text in ("[deg]", "[px]", "default: 60", "default: linear", "YYYY-MM-DD", "0-441.7"):
        assert text in colour_help


@pytest.mark.subprocess
def test_installed_script_runs_digitise(figure, tmp_path):
    script = Path(sys.executable).parent / "cyclimb"
    if not script.exists():
        pytest.skip("the cyclimb script is not installed in this environment")
    out = tmp_path / "c.csv"
    argv = colour_argv(figure, out, rgb=("0", "255", "0"))  # no green in the figure
    proc = subprocess.run([str(script), "digitise", *argv], capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and not out.exists()
    assert "no pixel within 60 of RGB (0, 255, 0)" in proc.stderr


# ------------------------------------------------------------------------- the battery
def _bomb(path):
    from PIL import Image

    Image.new("1", (12_000, 12_000)).save(path)  # 144 megapixels in a few kB


def _spoiled_files(d: Path, png: Path):
    """Bad image and points files, made once: name -> path."""
    files = {}
    files["empty.png"] = d / "empty.png"
    files["empty.png"].write_bytes(b"")
    data = png.read_bytes()
    files["truncated.png"] = d / "truncated.png"
    files["truncated.png"].write_bytes(data[: len(data) // 2])
    files["fake.png"] = d / "fake.png"
    files["fake.png"].write_text("this is not an image\n")
    files["bomb.png"] = d / "bomb.png"
    _bomb(files["bomb.png"])
    files["folder"] = d / "a_folder"
    files["folder"].mkdir(exist_ok=True)
    for name, text in {
        "points_empty.csv": "",
        "points_header_only.csv": "col_px,row_px\n",
        "points_one.csv": "col_px,row_px\n100,100\n",
        "points_text.csv": "col_px,row_px\n100,abc\n200,150\n",
        "points_nan.csv": "col_px,row_px\n100,nan\n200,150\n",
        "points_inf.csv": "col_px,row_px\ninf,100\n200,150\n",
        "points_outside.csv": "col_px,row_px\n100,100\n5000,150\n",
        "points_columns.csv": "x,y\n100,100\n200,150\n",
        "points_binary.csv": None,
    }.items():
        files[name] = d / name
        if text is None:
            files[name].write_bytes(b"\xff\xfe\x00\x81" * 40)
        else:
            files[name].write_text(text)
    return files


def _cal(fig, *, x=None, y=None):
    xc, yc = fig["x_cal"], fig["y_cal"]
    xs = x if x is not None else [xc.pixel[0], xc.data[0], xc.pixel[1], xc.data[1]]
    ys = y if y is not None else [yc.pixel[0], yc.data[0], yc.pixel[1], yc.data[1]]
    return ["--x-cal", *map(str, xs), "--y-cal", *map(str, ys)]


def _x(fig, i, v):
    xc = fig["x_cal"]
    vals = [xc.pixel[0], xc.data[0], xc.pixel[1], xc.data[1]]
    vals[i] = v
    return vals


def _y(fig, i, v):
    yc = fig["y_cal"]
    vals = [yc.pixel[0], yc.data[0], yc.pixel[1], yc.data[1]]
    vals[i] = v
    return vals


# id -> (argv builder(fig, files, out), words the one line must contain)
BATTERY = {
    "image_missing": (lambda f, s, o: colour_argv(f, o, image=f["dir"] / "nope.png"),
                      ["image", "nope.png", "no such file"]),
    "image_empty": (lambda f, s, o: colour_argv(f, o, image=s["empty.png"]),
                    ["empty.png", "the file is empty"]),
    "image_truncated": (lambda f, s, o: colour_argv(f, o, image=s["truncated.png"]),
                        ["truncated.png", "cannot decode"]),
    "image_fake": (lambda f, s, o: colour_argv(f, o, image=s["fake.png"]),
                   ["fake.png", "not an image file"]),
    "image_bomb": (lambda f, s, o: colour_argv(f, o, image=s["bomb.png"]),
                   ["bomb.png", "refused"]),
    "image_folder": (lambda f, s, o: colour_argv(f, o, image=s["folder"]),
                     ["a_folder", "not a file"]),
    "points_missing": (lambda f, s, o: points_argv(f, o, f["dir"] / "none.csv"),
                       ["--points", "none.csv", "no such file"]),
    "points_empty": (lambda f, s, o: points_argv(f, o, s["points_empty.csv"]),
                     ["points_empty.csv", "not a readable CSV"]),
    "points_header_only": (lambda f, s, o: points_argv(f, o, s["points_header_only.csv"]),
                           ["points_header_only.csv", "0 point(s)"]),
    "points_one": (lambda f, s, o: points_argv(f, o, s["points_one.csv"]),
                   ["points_one.csv", "1 point(s)"]),
    "points_text": (lambda f, s, o: points_argv(f, o, s["points_text.csv"]),
                    ["points_text.csv line 2", "row_px='abc'"]),
    "points_nan": (lambda f, s, o: points_argv(f, o, s["points_nan.csv"]),
                   ["points_nan.csv line 2", "row_px='nan'"]),
    "points_inf": (lambda f, s, o: points_argv(f, o, s["points_inf.csv"]),
                   ["points_inf.csv line 2", "col_px='inf'"]),
    "points_outside": (lambda f, s, o: points_argv(f, o, s["points_outside.csv"]),
                       ["points_outside.csv line 3", "col_px='5000'", "inside the image"]),
    "points_columns": (lambda f, s, o: points_argv(f, o, s["points_columns.csv"]),
                       ["missing column(s) col_px, row_px"]),
    "points_binary": (lambda f, s, o: points_argv(f, o, s["points_binary.csv"]),
                      ["points_binary.csv"]),
    "tolerance_negative": (lambda f, s, o: colour_argv(f, o, extra=["--tolerance", "-1"]),
                           ["--tolerance -1", "0-441.7"]),
    "tolerance_nan": (lambda f, s, o: colour_argv(f, o, extra=["--tolerance", "nan"]),
                      ["--tolerance nan"]),
    "tolerance_huge": (lambda f, s, o: colour_argv(f, o, extra=["--tolerance", "1e9"]),
                       ["--tolerance 1e+09"]),
    "crop_outside": (lambda f, s, o: colour_argv(f, o, extra=["--crop", "0", "0", "9000", "50"]),
                     ["--crop 0 0 9000 50", "the image is 600 x 400 px"]),
    "crop_empty": (lambda f, s, o: colour_argv(f, o, extra=["--crop", "50", "50", "50", "60"]),
                   ["--crop 50 50 50 60"]),
    "crop_negative": (lambda f, s, o: colour_argv(f, o, extra=["--crop", "-5", "0", "50", "60"]),
                      ["--crop -5 0 50 60"]),
    "colour_absent": (lambda f, s, o: colour_argv(f, o, rgb=("0", "255", "0"),
                                                  extra=["--tolerance", "10"]),
                      ["no pixel within 10 of RGB (0, 255, 0)"]),
    "rgb_300": (lambda f, s, o: colour_argv(f, o, rgb=("300", "0", "0")),
                ["--rgb 300 0 0", "0-255"]),
    "rgb_negative": (lambda f, s, o: colour_argv(f, o, rgb=("-1", "0", "0")),
                     ["--rgb -1 0 0"]),
    "rgb_text": (lambda f, s, o: colour_argv(f, o, rgb=("red", "0", "0")),
                 ["--rgb", "invalid int value: 'red'"]),
    "cal_nan": (lambda f, s, o: colour_argv(f, o, cal=_cal(f, x=_x(f, 1, "nan"))),
                ["--x-cal", "finite"]),
    "cal_inf": (lambda f, s, o: colour_argv(f, o, cal=_cal(f, y=_y(f, 3, "inf"))),
                ["--y-cal", "finite"]),
    "cal_pixel_outside": (lambda f, s, o: colour_argv(f, o, cal=_cal(f, x=_x(f, 2, 5000))),
                          ["--x-cal", "pixel 5000 is outside the image"]),
    "cal_same_pixel": (lambda f, s, o: colour_argv(
        f, o, cal=_cal(f, y=_y(f, 2, f["y_cal"].pixel[0]))), ["--y-cal", "must differ"]),
    "cal_log_negative": (lambda f, s, o: colour_argv(f, o, extra=["--y-scale", "log"]),
                         ["--y-cal", "positive"]),
    "cal_angles_beyond_360": (lambda f, s, o: colour_argv(
        f, o, cal=_cal(f, x=[f["x_cal"].pixel[0], 100, f["x_cal"].pixel[1], 460])),
        ["outside the crank-angle axis 0-360 deg"]),
    "cal_text": (lambda f, s, o: colour_argv(f, o, cal=_cal(f, x=_x(f, 0, "left"))),
                 ["--x-cal", "invalid float value: 'left'"]),
    "date_impossible": (lambda f, s, o: colour_argv(f, o, date="2025-13-45"),
                        ["--date", "'2025-13-45' is not a date YYYY-MM-DD"]),
    "date_format": (lambda f, s, o: colour_argv(f, o, date="2.1.2024"),
                    ["--date", "'2.1.2024'"]),
    "output_folder": (lambda f, s, o: colour_argv(f, o.parent / "a_folder_out"),
                      ["a_folder_out", "is a folder"]),
    "output_device": (lambda f, s, o: colour_argv(f, Path("/dev/null")),
                      ["/dev/null", "is a device"]),
    "output_missing_folder": (lambda f, s, o: colour_argv(f, o.parent / "no" / "curve.csv"),
                              ["-o", "folder", "does not exist"]),
    "output_under_a_file": (lambda f, s, o: colour_argv(f, f["png"] / "curve.csv"),
                            ["-o", "sine.png is a file, not a folder"]),
    "no_mode": (lambda f, s, o: [], ["the following arguments are required: mode"]),
}


@pytest.fixture(scope="module")
def spoiled(figure):
    return _spoiled_files(figure["dir"], figure["png"])


@pytest.mark.parametrize("case", sorted(BATTERY))
@pytest.mark.parametrize("existing", [False, True], ids=["new", "existing"])
def test_bad_input_exits_2_one_line_nothing_written(case, existing, figure, spoiled, tmp_path):
    make_argv, words = BATTERY[case]
    out = tmp_path / "curve.csv"
    (tmp_path / "a_folder_out").mkdir()
    if existing:
        out.write_text("previous content\n")
    code, stdout, err = run(make_argv(figure, spoiled, out))
    assert code == 2, (case, err)
    assert stdout == "" and "Traceback" not in err
    assert err.count("\n") == 1 and err.endswith("\n"), err
    for w in words:
        assert w in err, (w, err)
    if existing:
        assert out.read_text() == "previous content\n"
    else:
        assert not out.exists()
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert leftovers == []  # no temporary file left behind
