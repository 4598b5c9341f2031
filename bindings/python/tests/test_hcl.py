"""rvk.HclTable / rvk.hcl_planes (SPEC §2) against the test's own restatement.

* H, C, L of single colours and table cells: a pure-Python restatement of SPEC §2 written here
  (exact integers; rounded square root as (isqrt(4a) + 1) // 2, hue rounding with Fractions),
  compared for equality with rvk.hcl_planes on a few thousand random and structured YUV values,
  and with HclTable.build's cells at small bit widths for the default and random class sets.
* apply: a numpy per-pixel look-up (cell index as the SPEC states it) into tables built by the
  library and into random tables written in the save format by the test itself (own CRC-32 via
  zlib), on random frames, strided views, both formats, and the real NAO frames.
* Golden hashes of tests/golden/hcl.sha256 (default classes, 8/8/8 table, YUYV) on every ISA.
* save / load: round trip, the documented layout, every single-byte change of a small saved
  table refused (RVK_ERR_CORRUPT_DATA, RVK_ERR_INCOMPATIBLE_DATA for the magic / version).
* Error paths (TypeError / ValueError naming the argument, rvk.Error with the C status, nothing
  written on error), threads (several Python threads applying and building at once).
"""

import hashlib
import math
import os
import random
import struct
import subprocess
import sys
import threading
import zlib
from fractions import Fraction
from pathlib import Path

import pytest

import rvk
from conftest import PY_DIR, REPO, plane_bytes, random_frame, real_frames, shared_real_dir

np = pytest.importorskip("numpy")

# ---- the restatement of SPEC §2 -------------------------------------------------------------

DEFAULT_CLASSES = [  # rvk.h: rvk_hcl_classes_default, in order
    (rvk.HCL_CLASS_WHITE, 0, 255, 0, 30, 140, 255),
    (rvk.HCL_CLASS_BLACK, 0, 255, 0, 30, 0, 60),
    (rvk.HCL_CLASS_FIELD, 50, 120, 16, 255, 16, 220),
    (rvk.HCL_CLASS_ORANGE, 5, 30, 60, 255, 40, 230),
    (rvk.HCL_CLASS_YELLOW, 31, 50, 60, 255, 60, 245),
]


def spec_rgb(Y, U, V):
    u, v = U - 128, V - 128
    clamp = lambda x: min(255, max(0, x))  # noqa: E731
    return (clamp(Y + ((91881 * v + 32768) >> 16)),  # Python's >> is a floor shift
            clamp(Y + ((-22554 * u - 46802 * v + 32768) >> 16)),
            clamp(Y + ((116130 * u + 32768) >> 16)))


def spec_hcl(R, G, B):
    mx, mn = max(R, G, B), min(R, G, B)
    d = mx - mn
    L = (mx + mn + 1) >> 1
    a = R * R + G * G + B * B - R * G - G * B - B * R
    C = (math.isqrt(4 * a) + 1) // 2  # floor(sqrt(a) + 1/2) = floor((floor(2 sqrt(a)) + 1) / 2)
    if d == 0:
        H = 0
    else:
        if mx == R:
            t = G - B
        elif mx == G:
            t = 2 * d + B - R
        else:
            t = 4 * d + R - G
        if t < 0:
            t += 6 * d
        H = math.floor(Fraction(256 * t, 6 * d) + Fraction(1, 2)) % 256
    return H, C, L


def spec_class(classes, hcl):
    H, C, L = hcl
    for cid, h0, h1, c0, c1, l0, l1 in classes:
        in_h = h0 <= H <= h1 if h0 <= h1 else (H >= h0 or H <= h1)
        if in_h and c0 <= C <= c1 and l0 <= L <= l1:
            return cid
    return 0


def spec_table(classes, by, bu, bv):
    centre = lambda i, b: (i << (8 - b)) + ((1 << (8 - b)) >> 1)  # noqa: E731
    out = bytearray(1 << (by + bu + bv))
    for yi in range(1 << by):
        for ui in range(1 << bu):
            for vi in range(1 << bv):
                rgb = spec_rgb(centre(yi, by), centre(ui, bu), centre(vi, bv))
                out[(yi << (bu + bv)) | (ui << bv) | vi] = spec_class(classes, spec_hcl(*rgb))
    return bytes(out)


