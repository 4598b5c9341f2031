#!/usr/bin/env bash
# The Python package as a user gets it: pip install of bindings/python into a fresh venv
# (offline: --no-build-isolation --no-index; numpy and pytest from the system via
# --system-site-packages). The package's build step builds librvk with CMake and ships it
# inside the package. Then, from outside the source tree with no LD_LIBRARY_PATH, RVK_LIBRARY
# or PYTHONPATH: import, version (package metadata, rvk.__version__ and the library's, all
# equal to VERSION), the library is the package's own copy, a split of the demo frame; then the
# package's pytest suite against the installed package.
# usage: tests/python_install.sh <build-dir> <source-dir> [python] [rvk-demo]
set -euo pipefail
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd); python=${3:-/usr/bin/python3}; demo=${4:-}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
unset RVK_LIBRARY PYTHONPATH PYTHONHOME LD_LIBRARY_PATH
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_CACHE_DIR=1 PYTHONDONTWRITEBYTECODE=1
version=$(tr -d '[:space:]' < "$src/VERSION")

# pip builds in the tree it is given (build/, rvk.egg-info/): give it a copy of the source
# files the package and librvk are made of, laid out as in the repository.
mkdir -p "$tmp/src/bindings"
cp -r "$src/VERSION" "$src/CMakeLists.txt" "$src/cmake" "$src/kernels" "$src/include" "$tmp/src/"
rm -f "$tmp/src/include/rvk/rvk_version.h"
cp -r "$src/bindings/python" "$tmp/src/bindings/"
pkg="$tmp/src/bindings/python"
rm -rf "$pkg/build" "$pkg"/*.egg-info "$pkg/tests"
find "$pkg" -name __pycache__ -prune -exec rm -rf {} +
find "$pkg" -name 'librvk.so*' -delete
# The library build inside pip: ccache when there is one (paths relative to the copy).
if command -v ccache >/dev/null; then
  export CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache" CCACHE_BASEDIR="$tmp"
fi
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}

"$python" -m venv --system-site-packages "$tmp/venv"
py="$tmp/venv/bin/python"
"$py" -m pip install -q --no-build-isolation --no-index "$pkg" > "$tmp/pip.log" 2>&1 || { cat "$tmp/pip.log"; exit 1; }
rm -rf "$tmp/src"  # the installed package must not need the copy

mkdir "$tmp/work"; cd "$tmp/work"
"$py" - "$version" "$tmp/venv" <<'PY'
import importlib.metadata, os, sys
version, venv = sys.argv[1:3]
import rvk
where = os.path.realpath(rvk.__file__)
assert where.startswith(os.path.realpath(venv) + os.sep), "rvk imported from %s, not the venv" % where
print("rvk %s (ABI %d) from %s, library %s" % (rvk.version(), rvk.abi_version(), where, rvk.library_path()))
assert importlib.metadata.version("rvk") == version, (importlib.metadata.version("rvk"), version)
assert rvk.__version__ == rvk.version() == version, (rvk.__version__, rvk.version(), version)
lib = os.path.realpath(rvk.library_path())
assert os.path.dirname(lib) == os.path.dirname(where), "library %s is not the package's own" % lib
frame = rvk.render_demo_frame(640, 480)
planes = rvk.split(frame, outputs=("gray", "class", "saturation", "hue"))
try:
    import numpy as np
except ImportError:
    np = None
if np is not None:
    g, c = planes["gray"], planes["class"]
    assert g.shape == c.shape == (480, 640)
    assert np.array_equal(g, np.asarray(frame).reshape(480, 1280)[:, 0::2])  # gray is Y
    shares = np.bincount(c.ravel(), minlength=4) / c.size
    assert shares[rvk.CLASS_FIELD] > 0.3 and shares[rvk.CLASS_WHITE] > 0.01, shares
    print("demo frame split: field %.1f%%, white %.1f%%, black %.1f%%"
          % (100 * shares[rvk.CLASS_FIELD], 100 * shares[rvk.CLASS_WHITE], 100 * shares[rvk.CLASS_BLACK]))
print("import + version + split: ok")
PY

# The package's own tests against the installed package: they sit in a copy whose parent has
# no rvk/ (conftest.py puts its parent on sys.path), with links to the repository files they
# read. test_search_order is about the source-tree layout (the "build tree" candidate), so it
# does not apply to an installed package.
if "$py" -c "import pytest" 2>/dev/null; then
  t="$tmp/tree"
  mkdir -p "$t/bindings/python" "$t/tests"
  cp -r "$src/bindings/python/tests" "$t/bindings/python/"
  ln -s "$src/VERSION" "$src/CMakeLists.txt" "$src/include" "$t/"
  ln -s "$src/tests/golden" "$t/tests/"
  export RVK_SHARED_DIR=${RVK_SHARED_DIR:-$src/../shared}
  [ -n "$demo" ] && [ -x "$demo" ] && export RVK_DEMO="$demo"
  "$py" -m pytest -q -p no:cacheprovider -rs "$t/bindings/python/tests" \
    -k "not test_search_order"
fi
echo "python install: ok"
