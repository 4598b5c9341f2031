#!/usr/bin/env python3
"""Renders the comments of include/rvk/rvk.h into docs/API.md (Python standard library only).

    scripts/gen_api_docs.py                      # rewrite docs/API.md from include/rvk/rvk.h
    scripts/gen_api_docs.py --header H --output O [--expect docs/API.md]

The header is read in source order:
  * its first comment (the conventions) opens the document;
  * a banner comment (a line of '=' signs, the title, a line of '=' signs, optionally more
    text) starts a section (## title; the text after the banner is its introduction);
    a comment whose first line is "---- Title ----" starts a subsection (###);
  * a comment directly above a declaration (no blank line between) documents it: an
    RVK_API function (its signature and the comment), a typedef struct (the declaration
    verbatim, fields with their comments), another typedef, or a group of #define RVK_*
    lines (a table of name, value and trailing comment);
  * consecutive RVK_API declarations without a comment or blank line between share the
    comment above the first;
  * any other comment is prose of its section; "(... goes here.)" placeholders are dropped.
Comments are reproduced as preformatted text: their formulas and columns are aligned by hand.

The header's "Output buffers:" table (in "One frame, step by step") must name every writable
pointer parameter of every RVK_API function (library handles and callback user data aside),
so that the size of every buffer the library writes is documented; a missing one is reported
like a missing doc comment.

Every RVK_API function needs a doc comment. The one exception is a section's main function
documented by the section's introduction (the style of the split section): a function without
its own comment is accepted when its section has an introduction and it is the only such
function there. Anything else is reported on stderr and the exit status is 1 (the output is
written anyway). With --expect FILE, the output must also equal FILE (exit 1 and a diff
otherwise): the ctest test api_docs_current uses that so docs/API.md cannot drift.
"""

import argparse
import difflib
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

BANNER_RULE = re.compile(r"^\s*={8,}\s*$")
SUBSECTION = re.compile(r"^-{3,}\s+(.*?)\s+-{3,}\s*$")
PLACEHOLDER = re.compile(r"^\(.*\b(go|goes) (here|below)\.\)$", re.S)
DEFINE = re.compile(r"^#\s*define\s+(RVK_[A-Z0-9_]+)\s+(.*?)\s*(?:/\*(.*?)\*/)?\s*$")
FUNC_NAME = re.compile(r"\b(rvk_\w+)\s*\(")
TYPEDEF_NAME = re.compile(r"\}\s*(\w+)\s*;\s*$|\(\s*\*\s*(\w+)\s*\)|(\w+)\s*;\s*$")


# ---- reading the header into elements --------------------------------------------------------


def comment_text(raw):
    """The text of a /* */ or // comment: delimiters and the leading ' * ' of each line removed,
    indentation beyond that kept, surrounding blank lines dropped."""
    if raw.lstrip().startswith("//"):
        lines = [re.sub(r"^\s*//\s?", "", l) for l in raw.splitlines()]
    else:
        body = raw.strip()[2:-2]
        lines = body.split("\n")
        out = []
        for i, l in enumerate(lines):
            if i == 0:
                out.append(l[1:] if l.startswith(" ") else l)
                continue
            m = re.match(r"^\s*\*(?: ?)(.*)$", l)
            out.append(m.group(1) if m else l.strip())
        lines = out
    lines = [l.rstrip() for l in lines]
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    return "\n".join(lines)


