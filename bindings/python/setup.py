"""Builds the rvk Python package: the version from the repository's VERSION file, and librvk
itself, built with CMake from the source tree around this folder and shipped inside the
package (rvk/librvk.so.<ABI>), so that an installed package needs no LD_LIBRARY_PATH or
RVK_LIBRARY. Offline, with Debian's python3-setuptools and python3-wheel:

    python3 -m venv --system-site-packages venv
    venv/bin/pip install --no-build-isolation --no-index bindings/python

The library build: cmake -S <repo> -B <temporary folder> -DCMAKE_BUILD_TYPE=Release with the
tests, benchmarks and demo off, then `cmake --build --target rvk`. The environment can steer
it: CMAKE (the cmake program), CMAKE_ARGS (more configure arguments, split like a shell
would, e.g. "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"), CMAKE_BUILD_PARALLEL_LEVEL (jobs, default
the CPU count). RVK_PYTHON_NO_LIBRARY=1 builds the pure-Python package without a library
(it then loads one from RVK_LIBRARY, LD_LIBRARY_PATH or the system).

setuptools' own `version = {file = ...}` refuses paths outside this folder, hence this file.
"""

import os
import shlex
import shutil
import subprocess
import tempfile
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
ABI_VERSION = 1  # rvk/_capi.py ABI_VERSION, the soname's major number


def read_version():
    if not ((REPO / "VERSION").is_file() and (REPO / "include" / "rvk" / "rvk.h").is_file()):
        raise RuntimeError("rvk: VERSION not found (build from an rvk source tree: the package "
                           "builds librvk from it)")
    version = (REPO / "VERSION").read_text().strip()
    if not version or any(not part.isdigit() for part in version.split(".")):
        raise RuntimeError("rvk: %s holds %r, not MAJOR.MINOR.PATCH" % (REPO / "VERSION", version))
    return version


def build_library(dest):
    """Builds librvk with CMake into a temporary folder; copies librvk.so.<ABI> to dest."""
    cmake = os.environ.get("CMAKE") or shutil.which("cmake")
    if not cmake:
        raise RuntimeError("rvk: cmake not found (Debian: apt-get install cmake build-essential); "
                           "it builds librvk, which the package ships")
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
    with tempfile.TemporaryDirectory(prefix="rvk-build-") as tmp:
        configure = [cmake, "-S", str(REPO), "-B", tmp, "-DCMAKE_BUILD_TYPE=Release",
                     "-DRVK_BUILD_TESTS=OFF", "-DRVK_BUILD_BENCHMARKS=OFF", "-DRVK_BUILD_TOOLS=OFF",
                     "-DRVK_WITH_ORACLES=OFF"] + shlex.split(os.environ.get("CMAKE_ARGS", ""))
        print("rvk: building librvk:", " ".join(shlex.quote(a) for a in configure), flush=True)
        subprocess.run(configure, check=True)
        subprocess.run([cmake, "--build", tmp, "--target", "rvk", "-j", jobs], check=True)
        built = Path(tmp) / "kernels" / ("librvk.so.%d" % ABI_VERSION)
        if not built.is_file():
            raise RuntimeError("rvk: the CMake build made no %s" % built)
        dest.mkdir(parents=True, exist_ok=True)
        target = dest / built.name
        shutil.copyfile(built.resolve(), target)  # the real file, not the soname link
        target.chmod(0o755)
        return target


class BuildPyWithLibrary(build_py):
    """build_py, plus librvk built by CMake into the package folder of the build tree."""

    def run(self):
        super().run()
        if os.environ.get("RVK_PYTHON_NO_LIBRARY") == "1":
            return
        build_library(Path(self.build_lib) / "rvk")


class BinaryDistribution(Distribution):
    """The wheel carries a native library: tag it for this platform, not py3-none-any."""

    def has_ext_modules(self):
        return os.environ.get("RVK_PYTHON_NO_LIBRARY") != "1"


setup(version=read_version(), packages=["rvk"], distclass=BinaryDistribution,
      cmdclass={"build_py": BuildPyWithLibrary})
