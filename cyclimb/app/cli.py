"""Command line: ``cyclimb moments``, ``cyclimb reach``, ``cyclimb digitise``, ``cyclimb fit``.

Every option documents its unit and default in ``--help``. Bad values (an option out of
its range, a saddle height below the crank circle or out of reach, a data table with a bad
row) are rejected before any computation with exit status 2 and one line on stderr naming
the option or the file, line and value; no traceback and no warning reaches the terminal.
"""

from __future__ import annotations

import argparse
import errno
import functools
import os
import sys
import warnings
from dataclasses import replace

import numpy as np

from cyclimb import model as model_mod
from cyclimb.model import reach
from cyclimb.model.params import (
    CONSISTENT_DEFAULTS,
    MODELS,
    N_ANGLES_RANGE,
    OPTION_CHOICES,
    PRINTED_DEFAULTS,
    PRINTED_FIXED,
    Options,
    check_n_angles,
    thesis_bike,
    thesis_rider,
    with_values,
)
from cyclimb.model.reach import SADDLE_DEFINITIONS
from cyclimb.studies.option_words import OPTION_WORDS, VALUE_WORDS


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (``prog: error: ...``), exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())}\n")

    def _print_message(self, message, file=None):
        if message:  # argparse's own would drop a write error (a full or closed stdout)
            (file or sys.stderr).write(message)


