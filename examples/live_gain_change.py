"""A worked study, part 3: a gain changed mid-run, as a slider in the workbench changes it.

    PYTHONPATH=build/python /usr/bin/python3 examples/live_gain_change.py OUT_DIR

Runs paper-tracking with a low gain K = 2 V/deg for 30 s, raises it to 20 V/deg, runs on to
90 s, and plots the angle and voltage against the run left at K = 2 (OUT_DIR/live_gain.png).
Saves the run as a session the workbench opens (OUT_DIR/live_gain.smarm-session).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import smarm

CHANGE_S = 30.0
END_S = 90.0


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    scenario = smarm.Scenario.preset("paper-tracking")
    scenario["controller.K"] = 2
    sim = smarm.Simulator(scenario)
    sim.advance_to(CHANGE_S)
    sim.set("controller.K", 20)
    sim.advance_to(END_S)
    live = sim.samples
    plain = smarm.run(scenario, duration=END_S).samples

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    top.plot(live["t_s"], live["theta_ref_deg"], "k--", linewidth=1, label="reference")
    top.plot(plain["t_s"], plain["theta_deg"], color="#bbbbbb", label="K = 2 throughout")
    top.plot(live["t_s"], live["theta_deg"], color="#4477aa", label="K = 2, then 20")
    top.set_ylabel("θ (deg)")
    top.legend(loc="lower right")
    bottom.plot(plain["t_s"], plain["voltage_V"], color="#bbbbbb")
    bottom.plot(live["t_s"], live["voltage_V"], color="#4477aa")
    bottom.set_ylabel("V (V)")
    bottom.set_xlabel("t (s)")
    for ax in (top, bottom):
        ax.axvline(CHANGE_S, color="#ee6677", linewidth=1)
    top.set_title(f"paper-tracking: K 2 → 20 at t = {CHANGE_S:g} s")
    path = os.path.join(out_dir, "live_gain.png")
    fig.savefig(path, dpi=100)
    sim.save_session(os.path.join(out_dir, "live_gain.smarm-session"))

    after = live["t_s"] > CHANGE_S + 10
    rms = lambda e: float(np.sqrt(np.mean(e[after] ** 2)))
    print(f"RMS error after the change: {rms(live['error_deg']):.3f} deg at K = 20, "
          f"{rms(plain['error_deg']):.3f} deg at K = 2; wrote {path}")
    assert sim.journal[0]["t_s"] == CHANGE_S and sim.journal[0]["kind"] == "controller"
    assert rms(live["error_deg"]) < rms(plain["error_deg"]), "the higher gain did not help"
    assert os.path.getsize(path) > 10000, "the figure looks empty"


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "examples-out")
