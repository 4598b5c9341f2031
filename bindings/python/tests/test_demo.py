"""python -m rvk demo / info, the PNG writer, and rvk.render_demo_frame."""

import math
import os
import subprocess
import sys

import pytest

import rvk
from conftest import PY_DIR, plane_bytes, random_frame
from pngread import LIBPNG, read_png
from rvk import _capi, _png, demo

NEEDS_LIBPNG = pytest.mark.skipif(LIBPNG is None, reason="libpng not found to decode PNGs with")
COLOURS = {3: (0, 160, 0), 1: (255, 255, 255), 2: (0, 0, 0), 0: (128, 128, 128)}  # FIELD WHITE BLACK NONE
# The PNG suffixes `demo` writes for every frame, in no particular order.
DEMO_SUFFIXES = ("input", "gray", "class", "saturation", "hue", "cns", "cns_rois",
                 "hcl_class", "hcl_h", "hcl_c", "hcl_l")
# The HCL class picture: no class grey, WHITE, BLACK, FIELD green, ORANGE, YELLOW.
HCL_COLOURS = {0: (128, 128, 128), 1: (255, 255, 255), 2: (0, 0, 0), 3: (0, 160, 0),
               4: (255, 128, 0), 5: (255, 255, 0)}


def read_picture(path, h):
    """read_png of a colour demo picture without its legend strip: (w, h, kind, first h rows);
    the strip below must be 4 + 14 * lines rows of legend (mostly its (64, 64, 64) background)."""
    w, full, kind, data = read_png(path)
    strip = full - h
    assert strip >= 18 and (strip - 4) % 14 == 0, (path, full, h)
    legend = data[3 * w * h:]
    assert legend.count(b"\x40\x40\x40") >= len(legend) // 6, path  # mostly background
    return w, h, kind, data[:3 * w * h]


def run_rvk(*args, block_numpy=False, cwd=None):
    code = "import sys, runpy; sys.argv = ['rvk'] + sys.argv[1:]; "
    if block_numpy:
        code += "sys.modules['numpy'] = None; "
    code += "runpy.run_module('rvk', run_name='__main__')"
    env = dict(os.environ, PYTHONPATH=str(PY_DIR))
    return subprocess.run([sys.executable, "-c", code] + list(args), capture_output=True, text=True,
                          env=env, cwd=cwd)


def ref_rgb(frame, w, h):
    """YUYV -> RGB restated from SPEC §2 (Python's >> is a floor shift)."""
    out = bytearray()
    for i in range(0, 2 * w * h, 4):
        u, v = frame[i + 1] - 128, frame[i + 3] - 128
        for y in (frame[i], frame[i + 2]):
            for d in ((91881 * v + 32768) >> 16, (-22554 * u - 46802 * v + 32768) >> 16,
                      (116130 * u + 32768) >> 16):
                out.append(max(0, min(255, y + d)))
    return bytes(out)


def ref_hsv(h, s, v):
    """Integer HSV -> RGB, the demo's formula (hue 256 = 360 degrees), in six sectors."""
    sector, f = h * 6 // 256, h * 6 % 256
    p, q, t = v * (255 - s) // 255, v * (65025 - s * f) // 65025, v * (65025 - s * (255 - f)) // 65025
    return [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][sector]


def ref_cns_colour(gx, gy):
    """The CNS picture's colour of a gradient: hue = direction (0 = +x, 64 = +y, 256 = 360
    degrees, rounded half up), value = floor(2 * |(gx, gy)|) clamped to 255, black for (0, 0)."""
    if gx == gy == 0:
        return (0, 0, 0)
    hue = math.floor(math.degrees(math.atan2(gy, gx)) * 256 / 360 + 0.5) % 256
    value = min(255, math.isqrt(4 * gx * gx + 4 * gy * gy))
    return tuple(ref_hsv(hue, 255, value))


