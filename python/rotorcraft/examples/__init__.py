"""Built-in example cases (YAML files next to this module).

>>> import rotorcraft as rc
>>> rc.examples.names()[:3]
['model_rotor', 'model_rotor_linear_inflow', 'model_rotor_prescribed_wake']
>>> case = rc.load_case(rc.examples.load("caradonna_tung"))
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..case import CaseError, read_yaml

__all__ = ["default_name", "description", "load", "names", "path"]

_FOLDER = Path(__file__).resolve().parent

# name -> one-line description (the YAML files hold the sources and assumptions).
_EXAMPLES: dict[str, str] = {
    "model_rotor": "four-bladed articulated model rotor in a wind tunnel, mu = 0.15, trimmed to "
    "CT/sigma = 0.08 and beta1c = 0 (seed Part II section 4)",
    "model_rotor_linear_inflow": "the model rotor with linear inflow instead of uniform",
    "model_rotor_prescribed_wake": "the model rotor with a rigid prescribed vortex wake instead "
    "of uniform inflow",
    "caradonna_tung": "Caradonna & Tung (1981) two-bladed hover rotor at 8 deg collective, "
    "1250 rpm",
    "caradonna_tung_wake": "the Caradonna-Tung rotor with the Kocurek-Tangler prescribed vortex "
    "wake",
    "hingeless_blade": "four-bladed hingeless rotor with an elastic blade section table, for the "
    "blade modes and fan plot (assumed representative values)",
    "ground_resonance": "four-bladed articulated rotor with lag hinges and dampers on an x-y "
    "support: Coleman ground resonance (rotorcraft stability; assumed values)",
    "seed_ground_resonance": "three-bladed hingeless model rotor on a gimbal (seed Part II "
    "section 4): ground resonance with body pitch and roll (body data assumed)",
    "uh60a": "UH-60A-like single main rotor and tail rotor helicopter in free flight (GenHel "
    "geometry and inertia; airframe tables partly assumed: docs/examples/uh60a.md)",
    "tandem": "tandem helicopter with two counter-rotating UH-60A-like rotors, rear-rotor "
    "interference (layout, mass and interference factors assumed)",
    "coaxial": "coaxial helicopter with two counter-rotating UH-60A-like rotors 0.18 R apart, "
    "the lower in the upper's wake, yaw by differential collective (layout and mass assumed)",
    "side_by_side": "side-by-side helicopter with two counter-rotating UH-60A-like rotors on "
    "outriggers, roll by differential collective (layout, mass and inertia assumed)",
    "tiltrotor": "XV-15-like tiltrotor with a wing, nacelle angle from helicopter to airplane mode "
    "(aircraft.nacelle_angle_deg; published XV-15 sizes, the rest assumed)",
}


def names() -> list[str]:
    """Names of the built-in cases, the default first."""
    return list(_EXAMPLES)


def default_name() -> str:
    """The case ``rotorcraft run`` solves when given none."""
    return "model_rotor"


def _check(name: str) -> str:
    if name not in _EXAMPLES:
        raise CaseError(
            f"example: got {name!r}; expected one of: {', '.join(_EXAMPLES)}", "example"
        )
    return name


def description(name: str) -> str:
    """One line describing the example."""
    return _EXAMPLES[_check(name)]


def path(name: str) -> Path:
    """The example's YAML file."""
    return _FOLDER / f"{_check(name)}.yaml"


def load(name: str) -> dict[str, Any]:
    """The example case as a dict (a fresh copy; pass it to ``rotorcraft.load_case``)."""
    file = path(name)
    return read_yaml(file.read_text(encoding="utf-8"), str(file))
