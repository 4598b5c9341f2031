"""rvk.histogram and rvk.otsu: the 256-bin histogram of a gray plane and Otsu's threshold (SPEC §4).

    hist = rvk.histogram(gray)                  # numpy uint32 (256,): hist[v] = pixels of value v
    r = rvk.otsu(gray)                          # OtsuResult(found, threshold, counts, means)
    r = rvk.otsu(gray, rect=(x, y, w, h))       # a rectangle (must lie inside the plane)
    r = rvk.otsu_histogram(hist)                # 256 counts
    r = rvk.otsu_samples(b"\\x10\\x80\\xf0")       # a short list of uint8 values
    s = rvk.HistogramScratch()                  # 256 KiB, reusable (one per thread at a time):
    hist = rvk.histogram(gray, scratch=s)       # the same counts, faster on frames >= 640x480

The threshold t splits dark (<= t) from bright (> t); among the t with both classes non-empty it
maximises S_dark^2 / n_dark + S_bright^2 / n_bright, compared exactly, the lowest t on ties.
With fewer than two distinct values there is none: found False, threshold None (every value
counts as dark). rvk.otsu(data) picks the variant from what `data` is (see its docstring); the
explicit functions never guess.
"""

import ctypes
import threading
from dataclasses import dataclass

from ._arrays import Exports, int32, np, plane_in
from ._capi import Error, OtsuResult as _COtsuResult, Rect, lib

HIST_BINS = 256
_U32_MAX = 2 ** 32 - 1


@dataclass(frozen=True)
class OtsuResult:
    """Outcome of an Otsu call. threshold: t in 0 ... 254 (dark <= t < bright), or None when
    there is no threshold (found False: fewer than two distinct values; then count_dark is the
    number of values, mean_dark their mean (0.0 for none), count_bright 0, mean_bright 0.0)."""

    found: bool
    threshold: object  # int or None
    count_dark: int
    count_bright: int
    mean_dark: float
    mean_bright: float

    @classmethod
    def _from_c(cls, r):
        return cls(bool(r.found), r.threshold if r.found else None, r.count_dark, r.count_bright,
                   r.mean_dark, r.mean_bright)


class HistogramScratch:
    """Scratch memory for histogram(..., scratch=) and otsu_plane(..., scratch=)
    (rvk_histogram_with_scratch / rvk_otsu_plane_with_scratch): allocate once, reuse per frame;
    one call at a time may use it. A call that finds it in use by another call (another
    thread: the GIL is released during the C call) raises RuntimeError instead of computing a
    wrong histogram; give each thread its own scratch."""

    def __init__(self):
        self.nbytes = int(lib.rvk_histogram_scratch_bytes())
        self._buf = ctypes.create_string_buffer(self.nbytes)
        self._busy = threading.Lock()

    def _args(self):
        return ctypes.addressof(self._buf), self.nbytes

    def _claim(self):
        """Marks the scratch in use for one call (release with self._busy.release())."""
        if not self._busy.acquire(blocking=False):
            raise RuntimeError("scratch: this rvk.HistogramScratch is in use by another call "
                               "(another thread); one call at a time may use a scratch: give "
                               "each thread its own")


def _scratch_args(scratch):
    if not isinstance(scratch, HistogramScratch):
        raise TypeError("scratch: expected rvk.HistogramScratch or None, got %s"
                        % type(scratch).__name__)
    return scratch._args()


def _rect_ref(rect):
    """ctypes pointer argument for `rect`: None (whole plane), an rvk.Rect or (x, y, w, h)."""
    if rect is None:
        return None
    if isinstance(rect, Rect):
        return ctypes.byref(Rect(rect.x, rect.y, rect.width, rect.height))
    if isinstance(rect, (str, bytes, bytearray)):
        raise TypeError("rect: expected (x, y, width, height) or rvk.Rect, got %s" % type(rect).__name__)
    try:
        fields = tuple(rect)
    except TypeError:
        raise TypeError("rect: expected (x, y, width, height) or rvk.Rect, got %s"
                        % type(rect).__name__) from None
    if len(fields) != 4:
        raise ValueError("rect: expected 4 values (x, y, width, height), got %d" % len(fields))
    return ctypes.byref(Rect(*(int32(v, "rect[%d]" % i) for i, v in enumerate(fields))))