def test_restatement_sanity():
    # Primaries and secondaries: C = 255 (SPEC), hue of red 0, yellow 43, green 85, blue 171.
    assert spec_hcl(255, 0, 0) == (0, 255, 128) and spec_hcl(0, 255, 0) == (85, 255, 128)
    assert spec_hcl(255, 255, 0) == (43, 255, 128) and spec_hcl(0, 0, 255) == (171, 255, 128)
    assert spec_hcl(77, 77, 77) == (0, 0, 77) and spec_hcl(255, 255, 255) == (0, 0, 255)
    assert spec_hcl(255, 0, 1)[0] == 0  # just below 360 degrees wraps to 0
    assert spec_rgb(128, 128, 128) == (128, 128, 128)


# ---- helpers ----------------------------------------------------------------------------------


def yuv_frame(values):
    """A YUYV frame (1 row) whose pixel 2k has (Y, U, V) = values[2k] and pixel 2k + 1 the Y of
    values[2k + 1] with the same U, V; returns the frame and the (Y, U, V) of every pixel."""
    row, pix = bytearray(), []
    for k in range(0, len(values) - 1, 2):
        (y0, u, v), (y1, _, _) = values[k], values[k + 1]
        row += bytes((y0, u, y1, v))
        pix += [(y0, u, v), (y1, u, v)]
    return np.frombuffer(bytes(row), np.uint8).reshape(1, -1), pix


def lookup(frame, cells, bits, fmt="yuyv"):
    """The SPEC's per-pixel look-up written with numpy: (H, W) uint8."""
    f = np.asarray(frame, np.uint8).reshape(frame.shape[0], -1).astype(np.int64)
    q = f.reshape(f.shape[0], -1, 4)
    if fmt == "yuyv":
        y = f[:, 0::2]
        u, v = q[..., 1], q[..., 3]
    else:
        y = f[:, 1::2]
        u, v = q[..., 0], q[..., 2]
    u, v = np.repeat(u, 2, axis=1), np.repeat(v, 2, axis=1)
    by, bu, bv = bits
    idx = ((y >> (8 - by)) << (bu + bv)) | ((u >> (8 - bu)) << bv) | (v >> (8 - bv))
    return np.asarray(cells)[idx]


def save_bytes(bits, classes, cells):
    """A saved table written by the test from the layout rvk.h documents."""
    by, bu, bv = bits
    head = bytearray(b"RVKHCL" + struct.pack("<H", 1) + bytes((by, bu, bv, len(classes))))
    for c in classes:
        head += bytes(c)
    head += bytes(117 - len(head)) + bytes(3)
    head += struct.pack("<I", len(cells))
    assert len(head) == 124
    body = bytes(head) + bytes(cells)
    return body + struct.pack("<I", zlib.crc32(body))


def random_classes(rng, n):
    out = []
    for _ in range(n):
        c = sorted(rng.randrange(256) for _ in range(2))
        lo = sorted(rng.randrange(256) for _ in range(2))
        out.append((rng.randint(1, 15), rng.randrange(256), rng.randrange(256), c[0], c[1], lo[0], lo[1]))
    return out


def random_table(bits, seed):
    rng = random.Random(seed)
    cells = bytes(rng.randrange(16) for _ in range(1 << sum(bits)))
    assert len(set(cells)) == min(16, len(cells)) or len(cells) < 64  # not degenerate
    return rvk.HclTable.load(save_bytes(bits, [(1, 0, 255, 0, 255, 0, 255)], cells)), cells


@pytest.fixture(scope="module")
def default_table():
    return rvk.HclTable.build()


# ---- H, C, L and table cells against the restatement -----------------------------------------


