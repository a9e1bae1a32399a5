"""Ctrl-C stops a long sweep or run: KeyboardInterrupt, well before it would have ended."""
import _thread
import math
import os
import signal
import threading
import time

import pytest
import smarm


def interrupt_after(seconds, how):
    timer = threading.Timer(seconds, how)
    timer.start()
    return timer


def test_an_interrupt_stops_a_sweep():
    s = smarm.Scenario.preset("step")
    t0 = time.perf_counter()
    smarm.run(s)
    one = time.perf_counter() - t0
    runs = max(100, math.ceil(8.0 / one))  # on one thread: 8 s at least
    t0 = time.perf_counter()
    timer = interrupt_after(0.3, _thread.interrupt_main)
    with pytest.raises(KeyboardInterrupt):
        smarm.sweep(s, grid={"controller.K": (1, 10, runs)}, jobs=1)
    took = time.perf_counter() - t0
    timer.join()
    print(f"one run {one:.3f} s; the sweep of {runs} stopped after {took:.3f} s")
    assert took < 0.3 + 2 * one + 1.0
    assert took < runs * one / 4


def test_sigint_stops_a_long_run():
    s = smarm.Scenario.preset("paper-tracking")
    s["duration_s"] = 3000  # minutes of simulation
    t0 = time.perf_counter()
    timer = interrupt_after(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    with pytest.raises(KeyboardInterrupt):
        smarm.run(s)
    took = time.perf_counter() - t0
    timer.join()
    assert took < 3.0, f"the run went on {took:.1f} s after Ctrl-C"
    # The module is still usable after an interrupt.
    assert len(smarm.run(s, duration=1)) == 101
