"""The C ABI of librvk, declared once: constants, structs, functions, loading, status errors.

Everything that must match include/rvk/rvk.h lives in this module, and
tests/test_header.py parses the header and checks it against this module:
every ``#define RVK_*`` integer, every ``typedef struct`` (field names, order, types, size)
and every ``RVK_API`` function (restype and argtypes). To bind a new C function, add one line
to FUNCTIONS (and its constants / struct here), then write its Pythonic wrapper elsewhere.

Type conventions: only fixed-width ctypes types. ``uint8_t*`` / ``const uint8_t*`` (pixel
data) are ``c_void_p`` so that wrappers pass integer addresses of numpy arrays or buffers
without building ctypes arrays; ``const char*`` is ``c_char_p``; a struct pointer is
``POINTER(TheStruct)``.
"""

import ctypes
import os
import sys
from ctypes import POINTER, c_char_p, c_double, c_int32, c_int64, c_uint32, c_uint64, c_void_p
from pathlib import Path
from types import SimpleNamespace

# The ABI these bindings were written for (RVK_ABI_VERSION, the soname's major number).
ABI_VERSION = 1

# ---- #define constants of rvk.h (checked value by value against the header) ----------------

RVK_OK = 0
RVK_ERR_NULL_POINTER = -1
RVK_ERR_BAD_SIZE = -2
RVK_ERR_STRIDE_TOO_SMALL = -3
RVK_ERR_ODD_WIDTH = -4
RVK_ERR_SIZE_OVERFLOW = -5
RVK_ERR_BAD_PARAM = -6
RVK_ERR_BAD_STRUCT_SIZE = -7
RVK_ERR_CORRUPT_DATA = -8
RVK_ERR_INCOMPATIBLE_DATA = -9
RVK_ERR_UNSUPPORTED_ISA = -10
RVK_ERR_BUFFER_TOO_SMALL = -11
RVK_ERR_NO_OUTPUT = -12
RVK_ERR_OVERLAP = -13
RVK_ERR_BAD_FORMAT = -14
RVK_ERR_OUT_OF_MEMORY = -15
RVK_ERR_IO = -16
RVK_ERR_CANCELLED = -17

RVK_ISA_AUTO = 0
RVK_ISA_PORTABLE = 1
RVK_ISA_SSSE3 = 2
RVK_ISA_AVX2 = 4
RVK_ISA_NEON = 8
RVK_ISA_AVX512 = 16

RVK_KERNEL_SPLIT = 1
RVK_KERNEL_HCL_BUILD = 2
RVK_KERNEL_HCL_APPLY = 3
RVK_KERNEL_HCL_PLANES = 4
RVK_KERNEL_CNS = 5
RVK_KERNEL_HISTOGRAM = 6
RVK_KERNEL_BALL_TABLE = 7
RVK_KERNEL_BALL_CHECK = 8

RVK_FORMAT_YUYV = 1
RVK_FORMAT_UYVY = 2

RVK_CLASS_NONE = 0
RVK_CLASS_WHITE = 1
RVK_CLASS_BLACK = 2
RVK_CLASS_FIELD = 3

RVK_HCL_MAX_CLASSES = 15
RVK_HCL_FORMAT_VERSION = 1
RVK_HCL_CLASS_WHITE = 1
RVK_HCL_CLASS_BLACK = 2
RVK_HCL_CLASS_FIELD = 3
RVK_HCL_CLASS_ORANGE = 4
RVK_HCL_CLASS_YELLOW = 5

# §5 ball-pattern table and ball check
RVK_BALL_SAMPLE_COUNT = 20
RVK_BALL_PATTERN_BITS = 20
RVK_BALL_PATTERN_COUNT = 1048576
RVK_BALL_MAX_BLUR = 32
RVK_BALL_GRID_FULL_1DEG = 1
RVK_BALL_GRID_BHUMAN2016 = 2
RVK_BALL_SURFACE_NONE = 0
RVK_BALL_SURFACE_PROCEDURAL = 1
RVK_BALL_SURFACE_TEXTURE = 2
RVK_BALL_SURFACE_EDITED = 3
RVK_BALL_TABLE_BYTES = 131728
RVK_BALL_ACCEPTED = 0
RVK_BALL_REJECT_OUTSIDE = 1
RVK_BALL_REJECT_NO_THRESHOLD = 2
RVK_BALL_REJECT_LOW_CONTRAST = 3
RVK_BALL_REJECT_PATTERN = 4


def constants():
    """{name: value} of every RVK_* constant declared above."""
    return {k: v for k, v in globals().items() if k.startswith("RVK_") and isinstance(v, int)}


STATUS_NAMES = {v: k for k, v in constants().items() if k == "RVK_OK" or k.startswith("RVK_ERR_")}

# ---- errors ---------------------------------------------------------------------------------