def angles_arg(text: str) -> int:
    """``--angles``: an integer in :data:`cyclimb.model.params.N_ANGLES_RANGE`."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    try:
        return check_n_angles(value)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None

def option_help(name: str) -> str:
    """``--help`` of option ``name``: the option and each value in words
    (:mod:`cyclimb.studies.option_words`)."""
    values = ", ".join(f"{v} = {VALUE_WORDS[name][v]}" for v in OPTION_CHOICES[name])
    return f"{OPTION_WORDS[name]}: {values}"


def _default_text(name):
    c = CONSISTENT_DEFAULTS[name][0]
    if name in PRINTED_FIXED:
        p = f"fixed to {PRINTED_FIXED[name][0]}"
    else:
        p = PRINTED_DEFAULTS[name][0]
    return f"default: consistent={c}, printed={p}"


def add_model_arguments(p: argparse.ArgumentParser, *, conditions=True) -> None:
    """Options shared by the subcommands: model, options, rider and bicycle."""
    p.add_argument("--model", choices=MODELS, default="consistent",
                   help="equations: as printed or the consistent re-derivation "
                        "(default: consistent)")
    for name, choices in OPTION_CHOICES.items():
        p.add_argument("--" + name.replace("_", "-"), dest=name, choices=choices, default=None,
                       help=f"{option_help(name)} ({_default_text(name)})")
    try:
        rider, bike = thesis_rider(), thesis_bike()
    except ValueError as err:  # a bad data table: reported by main() as one line
        raise _DataError(str(err)) from None
    p.add_argument("--height", type=float, default=rider.H,
                   help=f"rider height H [m] (default {rider.H}, Table 4.1)")
    p.add_argument("--mass", type=float, default=rider.M_R,
                   help=f"rider mass M_R [kg] (default {rider.M_R}, Table 4.1)")
    p.add_argument("--force", type=float, default=bike.F_R,
                   help=f"resultant pedal force F_R [N] (default {bike.F_R}, Table 4.1)")
    p.add_argument("--crank", type=float, default=bike.l_c,
                   help=f"crank length l_c [m] (default {bike.l_c}, Table 4.1)")
    p.add_argument("--hip-offset", type=float, default=bike.l_x,
                   help=f"horizontal hip offset l_x [m] (default {bike.l_x}, Table 4.1)")
    lo, hi = N_ANGLES_RANGE
    p.add_argument("--angles", type=angles_arg, default=72,
                   help=f"crank angles per revolution (default 72, section 4.1; allowed "
                        f"[{lo}, {hi}])")
    if conditions:
        p.add_argument("--rpm", type=float, default=64.0,
                       help="crank speed [rpm] (default 64; allowed (0, 300])")
        p.add_argument("--accel", type=float, default=0.0,
                       help="bicycle acceleration [m/s^2] (default 0; allowed [-10, 10])")
        ranges = "; ".join(f"{m} {default_usable_range(m)}" for m in MODELS).replace("%", "%%")
        p.add_argument("--saddle", type=float, default=75.0,
                       help=f"saddle height [%% of l_f+l_s+l_t] (default 75; allowed (0, 200] "
                            f"where the linkage closes with the hip above the crank circle, "
                            f"l_y > l_c; for the Table 4.1 rider with the default options: "
                            f"{ranges}; `cyclimb reach` gives the range for other options)")
        p.add_argument("--mu", type=float, default=0.0,
                       help="friction coefficient [1] (default 0, not given in the thesis; "
                            "allowed [0, 1])")


def default_usable_range(model: str) -> reach.ReachRange:
    """:func:`cyclimb.model.usable_saddle` of the Table 4.1 rider, default options."""
    return _usable(model, Options().resolve(model), thesis_rider(), thesis_bike(), 72)


@functools.lru_cache(maxsize=64)
def _usable(model, opts, rider, bike, n_angles) -> reach.ReachRange:
    return model_mod.usable_saddle(model, opts, rider, bike, n_angles=n_angles)


def rider_bike_options(args):
    """Rider, Bike and Options from parsed arguments (range-checked)."""
    rider = with_values(thesis_rider(), H=args.height, M_R=args.mass)
    bike = with_values(thesis_bike(), F_R=args.force, l_c=args.crank, l_x=args.hip_offset)
    opts = Options(**{name: getattr(args, name) for name in OPTION_CHOICES})
    return rider, bike, opts


class _DataError(ValueError):
    """A data table cannot be read (raised while building the parser)."""


def lowest_saddle(args, rider, bike, opts) -> float:
    """Physical lower bound of the saddle height [%]: l_y > l_c.

    See :func:`cyclimb.model.reach.crank_circle_saddle_pct`.
    """
    resolved = opts.resolve(args.model)
    seg = model_mod.geometry(rider, bike, resolved)
    return float(reach.crank_circle_saddle_pct(L=seg.L, l_c=bike.l_c, l_x=bike.l_x,
                                               saddle_definition=resolved.saddle_definition))


def cmd_moments(args) -> int:
    rider, bike, opts = rider_bike_options(args)
    model_mod.check_condition("saddle_pct", args.saddle)
    resolved = opts.resolve(args.model)
    usable = _usable(args.model, resolved, rider, bike, args.angles)
    if not usable.contains(args.saddle):
        low = lowest_saddle(args, rider, bike, opts)
        why = (f"is below the crank circle: the saddle must be higher above the crank axis "
               f"than the crank is long (l_y > l_c = {bike.l_c:g} m), above {low:.2f} % here"
               if args.saddle <= low else "cannot close the linkage")
        raise ValueError(f"saddle_pct={args.saddle:g} {why}. Reachable range under these "
                         f"options: {usable} (`cyclimb reach` with the same options)")
    res = model_mod.solve(args.rpm, args.accel, args.saddle, args.mu, model=args.model,
                          options=opts, rider=rider, bike=bike, n_angles=args.angles)
    df = res.to_frame()
    cols = ["crank_angle_deg", "ankle_Nm", "knee_Nm", "hip_Nm"]
    cols += [c for c in df.columns if c.endswith("_Nm") and c not in cols]
    sys.stdout.write(df[cols].to_csv(index=False, float_format="%.6g", lineterminator="\n"))
    return 0


def cmd_reach(args) -> int:
    rider, bike, opts = rider_bike_options(args)
    resolved = opts.resolve(args.model)
    closing = model_mod.reachable_saddle(args.model, resolved, rider, bike,
                                         n_angles=args.angles)
    usable = _usable(args.model, resolved, rider, bike, args.angles)
    relation, source = SADDLE_DEFINITIONS[resolved.saddle_definition]
    low = lowest_saddle(args, rider, bike, opts)
    print(f"model={args.model} saddle_definition={resolved.saddle_definition} "
          f"foot_reference={resolved.foot_reference} knee_branch={resolved.knee_branch}")
    print(f"saddle height: {relation} ({source})")
    print(f"reachable saddle height: {usable} (what `cyclimb moments --saddle` and the "
          f"pipeline accept: the linkage closes and the hip is above the crank circle)")
    print(f"the linkage closes at: {closing}")
    print(f"physical lower bound: {low:.2f} % (hip above the crank circle, l_y > l_c)")
    print("every reading of saddle height, other options as above (reachable; closes at):")
    for name in OPTION_CHOICES["saddle_definition"]:
        other = replace(resolved, saddle_definition=name)
        u = model_mod.usable_saddle(args.model, other, rider, bike, n_angles=args.angles)
        r = model_mod.reachable_saddle(args.model, other, rider, bike, n_angles=args.angles)
        mark = "  (this run)" if name == resolved.saddle_definition else ""
        print(f"  {name:<13}{SADDLE_DEFINITIONS[name][0]:<80}{u}; closes at {r}{mark}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="cyclimb",
        description="Five-bar inverse dynamics of the cycling lower limb (thesis chapter 3).")
    sub = parser.add_subparsers(dest="command", required=True,
                                parser_class=OneLineParser)
    p = sub.add_parser("moments", help="joint moments over one revolution as CSV on stdout")
    add_model_arguments(p)
    p.set_defaults(func=cmd_moments)
    p = sub.add_parser("reach", help="reachable saddle-height range for the chosen options")
    add_model_arguments(p, conditions=False)
    p.set_defaults(func=cmd_reach)
    sub.add_parser("digitise", help="digitise a curve from a figure image (see digitise --help)",
                   add_help=False)
    sub.add_parser("fit", help="one rider: reach, moments and bike-fit rules (see fit --help)",
                   add_help=False)
    return parser


class StdoutError(OSError):
    """Standard output cannot be written (full, closed or a broken pipe)."""


class _GuardedStdout:
    """Standard output whose write errors become :class:`StdoutError`."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as err:
            raise StdoutError(err.errno, err.strerror) from None

    def flush(self):
        try:
            self._stream.flush()
        except OSError as err:
            raise StdoutError(err.errno, err.strerror) from None

    def __getattr__(self, name):
        return getattr(self._stream, name)