def elements(text):
    """[(kind, payload, line)] in source order. kinds: blank, comment (raw text), define
    (name, value, comment), pre (other preprocessor line), decl (raw text)."""
    lines = text.split("\n")
    out, i, n = [], 0, len(lines)
    while i < n:
        line, start = lines[i], i + 1
        s = line.strip()
        if not s:
            out.append(("blank", None, start))
            i += 1
        elif s.startswith("/*"):
            buf = [line]
            while "*/" not in buf[-1] and i + 1 < n:
                i += 1
                buf.append(lines[i])
            out.append(("comment", "\n".join(buf), start))
            i += 1
        elif s.startswith("//"):
            buf = [line]
            while i + 1 < n and lines[i + 1].strip().startswith("//"):
                i += 1
                buf.append(lines[i])
            out.append(("comment", "\n".join(buf), start))
            i += 1
        elif s.startswith("#"):
            buf = [line]
            while buf[-1].rstrip().endswith("\\") and i + 1 < n:
                i += 1
                buf.append(lines[i])
            joined = " ".join(b.rstrip("\\").strip() for b in buf)
            m = DEFINE.match(joined)
            if m and not m.group(1).endswith("_H") and "(" not in m.group(1):
                out.append(("define", (m.group(1), m.group(2), (m.group(3) or "").strip()), start))
            else:
                out.append(("pre", joined, start))
            i += 1
        elif re.match(r'^extern\s+"C"', s) or re.match(r"^\}\s*(/\*.*\*/)?$", s):
            out.append(("pre", s, start))  # the extern "C" braces
            i += 1
        else:
            # A declaration: up to the ';' that ends it at brace and parenthesis depth 0.
            buf, depth, ended, in_comment = [], 0, False, False
            while not ended and i < n:
                buf.append(lines[i])
                code = lines[i]
                if in_comment:  # inside a comment that began on an earlier line
                    code, in_comment = (code.split("*/", 1)[1], False) if "*/" in code else ("", True)
                code = re.sub(r"/\*.*?\*/|//.*$", "", code)
                if "/*" in code:
                    code, in_comment = code.split("/*", 1)[0], True
                for ch in code:
                    if ch in "{(":
                        depth += 1
                    elif ch in "})":
                        depth -= 1
                    elif ch == ";" and depth <= 0:
                        ended = True
                i += 1
            out.append(("decl", "\n".join(buf), start))
    return out


# ---- building the document model -----------------------------------------------------------


class Section:
    def __init__(self, title, intro, level):
        self.title, self.intro, self.level, self.items = title, intro, level, []


def classify_decl(raw):
    code = re.sub(r"/\*.*?\*/|//[^\n]*", " ", raw, flags=re.S)
    flat = " ".join(code.split())
    if flat.startswith("RVK_API"):
        m = FUNC_NAME.search(flat)
        return ("function", m.group(1) if m else flat)
    if flat.startswith("typedef struct") or flat.startswith("typedef union") or flat.startswith("struct"):
        m = re.search(r"\}\s*(\w+)\s*;\s*$", flat) or re.search(r"(\w+)\s*;\s*$", flat)  # or opaque
        return ("struct", m.group(1) if m else flat)
    if flat.startswith("typedef"):
        m = re.search(r"\(\s*\*\s*(\w+)\s*\)", flat) or re.search(r"(\w+)\s*;\s*$", flat)
        return ("typedef", m.group(1) if m else flat)
    return (None, None)


def signature(raw):
    """The declaration as the header writes it (its line breaks and alignment)."""
    lines = [l.rstrip() for l in raw.split("\n")]
    indent = min(len(l) - len(l.lstrip()) for l in lines if l.strip())
    return "\n".join(l[indent:] for l in lines)


def dedent_decl(raw):
    lines = raw.split("\n")
    return "\n".join(l.rstrip() for l in lines)


