"""Scenario runs from Python: signals as numpy arrays sampled as the CLI's log samples them,
the free-floating SR's momentum, overrides as a dict, and the GIL released while it runs."""

import csv
import sys
import threading
import time

import numpy as np
import pytest

import freefloat as ff
from conftest import SOURCE, run_cli

SR = SOURCE / "scenarios/planar_space_robot.yaml"


def test_free_floating_space_robot_keeps_zero_momentum():
    signals = ff.run_scenario(SR, overrides={"simulation.duration": 2.0}, signals=["/sr/momentum/**"])
    assert list(signals)[0] == "time"
    assert set(signals) == {
        "time",
        "/sr/momentum/linear/x",
        "/sr/momentum/linear/y",
        "/sr/momentum/linear/z",
        "/sr/momentum/angular/x",
        "/sr/momentum/angular/y",
        "/sr/momentum/angular/z",
    }
    # The scenario's log period, 0.01 s, from 0 to 2 s inclusive.
    np.testing.assert_allclose(signals["time"], np.arange(201) * 0.01, atol=1e-12)
    for path, x in signals.items():
        assert x.dtype == np.float64 and x.shape == (201,), path
        if path != "time":
            assert np.max(np.abs(x)) < 1e-10, path  # the file says ~1e-12 after 10 s


def test_signals_are_the_cli_log(tmp_path):
    log = tmp_path / "log.csv"
    run_cli("run", SR, "--set", "simulation.duration=0.3", "--log", log, "--quiet")
    with open(log, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    scenario = ff.load_scenario(SR, {"simulation.duration": 0.3})
    assert scenario.log_signals == ["/q/**", "/sr/momentum/**", "/energy/*", "/u/**"]
    signals = ff.run(scenario)  # the scenario's own signals and period
    assert [name.split("[")[0] for name in header] == ["time", *list(signals)[1:]]
    for k, name in enumerate(signals):
        np.testing.assert_array_equal(signals[name], values[:, k], err_msg=name)


def test_period_zero_records_every_tick_and_units():
    scenario = ff.load_scenario(SR, ["simulation.duration=0.05"])
    signals = ff.run(scenario, signals="/energy/total", period=0)
    assert len(signals["time"]) == 51
    units = ff.signal_units(scenario)
    assert units["/energy/total"] == "J" and units["/time"] == "s"
    assert scenario.root == "planar" and scenario.duration == 0.05 and scenario.control_period == 0.001
    assert scenario.model.nv == 8 or scenario.model.nv == len(ff.run(scenario, "/v/**", 0.05)) - 1
    with pytest.raises(ValueError, match="signals: '/nothing/\\*\\*' matches no signal"):
        ff.run(scenario, signals=["/nothing/**"])


def test_overrides_as_a_dict_take_yaml_values():
    scenario = ff.load_scenario(
        SR,
        {
            "simulation.duration": 1,
            "simulation.integrator": "rk4",
            "simulation.step": 1e-3,
            "log.signals": ["/q/**"],
        },
    )
    assert scenario.duration == 1.0
    assert scenario.log_signals == ["/q/**"]


def test_the_gil_is_released_while_it_runs():
    # No forced switches: the worker's run gives the GIL up only where it releases it, and
    # this loop only in sleep(0). The run calls progress() (with the GIL) at each row; this
    # thread's count can only move between two calls if the run let it go in between.
    count = 0
    seen = []
    done = threading.Event()

    def work():
        try:
            ff.run_scenario(
                SR, {"simulation.duration": 1.0}, signals=["/time"], progress=lambda t: seen.append(count)
            )
        finally:
            done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        while not done.is_set():
            count += 1
            time.sleep(0)
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert len(seen) == 101
    assert any(b > a for a, b in zip(seen, seen[1:]))


def test_an_error_in_progress_ends_the_run():
    def progress(t):
        if t >= 0.1:
            raise KeyboardInterrupt(f"stopped at {t:.2f} s")

    with pytest.raises(KeyboardInterrupt, match="stopped at 0.10 s"):
        ff.run_scenario(SR, {"simulation.duration": 1.0}, signals=["/time"], progress=progress)
