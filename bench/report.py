#!/usr/bin/python3
"""Markdown tables from rvk Google Benchmark runs (stdlib only).

Usage:
    rvk_split_bench --benchmark_out=split.json --benchmark_out_format=json
    /usr/bin/python3 bench/report.py split.json [cns.json ...] [--real-time]

Naming scheme of every rvk benchmark (bench/support/bench_util.h), one frame per iteration:

    <family>/<mode>/<isa>/<W>x<H>   an rvk kernel: family split, cns, hcl, otsu, ball, ...;
                                    mode names the output set or variant (gray, gray_class,
                                    all, ...); isa is portable, ssse3, avx2 or neon
    memcpy/<W>x<H>                  memcpy of the kernel's input bytes: the baseline
    <peer>_<function>/<W>x<H>       a peer doing the same job (libyuv_YUY2ToY,
                                    opencv_YUV2GRAY_YUY2, ...)

A name is split at its last <W>x<H> component; Google Benchmark's own suffixes after it
(min_time:..., real_time, ...) are dropped. A name whose component before the size is an ISA
is an rvk kernel row, `memcpy` is the baseline, anything else is a peer.

For each input file (one benchmark binary = one run) this prints its context (CPU, compiler
and flags, ISAs, frame source) and a table: one row per kernel/mode/isa and per peer, for each
size the time per frame and its ratio to memcpy of the same bytes at that size FROM THE SAME
RUN. Times are CPU time by default (the benchmarks are single-threaded, and CPU time is the
steadier measure on a shared machine); --real-time uses wall-clock time. With
--benchmark_repetitions the median is used (Google Benchmark's median aggregate if present,
else the median of the repetitions).
"""

import argparse
import json
import os
import re
import statistics
import sys

ISAS = ("portable", "ssse3", "avx2", "neon")
SIZE_RE = re.compile(r"^(\d+)x(\d+)$")
GB_SUFFIX_RE = re.compile(r"^(min_time|min_warmup_time|real_time|manual_time|repeats|iterations|process_time)(:|$)")
TO_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def split_name(name):
    """'split/gray/avx2/640x480/min_time:0.200' -> ('split/gray/avx2', '640x480') or None."""
    parts = name.split("/")
    idx = [i for i, p in enumerate(parts) if SIZE_RE.match(p)]
    if not idx:
        return None
    i = idx[-1]
    extra = [p for p in parts[i + 1:] if not GB_SUFFIX_RE.match(p)]
    return "/".join(parts[:i] + extra), parts[i]


def kind_of(base):
    parts = base.split("/")
    if base in ("memcpy", "memcpy_out"):  # memcpy of the input (or, for CNS, the output) bytes
        return "baseline"
    if len(parts) >= 2 and parts[-1] in ISAS:
        return "rvk"
    return "peer"


def load(path, use_real_time):
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    context = data.get("context", {})
    field = "real_time" if use_real_time else "cpu_time"
    samples = {}   # (base, size) -> list of µs
    medians = {}   # (base, size) -> µs from a median aggregate
    errors = {}    # (base, size) -> message
    order = []     # bases in order of first appearance
    sizes = []
    unsized = []   # (name, µs, items per second) of benchmarks without a frame size
    for b in data.get("benchmarks", []):
        parsed = split_name(b.get("run_name") or b["name"])
        if parsed is None:
            if b.get("run_type") != "aggregate" and not b.get("error_occurred"):
                name = "/".join(p for p in (b.get("run_name") or b["name"]).split("/") if not GB_SUFFIX_RE.match(p))
                us = b["real_time" if use_real_time else "cpu_time"] * TO_US.get(b.get("time_unit", "ns"), 1e-3)
                unsized.append((name, us, b.get("items_per_second")))
            continue
        base, size = parsed
        key = (base, size)
        if base not in order:
            order.append(base)
        if size not in sizes:
            sizes.append(size)
        if b.get("error_occurred"):
            errors[key] = b.get("error_message", "error")
            continue
        us = b[field] * TO_US.get(b.get("time_unit", "ns"), 1e-3)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[key] = us
        else:
            samples.setdefault(key, []).append(us)
    times = {k: statistics.median(v) for k, v in samples.items()}
    times.update(medians)
    sizes.sort(key=lambda s: tuple(int(x) for x in SIZE_RE.match(s).groups()))
    return context, order, sizes, times, errors, unsized


