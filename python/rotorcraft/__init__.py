"""rotorcraft: comprehensive rotorcraft analysis (C++20 core, Python front end).

Quick start::

    import rotorcraft as rc
    case = rc.load_case(rc.examples.load("model_rotor"))
    solution = rc.trim(case)
    print(solution.summary()["beta1s_deg"])

Case files are described in docs/case-format.md.
"""

from __future__ import annotations

from importlib import metadata as _metadata

from . import _core as _core
from . import examples, inputs, wake
from .analysis import solve, trim
from .case import Case, CaseError, load_case
from .drive_train import DriveTrainModel, drive_train
from .flight_dynamics import FlightDynamics, TrimFailedError, flight_dynamics
from .modes import BladeModes, fan_plot, modes
from .solution import Solution
from .stability import StabilityResult, stability
from .sweep import sweep
from .sweep_results import load_sweep, save_sweep
from .transient import transient
from .vibration import AirframeVibration, airframe_vibration

try:
    __version__ = _metadata.version("rotorcraft")
except _metadata.PackageNotFoundError:  # running from a source tree
    __version__ = "0+unknown"

__all__ = [
    "AirframeVibration",
    "BladeModes",
    "Case",
    "CaseError",
    "DriveTrainModel",
    "FlightDynamics",
    "Solution",
    "StabilityResult",
    "TrimFailedError",
    "__version__",
    "airframe_vibration",
    "drive_train",
    "examples",
    "fan_plot",
    "inputs",
    "flight_dynamics",
    "load_case",
    "load_sweep",
    "modes",
    "save_sweep",
    "solve",
    "stability",
    "sweep",
    "transient",
    "trim",
    "wake",
]


def __getattr__(name: str):  # lazy: rc.plots imports matplotlib only when it is used
    if name == "plots":
        import importlib

        return importlib.import_module(".plots", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
