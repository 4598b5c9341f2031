"""The demo: rvk's built-in synthetic frame, and the PNGs tools/rvk-demo writes for a frame.

Files, as tools/rvk-demo names them: <out>/<name>_input.png (the frame as RGB), _gray.png,
_class.png (FIELD green (0,160,0), WHITE white, BLACK black, NONE and any other value mid
grey (128,128,128), as the HCL picture's "no class"), _saturation.png (the plane as 8-bit gray) and _hue.png (RGB: the hue as
a rainbow whose brightness is min(255, 2 * saturation), so that uncoloured pixels stay dark;
hsv_to_rgb below is the demo's integer HSV formula), and the CNS pictures of tools/rvk-demo's
cns_demo.cc with the same pixels: _cns.png (rvk.cns of the gray plane, each pixel
cns_colour(gx, gy): gradient direction as hue, magnitude as brightness) and _cns_rois.png (the
gray plane darkened to gray // 2, a white outline just outside each of cns_demo_rects(), and the
CNS colours of the pixels rvk_cns_rois wrote inside them), and the HCL pictures of hcl_demo.cc
with the same pixels: _hcl_class.png (the default class set's 8/8/8 table applied, each id in
the colour HCL_CLASS_COLOURS gives it: FIELD green, WHITE white, BLACK black, ORANGE orange,
YELLOW yellow, 0 mid grey), _hcl_h.png (the hue as a rainbow whose brightness is
min(255, 2 * C)), _hcl_c.png and _hcl_l.png (the C and L planes as 8-bit gray), and for frames
with a known ball (the built-in frame, the five README frames with one) ball_demo.cc's
_ball.png (ball_picture below: the checked candidate's circle and its 20 samples, and
ball_inset's enlarged copy of the ball). Every colour picture carries its legend in a strip
below it (with_legend: the class colours, the hue wheel and what the hue is, the CNS direction
wheel, the ball's marks); the gray pictures have none.
"""

import math
import os
import re
import time

from . import _capi
from ._arrays import Exports, int32, new_plane, np, plane_out
from ._capi import Error, lib
from ._png import write_png
from .cns import cns
from .hcl import HclTable, hcl_planes
from .split import format_code, split

DEMO_WIDTH, DEMO_HEIGHT = 640, 480
CLASS_COLOURS = {_capi.RVK_CLASS_FIELD: (0, 160, 0), _capi.RVK_CLASS_WHITE: (255, 255, 255),
                 _capi.RVK_CLASS_BLACK: (0, 0, 0), _capi.RVK_CLASS_NONE: (128, 128, 128)}
OTHER_COLOUR = (128, 128, 128)


# ---- legends (tools/rvk-demo/demo.cc with_legend, pixel for pixel) --------------------------

# The 3x5 font: glyph bits row by row from the top, 3 per row, the leftmost in bit 14.
_GLYPH_CHARS = " %'()+,-./0123456789:<=>?ABCDEFGHIJKLMNOPQRSTUVWXYZ;"
_GLYPHS = (
    0x0000, 0x52a5, 0x2400, 0x1491, 0x4494, 0x05d0, 0x0014, 0x01c0, 0x0002, 0x12a4, 0x7b6f, 0x2c97, 0x62a7,
    0x628e, 0x5bc9, 0x798e, 0x39ef, 0x7292, 0x7bef, 0x7bce, 0x0410, 0x1511, 0x0e38, 0x4454, 0x6282, 0x2bed,
    0x6bae, 0x3923, 0x6b6e, 0x79a7, 0x79a4, 0x396b, 0x5bed, 0x7497, 0x126a, 0x5bad, 0x4927, 0x5fed, 0x6b6d,
    0x2b6a, 0x6ba4, 0x2b73, 0x6bad, 0x388e, 0x7492, 0x5b6f, 0x5b6a, 0x5bfd, 0x5aad, 0x5a92, 0x72a7, 0x0414)
