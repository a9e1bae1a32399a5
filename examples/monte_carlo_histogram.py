"""A worked study, part 2: how uncertain cooling spreads the tracking error (a Monte Carlo).

    PYTHONPATH=build/python /usr/bin/python3 examples/monte_carlo_histogram.py OUT_DIR

Draws the convection coefficient h0 and the ambient temperature 200 times (normal, 10 % and
uniform ±2 °C about the preset's values, seed 1), runs paper-tracking (60 s, the error from t = 20 s on) with each, and
saves a histogram of the RMS error as OUT_DIR/monte_carlo.png.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import smarm


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    scenario = smarm.Scenario.preset("paper-tracking")
    scenario["duration_s"] = 60
    ambient = scenario["plant.T_amb_C"]
    sweep = smarm.sweep(
        scenario,
        sample={"plant.h0_W_per_m2K": "normal:10%",
                "plant.T_amb_C": ("uniform", ambient - 2, ambient + 2)},
        samples=200, seed=1, metrics_from=20)
    rms = sweep.columns["rms_error_deg"]
    spread = sweep.spread["rms_error_deg"]

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.hist(rms, bins=25, color="#4477aa", edgecolor="white")
    for q, style in (("p05", ":"), ("p50", "-"), ("p95", ":")):
        ax.axvline(spread[q], color="k", linestyle=style, label=f"{q} {spread[q]:.3f} deg")
    ax.set_xlabel("RMS error (deg)")
    ax.set_ylabel("runs")
    ax.set_title("paper-tracking: 200 draws of h0 and T_amb")
    ax.legend()
    path = os.path.join(out_dir, "monte_carlo.png")
    fig.savefig(path, dpi=100)
    print(f"RMS error over {spread['runs']} runs: mean {spread['mean']:.3f} deg, 90 % within "
          f"{spread['p05']:.3f} … {spread['p95']:.3f} deg; wrote {path}")
    assert spread["runs"] == 200 and np.isfinite(rms).all(), "a run failed"
    assert spread["p95"] > spread["p05"], "the draws changed nothing"
    assert os.path.getsize(path) > 10000, "the histogram looks empty"


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "examples-out")
