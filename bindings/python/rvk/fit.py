"""Ball contour fit (SPEC §7) and one-call ball detection: rvk_ball_fit*, rvk_contour_fit,
rvk_ball_fit_camera, rvk_ball_detect* (formulas in include/rvk/rvk.h).

    grad = rvk.cns(gray)                                   # (H, W, 2) uint8
    fit = rvk.ball_fit(grad, (x, y, 16, 24, 14))           # one candidate: a BallFit
    fits = rvk.ball_fit(grad, np.array([[x, y, rmin, rmax, S], ...]))  # (N, 7) int32
    det = rvk.ball_detect(gray, table, (cx, cy, r))        # a BallDetection
    dets = rvk.ball_detect(gray, table, np.array([[cx, cy, r], ...]))  # structured (N,) array

Batches are numpy arrays in and out; the single forms return small dataclasses.
"""

import ctypes
from collections.abc import Mapping
from dataclasses import dataclass

from . import _capi
from ._arrays import Exports, int32, np, plane_in
from ._capi import (BallCandidate, BallCandidate3d, BallDetectParams, BallDetectResult,
                    BallFitCameraParams, BallFitCandidate, BallFitResult, check, lib)
from .ball import VERDICT_NAMES, _camera, _table_arg

FIT_COLUMNS = ("x", "y", "radius", "x16", "y16", "radius16", "response")
_VERDICTS = tuple(VERDICT_NAMES) + ("weak_fit",)


@dataclass(frozen=True)
class BallFit:
    """One fit: integer best (x, y, radius), refined in 1/16 px (x16, y16, radius16), response Q
    (0 ... 65535) at the integer best; cx, cy, r: the refined circle in pixels. grid: the Q grid
    (radii, 2S+1, 2S+1) uint16 when asked for, else None. Camera model: radius is the step s."""

    x: int
    y: int
    radius: int
    x16: int
    y16: int
    radius16: int
    response: int
    grid: object = None

    @property
    def cx(self):
        return self.x16 / 16.0

    @property
    def cy(self):
        return self.y16 / 16.0

    @property
    def r(self):
        return self.radius16 / 16.0

    @classmethod
    def _from_c(cls, r, grid=None):
        return cls(r.x, r.y, r.radius, r.x16, r.y16, r.radius16, r.response, grid)


@dataclass(frozen=True)
class BallDetection:
    """One detection (rvk_ball_detect_result): the fit (as BallFit), the check's verdict
    (rvk.BALL_ACCEPTED, RVK_BALL_REJECT_* or BALL_REJECT_WEAK_FIT) with pattern, threshold and
    means (None where the C result has -1), and the checked circle (cx, cy, radius) with
    check_index (0: the fitted circle, > 0: a recheck inside it, -1: no check ran)."""

    verdict: int
    verdict_name: str
    fit: BallFit
    check_index: int
    pattern: int
    threshold: object
    mean_dark: object
    mean_bright: object
    cx: float
    cy: float
    radius: float

    @property
    def accepted(self):
        return self.verdict == _capi.RVK_BALL_ACCEPTED

    @classmethod
    def _from_c(cls, r):
        v = r.verdict
        none = lambda x: None if x == -1 else x  # noqa: E731
        fit = BallFit(r.x, r.y, r.radius, r.x16, r.y16, r.radius16, r.response)
        return cls(v, _VERDICTS[v] if 0 <= v < len(_VERDICTS) else str(v), fit, r.check_index,
                   r.pattern, none(r.threshold), none(r.mean_dark), none(r.mean_bright), r.cx,
                   r.cy, r.checked_radius)


def _rows(values, width, arg, kind):
    """(rows as a 2-D numpy array or list of tuples, single) of one candidate or a batch."""
    if np is not None and isinstance(values, np.ndarray):
        if values.ndim == 1:
            values = values[None, :]
            single = True
        else:
            single = False
        if values.ndim != 2 or values.shape[1] != width:
            raise ValueError("%s: expected shape (%d,) or (N, %d), got %s"
                             % (arg, width, width, values.shape))
        return [tuple(kind(v) for v in row) for row in values.tolist()], single
    items = list(values)
    if items and not isinstance(items[0], (list, tuple)) and not (
            np is not None and isinstance(items[0], np.ndarray)):
        items, single = [items], True
    else:
        single = False
    out = []
    for i, item in enumerate(items):
        row = tuple(kind(v) for v in item)
        if len(row) != width:
            raise ValueError("%s[%d]: expected %d numbers, got %d" % (arg, i, width, len(row)))
        out.append(row)
    return out, single


def _cns_call(function, cns, width, height, stride, call):
    exports = Exports()
    try:
        src, st, w, h = plane_in(cns, "cns", 2, width, height, stride, exports)
        status = call(src, st, w, h)
    finally:
        exports.release()
    check(status, function)


