"""rvk.BallTable / rvk.ball_check against pure-Python restatements of SPEC §5."""

import math
import pickle
import random
import time

import pytest

import rvk
from conftest import shared_real_dir
from pngread import LIBPNG, read_png

# SPEC §5's sample table, typed in again.
SAMPLES = (
    (0, -0.7071067811865476, -0.7071067811865476),
    (0.30290544652768625, -0.6738873386790492, -0.6738873386790492),
    (0.5773502691896258, -0.5773502691896258, -0.5773502691896258),
    (-0.30290544652768625, -0.6738873386790492, -0.6738873386790492),
    (-0.5773502691896258, -0.5773502691896258, -0.5773502691896258),
    (0.7071067811865476, 0, -0.7071067811865476),
    (0.6738873386790492, 0.30290544652768625, -0.6738873386790492),
    (0.6738873386790492, -0.30290544652768625, -0.6738873386790492),
    (-0.7071067811865476, 0, -0.7071067811865476),
    (-0.6738873386790492, 0.30290544652768625, -0.6738873386790492),
    (-0.6738873386790492, -0.30290544652768625, -0.6738873386790492),
    (0, -0.38268343236508984, -0.9238795325112867),
    (0.32505758367186816, -0.32505758367186816, -0.8880738339771151),
    (0, 0, -1.0),
    (-0.32505758367186816, -0.32505758367186816, -0.8880738339771151),
    (0.38268343236508984, 0, -0.9238795325112867),
    (0.32505758367186816, 0.32505758367186816, -0.8880738339771151),
    (0, 0.38268343236508984, -0.9238795325112867),
    (-0.32505758367186816, 0.32505758367186816, -0.8880738339771151),
    (-0.38268343236508984, 0, -0.9238795325112867),
)

TEXTURE_PATH = None if shared_real_dir() is None else shared_real_dir() / "texture" / "bhuman_textures-ball.png"


@pytest.fixture(scope="module")
def texture():
    """(W, H, bytes of the red channel) of B-Human's ball texture, or skip."""
    if TEXTURE_PATH is None or not TEXTURE_PATH.is_file() or LIBPNG is None:
        pytest.skip("ball texture (../shared/data/real/texture) or libpng absent")
    w, h, kind, data = read_png(TEXTURE_PATH)
    red = data if kind == "gray" else data[0::3]
    return w, h, red


# ---- the straightforward generator (SPEC §5) -------------------------------------------------


def axis(lo, hi, step):
    n = math.floor((hi - lo) / step + 1e-9) + 1
    return [lo + i * step for i in range(n)]


def rotation(a, b, c):
    """M = (Rx(a)·Ry(b))·Rz(c), degrees -> (deg * pi) / 180, products summed in index order."""
    a, b, c = (d * math.pi / 180 for d in (a, b, c))
    rx = ((1, 0, 0), (0, math.cos(a), -math.sin(a)), (0, math.sin(a), math.cos(a)))
    ry = ((math.cos(b), 0, math.sin(b)), (0, 1, 0), (-math.sin(b), 0, math.cos(b)))
    rz = ((math.cos(c), -math.sin(c), 0), (math.sin(c), math.cos(c), 0), (0, 0, 1))

    def mul(p, q):
        return tuple(tuple(p[i][0] * q[0][j] + p[i][1] * q[1][j] + p[i][2] * q[2][j] for j in range(3))
                     for i in range(3))
    return mul(mul(rx, ry), rz)


def pattern(m, white):
    bits = 0
    for s in SAMPLES:
        p = [m[k][0] * s[0] + m[k][1] * s[1] + m[k][2] * s[2] for k in range(3)]
        bits = (bits << 1) | (1 if white(*p) else 0)
    return bits


def texture_white_fn(w, h, red):
    def white(x, y, z):
        lon = math.atan2(x, z)
        pz = math.sin(lon) * x + math.cos(lon) * z  # p rotated by -lon about y
        lat = math.atan2(y, pz) + math.pi / 2
        col = int((lon + math.pi) * w / (2 * math.pi)) % w
        row = int(lat * h / math.pi) % h
        return red[row * w + col] >= 128
    return white