class Error(Exception):
    """A negative rvk status returned by a C function.

    Attributes: ``status`` (the int), ``name`` ("RVK_ERR_ODD_WIDTH"), ``message`` (the text of
    rvk_status_string after the name), ``function`` (the C function that returned it, or None),
    ``detail`` (what rvk_last_error_detail said about that call: the argument, its value and
    the allowed range, or the path and errno text; "" if the library recorded none). The
    detail is read when the Error is made, right after the failing call on the same thread.
    """

    def __init__(self, status, function=None, detail=None):
        status = int(status)
        text = lib.rvk_status_string(status).decode("utf-8", "replace")
        name, sep, message = text.partition(": ")
        if not sep or not name.startswith("RVK_"):
            name, message = STATUS_NAMES.get(status, "RVK_STATUS_%d" % status), text
        if detail is None:
            detail = last_error_detail(function) if function else ""
        self.status, self.name, self.message, self.function = status, name, message, function
        self.detail = detail
        super().__init__(status, function)

    def __str__(self):
        prefix = self.function + ": " if self.function else ""
        text = "%s%s: %s" % (prefix, self.name, self.message)
        if self.detail:
            d = self.detail
            if self.function and d.startswith(self.function + ": "):
                d = d[len(self.function) + 2:]
            text += " (%s)" % d
        return text

    def __reduce__(self):
        return (type(self), (self.status, self.function, self.detail))


def last_error_detail(function=None):
    """rvk_last_error_detail() of this thread: "" when the library has none, or (with
    `function`) when it speaks of another function than `function`."""
    fn = getattr(lib, "rvk_last_error_detail", None)
    if not fn:  # an older library
        return ""
    d = (fn() or b"").decode("utf-8", "replace")
    if function and not d.startswith(function + ": "):
        return ""
    return d


class LibraryError(ImportError):
    """librvk could not be found or loaded, or its ABI version is not the one expected."""


class UnavailableError(NotImplementedError):
    """The loaded librvk does not export a function these bindings declare."""


def check(status, function):
    """Raises Error for a negative status; returns the status otherwise."""
    if status < 0:
        raise Error(status, function)
    return status


# ---- structs (layouts checked against the header's typedef structs) ------------------------


_INTEGER_CODES = tuple("bBhHiIlLqQ")  # ctypes' type codes of the fixed-width integers


class ParamStruct(ctypes.Structure):
    """Base of rvk's parameter structs: ``Struct(field=value, ...)`` starts from the C library's
    defaults (its ``rvk_*_default`` function, which also sets struct_size), then applies the
    keywords. Integer fields are range-checked (ctypes would silently truncate), and unknown
    attribute names are refused (a typo would otherwise be ignored)."""

    _c_name_ = ""     # the typedef name in rvk.h
    _defaults_ = ""   # the C function filling the defaults (struct_size set first)

    def __init__(self, **fields):
        super().__init__()
        # the caller sizes the struct (rvk.h): this library's struct is the ctypes one
        ctypes.Structure.__setattr__(self, "struct_size", ctypes.sizeof(self))
        check(getattr(lib, self._defaults_)(ctypes.byref(self)), self._defaults_)
        for k, v in fields.items():
            if k not in self._field_names():
                raise TypeError("%s: unknown field %r (fields: %s)"
                                % (type(self).__name__, k, ", ".join(self._field_names())))
            setattr(self, k, v)

    @classmethod
    def _field_names(cls):
        return tuple(f[0] for f in cls._fields_)

    def __setattr__(self, name, value):
        ctype = dict(self._fields_).get(name)
        if ctype is None:
            raise AttributeError("%s has no field %r (fields: %s)"
                                 % (type(self).__name__, name, ", ".join(self._field_names())))
        if getattr(ctype, "_type_", None) in _INTEGER_CODES:
            try:
                value = int(value.__index__())
            except (AttributeError, TypeError):
                raise TypeError("%s.%s: expected an integer, got %s"
                                % (type(self).__name__, name, type(value).__name__)) from None
            bits = 8 * ctypes.sizeof(ctype)
            lo, hi = (0, 2 ** bits - 1) if ctype(-1).value > 0 else (-2 ** (bits - 1), 2 ** (bits - 1) - 1)
            if not lo <= value <= hi:
                raise ValueError("%s.%s: %d does not fit %s" % (type(self).__name__, name, value, ctype.__name__))
        super().__setattr__(name, value)

    def as_dict(self):
        return {k: getattr(self, k) for k in self._field_names()}

    def __eq__(self, other):
        return type(other) is type(self) and other.as_dict() == self.as_dict()

    def __repr__(self):
        return "%s(%s)" % (type(self).__name__, ", ".join("%s=%r" % kv for kv in self.as_dict().items()))


