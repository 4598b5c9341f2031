"""rvk.cns: contrast-normalised Sobel of a gray plane (SPEC §3, rvk_cns / rvk_cns_rois).

The result holds, per pixel, two bytes (gx + 128, gy + 128) with gx, gy in -127 ... 127
(positive when brightness grows rightwards / downwards); border pixels are (128, 128).
rvk.cns_signed() turns such a result into the signed gradients.
"""

import ctypes

from ._arrays import Exports, int32, new_plane, np, plane_in, plane_out
from ._capi import CnsParams, Error, Rect, lib

DEFAULT_MIN_CONTRAST = 10  # SPEC §3 (rvk_cns_params_default)
_PARAMS = {}  # min_contrast -> a CnsParams never mutated after creation (shared read-only)
_FLIP = bytes(i ^ 0x80 for i in range(256))  # value <-> value - 128 as a two's-complement byte


def _params_ref(min_contrast):
    v = int32(min_contrast, "min_contrast")
    p = _PARAMS.get(v)
    if p is None:
        p = CnsParams(min_contrast=v)  # out-of-range values reach the C check (RVK_ERR_BAD_PARAM)
        if 0 <= v <= 255:
            _PARAMS[v] = p
    return ctypes.byref(p)


def _rects(rois):
    """A ctypes array of rvk_rect (or None) and its length, from the `rois` argument."""
    if np is not None and isinstance(rois, np.ndarray):
        if rois.dtype.kind not in "iu":
            raise TypeError("rois: expected an integer array, got dtype %s" % rois.dtype)
        if rois.ndim != 2 or rois.shape[1] != 4:
            raise ValueError("rois: expected an array of shape (N, 4) of (x, y, width, height), "
                             "got shape %s" % (rois.shape,))
        if rois.size and (int(rois.min()) < -2 ** 31 or int(rois.max()) >= 2 ** 31):
            raise ValueError("rois: a value does not fit a 32-bit integer")
        n = rois.shape[0]
        if n >= 2 ** 31:
            raise ValueError("rois: more than 2**31 - 1 rectangles")
        flat = np.ascontiguousarray(rois, dtype=np.int32)
        return ((Rect * n).from_buffer_copy(flat.tobytes()) if n else None), n
    if isinstance(rois, (str, bytes, bytearray, memoryview)):
        raise TypeError("rois: expected a sequence of (x, y, width, height) tuples, got %s"
                        % type(rois).__name__)
    try:
        items = list(rois)
    except TypeError:
        raise TypeError("rois: expected a sequence of (x, y, width, height) tuples or an (N, 4) "
                        "integer array, got %s" % type(rois).__name__) from None
    rects = (Rect * len(items))()
    for i, item in enumerate(items):
        arg = "rois[%d]" % i
        if isinstance(item, Rect):
            rects[i] = item
            continue
        if isinstance(item, (str, bytes)):
            fields = None
        else:
            try:
                fields = tuple(item)
            except TypeError:
                fields = None
        if fields is None:
            raise TypeError("%s: expected an (x, y, width, height) tuple or rvk.Rect, got %s (rois "
                            "is a sequence of rectangles: put a single one in a list)"
                            % (arg, type(item).__name__))
        if len(fields) != 4:
            raise ValueError("%s: expected 4 values (x, y, width, height), got %d"
                             % (arg, len(fields)))
        rects[i] = Rect(*(int32(v, "%s[%d]" % (arg, j)) for j, v in enumerate(fields)))
    return (rects if items else None), len(items)


def _zero_plane(width, height, bpp):
    """Like new_plane, but zero-filled (the ROI result outside the rectangles)."""
    if width <= 0 or height <= 0:
        return new_plane(width, height, bpp)
    if np is not None:
        a = np.zeros((height, width, bpp), np.uint8)
        return a, a.__array_interface__["data"][0], width * bpp
    obj = bytearray(width * height * bpp)
    return obj, ctypes.addressof((ctypes.c_char * len(obj)).from_buffer(obj)), width * bpp


