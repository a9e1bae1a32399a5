"""The GIL is released while the core runs: two Python threads run two simulations at once.

On a shared machine a wall-time ratio is a measurement, not a property, so it is printed (as a
benchmark prints it); what is asserted is that the two runs overlap in time, which they
cannot while one of them holds the GIL.
"""
import math
import threading
import time

import smarm


def timed_run(scenario, spans, i):
    start = time.perf_counter()
    smarm.run(scenario)
    spans[i] = (start, time.perf_counter())


def test_two_threads_run_at_once():
    s = smarm.Scenario.preset("paper-tracking")
    s["duration_s"] = 40
    t0 = time.perf_counter()
    smarm.run(s)  # also a warm-up
    # Runs of half a second or so: long beside a thread's start.
    s["duration_s"] = 40 * max(1, math.ceil(0.5 / (time.perf_counter() - t0)))
    t0 = time.perf_counter()
    smarm.run(s)
    one = time.perf_counter() - t0
    spans = [None, None]
    threads = [threading.Thread(target=timed_run, args=(s, spans, i)) for i in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    two = time.perf_counter() - t0
    print(f"one run {one:.3f} s, two threads {two:.3f} s: ratio {two / one:.2f}")
    (a0, a1), (b0, b1) = spans
    # Each started before the other ended: while one run held the GIL, the other thread
    # could not even have started its run until the first had ended.
    assert a0 < b1 and b0 < a1, f"the runs did not overlap: {spans}"
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0), f"the runs barely overlapped: {spans}"
