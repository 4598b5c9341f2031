"""rvk.BallTable and rvk.ball_check: the ball-pattern table and the ball check (SPEC §5).

    table = rvk.BallTable.generate()                   # procedural ball, the C default: the 1° grid
    table = rvk.BallTable.generate(tex, grid="2016")   # a texture (gray/RGB/RGBA array or PNG path)
    table = rvk.BallTable.load_bhuman("ballPatterns.dat")  # B-Human's pattern file
    table = rvk.BallTable.from_patterns([0x12345, ...])
    data = table.save(); same = rvk.BallTable.load(data)
    r = rvk.ball_check(gray, table, cx, cy, radius)    # BallCheck(verdict_name="accepted", ...)
    rs = rvk.ball_check_batch(gray, table, [(cx, cy, r), ...])

A pattern is 20 bits, sample 0 in bit 19 (1 = white); rvk.ball_sample_points() gives the 20
sample directions. Verdicts (BallCheck.verdict / .verdict_name): 0 "accepted", 1 "outside"
(a sample outside the image), 2 "no_threshold" (fewer than two distinct brightness values),
3 "low_contrast", 4 "not_in_table" (the pattern is not in the table; "pattern", its old
name, is still accepted by BallCheck.verdict_name comparisons through VERDICT_ALIASES).
"""

import ctypes
import os
import struct
import weakref
from collections.abc import Mapping
from dataclasses import dataclass

from . import _capi
from ._arrays import Exports, int32, np, plane_in
from ._capi import (BallCandidate, BallCandidate3d, BallCheckParams, BallCheckResult, BallGrid,
                    BallTableInfo as _CInfo, BallTexture, Error, ProgressFn, check, lib)

SAMPLE_COUNT = _capi.RVK_BALL_SAMPLE_COUNT
PATTERN_COUNT = _capi.RVK_BALL_PATTERN_COUNT
TABLE_BYTES = _capi.RVK_BALL_TABLE_BYTES
VERDICT_NAMES = ("accepted", "outside", "no_threshold", "low_contrast", "not_in_table")
VERDICT_ALIASES = {"pattern": "not_in_table"}  # earlier names
SURFACE_NAMES = ("none", "procedural", "texture", "edited")
GRID_PRESETS = {"1deg": _capi.RVK_BALL_GRID_FULL_1DEG, "2016": _capi.RVK_BALL_GRID_BHUMAN2016}
# A level camera's camera-to-upright rotation (upright x = camera z, y = -camera x, z = -camera y).
LEVEL_CAMERA = (0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0)


def ball_sample_points():
    """The 20 sample directions (camera axes: x right, y down, z forward): numpy float64 (20, 3),
    a list of 20 (x, y, z) tuples without numpy."""
    buf = (ctypes.c_double * (3 * SAMPLE_COUNT))()
    check(lib.rvk_ball_sample_points(ctypes.addressof(buf)), "rvk_ball_sample_points")
    if np is not None:
        return np.array(buf[:], np.float64).reshape(SAMPLE_COUNT, 3)
    return [tuple(buf[3 * i:3 * i + 3]) for i in range(SAMPLE_COUNT)]


# ---- grids ----------------------------------------------------------------------------------


def grid_preset(name):
    """The BallGrid of a preset: "2016" (B-Human's: a, b, c -60 ... 60 step 2, 25 blur pairs,
    9608 patterns with B-Human's texture) or "1deg" (-180 ... 179 step 1, no blur, 4604)."""
    code = GRID_PRESETS.get(name)
    if code is None:
        raise ValueError("grid: unknown preset %r (presets: %s)" % (name, ", ".join(GRID_PRESETS)))
    g = BallGrid()
    check(lib.rvk_ball_grid_preset(code, ctypes.byref(g)), "rvk_ball_grid_preset")
    return g