class SplitParams(ParamStruct):
    """rvk_split_params: the colour-class thresholds of rvk_yuv422_split (SPEC §1)."""

    _c_name_ = "rvk_split_params"
    _defaults_ = "rvk_split_params_default"
    _fields_ = [
        ("struct_size", c_uint32),
        ("max_non_color_saturation", c_int32),
        ("black_white_delimiter", c_int32),
        ("field_hue_min", c_int32),
        ("field_hue_max", c_int32),
    ]


class CnsParams(ParamStruct):
    """rvk_cns_params: the contrast floor sigma of rvk_cns / rvk_cns_rois (SPEC §3)."""

    _c_name_ = "rvk_cns_params"
    _defaults_ = "rvk_cns_params_default"
    _fields_ = [
        ("struct_size", c_uint32),
        ("min_contrast", c_int32),
    ]


class Rect(ctypes.Structure):
    """rvk_rect: columns [x, x + width), rows [y, y + height) (a plain struct, no struct_size)."""

    _c_name_ = "rvk_rect"
    _fields_ = [
        ("x", c_int32),
        ("y", c_int32),
        ("width", c_int32),
        ("height", c_int32),
    ]

    def __repr__(self):
        return "Rect(x=%d, y=%d, width=%d, height=%d)" % (self.x, self.y, self.width, self.height)


class HclClass(ctypes.Structure):
    """rvk_hcl_class: one HCL class, id 1 ... 15 and inclusive ranges on H (wrapping through 0
    when h_min > h_max), C and L, each 0 ... 255 (a plain struct, no struct_size).
    ``HclClass(id, h_min=0, h_max=255, c_min=0, c_max=255, l_min=0, l_max=255)``; fields are
    checked to be integers that fit int32 (the ranges themselves are checked by the C library:
    rvk.Error RVK_ERR_BAD_PARAM)."""

    _c_name_ = "rvk_hcl_class"
    _fields_ = [
        ("id", c_int32),
        ("h_min", c_int32),
        ("h_max", c_int32),
        ("c_min", c_int32),
        ("c_max", c_int32),
        ("l_min", c_int32),
        ("l_max", c_int32),
    ]
    FIELDS = tuple(f[0] for f in _fields_)

    def __init__(self, id, h_min=0, h_max=255, c_min=0, c_max=255, l_min=0, l_max=255):  # noqa: A002
        super().__init__()
        for k, v in zip(self.FIELDS, (id, h_min, h_max, c_min, c_max, l_min, l_max)):
            setattr(self, k, v)

    def __setattr__(self, name, value):
        if name not in self.FIELDS:
            raise AttributeError("HclClass has no field %r (fields: %s)" % (name, ", ".join(self.FIELDS)))
        try:
            value = int(value.__index__())
        except (AttributeError, TypeError):
            raise TypeError("HclClass.%s: expected an integer, got %s" % (name, type(value).__name__)) from None
        if not -2 ** 31 <= value < 2 ** 31:
            raise ValueError("HclClass.%s: %d does not fit int32_t" % (name, value))
        super().__setattr__(name, value)

    def as_tuple(self):
        """(id, h_min, h_max, c_min, c_max, l_min, l_max)."""
        return tuple(getattr(self, k) for k in self.FIELDS)

    def __eq__(self, other):
        return isinstance(other, HclClass) and other.as_tuple() == self.as_tuple()

    __hash__ = None

    def __repr__(self):
        return "HclClass(%s)" % ", ".join("%s=%d" % kv for kv in zip(self.FIELDS, self.as_tuple()))


class HclClasses(ParamStruct):
    """rvk_hcl_classes: a class set, classes[0 ... count-1] tested in order (first match wins);
    ``HclClasses()`` is the library's default set (rvk_hcl_classes_default)."""

    _c_name_ = "rvk_hcl_classes"
    _defaults_ = "rvk_hcl_classes_default"
    _fields_ = [
        ("struct_size", c_uint32),
        ("count", c_int32),
        ("classes", HclClass * RVK_HCL_MAX_CLASSES),
    ]

    @classmethod
    def default(cls):
        """The library's default class set (white, black, field, orange, yellow), as HclClasses()."""
        return cls()

    def entries(self):
        """Copies of classes[0 ... count-1] (count clamped to 0 ... RVK_HCL_MAX_CLASSES)."""
        n = max(0, min(self.count, RVK_HCL_MAX_CLASSES))
        return tuple(HclClass(*self.classes[i].as_tuple()) for i in range(n))

    def as_dict(self):
        return {"struct_size": self.struct_size, "count": self.count,
                "classes": [c.as_tuple() for c in self.entries()]}


# ---- §4 Otsu, §5 ball (rvk/otsu.py and rvk/ball.py wrap them) ------------------------------

c_uint8 = ctypes.c_uint8