def _silence_stdout() -> None:
    """Point file descriptor 1 at /dev/null so the interpreter's final flush cannot fail."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.__stdout__.fileno())
        os.close(devnull)
    except (OSError, AttributeError, ValueError):
        pass


def main(argv=None) -> int:
    """Entry point of the installed ``cyclimb`` script; returns the exit status.

    Bad input: one line on stderr, status 2. Standard output that cannot be written (a full
    disk, ``/dev/full``, a closed descriptor) or a destination that cannot be: one line,
    status 1. A reader that stops early (``cyclimb moments | head``) ends it quietly, 0.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    command = " ".join(argv[:1]) if argv and not argv[0].startswith("-") else ""
    prog = f"cyclimb {command}".strip()
    real = sys.stdout
    if real is None:  # started with stdout closed (`>&-`)
        print(f"{prog}: error: cannot write to standard output: it is closed", file=sys.stderr)
        return 1
    sys.stdout = _GuardedStdout(real)
    try:
        try:
            with np.errstate(all="ignore"), warnings.catch_warnings():
                # floating-point edge cases at unreachable angles are masked, never printed
                warnings.simplefilter("ignore", RuntimeWarning)
                status = _run(argv)
        except SystemExit:  # argparse after --help or an error: what it printed must arrive
            sys.stdout.flush()
            raise
        sys.stdout.flush()
        return status
    except StdoutError as err:
        if real is sys.__stdout__:
            _silence_stdout()
        if err.errno == errno.EPIPE:  # the reader has what it wanted
            return 0
        print(f"{prog}: error: cannot write to standard output: {err.strerror}",
              file=sys.stderr)
        return 1
    except OSError as err:  # a file the command writes: full disk, no permission, ...
        print(f"{prog}: error: {' '.join(str(err).split())}", file=sys.stderr)
        return 1
    finally:
        sys.stdout = real


def _option_value(argv, name):
    """The value of option ``name`` in ``argv`` (``--name X`` or ``--name=X``), else None."""
    for i, arg in enumerate(argv):
        if arg == name and i + 1 < len(argv):
            return argv[i + 1]
        if arg.startswith(name + "="):
            return arg.split("=", 1)[1]
    return None


def _run(argv) -> int:
    if argv and argv[0] == "digitise":
        from cyclimb.app.digitise import main_digitise

        return main_digitise(argv[1:])
    if argv and argv[0] == "fit":
        from cyclimb.app.fit_command import main_fit
        from cyclimb.io.files import UnsafeDestinationError, check_destination

        try:
            plot = _option_value(argv[1:], "--plot")
            if plot:
                check_destination(plot)  # before any work
            return main_fit(argv[1:])
        except UnsafeDestinationError as err:  # --plot names a folder, device or no folder
            print(f"cyclimb fit: error: --plot {' '.join(str(err).split())}", file=sys.stderr)
            return 2
    command = argv[0] if argv and not argv[0].startswith("-") else ""
    try:
        args = build_parser().parse_args(argv)
        return args.func(args)
    except StdoutError:
        raise
    except (ValueError, OSError) as err:  # bad input: one clear line, no traceback
        text = " ".join(str(err).split())
        print(f"cyclimb {command}: error: {text}".replace("cyclimb : ", "cyclimb: "),
              file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
