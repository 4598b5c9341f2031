"""rvk.histogram / rvk.otsu* against an exact pure-Python restatement of SPEC §4."""

import random
from fractions import Fraction

import pytest

import rvk


def ref_histogram(values):
    h = [0] * 256
    for v in values:
        h[v] += 1
    return h


def ref_otsu(hist):
    """(found, t or None, n_dark, n_bright, mean_dark, mean_bright): brute force over every t,
    S_d^2 / n_d + S_b^2 / n_b as exact Fractions, the lowest t among the maxima."""
    n = sum(hist)
    s = sum(v * c for v, c in enumerate(hist))
    best, best_t = None, None
    nd = sd = 0
    for t in range(255):
        nd += hist[t]
        sd += t * hist[t]
        nb, sb = n - nd, s - sd
        if nd == 0 or nb == 0:
            continue
        score = Fraction(sd * sd, nd) + Fraction(sb * sb, nb)
        if best is None or score > best:
            best, best_t = score, t
    if best_t is None:
        return (False, None, n, 0, s / n if n else 0.0, 0.0)
    nd = sum(hist[:best_t + 1])
    sd = sum(v * hist[v] for v in range(best_t + 1))
    return (True, best_t, nd, n - nd, sd / nd, (s - sd) / (n - nd))


def as_tuple(r):
    return (r.found, r.threshold, r.count_dark, r.count_bright, r.mean_dark, r.mean_bright)


def test_result_fields_when_there_is_no_threshold():
    r = rvk.otsu_samples([])
    assert as_tuple(r) == (False, None, 0, 0, 0.0, 0.0)
    r = rvk.otsu_samples([7, 7, 7])
    assert as_tuple(r) == (False, None, 3, 0, 7.0, 0.0)
    assert as_tuple(rvk.otsu_histogram([0] * 256)) == (False, None, 0, 0, 0.0, 0.0)
    one = [0] * 256
    one[255] = 9
    assert as_tuple(rvk.otsu_histogram(one)) == (False, None, 9, 0, 255.0, 0.0)


def test_two_levels_threshold_is_the_dark_value():
    for lo, hi in ((0, 1), (10, 200), (0, 255), (254, 255)):
        h = [0] * 256
        h[lo], h[hi] = 5, 3
        assert as_tuple(rvk.otsu_histogram(h)) == (True, lo, 5, 3, float(lo), float(hi))


def test_exact_ties_go_to_the_lowest_t():
    # {0, 1, 2} once each: t = 0 and t = 1 both score exactly 9/2.
    assert rvk.otsu_samples([0, 1, 2]).threshold == 0
    assert ref_otsu(ref_histogram([0, 1, 2]))[1] == 0
    # Symmetric plateaus: equal scores for mirrored splits.
    for values in ([10, 20, 30, 40], [0, 0, 100, 200, 200], [5, 6, 7, 8, 9, 10]):
        assert as_tuple(rvk.otsu_samples(values)) == ref_otsu(ref_histogram(values))


@pytest.mark.parametrize("seed", range(40))
def test_random_histograms_equal_the_restatement(seed):
    rng = random.Random(seed)
    kind = seed % 4
    h = [0] * 256
    if kind == 0:  # dense, large counts (sum < 2^32)
        h = [rng.randrange(0, 1 << 23) for _ in range(256)]
    elif kind == 1:  # a few occupied bins
        for _ in range(rng.randrange(1, 6)):
            h[rng.randrange(256)] += rng.randrange(1, 1000)
    elif kind == 2:  # plateaus: runs of equal counts with gaps
        v = 0
        while v < 256:
            run = rng.randrange(1, 20)
            c = rng.choice((0, 0, 7))
            for k in range(v, min(256, v + run)):
                h[k] = c
            v += run
    else:  # bimodal
        for _ in range(2000):
            h[max(0, min(255, int(rng.gauss(rng.choice((60, 180)), 20))))] += 1
    assert as_tuple(rvk.otsu_histogram(h)) == ref_otsu(h)
    assert as_tuple(rvk.otsu(h)) == ref_otsu(h)  # a list of 256 is a histogram


def test_sample_lists_of_2_to_64_values():
    rng = random.Random(5)
    for n in range(2, 65):
        for _ in range(6):
            top = rng.choice((2, 4, 16, 256))
            values = [rng.randrange(top) for _ in range(n)]
            want = ref_otsu(ref_histogram(values))
            assert as_tuple(rvk.otsu_samples(values)) == want, values
            assert as_tuple(rvk.otsu(bytes(values))) == want  # bytes are samples


def test_histogram_equals_bincount(np):
    rng = np.random.default_rng(1)
    for shape in ((1, 1), (3, 7), (48, 64), (240, 320)):
        g = rng.integers(0, 256, shape, dtype=np.uint8)
        h = rvk.histogram(g)
        assert h.dtype == np.uint32 and h.shape == (256,)
        assert (h == np.bincount(g.ravel(), minlength=256)).all()
    g = np.zeros((5, 9), np.uint8)
    g[2:, 3:] = 255
    assert list(rvk.histogram(g)[[0, 255]]) == [45 - 18, 18]  # 3 rows x 6 columns


