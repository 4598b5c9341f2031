"""rvk.ball_fit / contour_fit / ball_fit_camera / ball_detect (SPEC §7) from Python: the Q grid
against a numpy restatement of the SPEC, batch = single, the detection on a rendered disc and
ball, and argument errors."""

import math

import pytest

import rvk

np = pytest.importorskip("numpy")


def spec_circle(r):
    """SPEC §7 C(r): (ox, oy, nx, ny) rows, restated with numpy."""
    K = 16 if r < 6 else (32 if r < 12 else 64)
    T = [int(round(16384 * math.cos(2 * math.pi * j / 64))) for j in range(64)]

    def rnd(a):
        return (1 if a >= 0 else -1) * ((abs(a) + 8192) >> 14)

    pts = []
    for k in range(K):
        j = k * 64 // K
        t, s = T[j], T[(j + 48) % 64]
        pts.append((rnd(r * t), rnd(r * s), rnd(90 * t), rnd(90 * s)))
    return np.array(pts, np.int64)


def spec_q(cns, pts, x, y):
    h, w = cns.shape[:2]
    R = 0
    D = 0
    for ox, oy, nx, ny in pts:
        px, py = x + ox, y + oy
        gx = gy = 0
        if 0 <= px < w and 0 <= py < h:
            gx, gy = int(cns[py, px, 0]) - 128, int(cns[py, px, 1]) - 128
        v = gx * nx + gy * ny
        R += v * v // 65536
        D += (nx * nx + ny * ny) // 4
    return min(65535, 65535 * R // D)


def disc_image(w, h, cx, cy, r, inside=200, outside=60):
    yy, xx = np.mgrid[0:h, 0:w]
    cover = np.clip(r - np.hypot(xx - cx, yy - cy) + 0.5, 0, 1)
    return (outside + (inside - outside) * cover).astype(np.uint8)


def test_grid_matches_the_spec_restatement():
    rng = np.random.default_rng(5)
    cns = rng.integers(0, 256, (24, 31, 2), dtype=np.uint8)
    fit = rvk.ball_fit(cns, (14, 11, 4, 6, 2), grid=True)
    assert fit.grid.shape == (3, 5, 5)
    want = np.zeros((3, 5, 5), np.uint16)
    for i, r in enumerate(range(4, 7)):
        pts = spec_circle(r)
        for dy in range(-2, 3):
            for dx in range(-2, 3):
                want[i, dy + 2, dx + 2] = spec_q(cns, pts, 14 + dx, 11 + dy)
    assert np.array_equal(fit.grid, want)
    # best: the first maximum in (r, dy, dx) order
    i, dy, dx = np.unravel_index(int(np.argmax(want)), want.shape)
    assert (fit.radius, fit.y, fit.x) == (4 + i, 11 + dy - 2, 14 + dx - 2)
    assert fit.response == want.max()


def test_disc_fit_and_batch_equals_single():
    gray = disc_image(120, 100, 57.3, 48.6, 21.4)
    grad = rvk.cns(gray)
    fit = rvk.ball_fit(grad, (52, 53, 17, 26, 12))
    assert abs(fit.cx - 57.3) <= 1 and abs(fit.cy - 48.6) <= 1 and abs(fit.r - 21.4) <= 1
    cands = np.array([[52, 53, 17, 26, 12], [60, 44, 18, 24, 6], [0, 0, 2, 3, 1]], np.int32)
    batch = rvk.ball_fit(grad, cands)
    assert batch.shape == (3, 7) and batch.dtype == np.int32
    for row, c in zip(batch, cands):
        one = rvk.ball_fit(grad, tuple(int(v) for v in c))
        assert tuple(row) == (one.x, one.y, one.radius, one.x16, one.y16, one.radius16, one.response)
    assert rvk.ball_fit(grad, np.zeros((0, 5), np.int32)).shape == (0, 7)


def test_contour_fit_of_the_circle_equals_ball_fit():
    gray = disc_image(80, 80, 40.0, 38.0, 15.0)
    grad = rvk.cns(gray)
    pts = spec_circle(15)
    c = rvk.contour_fit(grad, pts[:, :2], pts[:, 2:], 41, 37, 3, grid=True)
    b = rvk.ball_fit(grad, (41, 37, 15, 15, 3), grid=True)
    assert (c.x, c.y, c.x16, c.y16, c.response) == (b.x, b.y, b.x16, b.y16, b.response)
    assert c.radius == 0 and np.array_equal(c.grid, b.grid[0])
    with pytest.raises(rvk.Error) as e:
        rvk.contour_fit(grad, [[0, 0]], [[100, 29]], 10, 10)  # |nx| + |ny| = 129
    assert e.value.name == "RVK_ERR_BAD_PARAM"


def test_camera_fit_on_axis():
    cam = rvk.Camera(fx=500, fy=500, cx=60, cy=50)
    # a 50 mm ball 1.25 m away on the axis: image radius 500 * 0.05 / sqrt(1.25^2 - 0.05^2)
    r_img = 500 * 0.05 / math.sqrt(1.25 ** 2 - 0.05 ** 2)
    grad = rvk.cns(disc_image(120, 100, 60, 50, r_img))
    fit = rvk.ball_fit_camera(grad, cam, 0, 0, 1.3, 0.05, {"step_min": -4, "step_max": 4})
    # step s scales the distance by 1 + s / rho_img; the fit must find the 1.25 m ball
    rho_img = 500 * 0.05 / math.sqrt(1.3 ** 2 - 0.05 ** 2)
    dist = 1.3 * (1 + fit.r / rho_img)
    assert abs(dist - 1.25) < 0.03
    assert (fit.x, fit.y) == (60, 50)


@pytest.fixture(scope="module")
def table():
    return rvk.BallTable.generate(grid="2016", threads=2)


def test_detect_single_batch_and_scratch(table):
    gray = disc_image(200, 160, 90.0, 80.0, 30.0)
    d = rvk.ball_detect(gray, table, (100, 72, 27))
    assert isinstance(d, rvk.BallDetection)
    assert d.verdict != rvk.BALL_ACCEPTED  # a plain disc has no pattern
    assert abs(d.fit.cx - 90) <= 1 and abs(d.fit.r - 30) <= 1
    scratch = rvk.DetectScratch(200, 160)
    cands = np.array([[100, 72, 27], [30, 30, 10], [150, 120, 20]])
    many = rvk.ball_detect(gray, table, cands, scratch=scratch)
    assert many.shape == (3,) and many["x16"][0] == d.fit.x16 and many["verdict"][0] == d.verdict
    assert set(["verdict", "response", "check_index", "checked_radius"]) <= set(many.dtype.names)
    p = rvk.BallDetectParams(min_response=65536)
    assert rvk.ball_detect(gray, table, (100, 72, 27), p).verdict_name == "weak_fit"


def test_detect_accepts_the_demo_ball(table):
    frame = rvk.render_demo_frame()
    gray = rvk.split(frame)["gray"]
    # the demo frame's ball: centre (129.5, 419.5), radius 40 (rvk/demo.py ball_candidates)
    d = rvk.ball_detect(gray, table, (140, 410, 34))
    assert d.accepted, d
    assert abs(d.fit.cx - 129.5) <= 1.5 and abs(d.fit.cy - 419.5) <= 1.5


def test_errors(table):
    gray = np.zeros((20, 20), np.uint8)
    with pytest.raises(ValueError):
        rvk.ball_detect(gray, table, np.zeros((2, 4)))
    with pytest.raises(rvk.Error) as e:
        rvk.ball_detect(gray, table, (5, 5, 0))
    assert e.value.name == "RVK_ERR_BAD_PARAM"
    with pytest.raises(rvk.Error) as e:
        rvk.ball_fit(np.zeros((20, 20, 2), np.uint8), (5, 5, 1, 3, 2))
    assert e.value.name == "RVK_ERR_BAD_PARAM"
    with pytest.raises(TypeError):
        rvk.ball_detect(gray, table, (5, 5, 3), params=3)
    with pytest.raises(TypeError):
        rvk.BallDetectParams(no_such_field=1)
