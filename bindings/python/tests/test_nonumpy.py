"""Without numpy (blocked in a subprocess): bytes-like frames work and give bytearrays."""

import os
import subprocess
import sys

from conftest import PY_DIR

SCRIPT = r"""
import sys
sys.modules["numpy"] = None  # any "import numpy" now fails
import rvk, rvk._arrays
assert rvk._arrays.np is None
sys.path.insert(0, sys.argv[1])
from conftest import random_frame, ref_split
w, h = 10, 3
frame = random_frame(w, h, 4)
got = rvk.split(frame, outputs=("gray", "class", "saturation", "hue"), width=w, height=h)
assert all(type(v) is bytearray and len(v) == w * h for v in got.values())
assert {k: bytes(v) for k, v in got.items()} == ref_split(frame, w, h)
out = bytearray(w * h)
assert rvk.split(memoryview(frame), out={"hue": out}, width=w, height=h)["hue"] is out
try:
    rvk.split(frame)
except TypeError as e:
    assert "width= and height=" in str(e)
else:
    raise AssertionError("no TypeError")
try:
    rvk.split(frame, width=3, height=10)
except rvk.Error as e:
    assert e.name == "RVK_ERR_ODD_WIDTH"
else:
    raise AssertionError("no rvk.Error")
print("ok")
"""


def test_without_numpy():
    env = dict(os.environ, PYTHONPATH=str(PY_DIR))
    r = subprocess.run([sys.executable, "-c", SCRIPT, os.path.dirname(__file__)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
