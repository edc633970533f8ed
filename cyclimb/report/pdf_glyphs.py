"""Missing glyphs in a compiled PDF: the ``.notdef`` boxes typst draws silently.

typst writes every font as a CID font with 2-byte glyph ids (Identity-H) and a character
that no font covers as glyph 0; `pdf_notdef` counts those ids in the text strings of the
page content streams (`pdf_streams`, image pixels left out).
"""

from __future__ import annotations

import re
import zlib


def pdf_streams(data: bytes, *, images: bool = True) -> list[bytes]:
    """Every Flate-decoded stream of a PDF (those that do not decode are left out);
    ``images=False`` leaves out image XObjects (raw pixels can look like text operators)."""
    out = []
    for m in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        if not images:
            head = data[max(0, m.start() - 600):m.start()]
            if b"/Image" in head[head.rfind(b" obj"):]:
                continue
        try:
            out.append(zlib.decompress(m.group(1)))
        except zlib.error:
            continue
    return out


def _pdf_string_bytes(s: bytes) -> bytes:
    out, i = bytearray(), 0
    while i < len(s):
        c = s[i]
        if c == 0x5C:  # backslash escape
            m = re.match(rb"\\([0-7]{1,3}|.)", s[i:], re.S)
            e = m.group(1)
            out += bytes([int(e, 8)]) if e[:1].isdigit() else \
                {b"n": b"\n", b"r": b"\r", b"t": b"\t", b"b": b"\b", b"f": b"\f"}.get(e, e)
            i += len(m.group(0))
        else:
            out.append(c)
            i += 1
    return bytes(out)


def pdf_notdef(data: bytes) -> int:
    """Glyphs drawn as ``.notdef`` (glyph id 0) in a PDF whose fonts are all Identity-H.

    typst writes every font as a CID font with 2-byte glyph ids, and a character that no
    font covers as glyph 0; this counts the 0x0000 ids in the text strings of the page
    content streams.
    """
    count = 0
    for s in pdf_streams(data, images=False):
        if b"BT" not in s:
            continue
        for text in re.findall(rb"BT(.*?)ET", s, re.S):
            for lit in re.findall(rb"\(((?:\\.|[^\\)])*)\)", text, re.S):
                raw = _pdf_string_bytes(lit)
                count += sum(1 for i in range(0, len(raw) - 1, 2) if raw[i:i + 2] == b"\0\0")
            for hexs in re.findall(rb"<([0-9A-Fa-f\s]+)>", text):
                h = re.sub(rb"\s", b"", hexs)
                count += sum(1 for i in range(0, len(h) - 3, 4) if h[i:i + 4] == b"0000")
    return count