def cns(gray, min_contrast=DEFAULT_MIN_CONTRAST, rois=None, out=None, *, width=None, height=None,
        stride=None):
    """Contrast-normalised Sobel (SPEC §3) of a W x H gray plane.

    gray          numpy uint8 array (H, W) with contiguous rows and any row stride (crops and
                  row-strided views are passed without a copy); or a bytes-like object with
                  width=, height= (and stride= for padded rows).
    min_contrast  sigma in gray levels, 0 ... 255 (default 10).
    rois          None: the whole image (rvk_cns). Else a sequence of (x, y, width, height)
                  tuples (or rvk.Rect), or an (N, 4) integer array: only the output pixels
                  inside these rectangles are written (rvk_cns_rois), with exactly the bytes a
                  whole-image call gives there; rectangles are clipped to the image, may overlap,
                  be empty or lie outside.
    out           an array to fill instead of allocating: numpy uint8 (H, W, 2) or (H, 2W) with
                  contiguous rows (any row stride), or a writable bytes-like object of 2*W*H
                  bytes. With rois, its bytes outside the rectangles are left untouched.
    Returns `out`, or a new numpy uint8 array of shape (H, W, 2) (a bytearray of 2*W*H bytes
    without numpy): [..., 0] = gx + 128, [..., 1] = gy + 128. A new array for a rois call is
    zero-filled, so its pixels outside every rectangle are (0, 0), a value CNS never produces
    (its bytes are 1 ... 255). rvk.cns_signed(result) gives int8 gx, gy.
    Raises TypeError / ValueError (naming the argument) for arguments that are not planes,
    rectangles or integers, rvk.Error for a C status (sizes <= 0, small strides, min_contrast
    outside 0 ... 255, a rectangle with a negative size, out overlapping gray, ...).
    """
    pref = _params_ref(min_contrast)
    exports = Exports()
    try:
        src, src_stride, w, h = plane_in(gray, "gray", 1, width, height, stride, exports)
        rects = None
        if rois is not None:
            rects, count = _rects(rois)
        if out is None:
            obj, dst, dst_stride = (new_plane if rois is None else _zero_plane)(w, h, 2)
        else:
            obj = out
            dst, dst_stride = plane_out(out, "out", 2, w, h, exports)
        if rois is None:
            function = "rvk_cns"
            status = lib.rvk_cns(src, src_stride, w, h, pref, dst, dst_stride)
        else:
            function = "rvk_cns_rois"
            status = lib.rvk_cns_rois(src, src_stride, w, h, pref, rects, count, dst, dst_stride)
    finally:
        exports.release()
    if status:
        raise Error(status, function)
    return obj


def cns_signed(result, inplace=False):
    """The signed gradients of a cns() result: value - 128 as int8 (gx, gy in -127 ... 127).

    For a numpy uint8 array: a new int8 array of the same shape, or with inplace=True the same
    memory flipped in place (value ^ 0x80, which is value - 128 in two's complement) and
    returned as an int8 view, without a copy; the uint8 array then no longer holds CNS bytes.
    For other bytes-like objects: a memoryview of format 'b' (signed bytes), over a new
    bytearray, or with inplace=True over the (writable) object itself.
    Pixels a rois call did not write, (0, 0) in a zero-filled result, become (-128, -128).
    """
    if np is not None and isinstance(result, np.ndarray):
        if result.dtype != np.uint8:
            raise TypeError("result: expected dtype uint8, got %s" % result.dtype)
        if inplace:
            if not result.flags.writeable:
                raise ValueError("result: the array is read-only (inplace=True)")
            np.bitwise_xor(result, 0x80, out=result)
            return result.view(np.int8)
        return np.bitwise_xor(result, 0x80).view(np.int8)
    try:
        view = memoryview(result)
    except TypeError:
        raise TypeError("result: expected a numpy array or a bytes-like object, got %s"
                        % type(result).__name__) from None
    if view.itemsize != 1 or view.format not in ("B", "b", "c"):
        raise TypeError("result: expected bytes (uint8 items), got items of format %r"
                        % view.format)
    if not view.c_contiguous:
        raise ValueError("result: expected a contiguous buffer")
    flat = view if view.ndim == 1 and view.format == "B" else view.cast("B")
    if not inplace:
        return memoryview(bytearray(flat.tobytes().translate(_FLIP))).cast("b")
    if flat.readonly:
        raise ValueError("result: the buffer is read-only (inplace=True)")
    flat[:] = flat.tobytes().translate(_FLIP)
    return flat.cast("b")


__all__ = ["DEFAULT_MIN_CONTRAST", "cns", "cns_signed"]