class OtsuResult(ctypes.Structure):
    """rvk_otsu_result (the caller sets struct_size; OtsuResult() does)."""

    _c_name_ = "rvk_otsu_result"
    _fields_ = [
        ("struct_size", c_uint32),
        ("found", c_int32),
        ("threshold", c_int32),
        ("count_dark", c_uint32),
        ("count_bright", c_uint32),
        ("mean_dark", c_double),
        ("mean_bright", c_double),
    ]

    def __init__(self):
        super().__init__(struct_size=ctypes.sizeof(OtsuResult))


class BallTexture(ctypes.Structure):
    """rvk_ball_texture: a caller's 8-bit equirectangular ball texture (white iff >= 128)."""

    _c_name_ = "rvk_ball_texture"
    _fields_ = [
        ("struct_size", c_uint32),
        ("width", c_int32),
        ("height", c_int32),
        ("reserved", c_int32),
        ("data", c_void_p),
        ("stride", c_int64),
    ]


class BallGrid(ctypes.Structure):
    """rvk_ball_grid: the rotation grid of a ball-table generation (degrees) and its blur
    offsets. BallGrid() is all zeros with struct_size set; rvk.ball.grid() builds filled ones."""

    _c_name_ = "rvk_ball_grid"
    _fields_ = [
        ("struct_size", c_uint32),
        ("blur_count", c_int32),
        ("a_min_deg", c_double), ("a_max_deg", c_double), ("a_step_deg", c_double),
        ("b_min_deg", c_double), ("b_max_deg", c_double), ("b_step_deg", c_double),
        ("c_min_deg", c_double), ("c_max_deg", c_double), ("c_step_deg", c_double),
        ("blur_da_deg", c_double * RVK_BALL_MAX_BLUR),
        ("blur_db_deg", c_double * RVK_BALL_MAX_BLUR),
    ]

    def __init__(self, **fields):
        super().__init__(struct_size=ctypes.sizeof(BallGrid), **fields)


class BallTableInfo(ctypes.Structure):
    """rvk_ball_table_info (rvk_ball_table_info_get sets struct_size)."""

    _c_name_ = "rvk_ball_table_info"
    _fields_ = [
        ("struct_size", c_uint32),
        ("surface", c_int32),
        ("pattern_count", c_uint32),
        ("texture_width", c_int32),
        ("texture_height", c_int32),
        ("reserved", c_int32),
        ("texture_hash", c_uint64),
        ("sample_hash", c_uint64),
        ("grid", BallGrid),
    ]


class BallCheckParams(ParamStruct):
    """rvk_ball_check_params: brightness_bonus (default 1.5, 0 ... 1000) and min_contrast
    (default 0.4, any finite value) of the ball check (SPEC §5 steps 2 and 4)."""

    _c_name_ = "rvk_ball_check_params"
    _defaults_ = "rvk_ball_check_params_default"
    _fields_ = [
        ("struct_size", c_uint32),
        ("brightness_bonus", c_double),
        ("min_contrast", c_double),
    ]


class BallCandidate(ctypes.Structure):
    """rvk_ball_candidate: image-model candidate (centre cx, cy and radius, pixels)."""

    _c_name_ = "rvk_ball_candidate"
    _fields_ = [("cx", c_double), ("cy", c_double), ("radius", c_double)]


class Camera(ctypes.Structure):
    """rvk_camera: pinhole intrinsics and the row-major camera-to-upright rotation (z up)."""

    _c_name_ = "rvk_camera"
    _fields_ = [
        ("struct_size", c_uint32),
        ("reserved", c_uint32),
        ("fx", c_double), ("fy", c_double),
        ("cx", c_double), ("cy", c_double),
        ("cam_to_upright", c_double * 9),
    ]


class BallCandidate3d(ctypes.Structure):
    """rvk_ball_candidate_3d: ball centre in camera coordinates and the ball radius."""

    _c_name_ = "rvk_ball_candidate_3d"
    _fields_ = [("x", c_double), ("y", c_double), ("z", c_double), ("radius", c_double)]


class BallCheckResult(ctypes.Structure):
    """rvk_ball_check_result (the caller sets struct_size; BallCheckResult() does)."""

    _c_name_ = "rvk_ball_check_result"
    _fields_ = [
        ("struct_size", c_uint32),
        ("verdict", c_int32),
        ("pattern", c_uint32),
        ("threshold", c_int32),
        ("mean_dark", c_int32),
        ("mean_bright", c_int32),
        ("brightness", c_uint8 * RVK_BALL_SAMPLE_COUNT),
        ("px", c_int32 * RVK_BALL_SAMPLE_COUNT),
        ("py", c_int32 * RVK_BALL_SAMPLE_COUNT),
    ]

    def __init__(self):
        super().__init__(struct_size=ctypes.sizeof(BallCheckResult))