def make_grid(a, b, c, blur=()):
    """A BallGrid from (min, max, step) in degrees per axis (M = Rx(a)·Ry(b)·Rz(c); n =
    floor((max - min) / step + 1e-9) + 1 values per axis) and up to 32 blur offset pairs
    (da, db) in degrees. The C library checks the limits (rvk.Error RVK_ERR_BAD_PARAM)."""
    g = BallGrid()
    for axis, value in (("a", a), ("b", b), ("c", c)):
        try:
            lo, hi, step = (float(v) for v in value)
        except (TypeError, ValueError):
            raise TypeError("grid %s: expected (min, max, step) in degrees, got %r" % (axis, value)) from None
        setattr(g, axis + "_min_deg", lo)
        setattr(g, axis + "_max_deg", hi)
        setattr(g, axis + "_step_deg", step)
    pairs = list(blur)
    if len(pairs) > _capi.RVK_BALL_MAX_BLUR:
        raise ValueError("grid blur: at most %d pairs, got %d" % (_capi.RVK_BALL_MAX_BLUR, len(pairs)))
    g.blur_count = len(pairs)
    for k, pair in enumerate(pairs):
        try:
            da, db = (float(v) for v in pair)
        except (TypeError, ValueError):
            raise TypeError("grid blur[%d]: expected (da, db) in degrees, got %r" % (k, pair)) from None
        g.blur_da_deg[k], g.blur_db_deg[k] = da, db
    return g


def _grid(grid):
    if isinstance(grid, str):
        return grid_preset(grid)
    if isinstance(grid, BallGrid):
        return BallGrid.from_buffer_copy(grid)
    if isinstance(grid, Mapping):
        unknown = sorted(set(grid) - {"a", "b", "c", "blur"})
        if unknown or not {"a", "b", "c"} <= set(grid):
            raise TypeError("grid: a dict needs keys 'a', 'b', 'c' ((min, max, step) in degrees) and "
                            "optionally 'blur' ([(da, db), ...]); got keys %s" % sorted(grid))
        return make_grid(grid["a"], grid["b"], grid["c"], grid.get("blur", ()))
    raise TypeError("grid: expected a preset name (%s), a dict or an rvk.BallGrid, got %s"
                    % (", ".join(GRID_PRESETS), type(grid).__name__))


def grid_dict(g):
    """{'a': (min, max, step), 'b': ..., 'c': ..., 'blur': [(da, db), ...]} of a BallGrid."""
    n = max(0, min(g.blur_count, _capi.RVK_BALL_MAX_BLUR))
    return {ax: tuple(getattr(g, "%s_%s_deg" % (ax, k)) for k in ("min", "max", "step"))
            for ax in "abc"} | {"blur": [(g.blur_da_deg[k], g.blur_db_deg[k]) for k in range(n)]}


# ---- the table ------------------------------------------------------------------------------


@dataclass(frozen=True)
class BallTableInfo:
    """What a table holds and was made from (rvk_ball_table_info)."""

    surface: str            # "none", "procedural", "texture" or "edited"
    pattern_count: int
    texture_width: int      # 0 unless surface == "texture"
    texture_height: int
    texture_hash: int       # FNV-1a 64 of the binarised texture
    sample_hash: int        # FNV-1a 64 of the 60 sample doubles
    grid: dict              # grid_dict() of the grid used (zeros unless generated)


def _red_channel(texture):
    """A 2-D uint8 array of the texture's red channel: gray (H, W) as is, RGB / RGBA (H, W, 3|4)
    channel 0; rows that are not contiguous or run backwards are copied once."""
    if texture.dtype != np.uint8:
        raise TypeError("texture: expected dtype uint8, got %s" % texture.dtype)
    if texture.ndim == 3 and texture.shape[2] in (3, 4):
        texture = texture[:, :, 0]
    elif texture.ndim != 2:
        raise ValueError("texture: expected a uint8 array of shape (H, W), (H, W, 3) or (H, W, 4), "
                         "got shape %s" % (texture.shape,))
    h, w = texture.shape
    if (w > 1 and texture.strides[1] != 1) or (h > 1 and texture.strides[0] < w):
        texture = np.ascontiguousarray(texture)  # a one-time copy (a channel, or flipped rows)
    return texture


def _texture(texture, exports):
    """(BallTexture struct, object kept alive) or (None, None) for the procedural model."""
    if texture is None:
        return None, None
    if isinstance(texture, (str, os.PathLike)):
        from ._png import read_png_red
        try:
            tw, th, red = read_png_red(texture)
        except ValueError as e:
            raise ValueError("texture: %s: %s" % (os.fspath(texture), e)) from None
        texture = (red, tw, th)
    if np is not None and isinstance(texture, np.ndarray):
        texture = _red_channel(texture)
        src, st, w, h = plane_in(texture, "texture", 1, None, None, None, exports)
    elif isinstance(texture, tuple) and len(texture) == 3:  # (bytes-like, width, height)
        data, tw, th = texture
        src, st, w, h = plane_in(data, "texture", 1, tw, th, None, exports)
    else:
        raise TypeError("texture: expected None (the procedural ball), a uint8 numpy array (gray "
                        "(H, W), RGB or RGBA (H, W, 3|4): the red channel is used), a PNG file path "
                        "or (bytes, width, height), got %s" % type(texture).__name__)
    t = BallTexture(struct_size=ctypes.sizeof(BallTexture), width=w, height=h, reserved=0,
                    data=src, stride=st)
    return t, texture