def test_planes_equal_the_restatement():
    rng = random.Random(11)
    edge = (0, 1, 2, 127, 128, 129, 254, 255)
    values = [(y, u, v) for y in edge for u in edge for v in edge]  # 512 structured colours
    values += [(g, 128, 128) for g in range(256)]  # greys
    values += [(rng.randrange(256), rng.randrange(256), rng.randrange(256)) for _ in range(4000)]
    # Pixels of a pair share U, V: give each colour its own pair (its Y repeated).
    frame, pix = yuv_frame([c for c in values for _ in (0, 1)])
    got = rvk.hcl_planes(frame)
    assert list(got) == ["h", "c", "l"]
    want = np.array([spec_hcl(*spec_rgb(*p)) for p in pix], np.uint8).T
    for k, plane in zip("hcl", want):
        assert got[k].shape == (1, len(pix))
        assert (got[k][0] == plane).all(), k
    # Mixed pairs (different Y in a pair), UYVY, a strided view and selected outputs.
    frame, pix = yuv_frame(values)
    uyvy = frame.reshape(-1, 2)[:, ::-1].reshape(1, -1).copy()
    both = np.zeros((3, frame.shape[1] + 6), np.uint8)
    both[1, 2:2 + frame.shape[1]] = uyvy[0]
    got = rvk.hcl_planes(both[1:2, 2:2 + frame.shape[1]], "uyvy", outputs=("l", "h"))
    assert list(got) == ["l", "h"]
    want = [spec_hcl(*spec_rgb(*p)) for p in pix]
    assert list(got["h"][0]) == [w[0] for w in want] and list(got["l"][0]) == [w[2] for w in want]


@pytest.mark.parametrize("bits", [(3, 3, 3), (1, 1, 1), (2, 3, 4), (4, 2, 3), (1, 5, 5)])
def test_cells_equal_the_restatement(bits):
    rng = random.Random(sum(b << (4 * i) for i, b in enumerate(bits)))
    sets = [None, random_classes(rng, 4), random_classes(rng, 15), [], [(7, 200, 20, 0, 255, 0, 255)]]
    for classes in sets:
        t = rvk.HclTable.build(classes, bits)
        expect = spec_table(DEFAULT_CLASSES if classes is None else classes, *bits)
        assert t.bits == bits and len(t) == len(expect)
        assert t.cells.tobytes() == expect, (bits, classes)


def test_default_classes():
    t = rvk.HclTable.build(bits=(1, 1, 1))
    assert [c.as_tuple() for c in t.classes] == DEFAULT_CLASSES
    assert rvk.HclClasses().as_dict()["classes"] == DEFAULT_CLASSES


def test_class_inputs_are_equivalent():
    boxes = random_classes(random.Random(5), 6)
    forms = [boxes, [rvk.HclClass(*b) for b in boxes],
             [dict(zip(rvk.HclClass.FIELDS, b)) for b in boxes]]
    cs = rvk.HclClasses(count=len(boxes))
    for i, b in enumerate(boxes):
        cs.classes[i] = rvk.HclClass(*b)
    forms.append(cs)
    tables = [rvk.HclTable.build(f, (4, 4, 4)) for f in forms]
    assert all(t == tables[0] for t in tables) and [c.as_tuple() for c in tables[0].classes] == boxes
    # A dict may omit bounds (full range); a single int sets all three bit widths.
    assert rvk.HclTable.build([{"id": 9}], 2).cells.tobytes() == b"\x09" * 64
    assert rvk.HclTable.build([], 3).cells.tobytes() == bytes(512)
    assert rvk.HclTable.build(None, np.array([2, 3, 4])).bits == (2, 3, 4)


def test_builds_agree_across_threads_and_isas(default_table):
    ref = default_table.cells.tobytes()
    for threads in (1, 3, 64):
        assert rvk.HclTable.build(threads=threads).cells.tobytes() == ref, threads
    for isa in rvk.supported_isas():
        rvk.set_isa(isa)
        assert rvk.selected_isa("hcl_build") == isa or isa not in rvk.kernel_isas("hcl_build")
        assert rvk.HclTable.build(bits=(8, 8, 8)).cells.tobytes() == ref, isa
    # The 8/8/8 default table against the restatement on random colours.
    rng = random.Random(3)
    cells = default_table.cells
    for _ in range(3000):
        Y, U, V = rng.randrange(256), rng.randrange(256), rng.randrange(256)
        assert cells[(Y << 16) | (U << 8) | V] == spec_class(DEFAULT_CLASSES, spec_hcl(*spec_rgb(Y, U, V)))


