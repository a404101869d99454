"""leeway.BatchSimulator: boat k is, bit for bit, the single simulator of boat k's seed, start and
wind; arrays in and out have the documented shapes; bad arrays raise before any boat moves."""

import math

import numpy as np
import pytest

import leeway

GUSTY_3DOF = """
[run]
duration_s = 3.0
dt_s = 0.01
control_dt_s = 0.05
record_dt_s = 0.1
[boat]
model = "melin3dof"
preset = "viel2018"
[initial]
heading_deg = 270.0
[wind]
model = "norsok"
speed_10m_mps = 6.0
from_deg = 270.0
gusts = true
[controller]
type = "open_loop"
sail_deg = 30.0
"""


def commands_at(i, n):
    k = np.arange(n)
    return np.stack([0.1 * np.sin(0.3 * i + k), 0.3 + 0.2 * np.cos(0.1 * i * (k + 1))], axis=1)


@pytest.mark.parametrize("which", ["4dof", "3dof"])
def test_boat_k_is_the_single_run_of_its_seed_bit_for_bit(which):
    if which == "4dof":
        sc = leeway.load_scenario("course_control", {"run.duration_s": 3, "run.control_dt_s": 0.05})
    else:
        sc = leeway.parse_scenario(GUSTY_3DOF)
    seeds = [5, 17, 29, 41, 53]
    base_from = 270 if which == "3dof" else 310
    speeds, froms = [5, 5, 3, 5, 5], [base_from] * 2 + [300] * 3
    batch = leeway.BatchSimulator(sc, seeds=seeds, wind_speed_mps=speeds, wind_from_deg=froms)
    start = batch.states()[4].copy()
    start[0] += 2.0  # boat 4 starts 2 m further north
    batch.reset_boat(4, state=start)
    # The singles: the same scenario with boat k's seed, wind and start, stepped alone.
    singles = []
    for k, seed in enumerate(seeds):
        o = {"wind.speed_10m_mps": speeds[k], "wind.from_deg": froms[k]}
        if which == "4dof":
            o.update({"run.duration_s": 3, "run.control_dt_s": 0.05})
            s = leeway.Simulator("course_control", o)
        else:
            s = leeway.Simulator(leeway.parse_scenario(GUSTY_3DOF, o))
        s.reset(seed=seed, state=start if k == 4 else None)
        singles.append(s)
    i = 0
    while not batch.all_done:
        c = commands_at(i, len(seeds))
        batch.step(c)
        for k, s in enumerate(singles):
            s.step(rudder=c[k, 0], sail=c[k, 1])
        obs, st = batch.observations(), batch.states()
        for k, s in enumerate(singles):
            assert obs[k].tobytes() == s.observation_array.tobytes(), (k, i)
            assert st[k].tobytes() == s.state.tobytes(), (k, i)
        i += 1
    assert i == round(3 / 0.05) + 1
    assert len(set(obs[:, 1])) == len(seeds)  # the boats differ
    assert np.all(batch.statuses() == 1)


def test_shapes_seeds_and_the_builtin_controller():
    b = leeway.BatchSimulator("course_control", {"run.duration_s": 1}, n=3)
    assert len(b) == 3 and b.seeds() == [1, 2, 3]
    assert b.observations().shape == (3, len(leeway.OBSERVATION_FIELDS))
    assert b.states().shape == (3, 10) and b.commands().shape == (3, 2)
    out = np.empty((3, 20))
    assert b.observations(out) is not None and np.array_equal(out, b.observations())
    while not b.all_done:
        b.step()
    single = leeway.Simulator("course_control", {"run.duration_s": 1})
    single.reset(seed=2)
    single.run()
    assert b.observations()[1].tobytes() == single.observation_array.tobytes()
    assert set(b.forces(0)) == set(single.forces())