_NO_PROGRESS = ProgressFn()  # a NULL rvk_progress_fn (ctypes refuses None for a CFUNCTYPE)


class _Progress:
    """The C progress callback around a Python callable(fraction) -> truthy to cancel; an
    exception inside it cancels the generation and is re-raised after the call."""

    def __init__(self, fn):
        self.fn, self.error = fn, None
        self.c_fn = ProgressFn(self._call)  # kept alive by self for the duration of the call

    def _call(self, _user, fraction):
        if self.error is not None:
            return 1
        try:
            return 1 if self.fn(fraction) else 0
        except BaseException as e:  # noqa: B902 - KeyboardInterrupt must cancel too
            self.error = e
            return 1


class BallTable:
    """A set of 20-bit ball patterns (rvk_ball_table: 2^20 bits plus its generation
    parameters). BallTable() is empty; generate() and load() make filled ones. Reading
    (len, in, contains, save, info, bits) is safe from many threads; insert/clear are not."""

    __slots__ = ("_handle", "_finalizer", "__weakref__")

    def __init__(self):
        h = ctypes.c_void_p()
        check(lib.rvk_ball_table_create(ctypes.byref(h)), "rvk_ball_table_create")
        self._handle = h
        self._finalizer = weakref.finalize(self, lib.rvk_ball_table_destroy, h.value)

    @property
    def _as_parameter_(self):  # ctypes passes the handle
        return self._handle

    @classmethod
    def generate(cls, texture=None, grid="1deg", threads=0, progress=None):
        """Generates a table (rvk_ball_table_generate): every rotation of the grid on the surface.

        texture   None: the built-in procedural truncated icosahedron; else an equirectangular
                  8-bit texture whose red channel is read, white iff >= 128: a numpy uint8 array
                  gray (H, W), RGB (H, W, 3) or RGBA (H, W, 4) (rows may be strided or run
                  backwards, e.g. tex[::-1]: such rows and a channel of RGB are copied once), the
                  path of a PNG file (8-bit), or (bytes, W, H).
        grid      "1deg" (default, as the C library's NULL grid: every 1 degree, 360^3 rotations,
                  4604 patterns with B-Human's texture: seconds on all cores), "2016" (B-Human's
                  2016 grid, -60 ... 60 step 2, 25 blur pairs; about 0.1 s), a dict
                  {'a': (min, max, step), 'b': ..., 'c': ..., 'blur': [(da, db), ...]} in degrees,
                  or an rvk.BallGrid.
        threads   0 = all cores, 1 = the calling thread only, at most 256 (the GIL is released).
        progress  None, or callable(fraction in [0, 1]) called from this thread (at the start,
                  about every 1 % and at the end); a truthy return cancels (rvk.Error
                  RVK_ERR_CANCELLED); an exception it raises cancels and is re-raised.
        """
        g = _grid(grid)
        t = int32(threads, "threads")
        if progress is not None and not callable(progress):
            raise TypeError("progress: expected a callable(fraction) or None")
        table = cls()
        exports = Exports()
        try:
            tex, _keep = _texture(texture, exports)
            cb = _Progress(progress) if progress is not None else None
            status = lib.rvk_ball_table_generate(table, ctypes.byref(tex) if tex is not None else None,
                                                 ctypes.byref(g), t, cb.c_fn if cb else _NO_PROGRESS, None)
        finally:
            exports.release()
        if cb is not None and cb.error is not None:
            raise cb.error
        check(status, "rvk_ball_table_generate")
        return table

    @classmethod
    def load(cls, data):
        """A table from the bytes save() (rvk_ball_table_save) wrote, any bytes-like object of
        exactly RVK_BALL_TABLE_BYTES. rvk.Error RVK_ERR_INCOMPATIBLE_DATA (no rvk ball table,
        another format version, or other sample points), RVK_ERR_CORRUPT_DATA (length,
        checksum, inconsistent fields)."""
        table = cls()
        exports = Exports()
        try:
            buf, n = exports.get(data, "data", False)
            status = lib.rvk_ball_table_load(table, buf, n)
        finally:
            exports.release()
        check(status, "rvk_ball_table_load")
        return table

    @classmethod
    def load_file(cls, path):
        """load() of a file (rvk_ball_table_load_file); FileNotFoundError if there is no such
        file, rvk.Error RVK_ERR_IO if it is unreadable."""
        _require_file(path)
        table = cls()
        check(lib.rvk_ball_table_load_file(table, os.fsencode(path)), "rvk_ball_table_load_file")
        return table

    @classmethod
    def from_patterns(cls, patterns):
        """A table holding exactly `patterns` (an integer array or sequence of values in
        0 ... 2^20 - 1; duplicates are fine); surface "edited"."""
        if np is not None:
            a = np.asarray(patterns)
            if a.size and a.dtype.kind not in "iu":
                raise TypeError("patterns: expected integers, got dtype %s" % a.dtype)
            values = [int(v) for v in np.unique(a.reshape(-1))] if a.size else []
        else:
            values = list(patterns)
        table = cls()
        for i, v in enumerate(values):
            p = _pattern(v, "patterns[%d]" % i)
            if p is None:
                raise ValueError("patterns[%d]: %r is not in 0 ... 2**20 - 1" % (i, v))
            check(lib.rvk_ball_table_insert(table, p), "rvk_ball_table_insert")
        return table

    @classmethod
    def load_bhuman(cls, source):
        """A table from B-Human's ballPatterns.dat format: a little-endian uint32 count, then
        count patterns of 3 bytes each, little-endian (bits 0 ... 19 used). `source` is a path
        or the file's bytes. The patterns are taken as rvk patterns (sample 0 in bit 19), so
        the file must come from the same 20 sample points. ValueError if the length does not
        match the count or a pattern has bits above 19; FileNotFoundError for a missing file."""
        if isinstance(source, (str, os.PathLike)):
            _require_file(source)
            with open(source, "rb") as f:
                data = f.read()
        else:
            data = bytes(source)
        if len(data) < 4:
            raise ValueError("ballPatterns.dat: %d bytes, fewer than the 4-byte count" % len(data))
        (count,) = struct.unpack_from("<I", data)
        if len(data) != 4 + 3 * count:
            raise ValueError("ballPatterns.dat: count %d needs %d bytes, got %d"
                             % (count, 4 + 3 * count, len(data)))
        body = data[4:]
        values = [body[3 * i] | body[3 * i + 1] << 8 | body[3 * i + 2] << 16 for i in range(count)]
        for i, v in enumerate(values):
            if v >= PATTERN_COUNT:
                raise ValueError("ballPatterns.dat: pattern %d is 0x%06x, more than 20 bits" % (i, v))
        return cls.from_patterns(values)

    def save_bhuman(self, path=None):
        """The patterns in B-Human's ballPatterns.dat format (see load_bhuman): bytes, or
        written to `path` when given."""
        pats = [int(p) for p in self.patterns()]
        data = struct.pack("<I", len(pats)) + b"".join(struct.pack("<I", p)[:3] for p in pats)
        if path is None:
            return data
        with open(path, "wb") as f:
            f.write(data)
        return None

    def save(self):
        """The table in rvk's versioned, checksummed format (RVK_BALL_TABLE_BYTES bytes)."""
        buf = ctypes.create_string_buffer(TABLE_BYTES)
        written = ctypes.c_int64()
        check(lib.rvk_ball_table_save(self, ctypes.addressof(buf), TABLE_BYTES, ctypes.byref(written)),
              "rvk_ball_table_save")
        return buf.raw[:written.value]

    def save_file(self, path):
        """save() into a file (rvk_ball_table_save_file: written whole through a unique
        temporary in path's directory, fsync'ed and renamed over path)."""
        check(lib.rvk_ball_table_save_file(self, os.fsencode(path)), "rvk_ball_table_save_file")

    def insert(self, pattern):
        """Adds one pattern (0 ... 2^20 - 1); the surface becomes "edited"."""
        p = _pattern(pattern, "pattern")
        if p is None:
            raise ValueError("pattern: %r is not in 0 ... 2**20 - 1" % (pattern,))
        check(lib.rvk_ball_table_insert(self, p), "rvk_ball_table_insert")

    def clear(self):
        """Removes every pattern (surface "none")."""
        check(lib.rvk_ball_table_clear(self), "rvk_ball_table_clear")

    def __len__(self):
        n = ctypes.c_uint32()
        check(lib.rvk_ball_table_count(self, ctypes.byref(n)), "rvk_ball_table_count")
        return n.value

    def __contains__(self, pattern):
        """pattern in table: False for integers outside 0 ... 2^20 - 1; TypeError for others."""
        p = _pattern(pattern, "pattern")
        if p is None:
            return False
        found = ctypes.c_int32()
        check(lib.rvk_ball_table_contains(self, p, ctypes.byref(found)), "rvk_ball_table_contains")
        return bool(found.value)

    def contains(self, patterns):
        """Batch lookup (rvk_ball_table_contains_batch): a numpy bool array of the shape of
        `patterns` (any integer array), a list of bools for a sequence without numpy. Every
        value must be in 0 ... 2^20 - 1 (ValueError otherwise)."""
        if np is not None:
            a = np.asarray(patterns)
            if a.dtype.kind not in "iu" and not (a.size == 0 and a.dtype.kind == "f"):
                raise TypeError("patterns: expected integers, got dtype %s" % a.dtype)
            if a.size and (int(a.min()) < 0 or int(a.max()) >= PATTERN_COUNT):
                raise ValueError("patterns: values must be in 0 ... 2**20 - 1")
            flat = np.ascontiguousarray(a.reshape(-1), np.uint32)
            out = np.zeros(flat.size, np.uint8)
            if flat.size:
                if flat.size >= 2 ** 31:
                    raise ValueError("patterns: more than 2**31 - 1 values")
                check(lib.rvk_ball_table_contains_batch(self, flat.__array_interface__["data"][0],
                                                        flat.size, out.__array_interface__["data"][0]),
                      "rvk_ball_table_contains_batch")
            return out.astype(bool).reshape(a.shape)
        values = list(patterns)
        buf = (ctypes.c_uint32 * len(values))()
        for i, v in enumerate(values):
            p = _pattern(v, "patterns[%d]" % i)
            if p is None:
                raise ValueError("patterns[%d]: %r is not in 0 ... 2**20 - 1" % (i, v))
            buf[i] = p
        out = (ctypes.c_uint8 * len(values))()
        if values:
            check(lib.rvk_ball_table_contains_batch(self, ctypes.addressof(buf), len(values),
                                                    ctypes.addressof(out)), "rvk_ball_table_contains_batch")
        return [bool(v) for v in out]

    @property
    def bits(self):
        """The set as 2^20 bits (131072 bytes; bit p & 7 of byte p >> 3 is pattern p), bytes.
        A property, like HclTable.bits and .info (calling it, table.bits(), still works)."""
        buf = ctypes.create_string_buffer(PATTERN_COUNT // 8)
        check(lib.rvk_ball_table_bits(self, ctypes.addressof(buf), len(buf)), "rvk_ball_table_bits")
        return _CallableBytes(buf.raw)

    def patterns(self):
        """The patterns in ascending order: numpy uint32 array (a list without numpy)."""
        raw = self.bits
        if np is not None:
            flags = np.unpackbits(np.frombuffer(raw, np.uint8), bitorder="little")
            return np.flatnonzero(flags).astype(np.uint32)
        return [8 * i + k for i, byte in enumerate(raw) if byte for k in range(8) if byte >> k & 1]

    @property
    def info(self):
        """BallTableInfo: surface, pattern count, texture size/hash, sample hash, grid."""
        i = _CInfo(struct_size=ctypes.sizeof(_CInfo))
        check(lib.rvk_ball_table_info_get(self, ctypes.byref(i)), "rvk_ball_table_info_get")
        surface = SURFACE_NAMES[i.surface] if 0 <= i.surface < len(SURFACE_NAMES) else str(i.surface)
        return BallTableInfo(surface, i.pattern_count, i.texture_width, i.texture_height,
                             i.texture_hash, i.sample_hash, grid_dict(i.grid))

    def __eq__(self, other):
        if not isinstance(other, BallTable):
            return NotImplemented
        return self.bits == other.bits

    __hash__ = None

    def __reduce__(self):  # pickling goes through the checked file format
        return (BallTable.load, (self.save(),))

    def __repr__(self):
        i = self.info
        return "rvk.BallTable(%d patterns, surface %s)" % (i.pattern_count, i.surface)


class _CallableBytes(bytes):
    """bytes that can also be called (returning themselves): BallTable.bits was a method."""

    def __call__(self):
        return bytes(self)


def _require_file(path):
    """FileNotFoundError (with the errno text) unless path names an existing file."""
    import errno
    if not os.path.exists(path):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), os.fspath(path))