class Procedural:
    """The truncated icosahedron: pentagons around the 12 icosahedron vertices, corners
    normalize(2c + n), inward great-circle normals; `near` records a sample within 1e-9 of an
    edge of a pentagon whose other edges it is inside (where last-bit rounding may matter)."""

    def __init__(self):
        phi = (1 + math.sqrt(5)) / 2
        verts = []
        for s1 in (-1, 1):
            for s2 in (-1, 1):
                verts += [(0, s1, s2 * phi), (s1, s2 * phi, 0), (s2 * phi, 0, s1)]
        self.pentagons = []
        for v in verts:
            corners = []
            for n in verts:
                if n != v and abs(sum((a - b) ** 2 for a, b in zip(n, v)) - 4) < 1e-9:
                    q = [2 * a + b for a, b in zip(v, n)]
                    ln = math.sqrt(sum(t * t for t in q))
                    corners.append([t / ln for t in q])
            c = [t / math.sqrt(sum(u * u for u in v)) for t in v]
            u = corners[0]
            d = sum(a * b for a, b in zip(u, c))
            u = [a - d * b for a, b in zip(u, c)]
            wv = (c[1] * u[2] - c[2] * u[1], c[2] * u[0] - c[0] * u[2], c[0] * u[1] - c[1] * u[0])
            corners.sort(key=lambda p: math.atan2(sum(a * b for a, b in zip(p, wv)),
                                                  sum(a * b for a, b in zip(p, u))))
            normals = []
            for e in range(5):
                p, q = corners[e], corners[(e + 1) % 5]
                nv = [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]]
                if sum(a * b for a, b in zip(nv, c)) < 0:
                    nv = [-t for t in nv]
                normals.append(nv)
            self.pentagons.append(normals)
        self.near = False

    def white(self, x, y, z):
        black = False
        for normals in self.pentagons:
            dots = [n[0] * x + n[1] * y + n[2] * z for n in normals]
            if all(d > -1e-9 for d in dots) and any(abs(d) <= 1e-9 for d in dots):
                self.near = True
            black = black or all(d > 0 for d in dots)
        return not black


def ref_generate(white, a, b, c, blur=()):
    out = set()
    for ra in axis(*a):
        for rb in axis(*b):
            for rc in axis(*c):
                p = pattern(rotation(ra, rb, rc), white)
                if not blur:
                    out.add(p)
                for da, db in blur:
                    n = pattern(rotation(ra + da, rb + db, rc), white)
                    out.add(p & n)
                    out.add(p | n)
    return out


def as_set(table):
    return set(int(p) for p in table.patterns())


# ---- generation ------------------------------------------------------------------------------


def test_sample_points_are_the_spec_table():
    pts = rvk.ball_sample_points()
    assert [tuple(float(v) for v in p) for p in pts] == [tuple(float(v) for v in s) for s in SAMPLES]


def test_procedural_coarse_grid_equals_the_restatement():
    model = Procedural()
    grid = {"a": (-177, 179, 43), "b": (-177, 179, 43), "c": (-177, 179, 43)}
    want = ref_generate(model.white, grid["a"], grid["b"], grid["c"])
    assert not model.near, "a sample lies on a pentagon edge: pick another grid"
    table = rvk.BallTable.generate(grid=grid, threads=2)
    assert as_set(table) == want and len(table) == len(want)
    assert table.info.surface == "procedural"
    assert table.info.grid == dict(grid, blur=[])


@pytest.mark.parametrize("spec", [(-180, 90, 90), (-180, 179, 60), (-177.5, 179, 41.3)])
def test_texture_coarse_grids_equal_the_restatement(texture, np, spec):
    w, h, red = texture
    want = ref_generate(texture_white_fn(w, h, red), spec, spec, spec)
    tex = np.frombuffer(red, np.uint8).reshape(h, w)
    for threads in (1, 3):
        table = rvk.BallTable.generate(tex, grid={"a": spec, "b": spec, "c": spec}, threads=threads)
        assert as_set(table) == want
    # Without numpy's help: (bytes, W, H).
    assert as_set(rvk.BallTable.generate((red, w, h), grid={"a": spec, "b": spec, "c": spec})) == want
    info = table.info
    assert (info.surface, info.texture_width, info.texture_height) == ("texture", w, h)


