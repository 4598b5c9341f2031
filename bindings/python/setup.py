"""Supplies the one thing pyproject.toml cannot: the version, read from the repository's
VERSION file (the number that also feeds CMake, rvk_version.h and the soname). setuptools'
own `version = {file = ...}` refuses paths outside this folder, hence this file.

An sdist carries a copy (VERSION beside this file, written into the release tree only), so a
wheel built from it gets the same number.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.sdist import sdist

HERE = Path(__file__).resolve().parent


def read_version():
    copied = HERE / "VERSION"  # only inside an sdist
    repo = HERE.parents[1]
    if copied.is_file():
        source = copied
    elif (repo / "VERSION").is_file() and (repo / "include" / "rvk" / "rvk.h").is_file():
        source = repo / "VERSION"
    else:
        raise RuntimeError("rvk: VERSION not found (build from an rvk source tree or its sdist)")
    version = source.read_text().strip()
    if not version or any(not part.isdigit() for part in version.split(".")):
        raise RuntimeError("rvk: %s holds %r, not MAJOR.MINOR.PATCH" % (source, version))
    return version


class SdistWithVersion(sdist):
    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        (Path(base_dir) / "VERSION").write_text(read_version() + "\n")


setup(version=read_version(), packages=["rvk"], cmdclass={"sdist": SdistWithVersion})