def histogram(gray, rect=None, *, width=None, height=None, stride=None, scratch=None):
    """Histogram of a W x H gray plane, or of the rectangle `rect` of it (rvk_histogram; with
    scratch=rvk.HistogramScratch(): rvk_histogram_with_scratch, the same counts).

    gray   numpy uint8 (H, W) with contiguous rows, any row stride; or a bytes-like object with
           width=, height= (and stride= for padded rows).
    rect   None (the whole plane), (x, y, width, height) or rvk.Rect; not clipped: it must lie
           inside the plane (else rvk.Error RVK_ERR_BAD_PARAM); a zero size counts nothing.
    Returns numpy uint32 (256,) (a list of 256 ints without numpy).
    """
    rref = _rect_ref(rect)
    sargs = _scratch_args(scratch) if scratch is not None else None
    if np is not None:
        out = np.zeros(HIST_BINS, np.uint32)
        ptr = out.__array_interface__["data"][0]
    else:
        out = (ctypes.c_uint32 * HIST_BINS)()
        ptr = ctypes.addressof(out)
    exports = Exports()
    if sargs is not None:
        scratch._claim()
    try:
        src, st, w, h = plane_in(gray, "gray", 1, width, height, stride, exports)
        if sargs is None:
            status = lib.rvk_histogram(src, st, w, h, rref, ptr)
        else:
            status = lib.rvk_histogram_with_scratch(src, st, w, h, rref, ptr, *sargs)
    finally:
        exports.release()
        if sargs is not None:
            scratch._busy.release()
    if status:
        raise Error(status, "rvk_histogram" if sargs is None else "rvk_histogram_with_scratch")
    return out if np is not None else list(out)


def otsu_plane(gray, rect=None, *, width=None, height=None, stride=None, scratch=None):
    """Otsu over the pixels of a gray plane or a rectangle of it (rvk_otsu_plane, or with
    scratch= rvk_otsu_plane_with_scratch); arguments as histogram()."""
    rref = _rect_ref(rect)
    sargs = _scratch_args(scratch) if scratch is not None else None
    r = _COtsuResult()
    exports = Exports()
    if sargs is not None:
        scratch._claim()
    try:
        src, st, w, h = plane_in(gray, "gray", 1, width, height, stride, exports)
        if sargs is None:
            status = lib.rvk_otsu_plane(src, st, w, h, rref, ctypes.byref(r))
        else:
            status = lib.rvk_otsu_plane_with_scratch(src, st, w, h, rref, ctypes.byref(r), *sargs)
    finally:
        exports.release()
        if sargs is not None:
            scratch._busy.release()
    if status:
        raise Error(status, "rvk_otsu_plane" if sargs is None else "rvk_otsu_plane_with_scratch")
    return OtsuResult._from_c(r)


def otsu_histogram(hist):
    """Otsu on 256 counts (rvk_otsu_histogram): a sequence or 1-D numpy integer array of 256
    non-negative integers, each <= 2**32 - 1 (ValueError otherwise); their sum must be
    <= 2**32 - 1 too (rvk.Error RVK_ERR_SIZE_OVERFLOW)."""
    buf = (ctypes.c_uint32 * HIST_BINS)()
    if np is not None and isinstance(hist, np.ndarray):
        if hist.ndim != 1 or hist.shape[0] != HIST_BINS:
            raise ValueError("hist: expected 256 counts, got shape %s" % (hist.shape,))
        if hist.dtype.kind not in "iu":
            raise TypeError("hist: expected an integer array, got dtype %s" % hist.dtype)
        if int(hist.min()) < 0 or int(hist.max()) > _U32_MAX:
            raise ValueError("hist: counts must be in 0 ... 2**32 - 1")
        ctypes.memmove(buf, np.ascontiguousarray(hist, np.uint32).tobytes(), 4 * HIST_BINS)
    else:
        if isinstance(hist, (str, bytes, bytearray, memoryview)):
            raise TypeError("hist: expected 256 integer counts, got %s (uint8 samples: use "
                            "rvk.otsu_samples)" % type(hist).__name__)
        try:
            values = list(hist)
        except TypeError:
            raise TypeError("hist: expected 256 integer counts, got %s" % type(hist).__name__) from None
        if len(values) != HIST_BINS:
            raise ValueError("hist: expected 256 counts, got %d" % len(values))
        for i, v in enumerate(values):
            try:
                v = v.__index__()
            except (AttributeError, TypeError):
                raise TypeError("hist[%d]: expected an integer, got %s" % (i, type(v).__name__)) from None
            if not 0 <= v <= _U32_MAX:
                raise ValueError("hist[%d]: %d is not in 0 ... 2**32 - 1" % (i, v))
            buf[i] = v
    r = _COtsuResult()
    status = lib.rvk_otsu_histogram(ctypes.addressof(buf), ctypes.byref(r))
    if status:
        raise Error(status, "rvk_otsu_histogram")
    return OtsuResult._from_c(r)


