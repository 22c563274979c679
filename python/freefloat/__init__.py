"""freefloat: space robots on lab testbeds, from Python (docs/python.md).

The dynamics (load_urdf, Model, Data, aba, crba, rnea, ...) and the errors come from the
compiled module; this layer adds what is easier in Python: the shipped data folder. numpy is imported by the
compiled part when an array first crosses, so `import freefloat` works without it.
"""

import os as _os
import pathlib as _pathlib

from ._freefloat import (  # noqa: F401 (re-exported)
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
    RunHookError,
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
)
from . import _freefloat

# Shown as freefloat.ConfigError, freefloat.Model, ... (the compiled module is an implementation detail).
for _type in (ConfigError, Data, Error, IntegrationError, LimitError, LogError, Model, ModelError, PlantError,
              PropertyError, RunHookError, SimulationError, UrdfCompositionError, UrdfError):
    _type.__module__ = __name__
del _type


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


__all__ = [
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
    "RunHookError",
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
    "load_urdf",
    "load_urdf_string",
    "momentum",
    "nonlinear_effects",
    "passive_forces",
    "potential_energy",
    "rnea",
]