def _pattern(value, arg):
    """int in 0 ... 2^20 - 1, None for an integer outside; TypeError for a non-integer."""
    try:
        v = value.__index__()
    except (AttributeError, TypeError):
        raise TypeError("%s: expected an integer, got %s" % (arg, type(value).__name__)) from None
    return v if 0 <= v < PATTERN_COUNT else None


# ---- the check ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Camera:
    """Pinhole camera for ball_check_camera (rvk_camera): pixel = (fx*X/Z + cx, fy*Y/Z + cy) in
    camera axes (x right, y down, z forward); cam_to_upright: the row-major rotation camera ->
    upright frame (z up), default LEVEL_CAMERA."""

    fx: float
    fy: float
    cx: float
    cy: float
    cam_to_upright: tuple = LEVEL_CAMERA

    def _struct(self):
        u = tuple(float(v) for v in self.cam_to_upright)
        if len(u) != 9:
            raise ValueError("Camera.cam_to_upright: expected 9 values (row-major 3x3), got %d" % len(u))
        c = _capi.Camera(struct_size=ctypes.sizeof(_capi.Camera), reserved=0, fx=float(self.fx),
                         fy=float(self.fy), cx=float(self.cx), cy=float(self.cy))
        c.cam_to_upright[:] = u
        return c