# ---- apply ----------------------------------------------------------------------------------


def test_apply_equals_a_lookup_on_random_frames(default_table):
    rng = np.random.default_rng(7)
    tables = [(default_table, default_table.cells)]
    for i, bits in enumerate([(6, 6, 6), (1, 1, 1), (4, 5, 3), (2, 8, 7), (7, 3, 8)]):
        tables.append(random_table(bits, i))
    for t, cells in tables:
        for w, h in ((2, 1), (34, 5), (98, 3), (640, 4)):
            frame = rng.integers(0, 256, (h, 2 * w), np.uint8)
            for fmt in ("yuyv", "uyvy"):
                got = t.apply(frame, fmt)
                assert got.shape == (h, w) and got.dtype == np.uint8
                want = lookup(frame, np.frombuffer(bytes(cells), np.uint8), t.bits, fmt)
                assert (got == want).all(), (t, w, h, fmt)
            # (H, W, 2), a row-strided crop, bytes with width/height/stride, out= a strided view.
            want = lookup(frame, np.frombuffer(bytes(cells), np.uint8), t.bits)
            assert (t.apply(frame.reshape(h, w, 2)) == want).all()
            big = np.zeros((h + 2, 2 * w + 10), np.uint8)
            big[1:h + 1, 4:4 + 2 * w] = frame
            canvas = np.full((h + 2, w + 5), 99, np.uint8)
            assert t.apply(big[1:h + 1, 4:4 + 2 * w], out=canvas[1:h + 1, 2:2 + w]) is not None
            assert (canvas[1:h + 1, 2:2 + w] == want).all()
            assert (canvas[0] == 99).all() and (canvas[:, :2] == 99).all() and (canvas[:, 2 + w:] == 99).all()
            st = 2 * w + 10
            got = t.apply(big.tobytes()[st + 4:st + 4 + (h - 1) * st + 2 * w], width=w, height=h, stride=st)
            assert (got == want).all()
            buf = bytearray(w * h)
            assert t.apply(frame.tobytes(), out=buf, width=w, height=h) is buf
            assert bytes(buf) == want.tobytes()


def test_apply_on_real_frames(default_table):
    if shared_real_dir() is None:
        pytest.skip("../shared (real NAO frames) is absent; set RVK_SHARED_DIR to run")
    frames = real_frames()
    assert frames
    t6, c6 = random_table((6, 6, 6), 42)
    for name, w, h, path in frames:
        frame = np.fromfile(path, np.uint8).reshape(h, 2 * w)
        for t, cells in ((default_table, default_table.cells), (t6, np.frombuffer(c6, np.uint8))):
            assert (t.apply(frame) == lookup(frame, cells, t.bits)).all(), (name, t.bits)


def golden():
    d = os.environ.get("RVK_GOLDEN_DIR")
    path = Path(d) / "hcl.sha256" if d else REPO / "tests" / "golden" / "hcl.sha256"
    if not path.is_file():
        pytest.skip("%s is absent (set RVK_GOLDEN_DIR to its folder)" % path)
    out = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        assert len(parts) == 3 and len(parts[0]) == 64, "%s:%d: %r" % (path, n, line)
        if parts[2] == "hcl_class":
            out[parts[1]] = parts[0].lower()
    return out


def test_real_frames_match_golden_hashes_on_every_isa():
    if shared_real_dir() is None:
        pytest.skip("../shared (real NAO frames) is absent; set RVK_SHARED_DIR to run")
    hashes = golden()
    frames = real_frames()
    assert frames and not [f[0] for f in frames if f[0] not in hashes]
    for isa in rvk.supported_isas():
        rvk.set_isa(isa)
        t = rvk.HclTable.build()  # built and applied on this ISA
        for name, w, h, path in frames:
            cls = t.apply(path.read_bytes(), width=w, height=h)
            assert hashlib.sha256(plane_bytes(cls)).hexdigest() == hashes[name], (isa, name)


