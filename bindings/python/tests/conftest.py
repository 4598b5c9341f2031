"""Shared fixtures of the rvk Python tests.

Environment: RVK_LIBRARY (the librvk to test; ctest sets it), RVK_SHARED_DIR (the shared data,
default <repo>/../shared), RVK_GOLDEN_DIR (folder of split.sha256, default <repo>/tests/golden).
"""

import math
import os
import random
import sys
from pathlib import Path

import pytest

PY_DIR = Path(__file__).resolve().parents[1]
REPO = PY_DIR.parents[1]
if str(PY_DIR) not in sys.path:  # runnable without PYTHONPATH too
    sys.path.insert(0, str(PY_DIR))

import rvk  # noqa: E402

HEADER = REPO / "include" / "rvk" / "rvk.h"


def shared_real_dir():
    """<shared>/data/real, or None."""
    d = Path(os.environ.get("RVK_SHARED_DIR") or REPO.parent / "shared") / "data" / "real"
    return d if d.is_dir() else None


def real_frames():
    """[(name, width, height, path)] of every *.yuyv of the shared data, sorted by name."""
    d = shared_real_dir()
    if d is None:
        return []
    out = []
    for p in sorted(d.glob("*.yuyv")):
        size = rvk.demo.size_from_name(p.name)
        if size and p.stat().st_size == 2 * size[0] * size[1]:
            out.append((p.name, size[0], size[1], p))
    return out


def random_frame(width, height, seed):
    return random.Random(seed).randbytes(2 * width * height)


# ---- an independent restatement of SPEC §1 (exact integers, double-precision atan2) ---------


def ref_pixel(Y, U, V, p):
    u, v = U - 128, V - 128
    r = u * u + v * v
    sat = 0 if Y == 0 else min(255, (math.isqrt(524288 * r) // Y + 1) // 2)
    hue = 0 if u == 0 and v == 0 else round(math.atan2(v, u) * 128 / math.pi) % 256
    if sat >= p["max_non_color_saturation"]:
        lo, hi = p["field_hue_min"], p["field_hue_max"]
        field = lo <= hue <= hi if lo <= hi else (hue >= lo or hue <= hi)
        cls = rvk.CLASS_FIELD if field else rvk.CLASS_NONE
    else:
        cls = rvk.CLASS_WHITE if Y >= p["black_white_delimiter"] else rvk.CLASS_BLACK
    return Y, cls, sat, hue


DEFAULTS = dict(max_non_color_saturation=40, black_white_delimiter=110, field_hue_min=140,
                field_hue_max=215)  # SPEC §1


def ref_split(frame, width, height, stride=None, fmt="yuyv", params=None):
    """{name: bytes} of the four W*H planes, computed in pure Python."""
    p = dict(DEFAULTS, **(params or {}))
    stride = stride or 2 * width
    planes = {k: bytearray(width * height) for k in ("gray", "class", "saturation", "hue")}
    for y in range(height):
        row = frame[y * stride:y * stride + 2 * width]
        for x in range(width):
            q = row[4 * (x // 2):4 * (x // 2) + 4]
            Y, U, V = (q[2 * (x & 1)], q[1], q[3]) if fmt == "yuyv" else (q[1 + 2 * (x & 1)], q[0], q[2])
            for k, val in zip(("gray", "class", "saturation", "hue"), ref_pixel(Y, U, V, p)):
                planes[k][y * width + x] = val
    return {k: bytes(v) for k, v in planes.items()}


def plane_bytes(p):
    try:
        import numpy as np
    except ImportError:
        return bytes(p)
    return np.ascontiguousarray(p).tobytes() if isinstance(p, np.ndarray) else bytes(p)


@pytest.fixture(autouse=True)
def _restore_isa():
    """Every test leaves the ISA restriction as it found it."""
    before = rvk.get_isa()
    yield
    rvk.set_isa(None if before == "auto" else before)


@pytest.fixture
def np():
    return pytest.importorskip("numpy")
