"""Several Python threads calling rvk.split at once (ctypes releases the GIL): exact results."""

import threading

import rvk
from conftest import plane_bytes, random_frame

ALL = ("gray", "class", "saturation", "hue")


def test_library_is_called_without_the_gil():
    import ctypes
    from rvk import _capi
    assert type(_capi._cdll) is ctypes.CDLL  # CDLL releases the GIL around each call (PyDLL would not)


def test_threads_give_exact_results():
    frames = [(w, h, random_frame(w, h, seed)) for seed, (w, h) in
              enumerate([(320, 24), (64, 64), (98, 7), (640, 12), (2, 1), (126, 33)])]
    expected = [{k: plane_bytes(v) for k, v in rvk.split(f, outputs=ALL, width=w, height=h).items()}
                for w, h, f in frames]
    errors, n_threads, rounds = [], 6, 100

    def work(t):
        try:
            for r in range(rounds):
                i = (t + r) % len(frames)
                w, h, f = frames[i]
                outs = ALL[: 1 + (t + r) % 4]
                got = rvk.split(f, outputs=outs, width=w, height=h)
                for k in outs:
                    if plane_bytes(got[k]) != expected[i][k]:
                        errors.append((t, r, k))
        except Exception as e:  # reported below: an exception in a thread would be lost
            errors.append(repr(e))

    threads = [threading.Thread(target=work, args=(t,)) for t in range(n_threads)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors, errors[:10]


def test_shared_histogram_scratch_is_refused_not_wrong():
    """Issue 16 item 8: a HistogramScratch used by two threads at once raised nothing and gave
    wrong histograms (5 of 200); now a call that finds it busy raises RuntimeError, and every
    histogram that is returned is right."""
    import numpy as np
    import pytest
    gray = np.random.default_rng(7).integers(0, 256, (960, 1280), dtype=np.uint8)
    expected = rvk.histogram(gray)
    s = rvk.HistogramScratch()
    s._busy.acquire()  # as if another thread's call were running
    try:
        with pytest.raises(RuntimeError, match="in use by another call"):
            rvk.histogram(gray, scratch=s)
        with pytest.raises(RuntimeError, match="in use by another call"):
            rvk.otsu_plane(gray, scratch=s)
    finally:
        s._busy.release()
    assert (rvk.histogram(gray, scratch=s) == expected).all()  # usable again afterwards
    wrong, refused, done = [], [], []

    def work():
        for _ in range(100):
            try:
                h = rvk.histogram(gray, scratch=s)
            except RuntimeError:
                refused.append(1)
                continue
            done.append(1)
            if not (h == expected).all():
                wrong.append(1)

    threads = [threading.Thread(target=work) for _ in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not wrong and len(done) + len(refused) == 200 and done