@dataclass(frozen=True)
class BallCheck:
    """Outcome of one ball check (rvk_ball_check_result). threshold, mean_dark, mean_bright are
    None where the C result has -1 (no threshold reached); pattern is 0 then; brightness is
    all 0 when a sample was outside; px, py are the 20 sample pixels (INT32_MIN behind the
    camera)."""

    verdict: int
    verdict_name: str
    pattern: int
    threshold: object
    mean_dark: object
    mean_bright: object
    brightness: tuple
    px: tuple
    py: tuple

    @property
    def accepted(self):
        return self.verdict == _capi.RVK_BALL_ACCEPTED

    @property
    def not_in_table(self):
        """True when the pattern was computed but is not in the table (verdict 4)."""
        return self.verdict == _capi.RVK_BALL_REJECT_PATTERN

    @classmethod
    def _from_c(cls, r):
        v = r.verdict
        name = VERDICT_NAMES[v] if 0 <= v < len(VERDICT_NAMES) else str(v)
        none = lambda x: None if x == -1 else x  # noqa: E731
        return cls(v, name, r.pattern, none(r.threshold), none(r.mean_dark), none(r.mean_bright),
                   tuple(r.brightness), tuple(r.px), tuple(r.py))


def _params_ref(params):
    if params is None:
        return None
    if isinstance(params, BallCheckParams):
        return ctypes.byref(params)
    if isinstance(params, Mapping):
        return ctypes.byref(BallCheckParams(**params))
    raise TypeError("params: expected None, rvk.BallCheckParams or a dict of its fields "
                    "(brightness_bonus, min_contrast), got %s" % type(params).__name__)