def test_bad_arrays_raise_before_any_boat_moves():
    b = leeway.BatchSimulator("position_keeping", {"run.duration_s": 1}, n=4)
    for bad, match in [(np.zeros((3, 2)), r"\(4, 2\) needed"), (np.zeros(8), r"\(4, 2\) needed"),
                       (np.zeros((4, 2, 1)), r"\(4, 2\) needed"), ([["a", "b"]] * 4, "not convertible"),
                       (np.array([[0, 0], [0, np.nan], [0, 0], [0, 0]]), "finite")]:
        with pytest.raises(ValueError, match=match):
            b.step(bad)
    assert np.all(b.times() == 0.0)
    with pytest.raises(ValueError, match="out must be"):
        b.observations(np.empty((4, 19)))
    with pytest.raises(ValueError, match="out must be"):
        b.observations(np.empty((4, 20), dtype=np.float32))
    with pytest.raises(ValueError, match=r"\(4, 6\) needed"):
        leeway.BatchSimulator("position_keeping", n=4, initial_states=np.zeros((4, 5)))
    with pytest.raises(ValueError, match="one per boat"):
        leeway.BatchSimulator("position_keeping", n=4, wind_speed_mps=[1, 2])
    with pytest.raises(leeway.InputError, match="outside the allowed range"):
        leeway.BatchSimulator("position_keeping", n=2, wind_speed_mps=100.0)
    with pytest.raises(ValueError, match="n >= 1"):
        leeway.BatchSimulator("position_keeping", n=0)
    with pytest.raises(IndexError):
        b.reset_boat(9)
    with pytest.raises(ValueError, match="not a string"):
        leeway.BatchSimulator("position_keeping", seeds="ab")
    with pytest.raises(ValueError, match="not an integer"):
        leeway.BatchSimulator("position_keeping", seeds=[1, "x"])
    with pytest.raises(ValueError, match="finite"):
        b.reset_boat(0, wind_speed_mps=float("nan"))
    with pytest.raises(ValueError, match="more than"):
        leeway.BatchSimulator("position_keeping", n=10**7)
    with pytest.raises(ValueError, match=r"-2 is outside the allowed range \[0, 2\^63 - 1\]"):
        leeway.BatchSimulator("position_keeping", seeds=[1, -2])
    # the loader's range for run.seed everywhere a seed is given
    with pytest.raises(ValueError, match=r"9223372036854775813 is outside the allowed range"):
        leeway.BatchSimulator("position_keeping", seeds=np.array([2**63 + 5], dtype=np.uint64))
    with pytest.raises(ValueError, match=r"reset_boat: seed: 18446744073709551615 is outside"):
        b.reset_boat(0, seed=2**64 - 1)
    with pytest.raises(ValueError, match=r"reset: seed: -1 is outside"):
        leeway.Simulator("position_keeping").reset(seed=-1)
    with pytest.raises(ValueError, match=r"reset: seed: 1.5 is not an integer"):
        leeway.Simulator("position_keeping").reset(seed=1.5)
    # a number given for every boat is checked as an array's entries are (NaN used to mean
    # "the scenario's wind" silently), and a range error names the boat and the caller's unit
    with pytest.raises(ValueError, match="wind_speed_mps = nan is not finite"):
        leeway.BatchSimulator("course_control", n=2, wind_speed_mps=float("nan"))
    with pytest.raises(ValueError, match="wind_from_deg = inf is not finite"):
        leeway.BatchSimulator("course_control", n=2, wind_from_deg=float("inf"))
    with pytest.raises(leeway.InputError, match=r"boat 2: wind_speed_mps = -5 is outside the allowed range \[0, 40\]"):
        leeway.BatchSimulator("course_control", n=3, wind_speed_mps=[5, 6, -5])
    with pytest.raises(leeway.InputError, match=r"boat 1: wind_from_deg = 1e\+20 is outside the allowed range \[-360, 360\] deg"):
        leeway.BatchSimulator("course_control", n=2, wind_from_deg=[0, 1e20])
    b.step(np.zeros((4, 2)))
    assert np.all(b.times() == pytest.approx(0.01))


def test_reset_boat_leaves_the_others():
    b = leeway.BatchSimulator("position_keeping", {"run.duration_s": 2}, n=3)
    for _ in range(20):
        b.step(np.full((3, 2), 0.2))
    before = b.times()
    b.reset_boat(1, seed=77, wind_from_deg=250.0)
    after = b.times()
    assert after[1] == 0.0 and after[0] == before[0] == after[2]
    assert b.seeds()[1] == 77
    assert b.observations()[1, leeway.OBSERVATION_FIELDS.index("true_wind_from_rad")] == pytest.approx(math.radians(250))