def _sample_bytes(samples):
    """(object to export, address, count) of the sample values, or raises."""
    if np is not None and isinstance(samples, np.ndarray):
        if samples.ndim != 1:
            raise ValueError("samples: expected a 1-D array, got shape %s" % (samples.shape,))
        if samples.dtype != np.uint8:
            if samples.dtype.kind not in "iu":
                raise TypeError("samples: expected integers, got dtype %s" % samples.dtype)
            if samples.size and (int(samples.min()) < 0 or int(samples.max()) > 255):
                raise ValueError("samples: values must be in 0 ... 255")
        return bytes(np.ascontiguousarray(samples, np.uint8).tobytes())
    if isinstance(samples, (bytes, bytearray, memoryview)):
        return bytes(memoryview(samples).cast("B")) if isinstance(samples, memoryview) else bytes(samples)
    if isinstance(samples, str):
        raise TypeError("samples: expected uint8 values, got str")
    try:
        values = list(samples)
    except TypeError:
        raise TypeError("samples: expected a sequence of uint8 values, got %s"
                        % type(samples).__name__) from None
    out = bytearray(len(values))
    for i, v in enumerate(values):
        try:
            v = v.__index__()
        except (AttributeError, TypeError):
            raise TypeError("samples[%d]: expected an integer, got %s" % (i, type(v).__name__)) from None
        if not 0 <= v <= 255:
            raise ValueError("samples[%d]: %d is not in 0 ... 255" % (i, v))
        out[i] = v
    return bytes(out)


def otsu_samples(samples):
    """Otsu on a list of values 0 ... 255 (rvk_otsu_samples; the ball check uses 20): bytes-like,
    a 1-D numpy integer array or a sequence of ints. An empty list is valid (no threshold)."""
    data = _sample_bytes(samples)
    if len(data) >= 2 ** 31:
        raise ValueError("samples: more than 2**31 - 1 values")
    r = _COtsuResult()
    buf = ctypes.create_string_buffer(data, len(data)) if data else None
    status = lib.rvk_otsu_samples(ctypes.addressof(buf) if buf is not None else None, len(data),
                                  ctypes.byref(r))
    if status:
        raise Error(status, "rvk_otsu_samples")
    return OtsuResult._from_c(r)


def otsu(data, rect=None, *, width=None, height=None, stride=None):
    """Otsu threshold of `data`, whose kind picks the variant:

    * a 2-D numpy array, or anything given with width=/height=: a gray plane (otsu_plane; rect
      allowed);
    * uint8 data in one dimension (bytes, bytearray, memoryview, a 1-D numpy uint8 array): a
      sample list (otsu_samples), whatever its length;
    * any other sequence or 1-D integer array of exactly 256 values: a histogram
      (otsu_histogram). (So a list of 256 ints is a histogram; pass bytes(...) or call
      otsu_samples for 256 samples.)
    Anything else raises TypeError/ValueError naming the explicit functions.
    Returns an OtsuResult (threshold None when there is none).
    """
    if width is not None or height is not None or stride is not None or (
            np is not None and isinstance(data, np.ndarray) and data.ndim == 2):
        return otsu_plane(data, rect, width=width, height=height, stride=stride)
    if rect is not None:
        raise TypeError("rect: only for a gray plane (a 2-D array, or width=/height=)")
    if isinstance(data, (bytes, bytearray, memoryview)) or (
            np is not None and isinstance(data, np.ndarray) and data.ndim == 1 and data.dtype == np.uint8):
        return otsu_samples(data)
    if np is not None and isinstance(data, np.ndarray):
        if data.ndim == 1 and data.shape[0] == HIST_BINS:
            return otsu_histogram(data)
        raise ValueError("data: shape %s is neither a plane (2-D), uint8 samples nor 256 counts; use "
                         "rvk.otsu_plane, rvk.otsu_samples or rvk.otsu_histogram" % (data.shape,))
    try:
        n = len(data)
    except TypeError:
        raise TypeError("data: expected a gray plane, uint8 samples or 256 counts, got %s"
                        % type(data).__name__) from None
    if n == HIST_BINS:
        return otsu_histogram(data)
    raise ValueError("data: a sequence of %d values is ambiguous: use rvk.otsu_samples (values) "
                     "or rvk.otsu_histogram (256 counts)" % n)


__all__ = ["HIST_BINS", "HistogramScratch", "OtsuResult", "histogram", "otsu", "otsu_histogram", "otsu_plane",
           "otsu_samples"]