def _grid_array(n, shape):
    if np is not None:
        a = np.zeros(shape, np.uint16)
        return a, a.ctypes.data, n
    buf = (ctypes.c_uint16 * n)()
    return buf, ctypes.addressof(buf), n


def ball_fit(cns, candidates, *, grid=False, width=None, height=None, stride=None):
    """Fits C(r) around candidates on a CNS image (rvk_ball_fit / rvk_ball_fit_batch).

    cns         (H, W, 2) uint8 as from rvk.cns / rvk.cns_rois (or bytes-like with width=,
                height=, stride=).
    candidates  one (x, y, radius_min, radius_max, half_window) or an (N, 5) integer array.
    grid        single candidate only: also return the Q grid, (radii, 2S+1, 2S+1) uint16.
    Returns a BallFit (single) or an (N, 7) int32 array of FIT_COLUMNS."""
    rows, single = _rows(candidates, 5, "candidates", int)
    if single:
        c = BallFitCandidate(*[int32(v, "candidate") for v in rows[0]])
        r = BallFitResult()
        g = gp = None
        gn = 0
        if grid:
            n = ctypes.c_int64()
            check(lib.rvk_ball_fit_grid_count(ctypes.byref(c), ctypes.byref(n)), "rvk_ball_fit_grid_count")
            s = 2 * c.half_window + 1
            g, gp, gn = _grid_array(n.value, (c.radius_max - c.radius_min + 1, s, s))
        _cns_call("rvk_ball_fit", cns, width, height, stride,
                  lambda src, st, w, h: lib.rvk_ball_fit(src, st, w, h, ctypes.byref(c),
                                                         ctypes.byref(r), gp, gn))
        return BallFit._from_c(r, g)
    n = len(rows)
    cands = (BallFitCandidate * n)(*[BallFitCandidate(*[int32(v, "candidates") for v in row])
                                     for row in rows]) if n else None
    results = (BallFitResult * n)() if n else None
    if n:
        results[0].struct_size = ctypes.sizeof(BallFitResult)
    _cns_call("rvk_ball_fit_batch", cns, width, height, stride,
              lambda src, st, w, h: lib.rvk_ball_fit_batch(src, st, w, h, cands, n, results))
    out = [[getattr(results[k], f) for f in FIT_COLUMNS] for k in range(n)]
    return np.array(out, np.int32).reshape(n, 7) if np is not None else out


def contour_fit(cns, offsets, normals, x0, y0, half_window=0, *, grid=False, width=None,
                height=None, stride=None):
    """A caller's coded contour (rvk_contour_fit): offsets (K, 2) int16 (ox, oy), normals (K, 2)
    int8 (nx, ny, |nx| + |ny| <= 128), searched at (x0 + dx, y0 + dy), |dx|, |dy| <= half_window.
    Returns a BallFit (radius = radius16 = 0; grid (2S+1, 2S+1) when asked)."""
    if np is None:
        raise RuntimeError("contour_fit needs numpy")
    off = np.ascontiguousarray(np.asarray(offsets), np.int16)
    nrm = np.asarray(normals)
    if off.ndim != 2 or off.shape[1] != 2 or nrm.shape != off.shape:
        raise ValueError("offsets and normals: expected two (K, 2) arrays, got %s and %s"
                         % (off.shape, nrm.shape))
    if nrm.size and (nrm.min() < -128 or nrm.max() > 127):
        raise ValueError("normals: int8 values expected")
    nrm = np.ascontiguousarray(nrm, np.int8)
    k = off.shape[0]
    r = BallFitResult()
    s = 2 * int(half_window) + 1
    g, gp, gn = _grid_array(s * s, (s, s)) if grid else (None, None, 0)
    _cns_call("rvk_contour_fit", cns, width, height, stride,
              lambda src, st, w, h: lib.rvk_contour_fit(
                  src, st, w, h, off.ctypes.data, nrm.ctypes.data, k, int32(x0, "x0"),
                  int32(y0, "y0"), int32(half_window, "half_window"), ctypes.byref(r), gp, gn))
    return BallFit._from_c(r, g)


def ball_fit_camera(cns, camera, x, y, z, radius, params=None, *, grid=False, width=None,
                    height=None, stride=None):
    """Camera-model fit (rvk_ball_fit_camera): ball at (x, y, z) in camera coordinates with
    `radius` (same unit), an rvk.Camera; params None, BallFitCameraParams or a dict of its fields
    (half_window, step_min, step_max). Returns a BallFit whose radius / radius16 are the step s."""
    cam = _camera(camera)
    cand = BallCandidate3d(float(x), float(y), float(z), float(radius))
    p = _param(params, BallFitCameraParams, "half_window, step_min, step_max")
    r = BallFitResult()
    g, gp, gn = None, None, 0
    if grid:
        q = p if p is not None else BallFitCameraParams()
        s = 2 * q.half_window + 1
        steps = q.step_max - q.step_min + 1
        if steps < 1 or s < 1:
            raise ValueError("params: step_min > step_max or half_window < 0")
        g, gp, gn = _grid_array(steps * s * s, (steps, s, s))
    _cns_call("rvk_ball_fit_camera", cns, width, height, stride,
              lambda src, st, w, h: lib.rvk_ball_fit_camera(
                  src, st, w, h, ctypes.byref(cam), ctypes.byref(cand),
                  ctypes.byref(p) if p is not None else None, ctypes.byref(r), gp, gn))
    return BallFit._from_c(r, g)


