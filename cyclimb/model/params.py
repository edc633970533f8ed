"""Model inputs: rider, bicycle and the options the thesis leaves open.

Glossary (thesis symbols, SI units):

- ``H``: rider height [m]; ``M_R``: rider mass [kg] (Table 4.1 rows 1-2).
- ``l_c``: crank length [m]; ``l_x``: horizontal hip offset from the crank axis [m],
  the hip sits at ``(+l_x, l_y)`` as in eq. 3.17 (Table 4.1 rows 3-4).
- ``r_bw``: wheel radius [m]; ``T_wheel``, ``T_cog``: teeth [1]; ``M_B``: bicycle mass [kg];
  ``F_R``: resultant pedal force [N] (Table 4.1 rows 7-11).
- ``g``: gravity [m/s^2] (not stated in the thesis; standard gravity).

Every number comes from ``data/table4_1_parameters.csv`` (Table 4.1) or the cited
anthropometric tables in ``data/``; nothing here is typed in by hand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from cyclimb import io

#: Option values, each with its default per model and a one-line reason.
#: ``None`` in a model column means "fixed by the printed equations" (see OPTION_FIXED).
OPTION_CHOICES: dict[str, tuple[str, ...]] = {
    "foot_reference": ("horizontal", "vertical"),
    "saddle_definition": ("vertical", "hypotenuse", "hip_to_pedal"),
    "pedal_load": ("tangential", "propulsive"),
    "travel_direction": ("+x", "-x"),
    "knee_branch": ("plus", "minus"),
    "com_location": ("midpoint", "anthropometric"),
    "anthropometry": ("winter2009", "deleva1996_male"),
    "quadratic_constant": ("eq3.40", "eq3.39"),
}

#: The rule that picks each model's default for the options the thesis leaves open.
#: :mod:`cyclimb.model.readings` applies steps 2-3 to the options that change the
#: linkage's reach and ``tests/model/test_readings.py`` checks that the defaults below
#: are the ones it picks; the report's model page quotes this text.
DEFAULT_RULE: tuple[str, ...] = (
    "Only readings that a sentence, table, figure or equation of the thesis supports are "
    "candidates; each option value names its source.",
    "Prefer the reading under which more of the thesis's own stated ranges can be "
    "computed: Table 4.1 gives saddle height 72-100 % (row 5), acceleration 0-5 m/s^2 "
    "(row 6) and crank speed 5-130 rpm (row 12). Only the saddle height depends on a "
    "reading (the linkage must close), so this is the share of 72-100 % at which the "
    "linkage closes at all 72 crank angles.",
    "Break a tie by the most literal reading: the one a sentence states in the symbols the "
    "equations use (Table 4.1 row 5 gives l_y itself the values 72-100 %) before one that "
    "must be derived from a sentence (section 3.1.7).",
    "Where no sentence settles a tie, take the physical reason stated with the default.",
)

#: Tie-break order of step 3 of DEFAULT_RULE: option values from the most literal reading
#: of the thesis to the least.
LITERAL_ORDER: dict[str, tuple[str, ...]] = {
    "saddle_definition": ("vertical", "hip_to_pedal", "hypotenuse"),
}

#: Defaults of the ``consistent`` model and why.
CONSISTENT_DEFAULTS: dict[str, tuple[str, str]] = {
    "foot_reference": (
        "vertical",
        "Fig 3.8 and eq. 3.70 take l_f sin q2 as a horizontal distance, so q2 is measured "
        "from the vertical; it also closes the linkage over more of 72-100 % than the "
        "horizontal reference (DEFAULT_RULE step 2)",
    ),
    "saddle_definition": (
        "hip_to_pedal",
        "section 3.1.7 measures saddle height 'from the hip joint to the surface of the "
        "pedal in a straight line' (thesis.md line 742); of the three readings it is the "
        "one under which the linkage closes over most of Table 4.1's 72-100 % "
        "(DEFAULT_RULE step 2: 72-99.46 %, against 72-82.89 % vertical and 72-84.93 % "
        "hypotenuse)",
    ),
    "pedal_load": (
        "tangential",
        "eqs 3.1-3.2 resolve one force F_R, which is then tangent to the crank circle; "
        "M_BR(xdd + mu g) would not depend on F_R or the crank angle",
    ),
    "travel_direction": (
        "+x",
        "the crank turns clockwise from +y (section 1.6) with the power stroke at 0-180 deg "
        "(section 4.1), so the pedal at TDC moves towards +x, the direction of travel",
    ),
    "knee_branch": (
        "plus",
        "the + root of eq. 3.44 puts the knee on the +x (front) side of the hip-ankle line",
    ),
    "com_location": ("midpoint", "assumption (v) of section 3.1.0: the centre of mass is the "
                     "centre of the segment"),
    "anthropometry": ("winter2009", "Dempster's cadaver data as tabulated by Winter (2009), "
                      "the table most used in cycling inverse dynamics"),
    "quadratic_constant": ("eq3.39", "the consistent model solves eq. 3.29 directly"),
}

#: Options that the printed equations fix, with the value they fix and where.
PRINTED_FIXED: dict[str, tuple[str, str]] = {
    "foot_reference": ("horizontal", "eq. 3.17 and 3.82-3.90 put l_f cos q2 on the x axis"),
    "pedal_load": ("as_printed", "eq. 3.104 uses F_R cos q1 at the ankle, eq. 3.96 "
                   "M_BR(xdd + mu g) in F_ax for knee and hip"),
    "travel_direction": ("-x", "eqs 3.91b-3.93b write +m xdd on the force side, i.e. the "
                         "frame accelerates towards -x"),
    "com_location": ("midpoint", "eqs 3.79-3.90 put every centre of mass at l/2"),
}

#: Defaults of the ``printed`` model for the options it leaves open.
PRINTED_DEFAULTS: dict[str, tuple[str, str]] = {
    "saddle_definition": (
        "vertical",
        "Table 4.1 row 5 gives l_y, the symbol of the printed equations, the values "
        "72-100 %, and section 1.6 defines saddle height as that vertical distance; every "
        "reading closes the printed linkage over all of 72-100 %, so the most literal one "
        "is taken (DEFAULT_RULE step 3)",
    ),
    "knee_branch": (
        "minus",
        "eq. 3.44 prints +- with no rule; with the printed A, B, C the + root passes within "
        "|sin(theta2 - theta1)| = 0.011 of the singular Jacobian (eq. 3.53, assumption vi) at "
        "Table 4.1 values, the - root stays above 0.66",
    ),
    "anthropometry": CONSISTENT_DEFAULTS["anthropometry"],
    "quadratic_constant": (
        "eq3.40",
        "eqs 3.40 and 3.43-3.46, which define theta2, use A - C where eq. 3.39 has A - B",
    ),
}

MODELS = ("printed", "consistent")


@dataclass(frozen=True)
class Options:
    """The choices the thesis leaves open; ``None`` takes the model's default.

    Attributes
    ----------
    foot_reference : {'horizontal', 'vertical'}
        Reference of the foot angle q2: eq. 3.17 (horizontal) or Fig 3.8 (vertical).
    saddle_definition : {'vertical', 'hypotenuse', 'hip_to_pedal'}
        Saddle height as l_y / (l_f + l_s + l_t) (Table 4.1, section 1.6), as
        sqrt(l_x^2 + l_y^2) / (l_f + l_s + l_t) (section 3.1.7, hip to crank axis) or as
        sqrt(l_x^2 + (l_y + l_c)^2) / (l_f + l_s + l_t) (section 3.1.7, hip to the pedal
        surface at bottom dead centre); see :data:`cyclimb.model.reach.SADDLE_DEFINITIONS`.
    pedal_load : {'tangential', 'propulsive'}
        Horizontal pedal load F_R cos q1 (eq. 3.1) or M_BR (xdd + mu g) (eq. 3.15).
    travel_direction : {'+x', '-x'}
        Direction the bicycle travels, so the sign of the accelerating-frame term.
    knee_branch : {'plus', 'minus'}
        Root of eq. 3.44.
    com_location : {'midpoint', 'anthropometric'}
        Segment centres of mass at mid-length (assumption v) or from the table.
    anthropometry : {'winter2009', 'deleva1996_male'}
        Table of segment mass, centre-of-mass and radius-of-gyration fractions.
    quadratic_constant : {'eq3.40', 'eq3.39'}
        Printed model only: constant term of the theta2 quadratic.
    """

    foot_reference: str | None = None
    saddle_definition: str | None = None
    pedal_load: str | None = None
    travel_direction: str | None = None
    knee_branch: str | None = None
    com_location: str | None = None
    anthropometry: str | None = None
    quadratic_constant: str | None = None

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if value is not None and value not in OPTION_CHOICES[f.name]:
                raise ValueError(
                    f"option {f.name}={value!r} is not allowed; "
                    f"choose one of {', '.join(OPTION_CHOICES[f.name])}"
                )

    def resolve(self, model: str) -> Options:
        """Fill every ``None`` with the default of ``model``.

        Raises
        ------
        ValueError
            If ``model`` is unknown, or an option the printed equations fix is set to
            another value for ``model='printed'``.
        """
        if model not in MODELS:
            raise ValueError(f"model={model!r} is not allowed; choose one of {', '.join(MODELS)}")
        values = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if model == "consistent":
                values[f.name] = value if value is not None else CONSISTENT_DEFAULTS[f.name][0]
            elif f.name in PRINTED_FIXED:
                fixed, why = PRINTED_FIXED[f.name]
                if value is not None and value != fixed:
                    raise ValueError(
                        f"option {f.name}={value!r} cannot be used with model='printed': "
                        f"the printed equations fix it ({why})"
                    )
                values[f.name] = fixed if fixed in OPTION_CHOICES[f.name] else None
            else:
                values[f.name] = value if value is not None else PRINTED_DEFAULTS[f.name][0]
        return Options(**values)


@dataclass(frozen=True)
class Rider:
    """Rider anthropometry.

    Attributes
    ----------
    H : float
        Height [m], Table 4.1 row 1.
    M_R : float
        Mass [kg], Table 4.1 row 2.
    """

    H: float
    M_R: float


@dataclass(frozen=True)
class Bike:
    """Bicycle geometry and load.

    Attributes
    ----------
    l_c : float
        Crank length [m], Table 4.1 row 3.
    l_x : float
        Horizontal hip to crank-axis distance [m], Table 4.1 row 4.
    r_bw : float
        Wheel radius [m], Table 4.1 row 7.
    T_wheel, T_cog : float
        Chainwheel and rear-cog teeth [1], Table 4.1 rows 8-9.
    M_B : float
        Bicycle mass [kg], Table 4.1 row 10.
    F_R : float
        Resultant pedal force [N], Table 4.1 row 11.
    g : float
        Gravity [m/s^2] (not stated in the thesis).
    """

    l_c: float
    l_x: float
    r_bw: float
    T_wheel: float
    T_cog: float
    M_B: float
    F_R: float
    g: float


#: Allowed ranges of the physical inputs: (low, high, low_inclusive).
RANGES: dict[str, tuple[float, float, bool]] = {
    "H": (1.2, 2.2, True),
    "M_R": (20.0, 250.0, True),
    "l_c": (0.0, 0.5, False),
    "l_x": (-1.0, 1.0, True),
    "r_bw": (0.0, 1.0, False),
    "T_wheel": (0.0, 200.0, False),
    "T_cog": (0.0, 100.0, False),
    "M_B": (0.0, 100.0, True),
    "F_R": (0.0, 5000.0, True),
    "g": (0.0, 30.0, True),
}


UNITS = {"H": "m", "M_R": "kg", "l_c": "m", "l_x": "m", "r_bw": "m", "M_B": "kg", "F_R": "N",
         "g": "m/s^2"}


def check_in_range(name: str, value, low: float, high: float, *, unit: str = "",
                   low_inclusive: bool = True) -> None:
    """Raise ``ValueError`` naming ``name``, the bad value and the allowed range.

    NaN is never in range. ``value`` may be an array; the first bad element is named.
    """
    import numpy as np

    arr = np.asarray(value, dtype=float)
    bad = np.isnan(arr) | (arr > high) | ((arr < low) if low_inclusive else (arr <= low))
    if np.any(bad):
        first = float(arr[bad].flat[0])
        bracket = "[" if low_inclusive else "("
        raise ValueError(f"{name}={first:g} is outside the allowed range "
                         f"{bracket}{low:g}, {high:g}] {unit}".rstrip())


def check_range(name: str, value, unit: str = "") -> None:
    """:func:`check_in_range` with the bounds of ``RANGES[name]``."""
    low, high, inclusive = RANGES[name]
    check_in_range(name, value, low, high, unit=unit, low_inclusive=inclusive)


def _check_all(obj) -> None:
    for f in fields(obj):
        check_range(f.name, getattr(obj, f.name), UNITS.get(f.name, ""))


def _from_table(cls):
    """``cls`` (Rider or Bike) from Table 4.1; a bad row names the file."""
    obj = cls(**io.table4_1_values([f.name for f in fields(cls)]))
    try:
        _check_all(obj)
    except ValueError as err:
        raise io.DataTableError(f"{io.data_dir() / 'table4_1_parameters.csv'}: {err}") from None
    return obj


def thesis_rider() -> Rider:
    """The rider of Table 4.1 (H = 1.78 m, M_R = 75 kg)."""
    return _from_table(Rider)


def thesis_bike() -> Bike:
    """The bicycle and load of Table 4.1."""
    return _from_table(Bike)


N_ANGLES_RANGE = (4, 3600)
"""Allowed crank angles per revolution: at least 4 (the thesis uses 72, section 4.1), at
most 3600 (0.1 deg). At 3600 one ``solve`` needs about 80 MB and the reachable-range scan
(``cyclimb reach``) about 0.6 GB and 10 s; the config schema states the same bounds."""


def check_n_angles(n_angles) -> int:
    """Return ``n_angles`` if it is an integer in :data:`N_ANGLES_RANGE`, else raise.

    Raises
    ------
    ValueError
        ``n_angles=<value> must be an integer in [4, 3600] (crank angles per revolution)``.
    """
    import numbers

    lo, hi = N_ANGLES_RANGE
    ok = isinstance(n_angles, numbers.Integral) and not isinstance(n_angles, bool)
    if not ok or not lo <= n_angles <= hi:
        raise ValueError(f"n_angles={n_angles!r} must be an integer in [{lo}, {hi}] "
                         f"(crank angles per revolution)")
    return int(n_angles)


def option_grid(model: str, names, choices=None) -> list[Options]:
    """Every distinct resolved ``Options`` of ``model`` over the option ``names``.

    ``choices`` maps a name to the values to take (default: all of `OPTION_CHOICES`).
    Values the printed equations fix are skipped (``resolve`` refuses them).
    """
    import itertools

    choices = choices or {}
    out = []
    for values in itertools.product(*(choices.get(n, OPTION_CHOICES[n]) for n in names)):
        try:
            opts = Options(**dict(zip(names, values, strict=True))).resolve(model)
        except ValueError:  # fixed by the printed equations
            continue
        if opts not in out:
            out.append(opts)
    return out


def with_values(obj, **changes):
    """Return a copy of a ``Rider`` or ``Bike`` with ``changes``, range-checked."""
    new = replace(obj, **changes)
    _check_all(new)
    return new


def rpm_to_rad_s(rpm):
    """Crank speed [rpm] to q1_d [rad/s]."""
    return rpm * (2.0 * math.pi / 60.0)
