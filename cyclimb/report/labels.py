"""The model's options and readings in words, for every page and caption a reader sees.

The words themselves are :mod:`cyclimb.studies.option_words` (one vocabulary for the
report, the command line, ``cyclimb fit`` and the explorer): each option of
:data:`cyclimb.model.params.OPTION_CHOICES` (and each value the printed equations fix,
:data:`~cyclimb.model.params.PRINTED_FIXED`) in the words the thesis would use, with the
section or equation it comes from: ``saddle_definition = hip_to_pedal`` is "hip to pedal
surface (section 3.1.7)". The code names stay what the command line, the configuration and
the tables use; prose uses these words. That module is plain data, the one study module the
report may import (pyproject.toml, the forbidden contract's ``ignore_imports``): changing a
word reruns only what shows it, never a sweep.

`code_identifiers` lists the names a reader should never meet in prose (the option names,
the option values that are not plain words, the field names of a reading label such as
``saddle_pct``), generated from the option names and values; the report's text test
reads it. `plain` rewrites a text's code names in words.
"""

from __future__ import annotations

import re

from cyclimb.studies.option_words import OPTION_WORDS, SADDLE_SHORT, VALUE_WORDS

__all__ = ["OPTION_WORDS", "READING_FIELDS", "SADDLE_SHORT", "VALUE_WORDS", "code_identifiers",
           "identifier_words", "option_words", "options_words", "plain", "reading_words",
           "short_words", "value_words"]

#: Field names of a reading label (``"saddle_definition=vertical; saddle_pct=100"``).
READING_FIELDS: dict[str, str] = {"saddle_pct": "saddle height"}


def option_words(option: str) -> str:
    """``"saddle_definition"`` -> ``"saddle-height definition"``."""
    try:
        return OPTION_WORDS[option]
    except KeyError:
        raise ValueError(f"option={option!r} is not an option; choose one of "
                         f"{', '.join(OPTION_WORDS)}") from None


def value_words(option: str, value: str) -> str:
    """One option value in words: ``("saddle_definition", "hip_to_pedal")`` ->
    ``"hip to pedal surface (section 3.1.7)"``."""
    words = VALUE_WORDS.get(option, {})
    if value not in words:
        raise ValueError(f"{option}={value!r} has no words; known values: "
                         f"{', '.join(words) or 'none (unknown option)'}")
    return words[value]


def short_words(option: str, value: str) -> str:
    """``value_words`` without the thesis source in brackets (for table cells)."""
    if option == "saddle_definition" and value in SADDLE_SHORT:
        return SADDLE_SHORT[value]
    return re.sub(r"\s*\((?:section|eqs?\b|eq\.|Table|Fig|assumption|[+-] root)[^()]*\)$",
                  "", value_words(option, value))


def reading_words(reading: str) -> str:
    """A reading label in words.

    ``"defaults; saddle_pct=100"`` -> ``"default reading, saddle height 100 %"``;
    ``"saddle_definition=vertical; saddle_pct=72"`` -> ``"vertical hip height (Table 4.1),
    saddle height 72 %"``. A part that is not ``option=value`` is kept as it is.
    """
    parts = []
    for part in (p.strip() for p in str(reading).split(";")):
        if not part:
            continue
        if part == "defaults":
            parts.append("default reading")
            continue
        name, eq, value = part.partition("=")
        if eq and name in READING_FIELDS:
            parts.append(f"{READING_FIELDS[name]} {value} %")
        elif eq and name in VALUE_WORDS and value in VALUE_WORDS[name]:
            parts.append(value_words(name, value))
        else:
            parts.append(part)
    return ", ".join(parts) or "default reading"


def options_words(options: str) -> str:
    """An options string (``"foot_reference=vertical;saddle_definition=hip_to_pedal"``)
    in words, one phrase per option, joined by semicolons."""
    out = []
    for part in (p.strip() for p in str(options).split(";") if p.strip()):
        name, _, value = part.partition("=")
        out.append(value_words(name, value) if name in VALUE_WORDS
                   and value in VALUE_WORDS[name] else part)
    return "; ".join(out)


def _plain_word(value: str) -> bool:
    return re.fullmatch(r"[a-z]+", value) is not None


def code_identifiers() -> tuple[str, ...]:
    """Names that are code, not prose: every option name, every option value that is not
    a plain English word (``hip_to_pedal``, ``winter2009``, ``eq3.40``, ``as_printed``)
    and the field names of reading labels. Plain-word values (``vertical``, ``plus``) are
    words in prose too and are not listed."""
    values = {v for vs in VALUE_WORDS.values() for v in vs}
    names = set(VALUE_WORDS) | set(READING_FIELDS)
    names |= {v for v in values if not _plain_word(v) and not v.startswith(("+", "-"))}
    return tuple(sorted(names))


def identifier_words() -> dict[str, str]:
    """Each name of `code_identifiers` in words (option names, values, reading fields)."""
    out = {}
    for option, values in VALUE_WORDS.items():
        for v in values:
            out.setdefault(v, short_words(option, v))
    out.update(OPTION_WORDS)
    out.update(READING_FIELDS)
    return {n: out[n] for n in code_identifiers()}


_ASSIGN = re.compile(r"\b([a-z]+(?:_[a-z0-9]+)+)\s*=\s*(['\"]?)([^'\";,)\s]+)\2")


def plain(text: str) -> str:
    """``text`` with the code names of options in words.

    ``option=value`` and ``option='value'`` become the value in words
    (``pedal_load='propulsive'`` -> ``propulsive load``; ``saddle_pct=100`` -> ``saddle
    height 100 %``); a bare option name or code-like value becomes its words
    (`identifier_words`). Other text is left as it is.
    """
    def assign(m):
        name, value = m.group(1), m.group(3)
        if name in READING_FIELDS:
            return f"{READING_FIELDS[name]} {value} %"
        if name in VALUE_WORDS and value in VALUE_WORDS[name]:
            return short_words(name, value)
        return m.group(0)

    text = _ASSIGN.sub(assign, str(text))
    words = identifier_words()
    pattern = r"(?<![\w/.\-])'?(" + "|".join(
        re.escape(n) for n in sorted(words, key=len, reverse=True)) + r")'?(?![\w])"
    return re.sub(pattern, lambda m: words[m.group(1)], text)
