"""Version, ISA introspection, errors and library loading."""

import os
import pickle
import subprocess
import sys

import pytest

import rvk
from conftest import PY_DIR, REPO
from rvk import _capi


def test_version_and_abi():
    assert rvk.version() == (REPO / "VERSION").read_text().strip() == rvk.__version__
    assert rvk.abi_version() == rvk.ABI_VERSION == 1
    assert os.path.isfile(rvk.library_path())


def test_isa_sets():
    compiled, supported = rvk.compiled_isas(), rvk.supported_isas()
    assert "portable" in compiled and "portable" in supported
    assert set(supported) <= set(compiled) <= {"portable", "ssse3", "avx2", "avx512", "neon"}
    assert rvk.selected_isa("split") in supported
    assert rvk.selected_isa(rvk.KERNEL_SPLIT) == rvk.selected_isa("SPLIT")
    for bit, name in ((1, "portable"), (2, "ssse3"), (4, "avx2"), (8, "neon"), (16, "avx512"), (0, "auto"),
                      (3, "unknown")):
        assert rvk.isa_name(bit) == name
    for kernel in ("split", "cns", "hcl_build", "ball_fit", rvk.KERNEL_HISTOGRAM):
        paths = rvk.kernel_isas(kernel)
        assert "portable" in paths and set(paths) <= set(compiled)
        assert rvk.selected_isa(kernel) in paths
    assert rvk.kernel_isas("ball_check") == ("portable",)
    with pytest.raises(rvk.Error):
        rvk.kernel_isas(0)


def test_set_isa_and_back():
    for isa in rvk.supported_isas():
        rvk.set_isa(isa)
        assert rvk.get_isa() == isa
        sel = rvk.selected_isa("split")
        assert sel in rvk.supported_isas() and _rank(sel) <= _rank(isa)
    rvk.set_isa("portable")
    assert rvk.selected_isa("split") == "portable"
    rvk.set_isa(None)
    assert rvk.get_isa() == "auto"
    rvk.set_isa("auto")
    assert rvk.get_isa() == "auto"


def _rank(isa):
    return {"portable": 0, "ssse3": 1, "avx2": 2, "avx512": 3, "neon": 1}[isa]


def test_isa_errors():
    with pytest.raises(ValueError, match="isa: unknown ISA 'sse9'"):
        rvk.set_isa("sse9")
    unsupported = [n for n in ("ssse3", "avx2", "neon") if n not in rvk.supported_isas()]
    for name in unsupported:
        with pytest.raises(rvk.Error) as e:
            rvk.set_isa(name)
        assert e.value.name == "RVK_ERR_UNSUPPORTED_ISA" and e.value.status == -10
    with pytest.raises(rvk.Error) as e:
        rvk.set_isa(3)
    assert e.value.name == "RVK_ERR_BAD_PARAM"
    with pytest.raises(ValueError, match="isa: .* does not fit"):
        rvk.set_isa(2 ** 32 + 1)  # would be truncated to 1 by ctypes
    with pytest.raises(ValueError, match="kernel: unknown kernel 'sobel'"):
        rvk.selected_isa("sobel")
    with pytest.raises(rvk.Error) as e:
        rvk.selected_isa(99)
    assert e.value.name == "RVK_ERR_BAD_PARAM" and e.value.function == "rvk_selected_isa"


def test_error_carries_status_name_and_message():
    e = rvk.Error(rvk.ERR_ODD_WIDTH, "rvk_yuv422_split")
    assert (e.status, e.name, e.function) == (-4, "RVK_ERR_ODD_WIDTH", "rvk_yuv422_split")
    assert e.message == "width must be even"
    assert str(e) == "rvk_yuv422_split: RVK_ERR_ODD_WIDTH: width must be even"
    assert isinstance(e, Exception)
    again = pickle.loads(pickle.dumps(e))
    assert (again.status, again.name, str(again)) == (e.status, e.name, str(e))
    unknown = rvk.Error(-999)
    assert unknown.name == "RVK_STATUS_-999" and "unknown" in unknown.message
    for code, name in _capi.STATUS_NAMES.items():  # every status has its name in the C text
        assert rvk.status_string(code).startswith(name + ": ")
        assert rvk.Error(code).name == name


