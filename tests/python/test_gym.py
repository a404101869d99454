"""leeway.gym: every task on either boat passes the environment checker (spaces, dtypes, bounds,
determinism under a seed, reset after the end); terminated and truncated mean what they say;
the vectorised environment autoresets; bad actions raise."""

import numpy as np
import pytest

import leeway
import leeway.gym as lg
from envcheck import check_env


@pytest.mark.parametrize("boat", ["3dof", "4dof"])
@pytest.mark.parametrize("env_id", list(lg.ENV_IDS))
def test_every_task_passes_the_checker(env_id, boat):
    env = lg.make(env_id, boat=boat, duration_s=4.0)
    check_env(env, steps=10)


def test_spaces_are_leeways_own_without_gymnasium():
    env = lg.LeewayEnv(task="course", boat="4dof", duration_s=2.0)
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        assert isinstance(env.action_space, leeway.spaces.Box)
    assert env.action_space.shape == (2,) and env.action_space.dtype == np.float32
    assert env.observation_space.shape == (lg.OBS_SIZE,)
    assert np.all(env.observation_space.low == -1) and np.all(env.observation_space.high == 1)


def test_truncated_at_the_duration_and_reset_after_it():
    env = lg.LeewayEnv(task="course", boat="4dof", duration_s=2.0, dt_env=0.5)
    env.reset(seed=0)
    flags = [env.step(np.array([0.0, 0.0], dtype=np.float32))[2:4] for _ in range(4)]
    assert flags[:3] == [(False, False)] * 3 and flags[3] == (False, True)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2, dtype=np.float32))
    env.reset()
    assert env.sim.time == 0.0


def test_waypoint_terminates_when_reached():
    env = lg.LeewayEnv(task="waypoint", boat="3dof", duration_s=100.0)
    env.reset(seed=1)
    # put the waypoint 3 m ahead of the boat: the first step reaches it
    o = env.sim.observation
    env._p["target"][0] = [o.north_m, o.east_m]
    _, reward, terminated, truncated, _ = env.step(np.zeros(2, dtype=np.float32))
    assert terminated and not truncated and reward > 99.0


def test_station_reward_and_score_follow_the_wrsc_rule():
    env = lg.LeewayEnv(task="station", boat="3dof", duration_s=20.0, dt_env=0.5)
    env.reset(seed=2)
    o = env.sim.observation
    _, reward, *_, info = env.step(np.array([0.0, -1.0], dtype=np.float32))
    assert reward == pytest.approx(-info["distance_m"] / 15.0)
    assert info["distance_m"] > 15.0  # the start is 20-60 m off: the window has not opened
    assert info["wrsc"]["window_start_s"] is None and not info["wrsc"]["completed"]  # not yet defined
    # the target moved onto the boat: the window opens, its mean is the distances seen since
    env._p["target"][0] = [o.north_m, o.east_m]
    ds = []
    for _ in range(4):
        *_, info = env.step(np.array([0.0, -1.0], dtype=np.float32))
        ds.append(info["distance_m"])
    w = info["wrsc"]
    assert w["window_start_s"] == pytest.approx(1.0)
    assert w["mean_distance_m"] == pytest.approx(np.mean(ds))
    assert w["outside_share"] == 0.0 and not w["window_done"] and not w["completed"]


def test_the_station_score_equals_the_referees():
    # The env's WRSC score is the referee's (leeway.Referee of wrsc_station_keeping: the anchor at
    # the env's target (0, 0), 15 m, 300 s) on the same observations; with the sail let fly the
    # boat drifts, and the case that must fail is a window not run to its end: not completed.
    ref = leeway.Referee("wrsc_station_keeping")
    for duration, done in ((330.0, True), (120.0, False)):
        env = lg.LeewayEnv(task="station", boat="3dof", duration_s=duration, dt_env=1.0)
        env.reset(seed=4)
        env._p["target"][0] = [env.sim.observation.north_m, env.sim.observation.east_m + 5.0]
        ref = leeway.Referee("wrsc_station_keeping")
        shift = env._p["target"][0].copy()
        truncated = False
        while not truncated:
            *_, truncated, info = env.step(np.array([0.0, 1.0], dtype=np.float32))
            o = env.sim.observation
            values = o.to_numpy()
            values[leeway.OBSERVATION_FIELDS.index("north_m")] -= shift[0]
            values[leeway.OBSERVATION_FIELDS.index("east_m")] -= shift[1]
            ref.add(leeway._leeway._observation_from_values(values))
        w, r = info["wrsc"], ref.score()
        assert w["window_start_s"] == r["window_start_s"] == 1.0
        assert w["mean_distance_m"] == pytest.approx(r["mean_distance_m"], rel=1e-12)
        assert w["outside_share"] == pytest.approx(r["outside_share"], rel=1e-12)
        assert w["window_done"] is done and w["completed"] == r["completed"] == (done and r["outside_share"] <= 0.5)


