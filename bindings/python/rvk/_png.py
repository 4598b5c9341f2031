"""A minimal PNG writer (8-bit gray or RGB, no interlace, filter 0) with zlib only."""

import struct
import zlib


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode_png(data, width, height, channels):
    """PNG bytes of `height` rows of width*channels bytes packed without padding in `data`
    (any contiguous bytes-like object); channels 1 = gray, 3 = RGB."""
    if channels not in (1, 3):
        raise ValueError("channels: expected 1 (gray) or 3 (RGB), got %r" % channels)
    row = width * channels
    src = memoryview(data).cast("B")
    if width <= 0 or height <= 0 or len(src) != row * height:
        raise ValueError("data: %d bytes for %dx%d x %d channels" % (len(src), width, height, channels))
    raw = bytearray((row + 1) * height)  # each row: filter type 0 (none), then its bytes
    for y in range(height):
        o = y * (row + 1) + 1
        raw[o:o + row] = src[y * row:(y + 1) * row]
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0 if channels == 1 else 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", zlib.compress(bytes(raw), 6))
            + _chunk(b"IEND", b""))


def write_png(path, data, width, height, channels):
    with open(path, "wb") as f:
        f.write(encode_png(data, width, height, channels))
