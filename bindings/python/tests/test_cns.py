"""rvk.cns / rvk.cns_signed against a pure-Python restatement of SPEC §3, golden hashes of the
real frames, regions of interest, every error path, and strided views.

Golden file: $RVK_GOLDEN_DIR/cns.sha256 (default <repo>/tests/golden/cns.sha256), lines
`<sha256 hex>  <frame file name>  cns`: the hash of the W x H x 2 output bytes (rows without
padding) of rvk_cns at default parameters on the Y plane of each <shared>/data/real/*.yuyv.
"""

import array
import ctypes
import hashlib
import math
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

import rvk
from conftest import PY_DIR, REPO, real_frames, shared_real_dir
from rvk import _capi

ISAS = ["portable", "ssse3", "avx2"]


def _use_isa(isa):
    if isa not in rvk.supported_isas():
        pytest.skip("%s not supported here" % isa)
    rvk.set_isa(isa)
    assert rvk.selected_isa("cns") == isa


# ---- an independent restatement of SPEC §3 (exact integers) --------------------------------


def ref_g(s, V):
    """g(s): 0 if V == 0, else sign(s) * min(127, k), k the largest integer >= 0 with k == 0 or
    (2k - 1)^2 * V <= 131072 * s^2. (2k-1)^2 <= floor(N / V) <=> 2k - 1 <= isqrt(floor(N / V))."""
    if V == 0:
        return 0
    k = (math.isqrt(131072 * s * s // V) + 1) // 2
    k = min(127, k)
    assert k == 0 or (2 * k - 1) ** 2 * V <= 131072 * s * s  # the definition, literally
    assert k == 127 or (2 * k + 1) ** 2 * V > 131072 * s * s
    return k if s > 0 else -k


def ref_cns(gray, w, h, sigma=10, stride=None):
    """bytes (2 * W * H) of the CNS output of a gray plane (bytes-like, row stride `stride`)."""
    stride = stride or w
    I = [[gray[y * stride + x] for x in range(w)] for y in range(h)]
    out = bytearray([128]) * (2 * w * h)
    wt = (1, 2, 1)
    for y in range(1, h - 1):
        for x in range(1, w - 1):
            sx = sy = s1 = s2 = 0
            for j in range(3):
                for i in range(3):
                    v = I[y - 1 + j][x - 1 + i]
                    sx += (i - 1) * wt[j] * v
                    sy += (j - 1) * wt[i] * v
                    s1 += wt[i] * wt[j] * v
                    s2 += wt[i] * wt[j] * v * v
            V = 16 * s2 - s1 * s1 + 256 * sigma * sigma
            assert V >= 0
            out[2 * (y * w + x)] = ref_g(sx, V) + 128
            out[2 * (y * w + x) + 1] = ref_g(sy, V) + 128
    return bytes(out)


def rand_gray(w, h, seed):
    return random.Random(seed).randbytes(w * h)


def structured(w, h, kind):
    if kind == "zero":
        return bytes(w * h)
    if kind == "full":
        return b"\xff" * (w * h)
    if kind == "hsteps":  # 0 / 255 columns in blocks of 3: the largest |sx| and saturation
        return bytes(255 if (x // 3) % 2 else 0 for y in range(h) for x in range(w))
    if kind == "checker":
        return bytes(255 * ((x + y) & 1) for y in range(h) for x in range(w))
    if kind == "ramp":  # slope 1 diagonal ramp
        return bytes((x + y) % 256 for y in range(h) for x in range(w))
    raise ValueError(kind)


def as_bytes(a):
    try:
        import numpy as np
    except ImportError:
        return bytes(a)
    return np.ascontiguousarray(a).tobytes() if isinstance(a, np.ndarray) else bytes(a)


# ---- exactness -------------------------------------------------------------------------------


@pytest.mark.parametrize("isa", ISAS)
def test_random_images_equal_the_reference(isa):
    _use_isa(isa)
    sizes = ([(w, h) for w in range(1, 41) for h in (1, 2, 3, 4, 5, 7)]
             + [(w, 4) for w in range(41, 101)] + [(130, 3), (320, 3)])
    for w, h in sizes:
        gray = rand_gray(w, h, 1000 * w + h)
        for sigma in ((0, 10, 255) if w < 20 else (10,)):
            got = rvk.cns(gray, sigma, width=w, height=h)
            assert as_bytes(got) == ref_cns(gray, w, h, sigma), (isa, w, h, sigma)


@pytest.mark.parametrize("isa", ISAS)
@pytest.mark.parametrize("kind", ["zero", "full", "hsteps", "checker", "ramp"])
def test_structured_images_equal_the_reference(isa, kind):
    _use_isa(isa)
    for w, h in ((7, 5), (35, 6), (66, 4)):
        gray = structured(w, h, kind)
        for sigma in (0, 1, 10, 100):
            got = as_bytes(rvk.cns(gray, sigma, width=w, height=h))
            assert got == ref_cns(gray, w, h, sigma), (w, h, sigma)


def _interior(res, w, h):
    return [(res[2 * (y * w + x)] - 128, res[2 * (y * w + x) + 1] - 128)
            for y in range(1, h - 1) for x in range(1, w - 1)]


def _round_half_up(x):
    return math.floor(x + 0.5)


def test_closed_forms_and_clamp():
    """SPEC §3's closed forms, in double precision (no tie is near for these values)."""
    w, h = 12, 5
    for a in range(1, 21):
        gray = bytes(a * x for y in range(h) for x in range(w))
        for sigma in (0, 3, 10, 40):
            want = min(127, _round_half_up(128 * a / math.sqrt(a * a + 2 * sigma * sigma)))
            got = _interior(as_bytes(rvk.cns(gray, sigma, width=w, height=h)), w, h)
            assert set(got) == {(want, 0)}, (a, sigma)
            if sigma == 0:
                assert want == 127  # 128 before the clamp
    for step in (1, 17, 100, 255):  # vertical step (brightness grows rightwards) at x = 6
        gray = bytes(step if x >= 6 else 0 for y in range(h) for x in range(w))
        for sigma in (0, 10):
            got = as_bytes(rvk.cns(gray, sigma, width=w, height=h))
            want = _round_half_up(4 * step * math.sqrt(32768 / (48 * step * step + 256 * sigma * sigma)))
            for y in range(1, h - 1):
                row = [got[2 * (y * w + x)] - 128 for x in range(w)]
                assert row[5] == row[6] == want and row[1:5] == [0] * 4 and row[7:w - 1] == [0] * 4
    gray = bytes(255 if y >= 3 else 0 for y in range(h + 2) for x in range(w))  # horizontal step
    got = _interior(as_bytes(rvk.cns(gray, width=w, height=h + 2)), w, h + 2)
    assert {g for g in got if g != (0, 0)} == {(0, 104)}  # gy > 0: brighter downwards; SPEC: 104
    flat = bytes([77]) * (w * h)
    assert set(_interior(as_bytes(rvk.cns(flat, width=w, height=h)), w, h)) == {(0, 0)}
    assert set(_interior(as_bytes(rvk.cns(flat, 0, width=w, height=h)), w, h)) == {(0, 0)}  # V == 0


def test_borders_are_128_and_small_images_all_border():
    w, h = 9, 6
    res = as_bytes(rvk.cns(rand_gray(w, h, 3), width=w, height=h))
    for y in range(h):
        for x in range(w):
            if x in (0, w - 1) or y in (0, h - 1):
                assert res[2 * (y * w + x):2 * (y * w + x) + 2] == b"\x80\x80"
    for w, h in ((1, 1), (2, 7), (7, 2), (1, 9)):
        assert as_bytes(rvk.cns(rand_gray(w, h, 4), width=w, height=h)) == b"\x80" * (2 * w * h)


def test_numpy_result_shape_and_signed(np):
    w, h = 11, 6
    gray = np.frombuffer(rand_gray(w, h, 8), np.uint8).reshape(h, w)
    res = rvk.cns(gray)
    assert isinstance(res, np.ndarray) and res.shape == (h, w, 2) and res.dtype == np.uint8
    ref = np.frombuffer(ref_cns(gray.tobytes(), w, h), np.uint8).reshape(h, w, 2)
    assert (res == ref).all()
    s = rvk.cns_signed(res)
    assert s.dtype == np.int8 and s.shape == (h, w, 2)
    assert (s.astype(np.int16) == ref.astype(np.int16) - 128).all() and (res == ref).all()
    assert s.min() >= -127 and s.max() <= 127
    t = rvk.cns_signed(res, inplace=True)
    assert np.shares_memory(t, res) and (t == s).all()
    assert (res == (ref ^ 0x80)).all()  # the uint8 array was flipped in place
    ro = ref.copy()
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="result: the array is read-only"):
        rvk.cns_signed(ro, inplace=True)
    with pytest.raises(TypeError, match="result: expected dtype uint8, got int8"):
        rvk.cns_signed(s)


def test_signed_without_numpy_arrays():
    w, h = 6, 4
    res = rvk.cns(rand_gray(w, h, 9), width=w, height=h, out=bytearray(2 * w * h))
    ref = ref_cns(rand_gray(w, h, 9), w, h)
    s = rvk.cns_signed(bytes(res))
    assert isinstance(s, memoryview) and s.format == "b" and s.tolist() == [v - 128 for v in ref]
    t = rvk.cns_signed(res, inplace=True)
    assert t.format == "b" and t.tolist() == [v - 128 for v in ref]
    assert bytes(res) == bytes(v ^ 0x80 for v in ref)
    t.release()
    with pytest.raises(ValueError, match="result: the buffer is read-only"):
        rvk.cns_signed(bytes(4), inplace=True)
    with pytest.raises(TypeError, match="result: expected bytes .*format 'h'"):
        rvk.cns_signed(array.array("h", [1, 2]))
    with pytest.raises(TypeError, match="result: expected a numpy array or a bytes-like object, got list"):
        rvk.cns_signed([1, 2])


# ---- golden hashes of the real frames ---------------------------------------------------------


def _golden():
    d = os.environ.get("RVK_GOLDEN_DIR")
    path = Path(d) / "cns.sha256" if d else REPO / "tests" / "golden" / "cns.sha256"
    if not path.is_file():
        pytest.skip("%s is absent (set RVK_GOLDEN_DIR to its folder)" % path)
    golden = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        assert len(parts) == 3 and len(parts[0]) == 64 and parts[2] == "cns", "%s:%d: %r" % (path, n, line)
        golden[parts[1]] = parts[0].lower()
    return golden


def test_real_frames_match_golden_hashes_on_every_isa():
    if shared_real_dir() is None:
        pytest.skip("../shared (real NAO frames) is absent; set RVK_SHARED_DIR to run")
    golden = _golden()
    frames = real_frames()
    assert frames, "no *.yuyv frames in %s" % shared_real_dir()
    missing = [name for name, _, _, _ in frames if name not in golden]
    assert not missing, "frames without a golden cns hash: %s" % missing
    grays = {name: (path.read_bytes()[0::2], w, h) for name, w, h, path in frames}  # Y0 U Y1 V
    for isa in [i for i in ISAS if i in rvk.supported_isas()]:
        rvk.set_isa(isa)
        for name, (gray, w, h) in grays.items():
            got = as_bytes(rvk.cns(gray, width=w, height=h))
            assert hashlib.sha256(got).hexdigest() == golden[name], (isa, name)


# ---- regions of interest ----------------------------------------------------------------------


def _inside(rects, w, h):
    mask = set()
    for x, y, rw, rh in rects:
        for yy in range(max(0, y), min(h, y + rh)):
            for xx in range(max(0, x), min(w, x + rw)):
                mask.add(yy * w + xx)
    return mask


RECTS = [(0, 0, 5, 3), (3, 2, 7, 4), (4, 3, 2, 2), (-3, 6, 6, 40), (20, -5, 100, 7), (8, 8, 0, 5),
         (100, 100, 4, 4), (-10, -10, 5, 5), (31, 9, 1, 1), (12, 1, 1, 12)]


@pytest.mark.parametrize("isa", ISAS)
def test_rois_equal_the_full_image_inside_and_leave_the_rest(isa):
    _use_isa(isa)
    w, h = 33, 11
    gray = rand_gray(w, h, 12)
    full = ref_cns(gray, w, h)
    for rects in (RECTS, RECTS[1:2], RECTS[3:4], RECTS[5:8], [(0, 0, w, h)]):
        inside = _inside(rects, w, h)
        out = bytearray([0x5A]) * (2 * w * h)
        assert rvk.cns(gray, rois=rects, out=out, width=w, height=h) is out
        for i in range(w * h):
            want = full[2 * i:2 * i + 2] if i in inside else b"\x5a\x5a"
            assert out[2 * i:2 * i + 2] == want, (rects, i % w, i // w)
        fresh = as_bytes(rvk.cns(gray, rois=rects, width=w, height=h))  # zero-filled by rvk
        assert fresh == bytes(full[j] if j // 2 in inside else 0 for j in range(2 * w * h))
    out = bytearray([0x5A]) * (2 * w * h)
    rvk.cns(gray, rois=[], out=out, width=w, height=h)
    assert out == bytearray([0x5A]) * (2 * w * h)
    assert as_bytes(rvk.cns(gray, rois=(), width=w, height=h)) == bytes(2 * w * h)


def test_roi_tiles_give_the_full_image_and_every_rect_form(np):
    w, h = 40, 30
    gray = np.frombuffer(rand_gray(w, h, 13), np.uint8).reshape(h, w)
    full = rvk.cns(gray, 7)
    tiles = [(x, y, 8, 6) for y in range(0, h, 6) for x in range(0, w, 8)]
    assert (rvk.cns(gray, 7, rois=tiles) == full).all()
    rng = np.random.default_rng(5)
    arr = np.column_stack([rng.integers(-8, w, 12), rng.integers(-8, h, 12),
                           rng.integers(0, 20, 12), rng.integers(0, 20, 12)])
    want = rvk.cns(gray, 7, rois=[tuple(int(v) for v in r) for r in arr])
    for form in (arr, arr.astype(np.int32), arr.astype(np.int16), np.asfortranarray(arr),
                 [rvk.Rect(*map(int, r)) for r in arr], [list(r) for r in arr], iter(arr.tolist())):
        assert (rvk.cns(gray, 7, rois=form) == want).all(), type(form)
    assert (rvk.cns(gray, 7, rois=np.zeros((0, 4), np.int64)) == 0).all()
    mask = np.zeros((h, w), bool)
    for x, y, rw, rh in arr:
        mask[max(0, y):max(0, y + rh), max(0, x):max(0, x + rw)] = True
    assert (want[mask] == full[mask]).all() and (want[~mask] == 0).all()


# ---- strided input and output views ---------------------------------------------------------


def _recording(monkeypatch, name):
    calls = []
    real = getattr(_capi.lib, name)

    def spy(*args):
        calls.append(args)
        return real(*args)
    monkeypatch.setattr(_capi.lib, name, spy)
    return calls


def test_strided_views_without_copy(np, monkeypatch):
    H, W = 20, 50
    big = np.frombuffer(rand_gray(W, H, 21), np.uint8).reshape(H, W).copy()
    crop = big[3:15, 7:30]  # 23 x 12 pixels, row stride 50
    assert not crop.flags.c_contiguous
    ref = ref_cns(np.ascontiguousarray(crop).tobytes(), 23, 12)
    calls = _recording(monkeypatch, "rvk_cns")
    got = rvk.cns(crop)
    src, stride, w, h = calls[0][:4]
    assert (src, stride, w, h) == (crop.ctypes.data, W, 23, 12)
    assert got.tobytes() == ref
    canvas = np.full((16, 60, 2), 0xAB, np.uint8)
    view = canvas[2:14, 5:28]  # strided output: only its bytes may change
    assert rvk.cns(crop, out=view) is view and view.tobytes() == ref
    assert calls[-1][5:] == (view.ctypes.data, 120)
    mask = np.ones(canvas.shape[:2], bool)
    mask[2:14, 5:28] = False
    assert (canvas[mask] == 0xAB).all()
    flat_out = np.zeros((12, 46), np.uint8)  # (H, 2W) is accepted too
    assert rvk.cns(crop, out=flat_out).tobytes() == ref
    roi_calls = _recording(monkeypatch, "rvk_cns_rois")
    rvk.cns(crop, rois=[(2, 2, 5, 5)], out=view)
    assert roi_calls[0][:4] == (crop.ctypes.data, W, 23, 12) and roi_calls[0][6] == 1
    padded = b"".join(big[y, :23].tobytes() + b"\xee" * 5 for y in range(12))  # bytes + stride=
    ref_padded = ref_cns(padded, 23, 12, stride=28)
    for obj in (padded, padded[:-5], memoryview(padded), bytearray(padded), array.array("B", padded)):
        assert as_bytes(rvk.cns(obj, width=23, height=12, stride=28)) == ref_padded


# ---- errors -----------------------------------------------------------------------------------


W, H = 8, 5
GRAY = rand_gray(W, H, 99)


def _status(name, function, call):
    with pytest.raises(rvk.Error) as e:
        call()
    assert e.value.name == name and e.value.status == getattr(rvk, name[len("RVK_"):])
    assert e.value.function == function
    return e.value


def test_c_statuses_through_the_api_write_nothing():
    sentinel = bytes([0x5A]) * (2 * W * H)
    for rois, function in ((None, "rvk_cns"), ([(1, 1, 3, 3)], "rvk_cns_rois")):
        out = bytearray(sentinel)
        cases = [
            ("RVK_ERR_BAD_SIZE", dict(width=0, height=0, out=None)),
            ("RVK_ERR_BAD_SIZE", dict(height=-1, out=None)),
            ("RVK_ERR_STRIDE_TOO_SMALL", dict(stride=W - 1)),
            ("RVK_ERR_BAD_PARAM", dict(min_contrast=256)),
            ("RVK_ERR_BAD_PARAM", dict(min_contrast=-1)),
            ("RVK_ERR_BAD_PARAM", dict(min_contrast=2 ** 31 - 1)),
        ]
        for name, kw in cases:
            args = dict(width=W, height=H, out=out, rois=rois)
            args.update(kw)
            if args["out"] is None:
                del args["out"]
            _status(name, function, lambda: rvk.cns(GRAY, **args))
            assert out == sentinel, name
    out = bytearray(sentinel)
    for rects in ([(1, 1, -1, 3)], [(0, 0, 2, 2), (1, 1, 3, -5)]):
        _status("RVK_ERR_BAD_PARAM", "rvk_cns_rois",
                lambda: rvk.cns(GRAY, rois=rects, out=out, width=W, height=H))
        assert out == sentinel


def test_overlap(np):
    buf = np.zeros(2 * W * H + W * H, np.uint8)
    gray = buf[:W * H].reshape(H, W)
    gray[:] = np.frombuffer(GRAY, np.uint8).reshape(H, W)
    out = buf[W * H // 2:W * H // 2 + 2 * W * H].reshape(H, W, 2)  # overlaps gray's second half
    before = buf.copy()
    _status("RVK_ERR_OVERLAP", "rvk_cns", lambda: rvk.cns(gray, out=out))
    _status("RVK_ERR_OVERLAP", "rvk_cns_rois", lambda: rvk.cns(gray, rois=[(0, 0, 2, 2)], out=out))
    assert (buf == before).all()


def test_c_statuses_through_the_raw_declarations():
    lib = _capi.lib
    src = ctypes.create_string_buffer(GRAY, len(GRAY))
    dst = ctypes.create_string_buffer(2 * W * H)
    rects = (_capi.Rect * 2)((1, 1, 3, 3), (4, 0, 2, 9))

    def call(src_p=src, stride=W, w=W, h=H, params=None, d=dst, ds=2 * W):
        return lib.rvk_cns(src_p and ctypes.addressof(src_p), stride, w, h, params,
                           d and ctypes.addressof(d), ds)

    def call_rois(src_p=src, stride=W, params=None, r=rects, n=2, d=dst, ds=2 * W):
        return lib.rvk_cns_rois(src_p and ctypes.addressof(src_p), stride, W, H, params, r, n,
                                d and ctypes.addressof(d), ds)
    assert call() == rvk.OK and call_rois() == rvk.OK
    assert call(src_p=None) == call(d=None) == rvk.ERR_NULL_POINTER
    assert call_rois(src_p=None) == call_rois(d=None) == call_rois(r=None) == rvk.ERR_NULL_POINTER
    assert call_rois(r=None, n=0) == rvk.OK
    assert call_rois(n=-1) == rvk.ERR_BAD_SIZE
    assert call(w=0) == call(h=-3) == rvk.ERR_BAD_SIZE
    assert call(stride=-8) == call(ds=2 * W - 1) == call_rois(ds=W) == rvk.ERR_STRIDE_TOO_SMALL
    assert call(h=3, stride=2 ** 62) == call_rois(stride=2 ** 62) == rvk.ERR_SIZE_OVERFLOW
    p = rvk.CnsParams()
    assert p.struct_size == ctypes.sizeof(rvk.CnsParams) == 8 and p.min_contrast == 10
    assert call(params=ctypes.byref(p)) == rvk.OK
    for size, status in ((4, rvk.OK), (0, rvk.ERR_BAD_STRUCT_SIZE), (6, rvk.ERR_BAD_STRUCT_SIZE),
                         (12, rvk.ERR_BAD_STRUCT_SIZE)):
        p.struct_size = size
        assert call(params=ctypes.byref(p)) == call_rois(params=ctypes.byref(p)) == status, size
    assert lib.rvk_cns_params_default(None) == rvk.ERR_NULL_POINTER
    # the rects array inside dst: refused, nothing written
    big = ctypes.create_string_buffer(2 * W * H)
    inner = (_capi.Rect * 1).from_buffer(big, 16)
    inner[0] = _capi.Rect(0, 0, 2, 2)
    before = big.raw
    status = lib.rvk_cns_rois(ctypes.addressof(src), W, W, H, None, inner, 1, ctypes.addressof(big), 2 * W)
    assert status == rvk.ERR_OVERLAP
    assert big.raw == before


def test_argument_errors(np):
    with pytest.raises(TypeError, match="gray: expected dtype uint8, got float32"):
        rvk.cns(np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError, match="gray: expected a uint8 array of shape \\(H, W\\)"):
        rvk.cns(np.zeros((4, 4, 2), np.uint8))
    with pytest.raises(ValueError, match="gray: the bytes of each row must be contiguous"):
        rvk.cns(np.zeros((4, 8), np.uint8)[:, ::2])
    with pytest.raises(ValueError, match="gray: rows run backwards"):
        rvk.cns(np.zeros((4, 8), np.uint8)[::-1])
    with pytest.raises(TypeError, match="gray: a bytes needs width= and height="):
        rvk.cns(GRAY)
    with pytest.raises(TypeError, match="gray: expected a numpy array or a bytes-like object, got str"):
        rvk.cns("gray", width=2, height=2)
    with pytest.raises(ValueError, match="gray: 39 bytes, but 8x5 pixels of 1 bytes with stride 8 need 40"):
        rvk.cns(GRAY[:-1], width=W, height=H)
    with pytest.raises(ValueError, match="gray: shape \\(5, 8\\) is 8x5 pixels, but width=6"):
        rvk.cns(np.zeros((5, 8), np.uint8), width=6)
    with pytest.raises(TypeError, match="min_contrast: expected an integer, got float"):
        rvk.cns(GRAY, 10.0, width=W, height=H)
    with pytest.raises(TypeError, match="min_contrast: expected an integer, got NoneType"):
        rvk.cns(GRAY, None, width=W, height=H)
    with pytest.raises(ValueError, match="min_contrast: .* does not fit a 32-bit integer"):
        rvk.cns(GRAY, 2 ** 31, width=W, height=H)
    with pytest.raises(TypeError, match="rois: expected a sequence .* got int"):
        rvk.cns(GRAY, rois=5, width=W, height=H)
    with pytest.raises(TypeError, match="rois: expected a sequence .* got str"):
        rvk.cns(GRAY, rois="0,0,2,2", width=W, height=H)
    with pytest.raises(TypeError, match="rois\\[0\\]: expected an \\(x, y, width, height\\) tuple or "
                                        "rvk.Rect, got int .*in a list"):
        rvk.cns(GRAY, rois=(0, 0, 2, 2), width=W, height=H)
    with pytest.raises(ValueError, match="rois\\[1\\]: expected 4 values \\(x, y, width, height\\), got 3"):
        rvk.cns(GRAY, rois=[(0, 0, 2, 2), (0, 0, 2)], width=W, height=H)
    with pytest.raises(TypeError, match="rois\\[0\\]\\[2\\]: expected an integer, got float"):
        rvk.cns(GRAY, rois=[(0, 0, 2.0, 2)], width=W, height=H)
    with pytest.raises(ValueError, match="rois\\[0\\]\\[0\\]: .* does not fit a 32-bit integer"):
        rvk.cns(GRAY, rois=[(-2 ** 31 - 1, 0, 2, 2)], width=W, height=H)
    with pytest.raises(TypeError, match="rois: expected an integer array, got dtype float64"):
        rvk.cns(GRAY, rois=np.zeros((2, 4)), width=W, height=H)
    with pytest.raises(ValueError, match="rois: expected an array of shape \\(N, 4\\) .* got shape \\(4,\\)"):
        rvk.cns(GRAY, rois=np.zeros(4, np.int32), width=W, height=H)
    with pytest.raises(ValueError, match="rois: a value does not fit a 32-bit integer"):
        rvk.cns(GRAY, rois=np.array([[0, 0, 2 ** 31, 1]]), width=W, height=H)
    with pytest.raises(ValueError, match="out: shape \\(5, 9, 2\\) is 9x5 pixels, the frame 8x5"):
        rvk.cns(GRAY, out=np.zeros((H, W + 1, 2), np.uint8), width=W, height=H)
    with pytest.raises(ValueError, match="out: expected a uint8 array of shape \\(H, 2W\\) or \\(H, W, 2\\)"):
        rvk.cns(GRAY, out=np.zeros((H, W, 3), np.uint8), width=W, height=H)
    with pytest.raises(TypeError, match="out: expected dtype uint8, got int8"):
        rvk.cns(GRAY, out=np.zeros((H, W, 2), np.int8), width=W, height=H)
    ro = np.zeros((H, W, 2), np.uint8)
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out: the array is read-only"):
        rvk.cns(GRAY, out=ro, width=W, height=H)
    with pytest.raises(ValueError, match="out: the buffer is read-only"):
        rvk.cns(GRAY, out=bytes(2 * W * H), width=W, height=H)
    with pytest.raises(ValueError, match="out: 79 bytes"):
        rvk.cns(GRAY, out=bytearray(2 * W * H - 1), width=W, height=H)


def test_exports_are_released():
    gray, out = bytearray(GRAY), bytearray(2 * W * H)
    for rois in (None, [(0, 0, 3, 3)]):
        rvk.cns(gray, rois=rois, out=out, width=W, height=H)
    with pytest.raises(TypeError):
        rvk.cns(gray, rois=[(0, 0, 1.5, 1)], out=out, width=W, height=H)
    gray.append(0)  # BufferError if an export were still held
    out.append(0)


SCRIPT = r"""
import sys
sys.modules["numpy"] = None
import rvk
sys.path.insert(0, sys.argv[1])
from test_cns import ref_cns, rand_gray
w, h = 9, 4
g = rand_gray(w, h, 2)
r = rvk.cns(g, width=w, height=h)
assert type(r) is bytearray and bytes(r) == ref_cns(g, w, h)
z = rvk.cns(g, rois=[(1, 1, 2, 2)], width=w, height=h)
assert type(z) is bytearray and sum(1 for i in range(w * h) if z[2 * i] or z[2 * i + 1]) == 4
s = rvk.cns_signed(r)
assert s.format == "b" and s.tolist() == [v - 128 for v in r]
print("ok")
"""


def test_without_numpy():
    env = dict(os.environ, PYTHONPATH=str(PY_DIR))
    r = subprocess.run([sys.executable, "-c", SCRIPT, os.path.dirname(__file__)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