def build(text):
    """(conventions text, [Section], [warnings])."""
    els = elements(text)
    sections, warnings = [], []
    conventions = None
    current = None
    pending = None  # a comment that may document the next element: (text, line)
    last_func_group = None  # the function item a following RVK_API line may join
    define_group = None
    started = False  # past the first banner (before it: include guard, RVK_API macro ...)

    def flush_pending():
        nonlocal pending
        if pending is not None and current is not None:
            if not PLACEHOLDER.match(pending[0].strip()):
                current.items.append({"kind": "prose", "doc": pending[0]})
        pending = None

    for kind, payload, line in els:
        if kind == "blank":
            flush_pending()
            last_func_group = define_group = None
            continue
        if kind == "comment":
            raw_lines = payload.strip().split("\n")
            rules = [j for j, l in enumerate(raw_lines) if BANNER_RULE.match(l.strip().lstrip("/*").rstrip("*/"))]
            if len(rules) >= 2 and rules[1] > rules[0] + 1:
                flush_pending()
                title = " ".join(re.sub(r"^\s*\*?\s?", "", l) for l in raw_lines[rules[0] + 1:rules[1]]).strip()
                title = " ".join(title.split())
                intro = comment_text("/*\n" + "\n".join(raw_lines[rules[1] + 1:]).rstrip().rstrip("/").rstrip("*")
                                     + "*/") if rules[1] + 1 < len(raw_lines) else ""
                current = Section(title, intro.strip("\n"), 2)
                sections.append(current)
                started = True
                last_func_group = define_group = None
                continue
            body = comment_text(payload)
            if conventions is None and not started:
                conventions = body
                continue
            if not started:
                continue
            first, _, rest = body.partition("\n")
            m = SUBSECTION.match(first.strip())
            if m:
                flush_pending()
                current = Section(m.group(1), rest.strip("\n"), 3)
                sections.append(current)
                last_func_group = define_group = None
                continue
            flush_pending()
            pending = (body, line)
            last_func_group = define_group = None
            continue
        if not started or current is None:
            continue
        if kind == "pre":
            flush_pending()
            continue
        if kind == "define":
            name, value, trailing = payload
            if define_group is None:
                define_group = {"kind": "defines", "doc": pending[0] if pending else "", "rows": []}
                pending = None
                current.items.append(define_group)
            define_group["rows"].append((name, value, " ".join(trailing.split())))
            last_func_group = None
            continue
        # decl
        what, name = classify_decl(payload)
        define_group = None
        if what is None:
            flush_pending()
            continue
        doc = pending[0] if pending else ""
        pending = None
        if what == "function":
            if not doc and last_func_group is not None:
                last_func_group["decls"].append((name, signature(payload), line))
                continue
            item = {"kind": "function", "doc": doc, "decls": [(name, signature(payload), line)],
                    "section": current}
            current.items.append(item)
            last_func_group = item
            continue
        last_func_group = None
        current.items.append({"kind": what, "name": name, "doc": doc, "code": dedent_decl(payload)})
    flush_pending()

    # Undocumented functions (the section-introduction exception, see the module docstring).
    for sec in sections:
        bare = [it for it in sec.items if it["kind"] == "function" and not it["doc"]]
        if len(bare) == 1 and sec.intro.strip():
            bare[0]["by_intro"] = True
            continue
        for it in bare:
            name, _, line = it["decls"][0]
            warnings.append("line %d: %s has no doc comment (a comment directly above it)" % (line, name))
    return conventions or "", sections, warnings


# ---- rendering -----------------------------------------------------------------------------


def anchor(title, used):
    a = re.sub(r"[^\w\- ]", "", title.lower(), flags=re.U).strip().replace(" ", "-")
    base, k = a, 1
    while a in used:
        a = "%s-%d" % (base, k)
        k += 1
    used.add(a)
    return a


def pre(text, lang="text"):
    fence = "```"
    while fence in text:
        fence += "`"
    return "%s%s\n%s\n%s\n" % (fence, lang, text, fence)


def md_cell(text):
    return text.replace("|", "\\|") if text else ""


def render(conventions, sections, header_rel):
    out = ["# rvk C API reference", "",
           "Generated from `%s` by `scripts/gen_api_docs.py`: do not edit by hand, edit the "
           "header's comments and run the script." % header_rel, ""]
    used, toc = set(), []
    anchors = {}
    for sec in sections:
        anchors[id(sec)] = anchor(sec.title, used)
        funcs = [d[0] for it in sec.items if it["kind"] == "function" for d in it["decls"]]
        link = "[%s](#%s)" % (sec.title, anchors[id(sec)])
        indent = "  " if sec.level == 3 else ""
        toc.append("%s* %s%s" % (indent, link, (": " + ", ".join("`%s`" % f for f in funcs)) if funcs else ""))
    out += ["## Contents", ""] + toc + [""]
    if conventions:
        out += ["## Conventions", "", pre(conventions)]
    for sec in sections:
        out.append("%s %s" % ("#" * sec.level, sec.title))
        out.append("")
        if sec.intro.strip():
            out.append(pre(sec.intro))
        sub = "#" * (sec.level + 1)
        if sec.level == 2:
            sub = "####"
        if not sec.items and not sec.intro.strip():
            out += ["(Nothing declared yet.)", ""]
        for it in sec.items:
            k = it["kind"]
            if k == "prose":
                out.append(pre(it["doc"]))
            elif k == "defines":
                if it["doc"]:
                    out.append(pre(it["doc"]))
                out += ["| Constant | Value | Meaning |", "|---|---|---|"]
                out += ["| `%s` | `%s` | %s |" % (n, md_cell(v), md_cell(c)) for n, v, c in it["rows"]]
                out.append("")
            elif k == "function":
                names = ", ".join("`%s`" % d[0] for d in it["decls"])
                out += ["%s %s" % (sub, names), ""]
                out.append(pre("\n".join(d[1] for d in it["decls"]), "c"))
                if it["doc"]:
                    out.append(pre(it["doc"]))
                elif it.get("by_intro"):
                    out += ["Documented by the introduction of [%s](#%s) above."
                            % (it["section"].title, anchors[id(it["section"])]), ""]
            else:
                label = "struct" if k == "struct" else "typedef"
                out += ["%s %s `%s`" % (sub, label, it["name"]), ""]
                if it["doc"]:
                    out.append(pre(it["doc"]))
                out.append(pre(it["code"], "c"))
    text = "\n".join(out)
    text = re.sub(r"\n{3,}", "\n\n", text).rstrip("\n") + "\n"
    return text


