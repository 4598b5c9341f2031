"""python -m rvk info | demo [FRAME [WIDTH HEIGHT]] [--out DIR] [--format yuyv|uyvy] [--isa ISA]
[--repeat N]"""

import argparse
import os
import sys

import rvk
from rvk import _core, demo
from rvk.split import FORMATS


def cmd_info(args):
    print("rvk %s (ABI %d) from %s" % (rvk.version(), rvk.abi_version(), rvk.library_path()))
    print("compiled ISAs:  %s" % ", ".join(rvk.compiled_isas()))
    print("CPU ISAs:       %s" % ", ".join(rvk.supported_isas()))
    print("restriction:    %s" % rvk.get_isa())
    for kernel in _core.KERNELS:
        try:
            isa = rvk.selected_isa(kernel)
        except rvk.Error:
            continue  # a kernel this library does not have yet
        print("selected:       %-12s %s" % (kernel, isa))
    return 0


def cmd_demo(args):
    if args.isa:
        rvk.set_isa(args.isa)
    if args.frame is None:
        if args.size:
            raise SystemExit("rvk demo: WIDTH HEIGHT need a FRAME")
        width, height = demo.DEMO_WIDTH, demo.DEMO_HEIGHT
        frame = demo.render_demo_frame(width, height)
        name = "demo_%dx%d" % (width, height)
    else:
        if args.size:
            if len(args.size) != 2:
                raise SystemExit("rvk demo: give both WIDTH and HEIGHT")
            width, height = args.size
        else:
            size = demo.size_from_name(args.frame)
            if size is None:
                raise SystemExit("rvk demo: %s: no _WxH in the file name; give WIDTH HEIGHT" % args.frame)
            width, height = size
        with open(args.frame, "rb") as f:
            frame = f.read()
        if len(frame) != 2 * width * height:
            raise SystemExit("rvk demo: %s has %d bytes, a %dx%d 4:2:2 frame %d"
                             % (args.frame, len(frame), width, height, 2 * width * height))
        name = os.path.splitext(os.path.basename(args.frame))[0]
    paths, ms, shares = demo.write_demo_pngs(frame, name, args.out, width, height, args.format,
                                             repeat=args.repeat)
    for p in paths:
        print("wrote %s" % p)
    print("default parameters; classes: " + "  ".join("%s %.1f%%" % (k, 100 * v) for k, v in shares.items()))
    print("split %dx%d, all four outputs: %.3f ms (%s, best of %d)"
          % (width, height, ms, rvk.selected_isa("split"), max(1, args.repeat)))
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m rvk", description="rvk from Python")
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="version, compiled and CPU ISAs, selected paths")
    d = sub.add_parser("demo", help="write the demo PNGs of a frame (default: the built-in one)")
    d.add_argument("frame", nargs="?", help="raw 4:2:2 frame, size from a _WxH file-name suffix")
    d.add_argument("size", nargs="*", type=int, metavar="WIDTH HEIGHT", help="frame size")
    d.add_argument("--out", default="rvk-demo-out", help="output folder (default ./rvk-demo-out)")
    d.add_argument("--format", default="yuyv", choices=sorted(FORMATS))
    d.add_argument("--isa", help="restrict the library to this ISA (portable, ssse3, avx2, avx512, neon)")
    d.add_argument("--repeat", type=int, default=20, help="timing repetitions (default 20)")
    args = ap.parse_args(argv)
    try:
        return cmd_info(args) if args.command == "info" else cmd_demo(args)
    except (rvk.Error, rvk.UnavailableError, OSError, ValueError) as e:
        print("rvk %s: %s" % (args.command, e), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
