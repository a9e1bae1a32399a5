"""The GIL is released while the core runs: two Python threads run two simulations at once.

On a shared machine a wall-time ratio is a measurement, not a property, so it is printed (as a
benchmark prints it). What is asserted is what only a released GIL allows: while two threads
each run a simulation, the main thread keeps running Python code, never held up for long
(with the GIL held, it would stand still for a whole run at a time).
"""
import math
import threading
import time

import smarm


def test_two_threads_run_at_once():
    s = smarm.Scenario.preset("paper-tracking")
    smarm.run(s, duration=10)  # a warm-up
    # Runs of half a second at least: long beside a thread's start and Python's switch
    # interval, and beside the main thread's sleeps below.
    duration, one = 20.0, 0.0
    while one < 0.5:
        duration *= 2 if one == 0.0 else max(1.2, 0.6 / one)
        s["duration_s"] = math.ceil(duration)
        t0 = time.perf_counter()
        smarm.run(s)
        one = time.perf_counter() - t0

    results = [None, None]

    def run(i):
        results[i] = smarm.run(s).metrics["rms_error_deg"]

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    # The main thread's longest wait between two of its own steps while the runs go on,
    # their starts included (a thread holding the GIL holds up the next one's start too).
    t0 = time.perf_counter()
    longest, last, steps = 0.0, t0, 0
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
        steps += 1
        time.sleep(0.001)  # leave the two cores to the runs
    for t in threads:
        t.join()
    two = time.perf_counter() - t0
    print(f"one run {one:.3f} s, two threads {two:.3f} s: ratio {two / one:.2f}; "
          f"the main thread's longest wait {longest * 1e3:.1f} ms over {steps} steps")
    assert results[0] == results[1], "the two runs of one scenario differ"
    assert longest < 0.5 * one, (
        f"the main thread stood still {longest:.3f} s while a run of {one:.3f} s went on")