# rvk_progress_fn: int32_t (*)(void* user, double fraction)
ProgressFn = ctypes.CFUNCTYPE(c_int32, c_void_p, c_double)
CALLBACK_TYPES = {"rvk_progress_fn": ProgressFn}  # function-pointer typedefs (test_header.py)


STRUCTS = (SplitParams, CnsParams, Rect, HclClass, HclClasses,
           OtsuResult, BallTexture, BallGrid, BallTableInfo, BallCheckParams, BallCandidate,
           Camera, BallCandidate3d, BallCheckResult)

# ---- functions: (name, restype, argtypes), one line per RVK_API function -------------------

i32, i64, u32, u64, f64, u8p, cstr = c_int32, c_int64, c_uint32, c_uint64, c_double, c_void_p, c_char_p
_SPLIT_P = POINTER(SplitParams)
_CNS_P, _RECT_P = POINTER(CnsParams), POINTER(Rect)
_HCLS_P = POINTER(HclClasses)
_OTSU_P, _GRID_P = POINTER(OtsuResult), POINTER(BallGrid)
_BCP_P, _BCR_P = POINTER(BallCheckParams), POINTER(BallCheckResult)

FUNCTIONS = (
    ("rvk_status_string", cstr, (i32,)),
    ("rvk_last_error_detail", cstr, ()),
    ("rvk_version_string", cstr, ()),
    ("rvk_abi_version", i32, ()),
    ("rvk_isa_name", cstr, (i32,)),
    ("rvk_isas_compiled", u32, ()),
    ("rvk_isas_supported", u32, ()),
    ("rvk_set_isa", i32, (i32,)),
    ("rvk_get_isa", i32, ()),
    ("rvk_selected_isa", i32, (i32,)),
    ("rvk_kernel_isas", i32, (i32,)),
    # §1 split
    ("rvk_split_params_default", i32, (_SPLIT_P,)),
    ("rvk_yuv422_split", i32, (u8p, i64, i32, i32, i32, _SPLIT_P,
                               u8p, i64, u8p, i64, u8p, i64, u8p, i64)),
    # §3 CNS
    ("rvk_cns_params_default", i32, (_CNS_P,)),
    ("rvk_cns", i32, (u8p, i64, i32, i32, _CNS_P, u8p, i64)),
    ("rvk_cns_rois", i32, (u8p, i64, i32, i32, _CNS_P, _RECT_P, i32, u8p, i64)),
    # §2 HCL
    ("rvk_hcl_classes_default", i32, (_HCLS_P,)),
    ("rvk_hcl_table_size", i32, (i32, i32, i32, POINTER(i64))),
    ("rvk_hcl_table_build", i32, (_HCLS_P, i32, i32, i32, i32, u8p, i64)),
    ("rvk_hcl_apply", i32, (u8p, i64, i32, i32, i32, u8p, i64, i32, i32, i32, u8p, i64)),
    ("rvk_hcl_planes", i32, (u8p, i64, i32, i32, i32, u8p, i64, u8p, i64, u8p, i64)),
    ("rvk_hcl_table_save", i32, (_HCLS_P, i32, i32, i32, u8p, i64, u8p, i64, POINTER(i64))),
    ("rvk_hcl_table_load", i32, (u8p, i64, _HCLS_P, POINTER(i32), POINTER(i32), POINTER(i32),
                                 u8p, i64)),
    # §4 histogram/Otsu
    ("rvk_histogram", i32, (u8p, i64, i32, i32, _RECT_P, c_void_p)),
    ("rvk_otsu_histogram", i32, (c_void_p, _OTSU_P)),
    ("rvk_otsu_plane", i32, (u8p, i64, i32, i32, _RECT_P, _OTSU_P)),
    ("rvk_otsu_samples", i32, (u8p, i32, _OTSU_P)),
    ("rvk_histogram_scratch_bytes", i64, ()),
    ("rvk_histogram_with_scratch", i32, (u8p, i64, i32, i32, _RECT_P, c_void_p, c_void_p, i64)),
    ("rvk_otsu_plane_with_scratch", i32, (u8p, i64, i32, i32, _RECT_P, _OTSU_P, c_void_p, i64)),
    # §5 ball-pattern table
    ("rvk_ball_sample_points", i32, (c_void_p,)),
    ("rvk_ball_table_create", i32, (POINTER(c_void_p),)),
    ("rvk_ball_table_destroy", None, (c_void_p,)),
    ("rvk_ball_table_clear", i32, (c_void_p,)),
    ("rvk_ball_table_insert", i32, (c_void_p, u32)),
    ("rvk_ball_table_count", i32, (c_void_p, POINTER(u32))),
    ("rvk_ball_table_contains", i32, (c_void_p, u32, POINTER(i32))),
    ("rvk_ball_table_contains_batch", i32, (c_void_p, c_void_p, i32, u8p)),
    ("rvk_ball_table_bits", i32, (c_void_p, u8p, i64)),
    ("rvk_ball_grid_preset", i32, (i32, _GRID_P)),
    ("rvk_ball_table_generate", i32, (c_void_p, POINTER(BallTexture), _GRID_P, i32, ProgressFn,
                                      c_void_p)),
    ("rvk_ball_table_info_get", i32, (c_void_p, POINTER(BallTableInfo))),
    ("rvk_ball_table_save", i32, (c_void_p, u8p, i64, POINTER(i64))),
    ("rvk_ball_table_load", i32, (c_void_p, u8p, i64)),
    ("rvk_ball_table_save_file", i32, (c_void_p, cstr)),
    ("rvk_ball_table_load_file", i32, (c_void_p, cstr)),
    # §5 ball check
    ("rvk_ball_check_params_default", i32, (_BCP_P,)),
    ("rvk_ball_check", i32, (u8p, i64, i32, i32, c_void_p, POINTER(BallCandidate), _BCP_P,
                             _BCR_P)),
    ("rvk_ball_check_batch", i32, (u8p, i64, i32, i32, c_void_p, POINTER(BallCandidate), i32,
                                   _BCP_P, _BCR_P)),
    ("rvk_ball_check_camera", i32, (u8p, i64, i32, i32, c_void_p, POINTER(Camera),
                                    POINTER(BallCandidate3d), _BCP_P, _BCR_P)),
    ("rvk_ball_check_camera_batch", i32, (u8p, i64, i32, i32, c_void_p, POINTER(Camera),
                                          POINTER(BallCandidate3d), i32, _BCP_P, _BCR_P)),
    # Demo support
    ("rvk_render_demo_frame", i32, (i32, i32, u8p, i64)),
)

