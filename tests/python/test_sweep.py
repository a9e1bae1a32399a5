"""smarm.sweep and smarm.compare: `smarm sweep`'s CSV and `smarm compare`'s metrics."""
import json

import numpy as np
import pytest
import smarm

from conftest import read_csv_text, run_cli


def short_step():
    s = smarm.Scenario.preset("step")
    s["duration_s"] = 8
    return s


def test_a_grid_is_smarm_sweeps_csv(smarm_bin, tmp_path):
    out = tmp_path / "cli.csv"
    run_cli(smarm_bin, "sweep", "--preset", "step", "--set", "duration_s=8",
            "--grid", "controller.K=1:10:4", "--grid", "controller.alpha=0.5:2:2",
            "--jobs", "2", "--csv", str(out))
    r = smarm.sweep(short_step(), grid={"controller.K": (1, 10, 4), "controller.alpha": "0.5:2:2"},
                    jobs=2)
    assert r.csv() == out.read_text()
    mine = tmp_path / "module.csv"
    r.to_csv(str(mine))
    assert mine.read_bytes() == out.read_bytes()
    header, rows = read_csv_text(out.read_text())
    assert r.shape == (4, 2) and len(rows) == 8
    cols = r.columns
    assert np.array_equal(cols["controller.K"], [float(row[0]) for row in rows])
    rms = header.index("rms_error_deg")
    assert ["%.10g" % v for v in cols["rms_error_deg"]] == [row[rms] for row in rows]


def test_a_monte_carlo_is_smarm_sweeps_csv(smarm_bin, tmp_path):
    out = tmp_path / "cli.csv"
    run_cli(smarm_bin, "sweep", "--preset", "step", "--set", "duration_s=8",
            "--sample", "plant.h0_W_per_m2K=normal:10%", "--samples", "6", "--seed", "7",
            "--jobs", "2", "--csv", str(out))
    r = smarm.sweep(short_step(), sample={"plant.h0_W_per_m2K": "normal:10%"}, samples=6, seed=7,
                    jobs=2)
    assert r.csv() == out.read_text()
    other = smarm.sweep(short_step(), sample={"plant.h0_W_per_m2K": "normal:10%"}, samples=6,
                        seed=8, jobs=2)
    assert other.csv() != r.csv()
    assert r.spread["rms_error_deg"]["runs"] == 6


def test_bad_sweeps_raise_the_clis_messages(smarm_bin):
    done = run_cli(smarm_bin, "sweep", "--preset", "step", "--grid", "controller.nope=1:2:2",
                   check=False)
    expected = done.stderr.strip().splitlines()[-1][len("smarm: error: "):]
    with pytest.raises(ValueError) as e:
        smarm.sweep(short_step(), grid={"controller.nope": "1:2:2"})
    assert str(e.value) == expected
    with pytest.raises(ValueError, match="needs samples=N"):
        smarm.sweep(short_step(), sample={"plant.h0_W_per_m2K": "normal:10%"})


def test_compare_is_smarm_compares(smarm_bin):
    cli = json.loads(run_cli(smarm_bin, "compare", "--preset", "step", "--duration", "8",
                             "--controller", "adaptive", "--controller", "pid:Kp=2",
                             "--json").stdout)
    runs = smarm.compare(short_step(), controllers=["adaptive", "pid:Kp=2"])
    assert list(runs) == [c["label"] for c in cli["controllers"]]
    for c in cli["controllers"]:
        assert runs[c["label"]].metrics["rms_error_deg"] == c["rms_error_deg"]
        assert runs[c["label"]].metrics["energy_J"] == c["energy_J"]
    alone = smarm.run(short_step())
    assert np.array_equal(runs["adaptive"].samples["theta_deg"], alone.samples["theta_deg"])
