"""Turning numpy arrays and buffer-protocol objects into (address, stride, width, height).

Accepted planes of `bpp` bytes per pixel:
  * numpy uint8 arrays of shape (H, W*bpp), or (H, W, bpp) when bpp > 1, whose rows are each
    contiguous; the row stride may be anything >= a row (a crop of a bigger image works
    without a copy). Rows must not run backwards or overlap.
  * any other object with the buffer protocol (bytes, bytearray, memoryview, array.array, mmap,
    a 1-D numpy array) holding contiguous bytes, with width= and height= given (and stride=
    for padded rows). Its size must be between (H-1)*stride + W*bpp and H*stride bytes.
Outputs must in addition be writable. Problems raise TypeError (wrong kind of object, wrong
dtype, missing size) or ValueError (wrong shape, strides or size, read-only), naming the
argument; whatever the C library checks itself (sizes <= 0, odd widths, small strides, overlap)
is left to it, so that its status comes back as rvk.Error.

New planes are numpy arrays when numpy is installed (the outputs of one call: views of one
block), bytearrays (W*H*bpp bytes) otherwise.
"""

import ctypes
from ctypes import POINTER, c_char_p, c_int, c_ssize_t, c_void_p

try:  # numpy is optional: bytes-like objects work without it
    import numpy as np
except ImportError:  # pragma: no cover - exercised by test_nonumpy in a subprocess
    np = None

_U8 = np.dtype(np.uint8) if np is not None else None
_I32 = 2 ** 31
_I64 = 2 ** 63


def int32(value, arg):
    """`value` as a Python int that fits int32_t (ctypes would truncate silently)."""
    try:
        v = value.__index__()
    except (AttributeError, TypeError):
        raise TypeError("%s: expected an integer, got %s" % (arg, type(value).__name__)) from None
    if not -_I32 <= v < _I32:
        raise ValueError("%s: %d does not fit a 32-bit integer" % (arg, v))
    return v


def int64(value, arg):
    try:
        v = value.__index__()
    except (AttributeError, TypeError):
        raise TypeError("%s: expected an integer, got %s" % (arg, type(value).__name__)) from None
    if not -_I64 <= v < _I64:
        raise ValueError("%s: %d does not fit a 64-bit integer" % (arg, v))
    return v


# ---- buffer protocol without numpy: PyObject_GetBuffer / PyBuffer_Release -------------------


class _PyBuffer(ctypes.Structure):  # CPython's Py_buffer (part of the stable ABI)
    _fields_ = [("buf", c_void_p), ("obj", c_void_p), ("len", c_ssize_t),
                ("itemsize", c_ssize_t), ("readonly", c_int), ("ndim", c_int),
                ("format", c_char_p), ("shape", c_void_p), ("strides", c_void_p),
                ("suboffsets", c_void_p), ("internal", c_void_p)]


_get_buffer = ctypes.pythonapi.PyObject_GetBuffer
_get_buffer.argtypes, _get_buffer.restype = (ctypes.py_object, POINTER(_PyBuffer), c_int), c_int
_release_buffer = ctypes.pythonapi.PyBuffer_Release
_release_buffer.argtypes, _release_buffer.restype = (POINTER(_PyBuffer),), None

_PyBUF_WRITABLE, _PyBUF_FORMAT, _PyBUF_C_CONTIGUOUS = 0x1, 0x4, 0x38
_BYTE_FORMATS = (None, b"B", b"b", b"c")