# ---- loading --------------------------------------------------------------------------------

_HERE = Path(__file__).resolve().parent


def library_names():
    """File names librvk may have on this platform, the ABI-specific one first."""
    if sys.platform == "win32":
        return ["rvk.dll", "librvk.dll"]
    if sys.platform == "darwin":
        return ["librvk.%d.dylib" % ABI_VERSION, "librvk.dylib"]
    return ["librvk.so.%d" % ABI_VERSION, "librvk.so"]


def search_paths():
    """(origin, path) of the explicit candidates, in search order, every path absolute:
    $RVK_LIBRARY (a file, or a folder holding librvk; made absolute against the current
    directory, as the user named it), else the package folder (where pip install puts the
    library it builds), then <repo>/build/kernels when the package sits in an rvk source tree.
    (The system steps, system_candidates(), come after these.)"""
    env = os.environ.get("RVK_LIBRARY")
    if env:
        p = Path(os.path.abspath(env))
        if p.is_dir():
            return [("RVK_LIBRARY", str(p / n)) for n in library_names()]
        return [("RVK_LIBRARY", str(p))]
    out = [("package folder", str(_HERE / n)) for n in library_names()]
    repo = _HERE.parents[2]
    if (repo / "include" / "rvk" / "rvk.h").is_file():
        out += [("build tree", str(repo / "build" / "kernels" / n)) for n in library_names()]
    return out


def open_library(path, origin="", expected_abi=ABI_VERSION):
    """Loads one library file, given by its absolute path, and checks its ABI version; raises
    LibraryError. A bare or relative name is refused: the dynamic loader would search for it
    (LD_LIBRARY_PATH, whose empty elements mean the current directory) or resolve it against
    the current directory, and could load a planted file."""
    where = "%s (%s)" % (path, origin) if origin else str(path)
    if not os.path.isabs(str(path)):
        raise LibraryError("rvk: refusing to load %s: not an absolute path" % where)
    try:
        cdll = ctypes.CDLL(str(path))
    except OSError as e:
        raise LibraryError("rvk: cannot load %s: %s" % (where, e)) from None
    try:
        abi_fn = cdll.rvk_abi_version
    except AttributeError:
        raise LibraryError("rvk: %s is not an rvk library (no rvk_abi_version)" % where) from None
    abi_fn.restype, abi_fn.argtypes = c_int32, ()
    abi = abi_fn()
    if abi != expected_abi:
        raise LibraryError(
            "rvk: %s has ABI version %d, but these Python bindings were written for ABI version "
            "%d; use a library and bindings from the same rvk release (RVK_LIBRARY selects the "
            "library file)" % (where, abi, expected_abi))
    return cdll


def ld_library_path_candidates():
    """librvk.so.<ABI> in each absolute $LD_LIBRARY_PATH folder (Linux), in order. Empty
    elements (which the dynamic loader reads as the current directory: `/x:`, `:`, `:/x`,
    `/x::/y`) and relative folders are skipped, so a library planted in whatever directory
    Python runs in is never picked up."""
    if not sys.platform.startswith("linux"):
        return []
    dirs = [d for d in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if os.path.isabs(d)]
    return [os.path.join(d, library_names()[0]) for d in dirs]


