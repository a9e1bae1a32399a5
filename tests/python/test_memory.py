"""200 runs in a loop leave the resident memory where it was after a warm-up."""
import os

import smarm

PAGE = os.sysconf("SC_PAGE_SIZE")


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def test_runs_in_a_loop_do_not_grow_resident_memory():
    s = smarm.Scenario.preset("step")
    s["duration_s"] = 20  # 2001 samples: a result of about 290 kB
    def one():
        r = smarm.run(s)
        samples = r.samples  # the views and their reference to the result
        assert samples["theta_deg"].size == 2001
        return r.metrics["rms_error_deg"]
    for _ in range(20):
        one()
    before = resident_bytes()
    for _ in range(200):
        one()
    grown = resident_bytes() - before
    print(f"resident memory grew {grown / 1e6:.2f} MB over 200 runs")
    # One leaked result a run would be about 58 MB.
    assert grown < 8e6, f"resident memory grew {grown / 1e6:.1f} MB over 200 runs"
