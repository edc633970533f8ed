"""Missing glyphs in a compiled PDF: the ``.notdef`` boxes typst draws silently.

typst writes every font as a CID font with 2-byte glyph ids (Identity-H) and a character
that no font covers as glyph 0; `pdf_notdef` counts those ids in the text strings of the
page content streams (`pdf_streams`, image pixels left out).
"""

from __future__ import annotations

import re
import zlib

import numpy as np

_STREAM = re.compile(rb"stream\r?\n")


def pdf_streams(data: bytes, *, images: bool = True) -> list[bytes]:
    """Every Flate-decoded stream of a PDF (those that do not decode are left out);
    ``images=False`` leaves out image XObjects (raw pixels can look like text operators).

    A stream's body runs from ``stream`` and its line end to the first line end followed
    by ``endstream``."""
    out, pos = [], 0
    while (m := _STREAM.search(data, pos)) is not None:
        end = data.find(b"\nendstream", m.end())
        if end < 0:
            break
        body_end = end - 1 if end > m.end() and data[end - 1] == 0x0D else end
        pos = end + len(b"\nendstream")
        if not images:
            head = data[max(0, m.start() - 600):m.start()]
            if b"/Image" in head[head.rfind(b" obj"):]:
                continue
        try:
            out.append(zlib.decompress(data[m.end():body_end]))
        except zlib.error:
            continue
    return out


#: The pieces of a PDF literal string's body: a backslash escape (up to three octal
#: digits, or one byte), or a run of other bytes.
_PIECES = re.compile(rb"\\(?:[0-7]{1,3}|.)|[^\\]+", re.S)
_NAMED = {b"n": b"\n", b"r": b"\r", b"t": b"\t", b"b": b"\b", b"f": b"\f"}
#: The byte each escape stands for: ``\\ddd`` octal (high bits dropped), ``\\n`` etc.,
#: else the escaped byte itself.
_UNESCAPED = {
    **{b"\\" + bytes([c]): _NAMED.get(bytes([c]), bytes([c])) for c in range(256)},
    **{b"\\" + oct(v)[2:].zfill(w).encode(): bytes([v & 0xFF]) for w in (1, 2, 3)
       for v in range(8 ** w)},
}


def _pdf_string_bytes(s: bytes) -> bytes:
    """The bytes of a PDF literal string's body ``s`` (its escapes resolved)."""
    pieces = _PIECES.findall(s)
    return b"".join(map(_UNESCAPED.get, pieces, pieces))  # a run of bytes is itself


def _count_units(parts: list[bytes], unit: bytes) -> int:
    """How many aligned ``unit``-long pieces of the ``parts`` equal ``unit``, each part
    read from its start (a trailing partial piece left out)."""
    width = len(unit)
    joined = b"".join(p[:len(p) - len(p) % width] for p in parts)
    dtype = {2: "<u2", 4: "<u4"}[width]
    pieces = np.frombuffer(joined, dtype=dtype)
    return int(np.count_nonzero(pieces == int.from_bytes(unit, "little")))


def pdf_notdef(data: bytes) -> int:
    """Glyphs drawn as ``.notdef`` (glyph id 0) in a PDF whose fonts are all Identity-H.

    typst writes every font as a CID font with 2-byte glyph ids, and a character that no
    font covers as glyph 0; this counts the 0x0000 ids in the text strings of the page
    content streams (literal strings: two zero bytes; hex strings: the digits ``0000``).
    """
    literals, hexes = [], []
    for s in pdf_streams(data, images=False):
        if b"BT" not in s:
            continue
        for text in re.findall(rb"BT(.*?)ET", s, re.S):
            literals += [_pdf_string_bytes(lit) for lit in
                         re.findall(rb"\(((?:\\.|[^\\)])*)\)", text, re.S)]
            hexes += [re.sub(rb"\s", b"", h) for h in re.findall(rb"<([0-9A-Fa-f\s]+)>", text)]
    return _count_units(literals, b"\0\0") + _count_units(hexes, b"0000")