def ldconfig_candidates(ldconfig_output=None):
    """Absolute paths of librvk.so.<ABI> in the loader's cache (`ldconfig -p`, the system
    libraries: /usr/lib, /usr/local/lib after `ldconfig`, /etc/ld.so.conf.d), for this
    machine's word size. Never a bare name (ctypes.util.find_library returns one, which the
    loader would then search for along LD_LIBRARY_PATH, current directory included)."""
    if not sys.platform.startswith("linux"):
        return []
    if ldconfig_output is None:
        for exe in ("/sbin/ldconfig", "/usr/sbin/ldconfig"):
            if os.path.isfile(exe):
                break
        else:
            return []
        try:
            import subprocess
            ldconfig_output = subprocess.run([exe, "-p"], capture_output=True, text=True,
                                             env={"LC_ALL": "C", "LANG": "C"}, timeout=30).stdout
        except (OSError, subprocess.SubprocessError):
            return []
    want = library_names()[0]
    bits64 = sys.maxsize > 2 ** 32
    out = []
    for line in ldconfig_output.splitlines():
        name, sep, path = line.strip().partition(" => ")
        if not sep or name.split(" (")[0] != want:
            continue
        flags = name.partition(" (")[2]
        if bits64 != ("64" in flags):
            continue
        path = path.strip()
        if os.path.isabs(path) and path not in out:
            out.append(path)
    return out


def system_candidates():
    """(origin, absolute path) of the system steps: $LD_LIBRARY_PATH's absolute folders, then the
    loader cache."""
    return ([("LD_LIBRARY_PATH", p) for p in ld_library_path_candidates()]
            + [("system", p) for p in ldconfig_candidates()])


def find_and_open():
    """The first existing candidate is loaded (and must be right: no silent fall-through).
    Only absolute paths are ever handed to the loader."""
    env_set = bool(os.environ.get("RVK_LIBRARY"))
    tried = []
    for origin, path in search_paths():
        if os.path.isfile(path):
            return open_library(path, origin), path
        tried.append(path)
    if env_set:
        raise LibraryError("rvk: RVK_LIBRARY=%s does not name an rvk library file (or a folder "
                           "holding %s)" % (os.environ["RVK_LIBRARY"], " or ".join(library_names())))
    for origin, path in system_candidates():
        if os.path.isfile(path):
            return open_library(path, origin), path
        tried.append(path)
    raise LibraryError("rvk: librvk not found. Searched: $RVK_LIBRARY (unset), %s, the absolute "
                       "folders of $LD_LIBRARY_PATH and the loader cache (ldconfig -p). Install the "
                       "package with pip (it builds and ships the library), build it (cmake -S . -B "
                       "build && cmake --build build) or set RVK_LIBRARY to the library file."
                       % ", ".join(tried))


class _Unavailable:
    """Stands in for a declared function the loaded library does not export."""

    def __init__(self, name, path):
        self.__name__, self._path = name, path

    def __call__(self, *args, **kwargs):
        raise UnavailableError("%s is not exported by %s (the library is older than these "
                               "bindings, or was built without it)" % (self.__name__, self._path))

    def __bool__(self):
        return False


def bind(cdll, path):
    """A namespace of every FUNCTIONS entry, with argtypes/restype set (or _Unavailable)."""
    ns = SimpleNamespace()
    for name, restype, argtypes in FUNCTIONS:
        try:
            fn = getattr(cdll, name)
        except AttributeError:
            fn = _Unavailable(name, path)
        else:
            fn.restype, fn.argtypes = restype, argtypes
        setattr(ns, name, fn)
    return ns


def available(name):
    """True if the loaded library exports the declared function `name`."""
    return bool(getattr(lib, name))


_cdll, LIBRARY_PATH = find_and_open()
lib = bind(_cdll, LIBRARY_PATH)


# ---- §7 ball contour fit and one-call detection (one block: constants, structs, functions,
# bound onto `lib` like the declarations above) -----------------------------------------------

RVK_KERNEL_BALL_FIT = 9
RVK_BALL_FIT_MIN_RADIUS = 2
RVK_BALL_FIT_MAX_RADIUS = 512
RVK_BALL_FIT_MAX_HALF_WINDOW = 255
RVK_CONTOUR_MAX_POINTS = 4096
RVK_BALL_FIT_MAX_COORD = 16777216
RVK_BALL_REJECT_WEAK_FIT = 5


class BallFitCandidate(ctypes.Structure):
    """rvk_ball_fit_candidate: integer centre, radius range and half-window of one fit."""

    _c_name_ = "rvk_ball_fit_candidate"
    _fields_ = [("x", c_int32), ("y", c_int32), ("radius_min", c_int32), ("radius_max", c_int32),
                ("half_window", c_int32)]