def _table_arg(table):
    if not isinstance(table, BallTable):
        raise TypeError("table: expected an rvk.BallTable, got %s" % type(table).__name__)
    return table


def _candidates(cands, width, ctype, arg):
    """(ctypes array or None, count) of candidates given as an (N, width) array or tuples."""
    if np is not None and not isinstance(cands, (list, tuple)):
        a = np.asarray(cands, np.float64)
        if a.ndim != 2 or a.shape[1] != width:
            raise ValueError("%s: expected shape (N, %d), got %s" % (arg, width, a.shape))
        n = a.shape[0]
        return ((ctype * n).from_buffer_copy(np.ascontiguousarray(a).tobytes()) if n else None), n
    items = list(cands)
    out = (ctype * len(items))()
    for i, item in enumerate(items):
        try:
            values = tuple(float(v) for v in item)
        except (TypeError, ValueError):
            raise TypeError("%s[%d]: expected %d numbers, got %r" % (arg, i, width, item)) from None
        if len(values) != width:
            raise ValueError("%s[%d]: expected %d numbers, got %d" % (arg, i, width, len(values)))
        out[i] = ctype(*values)
    return (out if items else None), len(items)


def _run(function, gray, width, height, stride, call):
    exports = Exports()
    try:
        src, st, w, h = plane_in(gray, "gray", 1, width, height, stride, exports)
        status = call(src, st, w, h)
    finally:
        exports.release()
    check(status, function)


