"""A minimal PNG writer (8-bit gray or RGB, no interlace, filter 0) and reader (8-bit,
non-interlaced), with zlib only."""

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


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def decode_png(data):
    """(width, height, channels, pixels) of an 8-bit, non-interlaced PNG: gray (1), gray+alpha
    (2), RGB (3), RGBA (4), or palette (expanded to RGB, 3); pixels: bytes, rows packed.
    ValueError for anything else (16-bit, interlaced, corrupt)."""
    data = bytes(data)
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    pos, ihdr, idat, palette = 8, None, [], None
    while pos + 8 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if len(body) != n:
            raise ValueError("truncated PNG chunk %r" % kind)
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + n
    if ihdr is None:
        raise ValueError("PNG without IHDR")
    width, height, depth, ctype, _comp, _filt, interlace = ihdr
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise ValueError("PNG of bit depth %d, colour type %d, interlace %d: only 8-bit "
                         "non-interlaced PNGs are read" % (depth, ctype, interlace))
    raw = zlib.decompress(b"".join(idat))
    row = width * channels
    if len(raw) != (row + 1) * height:
        raise ValueError("PNG image data of %d bytes for %dx%d" % (len(raw), width, height))
    out = bytearray(row * height)
    prev = bytearray(row)
    bpp = channels
    for y in range(height):
        f = raw[y * (row + 1)]
        cur = bytearray(raw[y * (row + 1) + 1:(y + 1) * (row + 1)])
        if f == 1:
            for i in range(bpp, row):
                cur[i] = (cur[i] + cur[i - bpp]) & 255
        elif f == 2:
            for i in range(row):
                cur[i] = (cur[i] + prev[i]) & 255
        elif f == 3:
            for i in range(row):
                cur[i] = (cur[i] + ((cur[i - bpp] if i >= bpp else 0) + prev[i]) // 2) & 255
        elif f == 4:
            for i in range(row):
                a = cur[i - bpp] if i >= bpp else 0
                c = prev[i - bpp] if i >= bpp else 0
                cur[i] = (cur[i] + _paeth(a, prev[i], c)) & 255
        elif f != 0:
            raise ValueError("PNG row filter %d" % f)
        out[y * row:(y + 1) * row] = cur
        prev = cur
    if ctype == 3:
        if palette is None:
            raise ValueError("palette PNG without PLTE")
        out = bytearray(b"".join(palette[3 * i:3 * i + 3] for i in out))
        channels = 3
    return width, height, channels, bytes(out)


def read_png_red(path):
    """(width, height, bytes) of the red channel (gray: the gray value) of a PNG file."""
    with open(path, "rb") as f:
        w, h, ch, px = decode_png(f.read())
    return w, h, px[::ch]  # channel 0 of every pixel: gray, or red