class BallFitResult(ctypes.Structure):
    """rvk_ball_fit_result (BallFitResult() sets struct_size)."""

    _c_name_ = "rvk_ball_fit_result"
    _fields_ = [("struct_size", c_uint32), ("x", c_int32), ("y", c_int32), ("radius", c_int32),
                ("x16", c_int32), ("y16", c_int32), ("radius16", c_int32), ("response", c_int32)]

    def __init__(self):
        super().__init__(struct_size=ctypes.sizeof(BallFitResult))


class BallFitCameraParams(ParamStruct):
    """rvk_ball_fit_camera_params: half_window (default 4), step_min / step_max (-3 / 3)."""

    _c_name_ = "rvk_ball_fit_camera_params"
    _defaults_ = "rvk_ball_fit_camera_params_default"
    _fields_ = [("struct_size", c_uint32), ("half_window", c_int32), ("step_min", c_int32),
                ("step_max", c_int32)]


class BallDetectParams(ParamStruct):
    """rvk_ball_detect_params (defaults: CNS sigma 10, window 70 % of the radius guess, at most
    64, radii +-25 %, no response gate, 3 rechecks inside the fit, bonus 1.5, contrast 0.4)."""

    _c_name_ = "rvk_ball_detect_params"
    _defaults_ = "rvk_ball_detect_params_default"
    _fields_ = [("struct_size", c_uint32), ("cns_min_contrast", c_int32),
                ("window_percent", c_int32), ("max_half_window", c_int32),
                ("radius_percent", c_int32), ("min_response", c_int32),
                ("recheck_steps", c_int32), ("reserved", c_int32),
                ("brightness_bonus", c_double), ("check_min_contrast", c_double)]


class BallDetectResult(ctypes.Structure):
    """rvk_ball_detect_result (BallDetectResult() sets struct_size)."""

    _c_name_ = "rvk_ball_detect_result"
    _fields_ = [("struct_size", c_uint32), ("verdict", c_int32), ("x", c_int32), ("y", c_int32),
                ("radius", c_int32), ("x16", c_int32), ("y16", c_int32), ("radius16", c_int32),
                ("response", c_int32), ("check_index", c_int32), ("pattern", c_uint32),
                ("threshold", c_int32), ("mean_dark", c_int32), ("mean_bright", c_int32),
                ("cx", c_double), ("cy", c_double), ("checked_radius", c_double)]

    def __init__(self):
        super().__init__(struct_size=ctypes.sizeof(BallDetectResult))


STRUCTS = STRUCTS + (BallFitCandidate, BallFitResult, BallFitCameraParams, BallDetectParams,
                     BallDetectResult)

_BFC_P, _BFR_P = POINTER(BallFitCandidate), POINTER(BallFitResult)
_BDP_P, _BDR_P = POINTER(BallDetectParams), POINTER(BallDetectResult)
_FIT_FUNCTIONS = (
    ("rvk_ball_fit_grid_count", i32, (_BFC_P, POINTER(c_int64))),
    ("rvk_ball_fit", i32, (u8p, i64, i32, i32, _BFC_P, _BFR_P, c_void_p, i64)),
    ("rvk_ball_fit_batch", i32, (u8p, i64, i32, i32, _BFC_P, i32, _BFR_P)),
    ("rvk_contour_fit", i32, (u8p, i64, i32, i32, c_void_p, c_void_p, i32, i32, i32, i32, _BFR_P,
                              c_void_p, i64)),
    ("rvk_ball_fit_camera_params_default", i32, (POINTER(BallFitCameraParams),)),
    ("rvk_ball_fit_camera", i32, (u8p, i64, i32, i32, POINTER(Camera), POINTER(BallCandidate3d),
                                  POINTER(BallFitCameraParams), _BFR_P, c_void_p, i64)),
    ("rvk_ball_detect_params_default", i32, (_BDP_P,)),
    ("rvk_ball_detect_plan", i32, (POINTER(BallCandidate), _BDP_P, _BFC_P, _RECT_P)),
    ("rvk_ball_detect_scratch_bytes", i32, (i32, i32, POINTER(c_int64))),
    ("rvk_ball_detect", i32, (u8p, i64, i32, i32, c_void_p, POINTER(BallCandidate), _BDP_P,
                              c_void_p, i64, _BDR_P)),
    ("rvk_ball_detect_batch", i32, (u8p, i64, i32, i32, c_void_p, POINTER(BallCandidate), i32,
                                    _BDP_P, c_void_p, i64, _BDR_P)),
)
FUNCTIONS = FUNCTIONS + _FIT_FUNCTIONS
for _n, _fn in vars(bind(_cdll, LIBRARY_PATH)).items():
    if any(_n == f[0] for f in _FIT_FUNCTIONS):
        setattr(lib, _n, _fn)
del _n, _fn