def ball_check(gray, table, cx, cy, radius, params=None, *, width=None, height=None, stride=None):
    """Checks one image-model candidate, centre (cx, cy) and radius in pixels (rvk_ball_check).

    gray    numpy uint8 (H, W) (any row stride) or bytes-like with width=, height= (stride=).
    table   an rvk.BallTable.
    params  None (bonus 1.5, min contrast 0.4), rvk.BallCheckParams or a dict of its fields.
    Returns a BallCheck. rvk.Error for C statuses (e.g. RVK_ERR_BAD_PARAM: radius <= 0, NaN).
    """
    cand = BallCandidate(float(cx), float(cy), float(radius))
    pref, t = _params_ref(params), _table_arg(table)
    r = BallCheckResult()
    _run("rvk_ball_check", gray, width, height, stride,
         lambda src, st, w, h: lib.rvk_ball_check(src, st, w, h, t, ctypes.byref(cand), pref,
                                                  ctypes.byref(r)))
    return BallCheck._from_c(r)


def _batch_results(n):
    results = (BallCheckResult * n)() if n else None
    if n:
        results[0].struct_size = ctypes.sizeof(BallCheckResult)
    return results


def ball_check_batch(gray, table, candidates, params=None, *, width=None, height=None, stride=None):
    """ball_check of many candidates (rvk_ball_check_batch): candidates an (N, 3) array or a
    sequence of (cx, cy, radius). Returns a list of N BallCheck."""
    cands, n = _candidates(candidates, 3, BallCandidate, "candidates")
    if n >= 2 ** 31:
        raise ValueError("candidates: more than 2**31 - 1")
    pref, t = _params_ref(params), _table_arg(table)
    results = _batch_results(n)
    _run("rvk_ball_check_batch", gray, width, height, stride,
         lambda src, st, w, h: lib.rvk_ball_check_batch(src, st, w, h, t, cands, n, pref, results))
    return [BallCheck._from_c(results[k]) for k in range(n)]


def _camera(camera):
    if isinstance(camera, Camera):
        return camera._struct()
    if isinstance(camera, _capi.Camera):
        return _capi.Camera.from_buffer_copy(camera)
    raise TypeError("camera: expected an rvk.Camera, got %s" % type(camera).__name__)


def ball_check_camera(gray, table, camera, x, y, z, radius, params=None, *, width=None,
                      height=None, stride=None):
    """Checks a camera-model candidate (rvk_ball_check_camera): ball centre (x, y, z) in camera
    coordinates (z > 0) and its radius in the same unit, seen by `camera` (an rvk.Camera)."""
    cam = _camera(camera)
    cand = BallCandidate3d(float(x), float(y), float(z), float(radius))
    pref, t = _params_ref(params), _table_arg(table)
    r = BallCheckResult()
    _run("rvk_ball_check_camera", gray, width, height, stride,
         lambda src, st, w, h: lib.rvk_ball_check_camera(src, st, w, h, t, ctypes.byref(cam),
                                                         ctypes.byref(cand), pref, ctypes.byref(r)))
    return BallCheck._from_c(r)


def ball_check_camera_batch(gray, table, camera, candidates, params=None, *, width=None,
                            height=None, stride=None):
    """ball_check_camera of many candidates: an (N, 4) array or sequence of (x, y, z, radius)."""
    cam = _camera(camera)
    cands, n = _candidates(candidates, 4, BallCandidate3d, "candidates")
    pref, t = _params_ref(params), _table_arg(table)
    results = _batch_results(n)
    _run("rvk_ball_check_camera_batch", gray, width, height, stride,
         lambda src, st, w, h: lib.rvk_ball_check_camera_batch(src, st, w, h, t, ctypes.byref(cam),
                                                               cands, n, pref, results))
    return [BallCheck._from_c(results[k]) for k in range(n)]


__all__ = ["BallCheck", "BallTable", "BallTableInfo", "Camera", "GRID_PRESETS", "LEVEL_CAMERA",
           "VERDICT_ALIASES", "VERDICT_NAMES", "ball_check", "ball_check_batch", "ball_check_camera",
           "ball_check_camera_batch", "ball_sample_points", "grid_dict", "grid_preset", "make_grid"]