def _param(params, cls, fields):
    if params is None or isinstance(params, cls):
        return params
    if isinstance(params, Mapping):
        return cls(**params)
    raise TypeError("params: expected None, rvk.%s or a dict of its fields (%s), got %s"
                    % (cls.__name__, fields, type(params).__name__))


class DetectScratch:
    """A reusable scratch buffer for ball_detect (rvk_ball_detect_scratch_bytes of a frame
    size); pass scratch= to avoid allocating it per call. Not shared between threads."""

    def __init__(self, width, height):
        n = ctypes.c_int64()
        check(lib.rvk_ball_detect_scratch_bytes(int32(width, "width"), int32(height, "height"),
                                                ctypes.byref(n)), "rvk_ball_detect_scratch_bytes")
        self.width, self.height, self.nbytes = width, height, n.value
        self._buf = ctypes.create_string_buffer(max(1, n.value))

    @property
    def address(self):
        return ctypes.addressof(self._buf)


def ball_detect_plan(candidate, params=None):
    """Steps 1 and 2 of ball_detect without running them (rvk_ball_detect_plan): for a rough
    (cx, cy, radius), the fit candidate (x, y, radius_min, radius_max, half_window) and the CNS
    rectangle (x, y, w, h) it computes (not clipped to an image)."""
    c = BallCandidate(*[float(v) for v in candidate])
    p = _param(params, BallDetectParams, "cns_min_contrast, window_percent, ...")
    fc, rect = BallFitCandidate(), _capi.Rect()
    check(lib.rvk_ball_detect_plan(ctypes.byref(c), ctypes.byref(p) if p is not None else None,
                                   ctypes.byref(fc), ctypes.byref(rect)), "rvk_ball_detect_plan")
    return ((fc.x, fc.y, fc.radius_min, fc.radius_max, fc.half_window),
            (rect.x, rect.y, rect.width, rect.height))


def detect_dtype():
    """The numpy dtype of ball_detect's batch result (the fields of rvk_ball_detect_result)."""
    return np.dtype(BallDetectResult)


def ball_detect(gray, table, candidates, params=None, *, scratch=None, width=None, height=None,
                stride=None):
    """One-call ball detection (rvk_ball_detect / _batch): CNS of the needed rectangle, the fit,
    the ball check at the fitted circle (and just inside it).

    gray        numpy uint8 (H, W) or bytes-like with width=, height= (stride=).
    table       an rvk.BallTable.
    candidates  one (cx, cy, radius) or an (N, 3) array of rough candidates (pixels).
    params      None (defaults), rvk.BallDetectParams or a dict of its fields.
    scratch     a DetectScratch of the frame size (else one is made for this call).
    Returns a BallDetection (single) or a numpy structured array (N,) of detect_dtype()
    (fields verdict, x, y, radius, x16, y16, radius16, response, check_index, pattern,
    threshold, mean_dark, mean_bright, cx, cy, checked_radius)."""
    rows, single = _rows(candidates, 3, "candidates", float)
    t = _table_arg(table)
    p = _param(params, BallDetectParams, "cns_min_contrast, window_percent, ...")
    pref = ctypes.byref(p) if p is not None else None
    n = len(rows)
    exports = Exports()
    try:
        src, st, w, h = plane_in(gray, "gray", 1, width, height, stride, exports)
        sc = scratch if scratch is not None else DetectScratch(w, h)
        if not isinstance(sc, DetectScratch):
            raise TypeError("scratch: expected an rvk.DetectScratch")
        cands = (BallCandidate * n)(*[BallCandidate(*row) for row in rows]) if n else None
        results = (BallDetectResult * n)() if n else None
        if n:
            results[0].struct_size = ctypes.sizeof(BallDetectResult)
        status = lib.rvk_ball_detect_batch(src, st, w, h, t, cands, n, pref, sc.address,
                                           sc.nbytes, results)
    finally:
        exports.release()
    check(status, "rvk_ball_detect" if single else "rvk_ball_detect_batch")
    if single:
        return BallDetection._from_c(results[0])
    if np is None:
        return [BallDetection._from_c(results[k]) for k in range(n)]
    if n == 0:
        return np.zeros(0, detect_dtype())
    return np.ctypeslib.as_array(results).copy()


__all__ = ["BallDetection", "BallFit", "DetectScratch", "FIT_COLUMNS", "ball_detect",
           "ball_detect_plan", "ball_fit",
           "ball_fit_camera", "contour_fit", "detect_dtype"]
