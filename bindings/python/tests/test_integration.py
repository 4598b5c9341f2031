"""Issue 15 item 4 / issue 16 item 8: one behaviour in C and Python for ball tables and HCL
tables (defaults, textures, B-Human's pattern file, names), as a new user meets them."""

import inspect
import os
import struct

import pytest

import rvk
from rvk import _png
from test_ball import TEXTURE_PATH, texture  # noqa: F401 (fixture)

SMALL = {"a": (-60, 60, 30), "b": (-60, 60, 30), "c": (0, 0, 1)}


def test_generate_defaults_to_the_c_default_grid():
    assert inspect.signature(rvk.BallTable.generate).parameters["grid"].default == "1deg"
    one = rvk.ball.grid_preset("1deg")
    assert (one.a_min_deg, one.a_max_deg, one.a_step_deg, one.blur_count) == (-180.0, 179.0, 1.0, 0)


def test_textures_gray_rgb_rgba_png_and_flipped_rows_agree(texture, np, tmp_path):  # noqa: F811
    w, h, red = texture
    gray = np.frombuffer(red, np.uint8).reshape(h, w)
    want = rvk.BallTable.generate(gray, grid=SMALL)
    other = np.full((h, w), 77, np.uint8)
    rgb = np.stack([gray, other, other], axis=-1)
    rgba = np.stack([gray, other, other, other], axis=-1)
    assert rvk.BallTable.generate(rgb, grid=SMALL) == want
    assert rvk.BallTable.generate(rgba, grid=SMALL) == want
    # the README's "PNG path, red channel"
    assert rvk.BallTable.generate(str(TEXTURE_PATH), grid=SMALL) == want
    assert rvk.BallTable.generate(TEXTURE_PATH, grid=SMALL).info.texture_width == w
    # rows that run backwards (negative row stride): copied, as the docstring says
    flipped = gray[::-1]
    assert flipped.strides[0] < 0
    assert rvk.BallTable.generate(flipped, grid=SMALL) == rvk.BallTable.generate(
        np.ascontiguousarray(flipped), grid=SMALL)
    png = tmp_path / "t.png"
    _png.write_png(png, rgb.tobytes(), w, h, 3)
    assert rvk.BallTable.generate(png, grid=SMALL) == want
    with pytest.raises(FileNotFoundError):
        rvk.BallTable.generate(tmp_path / "missing.png", grid=SMALL)


def test_png_reader_matches_libpng(texture):  # noqa: F811
    w, h, red = texture
    assert _png.read_png_red(TEXTURE_PATH) == (w, h, bytes(red))


def test_bhuman_pattern_file_and_bulk_constructor(tmp_path):
    pats = [0, 1, 0x12345, 2 ** 20 - 1, 0x12345]
    data = struct.pack("<I", len(pats)) + b"".join(struct.pack("<I", p)[:3] for p in pats)
    f = tmp_path / "ballPatterns.dat"
    f.write_bytes(data)
    t = rvk.BallTable.load_bhuman(f)
    assert list(t.patterns()) == [0, 1, 0x12345, 2 ** 20 - 1] and t.info.surface == "edited"
    assert rvk.BallTable.load_bhuman(data) == t == rvk.BallTable.from_patterns(pats)
    assert rvk.BallTable.load_bhuman(t.save_bhuman()) == t
    t.save_bhuman(tmp_path / "out.dat")
    assert rvk.BallTable.load_bhuman(tmp_path / "out.dat") == t
    with pytest.raises(ValueError, match="count 5 needs 19 bytes"):
        rvk.BallTable.load_bhuman(data[:-1])
    with pytest.raises(ValueError, match="more than 20 bits"):
        rvk.BallTable.load_bhuman(struct.pack("<I", 1) + b"\xff\xff\xff")
    with pytest.raises(FileNotFoundError):
        rvk.BallTable.load_bhuman(tmp_path / "nothing.dat")
    with pytest.raises(ValueError):
        rvk.BallTable.from_patterns([2 ** 20])


def test_verdict_names_read_as_verdicts(np):
    assert rvk.ball.VERDICT_NAMES[rvk.BALL_REJECT_PATTERN] == "not_in_table"
    assert rvk.ball.VERDICT_ALIASES["pattern"] == "not_in_table"
    gray = np.zeros((64, 64), np.uint8)
    gray[::2, ::2] = 255  # a checkerboard-ish texture: some threshold and contrast, no ball
    empty = rvk.BallTable()
    r = rvk.ball_check(gray, empty, 32, 32, 10)
    if r.verdict == rvk.BALL_REJECT_PATTERN:
        assert r.verdict_name == "not_in_table" and r.not_in_table and not r.accepted


def test_properties_are_consistent():
    t = rvk.BallTable.from_patterns([5])
    assert isinstance(t.bits, bytes) and len(t.bits) == 2 ** 17 and t.bits() == t.bits  # old call still works
    assert t.info.pattern_count == 1
    h = rvk.HclTable.build(bits=(4, 4, 4))
    assert h.bits == (4, 4, 4)
    assert not callable(getattr(type(t), "info")) and not callable(getattr(type(h), "bits"))


def test_hcl_file_round_trip_and_default_classes(tmp_path):
    assert rvk.HclClasses.default() == rvk.HclClasses()
    assert [c.id for c in rvk.HclClasses.default().entries()] == [1, 2, 3, 4, 5]
    t = rvk.HclTable.build(bits=(4, 5, 6))
    p = tmp_path / "t.rvkhcl"
    t.save_file(p)
    assert not os.path.exists(str(p) + ".tmp")
    assert rvk.HclTable.load_file(p) == t and rvk.HclTable.load_file(str(p)).bits == (4, 5, 6)
    with pytest.raises(FileNotFoundError):
        rvk.HclTable.load_file(tmp_path / "missing")


def test_ball_table_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        rvk.BallTable.load_file(tmp_path / "missing.rvkball")


def test_hcl_save_file_never_writes_through_a_planted_tmp(tmp_path):
    # issue 16 item 3, the Python side: a symlink planted at <path>.tmp is neither followed
    # nor removed, nothing but path is left behind, and the mode is the umask's.
    t = rvk.HclTable.build(bits=(3, 3, 3))
    victim = tmp_path / "victim"
    victim.write_bytes(b"keep me")
    p = tmp_path / "t.rvkhcl"
    os.symlink(victim, str(p) + ".tmp")
    t.save_file(p)
    assert victim.read_bytes() == b"keep me"
    assert os.path.islink(str(p) + ".tmp")
    assert sorted(os.listdir(tmp_path)) == ["t.rvkhcl", "t.rvkhcl.tmp", "victim"]
    assert rvk.HclTable.load_file(p) == t
    mask = os.umask(0)
    os.umask(mask)
    assert os.stat(p).st_mode & 0o777 == 0o666 & ~mask


def test_hcl_load_file_refuses_a_fifo_without_blocking(tmp_path):
    # issue 16 item 4, the Python side: a FIFO with no writer must not block the call
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(OSError) as e:
        rvk.HclTable.load_file(fifo)
    assert not isinstance(e.value, rvk.Error) and "not a regular file" in str(e.value)
    with pytest.raises(OSError):
        rvk.HclTable.load_file(tmp_path)  # a folder
