"""leeway (the module): scenarios and their parameters, the simulator, run() against the CLI's
trajectory.csv, snapshots, Python controllers, and bad input raising clear exceptions."""

import csv
import math
import os
import pickle
import pydoc
import signal
import subprocess
import threading

import numpy as np
import pytest

import leeway


def short(name="course_control", **extra):
    o = {"run.duration_s": 10}
    o.update(extra)
    return leeway.Simulator(name, o)


# --- scenarios -------------------------------------------------------------------------------------

def test_scenario_parameters_read_and_write_as_attributes():
    sc = leeway.load_scenario("course_control")
    assert sc.wind.from_deg == 310.0
    assert sc.controller.K_p == 3.0e5
    assert sc["run.dt_s"] == 0.01
    assert sc.boat_kind == "wille4dof" and sc.controller_kind == "course_control"
    sc.wind.from_deg = 300
    sc.run.duration_s = 20.5
    assert sc.wind.from_deg == 300 and sc.run.duration_s == 20.5
    assert sc._native.duration_s == 20.5  # the loaded scenario follows
    assert sc.overrides == {"wind.from_deg": "300", "run.duration_s": "20.5"}


def test_a_refused_value_leaves_the_scenario_as_it_was():
    sc = leeway.load_scenario("course_control", {"wind.from_deg": 300})
    with pytest.raises(leeway.InputError) as e:
        sc.wind.from_deg = 1000
    assert sc.wind.from_deg == 300
    err = e.value
    assert isinstance(err, ValueError)
    assert err.key == "wind.from_deg" and err.value == "1000" and err.range == "[-360, 360] deg"
    assert err.file == "--set wind.from_deg=1000"


def test_input_error_from_a_file_names_file_line_key_value_range(tmp_path):
    text = (leeway.load_scenario("course_control").text).replace("speed_10m_mps = 5.0", "speed_10m_mps = 99.0")
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(leeway.InputError) as e:
        leeway.load_scenario(str(path))
    err = e.value
    line = next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith("speed_10m_mps"))
    assert err.file == str(path) and err.line == line and err.column == 17
    assert err.key == "wind.speed_10m_mps" and err.value == "99" and err.range == "[0, 40] m/s"
    assert pickle.loads(pickle.dumps(err)).key == "wind.speed_10m_mps"  # crosses process pools


@pytest.mark.parametrize("overrides, key", [
    ({"wind.bogus": 1}, "wind.bogus"),
    ({"controller.mode": "sideways"}, "controller.mode"),
    ({"run.duration_s": -1}, "run.duration_s"),
    ({"run.dt_s": 0.0}, "run.dt_s"),
])
def test_unknown_keys_and_out_of_range_values_raise_input_error(overrides, key):
    with pytest.raises(leeway.InputError) as e:
        leeway.Simulator("course_control", overrides)
    assert e.value.key == key
    assert key in str(e.value)


def test_unknown_scenario_and_bad_override_types():
    with pytest.raises(leeway.InputError, match="no such file, nor a built-in scenario"):
        leeway.Simulator("no_such_scenario")
    with pytest.raises(ValueError, match="not a finite number"):
        leeway.Simulator("course_control", {"wind.from_deg": float("nan")})
    with pytest.raises(TypeError):
        leeway.Simulator("course_control", {"wind.from_deg": [1, 2]})
    with pytest.raises(TypeError):
        leeway.Simulator(42)


# --- the simulator ------------------------------------------------------------------------------------

