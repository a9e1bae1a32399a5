"""A worked study, part 1: the RMS tracking error over a grid of two adaptive gains, as a heat map.

    PYTHONPATH=build/python /usr/bin/python3 examples/gain_sweep_heat_map.py OUT_DIR

Runs paper-tracking (shortened to 60 s, one period of its sine, the error measured from
t = 20 s on) for K in 2 … 20 V/deg and Γ in 0.05 … 1, 6 × 5 runs on every core, and saves OUT_DIR/gain_sweep.png (and the sweep's CSV, as `smarm sweep` writes it).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np
import smarm


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    scenario = smarm.Scenario.preset("paper-tracking")
    scenario["duration_s"] = 60
    sweep = smarm.sweep(scenario, grid={"controller.K": (2, 20, 6), "controller.Gamma": (0.05, 1, 5)},
                        metrics_from=20)
    sweep.to_csv(os.path.join(out_dir, "gain_sweep.csv"))
    cols = sweep.columns
    # The last grid axis varies fastest: rows are K, columns Γ.
    shape = sweep.shape
    rms = cols["rms_error_deg"].reshape(shape)
    k = cols["controller.K"].reshape(shape)[:, 0]
    gamma = cols["controller.Gamma"].reshape(shape)[0, :]

    fig, ax = plt.subplots(figsize=(6, 4.5))
    image = ax.pcolormesh(gamma, k, rms, shading="nearest", cmap="viridis")
    fig.colorbar(image, ax=ax, label="RMS error (deg)")
    ax.set_xlabel("Γ (adaptation gain)")
    ax.set_ylabel("K (feedback gain, V/deg)")
    ax.set_title("paper-tracking: RMS tracking error, t = 20 … 60 s")
    best = np.unravel_index(np.nanargmin(rms), rms.shape)
    ax.plot(gamma[best[1]], k[best[0]], "w*", markersize=14)
    path = os.path.join(out_dir, "gain_sweep.png")
    fig.savefig(path, dpi=100)
    print(f"{len(sweep)} runs; least RMS error {rms[best]:.3f} deg at K = {k[best[0]]:g}, "
          f"Γ = {gamma[best[1]]:g}; wrote {path}")
    assert os.path.getsize(path) > 10000, "the heat map looks empty"
    assert np.isfinite(rms).all(), "a run of the sweep failed"


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "examples-out")
