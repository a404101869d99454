# Type stubs of leeway's compiled part (leeway._leeway). Units: SI and radians unless a name says
# otherwise (_deg, _dps); run() returns trajectory.csv's columns with trajectory.csv's units.
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
OBSERVATION_FIELDS: tuple[str, ...]  # the 20 fields of Observation, in array order
TRAJECTORY_COLUMNS: tuple[str, ...]  # trajectory.csv's column names

Overrides = Optional[Union[Mapping[str, Union[float, int, bool, str]], Sequence[str]]]
ControllerLike = Union[None, str, Callable[["Observation"], Any], Any]
ScenarioLike = Union[str, "NativeScenario", Any]  # a built-in name, a path, or a leeway.Scenario

class Command:
    rudder: float  # desired rudder angle (rad), + turns the boat to port
    sail: float  # desired boom angle (rad), + to port
    def __init__(self, rudder: float = 0.0, sail: float = 0.0) -> None: ...

class Observation:
    t_s: float  # time (s)
    north_m: float  # position north (m)
    east_m: float  # position east (m)
    heading_rad: float  # heading, clockwise from north (rad)
    course_rad: float  # course over ground, clockwise from north (rad)
    speed_over_ground_mps: float  # (m/s)
    surge_mps: float  # forward body velocity over ground (m/s)
    surge_accel_mps2: float  # its rate of change (m/s^2)
    sway_mps: float  # body velocity over ground to starboard (m/s)
    surge_water_mps: float  # forward speed through the water (m/s)
    sway_water_mps: float  # sideways speed through the water (m/s)
    roll_rad: float  # heel, + to starboard (rad)
    roll_rate_rps: float  # (rad/s)
    yaw_rate_rps: float  # (rad/s)
    apparent_wind_speed_mps: float  # (m/s)
    apparent_wind_angle_rad: float  # where it comes from, off the bow, + starboard (rad)
    true_wind_speed_mps: float  # (m/s)
    true_wind_from_rad: float  # where it comes from, clockwise from north (rad)
    rudder_rad: float  # rudder position (rad)
    sail_rad: float  # boom position (rad)
    def to_numpy(self) -> npt.NDArray[np.float64]: ...  # shape (20,), order OBSERVATION_FIELDS
    def to_dict(self) -> dict[str, float]: ...
    def __array__(self, dtype: Any = None, copy: Any = None) -> npt.NDArray[np.float64]: ...

class NativeScenario:
    source: str
    name: str
    text: str
    overrides: list[str]
    seed: int
    boat_kind: str
    controller_kind: str
    duration_s: float  # (s)
    dt_s: float  # integration step (s)
    control_dt_s: float  # control period (s)
    record_dt_s: float  # recording period (s)

class Snapshot:
    step: int  # k: t = t0 + k dt
    seed: int

class Simulator:
    def __init__(self, scenario: ScenarioLike = "course_control", overrides: Overrides = None,
                 controller: ControllerLike = None) -> None: ...
    def reset(self, seed: Optional[int] = None, state: Optional[npt.ArrayLike] = None) -> None: ...
    def step(self, rudder: Optional[float] = None, sail: Optional[float] = None) -> str: ...  # rad
    def advance_to(self, t_s: float) -> str: ...
    def run(self, record_dt_s: Optional[float] = None, forces: bool = False) -> dict[str, npt.NDArray[np.float64]]: ...
    def snapshot(self) -> Snapshot: ...
    def restore(self, snapshot: Snapshot) -> None: ...
    def forces(self) -> dict[str, float]: ...  # PART_DOF_UNIT: N or N_m
    def set_controller(self, controller: ControllerLike) -> None: ...
    controller: Any
    observation: Observation
    observation_array: npt.NDArray[np.float64]  # (20,)
    state: npt.NDArray[np.float64]  # order state_fields
    state_dict: dict[str, float]
    state_fields: list[str]
    command: Command
    time: float  # (s)
    step_index: int
    end_time: float  # (s)
    status: str  # "running" | "finished" | "failed"
    done: bool
    failure: str
    failure_time: float  # (s)
    seed: int
    boat_kind: str
    dt_s: float
    control_dt_s: float
    record_dt_s: float
    scenario: NativeScenario

class Referee:
    def __init__(self, scenario: ScenarioLike, overrides: Overrides = None) -> None: ...
    def add(self, observation: Observation) -> None: ...
    def score(self) -> dict[str, Any]: ...  # summary.json's "mission" block
    def describe(self) -> str: ...
    done: bool
    mission: dict[str, Any]  # task, legs, acceptance_radius_m, station, area, no_go_deg, ...

class BatchSimulator:
    def __init__(self, scenario: ScenarioLike, overrides: Overrides = None, n: Optional[int] = None,
                 seeds: Optional[Sequence[int]] = None, initial_states: Optional[npt.ArrayLike] = None,
                 wind_speed_mps: Optional[npt.ArrayLike] = None, wind_from_deg: Optional[npt.ArrayLike] = None) -> None: ...
    def __len__(self) -> int: ...
    def step(self, commands: Optional[npt.ArrayLike] = None) -> None: ...  # (N, 2) rad
    def reset(self) -> None: ...
    def reset_boat(self, k: int, seed: Optional[int] = None, state: Optional[npt.ArrayLike] = None,
                   wind_speed_mps: Optional[float] = None, wind_from_deg: Optional[float] = None) -> None: ...
    def observations(self, out: Optional[npt.NDArray[np.float64]] = None) -> npt.NDArray[np.float64]: ...  # (N, 20)
    def states(self, out: Optional[npt.NDArray[np.float64]] = None) -> npt.NDArray[np.float64]: ...
    def commands(self) -> npt.NDArray[np.float64]: ...  # (N, 2) rad
    def times(self) -> npt.NDArray[np.float64]: ...  # (N,) s
    def statuses(self) -> npt.NDArray[np.int8]: ...  # 0 running, 1 finished, 2 failed
    def failure(self, k: int) -> str: ...
    def forces(self, k: int) -> dict[str, float]: ...
    def seeds(self) -> list[int]: ...
    all_done: bool
    state_fields: list[str]
    dt_s: float
    control_dt_s: float
    duration_s: float
    has_controller: bool

def builtin_scenarios() -> list[str]: ...
def boat_models() -> list[str]: ...
def controllers() -> list[str]: ...
