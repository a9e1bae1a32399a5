"""smarm.Simulator: stepping, and live changes through the window's path (apply_change)."""
import numpy as np
import pytest
import smarm


def test_stepping_is_the_run(smarm_bin):
    s = smarm.Scenario.preset("step")
    sim = smarm.Simulator(s)
    for t in (0.5, 1.25, 3.0, 5.0):
        sim.advance_to(t)
        assert sim.time_s == t
    whole = smarm.run(s, duration=5)
    for name, column in whole.samples.items():
        assert np.array_equal(sim.samples[name], column, equal_nan=True), name
    with pytest.raises(ValueError, match="must be a time from now"):
        sim.advance_to(1.0)


def test_a_live_gain_change_is_the_windows(tmp_path):
    s = smarm.Scenario.preset("step")
    s["controller.K"] = 2
    sim = smarm.Simulator(s)
    sim.advance_to(4.0)
    sim.set("controller.K", 8)
    sim.advance_to(10.0)
    # The journal entry the window's worker records: when, what kind, the settings after.
    assert len(sim.journal) == 1
    change = sim.journal[0]
    assert change["t_s"] == 4.0
    assert change["kind"] == "controller"
    assert change["after"]["controller"]["K"] == 8
    assert sim.scenario["controller"]["K"] == 8
    live = sim.samples
    # Before the change: the run at K = 2 itself; after it: another run.
    plain = smarm.run(s, duration=10).samples
    before = live["t_s"] <= 4.0
    assert np.array_equal(live["theta_deg"][before], plain["theta_deg"][before])
    assert not np.array_equal(live["voltage_V"][~before], plain["voltage_V"][~before])
    # A session of the run, opened as the window opens one (replay_journal), is the run.
    path = tmp_path / "run.smarm-session"
    sim.save_session(str(path))
    replayed = smarm.replay_session(str(path)).samples
    for name, column in live.items():
        assert np.array_equal(replayed[name], column, equal_nan=True), name


def test_a_live_change_of_law_and_of_the_plant(tmp_path):
    sim = smarm.Simulator(smarm.Scenario.preset("step"))
    sim.advance_to(3.0)
    sim.set("controller.type", "pid")
    sim.advance_to(6.0)
    sim.set("plant.h0_W_per_m2K", 30)
    sim.advance_to(8.0)
    assert [c["kind"] for c in sim.journal] == ["controller", "plant"]
    assert [c["t_s"] for c in sim.journal] == [3.0, 6.0]
    samples = sim.samples
    # The adaptive law's state up to the switch, none after it (NaN, as the CSV writes it).
    beta = samples["beta_hat"]
    assert not np.isnan(beta[samples["t_s"] <= 3.0]).any()
    assert np.isnan(beta[samples["t_s"] > 3.0]).all()
    path = tmp_path / "run.smarm-session"
    sim.save_session(str(path))
    replayed = smarm.replay_session(str(path)).samples
    for name, column in samples.items():
        assert np.array_equal(replayed[name], column, equal_nan=True), name


def test_a_refused_live_change_changes_nothing():
    sim = smarm.Simulator(smarm.Scenario.preset("step"))
    sim.advance_to(1.0)
    with pytest.raises(ValueError, match=r"^--set controller\.K=abc: controller\.K: "):
        sim.set("controller.K", "abc")
    with pytest.raises(ValueError, match="only plant, controller, actuator and reference"):
        sim.set("solver.rtol", 1e-6)
    assert sim.journal == []
    sim.advance_to(2.0)
    assert sim.time_s == 2.0


def test_one_call_at_a_time_on_a_simulator():
    import threading
    import time

    s = smarm.Scenario.preset("paper-tracking")
    s["duration_s"] = 4000
    sim = smarm.Simulator(s)
    worker = threading.Thread(target=sim.advance_to, args=(4000.0,))
    worker.start()
    refused = None
    while worker.is_alive() and refused is None:
        try:
            sim.time_s
        except RuntimeError as e:
            refused = str(e)
        time.sleep(0.001)
    worker.join()
    assert refused == "this Simulator is running in another thread (one call at a time)"
    assert sim.time_s == 4000.0
