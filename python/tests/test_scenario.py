"""Scenarios: presets and files, parameters by key path, TOML back, errors."""

import pickle

import pytest

import circumnav as cn


def test_preset_and_file_load_the_same(root):
    a = cn.Scenario.preset("seed-pulse")
    b = cn.Scenario.load(root / "assets" / "scenarios" / "seed-pulse.toml")
    c = cn.Scenario.load("seed-pulse")
    assert a == b == c
    assert a.name == "seed-pulse"
    assert a.laws == ["gvf-sum", "gvf-normalized", "lyapunov"]
    assert a.steps == 3000
    assert {"seed-pulse", "figure8", "formation-3"} <= {n for n, _ in cn.presets()}


def test_numbers_and_choices_by_key_path():
    s = cn.Scenario.preset("seed-obstacles")
    assert s["guidance.g"] == 1.0
    s["guidance.g"] = 2.5
    assert s["guidance.g"] == 2.5
    r = s["obstacles[1].radius"]
    s["obstacles[1].radius"] = r + 0.25
    assert s["obstacles[1].radius"] == r + 0.25
    assert s["guidance.orbit"] == "cw"
    s["guidance.orbit"] = "ccw"
    assert s["guidance.orbit"] == "ccw"
    now, every = s.choices("vehicle.heading_mode")
    assert now == "bang-bang" and "rate-limited" in every
    # Degrees where the file has degrees.
    s["vehicle.heading_deg"] = 90
    assert s["vehicle.heading_deg"] == 90
    assert "guidance.g" in cn.Scenario.parameters()
    assert "obstacles[i].radius" in cn.Scenario.parameters()
    assert "guidance.orbit" in cn.Scenario.choice_parameters()


def test_path_parameters():
    s = cn.Scenario.preset("ellipse-convoy")
    a = s["path.a"]
    s["path.a"] = a + 1.0
    assert s["path.a"] == a + 1.0
    with pytest.raises(KeyError, match="path.n"):
        s["path.n"]


def test_bad_value_raises_the_command_lines_message_and_leaves_it_unchanged():
    s = cn.Scenario.preset("seed-pulse")
    with pytest.raises(cn.ScenarioError) as e:
        s["guidance.g"] = -1.0
    assert isinstance(e.value, ValueError)
    message = str(e.value)
    assert "preset:seed-pulse" in message and "guidance.g" in message and "-1" in message
    assert "≥ 0" in message
    assert s["guidance.g"] == 1.0
    with pytest.raises(cn.ScenarioError, match="unknown parameter `guidance.q`"):
        s["guidance.q"] = 1.0
    with pytest.raises(cn.ScenarioError, match="orbit"):
        s["guidance.orbit"] = "sideways"
    with pytest.raises(ValueError, match="expected a number"):
        s["guidance.g"] = [1, 2]
    with pytest.raises(ValueError, match="unknown law"):
        s.laws = ["gvf-sum", "gvf-fast"]
    with pytest.raises(cn.ScenarioError, match="named twice"):
        s.laws = ["gvf-sum", "gvf-sum"]
    assert s.laws == ["gvf-sum", "gvf-normalized", "lyapunov"]
    with pytest.raises(cn.ScenarioError, match="not a preset"):
        cn.Scenario.preset("seed-pulsar")
    with pytest.raises(cn.ScenarioError, match="no/such/file.toml: cannot read the file"):
        cn.Scenario.load("no/such/file.toml")


def test_bad_file_names_file_key_and_line(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text(cn.Scenario.preset("seed-pulse").to_toml().replace("g = 1.0", 'g = "fast"'))
    with pytest.raises(cn.ScenarioError) as e:
        cn.Scenario.load(p)
    assert str(p) in str(e.value) and "guidance.g" in str(e.value) and "fast" in str(e.value)


def test_toml_round_trip_and_the_command_line_reads_it(tmp_path, cli):
    s = cn.Scenario.preset("figure8")
    s["guidance.g"] = 1.75
    back = cn.Scenario.from_toml(s.to_toml())
    assert back == s and back["guidance.g"] == 1.75
    p = tmp_path / "f8.toml"
    s.save(p)
    assert cn.Scenario.load(p) == s
    report = cli.json("run", p, "--json", "--duration", "20")
    assert [law["law"] for law in report["laws"]] == s.laws


def test_copy_and_pickle_are_independent():
    s = cn.Scenario.preset("seed-pulse")
    c = s.copy()
    c["guidance.h"] = 3.0
    assert s["guidance.h"] == 1.0
    p = pickle.loads(pickle.dumps(c))
    assert p == c and p["guidance.h"] == 3.0 and p.source == c.source
