"""Every error path: Python argument checks (TypeError / ValueError naming the argument) and
every C status rvk_yuv422_split documents, with nothing written on error."""

import ctypes

import pytest

import rvk
from conftest import random_frame
from rvk import _capi

W, H = 8, 3
FRAME = random_frame(W, H, 99)


def _status(name, call):
    with pytest.raises(rvk.Error) as e:
        call()
    assert e.value.name == name and e.value.status == getattr(rvk, name[len("RVK_"):])
    assert e.value.function == "rvk_yuv422_split"
    return e.value


def test_c_statuses_through_the_api_write_nothing():
    sentinel = bytes([0x5A]) * (W * H)
    out = {"gray": bytearray(sentinel), "class": bytearray(sentinel)}
    cases = [
        ("RVK_ERR_NO_OUTPUT", dict(outputs=())),
        ("RVK_ERR_BAD_SIZE", dict(width=0)),
        ("RVK_ERR_BAD_SIZE", dict(height=-1)),
        ("RVK_ERR_ODD_WIDTH", dict(width=3, height=8)),  # 48 bytes = 3 x 8 pixels
        ("RVK_ERR_STRIDE_TOO_SMALL", dict(stride=2 * W - 2)),
        ("RVK_ERR_BAD_FORMAT", dict(fmt=7)),
        ("RVK_ERR_BAD_STRUCT_SIZE", dict(params=rvk.SplitParams(struct_size=3))),
        ("RVK_ERR_BAD_STRUCT_SIZE", dict(params=rvk.SplitParams(struct_size=24))),
        ("RVK_ERR_BAD_PARAM", dict(params=dict(max_non_color_saturation=257))),
        ("RVK_ERR_BAD_PARAM", dict(params=dict(field_hue_max=-1))),
    ]
    for name, kw in cases:
        args = dict(width=W, height=H)
        args.update(kw)
        if (args["width"], args["height"]) == (W, H) and "outputs" not in kw:
            args["out"] = out  # caller's planes: must stay untouched
        _status(name, lambda: rvk.split(FRAME, **args))
        assert all(bytes(v) == sentinel for v in out.values()), name


def test_overlap(np):
    frame = np.frombuffer(FRAME, np.uint8).reshape(H, 2 * W).copy()
    before = frame.copy()
    g = np.zeros((H, W), np.uint8)
    _status("RVK_ERR_OVERLAP", lambda: rvk.split(frame, out={"gray": g, "class": g}))
    _status("RVK_ERR_OVERLAP", lambda: rvk.split(frame, out={"gray": frame[:, :W]}))  # in place
    assert (frame == before).all() and not g.any()


def test_c_statuses_through_the_raw_declarations():
    lib = _capi.lib
    src = ctypes.create_string_buffer(FRAME, len(FRAME))
    dst = ctypes.create_string_buffer(W * H)

    def call(src_p=src, stride=2 * W, w=W, h=H, params=None, gray=dst):
        return lib.rvk_yuv422_split(src_p and ctypes.addressof(src_p), stride, w, h, rvk.FORMAT_YUYV,
                                    params, gray and ctypes.addressof(gray), W, None, 0, None, 0, None, 0)
    assert call() == rvk.OK
    assert call(src_p=None) == rvk.ERR_NULL_POINTER
    assert call(gray=None) == rvk.ERR_NO_OUTPUT
    assert call(h=3, stride=2 ** 62) == rvk.ERR_SIZE_OVERFLOW  # checked before any byte is read
    assert call(stride=-16) == rvk.ERR_STRIDE_TOO_SMALL
    p = rvk.SplitParams()
    assert call(params=ctypes.byref(p)) == rvk.OK
    p.struct_size = 6
    assert call(params=ctypes.byref(p)) == rvk.ERR_BAD_STRUCT_SIZE
    assert lib.rvk_split_params_default(None) == rvk.ERR_NULL_POINTER