def test_bad_actions_raise():
    env = lg.LeewayEnv(task="course", boat="3dof", duration_s=2.0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(2,\) needed"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="task"):
        lg.LeewayEnv(task="fly")
    with pytest.raises(ValueError, match="boat"):
        lg.LeewayEnv(boat="5dof")
    with pytest.raises(ValueError, match="unknown id"):
        lg.make("Leeway/Nothing-v0")


def test_render_is_an_rgb_track():
    env = lg.make("Leeway/StationKeeping-v0", boat="3dof", duration_s=6.0)
    env.reset(seed=0)
    for _ in range(30):
        env.step(env.action_space.sample())
    img = env.render()
    assert img.shape == (480, 480, 3) and img.dtype == np.uint8
    assert img.std() > 5  # not a blank canvas


def test_vector_env_autoresets_and_matches_single_envs_in_shape():
    v = lg.LeewayVectorEnv(num_envs=6, task="course", boat="4dof", duration_s=1.0, dt_env=0.5)
    obs, info = v.reset(seed=0)
    assert obs.shape == (6, lg.OBS_SIZE) and obs.dtype == np.float32
    assert v.single_observation_space.contains(obs[0])
    for i in range(2):
        obs, r, term, trunc, infos = v.step(np.zeros((6, 2), dtype=np.float32))
    assert np.all(trunc) and not np.any(term)
    assert infos["_final_observation"].all() and infos["final_observation"].shape == obs.shape
    assert np.all(v.batch.times() == 0.0)  # every boat started its next episode
    obs, r, term, trunc, _ = v.step(np.zeros((6, 2)))
    assert not np.any(trunc) and np.all(v.batch.times() == 0.5)
    with pytest.raises(ValueError, match=r"\(6, 2\) needed"):
        v.step(np.zeros((5, 2)))
    # the same seed, the same episodes
    w = lg.LeewayVectorEnv(num_envs=6, task="course", boat="4dof", duration_s=1.0, dt_env=0.5)
    a, _ = v.reset(seed=3)
    b, _ = w.reset(seed=3)
    assert np.array_equal(a, b)


def test_render_modes_follow_gymnasium():
    # an unknown mode is refused; with none, render() gives no frame; rgb_array gives one
    with pytest.raises(ValueError, match="render_mode"):
        lg.LeewayEnv(task="course", boat="3dof", render_mode="human")
    env = lg.LeewayEnv(task="course", boat="3dof", duration_s=2.0, render_mode=None)
    env.reset(seed=1)
    assert env.render() is None
    env = lg.LeewayEnv(task="course", boat="3dof", duration_s=2.0)
    env.reset(seed=1)
    assert env.render().shape[2] == 3


def test_seeding_follows_gymnasium():
    # reset(seed=s) makes np_random from s, np_random_seed is s, the same seed gives the same
    # generator and another seed another, and np_random can be set (its seed then unknown: -1)
    env = lg.LeewayEnv(task="waypoint", boat="3dof", duration_s=2.0)
    env.reset(seed=3)
    assert env.np_random_seed == 3
    state = env.np_random.bit_generator.state
    env.reset()
    env.reset(seed=3)
    assert env.np_random.bit_generator.state == state
    env.reset(seed=4)
    assert env.np_random.bit_generator.state != state
    rng = np.random.default_rng(9)
    env.np_random = rng
    assert env.np_random is rng and env.np_random_seed == -1


def test_the_vector_env_says_why_a_boat_failed():
    # both boats start heeled 79.5 deg and rolling at 180 deg/s: they capsize in the first step,
    # and infos carries the reason, as the single env's info["failure"]
    v = lg.LeewayVectorEnv(num_envs=2, task="course", boat="4dof", duration_s=5.0)
    v._base_state[v._fields.index("roll_rad")] = np.deg2rad(79.5)
    v._base_state[v._fields.index("roll_rate_rps")] = np.pi
    v.reset(seed=1)
    _, r, terminated, _, infos = v.step(np.zeros((2, 2), dtype=np.float32))
    assert np.all(terminated) and np.all(r == -100.0)
    assert list(infos["_failure"]) == [True, True]
    assert all("capsized" in why for why in infos["failure"]), infos["failure"]
    with pytest.raises(ValueError, match="num_envs"):
        lg.LeewayVectorEnv(num_envs=2.7)


def test_a_single_precision_period_is_the_steps_it_stands_for():
    # np.float32(0.2) is 0.20000000298 s, not a multiple of the 0.01 s step: taken as 20 steps
    env = lg.LeewayEnv(task="course", boat="3dof", dt_env=np.float32(0.2), duration_s=2.0)
    env.reset(seed=1)
    env.step(np.zeros(2, dtype=np.float32))
    assert env.sim.time == pytest.approx(0.2, abs=1e-12)
    with pytest.raises(leeway.InputError, match="whole multiple"):
        lg.LeewayEnv(task="course", boat="3dof", dt_env=0.015)


def test_the_vector_env_reset_info_has_the_station_score():
    # as the single env's reset info and the vector env's step infos: the score so far, per boat
    v = lg.LeewayVectorEnv(num_envs=3, task="station", boat="3dof", duration_s=5.0)
    _, info = v.reset(seed=2)
    assert set(info["wrsc"]) >= {"window_start_s", "mean_distance_m", "completed"}
    assert info["wrsc"]["completed"].shape == (3,) and not np.any(info["wrsc"]["completed"])