# ---- save / load ----------------------------------------------------------------------------


def test_save_load_round_trip(default_table):
    data = default_table.save()
    assert isinstance(data, bytes) and len(data) == 128 + (1 << 24)
    assert data[:6] == b"RVKHCL" and struct.unpack_from("<H", data, 6)[0] == rvk.HCL_FORMAT_VERSION
    assert tuple(data[8:12]) == (8, 8, 8, 5)
    assert [tuple(data[12 + 7 * k:19 + 7 * k]) for k in range(5)] == DEFAULT_CLASSES
    assert not any(data[12 + 35:124 - 4]) and struct.unpack_from("<I", data, 120)[0] == 1 << 24
    assert data[124:-4] == default_table.cells.tobytes()
    assert struct.unpack("<I", data[-4:])[0] == zlib.crc32(data[:-4])
    back = rvk.HclTable.load(data)
    assert back == default_table and back.save() == data
    assert rvk.HclTable.load(bytearray(data)) == back == rvk.HclTable.load(np.frombuffer(data, np.uint8))
    import pickle
    assert pickle.loads(pickle.dumps(back)) == back
    # A table the test wrote itself loads with exactly its fields.
    classes = random_classes(random.Random(1), 15)
    rng = random.Random(2)
    cells = bytes(rng.randrange(16) for _ in range(1 << 9))
    t = rvk.HclTable.load(save_bytes((2, 3, 4), classes, cells))
    assert t.bits == (2, 3, 4) and [c.as_tuple() for c in t.classes] == classes
    assert t.cells.tobytes() == cells and t.save() == save_bytes((2, 3, 4), classes, cells)


def _load_status(data):
    with pytest.raises(rvk.Error) as e:
        rvk.HclTable.load(data)
    assert e.value.function == "rvk_hcl_table_load"
    return e.value.name


def test_every_damaged_byte_is_refused():
    data = rvk.HclTable.build(None, (3, 3, 3)).save()
    assert len(data) == 128 + 512
    for i in range(len(data)):
        bad = bytearray(data)
        bad[i] ^= 1 << (i % 8)
        want = "RVK_ERR_INCOMPATIBLE_DATA" if i < 8 else "RVK_ERR_CORRUPT_DATA"
        assert _load_status(bytes(bad)) == want, i
    assert _load_status(data[:-1]) == "RVK_ERR_CORRUPT_DATA"
    assert _load_status(data + b"\0") == "RVK_ERR_CORRUPT_DATA"
    assert _load_status(b"") == "RVK_ERR_CORRUPT_DATA"
    assert _load_status(b"RVKHC") == "RVK_ERR_CORRUPT_DATA"  # a truncated magic
    assert _load_status(b"PNG\r\n" + data[5:]) == "RVK_ERR_INCOMPATIBLE_DATA"
    # Fields out of range under a valid checksum.
    def refresh(b):
        return bytes(b[:-4]) + struct.pack("<I", zlib.crc32(bytes(b[:-4])))
    for pos, value in ((8, 0), (8, 9), (11, 16), (12, 0), (12, 16), (12 + 7 * 5, 1), (118, 1), (124, 16)):
        bad = bytearray(data)
        bad[pos] = value
        assert _load_status(refresh(bad)) == "RVK_ERR_CORRUPT_DATA", pos
    bad = bytearray(data)
    bad[6] = 2
    assert _load_status(refresh(bad)) == "RVK_ERR_INCOMPATIBLE_DATA"


# ---- errors ---------------------------------------------------------------------------------


def _status(name, function, call):
    with pytest.raises(rvk.Error) as e:
        call()
    assert e.value.name == name and e.value.function == function, (e.value.name, e.value.function)


