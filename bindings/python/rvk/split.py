"""rvk.split: YUV 4:2:2 -> gray, colour class, saturation, hue (SPEC §1, rvk_yuv422_split)."""

import ctypes
from collections.abc import Mapping

from . import _capi
from ._arrays import Exports, int32, new_planes, plane_in, plane_out
from ._capi import Error, SplitParams, lib

OUTPUTS = ("gray", "class", "saturation", "hue")  # in the C function's argument order
_SLOT = {name: 2 * i for i, name in enumerate(OUTPUTS)}
FORMATS = {"yuyv": _capi.RVK_FORMAT_YUYV, "uyvy": _capi.RVK_FORMAT_UYVY}


def format_code(fmt, arg="fmt"):
    """'yuyv' / 'uyvy' (any case) or an RVK_FORMAT_* int -> the int."""
    if fmt == "yuyv":  # the common case first: this runs on every call
        return _capi.RVK_FORMAT_YUYV
    if isinstance(fmt, str):
        try:
            return FORMATS[fmt.lower()]
        except KeyError:
            raise ValueError("%s: unknown pixel format %r (expected %s)"
                             % (arg, fmt, " or ".join(repr(k) for k in FORMATS))) from None
    return int32(fmt, arg)


def params_ref(params, cls, arg="params"):
    """None (C defaults), a `cls` instance, or a mapping of field overrides -> a byref."""
    if params is None:
        return None
    if isinstance(params, cls):
        return ctypes.byref(params)
    if isinstance(params, Mapping):
        return ctypes.byref(cls(**params))
    raise TypeError("%s: expected rvk.%s, a dict of its fields or None, got %s"
                    % (arg, cls.__name__, type(params).__name__))


DEFAULT_OUTPUTS = ("gray", "class")


def output_names(outputs, out, valid, default):
    """The requested outputs, in the caller's order, without duplicates. `outputs` None or the
    very `default` object (the signature's default) means `default`, or the keys of `out`."""
    if out is not None and not isinstance(out, Mapping):
        raise TypeError("out: expected a dict of output name -> array, got %s" % type(out).__name__)
    if outputs is None or outputs is default:
        names = tuple(out) if out else default
    elif isinstance(outputs, str):
        names = (outputs,)
    else:
        try:
            names = tuple(dict.fromkeys(outputs))
        except TypeError:
            raise TypeError("outputs: expected a name or a sequence of names, got %s"
                            % type(outputs).__name__) from None
    for n in names:
        if n not in valid:
            raise ValueError("outputs: unknown output %r (valid: %s)" % (n, ", ".join(valid)))
    if out:
        extra = [k for k in out if k not in names]
        if extra:
            raise ValueError("out: %s not among the requested outputs %s" % (extra, names))
    return names


def split(frame, fmt="yuyv", params=None, outputs=DEFAULT_OUTPUTS, out=None, *, width=None,
          height=None, stride=None):
    """Splits a packed YUV 4:2:2 frame into W x H uint8 planes in one pass.

    frame    numpy uint8 array (H, 2W) or (H, W, 2), rows contiguous, any row stride (crops
             work without a copy); or a bytes-like object with width=, height= (and stride=
             for padded rows).
    fmt      'yuyv' (Y0 U Y1 V, the NAO's) or 'uyvy'.
    params   rvk.SplitParams, a dict of its fields, or None for the defaults.
    outputs  names among 'gray', 'class', 'saturation', 'hue' (or one name); by default
             ('gray', 'class'), or the keys of `out` when `out` is given without `outputs`.
    out      {name: array} to fill instead of allocating (H x W uint8, writable; rows may be
             strided); the other requested outputs are allocated.
    Returns {name: plane} in the order of `outputs`: numpy arrays (H, W) when numpy is
    installed (views of one block per call), else bytearrays of W*H bytes (the caller's own
    objects for `out`). In a loop over frames, `out=` reuses memory and is fastest.
    Raises rvk.Error for a C status (odd width, bad parameter, overlap, ...), TypeError /
    ValueError for arguments that are not planes.
    """
    fmt_c = format_code(fmt)
    pref = params_ref(params, SplitParams)
    names = output_names(outputs, out, OUTPUTS, DEFAULT_OUTPUTS)
    exports = Exports()
    try:
        src, src_stride, w, h = plane_in(frame, "frame", 2, width, height, stride, exports)
        dst = [None, 0, None, 0, None, 0, None, 0]
        result = {}
        fresh = [n for n in names if not out or out.get(n) is None]
        fresh = dict(zip(fresh, new_planes(len(fresh), w, h, 1)))
        for name in names:
            if name in fresh:
                obj, ptr, st = fresh[name]
            else:
                obj = out[name]
                ptr, st = plane_out(obj, "out[%r]" % name, 1, w, h, exports)
            i = _SLOT[name]
            dst[i], dst[i + 1] = ptr, st
            result[name] = obj
        status = lib.rvk_yuv422_split(src, src_stride, w, h, fmt_c, pref, *dst)
    finally:
        exports.release()
    if status:
        raise Error(status, "rvk_yuv422_split")
    return result
