"""The library loader hands only absolute paths to the dynamic loader (issue 16 item 2).

A librvk planted in the current directory must never be loaded, whatever LD_LIBRARY_PATH
holds: its empty elements (`/x:`, `:`, `:/x`, `/x::/y`) mean "the current directory" to the
dynamic loader, and a bare name (what ctypes.util.find_library returns) would let it search
there.
"""

import os
import shutil
import subprocess
import sys

import pytest

import rvk
from rvk import _capi

# As on a machine with a system librvk (/usr/local/lib + ldconfig), ctypes.util.find_library
# answers with the bare soname: simulated here, so the test needs no root and no install.
PROBE = ("import ctypes.util, os; real = ctypes.util.find_library; "
         "ctypes.util.find_library = lambda n: 'librvk.so.1' if n == 'rvk' else real(n); "
         "import rvk; p = rvk.library_path(); print(p); assert os.path.isabs(p), p")


@pytest.fixture
def planted(tmp_path):
    """(package copy without a library and outside a source tree, cwd with planted libraries)."""
    pkg = tmp_path / "pkg"
    shutil.copytree(os.path.dirname(os.path.abspath(rvk.__file__)), pkg / "rvk", ignore=shutil.ignore_patterns("__pycache__", "*.so*"))
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    real = os.path.realpath(rvk.library_path())
    for name in ("librvk.so", "librvk.so.1"):  # a working rvk library, so that loading it would succeed
        shutil.copy(real, cwd / name)
    return pkg, cwd


@pytest.mark.parametrize("ld_path", ["/x:", ":", ":/x", "/x::/y", ".", "relative/dir"])
def test_planted_library_in_cwd_is_never_loaded(planted, ld_path):
    pkg, cwd = planted
    env = {k: v for k, v in os.environ.items() if k not in ("RVK_LIBRARY", "PYTHONPATH")}
    env.update(PYTHONPATH=str(pkg), LD_LIBRARY_PATH=ld_path, PYTHONDONTWRITEBYTECODE="1")
    r = subprocess.run([sys.executable, "-c", PROBE], cwd=cwd, env=env, capture_output=True, text=True)
    if r.returncode == 0:  # a system librvk may exist; it must not be the planted one
        loaded = os.path.realpath(r.stdout.strip())
        assert not loaded.startswith(str(cwd)), "loaded the planted %s" % loaded
    else:
        assert "librvk not found" in r.stderr, r.stderr
        assert str(cwd) not in r.stderr.split("Searched:")[0]


def test_ld_library_path_keeps_only_absolute_folders(monkeypatch):
    monkeypatch.setenv("LD_LIBRARY_PATH", "/a::rel:/b/:")
    if not sys.platform.startswith("linux"):
        pytest.skip("Linux only")
    assert _capi.ld_library_path_candidates() == ["/a/librvk.so.1", "/b/librvk.so.1"]


def test_ldconfig_output_gives_absolute_paths_of_this_word_size():
    out = ("3 libs found in cache `/etc/ld.so.cache'\n"
           "\tlibrvk.so.1 (libc6,x86-64) => /usr/local/lib/librvk.so.1\n"
           "\tlibrvk.so.1 (libc6) => /usr/lib32/librvk.so.1\n"
           "\tlibrvk.so (libc6,x86-64) => /usr/local/lib/librvk.so\n"
           "\tlibrvk.so.1 (libc6,x86-64) => librvk.so.1\n")
    got = _capi.ldconfig_candidates(out)
    if sys.platform.startswith("linux"):
        assert got == (["/usr/local/lib/librvk.so.1"] if sys.maxsize > 2 ** 32 else ["/usr/lib32/librvk.so.1"])


def test_relative_paths_are_refused():
    with pytest.raises(rvk.LibraryError, match="not an absolute path"):
        _capi.open_library("librvk.so.1")
    with pytest.raises(rvk.LibraryError, match="not an absolute path"):
        _capi.open_library(os.path.join(".", "librvk.so.1"))


def test_relative_rvk_library_is_made_absolute(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RVK_LIBRARY", "librvk.so.1")
    assert _capi.search_paths() == [("RVK_LIBRARY", str(tmp_path / "librvk.so.1"))]