def ref_cns_pictures(gray, w, h, ball=None):
    """(full, rois) RGB bytes of the two CNS PNGs, restated from the demo's documentation: with
    a known ball (cx, cy, r), the rectangle rvk_ball_detect computes CNS of with its defaults
    (rvk.h steps 1 and 2: S = min(64, ceil(0.7 r)), radius_max = min(512, ceil(1.25 r)),
    reach = S + 1 + radius_max around (floor(cx + 0.5), floor(cy + 0.5)), 15 more columns);
    else squares of side max(2, 2 * min(W, H) // 15) around six fixed points; the rois picture
    is gray // 2, white on the ring just outside each rectangle, CNS colours inside them."""
    grad = plane_bytes(rvk.cns(gray, width=w, height=h))  # the kernel itself: see test_cns.py
    colour = [ref_cns_colour(grad[2 * i] - 128, grad[2 * i + 1] - 128) for i in range(w * h)]
    full = b"".join(bytes(c) for c in colour)
    if ball is not None:
        cx, cy, r = ball
        S = min(64, math.ceil(r * 70 / 100))
        rmin = min(512, max(2, math.floor(r * 75 / 100)))
        reach = S + 1 + min(512, max(rmin, math.ceil(r * 125 / 100)))
        x0, y0 = math.floor(cx + 0.5), math.floor(cy + 0.5)
        rects = [(x0 - reach, y0 - reach, 2 * reach + 1 + 15, 2 * reach + 1)]
    else:
        s = max(2, 2 * min(w, h) // 15)
        rects = [(cx - s // 2, cy - s // 2, s, s) for cx, cy in ((w // 2, h // 2), (w // 4, h // 4),
                 (3 * w // 4, h // 4), (w // 4, 3 * h // 4), (3 * w // 4, 3 * h // 4), (0, h // 2))]
    rois = []
    for y in range(h):
        for x in range(w):
            inside = any(x0 <= x < x0 + rw and y0 <= y < y0 + rh for x0, y0, rw, rh in rects)
            ring = any(x0 - 1 <= x <= x0 + rw and y0 - 1 <= y <= y0 + rh for x0, y0, rw, rh in rects)
            rois.append(colour[y * w + x] if inside else (255, 255, 255) if ring else (gray[y * w + x] // 2,) * 3)
    return full, b"".join(bytes(c) for c in rois)


def test_hsv_corners():
    assert ref_hsv(0, 255, 255) == demo.hsv_to_rgb(0, 255, 255) == (255, 0, 0)
    assert demo.hsv_to_rgb(256 // 3 + 1, 255, 255)[1] == 255  # green sector
    assert demo.hsv_to_rgb(171, 255, 255)[2] == 255  # blue sector
    assert demo.hsv_to_rgb(17, 0, 200) == (200, 200, 200)
    assert all(demo.hsv_to_rgb(h, 255, 77) == ref_hsv(h, 255, 77) for h in range(256))


def test_info():
    r = run_rvk("info")
    assert r.returncode == 0, r.stderr
    assert "rvk %s (ABI %d)" % (rvk.version(), rvk.abi_version()) in r.stdout
    assert "compiled ISAs:  " + ", ".join(rvk.compiled_isas()) in r.stdout
    assert "CPU ISAs:       " + ", ".join(rvk.supported_isas()) in r.stdout
    assert "split" in r.stdout and rvk.selected_isa("split") in r.stdout


@NEEDS_LIBPNG
@pytest.mark.parametrize("block_numpy", [False, True])
def test_demo_on_a_frame_file(tmp_path, block_numpy):
    w, h = 18, 6
    frame = bytearray(random_frame(w, h, 5))
    frame[0:4] = b"\x10\x80\xf0\x80"  # a few exact colours: black, white, grey, saturated
    frame[4:8] = b"\xff\x00\xff\xff"
    path = tmp_path / ("synthetic_%dx%d.yuyv" % (w, h))
    path.write_bytes(bytes(frame))
    out = tmp_path / "out"
    r = run_rvk("demo", str(path), "--out", str(out), block_numpy=block_numpy)
    assert r.returncode == 0, r.stderr
    planes = rvk.split(bytes(frame), outputs=("gray", "class", "saturation", "hue"), width=w, height=h)
    stem = "synthetic_%dx%d" % (w, h)
    assert sorted(os.listdir(out)) == sorted("%s_%s.png" % (stem, s) for s in DEMO_SUFFIXES)
    for s in ("gray", "saturation"):
        assert read_png(out / ("%s_%s.png" % (stem, s))) == (w, h, "gray", plane_bytes(planes[s])), s
    hue_rgb = b"".join(bytes(ref_hsv(hv, 255, min(255, 2 * sv)))
                       for hv, sv in zip(plane_bytes(planes["hue"]), plane_bytes(planes["saturation"])))
    assert read_picture(out / (stem + "_hue.png"), h) == (w, h, "rgb", hue_rgb)
    cls = plane_bytes(planes["class"])
    assert read_picture(out / (stem + "_class.png"), h) == (w, h, "rgb", b"".join(bytes(COLOURS[c]) for c in cls))
    assert read_png(out / (stem + "_input.png")) == (w, h, "rgb", ref_rgb(frame, w, h))
    assert "wrote %s" % (out / (stem + "_gray.png")) in r.stdout
    full, rois = ref_cns_pictures(plane_bytes(planes["gray"]), w, h)
    assert read_picture(out / (stem + "_cns.png"), h) == (w, h, "rgb", full)
    assert read_picture(out / (stem + "_cns_rois.png"), h) == (w, h, "rgb", rois)
    # HCL: the kernels themselves are tested in test_hcl.py; here the pictures made of them.
    ids = plane_bytes(rvk.HclTable.build().apply(bytes(frame), width=w, height=h))
    want = b"".join(bytes(HCL_COLOURS[c]) for c in ids)
    assert read_picture(out / (stem + "_hcl_class.png"), h) == (w, h, "rgb", want)
    hcl = {k: plane_bytes(v) for k, v in rvk.hcl_planes(bytes(frame), width=w, height=h).items()}
    assert read_png(out / (stem + "_hcl_c.png")) == (w, h, "gray", hcl["c"])
    assert read_png(out / (stem + "_hcl_l.png")) == (w, h, "gray", hcl["l"])
    hue_rgb = b"".join(bytes(ref_hsv(hv, 255, min(255, 2 * cv))) for hv, cv in zip(hcl["h"], hcl["c"]))
    assert read_picture(out / (stem + "_hcl_h.png"), h) == (w, h, "rgb", hue_rgb)


@NEEDS_LIBPNG
def test_demo_uyvy_and_explicit_size(tmp_path):
    w, h = 8, 4
    yuyv = random_frame(w, h, 8)
    uyvy = bytes(yuyv[i ^ 1] for i in range(len(yuyv)))
    (tmp_path / "raw.bin").write_bytes(uyvy)
    r = run_rvk("demo", str(tmp_path / "raw.bin"), str(w), str(h), "--format", "uyvy", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert read_png(tmp_path / "raw_input.png")[3] == ref_rgb(yuyv, w, h)
    r = run_rvk("demo", str(tmp_path / "raw.bin"), str(w), str(h), "--isa", "portable", "--out", str(tmp_path))
    assert r.returncode == 0 and "(portable, best of" in r.stdout, r.stderr
    r = run_rvk("demo", str(tmp_path / "raw.bin"), str(w), str(h), "--isa", "sse9", "--out", str(tmp_path))
    assert r.returncode == 1 and "unknown ISA 'sse9'" in r.stderr


def test_demo_usage_errors(tmp_path):
    (tmp_path / "x_8x4.yuyv").write_bytes(b"\0" * 10)
    r = run_rvk("demo", str(tmp_path / "x_8x4.yuyv"), "--out", str(tmp_path))
    assert r.returncode != 0 and "has 10 bytes, a 8x4 4:2:2 frame 64" in r.stderr
    (tmp_path / "noname.yuyv").write_bytes(b"\0" * 10)
    r = run_rvk("demo", str(tmp_path / "noname.yuyv"))
    assert r.returncode != 0 and "no _WxH in the file name" in r.stderr
    (tmp_path / "odd_3x2.yuyv").write_bytes(b"\0" * 12)
    r = run_rvk("demo", str(tmp_path / "odd_3x2.yuyv"), "--out", str(tmp_path))
    assert r.returncode == 1 and "RVK_ERR_ODD_WIDTH" in r.stderr


@NEEDS_LIBPNG
def test_png_writer(tmp_path):
    rgb = bytes(range(256)) * 3
    _png.write_png(tmp_path / "a.png", rgb, 16, 16, 3)
    assert read_png(tmp_path / "a.png") == (16, 16, "rgb", rgb)
    _png.write_png(tmp_path / "b.png", rgb[:7], 7, 1, 1)
    assert read_png(tmp_path / "b.png") == (7, 1, "gray", rgb[:7])
    with pytest.raises(ValueError):
        _png.encode_png(b"123", 2, 2, 1)


def test_size_from_name():
    assert demo.size_from_name("/a/naoth_tests_4602_640x480.yuyv") == (640, 480)
    assert demo.size_from_name("htwk_benchmark_image.yuv422") is None
    assert demo.size_from_name("x_0x480.yuyv") is None


needs_demo_frame = pytest.mark.skipif(not _capi.available("rvk_render_demo_frame"),
                                      reason="the loaded librvk lacks rvk_render_demo_frame")


def test_missing_demo_frame_is_a_clear_error():
    if _capi.available("rvk_render_demo_frame"):
        pytest.skip("rvk_render_demo_frame is available")
    with pytest.raises(rvk.UnavailableError, match="rvk_render_demo_frame is not exported by"):
        rvk.render_demo_frame()
    r = run_rvk("demo", "--out", "/nonexistent-dir-not-created")
    assert r.returncode == 1 and "rvk_render_demo_frame is not exported" in r.stderr


@needs_demo_frame
def test_render_demo_frame():
    a = rvk.render_demo_frame(64, 32)
    assert plane_bytes(a) == plane_bytes(rvk.render_demo_frame(64, 32))  # deterministic
    buf = bytearray(2 * 64 * 32)
    assert rvk.render_demo_frame(64, 32, out=buf) is buf and bytes(buf) == plane_bytes(a)
    for (w, h), name in (((17, 32), "RVK_ERR_ODD_WIDTH"), ((8, 32), "RVK_ERR_BAD_SIZE"),
                         ((64, 0), "RVK_ERR_BAD_SIZE")):
        with pytest.raises(rvk.Error) as e:
            rvk.render_demo_frame(w, h)
        assert e.value.name == name and e.value.function == "rvk_render_demo_frame"
    cls = plane_bytes(rvk.split(plane_bytes(a), outputs=("class",), width=64, height=32)["class"])
    assert cls.count(rvk.CLASS_FIELD) > len(cls) // 4  # a green field, with lines and a ball


@needs_demo_frame
def test_render_demo_frame_numpy(np):
    a = rvk.render_demo_frame(32, 16)
    assert isinstance(a, np.ndarray) and a.shape == (16, 64) and a.dtype == np.uint8
    canvas = np.zeros((20, 80), np.uint8)
    rvk.render_demo_frame(32, 16, out=canvas[2:18, 4:68])
    assert (canvas[2:18, 4:68] == a).all() and canvas[:2].sum() == 0 and canvas[:, :4].sum() == 0


@needs_demo_frame
@NEEDS_LIBPNG
def test_demo_builtin_frame(tmp_path):
    r = run_rvk("demo", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    frame = plane_bytes(rvk.render_demo_frame(640, 480))
    gray = rvk.split(frame, outputs=("gray",), width=640, height=480)["gray"]
    assert read_png(tmp_path / "demo_640x480_gray.png") == (640, 480, "gray", plane_bytes(gray))
    assert len(os.listdir(tmp_path)) == len(DEMO_SUFFIXES) + 1  # + demo_640x480_ball.png (its ball)
    # the built-in frame's ball: canvas centre (130, 420), radius 40 -> pixel (129.5, 419.5)
    full, rois = ref_cns_pictures(plane_bytes(gray), 640, 480, ball=(129.5, 419.5, 40))
    assert read_picture(tmp_path / "demo_640x480_cns.png", 480) == (640, 480, "rgb", full)
    assert read_picture(tmp_path / "demo_640x480_cns_rois.png", 480) == (640, 480, "rgb", rois)


def c_demo_binary():
    """tools/rvk-demo of the build the tested library comes from (<build>/kernels/librvk.so)."""
    exe = os.environ.get("RVK_DEMO") or os.path.join(
        os.path.dirname(os.path.dirname(os.path.realpath(rvk.library_path()))), "tools", "rvk-demo", "rvk-demo")
    return exe if os.access(exe, os.X_OK) else None


@NEEDS_LIBPNG
@pytest.mark.parametrize("builtin,w,h", [(False, 34, 10), (False, 130, 72), (True, 0, 0)])
def test_same_pngs_as_the_c_demo(tmp_path, builtin, w, h):
    exe = c_demo_binary()
    if exe is None:
        pytest.skip("tools/rvk-demo is not built beside the tested library (set RVK_DEMO)")
    if builtin and not _capi.available("rvk_render_demo_frame"):
        pytest.skip("the loaded librvk lacks rvk_render_demo_frame")
    args = []
    if not builtin:
        frame = tmp_path / ("synthetic_%dx%d.yuyv" % (w, h))
        frame.write_bytes(random_frame(w, h, 77))
        args = [str(frame)]
    r_c = subprocess.run([exe] + args + ["--out", str(tmp_path / "c"), "--repeat", "1"],
                         capture_output=True, text=True)
    assert r_c.returncode == 0, r_c.stderr
    r_py = run_rvk("demo", *args, "--out", str(tmp_path / "py"))
    assert r_py.returncode == 0, r_py.stderr
    py_files = sorted(os.listdir(tmp_path / "py"))
    # The built-in frame has a ball: + <name>_ball.png (test_ball_picture below).
    assert len(py_files) == len(DEMO_SUFFIXES) + builtin and set(py_files) <= set(os.listdir(tmp_path / "c"))
    for f in py_files:
        assert read_png(tmp_path / "py" / f) == read_png(tmp_path / "c" / f), f


# ---- the ball picture (ball_demo.cc; the check itself is tested in test_ball.py) -------------


def ref_ball_picture(gray, w, h, checks):
    """RGB of _ball.png restated from ball_demo.cc's documentation: gray; the circle (pixel
    centres within 0.5 px of it: (r - 0.5)^2 <= d^2 < (r + 0.5)^2) green if accepted, else red;
    per sample a 5x5 ring (blue inside the image, red outside, clamped to the border) around a
    3x3 dot, white/black by its pattern bit (sample i = bit 19 - i), grey without threshold."""
    pic = [[(gray[y * w + x],) * 3 for x in range(w)] for y in range(h)]
    for (cx, cy, r), res, _, _ in checks:
        for y in range(h):
            for x in range(w):
                d2 = (x - cx) ** 2 + (y - cy) ** 2
                if max(0.0, r - 0.5) ** 2 <= d2 < (r + 0.5) ** 2:
                    pic[y][x] = (0, 255, 0) if res.verdict == rvk.BALL_ACCEPTED else (255, 0, 0)
        for i in range(20):
            px, py = res.px[i], res.py[i]
            ring = (0, 128, 255) if 0 <= px < w and 0 <= py < h else (255, 0, 0)
            bit = (res.pattern >> (19 - i)) & 1
            dot = (128,) * 3 if res.threshold is None else (255,) * 3 if bit else (0,) * 3
            px, py = min(max(px, 0), w - 1), min(max(py, 0), h - 1)
            for y in range(py - 2, py + 3):
                for x in range(px - 2, px + 3):
                    if 0 <= x < w and 0 <= y < h:
                        pic[y][x] = ring if abs(x - px) == 2 or abs(y - py) == 2 else dot
    return b"".join(bytes(c) for row in pic for c in row)


@needs_demo_frame
def test_ball_picture():
    w, h = 160, 120  # the built-in frame, small: its ball at (32, 104.5), r 10
    frame = plane_bytes(rvk.render_demo_frame(w, h))
    gray = plane_bytes(rvk.split(frame, outputs=("gray",), width=w, height=h)["gray"])
    assert demo.ball_candidates("demo_160x120", w, h) == [(32.0, 104.5, 10.0)]
    assert demo.ball_candidates("naoth_tests_4602_640x480", 640, 480) == []
    checks = demo.ball_checks(gray, "demo_160x120", w, h)
    (shown, res, nominal, n_acc), = checks
    assert nominal == rvk.ball_check(gray, demo.ball_demo_table(), 32.0, 104.5, 10.0, width=w, height=h)
    if nominal.accepted:
        assert (shown, res, n_acc) == ((32.0, 104.5, 10.0), nominal, None)
    else:  # the first accepted candidate of the 343-candidate search, or the nominal one
        assert res.accepted == (n_acc > 0) and (n_acc > 0 or (shown, res) == ((32.0, 104.5, 10.0), nominal))
    assert demo.ball_picture(gray, w, h, checks) == ref_ball_picture(gray, w, h, checks)
    # Every verdict colour and an outside sample (a ball cut by the border, with an empty table).
    cut = [((5.0, 60.0, 12.0), rvk.ball_check(gray, rvk.BallTable(), 5.0, 60.0, 12.0, width=w, height=h),
            None, None)]
    assert cut[0][1].verdict_name == "outside"
    assert demo.ball_picture(gray, w, h, cut) == ref_ball_picture(gray, w, h, cut)


@NEEDS_LIBPNG
@pytest.mark.parametrize("name", ["runswift2019_Image1_640x480.yuyv"])  # rejected: search path
def test_ball_picture_same_as_the_c_demo_on_real_frames(tmp_path, name):
    from conftest import shared_real_dir
    exe = c_demo_binary()
    if exe is None or shared_real_dir() is None or not (shared_real_dir() / name).is_file():
        pytest.skip("needs tools/rvk-demo and ../shared/data/real")
    frame = str(shared_real_dir() / name)
    r_c = subprocess.run([exe, frame, "--out", str(tmp_path / "c"), "--repeat", "1"],
                         capture_output=True, text=True)
    assert r_c.returncode == 0, r_c.stderr
    assert "legend: circle green = accepted" in r_c.stdout
    r_py = run_rvk("demo", frame, "--out", str(tmp_path / "py"), "--repeat", "1")
    assert r_py.returncode == 0, r_py.stderr
    png = name.replace(".yuyv", "_ball.png")
    assert read_png(tmp_path / "py" / png) == read_png(tmp_path / "c" / png)


def test_pictures_speak_the_same_colours():
    """Issue 15 item 5: "none" is the same colour in the split's and HCL's class pictures, and
    every legend names its marks."""
    assert demo.CLASS_COLOURS[rvk.CLASS_NONE] == demo.HCL_CLASS_COLOURS[0]
    assert [e[2] for e in demo.class_legend()] == ["field", "white", "black", "none"]
    assert "not hsl" in demo.SPLIT_HUE_TEXT and "blue" in demo.SPLIT_HUE_TEXT
    assert {"accepted", "rejected", "inset: enlarged"} <= {e[2] for e in demo.BALL_LEGEND}
    rgb = bytes(3 * 40 * 2)
    pic, h = demo.with_legend(rgb, 40, 2, [(True, (255, 0, 0), "ab"), (False, (0, 0, 0), "c")])
    assert h == 2 + 4 + 14 * 2  # "ab" (12 + 4 + 16 + 10 = 42 pixels) fills line 1, "c" wraps to line 2
    assert pic[:len(rgb)] == rgb and b"\xff\x00\x00" in pic and b"\xff\xff\xff" in pic
