"""freefloat: space robots on lab testbeds, from Python (docs/python.md).

The dynamics (load_urdf, Model, Data, aba, crba, rnea, ...) and the errors come from the
compiled module; this layer adds what is easier in Python: overrides as a dict, the shipped
data folder, and a campaign's summary.json read back as a dict. numpy is imported by the
compiled part when an array first crosses, so `import freefloat` works without it.
"""

import json as _json
import os as _os
import pathlib as _pathlib
import tempfile as _tempfile

from ._freefloat import (  # noqa: F401 (re-exported)
    CallbackError,
    ConfigError,
    Data,
    Error,
    IntegrationError,
    LimitError,
    LogError,
    Model,
    ModelError,
    PlantError,
    PropertyError,
    Scenario,
    SimulationError,
    UrdfCompositionError,
    UrdfError,
    __version__,
    aba,
    center_of_mass,
    center_of_mass_jacobian,
    crba,
    frame_jacobian,
    frame_placement,
    generalized_gravity,
    joint_jacobians,
    kinetic_energy,
    load_urdf,
    load_urdf_string,
    momentum,
    nonlinear_effects,
    passive_forces,
    potential_energy,
    rnea,
    signal_units,
)
from . import _freefloat

# Shown as freefloat.ConfigError, freefloat.Model, ... (the compiled module is an implementation detail).
for _type in (CallbackError, ConfigError, Data, Error, IntegrationError, LimitError, LogError, Model, ModelError,
              PlantError, PropertyError, Scenario, SimulationError, UrdfCompositionError, UrdfError):
    _type.__module__ = __name__
del _type

_CAMPAIGN_FILES = {
    "planar": "planar_campaign.yaml",
    "planar-lab": "planar_lab.yaml",
    "spatial": "spatial_campaign.yaml",
}


def _is_source_tree(folder):
    cmake = folder / "CMakeLists.txt"
    return (
        (folder / "experiments").is_dir()
        and (folder / "models").is_dir()
        and cmake.is_file()
        and "project(freefloat" in cmake.read_text(errors="replace")
    )


def data_directory():
    """The folder of the shipped models/, scenarios/ and experiments/.

    FREEFLOAT_DATA_DIR when set, else the freefloat source tree this module was built in
    (found from the module's own path, as the CLI finds it from its binary's).
    """
    env = _os.environ.get("FREEFLOAT_DATA_DIR")
    if env:
        folder = _pathlib.Path(env).absolute()
        if not folder.is_dir():
            raise Error(
                f"FREEFLOAT_DATA_DIR={env} is not a directory; expected the folder holding "
                "models/, scenarios/ and experiments/"
            )
        return folder
    here = _pathlib.Path(__file__).resolve().parent
    for folder in [here, *here.parents]:
        if _is_source_tree(folder):
            return folder
    raise Error(
        f"cannot find the shipped models/, scenarios/ and experiments/ above {here}; "
        "set FREEFLOAT_DATA_DIR to the folder that holds them"
    )


def data_path(relative):
    """A shipped file: data_path("scenarios/planar_space_robot.yaml")."""
    return data_directory() / relative


def _yaml_value(value):
    # What `--set KEY=VALUE` would say: scalars as YAML reads them, lists and maps as JSON
    # (which YAML reads too).
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, (str, _os.PathLike)):
        return _os.fspath(value)
    if value is None:
        return "null"
    return _json.dumps(value)


def _overrides(overrides):
    """{"simulation.duration": 2} or ["simulation.duration=2"] -> ["simulation.duration=2"]."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{key}={_yaml_value(value)}" for key, value in overrides.items()]
    if isinstance(overrides, str):
        raise TypeError("overrides: expected a dict {key.path: value} or a list of 'key.path=value'")
    return [str(item) for item in overrides]


def load_scenario(path, overrides=None):
    """Loads SCENARIO.yaml with its includes, then applies the overrides in order.

    overrides: {"simulation.duration": 2, ...} (each as `freefloat run --set`). Raises
    ConfigError ("FILE:LINE:COL: key: problem; expected WHAT") or UrdfError.
    """
    return _freefloat._load_scenario(_os.fspath(path), _overrides(overrides))


def run(scenario, signals=None, period=None, progress=None):
    """Runs a Scenario; returns {"time": array, "/signal/path": array, ...} (numpy float64).

    signals: property globs (docs/properties.md), default the scenario's log.signals (all
    when it has none); period: s between rows, default its log.period (0: every tick).
    progress(t) is called at each row. The GIL is released while it runs. Limits crossed
    under simulation.on_limit: warn are RuntimeWarnings; a run that diverges raises
    SimulationError (LimitError at a limit under on_limit: stop).
    """
    if isinstance(signals, str):
        signals = [signals]
    return _freefloat._run(scenario, None if signals is None else list(signals), period, progress)


def run_scenario(path, overrides=None, signals=None, period=None, progress=None):
    """load_scenario(path, overrides), then run(): `freefloat run SCENARIO --set ...` in memory."""
    return run(load_scenario(path, overrides), signals=signals, period=period, progress=progress)


def run_campaign(
    name="planar",
    file=None,
    overrides=None,
    only=None,
    jobs=None,
    out=None,
    figures=False,
    figure_format="svg",
):
    """Runs a campaign as `freefloat campaign NAME` does; returns its summary.json as a dict.

    name: planar, planar-lab (returns lab.json) or spatial. file: the campaign (or lab) file,
    default the shipped one. overrides: as `--set`, e.g. {"duration": 0.2}. only (planar):
    set numbers. jobs: threads, default the cores. out: the report folder (kept); default a
    temporary one, removed. figures: run gnuplot on the figures' scripts. The GIL is released
    while it runs.
    """
    if name not in _CAMPAIGN_FILES:
        raise ValueError(f"campaign '{name}'; expected planar, planar-lab or spatial")
    if file is None:
        file = data_directory() / "experiments" / _CAMPAIGN_FILES[name]
    if jobs is None:
        jobs = _os.cpu_count() or 1
    result = "lab.json" if name == "planar-lab" else "summary.json"
    args = (name, _os.path.abspath(file), _overrides(overrides), list(only or []), int(jobs))
    if out is not None:
        _freefloat._run_campaign(*args, _os.path.abspath(out), figures, figure_format)
        return _json.loads((_pathlib.Path(out) / result).read_text())
    with _tempfile.TemporaryDirectory(prefix="freefloat-campaign-") as tmp:
        report = _pathlib.Path(tmp) / "report"
        _freefloat._run_campaign(*args, str(report), figures, figure_format)
        return _json.loads((report / result).read_text())


__all__ = [
    "CallbackError",
    "ConfigError",
    "Data",
    "Error",
    "IntegrationError",
    "LimitError",
    "LogError",
    "Model",
    "ModelError",
    "PlantError",
    "PropertyError",
    "Scenario",
    "SimulationError",
    "UrdfCompositionError",
    "UrdfError",
    "__version__",
    "aba",
    "center_of_mass",
    "center_of_mass_jacobian",
    "crba",
    "data_directory",
    "data_path",
    "frame_jacobian",
    "frame_placement",
    "generalized_gravity",
    "joint_jacobians",
    "kinetic_energy",
    "load_scenario",
    "load_urdf",
    "load_urdf_string",
    "momentum",
    "nonlinear_effects",
    "passive_forces",
    "potential_energy",
    "rnea",
    "run",
    "run_campaign",
    "run_scenario",
    "signal_units",
]
