#!/usr/bin/env python3
"""Renders the docstrings of the rvk Python package into docs/python-API.md (standard library
only; imports the package, so librvk must be loadable: RVK_LIBRARY or a built build/kernels).

    scripts/gen_python_docs.py                   # rewrite docs/python-API.md
    scripts/gen_python_docs.py --output O [--expect docs/python-API.md]

What is documented: the package docstring, then every name of rvk.__all__ in that order:
functions (signature + docstring), classes (signature, docstring, then their public methods,
class methods and properties, each with its docstring), in the order of the source. Constants
(rvk.CLASS_FIELD, ...) are those of rvk.h without the RVK_ prefix and are listed in one table.
With --expect FILE the output must equal FILE (exit 1 and a diff otherwise): the ctest test
python_api_docs_current uses that so docs/python-API.md cannot drift from the docstrings.
"""

import argparse
import difflib
import inspect
import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _doc(obj):
    d = inspect.getdoc(obj)
    return d.strip() if d else ""


def _sig(name, obj):
    try:
        return "%s%s" % (name, inspect.signature(obj))
    except (TypeError, ValueError):
        return name + "(...)"


def _block(text):
    return "```text\n%s\n```\n" % text if text else "(no docstring)\n"


def _members(cls):
    """(kind, name, object) of the public members defined by cls itself, in source order."""
    out = []
    for name, raw in cls.__dict__.items():
        if name.startswith("_") and name != "__init__":
            continue
        if name == "__init__":
            continue
        if isinstance(raw, property):
            out.append(("property", name, raw))
        elif isinstance(raw, classmethod):
            out.append(("classmethod", name, getattr(cls, name)))  # bound: no cls in the signature
        elif isinstance(raw, staticmethod):
            out.append(("staticmethod", name, raw.__func__))
        elif inspect.isfunction(raw):
            out.append(("method", name, raw))
    return out


def render(rvk):
    lines = ["# rvk Python API", "",
             "Generated from the package's docstrings by `scripts/gen_python_docs.py` (ctest",
             "`python_api_docs_current` fails while it is out of date). The C ABI it wraps is",
             "[`API.md`](API.md).", "", _block(_doc(rvk))]
    consts = []
    for name in rvk.__all__:
        obj = getattr(rvk, name)
        if inspect.isclass(obj):
            lines += ["## class rvk.%s" % name, "", "`%s`" % _sig(name, obj), "", _block(_doc(obj))]
            for kind, mname, m in _members(obj):
                if kind == "property":
                    title = "`%s.%s` (property)" % (name, mname)
                    doc = _doc(m.fget) if m.fget else ""
                else:
                    prefix = "%s." % name
                    title = "`%s%s`%s" % (prefix, _sig(mname, m), " (classmethod)" if kind == "classmethod" else "")
                    doc = _doc(m)
                lines += ["### " + title, "", _block(doc)]
        elif callable(obj):
            lines += ["## rvk.%s" % _sig(name, obj), "", _block(_doc(obj))]
        else:
            consts.append(name)
    lines += ["## Constants", "",
              "Every `#define RVK_*` integer of rvk.h, without its `RVK_` prefix:", "",
              "| name | value |", "|---|---:|"]
    lines += ["| `rvk.%s` | %d |" % (k[len("RVK_"):], v) for k, v in sorted(rvk._capi.constants().items())]
    return "\n".join(lines).rstrip() + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--output", default=str(REPO / "docs" / "python-API.md"))
    ap.add_argument("--expect", help="fail (exit 1, with a diff) unless the output equals this file")
    args = ap.parse_args()
    sys.path.insert(0, str(REPO / "bindings" / "python"))
    if not os.environ.get("RVK_LIBRARY") and (REPO / "build" / "kernels").is_dir():
        os.environ["RVK_LIBRARY"] = str(REPO / "build" / "kernels")
    import rvk
    text = render(rvk)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    if args.expect:
        expected = Path(args.expect).read_text(encoding="utf-8") if Path(args.expect).is_file() else ""
        if expected != text:
            sys.stderr.writelines(difflib.unified_diff(expected.splitlines(True), text.splitlines(True),
                                                       args.expect, str(out), n=2))
            print("%s is out of date: run scripts/gen_python_docs.py and commit it" % args.expect,
                  file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
