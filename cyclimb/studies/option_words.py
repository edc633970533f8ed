"""The options the thesis leaves open, in words: one vocabulary for every reader.

Each option of :data:`cyclimb.model.params.OPTION_CHOICES` (and each value the printed
equations fix, :data:`~cyclimb.model.params.PRINTED_FIXED`) as a noun phrase
(:data:`OPTION_WORDS`), and each value in the words the thesis would use with the section
or equation it rests on (:data:`VALUE_WORDS`): ``saddle_definition = hip_to_pedal`` is "hip
to pedal surface (section 3.1.7)". The report's pages (:mod:`cyclimb.report.labels`), the
command line's help (:mod:`cyclimb.app.cli`), the text of ``cyclimb fit``
(:mod:`cyclimb.studies.fit`) and the explorer's controls read these words; the code names
stay what the command line, the configuration and the tables use.

Plain data with no imports: the report, which never imports a study to compute, may read
it (pyproject.toml). ``tests/report/test_labels.py`` checks that its options and values are
exactly those of :mod:`cyclimb.model.params`.
"""

from __future__ import annotations

#: Each option in words (a noun phrase, lower case).
OPTION_WORDS: dict[str, str] = {
    "foot_reference": "foot-angle reference",
    "saddle_definition": "saddle-height definition",
    "pedal_load": "horizontal pedal load",
    "travel_direction": "direction of travel",
    "knee_branch": "knee position",
    "com_location": "segment centres of mass",
    "anthropometry": "segment data",
    "quadratic_constant": "constant of the thigh-angle quadratic",
}

#: Each option value in words, with the thesis section or equation it rests on.
VALUE_WORDS: dict[str, dict[str, str]] = {
    "foot_reference": {
        "horizontal": "foot angle from the horizontal (eq. 3.17)",
        "vertical": "foot angle from the vertical (Fig 3.8)",
    },
    "saddle_definition": {
        "vertical": "vertical hip height (Table 4.1)",
        "hypotenuse": "hip to crank axis (section 3.1.7)",
        "hip_to_pedal": "hip to pedal surface (section 3.1.7)",
    },
    "pedal_load": {
        "tangential": "pedal force tangent to the crank (eqs 3.1-3.2)",
        "propulsive": "propulsive load (eq. 3.15)",
        "as_printed": "pedal load as printed (eqs 3.96, 3.104)",
    },
    "travel_direction": {
        "+x": "travel forwards, towards +x (section 1.6)",
        "-x": "travel backwards, towards -x (eqs 3.91b-3.93b)",
    },
    "knee_branch": {
        "plus": "knee in front of the hip-ankle line (+ root of eq. 3.44)",
        "minus": "knee behind the hip-ankle line (- root of eq. 3.44)",
    },
    "com_location": {
        "midpoint": "centres of mass at mid-segment (assumption v)",
        "anthropometric": "centres of mass from the segment data",
    },
    "anthropometry": {
        "winter2009": "segment data of Winter (2009)",
        "deleva1996_male": "segment data of de Leva (1996, male)",
    },
    "quadratic_constant": {
        "eq3.40": "constant of eq. 3.40",
        "eq3.39": "constant of eq. 3.39",
    },
}

#: Short names of the saddle-height definitions, for table cells and legends.
SADDLE_SHORT: dict[str, str] = {
    "vertical": "vertical hip height",
    "hypotenuse": "hip to crank axis",
    "hip_to_pedal": "hip to pedal surface",
}