_LINE, _ADVANCE, _SWATCH_W, _SWATCH_H, _GAP = 14, 8, 12, 10, 10


def _glyph(ch):
    ch = ch.upper() if "a" <= ch <= "z" else ch
    i = _GLYPH_CHARS.find(ch)
    return _GLYPHS[i if i >= 0 else _GLYPH_CHARS.index("?")]


def _entry_width(entry):
    swatch, _, text = entry
    return (_SWATCH_W + 4 if swatch else 0) + _ADVANCE * len(text) + _GAP


def with_legend(rgb, width, height, entries):
    """(bytes, height) of packed RGB `rgb` with a legend strip below it; entries are
    (swatch?, (r, g, b), text): on (64, 64, 64), left to right from (2, 2), wrapped onto a new
    14-pixel line when the next would pass the right edge; each entry its 12x10 swatch at
    (x, y + 2) (text then at x + 16), its text in white in a 3x5 font drawn at 2x (glyphs 8
    pixels apart; lower case as upper case, others as '?'), then a 10-pixel gap. The strip is
    4 + 14 * lines rows high."""
    lines, x = 1, 2
    for e in entries:
        if x > 2 and x + _entry_width(e) > width:
            lines, x = lines + 1, 2
        x += _entry_width(e)
    strip = 4 + _LINE * lines
    out = bytearray(rgb) + bytearray(b"\x40" * (3 * width * strip))
    base = 3 * width * height

    def put(px, py, col):
        if 0 <= px < width and 0 <= py < strip:
            i = base + 3 * (py * width + px)
            out[i:i + 3] = bytes(col)

    x, y = 2, 2
    for e in entries:
        swatch, colour, text = e
        if x > 2 and x + _entry_width(e) > width:
            x, y = 2, y + _LINE
        tx = x
        if swatch:
            for dy in range(_SWATCH_H):
                for dx in range(_SWATCH_W):
                    put(x + dx, y + 2 + dy, colour)
            tx += _SWATCH_W + 4
        for ch in text:
            g = _glyph(ch)
            for r in range(5):
                for c in range(3):
                    if g >> (14 - (3 * r + c)) & 1:
                        for k in range(4):
                            put(tx + 2 * c + (k & 1), y + 2 + 2 * r + (k >> 1), (255, 255, 255))
            tx += _ADVANCE
        x += _entry_width(e)
    return bytes(out), height + strip


def class_legend():
    """The split class picture's legend."""
    return [(True, CLASS_COLOURS[_capi.RVK_CLASS_FIELD], "field"), (True, CLASS_COLOURS[_capi.RVK_CLASS_WHITE], "white"),
            (True, CLASS_COLOURS[_capi.RVK_CLASS_BLACK], "black"), (True, CLASS_COLOURS[_capi.RVK_CLASS_NONE], "none")]


def hue_legend(what):
    """A hue picture's legend: the hue wheel in 8 swatches, then `what`."""
    names = ("0 deg", "45", "90", "135", "180", "225", "270", "315")
    return [(True, hsv_to_rgb(32 * k, 255, 255), names[k]) for k in range(8)] + [(False, (0, 0, 0), what)]


SPLIT_HUE_TEXT = "hue = angle of (u, v) from +u, not hsl: field is blue; dark = unsaturated"
HCL_HUE_TEXT = "hcl hue h (of rgb): field is green; dark = low c"


def _write_rgb(path, data, width, height, legend):
    pic, full = with_legend(data, width, height, legend)
    write_png(path, pic, width, full, 3)


def render_demo_frame(width=DEMO_WIDTH, height=DEMO_HEIGHT, out=None):
    """rvk_render_demo_frame: the built-in synthetic field frame as YUYV, a numpy (H, 2W) array
    (a bytearray without numpy), or written into `out`. rvk.UnavailableError if the loaded
    library lacks the function."""
    w, h = int32(width, "width"), int32(height, "height")
    exports = Exports()
    try:
        if out is None:
            obj, ptr, stride = new_plane(w, h, 2)
            if np is not None and w > 0 and h > 0:
                obj = obj.reshape(h, 2 * w)
        else:
            obj = out
            ptr, stride = plane_out(out, "out", 2, w, h, exports)
        status = lib.rvk_render_demo_frame(w, h, ptr, stride)
    finally:
        exports.release()
    if status:
        raise Error(status, "rvk_render_demo_frame")
    return obj