def test_rect_and_strided_planes(np):
    rng = np.random.default_rng(2)
    big = rng.integers(0, 256, (60, 90), dtype=np.uint8)
    crop = big[5:50, 7:80]  # a strided view, passed without a copy
    assert (rvk.histogram(crop) == np.bincount(crop.ravel(), minlength=256)).all()
    for rect in ((0, 0, 73, 45), (3, 4, 10, 20), (72, 44, 1, 1), (10, 10, 0, 5), rvk.Rect(1, 2, 3, 4)):
        x, y, w, h = (rect.x, rect.y, rect.width, rect.height) if isinstance(rect, rvk.Rect) else rect
        part = crop[y:y + h, x:x + w].ravel()
        assert (rvk.histogram(crop, rect) == np.bincount(part, minlength=256)).all()
        assert as_tuple(rvk.otsu(crop, rect)) == ref_otsu(np.bincount(part, minlength=256).tolist())
        assert as_tuple(rvk.otsu_plane(crop, rect)) == as_tuple(rvk.otsu(crop, rect=rect))
    for bad in ((-1, 0, 5, 5), (0, 0, 74, 45), (0, 0, 73, 46), (70, 0, 5, 5), (0, 0, -1, 3)):
        with pytest.raises(rvk.Error) as e:
            rvk.histogram(crop, bad)
        assert e.value.status == rvk.ERR_BAD_PARAM
        with pytest.raises(rvk.Error):
            rvk.otsu(crop, bad)


def test_plane_equals_histogram_route(np):
    rng = np.random.default_rng(3)
    for _ in range(10):
        g = (rng.integers(0, 4, (30, 40)) * rng.integers(1, 64)).astype(np.uint8)
        want = ref_otsu(np.bincount(g.ravel(), minlength=256).tolist())
        assert as_tuple(rvk.otsu(g)) == want
        assert as_tuple(rvk.otsu(rvk.histogram(g))) == want  # a uint32 array of 256: histogram
        assert as_tuple(rvk.otsu(g.tobytes(), width=40, height=30)) == want


def test_errors(np):
    with pytest.raises(ValueError):
        rvk.otsu_histogram([1] * 255)
    with pytest.raises(ValueError):
        rvk.otsu_histogram([-1] + [0] * 255)
    with pytest.raises(ValueError):
        rvk.otsu_histogram([2 ** 32] + [0] * 255)
    with pytest.raises(TypeError):
        rvk.otsu_histogram([0.5] * 256)
    with pytest.raises(rvk.Error) as e:  # every count fits, the sum does not
        rvk.otsu_histogram([2 ** 32 - 1, 1] + [0] * 254)
    assert e.value.status == rvk.ERR_SIZE_OVERFLOW
    with pytest.raises(ValueError):
        rvk.otsu_samples([0, 256])
    with pytest.raises(TypeError):
        rvk.otsu_samples("abc")
    with pytest.raises(ValueError):  # neither 256 counts nor uint8 data: ambiguous
        rvk.otsu([1, 2, 3])
    with pytest.raises(TypeError):
        rvk.otsu(b"\x01\x02", rect=(0, 0, 1, 1))
    with pytest.raises(ValueError):
        rvk.otsu(np.zeros((2, 2, 2), np.uint8))
    with pytest.raises(TypeError):
        rvk.histogram(np.zeros((4, 4), np.uint16))
    with pytest.raises(ValueError):
        rvk.histogram(np.zeros((4, 4), np.uint8), (0, 0, 1))
    with pytest.raises(rvk.Error) as e:
        rvk.histogram(b"", width=0, height=1)
    assert e.value.status == rvk.ERR_BAD_SIZE
    assert rvk.otsu(np.array([3, 9], np.uint8)).threshold == 3  # 1-D uint8: samples


def test_histogram_and_otsu_plane_with_scratch_equal_plain():
    np = pytest.importorskip("numpy")
    rng = np.random.default_rng(7)
    s = rvk.HistogramScratch()
    assert s.nbytes >= 65536 * 4
    for shape in [(480, 640), (700, 150), (7, 9), (401, 333)]:
        for gray in (rng.integers(0, 256, shape, dtype=np.uint8),
                     np.full(shape, 200, np.uint8),
                     np.where(rng.integers(0, 2, shape) == 1, 100, 160).astype(np.uint8)):
            assert (rvk.histogram(gray, scratch=s) == rvk.histogram(gray)).all()
            assert rvk.otsu_plane(gray, scratch=s) == rvk.otsu_plane(gray)
            rect = (3, 2, shape[1] - 5, shape[0] - 2)
            assert (rvk.histogram(gray, rect, scratch=s) == rvk.histogram(gray, rect)).all()
            assert rvk.otsu_plane(gray, rect, scratch=s) == rvk.otsu_plane(gray, rect)
    with pytest.raises(TypeError):
        rvk.histogram(np.zeros((4, 4), np.uint8), scratch=bytearray(1 << 18))
    with pytest.raises(rvk.Error):
        rvk.otsu_plane(np.zeros((4, 4), np.uint8), (0, 0, 5, 1), scratch=s)