def test_frame_argument_errors(np):
    with pytest.raises(TypeError, match="frame: expected dtype uint8, got float32"):
        rvk.split(np.zeros((2, 8), np.float32))
    with pytest.raises(TypeError, match="frame: expected bytes .*format 'H'"):
        import array
        rvk.split(array.array("H", [0] * 8), width=4, height=1)
    with pytest.raises(TypeError, match="frame: a bytes needs width= and height="):
        rvk.split(FRAME)
    with pytest.raises(TypeError, match="frame: expected a numpy array or a bytes-like object, got str"):
        rvk.split("yuyv", width=2, height=1)
    with pytest.raises(TypeError, match="frame: .* got list"):
        rvk.split([0, 1, 2, 3], width=2, height=1)
    with pytest.raises(ValueError, match="frame: shape \\(2, 7\\)"):
        rvk.split(np.zeros((2, 7), np.uint8))
    with pytest.raises(ValueError, match="frame: expected a uint8 array of shape"):
        rvk.split(np.zeros((2, 4, 3), np.uint8))
    with pytest.raises(ValueError, match="frame: the bytes of each row must be contiguous"):
        rvk.split(np.zeros((2, 16), np.uint8)[:, ::2])
    with pytest.raises(ValueError, match="frame: the bytes of each row must be contiguous"):
        rvk.split(np.zeros((2, 8, 2), np.uint8)[:, ::2])
    with pytest.raises(ValueError, match="frame: rows run backwards"):
        rvk.split(np.zeros((3, 8), np.uint8)[::-1])
    with pytest.raises(ValueError, match="frame: rows run backwards or overlap"):
        rvk.split(np.broadcast_to(np.zeros(8, np.uint8), (3, 8)))
    with pytest.raises(ValueError, match="frame: expected a contiguous buffer"):
        rvk.split(memoryview(bytearray(32))[::2], width=4, height=2)
    with pytest.raises(ValueError, match="frame: 47 bytes, but 8x3 pixels of 2 bytes with stride 16 need 48"):
        rvk.split(FRAME[:-1], width=W, height=H)
    with pytest.raises(ValueError, match="frame: 49 bytes"):
        rvk.split(FRAME + b"x", width=W, height=H)
    with pytest.raises(ValueError, match="frame: shape \\(3, 16\\) is 8x3 pixels, but width=6"):
        rvk.split(np.zeros((3, 16), np.uint8), width=6)
    with pytest.raises(ValueError, match="width: .* does not fit a 32-bit integer"):
        rvk.split(FRAME, width=2 ** 32 + 8, height=H)
    with pytest.raises(TypeError, match="height: expected an integer, got float"):
        rvk.split(FRAME, width=W, height=3.0)


def test_other_argument_errors(np):
    with pytest.raises(ValueError, match="fmt: unknown pixel format 'nv12'"):
        rvk.split(FRAME, "nv12", width=W, height=H)
    with pytest.raises(TypeError, match="params: expected rvk.SplitParams"):
        rvk.split(FRAME, params=(40, 110), width=W, height=H)
    with pytest.raises(TypeError, match="unknown field 'hue'"):
        rvk.split(FRAME, params={"hue": 1}, width=W, height=H)
    with pytest.raises(ValueError, match="outputs: unknown output 'edges'"):
        rvk.split(FRAME, outputs=("gray", "edges"), width=W, height=H)
    with pytest.raises(TypeError, match="out: expected a dict"):
        rvk.split(FRAME, out=[bytearray(24)], width=W, height=H)
    with pytest.raises(ValueError, match="out: \\['hue'\\] not among the requested outputs"):
        rvk.split(FRAME, outputs=("gray",), out={"hue": bytearray(24)}, width=W, height=H)
    with pytest.raises(ValueError, match="out\\['gray'\\]: the array is read-only"):
        ro = np.zeros((H, W), np.uint8)
        ro.flags.writeable = False
        rvk.split(FRAME, out={"gray": ro}, width=W, height=H)
    with pytest.raises(ValueError, match="out\\['gray'\\]: the buffer is read-only"):
        rvk.split(FRAME, out={"gray": bytes(W * H)}, width=W, height=H)
    ro1 = np.zeros(W * H, np.uint8)
    ro1.flags.writeable = False
    for obj in (memoryview(bytearray(W * H)).toreadonly(), ro1):
        with pytest.raises(ValueError, match="out\\['gray'\\]: the buffer is read-only"):
            rvk.split(FRAME, out={"gray": obj}, width=W, height=H)
    with pytest.raises(ValueError, match="out\\['class'\\]: shape \\(3, 9\\) is 9x3 pixels, the frame 8x3"):
        rvk.split(FRAME, out={"class": np.zeros((H, W + 1), np.uint8)}, width=W, height=H)
    with pytest.raises(TypeError, match="out\\['hue'\\]: expected dtype uint8, got int16"):
        rvk.split(FRAME, out={"hue": np.zeros((H, W), np.int16)}, width=W, height=H)
    with pytest.raises(ValueError, match="out\\['hue'\\]: the bytes of each row must be contiguous"):
        rvk.split(FRAME, out={"hue": np.zeros((H, 2 * W), np.uint8)[:, ::2]}, width=W, height=H)
    with pytest.raises(ValueError, match="out\\['hue'\\]: 23 bytes"):
        rvk.split(FRAME, out={"hue": bytearray(23)}, width=W, height=H)


