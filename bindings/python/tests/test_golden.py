"""rvk.split on the real NAO frames equals the golden hashes of the C tests, on every ISA.

Golden file: $RVK_GOLDEN_DIR/split.sha256, default <repo>/tests/golden/split.sha256, lines
`<sha256 hex>  <frame file name>  <output>` (output: gray, class, saturation, hue), each the
hash of the W x H plane, row by row without padding, at default parameters, format YUYV, for
every *.yuyv in <shared>/data/real. Skipped (with the reason) when the file or ../shared is absent.
"""

import hashlib
import os
from pathlib import Path

import pytest

import rvk
from conftest import REPO, plane_bytes, real_frames, shared_real_dir

ALL = ("gray", "class", "saturation", "hue")


def golden_file():
    d = os.environ.get("RVK_GOLDEN_DIR")
    return Path(d) / "split.sha256" if d else REPO / "tests" / "golden" / "split.sha256"


def load_golden():
    path = golden_file()
    if not path.is_file():
        pytest.skip("%s is absent (set RVK_GOLDEN_DIR to its folder)" % path)
    golden = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        assert len(parts) == 3 and len(parts[0]) == 64 and parts[2] in ALL, "%s:%d: %r" % (path, n, line)
        golden[(parts[1], parts[2])] = parts[0].lower()
    return golden


def test_real_frames_match_golden_hashes_on_every_isa():
    if shared_real_dir() is None:
        pytest.skip("../shared (real NAO frames) is absent; set RVK_SHARED_DIR to run")
    golden = load_golden()
    frames = real_frames()
    assert frames, "no *.yuyv frames in %s" % shared_real_dir()
    missing = [(name, o) for name, _, _, _ in frames for o in ALL if (name, o) not in golden]
    assert not missing, "frames/outputs without a golden hash: %s" % missing
    for isa in rvk.supported_isas():
        rvk.set_isa(isa)
        for name, w, h, path in frames:
            data = path.read_bytes()
            got = rvk.split(data, "yuyv", None, ALL, width=w, height=h)
            for o in ALL:
                assert hashlib.sha256(plane_bytes(got[o])).hexdigest() == golden[(name, o)], (isa, name, o)