def test_build_errors():
    build = rvk.HclTable.build
    box = (1, 0, 255, 0, 255, 0, 255)
    for classes, exc, text in ((5, TypeError, "classes: expected a sequence"),
                               (rvk.HclClass(1), TypeError, "put a single one in a list"),
                               ({"id": 1}, TypeError, "classes: expected a sequence"),
                               ("abc", TypeError, "classes: expected"),
                               ([box[:6]], ValueError, r"classes\[0\]: expected 7 values"),
                               ([box, 3], TypeError, r"classes\[1\]: expected an rvk.HclClass"),
                               ([{"id": 1, "hmin": 3}], TypeError, r"classes\[0\]: unknown field"),
                               ([{"h_min": 3}], TypeError, r"classes\[0\]: the field 'id'"),
                               ([(1, 0, 255, 0, 255, 0, 1.5)], TypeError, r"classes\[0\]: HclClass.l_max"),
                               ([(1, 0, 255, 0, 2 ** 40, 0, 1)], ValueError, r"classes\[0\]: HclClass.c_max"),
                               ([box] * 16, ValueError, "at most 15 classes")):
        with pytest.raises(exc, match=text):
            build(classes, 2)
    for bits, exc, text in (((8, 8), ValueError, "bits: expected 3 values"), ("888", TypeError, "bits"),
                            ((8, 8, 8.0), TypeError, r"bits\[2\]"), (None, TypeError, "bits")):
        with pytest.raises(exc, match=text):
            build(None, bits)
    with pytest.raises(TypeError, match="threads"):
        build(None, 2, threads=1.0)
    for bits in ((9, 8, 7), (0, 4, 4), (8, 8, 8 + 1), (8, 8, -1)):
        _status("RVK_ERR_BAD_PARAM", "rvk_hcl_table_size", lambda: build(None, bits))
    for classes in ([(0, 0, 255, 0, 255, 0, 255)], [(16, 0, 255, 0, 255, 0, 255)],
                    [(1, 0, 256, 0, 255, 0, 255)], [(1, -1, 255, 0, 255, 0, 255)],
                    [(1, 0, 255, 9, 8, 0, 255)], [(1, 0, 255, 0, 255, 200, 100)]):
        _status("RVK_ERR_BAD_PARAM", "rvk_hcl_table_build", lambda: build(classes, 2))
    for threads in (-1, 65):
        _status("RVK_ERR_BAD_PARAM", "rvk_hcl_table_build", lambda: build(None, 2, threads))
    _status("RVK_ERR_BAD_STRUCT_SIZE", "rvk_hcl_table_build",
            lambda: build(rvk.HclClasses(struct_size=6), 2))
    _status("RVK_ERR_BAD_STRUCT_SIZE", "rvk_hcl_table_build",  # 5 classes need 8 + 5 * 28 bytes
            lambda: build(rvk.HclClasses(struct_size=8 + 4 * 28), 2))
    with pytest.raises(TypeError, match="HclTable.build"):
        rvk.HclTable()
    with pytest.raises(TypeError):
        rvk.HclTable.load("RVKHCL")
    with pytest.raises(TypeError):
        rvk.HclTable.load(None)


