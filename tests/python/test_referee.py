"""leeway.Referee: the competition tasks scored from Python as `leeway run` scores them."""

import json
import math
import pickle
import subprocess

import pytest

import leeway


def judged_run(scenario, controller=None):
    """Steps the scenario's boat one control period at a time, the referee watching each one, as
    `leeway run` does; stops where it stops (the task done, or the run's end)."""
    sim = leeway.Simulator(scenario, controller=controller)
    ref = leeway.Referee(scenario)
    ref.add(sim.observation)
    k = 0
    while not ref.done:
        k += 1
        status = sim.advance_to(k * sim.control_dt_s)
        ref.add(sim.observation)
        if status != "running":
            break
    return ref


@pytest.mark.parametrize("task", ["fleet_race", "wrsc_station_keeping"])
def test_the_score_is_the_cli_summary(task, leeway_binary, tmp_path):
    sc = leeway.load_scenario(task, {"run.seed": 2})
    subprocess.run([leeway_binary, "run", task, "--set", "run.seed=2", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    want = json.loads((tmp_path / "summary.json").read_text())["mission"]
    ref = judged_run(sc)
    assert ref.score() == want
    assert ref.score()["completed"]
    assert ref.describe() == str(ref)


def test_a_controller_that_only_circles_does_not_finish_the_race():
    # The case that must fail: hard over and sheeted in, the boat turns in circles near the start.
    sc = leeway.load_scenario("fleet_race", {"run.duration_s": 120})
    ref = judged_run(sc, controller=lambda obs: (0.5, 0.3))
    s = ref.score()
    assert not s["completed"]
    assert s["legs_done"] <= 1
    assert not ref.done


def test_the_mission_geometry_is_the_loaded_one():
    ref = leeway.Referee("fleet_race")
    m = ref.mission
    assert m["task"] == "fleet_race"
    kinds = [leg["kind"] for leg in m["legs"]]
    assert kinds[0] == "line" and kinds[-1] == "line"
    assert kinds[1:-1] == ["mark"] * (len(kinds) - 2)
    assert all(leg["side"] in ("port", "starboard") for leg in m["legs"] if leg["kind"] == "mark")
    st = leeway.Referee("wrsc_station_keeping").mission["station"]
    assert st["radius_m"] == 15.0 and st["window_s"] == 300.0


def test_bad_input_raises():
    with pytest.raises(ValueError, match="no \\[mission\\] section"):
        leeway.Referee("course_control")
    sim = leeway.Simulator("fleet_race")
    ref = leeway.Referee("fleet_race")
    ref.add(sim.observation)
    with pytest.raises(ValueError, match="not after the last"):
        ref.add(sim.observation)  # the same time again
    sim.step()
    values = sim.observation.to_numpy()
    values[leeway.OBSERVATION_FIELDS.index("north_m")] = math.nan
    bad = leeway._leeway._observation_from_values(values)
    with pytest.raises(ValueError, match="not finite"):
        ref.add(bad)
    ref.add(sim.observation)  # a refused row leaves the referee as it was
    with pytest.raises(TypeError, match="cannot pickle leeway.Referee"):
        pickle.dumps(ref)
    with pytest.raises(TypeError):
        ref.add("not an observation")


@pytest.mark.parametrize("task", ["fleet_race", "wrsc_station_keeping"])
def test_run_ends_where_the_cli_ends_a_mission(task, leeway_binary, tmp_path):
    # Simulator.run() on a mission stops on the instant the task is done (mission.stop_when_done),
    # as `leeway run` does: the same rows, the same last instant (it used to sail on to the
    # scenario's duration: fleet_race 1500 s of rows against the CLI's 506 s)
    subprocess.run([leeway_binary, "run", task, "--out", str(tmp_path)], check=True, capture_output=True)
    lines = (tmp_path / "trajectory.csv").read_text().splitlines()
    last_cli = float(lines[-1].split(",")[0])
    traj = leeway.Simulator(task).run()
    assert len(traj["t_s"]) == len(lines) - 1
    assert traj["t_s"][-1] == pytest.approx(last_cli, abs=1e-9)
    assert traj["t_s"][-1] < leeway.load_scenario(task).run.duration_s
    # with stop_when_done off the run goes to the end
    full = leeway.Simulator(task, {"mission.stop_when_done": False}).run()
    assert full["t_s"][-1] == pytest.approx(leeway.load_scenario(task).run.duration_s)