def size_from_name(path):
    """(W, H) from a "..._WxH.<ext>" file name, or None."""
    m = re.search(r"_(\d+)x(\d+)\.[^./\\]+$", os.path.basename(path))
    return (int(m.group(1)), int(m.group(2))) if m and int(m.group(1)) > 0 and int(m.group(2)) > 0 else None


def _clamp(x):
    return 0 if x < 0 else 255 if x > 255 else x


def yuyv_to_rgb(frame, width, height, fmt="yuyv"):
    """Packed RGB bytes (3*W per row) of a contiguous 4:2:2 frame, with SPEC §2's exact
    full-range BT.601 (JFIF) integer formulas; each pixel uses its own Y and the pair's U, V."""
    uyvy = format_code(fmt) == _capi.RVK_FORMAT_UYVY
    iy0, iu, iy1, iv = (1, 0, 3, 2) if uyvy else (0, 1, 2, 3)
    if np is not None:
        q = np.frombuffer(frame, np.uint8, 2 * width * height).reshape(height, width // 2, 4).astype(np.int64)
        u, v = q[..., iu] - 128, q[..., iv] - 128
        dr = (91881 * v + 32768) >> 16
        dg = (-22554 * u - 46802 * v + 32768) >> 16
        db = (116130 * u + 32768) >> 16
        y = np.stack([q[..., iy0], q[..., iy1]], axis=-1)  # (H, W/2, 2)
        rgb = np.stack([y + dr[..., None], y + dg[..., None], y + db[..., None]], axis=-1)
        return np.clip(rgb, 0, 255).astype(np.uint8).reshape(height, width, 3).tobytes()
    src = memoryview(frame).cast("B")
    out = bytearray(3 * width * height)
    o = 0
    for i in range(0, 2 * width * height, 4):
        u, v = src[i + iu] - 128, src[i + iv] - 128
        dr = (91881 * v + 32768) >> 16
        dg = (-22554 * u - 46802 * v + 32768) >> 16
        db = (116130 * u + 32768) >> 16
        for y in (src[i + iy0], src[i + iy1]):
            out[o], out[o + 1], out[o + 2] = _clamp(y + dr), _clamp(y + dg), _clamp(y + db)
            o += 3
    return bytes(out)


def class_to_rgb(cls):
    """Packed RGB bytes of a class plane (contiguous W*H bytes, bytes-like) in the demo's colours."""
    plane = bytes(cls)
    rgb = bytearray(3 * len(plane))
    for c in range(3):
        table = bytes(CLASS_COLOURS.get(i, OTHER_COLOUR)[c] for i in range(256))
        rgb[c::3] = plane.translate(table)
    return bytes(rgb)


def hsv_to_rgb(hue, saturation, value):
    """The demo's integer HSV -> RGB: hue 0...255 (256 = 360 degrees, red at 0), s, v 0...255."""
    h, s, v = hue % 256, max(0, min(255, saturation)), max(0, min(255, value))
    sector, f = h * 6 // 256, (h * 6) % 256
    p = v * (255 - s) // 255
    q = v * (255 * 255 - s * f) // (255 * 255)
    t = v * (255 * 255 - s * (255 - f)) // (255 * 255)
    return ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))[sector]


_HUE_LUT = []