def test_texture_blur_grid_equals_the_restatement(texture, np):
    w, h, red = texture
    blur = [(-5, -3), (3, 1), (-1, 3)]
    spec = (-60, 60, 30)
    want = ref_generate(texture_white_fn(w, h, red), spec, spec, spec, blur)
    table = rvk.BallTable.generate(np.frombuffer(red, np.uint8).reshape(h, w),
                                   grid={"a": spec, "b": spec, "c": spec, "blur": blur})
    assert as_set(table) == want
    assert table.info.grid["blur"] == [(float(a), float(b)) for a, b in blur]


def test_bhuman_2016_preset_has_9608_patterns(texture, np):
    w, h, red = texture
    rgb_like = np.stack([np.frombuffer(red, np.uint8).reshape(h, w)] * 3, axis=-1)
    t0 = time.perf_counter()
    table = rvk.BallTable.generate(rgb_like[..., 0], grid="2016")  # a strided channel: copied
    assert time.perf_counter() - t0 < 30
    assert len(table) == 9608
    g = table.info.grid
    assert g["a"] == g["b"] == g["c"] == (-60.0, 60.0, 2.0) and len(g["blur"]) == 25


def test_save_load_round_trip_and_files(tmp_path):
    table = rvk.BallTable.generate(grid={"a": (-60, 60, 20), "b": (-60, 60, 20), "c": (0, 0, 1)})
    data = table.save()
    assert isinstance(data, bytes) and len(data) == rvk.BALL_TABLE_BYTES
    same = rvk.BallTable.load(data)
    assert same == table and same.info == table.info and len(same) == len(table)
    assert rvk.BallTable.load(bytearray(data)) == table
    assert pickle.loads(pickle.dumps(table)) == table
    path = tmp_path / "t.rvkball"
    table.save_file(path)
    assert path.read_bytes() == data
    assert rvk.BallTable.load_file(str(path)) == table
    with pytest.raises(FileNotFoundError):
        rvk.BallTable.load_file(tmp_path / "missing.rvkball")
    with pytest.raises(rvk.Error) as e:
        rvk.BallTable.load_file(tmp_path)  # a folder: the C library's RVK_ERR_IO
    assert e.value.status == rvk.ERR_IO


def test_damaged_tables_are_refused():
    data = bytearray(rvk.BallTable.generate(grid={"a": (0, 90, 30), "b": (0, 90, 30), "c": (0, 0, 1)}).save())

    def status(buf):
        with pytest.raises(rvk.Error) as e:
            rvk.BallTable.load(bytes(buf))
        return e.value.status

    flipped = bytearray(data)
    flipped[648 + 1000] ^= 0x10  # one bit of the set: the checksum fails
    assert status(flipped) == rvk.ERR_CORRUPT_DATA
    assert status(data[:-1]) == rvk.ERR_CORRUPT_DATA
    assert status(data + b"\0") == rvk.ERR_CORRUPT_DATA
    assert status(b"") == rvk.ERR_CORRUPT_DATA
    assert status(b"RVKHCL\0\0" + bytes(data[8:])) == rvk.ERR_INCOMPATIBLE_DATA
    version = bytearray(data)
    version[8] = 2
    assert status(version) == rvk.ERR_INCOMPATIBLE_DATA


