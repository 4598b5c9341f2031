"""rvk/_capi.py against include/rvk/rvk.h: functions, structs and #define constants cannot drift.

The header is parsed (comments and preprocessor lines stripped, then
`RVK_API <ret> <name>(<args>);`, `typedef struct <n> {...} <n>;`, `#define RVK_X <int>`), and
each C type is mapped to the ctypes types allowed for it. Every rvk_* function of the header
must be declared in Python: a new kernel whose binding is forgotten fails here.
"""

import ctypes
import os
import re
import shutil
import subprocess

import pytest

from conftest import HEADER, REPO
from rvk import _capi

SCALARS = {"int8_t": ctypes.c_int8, "uint8_t": ctypes.c_uint8, "int16_t": ctypes.c_int16,
           "uint16_t": ctypes.c_uint16, "int32_t": ctypes.c_int32, "uint32_t": ctypes.c_uint32,
           "int64_t": ctypes.c_int64, "uint64_t": ctypes.c_uint64, "double": ctypes.c_double,
           "float": ctypes.c_float, "size_t": ctypes.c_size_t}


def _strip(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"^[ \t]*#(?:[^\n]*\\\n)*[^\n]*", " ", text, flags=re.M)
    return text


def header_text():
    return HEADER.read_text()


def parse_functions(text):
    """{name: (return type, [(arg type, arg name)])}, types as normalised C strings."""
    out = {}
    for m in re.finditer(r"RVK_API\s+([^;(]*?)\b(rvk_\w+)\s*\(([^)]*)\)\s*;", _strip(text)):
        ret, name, args = m.group(1), m.group(2), m.group(3).strip()
        params = []
        if args and args != "void":
            for a in args.split(","):
                a = " ".join(a.replace("*", " * ").split())
                array = re.search(r"\[[^]]*\]\s*$", a)  # "uint32_t hist[256]" is a pointer
                if array:
                    a = a[:array.start()]
                am = re.fullmatch(r"(.*?)\s*\b(\w+)", a)
                assert am, "cannot parse parameter %r of %s" % (a, name)
                params.append((_norm(am.group(1)) + ("*" if array else ""), am.group(2)))
        out[name] = (_norm(ret), params)
    return out


def _norm(c_type):
    """'const uint8_t *' -> 'uint8_t*' (const does not exist in ctypes)."""
    t = " ".join(c_type.replace("*", " * ").split())
    t = re.sub(r"\b(?:const|struct)\b", "", t)  # "const struct rvk_x*" is "rvk_x*"
    return re.sub(r"\s+", "", t.replace(" * ", "*").replace(" *", "*"))


def parse_structs(text):
    """{typedef name: [(C type, field name, array length or None)]}; opaque typedefs -> None."""
    src = _strip(text)
    defines = parse_defines(text)  # array lengths may be RVK_* constants
    out = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", src, flags=re.S):
        fields = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            # "int32_t h_min, h_max;": one type, then plain or array declarators.
            first, *more = [d.strip() for d in decl.split(",")]
            fm = re.fullmatch(r"(.*?)\s*\b(\w+\s*(?:\[\w+\])?)", first)
            assert fm, "cannot parse field %r of %s" % (decl, m.group(3))
            for d in [fm.group(2)] + more:
                dm = re.fullmatch(r"(\w+)\s*(?:\[(\w+)\])?", d)
                assert dm, "cannot parse field %r of %s (no * in a declarator list)" % (decl, m.group(3))
                n = dm.group(2)  # an array length: digits or an RVK_* constant
                length = None if n is None else int(n) if n.isdigit() else defines.get(n)
                assert n is None or length, "%s.%s: unknown array length %r" % (m.group(3), d, n)
                fields.append((_norm(fm.group(1)), dm.group(1), length))
        out[m.group(3)] = fields
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s+(\w+)\s*;", src):
        out.setdefault(m.group(2), None)
    return out


def parse_defines(text):
    out = {}
    for m in re.finditer(r"^\s*#define\s+(RVK_\w+)\s+\(?\s*(-?\s*\d+)\s*\)?\s*(?:/\*.*)?$", text, flags=re.M):
        out[m.group(1)] = int(m.group(2).replace(" ", ""))
    return out


