"""Per-call overhead of the Python binding, and a 640x480 split through Python vs a raw call.

    /usr/bin/python3 bindings/python/bench_overhead.py [--isa ISA] [--frame FRAME_640x480.yuyv]

Prints microseconds per call of rvk_abi_version (the ctypes floor) and of a 2x1 rvk.split, and
milliseconds per 640x480 split with outputs gray+class and all four: through rvk.split (fresh
numpy outputs, and out= reused arrays) and through the raw ctypes declaration with
preallocated planes (which is the C call plus ctypes' argument conversion). Not a test.
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rvk  # noqa: E402
from rvk._capi import lib  # noqa: E402


def per_call(fn, min_time=0.5):
    """Best of 5 runs of (wall, CPU) seconds per call, each run long enough to time. The CPU
    time of this process is the better number on a shared, loaded machine."""
    n = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        dt = time.perf_counter() - t0
        if dt > min_time / 5:
            break
        n *= 4
    best_wall = best_cpu = float("inf")
    for _ in range(5):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(n):
            fn()
        best_wall = min(best_wall, (time.perf_counter() - t0) / n)
        best_cpu = min(best_cpu, (time.process_time() - c0) / n)
    return best_wall, best_cpu


def show(label, times, unit, ref=None):
    scale = 1e6 if unit == "us" else 1e3
    line = "%-42s %9.3f %s wall %9.3f %s cpu" % (label, scale * times[0], unit, scale * times[1], unit)
    if ref:
        line += "   (x%.3f / x%.3f of the raw call)" % (times[0] / ref[0], times[1] / ref[1])
    print(line)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--isa", help="restrict to this ISA")
    ap.add_argument("--frame", help="a 640x480 YUYV file (default: a deterministic random frame)")
    args = ap.parse_args()
    import numpy as np
    if args.isa:
        rvk.set_isa(args.isa)
    print("rvk %s from %s, split ISA %s" % (rvk.version(), rvk.library_path(), rvk.selected_isa("split")))

    show("rvk_abi_version (raw ctypes)", per_call(lib.rvk_abi_version), "us")
    tiny = np.array([[16, 128, 200, 128]], np.uint8)
    show("rvk.split 2x1 numpy, gray+class", per_call(lambda: rvk.split(tiny)), "us")
    tiny_b = tiny.tobytes()
    show("rvk.split 2x1 bytes, gray+class", per_call(lambda: rvk.split(tiny_b, width=2, height=1)), "us")
    outs = {"gray": np.empty((1, 2), np.uint8), "class": np.empty((1, 2), np.uint8)}
    show("rvk.split 2x1 numpy, out= gray+class", per_call(lambda: rvk.split(tiny, out=outs)), "us")

    w, h = 640, 480
    if args.frame:
        frame = np.fromfile(args.frame, np.uint8).reshape(h, 2 * w)
    else:
        frame = np.random.default_rng(1).integers(0, 256, (h, 2 * w), dtype=np.uint8)
    planes = [np.empty((h, w), np.uint8) for _ in range(4)]
    ptr = frame.ctypes.data
    p = [a.ctypes.data for a in planes]
    for label, names in (("gray+class", ("gray", "class")), ("all four", ("gray", "class", "saturation", "hue"))):
        four = len(names) == 4

        def raw():
            lib.rvk_yuv422_split(ptr, 2 * w, w, h, 1, None, p[0], w, p[1], w,
                                 p[2] if four else None, w, p[3] if four else None, w)
        out = dict(zip(names, planes))
        t_raw = per_call(raw)
        show("640x480 %s, raw ctypes call" % label, t_raw, "ms")
        show("640x480 %s, rvk.split" % label, per_call(lambda: rvk.split(frame, outputs=names)), "ms", t_raw)
        show("640x480 %s, rvk.split out=" % label, per_call(lambda: rvk.split(frame, out=out)), "ms", t_raw)


if __name__ == "__main__":
    main()