def test_lookup_single_batch_insert_and_clear(np):
    table = rvk.BallTable()
    assert len(table) == 0 and table.info.surface == "none"
    for p in (0, 1, 12345, 2 ** 20 - 1):
        table.insert(p)
    assert len(table) == 4 and table.info.surface == "edited"
    assert 12345 in table and 12346 not in table and -1 not in table and 2 ** 20 not in table
    with pytest.raises(TypeError):
        1.5 in table  # noqa: B015
    q = np.array([[0, 5], [12345, 2 ** 20 - 1]], np.int64)
    assert table.contains(q).tolist() == [[True, False], [True, True]]
    assert table.contains([]).shape == (0,)
    with pytest.raises(ValueError):
        table.contains([2 ** 20])
    with pytest.raises(ValueError):
        table.insert(2 ** 20)
    assert table.patterns().tolist() == [0, 1, 12345, 2 ** 20 - 1]
    rng = np.random.default_rng(4)
    gen = rvk.BallTable.generate(grid="2016")
    pats = np.concatenate([gen.patterns()[:500], rng.integers(0, 2 ** 20, 2000)])
    got = gen.contains(pats)
    assert got.tolist() == [int(p) in gen for p in pats]
    assert got[:500].all()
    table.clear()
    assert len(table) == 0 and table.info.surface == "none"


def test_progress_and_cancellation():
    seen = []
    table = rvk.BallTable.generate(grid="2016", progress=lambda f: seen.append(f))
    assert len(table) > 0 and seen[0] == 0.0 and seen[-1] == 1.0
    assert seen == sorted(seen) and all(0 <= f <= 1 for f in seen)

    with pytest.raises(rvk.Error) as e:
        rvk.BallTable.generate(grid="2016", progress=lambda f: f > 0)
    assert e.value.status == rvk.ERR_CANCELLED

    class Boom(Exception):
        pass

    calls = []

    def boom(f):
        calls.append(f)
        if f > 0:
            raise Boom()
    with pytest.raises(Boom):
        rvk.BallTable.generate(grid="2016", progress=boom)
    assert len(calls) == 2  # the callback is not called again after it raised
    with pytest.raises(TypeError):
        rvk.BallTable.generate(progress=5)


def test_bad_arguments(np):
    with pytest.raises(ValueError):
        rvk.BallTable.generate(grid="2017")
    with pytest.raises(TypeError):
        rvk.BallTable.generate(grid={"a": (0, 1, 1)})
    with pytest.raises(rvk.Error) as e:
        rvk.BallTable.generate(grid={"a": (0, 10, 0), "b": (0, 0, 1), "c": (0, 0, 1)})
    assert e.value.status == rvk.ERR_BAD_PARAM
    with pytest.raises(rvk.Error) as e:
        rvk.BallTable.generate(threads=-1)
    assert e.value.status == rvk.ERR_BAD_PARAM
    with pytest.raises(ValueError):
        rvk.BallTable.generate(np.zeros((4, 4, 2), np.uint8))
    with pytest.raises(TypeError):
        rvk.BallTable.generate(np.zeros((4, 4), np.float32))


# ---- the check -------------------------------------------------------------------------------


def ref_otsu20(values):
    """(t or None, mean_dark, mean_bright) by brute force, exact (integer cross-multiplication)."""
    best = None
    for t in sorted(set(values))[:-1]:
        d = [v for v in values if v <= t]
        b = [v for v in values if v > t]
        num, den = sum(d) ** 2 * len(b) + sum(b) ** 2 * len(d), len(d) * len(b)
        if best is None or num * best[2] > best[1] * den:
            best = (t, num, den)
    if best is None:
        return None, None, None
    t = best[0]
    d = [v for v in values if v <= t]
    b = [v for v in values if v > t]
    return t, sum(d) // len(d), sum(b) // len(b)


def ref_check(gray, w, h, pixels, heights, patterns, bonus=1.5, min_contrast=0.4):
    """(verdict, pattern, threshold, mean_dark, mean_bright, brightness) from sample pixels."""
    if any(px is None or not (0 <= px < w and 0 <= py < h) for px, py in pixels):
        return (rvk.BALL_REJECT_OUTSIDE, 0, None, None, None, (0,) * 20)
    bright = tuple(min(255, math.floor(gray[py * w + px] * (1 + (1 - hh) * bonus)))
                   for (px, py), hh in zip(pixels, heights))
    t, md, mb = ref_otsu20(bright)
    if t is None:
        return (rvk.BALL_REJECT_NO_THRESHOLD, 0, None, None, None, bright)
    bits = 0
    for v in bright:
        bits = (bits << 1) | (v > t)
    if not (mb - md) / mb >= min_contrast:
        return (rvk.BALL_REJECT_LOW_CONTRAST, bits, t, md, mb, bright)
    verdict = rvk.BALL_ACCEPTED if bits in patterns else rvk.BALL_REJECT_PATTERN
    return (verdict, bits, t, md, mb, bright)