def hue_to_rgb(hue, saturation):
    """Packed RGB bytes of contiguous hue and saturation planes: hsv_to_rgb(hue, 255,
    min(255, 2 * saturation)) per pixel."""
    if not _HUE_LUT:
        _HUE_LUT.append(bytes(c for i in range(65536) for c in hsv_to_rgb(i >> 8, 255, min(255, 2 * (i & 255)))))
    lut = _HUE_LUT[0]
    if np is not None:
        idx = np.frombuffer(hue, np.uint8).astype(np.int64) * 256 + np.frombuffer(saturation, np.uint8)
        return np.frombuffer(lut, np.uint8).reshape(65536, 3)[idx].tobytes()
    out = bytearray(3 * len(hue))
    for i, (hv, sv) in enumerate(zip(hue, saturation)):
        j = 3 * (hv * 256 + sv)
        out[3 * i:3 * i + 3] = lut[j:j + 3]
    return bytes(out)


def class_shares(cls):
    """{class name: fraction of pixels} of a class plane (bytes)."""
    n = max(1, len(cls))
    return {name: cls.count(code) / n for name, code in (("FIELD", _capi.RVK_CLASS_FIELD),
            ("WHITE", _capi.RVK_CLASS_WHITE), ("BLACK", _capi.RVK_CLASS_BLACK), ("NONE", _capi.RVK_CLASS_NONE))}


def _plane_bytes(p):
    return np.ascontiguousarray(p).tobytes() if np is not None else bytes(p)


def write_demo_pngs(frame, name, out_dir, width, height, fmt="yuyv", params=None, repeat=20):
    """Splits a contiguous frame and writes the demo PNGs; returns (paths, ms per split of all
    four outputs, the best of `repeat` calls into the same planes, class shares)."""
    os.makedirs(out_dir, exist_ok=True)
    planes = split(frame, fmt, params, OUTPUTS_ALL, width=width, height=height)
    ms = float("inf")
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        split(frame, fmt, params, out=planes, width=width, height=height)
        ms = min(ms, 1e3 * (time.perf_counter() - t0))
    cls, sat = _plane_bytes(planes["class"]), _plane_bytes(planes["saturation"])
    files = [("input", yuyv_to_rgb(frame, width, height, fmt), 3),
             ("gray", _plane_bytes(planes["gray"]), 1),
             ("class", class_to_rgb(cls), 3),
             ("saturation", sat, 1),
             ("hue", hue_to_rgb(_plane_bytes(planes["hue"]), sat), 3)]
    legends = {"class": class_legend(), "hue": hue_legend(SPLIT_HUE_TEXT)}
    paths = []
    for suffix, data, channels in files:
        path = os.path.join(out_dir, "%s_%s.png" % (name, suffix))
        if suffix in legends:
            _write_rgb(path, data, width, height, legends[suffix])
        else:
            write_png(path, data, width, height, channels)
        paths.append(path)
    paths += write_cns_pngs(_plane_bytes(planes["gray"]), name, out_dir, width, height)
    paths += write_hcl_pngs(frame, name, out_dir, width, height, fmt)
    paths += write_ball_pngs(_plane_bytes(planes["gray"]), name, out_dir, width, height)
    return paths, ms, class_shares(cls)


OUTPUTS_ALL = ("gray", "class", "saturation", "hue")


# ---- CNS pictures (tools/rvk-demo/cns_demo.cc, pixel for pixel) ------------------------------


def cns_colour(b0, b1):
    """RGB of one CNS output pixel (b0 = gx + 128, b1 = gy + 128): hsv_to_rgb(hue, 255, value),
    hue = floor(atan2(gy, gx) * 128 / pi + 0.5) mod 256 (0 = red = brightness growing rightwards,
    64 downwards, 128 leftwards, 192 upwards; never a tie for integer gx, gy), value =
    min(255, floor(2 * sqrt(gx^2 + gy^2))); (128, 128), no gradient, is black."""
    gx, gy = b0 - 128, b1 - 128
    if gx == 0 and gy == 0:
        return (0, 0, 0)
    hue = math.floor(math.atan2(gy, gx) * 128.0 / math.pi + 0.5) % 256
    return hsv_to_rgb(hue, 255, min(255, math.isqrt(4 * (gx * gx + gy * gy))))