class Exports:
    """Buffers exported for the duration of one C call (so a bytearray cannot be resized or
    freed under it); release() after the call."""

    __slots__ = ("_views",)

    def __init__(self):
        self._views = []

    def get(self, obj, arg, writable):
        """(address, nbytes) of obj's contiguous byte buffer."""
        view = _PyBuffer()
        flags = _PyBUF_FORMAT | _PyBUF_C_CONTIGUOUS | (_PyBUF_WRITABLE if writable else 0)
        try:
            _get_buffer(obj, ctypes.byref(view), flags)
        except (BufferError, ValueError) as e:  # numpy raises ValueError for read-only
            if writable and self._readable(obj, flags & ~_PyBUF_WRITABLE):
                raise ValueError("%s: the buffer is read-only" % arg) from None
            raise ValueError("%s: expected a contiguous buffer (%s)" % (arg, e)) from None
        except TypeError:
            raise TypeError("%s: expected a numpy array or a bytes-like object, got %s"
                            % (arg, type(obj).__name__)) from None
        self._views.append(view)
        if view.itemsize != 1 or view.format not in _BYTE_FORMATS:
            raise TypeError("%s: expected bytes (uint8 items), got items of format %r"
                            % (arg, (view.format or b"B").decode()))
        return view.buf or 0, view.len

    @staticmethod
    def _readable(obj, flags):
        view = _PyBuffer()
        try:
            _get_buffer(obj, ctypes.byref(view), flags)
        except (BufferError, ValueError):
            return False
        _release_buffer(ctypes.byref(view))
        return True

    def release(self):
        for view in self._views:
            _release_buffer(ctypes.byref(view))
        self._views.clear()


# ---- planes ---------------------------------------------------------------------------------


def _numpy_plane(a, arg, bpp, output):
    """(address, stride, width, height) of a 2-D/3-D numpy array, or raises."""
    if a.dtype is not _U8 and a.dtype != _U8:
        raise TypeError("%s: expected dtype uint8, got %s" % (arg, a.dtype))
    shape, strides = a.shape, a.strides
    h = shape[0]
    if a.size == 0 and a.ndim in (2, 3):
        # An empty plane: numpy gives it strides (0, 0), which say nothing; its size is what is
        # wrong, and the C library says so (RVK_ERR_BAD_SIZE, width = ..., height = 0).
        if a.ndim == 3 and shape[2] != bpp:
            raise ValueError("%s: expected a uint8 array of shape (H, %dW) or (H, W, %d), got shape %s"
                             % (arg, bpp, bpp, shape))
        w = shape[1] if a.ndim == 3 else shape[1] // bpp
        if output and not a.flags.writeable:
            raise ValueError("%s: the array is read-only" % arg)
        return a.__array_interface__["data"][0] or 0, w * bpp, w, h
    if a.ndim == 2:
        if shape[1] % bpp:
            raise ValueError("%s: shape %s: a row of %d-byte pixels needs a multiple of %d bytes"
                             % (arg, shape, bpp, bpp))
        w = shape[1] // bpp
        if shape[1] > 1 and strides[1] != 1:
            raise ValueError("%s: the bytes of each row must be contiguous (strides %s)" % (arg, strides))
    elif a.ndim == 3 and bpp > 1 and shape[2] == bpp:
        w = shape[1]
        if strides[2] != 1 or (w > 1 and strides[1] != bpp):
            raise ValueError("%s: the bytes of each row must be contiguous (strides %s)" % (arg, strides))
    else:
        want = "(H, W)" if bpp == 1 else "(H, %dW) or (H, W, %d)" % (bpp, bpp)
        raise ValueError("%s: expected a uint8 array of shape %s, got shape %s" % (arg, want, shape))
    row = w * bpp
    stride = strides[0]
    if h > 1 and stride < row:
        raise ValueError("%s: rows run backwards or overlap (row stride %d for %d-byte rows)"
                         % (arg, stride, row))
    if h <= 1:
        stride = row
    if output and not a.flags.writeable:
        raise ValueError("%s: the array is read-only" % arg)
    if w >= _I32 or h >= _I32:
        raise ValueError("%s: shape %s: more than 2**31 - 1 pixels per row or column" % (arg, shape))
    return a.__array_interface__["data"][0], stride, w, h