# ---- the output-buffer table of "One frame, step by step" against the declarations --------

OUTPUT_TABLE_START = "Output buffers:"
HANDLE_TYPES = ("rvk_ball_table*",)  # library-owned objects, not buffers
CALLBACK_DATA = ("user",)


def writable_pointer_params(text):
    """{function: [parameter names]} of the writable pointer (or array) parameters of every
    RVK_API function, library handles and callback user data left out."""
    code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    out = {}
    for m in re.finditer(r"RVK_API\s+[^;{]*?\b(rvk_\w+)\s*\(([^)]*)\)\s*;", code, re.S):
        names = []
        for p in (x.strip() for x in m.group(2).split(",")):
            if ("*" not in p and "[" not in p) or p.startswith("const "):
                continue
            name = re.findall(r"(\w+)\s*(?:\[\d*\])?$", p)[0]
            ptype = re.sub(r"\s+", "", p[:p.rfind(name)])
            if ptype in HANDLE_TYPES or name in CALLBACK_DATA:
                continue
            names.append(name)
        if names:
            out[m.group(1)] = names
    return out


def check_output_table(text):
    """Warnings for writable pointer parameters that the "Output buffers" table of the header
    does not name (each table entry: the function names, then "param, param: size", continued
    on indented lines)."""
    start = text.find(OUTPUT_TABLE_START)
    if start < 0:
        return ["no \"%s\" table in the header" % OUTPUT_TABLE_START]
    table = text[start:text.find("*/", start)]
    rows, current = [], None
    for line in table.split("\n")[1:]:
        body = re.sub(r"^\s*\*", "", line)
        if re.match(r"^ {1,4}rvk_", body) and (current is None or ":" in " ".join(current)):
            current = [body]  # a row starts with its function names (one or more lines)
            rows.append(current)
        elif current is not None and body.strip():
            current.append(body)
    listed = {}
    for row in rows:
        joined = " ".join(row)
        fns = re.findall(r"\brvk_\w+\b(?=[,\s])", joined.split(":")[0])
        words = set(re.findall(r"\b\w+\b", joined))
        for f in fns:
            listed.setdefault(f, set()).update(words)
    warnings = []
    for fn, params in writable_pointer_params(text).items():
        missing = [p for p in params if p not in listed.get(fn, ())]
        if missing:
            warnings.append("the Output buffers table does not give the size of %s of %s"
                            % (", ".join(missing), fn))
    return warnings


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--header", default=str(REPO / "include" / "rvk" / "rvk.h"))
    ap.add_argument("--output", default=str(REPO / "docs" / "API.md"))
    ap.add_argument("--expect", help="fail (exit 1, with a diff) unless the output equals this file")
    args = ap.parse_args(argv)
    header = Path(args.header)
    try:
        header_rel = header.resolve().relative_to(REPO).as_posix()
    except ValueError:
        header_rel = "include/rvk/rvk.h"
    header_text = header.read_text(encoding="utf-8")
    conventions, sections, warnings = build(header_text)
    warnings += check_output_table(header_text)
    text = render(conventions, sections, header_rel)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    status = 0
    for w in warnings:
        print("gen_api_docs: warning: %s: %s" % (header, w), file=sys.stderr)
        status = 1
    if args.expect:
        expected = Path(args.expect).read_text(encoding="utf-8") if Path(args.expect).is_file() else ""
        if expected != text:
            sys.stderr.writelines(difflib.unified_diff(expected.splitlines(True), text.splitlines(True),
                                                       args.expect, str(out), n=2))
            print("gen_api_docs: %s is out of date: run scripts/gen_api_docs.py and commit it"
                  % args.expect, file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
