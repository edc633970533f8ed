"""``cyclimb digitise``: a published curve from an image of its figure, into a reference CSV.

The command line around :mod:`cyclimb.evidence.digitise` (calibration, colour mask,
clicked points). Every input is checked before anything is written: the image (a file
PIL can decode completely, at most :data:`MAX_PIXELS` pixels), the points CSV (columns
``col_px,row_px``, finite numbers, at least two rows, inside the image), the calibration
(finite, two distinct pixels inside the image, two distinct values, positive on a log
axis), the colour (0-255 per channel, present in the searched window), the tolerance
(0 to the largest RGB distance), the crop (a non-empty window inside the image), the date
(a real calendar date) and the output (a file path, not a folder). A bad input exits with
status 2 and one line on stderr naming it; the output file is written (atomically) only
when the whole curve is finite, inside the axes' 0-360 deg and valid against
``data/reference_curves/schema.json``.
"""

from __future__ import annotations

import argparse
import datetime
import math
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from cyclimb.evidence.digitise import (
    AxisCalibration,
    curve_frame,
    digitise_colour,
    digitise_points,
)
from cyclimb.evidence.reference import CurveMetadata, ReferenceCurveError
from cyclimb.io.files import atomic_path, check_destination, sha256

MAX_PIXELS = 50_000_000
"""Largest image accepted [pixels] (a 50-megapixel scan; a printed figure scanned at 600 dpi
is under 20 megapixels). Larger files, e.g. decompression bombs, are refused unread."""

MAX_RGB_DISTANCE = math.sqrt(3) * 255.0
"""Largest Euclidean distance between two RGB colours (0-255 per channel), 441.67."""


