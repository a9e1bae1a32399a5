"""smarm.Scenario: the presets, files and --set of the command line, with its messages."""
import json

import pytest
import smarm

from conftest import run_cli


def test_presets_are_the_cli_presets(smarm_bin):
    listed = run_cli(smarm_bin, "presets").stdout
    names = smarm.presets()
    assert "paper-tracking" in names and "step" in names
    for name in names:
        assert name in listed


def cli_error(smarm_bin, *args):
    done = run_cli(smarm_bin, *args, check=False)
    assert done.returncode != 0
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("smarm: error: ")
    return line[len("smarm: error: "):]


@pytest.mark.parametrize(
    "key,value,cli_value",
    [
        ("controller.K", "abc", "abc"),
        ("controller.nope", 1, "1"),
        ("plant.no_such_key", 2.5, "2.5"),
        ("duration_s", -1, "-1"),
        ("reference.period_s", True, "true"),
    ],
)
def test_a_bad_key_raises_the_clis_message(smarm_bin, key, value, cli_value):
    expected = cli_error(smarm_bin, "run", "--preset", "step", "--set", f"{key}={cli_value}")
    s = smarm.Scenario.preset("step")
    before = s.to_json()
    with pytest.raises(ValueError) as e:
        s[key] = value
    assert str(e.value) == expected
    assert s.to_json() == before, "a refused value left the scenario changed"


def test_the_newest_assignment_is_blamed():
    s = smarm.Scenario.preset("step")
    s["controller.K"] = 5
    with pytest.raises(ValueError, match=r"^--set controller\.K=abc: controller\.K: "):
        s["controller.K"] = "abc"
    assert s["controller.K"] == 5


def test_an_unknown_preset_raises_the_clis_message(smarm_bin):
    expected = cli_error(smarm_bin, "run", "--preset", "no-such-preset")
    with pytest.raises(ValueError) as e:
        smarm.Scenario.preset("no-such-preset")
    assert str(e.value) == expected


def test_set_changes_what_runs(smarm_bin, tmp_path):
    s = smarm.Scenario.preset("step")
    s["controller.K"] = 7.5
    s["reference.period_s"] = 20
    assert s["controller.K"] == 7.5
    path = tmp_path / "s.json"
    path.write_text(s.to_json())
    # The file the module writes is the scenario the CLI's --set makes.
    a = json.loads(run_cli(smarm_bin, "run", str(path), "--json").stdout)
    b = json.loads(run_cli(smarm_bin, "run", "--preset", "step", "--set", "controller.K=7.5",
                           "--set", "reference.period_s=20", "--json").stdout)
    assert a["rms_error_deg"] == b["rms_error_deg"]
    c = json.loads(run_cli(smarm_bin, "run", "--preset", "step", "--json").stdout)
    assert a["rms_error_deg"] != c["rms_error_deg"]


def test_load_and_from_json_name_their_source(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"duration_s": "long"}')
    with pytest.raises(ValueError, match=r"bad\.json.*duration_s"):
        smarm.Scenario.load(str(path))
    with pytest.raises(ValueError, match=r"^mine: "):
        smarm.Scenario.from_json("[1, 2]", source="mine")
    s = smarm.Scenario.from_json(smarm.Scenario.preset("step").to_json())
    assert s.to_json() == smarm.Scenario.preset("step").to_json()
    with pytest.raises(KeyError):
        s["controller.no_such"]
