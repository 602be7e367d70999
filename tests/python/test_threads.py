"""The GIL is released while the library computes: two threads analyse at once and get exactly
the values of sequential calls, and a Python thread keeps running during a long analysis."""
import threading
import time

import numpy as np

import periodmatrix


def _meshes():
    return [periodmatrix.generate("genus", genus=2, resolution=6),
            periodmatrix.generate("flat-torus", tau_re="1/3", tau_im="1.1", n=12, m=10, jitter=0.1)]


def test_two_threads_give_the_sequential_values():
    meshes = _meshes()
    jobs = [(meshes[0], "double"), (meshes[1], 128), (meshes[0], 96), (meshes[1], "double")]
    sequential = [periodmatrix.analyze(m, precision=p)[0].omega_decimal for m, p in jobs]
    results = [None] * len(jobs)
    errors = []

    def work(i):
        try:
            m, p = jobs[i]
            results[i] = periodmatrix.analyze(m, precision=p)[0].omega_decimal
        except Exception as exc:  # reported by the main thread
            errors.append(exc)

    for _ in range(2):
        threads = [threading.Thread(target=work, args=(i,)) for i in range(len(jobs))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert not errors
        assert results == sequential


def test_the_gil_is_released_during_analysis():
    mesh = periodmatrix.generate("genus", genus=2, resolution=10)
    start = time.monotonic()
    periodmatrix.analyze(mesh, precision=96)
    duration = time.monotonic() - start
    done = threading.Event()
    t = threading.Thread(target=lambda: (periodmatrix.analyze(mesh, precision=96), done.set()))
    beats = []
    t.start()
    while not done.is_set():
        beats.append(time.monotonic())
        x = 0
        for i in range(2000):
            x += i
    t.join()
    gaps = np.diff(beats)
    # Had the call held the GIL, this loop would have stalled for the whole analysis.
    assert duration > 0.05
    assert gaps.max() < 0.5 * duration, (gaps.max(), duration)