class DigitiseInputError(ValueError):
    """A bad input of ``cyclimb digitise``; the message is one line naming it."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())}\n")


def read_image_checked(path: Path) -> np.ndarray:
    """Decode the whole image as uint8 RGB, shape (H, W, 3); any failure is one line.

    Raises
    ------
    DigitiseInputError
        Missing file, a folder, an empty, truncated or non-image file, or more than
        :data:`MAX_PIXELS` pixels.
    """
    from PIL import Image, UnidentifiedImageError

    if not path.exists():
        raise DigitiseInputError(f"image {path}: no such file")
    if not path.is_file():
        raise DigitiseInputError(f"image {path}: not a file")
    if path.stat().st_size == 0:
        raise DigitiseInputError(f"image {path}: the file is empty")
    limit = Image.MAX_IMAGE_PIXELS
    try:
        Image.MAX_IMAGE_PIXELS = MAX_PIXELS
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(path) as im:
                w, h = im.size
                if w * h > MAX_PIXELS:
                    raise DigitiseInputError(f"image {path}: {w} x {h} pixels is more than "
                                             f"{MAX_PIXELS} (a decompression bomb?)")
                im.load()  # decode it all now: a truncated file fails here, not later
                return np.asarray(im.convert("RGB"))
    except (Image.DecompressionBombError, Image.DecompressionBombWarning) as err:
        raise DigitiseInputError(f"image {path}: refused, {err}") from None
    except UnidentifiedImageError:
        raise DigitiseInputError(f"image {path}: not an image file PIL can read") from None
    except (OSError, SyntaxError, ValueError) as err:  # truncated or corrupt data
        if isinstance(err, DigitiseInputError):
            raise
        raise DigitiseInputError(f"image {path}: cannot decode it ({err})") from None
    finally:
        Image.MAX_IMAGE_PIXELS = limit


def read_points_checked(path: Path, shape) -> np.ndarray:
    """Clicked points ``(col, row)`` [px], shape (n, 2), every one inside the image."""
    if not path.is_file():
        raise DigitiseInputError(f"--points {path}: no such file")
    try:
        frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    except (pd.errors.EmptyDataError, pd.errors.ParserError, UnicodeDecodeError) as err:
        reason = " ".join(str(err).split())
        raise DigitiseInputError(f"--points {path}: not a readable CSV ({reason})") from None
    missing = {"col_px", "row_px"} - set(frame.columns)
    if missing:
        raise DigitiseInputError(f"--points {path}: missing column(s) "
                                 f"{', '.join(sorted(missing))}")
    if len(frame) < 2:
        raise DigitiseInputError(f"--points {path}: {len(frame)} point(s); a curve needs two")
    height, width = shape[:2]
    out = []
    for col, size in (("col_px", width), ("row_px", height)):
        values = pd.to_numeric(frame[col], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(values) | (values < -0.5) | (values > size - 0.5)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise DigitiseInputError(f"--points {path} line {i + 2}: {col}="
                                     f"{frame[col].iloc[i]!r} is not a number inside the "
                                     f"image (-0.5 to {size - 0.5:g} px)")
        out.append(values)
    return np.stack(out, axis=-1)


def calibration(values, scale, name, size) -> AxisCalibration:
    """Axis calibration from ``PIXEL1 VALUE1 PIXEL2 VALUE2``; pixels inside the image."""
    p0, d0, p1, d1 = values
    if not all(math.isfinite(v) for v in values):
        raise DigitiseInputError(f"--{name}-cal {' '.join(f'{v:g}' for v in values)}: "
                                 f"every value must be a finite number")
    for p in (p0, p1):
        if not -0.5 <= p <= size - 0.5:
            raise DigitiseInputError(f"--{name}-cal: pixel {p:g} is outside the image "
                                     f"(-0.5 to {size - 0.5:g} px)")
    try:
        return AxisCalibration(pixel=(p0, p1), data=(d0, d1), scale=scale)
    except ValueError as err:
        raise DigitiseInputError(f"--{name}-cal: {err}") from None


def check_options(args, shape) -> None:
    """Colour, tolerance and crop against the image of ``shape`` (H, W, 3)."""
    height, width = shape[:2]
    if args.mode != "colour":
        return
    if any(not 0 <= c <= 255 for c in args.rgb):
        raise DigitiseInputError(f"--rgb {' '.join(map(str, args.rgb))}: each channel must be "
                                 f"0-255")
    if not 0 <= args.tolerance <= MAX_RGB_DISTANCE:  # False for NaN
        raise DigitiseInputError(f"--tolerance {args.tolerance:g}: must be 0-"
                                 f"{MAX_RGB_DISTANCE:.1f} (Euclidean RGB distance)")
    if args.crop is not None:
        c0, r0, c1, r1 = args.crop
        if not (0 <= c0 < c1 <= width and 0 <= r0 < r1 <= height):
            raise DigitiseInputError(
                f"--crop {c0} {r0} {c1} {r1}: need 0 <= COL0 < COL1 <= {width} and "
                f"0 <= ROW0 < ROW1 <= {height} (the image is {width} x {height} px)")


def iso_date(text: str) -> str:
    """``--date``: a real calendar date written YYYY-MM-DD."""
    try:
        if len(text) != 10:
            raise ValueError
        return datetime.date.fromisoformat(text).isoformat()
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a date YYYY-MM-DD") from None


def build_parser() -> argparse.ArgumentParser:
    """Argument parser of ``cyclimb digitise``."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("image", type=Path, help="figure image (PNG, JPEG, TIFF...)")
    cal = common.add_argument_group("axis calibration (pixel centres; row 0 = top of image)")
    cal.add_argument("--x-cal", nargs=4, type=float, required=True,
                     metavar=("COL1", "X1", "COL2", "X2"),
                     help="two points on the x axis: pixel column [px] and crank angle "
                          "[deg] of each, e.g. --x-cal 81 0 561 360")
    cal.add_argument("--y-cal", nargs=4, type=float, required=True,
                     metavar=("ROW1", "Y1", "ROW2", "Y2"),
                     help="two points on the y axis: pixel row [px] and value [in --units] "
                          "of each")
    cal.add_argument("--x-scale", choices=("linear", "log"), default="linear",
                     help="x axis scale (default: linear)")
    cal.add_argument("--y-scale", choices=("linear", "log"), default="linear",
                     help="y axis scale (default: linear)")
    meta = common.add_argument_group("provenance (written to every row of the output)")
    meta.add_argument("--source", required=True,
                      help="full citation of the publication, e.g. 'Redfield R, Hull ML "
                           "(1986) J Biomech 19:317-329'")
    meta.add_argument("--figure", required=True, help="figure number as printed in the source")
    meta.add_argument("--panel", default="", help="panel label (default: none)")
    meta.add_argument("--joint", required=True, choices=("ankle", "knee", "hip"))
    meta.add_argument("--condition", required=True,
                      help="condition of this curve, e.g. 'constant cadence 80 rpm'")
    meta.add_argument("--units", required=True, help="units of the y axis, e.g. 'N m'")
    meta.add_argument("--sign-convention", required=True,
                      help="meaning of positive values in the source, or 'not stated'")
    meta.add_argument("--digitiser", required=True,
                      help="person who digitised (the tool is appended)")
    meta.add_argument("--date", type=iso_date, default=datetime.date.today().isoformat(),
                      help="date of digitising, YYYY-MM-DD (default: today)")
    common.add_argument("-o", "--output", type=Path, required=True,
                        help="output CSV, e.g. data/reference_curves/digitised/<id>.csv")

    parser = _Parser(
        prog="cyclimb digitise",
        description="Digitise a curve from a figure image into a reference-curve CSV "
                    "(data/reference_curves/schema.json), recording the image's sha256.")
    sub = parser.add_subparsers(dest="mode", required=True, parser_class=_Parser)
    colour = sub.add_parser("colour", parents=[common], prog="cyclimb digitise colour",
                            help="trace pixels of one colour, one sample per image column")
    colour.add_argument("--rgb", nargs=3, type=int, required=True, metavar=("R", "G", "B"),
                        help="curve colour, 0-255 per channel")
    colour.add_argument("--tolerance", type=float, default=60.0,
                        help="largest Euclidean RGB distance (0-255 per channel) counted as "
                             "the curve colour, 0-441.7 (default: 60)")
    colour.add_argument("--crop", nargs=4, type=int, metavar=("COL0", "ROW0", "COL1", "ROW1"),
                        help="search only col0 <= col < col1, row0 <= row < row1 [px] "
                             "(default: whole image)")
    points = sub.add_parser("points", parents=[common], prog="cyclimb digitise points",
                            help="map clicked pixel coordinates to data")
    points.add_argument("--points", type=Path, required=True,
                        help="CSV with columns col_px,row_px [px], one clicked point per row")
    return parser