def test_abi_mismatch_is_refused():
    with pytest.raises(rvk.LibraryError, match="has ABI version 1, but these Python bindings were "
                                               "written for ABI version 2"):
        _capi.open_library(rvk.library_path(), "test", expected_abi=2)
    assert issubclass(rvk.LibraryError, ImportError)


def test_not_an_rvk_library_is_refused():
    libm = next((p for p in ("/lib/x86_64-linux-gnu/libm.so.6", "/lib/aarch64-linux-gnu/libm.so.6",
                              "/lib64/libm.so.6", "/usr/lib/libm.so.6") if os.path.isfile(p)), None)
    if not libm:
        pytest.skip("no libm to try")
    with pytest.raises(rvk.LibraryError, match="not an rvk library"):
        _capi.open_library(libm)


def _import_in_subprocess(env_extra):
    env = dict(os.environ, PYTHONPATH=str(PY_DIR), **env_extra)
    return subprocess.run([sys.executable, "-c", "import rvk; print(rvk.library_path())"],
                          env=env, capture_output=True, text=True)


def test_rvk_library_variable_wins_and_is_not_silently_ignored(tmp_path):
    r = _import_in_subprocess({"RVK_LIBRARY": str(tmp_path / "nothing.so")})
    assert r.returncode != 0 and "RVK_LIBRARY=" in r.stderr and "does not name" in r.stderr
    r = _import_in_subprocess({"RVK_LIBRARY": rvk.library_path()})
    assert r.returncode == 0 and r.stdout.strip() == rvk.library_path()
    r = _import_in_subprocess({"RVK_LIBRARY": os.path.dirname(rvk.library_path())})
    assert r.returncode == 0 and os.path.dirname(r.stdout.strip()) == os.path.dirname(rvk.library_path())
    (tmp_path / "librvk.so.1").write_bytes(b"not a library")
    r = _import_in_subprocess({"RVK_LIBRARY": str(tmp_path)})
    assert r.returncode != 0 and "cannot load" in r.stderr


def test_search_order(monkeypatch):
    monkeypatch.delenv("RVK_LIBRARY", raising=False)
    origins = [o for o, _ in _capi.search_paths()]
    assert origins[0] == "package folder" and "build tree" in origins
    assert origins.index("package folder") < origins.index("build tree")
    assert any(p.endswith(os.path.join("build", "kernels", "librvk.so")) for _, p in _capi.search_paths())
    monkeypatch.setenv("RVK_LIBRARY", "/x/librvk.so")
    assert _capi.search_paths() == [("RVK_LIBRARY", "/x/librvk.so")]


def test_split_params_defaults_and_checks():
    p = rvk.SplitParams()
    assert p.as_dict() == dict(struct_size=20, max_non_color_saturation=40, black_white_delimiter=110,
                               field_hue_min=140, field_hue_max=215)  # SPEC §1 defaults
    q = rvk.SplitParams(field_hue_min=100)
    assert q.field_hue_min == 100 and q.field_hue_max == 215 and q != p
    assert rvk.SplitParams() == p and "field_hue_min=100" in repr(q)
    with pytest.raises(TypeError, match="unknown field 'max_non_colour_saturation'"):
        rvk.SplitParams(max_non_colour_saturation=3)
    with pytest.raises(AttributeError, match="no field 'hue_min'"):
        p.hue_min = 3
    with pytest.raises(ValueError, match="does not fit"):
        p.black_white_delimiter = 2 ** 31
    with pytest.raises(TypeError, match="expected an integer"):
        p.black_white_delimiter = 1.5
    with pytest.raises(ValueError, match="does not fit"):
        p.struct_size = -1