def image_pixels(cx, cy, r):
    return ([(math.floor((cx + r * s[0]) + 0.5), math.floor((cy + r * s[1]) + 0.5)) for s in SAMPLES],
            [-s[1] for s in SAMPLES])


def camera_pixels(cam, t, radius):
    hx, hz = math.sqrt(t[0] * t[0] + t[2] * t[2]), math.sqrt(t[1] * t[1] + t[2] * t[2])
    cb, sb, ca, sa = t[2] / hx, t[0] / hx, t[2] / hz, -t[1] / hz
    R = ((cb, 0, sb), (sa * sb, ca, -sa * cb), (-ca * sb, sa, ca * cb))
    U = cam.cam_to_upright
    pixels, heights = [], []
    for s in SAMPLES:
        d = [R[k][0] * s[0] + R[k][1] * s[1] + R[k][2] * s[2] for k in range(3)]
        P = [t[k] + radius * d[k] for k in range(3)]
        heights.append(U[6] * d[0] + U[7] * d[1] + U[8] * d[2])
        if P[2] <= 0:
            pixels.append((None, None))
            continue
        pixels.append((math.floor((cam.fx * (P[0] / P[2]) + cam.cx) + 0.5),
                       math.floor((cam.fy * (P[1] / P[2]) + cam.cy) + 0.5)))
    return pixels, heights


def as_ref(r):
    return (r.verdict, r.pattern, r.threshold, r.mean_dark, r.mean_bright, r.brightness)


def random_gray(rng, w, h):
    """Noise plus dark and bright blobs, so that every verdict occurs."""
    g = bytearray(rng.randrange(40, 200) for _ in range(w * h))
    for _ in range(30):
        bx, by, br, v = rng.randrange(w), rng.randrange(h), rng.randrange(2, 12), rng.choice((0, 20, 250))
        for y in range(max(0, by - br), min(h, by + br)):
            for x in range(max(0, bx - br), min(w, bx + br)):
                g[y * w + x] = v
    return bytes(g)


def test_check_equals_the_restatement_on_random_candidates(np):
    rng = random.Random(11)
    w, h = 96, 72
    gray = random_gray(rng, w, h)
    plane = np.frombuffer(gray, np.uint8).reshape(h, w)
    cands = [(rng.uniform(-5, w + 5), rng.uniform(-5, h + 5), rng.uniform(1, 40)) for _ in range(600)]
    cands += [(48, 36, 10), (48.5, 36.5, 0.3)]
    table = rvk.BallTable()
    first = rvk.ball_check_batch(plane, table, cands)
    # Put half of the seen patterns into the table, so that accepted and pattern both occur.
    for r in first[::2]:
        if r.threshold is not None:
            table.insert(r.pattern)
    patterns = set(int(p) for p in table.patterns())
    params = [None, {"brightness_bonus": 0.0, "min_contrast": 0.1}, rvk.BallCheckParams(min_contrast=-1),
              {"brightness_bonus": 3.25, "min_contrast": 0.7}]
    seen = set()
    for p in params:
        kw = {} if p is None else dict(p.as_dict() if isinstance(p, rvk.BallCheckParams) else p)
        kw.pop("struct_size", None)
        got = rvk.ball_check_batch(plane, table, np.array(cands), p)
        for (cx, cy, r), res in zip(cands, got):
            pix, hts = image_pixels(cx, cy, r)
            want = ref_check(gray, w, h, pix, hts, patterns,
                             kw.get("brightness_bonus", 1.5), kw.get("min_contrast", 0.4))
            assert as_ref(res) == want, (cx, cy, r, p)
            assert res.verdict_name == rvk.ball.VERDICT_NAMES[res.verdict]
            assert (res.px, res.py) == tuple(zip(*pix)) or res.verdict == rvk.BALL_REJECT_OUTSIDE
            seen.add(res.verdict_name)
        single = rvk.ball_check(gray, table, *cands[0], params=p, width=w, height=h)
        assert single == got[0]
    assert seen == set(rvk.ball.VERDICT_NAMES)