def _curve(args) -> pd.DataFrame:
    """The validated curve table of ``args``; raises DigitiseInputError or ReferenceCurveError."""
    try:
        check_destination(args.output)
    except OSError as err:
        raise DigitiseInputError(f"-o {err}") from None
    image = read_image_checked(args.image)
    x_cal = calibration(args.x_cal, args.x_scale, "x", image.shape[1])
    y_cal = calibration(args.y_cal, args.y_scale, "y", image.shape[0])
    check_options(args, image.shape)
    if args.mode == "colour":
        x, y = digitise_colour(image, x_cal=x_cal, y_cal=y_cal, rgb=args.rgb,
                               tolerance=args.tolerance, crop=args.crop)
        tool = f"cyclimb digitise colour (rgb {tuple(args.rgb)}, tolerance {args.tolerance:g})"
    else:
        x, y = digitise_points(read_points_checked(args.points, image.shape), x_cal=x_cal,
                               y_cal=y_cal)
        tool = f"cyclimb digitise points ({args.points.name})"
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    bad = ~(np.isfinite(x) & np.isfinite(y))
    if bad.any():
        raise DigitiseInputError(f"{int(bad.sum())} of {x.size} samples map to no finite value "
                                 f"(check --x-cal, --y-cal and the axis scales)")
    outside = (x < 0) | (x > 360)
    if outside.any():
        raise DigitiseInputError(
            f"{int(outside.sum())} of {x.size} samples fall outside the crank-angle axis "
            f"0-360 deg (from {x.min():.4g} to {x.max():.4g} deg): crop to the axes or check "
            f"--x-cal")
    metadata = CurveMetadata(
        source=args.source, figure=args.figure, panel=args.panel, joint=args.joint,
        condition=args.condition, units=args.units, sign_convention=args.sign_convention,
        digitiser=f"{args.digitiser}; {tool}", date=args.date,
        source_image_sha256=sha256(args.image),
    )
    return curve_frame(x, y, metadata)


def main_digitise(argv=None) -> int:
    """Entry point of ``cyclimb digitise``; returns the exit status (2 on bad input).

    Parameters
    ----------
    argv : list of str, optional
        Arguments after ``digitise``; ``sys.argv[1:]`` if omitted.
    """
    args = build_parser().parse_args(argv)
    try:
        frame = _curve(args)
        with atomic_path(args.output) as tmp:
            frame.to_csv(tmp, index=False, lineterminator="\n")
    except (DigitiseInputError, ReferenceCurveError, ValueError, OSError) as err:
        print(f"cyclimb digitise {args.mode}: error: {' '.join(str(err).split())}",
              file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main_digitise())