_CNS_LUT = []


def _cns_lut():
    """3 * 65536 bytes: the colour of (b0 << 8) | b1."""
    if not _CNS_LUT:
        _CNS_LUT.append(bytes(c for i in range(65536) for c in cns_colour(i >> 8, i & 255)))
    return _CNS_LUT[0]


def cns_demo_rects(width, height, name=None):
    """The rectangles of _cns_rois.png, as (x, y, w, h). On a frame with known balls
    (ball_candidates(name, ...)): per ball, the rectangle rvk_ball_detect computes CNS of for
    that rough candidate with the default parameters (rvk.ball_detect_plan). Otherwise six fixed
    squares of side s = max(2, min(W, H) * 2 // 15) (64 at 640x480), centred at (W/2, H/2),
    (W/4, H/4), (3W/4, H/4), (W/4, 3H/4), (3W/4, 3H/4) and (0, H/2) (half outside the image:
    clipping and the border); integer division."""
    if name is not None:
        from .fit import ball_detect_plan
        rects = [ball_detect_plan(c)[1] for c in ball_candidates(name, width, height)]
        if rects:
            return rects
    w, h = width, height
    s = max(2, min(w, h) * 2 // 15)
    centres = ((w // 2, h // 2), (w // 4, h // 4), (3 * w // 4, h // 4), (w // 4, 3 * h // 4),
               (3 * w // 4, 3 * h // 4), (0, h // 2))
    return [(cx - s // 2, cy - s // 2, s, s) for cx, cy in centres]


def _outline(rect, width, height):
    """Pixel indices of the 1-pixel outline just outside `rect`, clipped to the image."""
    x, y, rw, rh = rect
    x0, y0, x1, y1 = x - 1, y - 1, x + rw, y + rh
    for yy in range(max(0, y0), min(height - 1, y1) + 1):
        if yy in (y0, y1):
            xs = range(max(0, x0), min(width - 1, x1) + 1)
        else:
            xs = [xx for xx in (x0, x1) if 0 <= xx < width]
        for xx in xs:
            yield yy * width + xx


def cns_pictures(gray, width, height, name=None):
    """(full, rois): packed RGB bytes of the two CNS pictures of a contiguous W*H gray plane
    (name: the frame's, for its ball candidates' rectangles)."""
    lut = _cns_lut()
    rects = cns_demo_rects(width, height, name)
    grad = cns(gray, width=width, height=height)
    roi = cns(gray, rois=rects, width=width, height=height)  # zero-filled outside the rects
    n = width * height
    if np is not None:
        table = np.frombuffer(lut, np.uint8).reshape(65536, 3)
        g2 = grad.reshape(n, 2).astype(np.int64)
        full = table[(g2[:, 0] << 8) | g2[:, 1]]
        dark = (np.frombuffer(gray, np.uint8, n) // 2).astype(np.uint8)
        pic = np.repeat(dark[:, None], 3, axis=1)
        for r in rects:
            idx = np.fromiter(_outline(r, width, height), np.int64)
            pic[idx] = 255
        r2 = roi.reshape(n, 2).astype(np.int64)
        written = (r2[:, 0] | r2[:, 1]) != 0
        pic[written] = table[(r2[written, 0] << 8) | r2[written, 1]]
        return full.tobytes(), pic.tobytes()
    g, r2, src = bytes(grad), bytes(roi), bytes(gray)
    full, pic = bytearray(3 * n), bytearray(3 * n)
    for i in range(n):
        j = 3 * ((g[2 * i] << 8) | g[2 * i + 1])
        full[3 * i:3 * i + 3] = lut[j:j + 3]
        d = src[i] // 2
        pic[3 * i:3 * i + 3] = bytes((d, d, d))
    for r in rects:
        for i in _outline(r, width, height):
            pic[3 * i:3 * i + 3] = b"\xff\xff\xff"
    for i in range(n):
        if r2[2 * i] | r2[2 * i + 1]:
            j = 3 * ((r2[2 * i] << 8) | r2[2 * i + 1])
            pic[3 * i:3 * i + 3] = lut[j:j + 3]
    return bytes(full), bytes(pic)


def write_cns_pngs(gray, name, out_dir, width, height):
    """Writes <name>_cns.png and <name>_cns_rois.png of a contiguous gray plane; their paths."""
    legend = cns_legend()
    paths = []
    for suffix, data in zip(("cns", "cns_rois"), cns_pictures(gray, width, height, name)):
        path = os.path.join(out_dir, "%s_%s.png" % (name, suffix))
        extra = [(True, (255, 255, 255), "rectangle (outline)")] if suffix == "cns_rois" else []
        _write_rgb(path, data, width, height, legend + extra)
        paths.append(path)
    return paths


def cns_legend():
    """The CNS pictures' legend: the direction wheel (the colour of a full-scale gradient each way)."""
    return [(True, cns_colour(255, 128), "brighter to the right"), (True, cns_colour(128, 255), "down"),
            (True, cns_colour(1, 128), "left"), (True, cns_colour(128, 1), "up"),
            (False, (0, 0, 0), "brightness = edge strength, black = flat")]


# ---- HCL pictures (tools/rvk-demo/hcl_demo.cc, pixel for pixel) ------------------------------

# RGB of each class id 0 ... 15 (anything larger: as 0).
HCL_CLASS_COLOURS = (
    (128, 128, 128),  # 0: no class
    (255, 255, 255),  # HCL_CLASS_WHITE
    (0, 0, 0),        # HCL_CLASS_BLACK
    (0, 160, 0),      # HCL_CLASS_FIELD
    (255, 128, 0),    # HCL_CLASS_ORANGE
    (255, 255, 0),    # HCL_CLASS_YELLOW
    (255, 0, 0), (0, 0, 255), (0, 255, 255), (255, 0, 255), (128, 0, 255),  # ids 6 ... 15
    (0, 128, 255), (128, 64, 0), (255, 128, 192), (0, 255, 128), (128, 128, 0),
)


def hcl_class_to_rgb(cls):
    """Packed RGB bytes of an HCL class plane (contiguous W*H bytes) in HCL_CLASS_COLOURS."""
    plane = bytes(cls)
    rgb = bytearray(3 * len(plane))
    for c in range(3):
        table = bytes(HCL_CLASS_COLOURS[i if i < 16 else 0][c] for i in range(256))
        rgb[c::3] = plane.translate(table)
    return bytes(rgb)


def hcl_pictures(frame, width, height, fmt="yuyv", table=None):
    """{suffix: (bytes, channels)} of the four HCL pictures of a contiguous 4:2:2 frame; `table`
    defaults to the default class set's 8/8/8 table."""
    table = table or HclTable.build()
    cls = _plane_bytes(table.apply(frame, fmt, width=width, height=height))
    p = {k: _plane_bytes(v) for k, v in hcl_planes(frame, fmt, width=width, height=height).items()}
    return {"hcl_class": (hcl_class_to_rgb(cls), 3), "hcl_h": (hue_to_rgb(p["h"], p["c"]), 3),
            "hcl_c": (p["c"], 1), "hcl_l": (p["l"], 1)}


def write_hcl_pngs(frame, name, out_dir, width, height, fmt="yuyv"):
    """Writes <name>_hcl_class.png, _hcl_h.png, _hcl_c.png and _hcl_l.png; their paths."""
    c = HCL_CLASS_COLOURS
    legends = {"hcl_class": [(True, c[_capi.RVK_HCL_CLASS_FIELD], "field"), (True, c[_capi.RVK_HCL_CLASS_WHITE], "white"),
                             (True, c[_capi.RVK_HCL_CLASS_BLACK], "black"), (True, c[_capi.RVK_HCL_CLASS_ORANGE], "orange"),
                             (True, c[_capi.RVK_HCL_CLASS_YELLOW], "yellow"), (True, c[0], "none")],
               "hcl_h": hue_legend(HCL_HUE_TEXT)}
    paths = []
    for suffix, (data, channels) in hcl_pictures(frame, width, height, fmt).items():
        path = os.path.join(out_dir, "%s_%s.png" % (name, suffix))
        if suffix in legends:
            _write_rgb(path, data, width, height, legends[suffix])
        else:
            write_png(path, data, width, height, channels)
        paths.append(path)
    return paths


# ---- ball pictures (tools/rvk-demo/ball_demo.cc, pixel for pixel) ----------------------------

# ../shared/data/real/README.md: the approximate balls of the five frames that show one.
KNOWN_BALLS = {
    "htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U_640x480": (22, 217, 22),
    "htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U_640x480": (543, 295, 17),
    "htwk_GO2018G5C_MrBurns_00312222_U_640x480": (285, 85, 16),
    "naoth_OUTDOOR5-bottom_18795_640x480": (194.15, 117.9, 40.4),  # COCO box [152.9, 78.4, 82.5, 79.0]
    "runswift2019_Image1_640x480": (348, 230, 58),
}
_BALL_TABLE = []


def ball_candidates(name, width, height):
    """The demo's ball candidates (cx, cy, r) of a frame: KNOWN_BALLS by name, or for the built-in
    frame ("demo_...") the ball rvk_render_demo_frame draws (canvas centre (130, 420), radius 40
    on 640 x 480: pixel (130 W / 640 - 0.5, 420 H / 480 - 0.5), r = 40 min(W / 640, H / 480))."""
    if name.startswith("demo_"):
        sx, sy = width / 640.0, height / 480.0
        return [(130 * sx - 0.5, 420 * sy - 0.5, 40 * min(sx, sy))]
    return [KNOWN_BALLS[name]] if name in KNOWN_BALLS else []


def ball_demo_table():
    """The demo's table, once per process: $RVK_DEMO_BALL_TABLE (a saved table) if set, else
    the procedural ball on B-Human's 2016 grid."""
    from .ball import BallTable
    if not _BALL_TABLE:
        path = os.environ.get("RVK_DEMO_BALL_TABLE")
        _BALL_TABLE.append(BallTable.load_file(path) if path else BallTable.generate(grid="2016"))
    return _BALL_TABLE[0]


def ball_checks(gray, name, width, height, table=None):
    """[(candidate drawn, BallCheck, nominal BallCheck, accepted in the search)] per known ball:
    the nominal candidate, or when it is rejected the first accepted one of the local search
    (centre +-3 px, radius x 0.85 ... 1.15: 343 candidates), else the nominal one."""
    from .ball import ball_check, ball_check_batch
    table = table or ball_demo_table()
    out = []
    for c in ball_candidates(name, width, height):
        r = ball_check(gray, table, *c, width=width, height=height)
        shown, shown_r, n_acc = c, r, None
        if not r.accepted:
            s = [(c[0] + dx, c[1] + dy, c[2] * (1.0 + 0.05 * k))
                 for dy in range(-3, 4) for dx in range(-3, 4) for k in range(-3, 4)]
            rs = ball_check_batch(gray, table, s, width=width, height=height)
            acc = [k for k, x in enumerate(rs) if x.accepted]
            n_acc = len(acc)
            if acc:
                shown, shown_r = s[acc[0]], rs[acc[0]]
        out.append((shown, shown_r, r, n_acc))
    return out


def ball_picture(gray, width, height, checks):
    """Packed RGB bytes: the gray plane, each drawn candidate's circle (pixel centres within
    0.5 px of it) green if accepted, red if not, and its 20 samples as 3x3 dots (white/black by
    the pattern bit, grey without a threshold) in 5x5 rings (blue inside, red outside the image,
    drawn clamped to the border)."""
    g = bytes(gray)
    rgb = bytearray(3 * width * height)
    for c in range(3):
        rgb[c::3] = g

    def put(x, y, col):
        if 0 <= x < width and 0 <= y < height:
            i = 3 * (y * width + x)
            rgb[i:i + 3] = bytes(col)

    for (cx, cy, r), res, _, _ in checks:
        col = (0, 255, 0) if res.accepted else (255, 0, 0)
        lo, hi = max(0.0, r - 0.5), r + 0.5
        for y in range(max(0, math.floor(cy - hi)), min(height - 1, math.ceil(cy + hi)) + 1):
            for x in range(max(0, math.floor(cx - hi)), min(width - 1, math.ceil(cx + hi)) + 1):
                dx, dy = x - cx, y - cy
                d2 = dx * dx + dy * dy
                if lo * lo <= d2 < hi * hi:
                    put(x, y, col)
        for i in range(20):
            px, py = res.px[i], res.py[i]
            inside = 0 <= px < width and 0 <= py < height
            x, y = min(max(px, 0), width - 1), min(max(py, 0), height - 1)
            dot = (128, 128, 128)
            if res.threshold is not None:
                dot = (255, 255, 255) if (res.pattern >> (19 - i)) & 1 else (0, 0, 0)
            ring = (0, 128, 255) if inside else (255, 0, 0)
            for ddy in range(-2, 3):
                for ddx in range(-2, 3):
                    put(x + ddx, y + ddy, ring if abs(ddx) == 2 or abs(ddy) == 2 else dot)
    return bytes(rgb)


def write_ball_pngs(gray, name, out_dir, width, height):
    """Writes <name>_ball.png when the frame has a known ball; its paths ([] otherwise)."""
    checks = ball_checks(gray, name, width, height)
    if not checks:
        return []
    path = os.path.join(out_dir, "%s_ball.png" % name)
    pic = ball_inset(ball_picture(gray, width, height, checks), width, height, checks[0][0])
    _write_rgb(path, pic, width, height, BALL_LEGEND)
    return [path]


BALL_LEGEND = [(True, (0, 255, 0), "accepted"), (True, (255, 0, 0), "rejected"),
               (True, (255, 255, 255), "sample bit 1 (b > t)"), (True, (0, 0, 0), "bit 0"),
               (True, (128, 128, 128), "no threshold"), (True, (0, 128, 255), "ring: sample inside"),
               (True, (255, 0, 0), "outside the image"), (True, (255, 255, 0), "inset: enlarged")]


def ball_inset(rgb, width, height, candidate):
    """Packed RGB bytes of the picture with the candidate's surroundings (its bounding box + 3
    px, clipped) scaled up k times (4, or the largest k >= 2 with k * size + 2 <= W // 2 and
    <= H; none below 2), nearest neighbour, in the top right corner at (W - k * cw - 1, 1) in a
    1-pixel yellow frame."""
    cx, cy, r = candidate
    x0, x1 = max(0, math.floor(cx - r) - 3), min(width - 1, math.ceil(cx + r) + 3)
    y0, y1 = max(0, math.floor(cy - r) - 3), min(height - 1, math.ceil(cy + r) + 3)
    cw, ch = x1 - x0 + 1, y1 - y0 + 1
    if cw <= 0 or ch <= 0:
        return rgb
    k = 4
    while k >= 2 and (k * cw + 2 > width // 2 or k * ch + 2 > height):
        k -= 1
    if k < 2:
        return rgb
    src, out = bytes(rgb), bytearray(rgb)
    ox, oy = width - k * cw - 1, 1
    for y in range(oy - 1, oy + k * ch + 1):
        for x in range(ox - 1, ox + k * cw + 1):
            d = 3 * (y * width + x)
            if y in (oy - 1, oy + k * ch) or x in (ox - 1, ox + k * cw):
                out[d:d + 3] = b"\xff\xff\x00"
            else:
                p = 3 * ((y0 + (y - oy) // k) * width + x0 + (x - ox) // k)
                out[d:d + 3] = src[p:p + 3]
    return bytes(out)