def test_run_returns_the_clis_trajectory_columns_and_values(tmp_path, leeway_binary):
    sim = short()
    traj = sim.run()
    subprocess.run([leeway_binary, "run", "course_control", "--set", "run.duration_s=10", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert tuple(header) == leeway.TRAJECTORY_COLUMNS == tuple(traj.columns)
    assert traj.n_rows == len(data) == 101
    for j, name in enumerate(header):
        # the CSV rounds to 3 to 5 decimals; the arrays are not rounded
        np.testing.assert_allclose(traj[name], data[:, j], rtol=0, atol=6e-4, err_msg=name)
    df = traj.to_pandas()
    assert list(df.columns) == header and len(df) == 101


def test_step_reset_and_seeds_are_deterministic():
    a, b = short(), short()
    for s in (a, b):
        s.reset(seed=7)
        for _ in range(200):
            s.step(rudder=0.05, sail=0.6)
    assert np.array_equal(a.state, b.state) and a.seed == 7
    a.reset(seed=8)
    for _ in range(200):
        a.step(rudder=0.05, sail=0.6)
    assert not np.array_equal(a.state, b.state)  # another gust record
    assert a.time == pytest.approx(2.0) and a.step_index == 200
    obs = a.observation
    assert np.array_equal(np.asarray(obs), a.observation_array)
    assert obs.t_s == a.time and list(obs.to_dict()) == list(leeway.OBSERVATION_FIELDS)
    assert a.state_dict["north_m"] == a.state[0] and a.state_fields[0] == "north_m"


def test_step_keeps_the_other_setpoint_and_runs_to_the_end():
    sim = short(**{"run.duration_s": 1})
    sim.step(rudder=0.1, sail=0.4)
    sim.step(rudder=0.2)
    assert sim.command.rudder == 0.2 and sim.command.sail == 0.4
    statuses = [sim.step() for _ in range(200)]
    assert statuses.count("finished") >= 1 and sim.done and sim.time == pytest.approx(1.0)


def test_snapshot_restore_replays_to_the_byte_and_pickles():
    sim = short()
    for _ in range(50):
        sim.step()
    snap = sim.snapshot()
    for _ in range(100):
        sim.step()
    first = sim.state.copy()
    sim.restore(pickle.loads(pickle.dumps(snap)))
    assert sim.step_index == 50
    for _ in range(100):
        sim.step()
    assert np.array_equal(first, sim.state)


def test_restore_refuses_a_snapshot_of_another_boat_or_outside_the_run():
    four, three = short(), short("position_keeping")
    with pytest.raises(ValueError, match="another boat"):
        three.restore(four.snapshot())
    rebuild, (state,) = four.snapshot().__reduce__()
    state = list(state)
    state[0] = 10**9  # a step far past the run's end: the run would never finish
    bad = rebuild(tuple(state))
    with pytest.raises(ValueError, match="outside this run"):
        four.restore(bad)
    assert four.step_index == 0


@pytest.mark.parametrize("protocol", [0, 2, pickle.HIGHEST_PROTOCOL])
def test_every_object_pickles_or_refuses_with_type_error(protocol):
    sim = short()
    sim.step(rudder=0.1, sail=0.2)
    for obj in (sim.snapshot(), sim.observation, sim.command, sim.scenario, leeway.load_scenario("course_control")):
        back = pickle.loads(pickle.dumps(obj, protocol))
        assert type(back) is type(obj)
    assert pickle.loads(pickle.dumps(sim.observation, protocol)).to_dict() == sim.observation.to_dict()
    for obj in (sim, leeway.BatchSimulator("course_control", n=1)):
        with pytest.raises(TypeError, match="cannot pickle"):
            pickle.dumps(obj, protocol)


def test_forces_add_up_per_degree_of_freedom():
    sim = short()
    sim.step(rudder=0.1, sail=0.5)
    f = sim.forces()
    assert "sail_surge_N" in f and "keel_roll_N_m" in f
    assert all(math.isfinite(v) for v in f.values())
    traj = sim.run(forces=True)
    assert "sail_surge_N" in traj and len(traj["sail_surge_N"]) == traj.n_rows


def test_a_python_controller_runs_at_the_control_period():
    calls = []

    def keep(obs):
        calls.append(obs.t_s)
        return (0.0, 0.5)

    sim = leeway.Simulator("course_control", {"run.duration_s": 1, "run.control_dt_s": 0.1}, controller=keep)
    traj = sim.run()
    assert np.allclose(calls, np.arange(0, 1.05, 0.1))
    assert np.all(traj["sail_cmd_deg"][:-1] == pytest.approx(math.degrees(0.5)))
    # back to the scenario's own controller: the same run as a fresh simulator
    sim.set_controller("builtin")
    sim.reset()
    ref = leeway.Simulator("course_control", {"run.duration_s": 1, "run.control_dt_s": 0.1}).run()
    assert np.array_equal(sim.run()["heading_deg"], ref["heading_deg"])


def test_a_controller_object_with_update_and_reset():
    class Bang:
        def __init__(self):
            self.n = 0

        def update(self, obs, dt_s):
            assert dt_s == pytest.approx(0.01)
            self.n += 1
            return leeway.Command(rudder=-0.1 if obs.heading_rad > 0 else 0.1, sail=0.6)

        def reset(self):
            self.n = 0

    c = Bang()
    sim = leeway.Simulator("course_control", {"run.duration_s": 0.5}, controller=c)
    sim.run()
    assert c.n == 51
    sim.reset()
    assert c.n == 0 and sim.controller is c


@pytest.mark.parametrize("returned, match", [
    ((float("nan"), 0.0), "finite"),
    ((1.0,), r"give \(rudder, sail\)"),
    ({"rudder": 0.1}, "exactly the keys"),
    ("ab", r"give \(rudder, sail\)"),
])
def test_a_controller_returning_garbage_raises(returned, match):
    sim = leeway.Simulator("course_control", {"run.duration_s": 0.5}, controller=lambda obs: returned)
    with pytest.raises((ValueError, TypeError), match=match):
        sim.run()


def test_an_exception_in_the_controller_reaches_the_caller():
    def boom(obs):
        raise ZeroDivisionError("mine")

    sim = leeway.Simulator("course_control", {"run.duration_s": 0.5}, controller=boom)
    with pytest.raises(ZeroDivisionError, match="mine"):
        sim.step()


def test_bad_steps_and_resets_raise_clear_errors():
    sim = short()
    with pytest.raises(ValueError, match="finite"):
        sim.step(rudder=float("nan"), sail=0.0)
    with pytest.raises(ValueError, match="finite"):
        sim.step(rudder=0.0, sail=float("inf"))
    with pytest.raises(ValueError, match="the boat's has 10"):
        sim.reset(state=np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        sim.reset(state=np.full(10, np.nan))
    with pytest.raises(ValueError, match="1-D"):
        sim.reset(state=np.zeros((2, 10)))
    with pytest.raises(ValueError, match="multiple of dt"):
        sim.run(record_dt_s=0.015)
    with pytest.raises(ValueError, match=r"seed: -1 is outside the allowed range \[0, 2\^63 - 1\]"):
        sim.reset(seed=-1)
    sim.set_controller(None)
    with pytest.raises(ValueError, match="no controller"):
        sim.step()
    with pytest.raises(ValueError, match="no controller"):
        sim.run()
    with pytest.raises(TypeError):
        sim.set_controller(3)
    assert sim.step(rudder=0.0, sail=0.3) == "running"  # still usable


def test_a_failing_run_reports_why_and_keeps_what_was_recorded():
    # a start heeled past the capsize check fails on the first step
    sim = short()
    state = sim.state.copy()
    state[sim.state_fields.index("roll_rad")] = 3.0
    sim.reset(state=state)
    traj = sim.run()
    assert sim.status == "failed" and sim.failure
    assert traj.n_rows >= 1


def test_ctrl_c_stops_a_long_run():
    # scripted wind: no gust record to synthesise for the long run
    sim = leeway.Simulator("position_keeping", {"run.duration_s": 100000})
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run(record_dt_s=10)
    timer.join()
    assert 0 < sim.time < 100000


def test_help_explains_each_argument_with_its_unit():
    text = pydoc.render_doc(leeway.Simulator, renderer=pydoc.plaintext)
    for needle in ["reset(seed=None, state=None)", "step(rudder=None, sail=None)", "(rad)", "record_dt_s",
                   "overrides", "controller", "control_dt_s"]:
        assert needle in text, needle
    assert "(m/s)" in pydoc.render_doc(leeway.BatchSimulator, renderer=pydoc.plaintext)
    assert "(rad)" in leeway.Observation.heading_rad.__doc__


def test_an_override_key_holding_an_equals_sign_is_refused():
    # {"wind.from_deg=3": 1} was split at its first '=' into wind.from_deg = "3=1"
    with pytest.raises(ValueError, match="holds '='"):
        leeway.Simulator("course_control", {"wind.from_deg=3": 1})
