"""smarm.fit: `smarm fit --json`'s estimates, and a fitted scenario that reproduces them."""
import json

import pytest
import smarm

from conftest import run_cli


def test_the_fit_is_smarm_fits(smarm_bin, tmp_path):
    log = tmp_path / "cooling.csv"
    # A measured log: the identification preset, run with its true cooling coefficient.
    run_cli(smarm_bin, "run", "--preset", "identify-cooling", "--csv", str(log))
    args = ["fit", str(log), "--param", "plant.h0_W_per_m2K", "--fit-to", "temperature_C",
            "--jobs", "2", "--json"]
    cli = json.loads(run_cli(smarm_bin, *args).stdout)
    r = smarm.fit(str(log), params=["plant.h0_W_per_m2K"], fit_to=["temperature_C"], jobs=2)
    assert r["parameters"] == cli["parameters"]
    truth = smarm.Scenario.preset("identify-cooling")["plant.h0_W_per_m2K"]
    fitted = r["scenario"]["plant.h0_W_per_m2K"]
    assert fitted == pytest.approx(truth, rel=1e-3)


def test_bad_input_raises(smarm_bin, tmp_path):
    log = tmp_path / "cooling.csv"
    smarm.run(smarm.Scenario.preset("identify-cooling"), duration=20).to_csv(str(log))
    done = run_cli(smarm_bin, "fit", str(log), "--param", "plant.nope", check=False)
    expected = done.stderr.strip().splitlines()[-1][len("smarm: error: "):]
    with pytest.raises(ValueError) as e:
        smarm.fit(str(log), params=["plant.nope"])
    assert str(e.value) == expected
    with pytest.raises(OSError, match="nonexistent"):
        smarm.fit(str(tmp_path / "nonexistent.csv"), params=["plant.h0_W_per_m2K"])