def test_apply_and_planes_errors(default_table):
    w, h = 8, 3
    frame = np.frombuffer(random_frame(w, h, 1), np.uint8).reshape(h, 2 * w).copy()
    out = np.full((h, w), 0x5A, np.uint8)
    apply = default_table.apply
    for kw, name in ((dict(width=3, height=8), "RVK_ERR_ODD_WIDTH"),
                     (dict(width=0, height=3), "RVK_ERR_BAD_SIZE"),
                     (dict(width=w, height=h, stride=2 * w - 2), "RVK_ERR_STRIDE_TOO_SMALL")):
        _status(name, "rvk_hcl_apply", lambda: apply(frame.tobytes(), **kw))
        _status(name, "rvk_hcl_planes", lambda: rvk.hcl_planes(frame.tobytes(), **kw))
    _status("RVK_ERR_BAD_FORMAT", "rvk_hcl_apply", lambda: apply(frame, 7, out=out))
    _status("RVK_ERR_BAD_FORMAT", "rvk_hcl_planes", lambda: rvk.hcl_planes(frame, 7, out={"h": out}))
    _status("RVK_ERR_OVERLAP", "rvk_hcl_apply", lambda: apply(frame, out=frame[:, :w]))
    _status("RVK_ERR_OVERLAP", "rvk_hcl_planes", lambda: rvk.hcl_planes(frame, out={"h": out, "c": out}))
    _status("RVK_ERR_NO_OUTPUT", "rvk_hcl_planes", lambda: rvk.hcl_planes(frame, outputs=()))
    assert (out == 0x5A).all()
    with pytest.raises(ValueError, match="fmt: unknown pixel format"):
        apply(frame, "nv12")
    with pytest.raises(TypeError, match="frame: expected dtype uint8"):
        apply(frame.astype(np.int16))
    with pytest.raises(TypeError, match="frame: a bytes needs width= and height="):
        apply(frame.tobytes())
    with pytest.raises(ValueError, match="out: shape"):
        apply(frame, out=np.zeros((h, w + 1), np.uint8))
    ro = np.zeros((h, w), np.uint8)
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out: the array is read-only"):
        apply(frame, out=ro)
    with pytest.raises(ValueError, match="out: the buffer is read-only"):
        apply(frame.tobytes(), out=bytes(w * h), width=w, height=h)
    with pytest.raises(ValueError, match="outputs: unknown output 'x'"):
        rvk.hcl_planes(frame, outputs=("h", "x"))
    with pytest.raises(ValueError, match=r"out\['c'\]: shape"):
        rvk.hcl_planes(frame, out={"c": np.zeros((h + 1, w), np.uint8)})
    with pytest.raises(ValueError, match="assignment destination is read-only"):
        default_table.cells[0] = 1
    assert (out == 0x5A).all()


# ---- threads and no-numpy -------------------------------------------------------------------


def test_threads_apply_and_build_at_once(default_table):
    rng = np.random.default_rng(9)
    sizes = ((320, 24), (64, 64), (98, 7), (640, 12))
    frames = [rng.integers(0, 256, (h, 2 * w), np.uint8) for w, h in sizes]
    t5, c5 = random_table((5, 5, 5), 8)
    tables = [(default_table, default_table.cells), (t5, np.frombuffer(c5, np.uint8))]
    expected = [[lookup(f, cells, t.bits) for f in frames] for t, cells in tables]
    small_ref = spec_table(DEFAULT_CLASSES, 2, 2, 2)
    errors = []

    def work(k):
        try:
            for r in range(60):
                i, j = (k + r) % len(frames), (k * 7 + r) % 2
                if not (tables[j][0].apply(frames[i]) == expected[j][i]).all():
                    errors.append((k, r, "apply"))
                if r % 20 == k % 20 and rvk.HclTable.build(None, 2, threads=2).cells.tobytes() != small_ref:
                    errors.append((k, r, "build"))
        except Exception as e:  # an exception in a thread would be lost otherwise
            errors.append(repr(e))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors, errors[:10]


SCRIPT = r"""
import sys
sys.modules["numpy"] = None
import rvk, rvk._arrays
assert rvk._arrays.np is None
t = rvk.HclTable.build(None, (2, 3, 4))
cells = bytes(t.cells)
assert isinstance(t.cells, memoryview) and t.cells.readonly and len(cells) == 512
frame = bytes(range(7, 7 + 4 * 8))  # 16 x 1 pixels
got = t.apply(frame, width=16, height=1)
want = bytearray()
for x in range(16):
    q = frame[4 * (x // 2):4 * (x // 2) + 4]
    want.append(cells[((q[2 * (x & 1)] >> 6) << 7) | ((q[1] >> 5) << 4) | (q[3] >> 4)])
assert type(got) is bytearray and got == want, (got, want)
planes = rvk.hcl_planes(frame, width=16, height=1)
assert all(type(v) is bytearray and len(v) == 16 for v in planes.values())
assert rvk.HclTable.load(t.save()) == t
print("ok")
"""


def test_without_numpy():
    env = dict(os.environ, PYTHONPATH=str(PY_DIR))
    r = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
