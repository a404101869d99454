"""Leeway from Python: autonomous sailboat simulation and control (NumPy first).

    import leeway
    sim = leeway.Simulator("course_control", {"run.duration_s": 60})
    traj = sim.run()                       # {column: array}, trajectory.csv's names and units
    sim.reset(seed=2)
    while sim.step(rudder=0.05, sail=0.6) == "running":
        obs = sim.observation              # SI units, radians

Modules: leeway.gym (Gymnasium-compatible environments), leeway.spaces (Box spaces when
Gymnasium is absent); leeway.sweep() runs parameter sweeps on any concurrent.futures executor.
See docs/python.md.
"""

from . import _leeway, spaces
from ._errors import InputError
from ._leeway import (
    OBSERVATION_FIELDS,
    TRAJECTORY_COLUMNS,
    BatchSimulator,
    Command,
    NativeScenario,
    Observation,
    Referee,
    Simulator,
    Snapshot,
    boat_models,
    builtin_scenarios,
    controllers,
)
from ._scenario import Scenario, load_scenario, parse_scenario
from ._sweep import SweepResult, sweep
from ._trajectory import Trajectory

__version__ = _leeway.__version__

__all__ = [
    "BatchSimulator", "Command", "InputError", "NativeScenario", "OBSERVATION_FIELDS", "Observation",
    "Referee", "Scenario", "Simulator", "Snapshot", "SweepResult", "TRAJECTORY_COLUMNS", "Trajectory",
    "boat_models", "builtin_scenarios", "controllers", "load_scenario", "parse_scenario", "sweep",
]
