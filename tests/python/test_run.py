"""smarm.run: the samples, metrics and CSV of `smarm run`, bit for bit, without a copy."""
import ctypes
import gc
import json

import numpy as np
import pytest
import smarm

from conftest import cell_text, read_csv_text, run_cli, time_text

CASES = [
    ("step", [], 20.0),
    ("paper-tracking", ["controller.K=5"], 15.0),
    ("step", ["controller.type=pid"], 10.0),
]


def scenario_of(preset, sets):
    s = smarm.Scenario.preset(preset)
    for a in sets:
        key, value = a.split("=", 1)
        s[key] = value
    return s


def cli_args(preset, sets, duration):
    args = ["run", "--preset", preset, "--duration", repr(duration)]
    for a in sets:
        args += ["--set", a]
    return args


@pytest.mark.parametrize("preset,sets,duration", CASES)
def test_the_arrays_are_the_clis_csv(smarm_bin, tmp_path, preset, sets, duration):
    out = tmp_path / "cli.csv"
    run_cli(smarm_bin, *cli_args(preset, sets, duration), "--csv", str(out))
    header, rows = read_csv_text(out.read_text())
    r = smarm.run(scenario_of(preset, sets), duration=duration)
    assert r.columns == header
    assert list(r.samples) == header
    assert len(r) == len(rows) > 100
    for c, name in enumerate(header):
        column = r.samples[name]
        text = [time_text(v) if c == 0 else cell_text(v) for v in column]
        cells = [row[c] for row in rows]
        assert text == cells, f"column {name} differs from the CLI's CSV"
    # The times exactly: the CSV writes them in full.
    assert np.array_equal(r.samples["t_s"], np.array([float(row[0]) for row in rows]))


@pytest.mark.parametrize("preset,sets,duration", CASES)
def test_to_csv_writes_what_the_cli_writes(smarm_bin, tmp_path, preset, sets, duration):
    out = tmp_path / "cli.csv"
    run_cli(smarm_bin, *cli_args(preset, sets, duration), "--csv", str(out))
    mine = tmp_path / "module.csv"
    smarm.run(scenario_of(preset, sets), duration=duration).to_csv(str(mine))
    assert mine.read_bytes() == out.read_bytes()


@pytest.mark.parametrize("preset,sets,duration", CASES)
def test_the_metrics_are_the_clis_json(smarm_bin, preset, sets, duration):
    cli = json.loads(run_cli(smarm_bin, *cli_args(preset, sets, duration), "--json").stdout)
    r = smarm.run(scenario_of(preset, sets), duration=duration)
    assert r.metrics, "no metrics"
    for name, value in r.metrics.items():
        if name == "wall_time_ms":
            continue  # the one figure no rerun repeats
        assert cli[name] == value, name
    assert "rms_error_deg" in r.metrics and "wall_time_ms" in r.metrics
    assert r.solver == cli["solver"]
    assert r.summary["samples"] == cli["samples"]


def test_metrics_from_is_the_clis(smarm_bin):
    cli = json.loads(run_cli(smarm_bin, "run", "--preset", "step", "--duration", "20",
                             "--metrics-from", "5", "--json").stdout)
    r = smarm.run(smarm.Scenario.preset("step"), duration=20, metrics_from=5)
    assert r.metrics["rms_error_deg"] == cli["rms_error_deg"]
    whole = smarm.run(smarm.Scenario.preset("step"), duration=20)
    assert whole.metrics["rms_error_deg"] != r.metrics["rms_error_deg"]
    with pytest.raises(ValueError, match="must be within the run"):
        smarm.run(smarm.Scenario.preset("step"), duration=20, metrics_from=30)
    with pytest.raises(ValueError, match=r"^duration=-1\.0: "):
        smarm.run(smarm.Scenario.preset("step"), duration=-1.0)


def address(a):
    return a.__array_interface__["data"][0]


def test_the_samples_are_views_of_the_cores_buffer_kept_alive_by_the_result():
    r = smarm.run(smarm.Scenario.preset("step"), duration=5)
    s = r.samples
    t, theta, beta = s["t_s"], s["theta_deg"], s["beta_hat"]
    # Not copies: no array owns its data; each is a view whose base is the result itself.
    for a in (t, theta, beta):
        assert not a.flags.owndata
        assert a.base is r
        assert not a.flags.writeable, "the core's record must not be written through"
    # One buffer of samples: the columns are the fields of one struct, a sample apart.
    assert t.strides == theta.strides == beta.strides
    assert t.strides[0] > 8 * 13
    assert address(theta) - address(t) == 8
    assert 0 < address(beta) - address(t) < t.strides[0]
    # The same memory another call's views see (no copy per call either).
    assert address(r.samples["theta_deg"]) == address(theta)
    # The view outlives every other reference to the result.
    expected = theta.copy()
    del r, s
    gc.collect()
    for _ in range(3):
        smarm.run(smarm.Scenario.preset("paper-tracking"), duration=5)  # reuse freed memory
    assert np.array_equal(theta, expected)
    assert np.array_equal(t[:3], [0.0, 0.01, 0.02])
