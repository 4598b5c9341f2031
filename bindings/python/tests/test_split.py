"""rvk.split against a pure-Python restatement of SPEC §1, for every input and output form."""

import array
import mmap

import pytest

import rvk
from conftest import plane_bytes, random_frame, ref_split
from rvk import _capi

ALL = ("gray", "class", "saturation", "hue")




@pytest.mark.parametrize("isa", [None, "portable", "ssse3", "avx2"])
@pytest.mark.parametrize("w,h", [(2, 1), (16, 3), (34, 5), (66, 2)])
def test_bytes_frame_equals_reference(isa, w, h):
    if isa and isa not in rvk.supported_isas():
        pytest.skip("%s not supported here" % isa)
    rvk.set_isa(isa)
    frame = random_frame(w, h, seed=w * 100 + h)
    got = rvk.split(frame, outputs=ALL, width=w, height=h)
    assert list(got) == list(ALL)
    ref = ref_split(frame, w, h)
    for k in ALL:
        assert plane_bytes(got[k]) == ref[k], k


def test_uyvy_and_params():
    w, h = 24, 4
    frame = random_frame(w, h, seed=7)
    uyvy = bytes(frame[i ^ 1] for i in range(len(frame)))  # Y0 U Y1 V -> U Y0 V Y1
    p = dict(max_non_color_saturation=90, black_white_delimiter=60, field_hue_min=230, field_hue_max=20)
    ref = ref_split(frame, w, h, params=p)
    for fr, fmt in ((frame, "yuyv"), (uyvy, "uyvy"), (uyvy, "UYVY"), (uyvy, rvk.FORMAT_UYVY)):
        for params in (rvk.SplitParams(**p), p):
            got = rvk.split(fr, fmt, params, ALL, width=w, height=h)
            assert {k: plane_bytes(v) for k, v in got.items()} == ref


def test_outputs_selection_and_order():
    frame = random_frame(8, 2, 1)
    assert list(rvk.split(frame, width=8, height=2)) == ["gray", "class"]
    assert list(rvk.split(frame, outputs=("hue", "gray"), width=8, height=2)) == ["hue", "gray"]
    assert list(rvk.split(frame, outputs="saturation", width=8, height=2)) == ["saturation"]
    assert list(rvk.split(frame, outputs=("hue", "hue"), width=8, height=2)) == ["hue"]
    assert list(rvk.split(frame, outputs=None, width=8, height=2)) == ["gray", "class"]
    assert list(rvk.split(frame, out={"hue": bytearray(16)}, width=8, height=2)) == ["hue"]
    assert list(rvk.split(frame, outputs=("gray", "class"), out={"class": bytearray(16)},
                          width=8, height=2)) == ["gray", "class"]
    assert list(rvk.split(frame, outputs=("hue", "gray", "class"), out={"gray": bytearray(16)},
                          width=8, height=2)) == ["hue", "gray", "class"]


def test_every_buffer_kind_without_copy_semantics():
    w, h = 10, 3
    frame = random_frame(w, h, 3)
    ref = ref_split(frame, w, h)
    big = b"\x99" * 5 + frame + b"\x77" * 9
    kinds = [frame, bytearray(frame), memoryview(frame), memoryview(big)[5:5 + len(frame)],
             array.array("B", frame)]
    for obj in kinds:
        got = rvk.split(obj, outputs=ALL, width=w, height=h)
        assert {k: plane_bytes(v) for k, v in got.items()} == ref, type(obj)
    with mmap.mmap(-1, len(frame)) as m:
        m.write(frame)
        assert plane_bytes(rvk.split(m, outputs=("hue",), width=w, height=h)["hue"]) == ref["hue"]


def test_padded_bytes_frame_with_stride():
    w, h, stride = 6, 3, 20
    rows = [random_frame(w, 1, 10 + y) for y in range(h)]
    padded = b"".join(r + b"\xee" * (stride - 2 * w) for r in rows)
    ref = ref_split(b"".join(rows), w, h)
    for buf in (padded, padded[:-(stride - 2 * w)]):  # the last row's padding is optional
        got = rvk.split(buf, outputs=ALL, width=w, height=h, stride=stride)
        assert {k: plane_bytes(v) for k, v in got.items()} == ref


def test_bytearray_export_is_released():
    ba = bytearray(random_frame(4, 2, 5))
    out = {"gray": bytearray(8)}
    for _ in range(3):
        rvk.split(ba, out=out, width=4, height=2)
    ba.append(0)  # BufferError if an export were still held
    out["gray"].append(0)


def test_numpy_shapes(np):
    w, h = 14, 5
    frame = random_frame(w, h, 11)
    ref = ref_split(frame, w, h)
    a2 = np.frombuffer(frame, np.uint8).reshape(h, 2 * w)  # read-only input is fine
    for a in (a2, a2.reshape(h, w, 2), a2.copy(), np.frombuffer(frame, np.uint8)):
        kw = dict(width=w, height=h) if a.ndim == 1 else {}
        got = rvk.split(a, outputs=ALL, **kw)
        for k in ALL:
            assert isinstance(got[k], np.ndarray) and got[k].shape == (h, w) and got[k].dtype == np.uint8
            assert got[k].tobytes() == ref[k]
    got["gray"][:] = 7  # the planes of one call share a block but never overlap
    assert got["class"].tobytes() == ref["class"] and got["hue"].tobytes() == ref["hue"]


def _recording(monkeypatch):
    calls = []
    real = _capi.lib.rvk_yuv422_split

    def spy(*args):
        calls.append(args)
        return real(*args)
    monkeypatch.setattr(_capi.lib, "rvk_yuv422_split", spy)
    return calls


def test_strided_crop_is_passed_without_copy(np, monkeypatch):
    H, W = 9, 40
    big = np.frombuffer(random_frame(W, H, 21), np.uint8).reshape(H, 2 * W).copy()
    crop = big[2:7, 6:6 + 2 * 12]  # 12 x 5 pixels starting at pixel 3
    assert not crop.flags.c_contiguous
    calls = _recording(monkeypatch)
    got = rvk.split(crop, outputs=ALL)
    src, stride, w, h = calls[0][:4]
    assert (src, stride, w, h) == (crop.ctypes.data, 2 * W, 12, 5)
    ref = ref_split(np.ascontiguousarray(crop).tobytes(), 12, 5)
    assert {k: v.tobytes() for k, v in got.items()} == ref
    got3 = rvk.split(big.reshape(H, W, 2)[2:7, 3:15], outputs=ALL)
    assert {k: v.tobytes() for k, v in got3.items()} == ref


def test_out_arrays_are_filled_in_place(np):
    w, h = 12, 4
    frame = random_frame(w, h, 31)
    ref = ref_split(frame, w, h)
    canvas = np.full((10, 30), 0xAB, np.uint8)
    view = canvas[3:3 + h, 5:5 + w]  # a strided output: only its bytes may change
    hue = bytearray(w * h)
    res = rvk.split(frame, out={"gray": view, "hue": hue}, width=w, height=h)
    assert list(res) == ["gray", "hue"] and res["gray"] is view and res["hue"] is hue
    assert view.tobytes() == ref["gray"] and bytes(hue) == ref["hue"]
    mask = np.ones_like(canvas, bool)
    mask[3:3 + h, 5:5 + w] = False
    assert (canvas[mask] == 0xAB).all()
    res = rvk.split(frame, outputs=("class", "saturation"), out={"saturation": np.empty((h, w), np.uint8)},
                    width=w, height=h)
    assert res["class"].tobytes() == ref["class"] and res["saturation"].tobytes() == ref["saturation"]