def parse_callbacks(text):
    """{typedef name: (return type, [arg types])} of the function-pointer typedefs
    (`typedef int32_t (*rvk_progress_fn)(void* user, double fraction);`)."""
    out = {}
    for m in re.finditer(r"typedef\s+([^;(]*?)\(\s*\*\s*(rvk_\w+)\s*\)\s*\(([^)]*)\)\s*;", _strip(text)):
        args = [a.strip() for a in m.group(3).split(",") if a.strip() and a.strip() != "void"]
        types = []
        for a in args:
            am = re.fullmatch(r"(.*?)\s*\b(\w+)", " ".join(a.replace("*", " * ").split()))
            types.append(_norm(am.group(1)))
        out[m.group(2)] = (_norm(m.group(1)), types)
    return out


def allowed_ctypes(c_type, structs):
    """The ctypes types a C type may be declared with."""
    if c_type == "void":
        return [None]
    if c_type in getattr(_capi, "CALLBACK_TYPES", {}):  # a function-pointer typedef
        return [_capi.CALLBACK_TYPES[c_type]]
    if c_type in SCALARS:
        return [SCALARS[c_type]]
    if c_type == "char*":
        return [ctypes.c_char_p]
    if c_type == "void*":
        return [ctypes.c_void_p]
    if c_type.endswith("*"):
        base = c_type[:-1]
        if base in ("uint8_t", "int8_t", "char"):
            return [ctypes.c_void_p, ctypes.POINTER(SCALARS.get(base, ctypes.c_char))]
        if base in structs and structs[base] is None:  # opaque handle
            return [ctypes.c_void_p]
        if base in structs:
            return [ctypes.POINTER(cls) for cls in _capi.STRUCTS if cls._c_name_ == base]
        return [ctypes.c_void_p] + [ctypes.POINTER(t) for t in allowed_ctypes(base, structs)]
    if c_type in structs:
        return [cls for cls in _capi.STRUCTS if cls._c_name_ == c_type]
    raise AssertionError("rvk.h uses a type the ABI rules do not allow: %r" % c_type)


def _fmt(t):
    return "None" if t is None else getattr(t, "__name__", repr(t))


def test_header_parses():
    funcs = parse_functions(header_text())
    assert "rvk_yuv422_split" in funcs and len(funcs["rvk_yuv422_split"][1]) == 14
    assert funcs["rvk_abi_version"] == ("int32_t", [])
    assert funcs["rvk_status_string"] == ("char*", [("int32_t", "status")])
    assert parse_structs(header_text())["rvk_split_params"][0] == ("uint32_t", "struct_size", None)
    structs = parse_structs(header_text())  # a declarator list and a #define array length
    assert structs["rvk_hcl_class"][1:3] == [("int32_t", "h_min", None), ("int32_t", "h_max", None)]
    assert structs["rvk_hcl_classes"][2] == ("rvk_hcl_class", "classes", 15)


def test_every_header_function_is_declared_in_python():
    declared = {name for name, _, _ in _capi.FUNCTIONS}
    missing = sorted(set(parse_functions(header_text())) - declared)
    assert not missing, "rvk.h functions without a ctypes declaration in rvk/_capi.py: %s" % missing


def test_python_declares_no_function_the_header_lacks():
    extra = sorted({name for name, _, _ in _capi.FUNCTIONS} - set(parse_functions(header_text())))
    assert not extra, "declared in rvk/_capi.py but not in rvk.h: %s" % extra


def test_each_declaration_is_declared_once():
    names = [name for name, _, _ in _capi.FUNCTIONS]
    assert len(names) == len(set(names))


def test_declarations_match_the_header_signatures():
    text = header_text()
    funcs, structs = parse_functions(text), parse_structs(text)
    problems = []
    for name, restype, argtypes in _capi.FUNCTIONS:
        if name not in funcs:
            continue
        c_ret, c_args = funcs[name]
        if restype not in allowed_ctypes(c_ret, structs):
            problems.append("%s: restype %s, header returns %s" % (name, _fmt(restype), c_ret))
        if len(argtypes) != len(c_args):
            problems.append("%s: %d argtypes, header has %d parameters" % (name, len(argtypes), len(c_args)))
            continue
        for i, (t, (c_t, c_name)) in enumerate(zip(argtypes, c_args)):
            ok = allowed_ctypes(c_t, structs)
            if t not in ok:
                problems.append("%s: argument %d (%s %s) declared %s, expected %s"
                                % (name, i, c_t, c_name, _fmt(t), " or ".join(map(_fmt, ok))))
    assert not problems, "\n".join(problems)


def test_loaded_functions_carry_the_declarations():
    for name, restype, argtypes in _capi.FUNCTIONS:
        fn = getattr(_capi.lib, name)
        if not fn:
            continue  # not exported by this build (see test_demo for rvk_render_demo_frame)
        assert fn.restype is restype and tuple(fn.argtypes) == tuple(argtypes), name


