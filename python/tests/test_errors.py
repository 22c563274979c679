"""Errors raise Python exceptions whose messages are the CLI's, file:line and all."""

import pytest

import freefloat as ff
from conftest import SOURCE, run_cli

SR = SOURCE / "scenarios/planar_space_robot.yaml"


def cli_message(command, *args):
    """What a failing `freefloat COMMAND ARGS...` prints after "freefloat COMMAND: "."""
    result = run_cli(command, *args, check=False)
    prefix = f"freefloat {command}: "
    assert result.returncode != 0 and result.stderr.startswith(prefix), result.stderr
    return result.stderr[len(prefix) :].removesuffix("\n")


def test_exception_classes():
    for error in (ff.ConfigError, ff.UrdfError, ff.PlantError, ff.SimulationError, ff.PropertyError):
        assert issubclass(error, ff.Error)
    assert issubclass(ff.Error, RuntimeError)
    assert issubclass(ff.LimitError, ff.SimulationError)


def test_a_bad_scenario_file_names_its_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"include: {SOURCE}/models/planar_space_robot.yaml\nsimulation:\n  duration: -2\n")
    with pytest.raises(ff.ConfigError) as error:
        ff.load_scenario(bad)
    message = str(error.value)
    assert message.startswith(f"{bad}:3:13: simulation.duration: ")
    assert "; expected " in message
    assert message == cli_message("validate", bad)


def test_a_bad_override_is_the_clis_message():
    with pytest.raises(ff.ConfigError) as error:
        ff.load_scenario(SR, {"simulation.duration": "soon"})
    assert "simulation.duration" in str(error.value)
    assert str(error.value) == cli_message("validate", SR, "--set", "simulation.duration=soon")


def test_a_bad_urdf_names_its_line(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text(
        '<robot name="r">\n  <link name="a"/>\n  <link name="b"/>\n'
        '  <joint name="j" type="revolute">\n    <parent link="a"/><child link="b"/>\n'
        '    <axis xyz="0 0 0"/>\n    <limit lower="0" upper="1" effort="1" velocity="1"/>\n  </joint>\n</robot>\n'
    )
    with pytest.raises(ff.UrdfError) as error:
        ff.load_urdf(str(bad))
    assert str(error.value).startswith(f"{bad}:")
    assert str(error.value) == cli_message("eval", bad)
    with pytest.raises(ValueError, match="orbit"):
        ff.load_urdf(str(bad), root="orbit")


def test_a_diverging_run_raises_simulation_error(tmp_path):
    overrides = {"simulation.duration": 0.5, "simulation.max_energy": 1e-12}
    with pytest.raises(ff.SimulationError) as error:
        ff.run_scenario(SR, overrides)
    assert "past simulation.max_energy" in str(error.value)
    stderr = run_cli("run", SR, "--set", "simulation.duration=0.5", "--set", "simulation.max_energy=1e-12",
                     "--quiet", "--log", tmp_path / "log.csv", check=False).stderr
    assert f"freefloat run: the run diverged {error.value}" in stderr


# Joint 1 driven past its end stop, and its input held at saturation.
PAST_THE_STOP = {"simulation.duration": 2, "inputs.V:sr_joint1.excitation.sine.amplitude": 50}


def cli_run_stderr(tmp_path, overrides):
    sets = [arg for key, value in overrides.items() for arg in ("--set", f"{key}={value}")]
    return run_cli("run", SR, *sets, "--quiet", "--log", tmp_path / "log.csv", check=False).stderr


def test_a_limit_under_on_limit_stop_raises_limit_error(tmp_path):
    with pytest.raises(ff.LimitError) as error:
        ff.run_scenario(SR, PAST_THE_STOP)
    assert "past its upper limit" in str(error.value)
    assert f"freefloat run: stopped at a limit {error.value};" in cli_run_stderr(tmp_path, PAST_THE_STOP)


def test_limits_under_on_limit_warn_are_warnings(tmp_path):
    overrides = dict(PAST_THE_STOP, **{"simulation.on_limit": "warn"})
    with pytest.warns(RuntimeWarning) as warnings:
        ff.run_scenario(SR, overrides, signals=["/time"])
    cli = [line[len("WARNING: ") :] for line in cli_run_stderr(tmp_path, overrides).splitlines()
           if line.startswith("WARNING: ")]
    assert [str(w.message) for w in warnings] == cli and len(cli) == 2


def test_a_lua_error_stops_the_run_with_callback_error(tmp_path):
    (tmp_path / "late.lua").write_text('function on_tick(t)\n  if t >= 0.05 then error("too late") end\nend\n')
    scenario = tmp_path / "scripted.yaml"
    scenario.write_text(f"include: {SR}\nscript: late.lua\nsimulation: {{duration: 0.2}}\nlog: {{file: ''}}\n")
    with pytest.raises(ff.CallbackError) as error:
        ff.run_scenario(scenario)
    assert "late.lua:2: too late" in str(error.value)
    stderr = run_cli("run", scenario, "--quiet", check=False).stderr
    assert f"by an error: {error.value}\n" in stderr
