"""The missing-glyph count reads PDF strings as the plain byte-by-byte reading does.

``reference_*`` below are a direct reading of the PDF syntax (one regular expression per
stream, one escape at a time); the module's faster reading must agree with them on every
string and every stream, the escapes, hex strings, image streams and CR LF line ends
included.
"""

from __future__ import annotations

import random
import re
import zlib

import pytest

from cyclimb.report import pdf_glyphs

NAMED = {b"n": b"\n", b"r": b"\r", b"t": b"\t", b"b": b"\b", b"f": b"\f"}


def reference_string_bytes(s: bytes) -> bytes:
    out, i = bytearray(), 0
    while i < len(s):
        if s[i] == 0x5C:
            m = re.match(rb"\\([0-7]{1,3}|.)", s[i:], re.S)
            e = m.group(1)
            out += bytes([int(e, 8) & 0xFF]) if e[:1] in b"01234567" else NAMED.get(e, e)
            i += len(m.group(0))
        else:
            out.append(s[i])
            i += 1
    return bytes(out)


def reference_streams(data: bytes, *, images: bool = True) -> list[bytes]:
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


def reference_notdef(data: bytes) -> int:
    count = 0
    for s in reference_streams(data, images=False):
        for text in re.findall(rb"BT(.*?)ET", s, re.S):
            for lit in re.findall(rb"\(((?:\\.|[^\\)])*)\)", text, re.S):
                raw = reference_string_bytes(lit)
                count += sum(1 for i in range(0, len(raw) - 1, 2) if raw[i:i + 2] == b"\0\0")
            for hexs in re.findall(rb"<([0-9A-Fa-f\s]+)>", text):
                h = re.sub(rb"\s", b"", hexs)
                count += sum(1 for i in range(0, len(h) - 3, 4) if h[i:i + 4] == b"0000")
    return count


PIECES = [b"\\", b"0", b"7", b"3", b"\0", b"n", b"(", b")", b"a", b"\\0", b"\\000", b"\\12",
          b"8", b"\\\\", b"\\\n", b"\\r", b"\\777", b"\\(", b"\xff"]


def random_string(rng) -> bytes:
    s = b"".join(rng.choice(PIECES) for _ in range(rng.randint(0, 20)))
    if re.search(rb"(?<!\\)(\\\\)*\\\Z", s):  # a lone backslash at the end ends no string
        s = s[:-1]
    return s


def test_string_escapes_resolve_as_the_reference_reads_them():
    rng = random.Random(0)
    for _ in range(5000):
        s = random_string(rng)
        assert pdf_glyphs._pdf_string_bytes(s) == reference_string_bytes(s), s


def random_pdf(rng) -> bytes:
    objects = []
    for _ in range(rng.randint(0, 5)):
        strings = []
        for _ in range(rng.randint(1, 6)):
            if rng.random() < 0.5:
                body = b"".join(rng.choice([b"\0", b"\\000", b"A", b"\\(", b"\\n", b"\\0\\0"])
                                for _ in range(rng.randint(0, 9)))
                strings.append(b"(" + body + b") Tj")
            else:
                digits = b"".join(rng.choice([b"0", b"00", b" ", b"1a", b"F"])
                                  for _ in range(rng.randint(0, 9)))
                strings.append(b"<" + digits + b"> Tj")
        content = zlib.compress(b"BT " + b" ".join(strings) + b" ET")
        image = b"/Subtype/Image" if rng.random() < 0.3 else b""
        objects.append(b"6 0 obj\n<</Length 9" + image + b">>\nstream" +
                       rng.choice([b"\n", b"\r\n"]) + content + rng.choice([b"\n", b"\r\n"]) +
                       b"endstream\nendobj\n" + rng.choice([b"", b"stream", b"x stream\n y"]))
    return b"".join(objects)


@pytest.mark.parametrize("seed", range(4))
def test_streams_and_notdef_count_equal_the_reference(seed):
    rng = random.Random(seed)
    for _ in range(500):
        pdf = random_pdf(rng)
        assert pdf_glyphs.pdf_notdef(pdf) == reference_notdef(pdf)
        for images in (True, False):
            assert pdf_glyphs.pdf_streams(pdf, images=images) == reference_streams(
                pdf, images=images)


def test_counts_zero_glyphs_in_literal_and_hex_strings():
    content = zlib.compress(b"BT (\\000\\000A\0) Tj <0000 0041 0000> Tj (\0) Tj ET")
    pdf = b"1 0 obj\n<</Length 9>>\nstream\n" + content + b"\nendstream\nendobj\n"
    assert pdf_glyphs.pdf_notdef(pdf) == 3  # one literal glyph 0, two hex; "(\0)" is half