def test_callback_typedefs_match_their_cfunctypes():
    text = header_text()
    callbacks, structs = parse_callbacks(text), parse_structs(text)
    declared = getattr(_capi, "CALLBACK_TYPES", {})
    assert sorted(callbacks) == sorted(declared)
    for name, (ret, args) in callbacks.items():
        fn = declared[name]
        assert fn._restype_ in allowed_ctypes(ret, structs), name
        assert len(fn._argtypes_) == len(args), name
        for t, c_t in zip(fn._argtypes_, args):
            assert t in allowed_ctypes(c_t, structs), (name, c_t)


def test_every_struct_is_declared_with_the_same_fields():
    structs = parse_structs(header_text())
    by_name = {cls._c_name_: cls for cls in _capi.STRUCTS}
    missing = sorted(n for n, f in structs.items() if f is not None and n not in by_name)
    assert not missing, "rvk.h structs without a ctypes Structure in rvk/_capi.py: %s" % missing
    for c_name, cls in by_name.items():
        assert c_name in structs and structs[c_name] is not None, c_name
        fields = structs[c_name]
        assert [f[0] for f in cls._fields_] == [f[1] for f in fields], c_name
        for (py_name, py_t), (c_t, c_field, n) in zip(cls._fields_, fields):
            ok = allowed_ctypes(c_t, structs)
            if n is not None:
                ok = [t * n for t in ok if t is not None]
                assert any(py_t._type_ is t._type_ and py_t._length_ == n for t in ok), (c_name, c_field)
            else:
                assert py_t in ok, "%s.%s: %s, header %s" % (c_name, c_field, _fmt(py_t), c_t)


def test_struct_sizes_and_offsets_match_a_c_compiler(tmp_path):
    """sizeof/offsetof from the system C compiler against ctypes (skipped without one)."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        pytest.skip("no C compiler to check struct layouts with")
    (tmp_path / "rvk").mkdir()
    (tmp_path / "rvk" / "rvk_version.h").write_text(  # the generated header is not needed here
        "#define RVK_VERSION_MAJOR 0\n#define RVK_VERSION_MINOR 0\n#define RVK_VERSION_PATCH 0\n"
        '#define RVK_VERSION_STRING "0.0.0"\n#define RVK_ABI_VERSION %d\n' % _capi.ABI_VERSION)
    lines = ['#include <stdio.h>', '#include <stddef.h>', '#include "rvk/rvk.h"', "int main(void) {"]
    for cls in _capi.STRUCTS:
        lines.append('printf("%s %%zu\\n", sizeof(%s));' % (cls._c_name_, cls._c_name_))
        for f, _ in cls._fields_:
            lines.append('printf("%s.%s %%zu\\n", offsetof(%s, %s));' % (cls._c_name_, f, cls._c_name_, f))
    lines.append("return 0; }")
    (tmp_path / "layout.c").write_text("\n".join(lines))
    exe = tmp_path / "layout"
    subprocess.run([cc, "-std=c99", "-I", str(REPO / "include"), "-I", str(tmp_path),
                    str(tmp_path / "layout.c"), "-o", str(exe)], check=True)
    got = dict(line.split() for line in subprocess.run([str(exe)], capture_output=True, text=True,
                                                       check=True).stdout.splitlines())
    for cls in _capi.STRUCTS:
        assert int(got[cls._c_name_]) == ctypes.sizeof(cls), cls._c_name_
        for f, _ in cls._fields_:
            assert int(got["%s.%s" % (cls._c_name_, f)]) == getattr(cls, f).offset, (cls._c_name_, f)


def test_struct_size_set_by_the_library_equals_ctypes_sizeof():
    p = _capi.SplitParams()
    assert p.struct_size == ctypes.sizeof(_capi.SplitParams) == 20


def test_every_define_matches_python():
    defines = parse_defines(header_text())
    assert defines["RVK_ERR_ODD_WIDTH"] == -4 and defines["RVK_CLASS_FIELD"] == 3
    py = _capi.constants()
    wrong = ["%s: header %d, python %s" % (k, v, py.get(k)) for k, v in defines.items() if py.get(k) != v]
    assert not wrong, "\n".join(wrong)
    extra = sorted(set(py) - set(defines))
    assert not extra, "python constants not in rvk.h: %s" % extra


def test_abi_version_matches_cmake():
    m = re.search(r"set\(RVK_ABI_VERSION\s+(\d+)\)", (REPO / "CMakeLists.txt").read_text())
    assert m and int(m.group(1)) == _capi.ABI_VERSION