def test_camera_check_equals_the_restatement(np):
    rng = random.Random(12)
    w, h = 160, 120
    gray = random_gray(rng, w, h)
    plane = np.frombuffer(gray, np.uint8).reshape(h, w)
    table = rvk.BallTable.generate(grid="2016")
    patterns = set(int(p) for p in table.patterns())
    tilt = math.radians(20)  # camera pitched down by 20 degrees
    U = (0, -math.sin(tilt), math.cos(tilt), -1, 0, 0, 0, -math.cos(tilt), -math.sin(tilt))
    for cam in (rvk.Camera(140.0, 141.5, 80.0, 60.0), rvk.Camera(120, 120, 79.5, 59.5, U)):
        cands = [(rng.uniform(-1, 1), rng.uniform(-0.8, 0.8), rng.uniform(0.3, 4), rng.uniform(0.02, 0.2))
                 for _ in range(200)]
        cands.append((0.0, 0.0, 1.0, 0.9))  # a ball around the camera: samples behind it
        got = rvk.ball_check_camera_batch(plane, table, cam, cands)
        for c, res in zip(cands, got):
            pix, hts = camera_pixels(cam, c[:3], c[3])
            assert as_ref(res) == ref_check(gray, w, h, pix, hts, patterns), c
        assert rvk.ball_check_camera(plane, table, cam, *cands[0]) == got[0]
    with pytest.raises(rvk.Error) as e:
        rvk.ball_check_camera(plane, table, rvk.Camera(0, 1, 0, 0), 0, 0, 1, 0.1)
    assert e.value.status == rvk.ERR_BAD_PARAM


def test_check_errors(np):
    gray = np.zeros((10, 10), np.uint8)
    table = rvk.BallTable()
    for bad in ((5, 5, 0), (5, 5, -1), (float("nan"), 5, 1), (5, float("inf"), 1)):
        with pytest.raises(rvk.Error) as e:
            rvk.ball_check(gray, table, *bad)
        assert e.value.status == rvk.ERR_BAD_PARAM
    with pytest.raises(rvk.Error) as e:
        rvk.ball_check(gray, table, 5, 5, 2, {"brightness_bonus": -1})
    assert e.value.status == rvk.ERR_BAD_PARAM
    with pytest.raises(TypeError):
        rvk.ball_check(gray, "table", 5, 5, 2)
    with pytest.raises(ValueError):
        rvk.ball_check_batch(gray, table, np.zeros((3, 4)))
    assert rvk.ball_check_batch(gray, table, []) == []
    r = rvk.ball_check(gray, table, 5, 5, 2)
    assert (r.verdict_name, r.threshold, r.mean_dark, r.pattern) == ("no_threshold", None, None, 0)
    assert not r.accepted


# ---- real frames (../shared/data/real, README positions) -------------------------------------

