"""Every option value a reader can meet has words, and the code-name list is built from the
options themselves."""

import pytest

from cyclimb.model.params import OPTION_CHOICES, PRINTED_FIXED
from cyclimb.report import labels


def test_the_options_and_values_are_those_of_the_model():
    """labels holds words for exactly the options and values cyclimb.model.params has."""
    assert set(labels.OPTION_WORDS) == set(OPTION_CHOICES) == set(labels.VALUE_WORDS)
    fixed = {o: {v} for o, (v, _) in PRINTED_FIXED.items() if v not in OPTION_CHOICES[o]}
    for option, values in OPTION_CHOICES.items():
        assert set(labels.VALUE_WORDS[option]) == set(values) | fixed.get(option, set())


def test_every_option_and_value_has_words():
    for option, values in OPTION_CHOICES.items():
        for v in values:
            words = labels.value_words(option, v)
            assert words and "_" not in words, (option, v, words)
    for option, (v, _) in PRINTED_FIXED.items():
        assert labels.value_words(option, v)


def test_reading_words_names_the_thesis_sources():
    assert labels.reading_words("defaults; saddle_pct=100") == \
        "default reading, saddle height 100 %"
    assert labels.reading_words("saddle_definition=hip_to_pedal; saddle_pct=72") == \
        "hip to pedal surface (section 3.1.7), saddle height 72 %"
    assert "_" not in labels.options_words(
        "foot_reference=vertical;saddle_definition=hip_to_pedal;anthropometry=winter2009")


def test_code_identifiers_come_from_the_options():
    ids = set(labels.code_identifiers())
    assert {"saddle_definition", "hip_to_pedal", "winter2009", "deleva1996_male", "eq3.40",
            "as_printed", "saddle_pct"} <= ids
    assert not {"vertical", "plus", "midpoint"} & ids  # plain words stay words
    assert set(OPTION_CHOICES) <= ids
    assert set(labels.identifier_words()) == ids
    assert all("_" not in w for w in labels.identifier_words().values())


def test_plain_rewrites_code_names_and_leaves_paths():
    assert labels.plain("used only with pedal_load='propulsive'") == \
        "used only with propulsive load"
    assert labels.plain("(consistent, hip_to_pedal) at saddle_pct=100") == \
        "(consistent, hip to pedal surface) at saddle height 100 %"
    assert labels.plain("option quadratic_constant: 'eq3.40'") == \
        "option constant of the thigh-angle quadratic: constant of eq. 3.40"
    path = "results/claims/reading_sensitivity.csv and data/claims_README.md"
    assert labels.plain(path) == path


def test_unknown_value_names_the_known_ones():
    with pytest.raises(ValueError, match="hip_to_pedal"):
        labels.value_words("saddle_definition", "diagonal")
