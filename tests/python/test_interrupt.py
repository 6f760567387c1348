"""Ctrl-C during a MILP solve: the branch and bound stops at its next node with the best
incumbent so far and KeyboardInterrupt is raised with that result; the GIL is free meanwhile."""

import os
import signal
import threading
import time

import numpy as np

import discern


def markshare(m=6, n=50, seed=1):
    """A market-split instance (Cornuejols and Dawande 1998): min sum |A x - b| over binaries,
    far too many nodes to finish in a test."""
    rng = np.random.default_rng(seed)
    A = rng.integers(0, 100, size=(m, n)).astype(float)
    b = np.floor(A.sum(axis=1) / 2)
    c = np.r_[np.zeros(n), np.ones(2 * m)]
    rows = np.hstack([A, np.eye(m), -np.eye(m)])
    return discern.Model.from_arrays(c, rows, b, b, 0.0, np.r_[np.ones(n), np.full(2 * m, np.inf)],
                                     integrality=np.r_[np.ones(n), np.zeros(2 * m)])


def test_sigint_stops_a_milp_with_its_incumbent():
    model = markshare()
    ticks = []
    stop = threading.Event()

    def other_thread():  # runs while the solve holds no GIL
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    worker = threading.Thread(target=other_thread)
    worker.start()
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    try:
        discern.solve(model, log_level="quiet", verify=True)
        raise AssertionError("the solve ended before the signal")
    except KeyboardInterrupt as error:
        elapsed = time.monotonic() - start
        result = error.result
    finally:
        stop.set()
        worker.join()
        timer.cancel()
    assert elapsed < 5.0
    assert result.status == "interrupted" and result.nodes > 0
    if result.x is not None:  # an incumbent: checked on the original model like any other answer
        assert result.verified, result.verification
    assert len([t for t in ticks if t - start < 0.4]) > 10


def test_time_limit_of_a_milp():
    r = discern.solve(markshare(), time_limit=0.3, log_level="quiet")
    assert r.status == "time_limit" and r.seconds < 3.0