# ---- rvk_last_error_detail in rvk.Error, and messages that say what is wrong (issue 15 item 3)


def test_error_carries_the_c_detail(np):
    with pytest.raises(rvk.Error) as e:
        rvk.split(np.zeros((4, 6), np.uint8))  # 3 pixels wide
    assert e.value.detail == "rvk_yuv422_split: width = 3 is odd, allowed: even widths >= 2 (4:2:2 pixel pairs)"
    assert str(e.value).endswith("(width = 3 is odd, allowed: even widths >= 2 (4:2:2 pixel pairs))")
    with pytest.raises(rvk.Error) as e:
        rvk.split(np.zeros((4, 8), np.uint8), params=rvk.SplitParams(field_hue_min=300))
    assert "params->field_hue_min = 300, allowed 0 ... 255" in str(e.value)
    import pickle
    again = pickle.loads(pickle.dumps(e.value))
    assert again.detail == e.value.detail and str(again) == str(e.value)


def test_io_error_names_path_and_errno(tmp_path):
    with pytest.raises(rvk.Error) as e:
        rvk.BallTable.load_file(tmp_path)  # a folder
    assert e.value.status == rvk.ERR_IO
    assert '"%s" is not a regular file' % tmp_path in str(e.value)
    with pytest.raises(FileNotFoundError):
        rvk.BallTable.load_file(tmp_path / "missing")
    with pytest.raises(rvk.Error) as e:
        rvk.BallTable().save_file(tmp_path / "no" / "such" / "dir.rvkball")
    assert "No such file or directory" in str(e.value) and "dir.rvkball" in str(e.value)
    assert "temporary" in str(e.value)


def test_detail_of_another_function_is_not_attached(np):
    with pytest.raises(rvk.Error):
        rvk.split(np.zeros((4, 6), np.uint8))
    assert rvk.Error(rvk.ERR_BAD_PARAM, "rvk_cns").detail == ""  # the detail speaks of rvk_yuv422_split


def test_empty_frame_reports_its_size_not_its_strides(np):
    with pytest.raises(rvk.Error) as e:
        rvk.split(np.zeros((0, 1280), np.uint8))
    assert e.value.status == rvk.ERR_BAD_SIZE and "height = 0" in str(e.value)
    assert "contiguous" not in str(e.value)
    with pytest.raises(rvk.Error) as e:
        rvk.cns(np.zeros((0, 5), np.uint8))
    assert e.value.status == rvk.ERR_BAD_SIZE


def test_list_is_refused_before_asking_for_width():
    for kwargs in ({}, {"width": 2, "height": 1}):
        with pytest.raises(TypeError, match="expected a numpy array or a bytes-like object, got list") as e:
            rvk.split([1, 2, 3, 4], **kwargs)
        assert "width=" not in str(e.value)