def _check_size(arg, nbytes, w, h, bpp, stride):
    row = w * bpp
    if w <= 0 or h <= 0 or stride < row:
        return  # the C library reports these (RVK_ERR_BAD_SIZE, RVK_ERR_STRIDE_TOO_SMALL)
    need, most = (h - 1) * stride + row, h * stride
    if not need <= nbytes <= most:
        span = "%d" % need if need == most else "%d to %d" % (need, most)
        raise ValueError("%s: %d bytes, but %dx%d pixels of %d bytes with stride %d need %s"
                         % (arg, nbytes, w, h, bpp, stride, span))


def _require_buffer(obj, arg):
    """TypeError unless obj has the buffer protocol (before asking for width=/height=, which
    would not help a list)."""
    try:
        memoryview(obj).release()
    except TypeError:
        hint = " (convert it: numpy.asarray(x, numpy.uint8), or bytes(x))" if isinstance(obj, (list, tuple)) else ""
        raise TypeError("%s: expected a numpy array or a bytes-like object, got %s%s"
                        % (arg, type(obj).__name__, hint)) from None


def plane_in(obj, arg, bpp, width, height, stride, exports):
    """(address, stride, width, height) of an input plane."""
    if np is not None and isinstance(obj, np.ndarray) and obj.ndim >= 2:
        ptr, st, w, h = _numpy_plane(obj, arg, bpp, False)
        if (width is not None and width != w) or (height is not None and height != h):
            raise ValueError("%s: shape %s is %dx%d pixels, but width=%r, height=%r"
                             % (arg, obj.shape, w, h, width, height))
        if stride is not None and stride != st:
            raise ValueError("%s: its row stride is %d, but stride=%r" % (arg, st, stride))
        return ptr, st, w, h
    _require_buffer(obj, arg)
    if width is None or height is None:
        raise TypeError("%s: a %s needs width= and height= (numpy arrays carry their shape)"
                        % (arg, type(obj).__name__))
    w, h = int32(width, "width"), int32(height, "height")
    st = w * bpp if stride is None else int64(stride, "stride")
    ptr, nbytes = exports.get(obj, arg, False)
    _check_size(arg, nbytes, w, h, bpp, st)
    return ptr, st, w, h


def plane_out(obj, arg, bpp, width, height, exports):
    """(address, stride) of a caller's output plane of width x height pixels."""
    if np is not None and isinstance(obj, np.ndarray) and obj.ndim >= 2:
        ptr, st, w, h = _numpy_plane(obj, arg, bpp, True)
        if w != width or h != height:
            raise ValueError("%s: shape %s is %dx%d pixels, the frame %dx%d"
                             % (arg, obj.shape, w, h, width, height))
        return ptr, st
    ptr, nbytes = exports.get(obj, arg, True)
    _check_size(arg, nbytes, width, height, bpp, width * bpp)
    return ptr, width * bpp


def new_planes(count, width, height, bpp):
    """[(object, address, stride)] of `count` fresh planes. With numpy they are views of ONE
    block: a call's outputs are then freed together, which lets the allocator reuse the block
    on the next call (separate >128 KiB arrays are returned to the OS and page-faulted in again
    every time: 1.3 ms of CPU per 640x480 pair measured)."""
    if count == 1 or np is None or width <= 0 or height <= 0:
        return [new_plane(width, height, bpp) for _ in range(count)]
    block = np.empty((count, height, width) if bpp == 1 else (count, height, width, bpp), np.uint8)
    base, size = block.__array_interface__["data"][0], width * height * bpp
    return [(block[i], base + i * size, width * bpp) for i in range(count)]


def new_plane(width, height, bpp):
    """(object, address, stride) of a fresh plane; a 1-byte dummy for sizes the C call refuses."""
    if width <= 0 or height <= 0:
        obj = bytearray(1)
        return obj, ctypes.addressof((ctypes.c_char * 1).from_buffer(obj)), width * bpp
    if np is not None:
        a = np.empty((height, width) if bpp == 1 else (height, width, bpp), np.uint8)
        return a, a.__array_interface__["data"][0], width * bpp
    obj = bytearray(width * height * bpp)
    return obj, ctypes.addressof((ctypes.c_char * len(obj)).from_buffer(obj)), width * bpp
