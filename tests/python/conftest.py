"""What the module's tests share: one renderer for the session (a device is made once, as a user's
program would), the CLI to compare with, a PNG decoder written from the PNG spec (no imaging
library: the pixels are compared after decoding, whatever the encoder chose), and the rule that
any validation message fails (LOOKOUT_VALIDATION=1 is set by ctest: a message makes the call
raise lookout.Error, and the fixture checks the count after every test)."""

import os
import struct
import subprocess
import zlib

import numpy as np
import pytest

import lookout

LOOKOUT_BINARY = os.environ.get("LOOKOUT_BINARY", "lookout")
SOURCE_DIR = os.environ.get(
    "LOOKOUT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE_DIR, "docs", "examples")


@pytest.fixture(scope="session")
def renderer():
    r = lookout.Renderer(width=160, height=90)
    yield r
    assert r.validation_messages == 0


@pytest.fixture(autouse=True)
def no_validation_messages(request):
    yield
    if "renderer" in request.fixturenames:
        r = request.getfixturevalue("renderer")
        assert r.validation_messages == 0, "the validation layer reported (see stderr)"


def run_cli(*args):
    """The CLI with `args`; its output on failure."""
    p = subprocess.run([LOOKOUT_BINARY, *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_png(path):
    """An 8-bit RGBA or RGB PNG (not interlaced) as an (H, W, 4) uint8 array, by the spec."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, color, _, _, interlace = header
    assert depth == 8 and color in (2, 6) and interlace == 0, header
    channels = 4 if color == 6 else 3
    raw = zlib.decompress(idat)
    stride = width * channels
    rows = np.zeros((height, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        kind, cur = line[0], np.frombuffer(line[1:], dtype=np.uint8).astype(np.int32)
        if kind == 0:
            out = cur
        elif kind == 2:
            out = (cur + prev) & 255
        elif kind in (1, 3, 4):
            out = cur.copy()
            for x in range(stride):
                a = out[x - channels] if x >= channels else 0
                b = prev[x]
                c = prev[x - channels] if x >= channels else 0
                pred = a if kind == 1 else (a + b) // 2 if kind == 3 else _paeth(a, b, c)
                out[x] = (cur[x] + pred) & 255
        else:
            raise AssertionError("filter type %d" % kind)
        rows[y] = out
        prev = out
    img = rows.reshape(height, width, channels)
    if channels == 3:
        img = np.concatenate([img, np.full((height, width, 1), 255, np.uint8)], axis=2)
    return img