# (frame, centre x, centre y, radius, found with the defaults): a few of the README's balls and
# a few non-ball spots of tests/ball_check_real_test.cc.
REAL_BALLS = [
    ("htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U_640x480.yuyv", 22, 217, 22, True),
    ("htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U_640x480.yuyv", 543, 295, 17, True),
    ("htwk_GO2018G5C_MrBurns_00312222_U_640x480.yuyv", 285, 85, 16, True),
    ("naoth_OUTDOOR5-bottom_18795_640x480.yuyv", 194.15, 117.9, 40.4, True),
    # The over-exposed JPEG ball: rejected for low contrast with the SPEC defaults (see the C test).
    ("runswift2019_Image1_640x480.yuyv", 348, 230, 58, False),
]
REAL_SPOTS = [
    ("htwk_GO2018G5C_MrBurns_00312222_U_640x480.yuyv", 452, 205, 12),   # white field cross
    ("htwk_GO2018G5C_MrBurns_00312222_U_640x480.yuyv", 200, 95, 15),    # robot feet
    ("naoth_tests_4602_640x480.yuyv", 200, 215, 25),                    # black toe cap
    ("naoth_tests_4602_640x480.yuyv", 120, 300, 40),                    # white foot
    ("htwk_benchmark_image_640x480.yuyv", 338, 410, 12),                # line T junction
    ("htwk_benchmark_image_640x480.yuyv", 625, 305, 13),                # black logo on white
    ("runswift2019_Image1_640x480.yuyv", 470, 410, 30),                 # line-end blob
]


def search(cx, cy, r):
    """centre +-3 px in 1 px steps, radius x 0.85 ... 1.15 in 0.05 steps (343 candidates)."""
    return [(cx + dx, cy + dy, r * (1.0 + 0.05 * k))
            for dy in range(-3, 4) for dx in range(-3, 4) for k in range(-3, 4)]


@pytest.fixture(scope="module")
def texture_table(texture):
    np = pytest.importorskip("numpy")
    w, h, red = texture
    return rvk.BallTable.generate(np.frombuffer(red, np.uint8).reshape(h, w), grid="2016")


def real_gray(np, name):
    path = shared_real_dir() / name
    data = np.fromfile(path, np.uint8)
    return data.reshape(480, 1280)[:, 0::2]  # YUYV: Y at even bytes (a strided view)


def test_real_balls_found_and_spots_rejected(texture_table, np):
    for name, cx, cy, r, found in REAL_BALLS:
        gray = real_gray(np, name)
        results = rvk.ball_check_batch(np.ascontiguousarray(gray), texture_table, search(cx, cy, r))
        accepted = [res for res in results if res.accepted]
        assert bool(accepted) == found, name
        if not found:
            nominal = rvk.ball_check(np.ascontiguousarray(gray), texture_table, cx, cy, r)
            assert nominal.verdict_name == "low_contrast"
    for name, cx, cy, r in REAL_SPOTS:
        res = rvk.ball_check(np.ascontiguousarray(real_gray(np, name)), texture_table, cx, cy, r)
        assert res.verdict_name not in ("accepted", "outside"), (name, cx, cy, res)


NO_NUMPY = r"""
import sys
sys.modules["numpy"] = None
import rvk
sys.path.insert(0, sys.argv[1])
from test_otsu import as_tuple, ref_histogram, ref_otsu
g = bytes((7 * i) % 256 for i in range(64 * 16))
h = rvk.histogram(g, width=64, height=16)
assert type(h) is list and h == ref_histogram(g)
assert as_tuple(rvk.otsu(g, width=64, height=16)) == ref_otsu(h) == as_tuple(rvk.otsu(h))
t = rvk.BallTable.generate(grid={"a": (-60, 60, 20), "b": (-60, 60, 20), "c": (0, 0, 1)})
p = t.patterns()
assert type(p) is list and len(p) == len(t) > 0 and p == sorted(p)
assert t.contains([p[0], 0]) == [True, 0 in t] and rvk.BallTable.load(t.save()) == t
pts = rvk.ball_sample_points()
assert len(pts) == 20 and pts[13] == (0.0, 0.0, -1.0)
r = rvk.ball_check_batch(g, t, [(30, 8, 4), (1, 1, 5)], width=64, height=16)
assert r[0] == rvk.ball_check(g, t, 30, 8, 4, width=64, height=16) and r[1].verdict_name == "outside"
print("ok")
"""


def test_without_numpy():
    import os
    import subprocess
    import sys
    from conftest import PY_DIR
    env = dict(os.environ, PYTHONPATH=str(PY_DIR))
    r = subprocess.run([sys.executable, "-c", NO_NUMPY, os.path.dirname(__file__)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