def unsized_table(rows):
    """Benchmarks without a frame size (table generation, lookups, ball checks): time per
    iteration and items per second where the benchmark counts items."""
    out = ["| benchmark | µs per iteration | items/s |", "|---|---:|---:|"]
    for name, us, ips in rows:
        out.append("| `%s` | %s | %s |" % (name, fmt_time(us), "%.3g" % ips if ips else ""))
    return "\n".join(out)


def ordered_rows(order):
    """rvk rows grouped by family/mode in order of appearance, ISAs in rank order; then memcpy;
    then peers."""
    rvk = [b for b in order if kind_of(b) == "rvk"]
    groups = []
    for b in rvk:
        g = b.rsplit("/", 1)[0]
        if g not in groups:
            groups.append(g)
    rows = []
    for g in groups:
        rows += sorted((b for b in rvk if b.rsplit("/", 1)[0] == g), key=lambda b: ISAS.index(b.rsplit("/", 1)[1]))
    rows += [b for b in order if kind_of(b) == "baseline"]
    rows += [b for b in order if kind_of(b) == "peer"]
    return rows


def fmt_time(us):
    if us >= 1000:
        return "%.0f" % us
    if us >= 100:
        return "%.1f" % us
    return "%.2f" % us


def fmt_ratio(r):
    if r >= 100:
        return "%.0f" % r
    if r >= 10:
        return "%.1f" % r
    return "%.2f" % r


def header(path, context, use_real_time):
    c = context
    name = os.path.basename(c.get("executable", path))
    cpu = c.get("cpu_model", "unknown CPU")
    ncpu = c.get("num_cpus")
    mhz = c.get("mhz_per_cpu")
    lines = ["### %s (%s)" % (name, os.path.basename(path)), ""]
    machine = cpu + (" (%s CPUs%s)" % (ncpu, ", %s MHz" % mhz if mhz else "") if ncpu else "")
    lines.append("CPU: %s; rvk %s; ISAs supported: %s; kernel paths: %s; compiler: %s; flags: `%s`; "
                 "library ISA flags: `%s`; date %s; load avg %s; times: %s per frame, µs."
                 % (machine, c.get("rvk_version", "?"), c.get("rvk_isas_supported", "?"),
                    ", ".join("%s %s" % (k[4:-6], v) for k, v in sorted(c.items())
                              if k.startswith("rvk_") and k.endswith("_paths")) or "?",
                    c.get("compiler", "?"), c.get("cxx_flags", "?").strip(), c.get("rvk_isa_flags", "?"),
                    c.get("date", "?"), ",".join("%.2f" % x for x in c.get("load_avg", [])) or "?",
                    "wall-clock time" if use_real_time else "CPU time"))
    lines.append("")
    frames = c.get("frames") or "; ".join("%s: %s" % (k[len("frame_"):], v) for k, v in sorted(c.items())
                                          if k.startswith("frame_"))
    lines.append("Frames: %s." % (frames or "see each benchmark's label"))
    for k in ("peer_gray_equals_rvk", "opencv", "peers", "WARNING", "rvk_isa_env"):
        if k in c and not (k == "rvk_isa_env" and c[k] == "(unset)"):
            lines.append("%s: %s." % (k, c[k]))
    return "\n".join(lines)


def table(order, sizes, times, errors):
    cols = ["benchmark"]
    for s in sizes:
        cols += ["%s µs" % s, "×memcpy"]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" + "---:|" * (2 * len(sizes))]
    for base in ordered_rows(order):
        cells = ["`%s`" % base]
        for s in sizes:
            t = times.get((base, s))
            m = times.get(("memcpy", s)) or times.get(("memcpy_out", s))
            if (base, s) in errors:
                cells += ["(%s)" % errors[(base, s)], ""]
            elif t is None:
                cells += ["", ""]
            else:
                cells += [fmt_time(t), fmt_ratio(t / m) if m else "?"]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def main(argv):
    ap = argparse.ArgumentParser(description="Markdown tables from rvk Google Benchmark JSON files.")
    ap.add_argument("files", nargs="+", help="Google Benchmark JSON output (--benchmark_out_format=json)")
    ap.add_argument("--real-time", action="store_true", help="use wall-clock instead of CPU time")
    args = ap.parse_args(argv)
    parts = []
    for path in args.files:
        try:
            context, order, sizes, times, errors, unsized = load(path, args.real_time)
        except (OSError, ValueError, KeyError) as e:
            print("report.py: %s: %s" % (path, e), file=sys.stderr)
            return 1
        text = header(path, context, args.real_time)
        if order:
            text += "\n\n" + table(order, sizes, times, errors)
        if unsized:
            text += "\n\n" + unsized_table(unsized)
        parts.append(text)
    print("\n\n".join(parts))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
