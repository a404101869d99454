"""A checker doing what gymnasium.utils.env_checker.check_env checks, for environments that follow
the Gymnasium API without Gymnasium installed: the spaces (shape, dtype, bounds, sample inside),
reset() -> (obs, info) and step() -> (obs, reward, terminated, truncated, info) with the right
types, observations inside the observation space, determinism under a seed, and reset() after an
episode ended by termination or truncation."""

import numpy as np


def _check_space(space, name):
    for attr in ("shape", "dtype", "low", "high", "sample", "contains"):
        assert hasattr(space, attr), f"{name} has no {attr}"
    assert space.low.shape == space.shape and space.high.shape == space.shape, f"{name}: bounds' shape"
    assert space.low.dtype == space.dtype and space.high.dtype == space.dtype, f"{name}: bounds' dtype"
    assert np.all(space.low <= space.high), f"{name}: low > high"
    for _ in range(20):
        x = space.sample()
        assert x.shape == space.shape and x.dtype == space.dtype, f"{name}: sample() shape/dtype"
        assert space.contains(x), f"{name}: sample() outside the space"
    assert not space.contains(np.full(space.shape, np.inf, dtype=space.dtype)), f"{name}: contains(inf)"
    assert not space.contains(np.zeros((7,) + space.shape, dtype=space.dtype)), f"{name}: contains(wrong shape)"


def _check_obs(env, obs, where):
    space = env.observation_space
    assert isinstance(obs, np.ndarray), f"{where}: obs is {type(obs)}"
    assert obs.shape == space.shape and obs.dtype == space.dtype, f"{where}: obs shape {obs.shape} {obs.dtype}"
    assert space.contains(obs), f"{where}: obs outside the observation space: {obs}"


def equivalent(a, b):
    """Gymnasium's data_equivalence, exact: the same types and values, NaN unequal to itself (so
    an info holding NaN never compares equal to itself, which Gymnasium's checker rejects)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(equivalent(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(equivalent(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.all(a == b))
    return a == b


def _check_seeding(env):
    """Gymnasium's seeding contract, as its env_checker tests it: reset(seed=s) makes the
    environment's np_random from s (the same state for the same seed, another for another),
    np_random_seed is s, and np_random can be set."""
    u = env.unwrapped
    env.reset(seed=123)
    assert u._np_random is not None, "reset(seed=...) did not make np_random (call super().reset(seed=seed))"
    assert u.np_random_seed == 123, f"np_random_seed is {u.np_random_seed}, not the seed given"
    state_1 = u._np_random.bit_generator.state
    env.reset()
    env.reset(seed=123)
    assert u._np_random.bit_generator.state == state_1, "the same seed gave another np_random"
    env.reset(seed=456)
    assert u._np_random.bit_generator.state != state_1, "another seed gave the same np_random"
    rng = np.random.default_rng(1)
    u.np_random = rng
    assert u.np_random is rng, "np_random cannot be set"


def _check_step_determinism(env):
    """The same seed and action give the same step, info included (Gymnasium's check)."""
    env.action_space.seed(0)
    action = env.action_space.sample()
    env.reset(seed=0)
    first = env.step(action)
    env.reset(seed=0)
    second = env.step(action)
    for name, a, b in zip(("obs", "reward", "terminated", "truncated", "info"), first, second):
        assert equivalent(a, b), f"step() with the same seed and action: {name} differs ({a!r} against {b!r})"


def rollout(env, seed, steps, action_seed):
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for _ in range(steps):
        a = rng.uniform(env.action_space.low, env.action_space.high).astype(env.action_space.dtype)
        obs, r, term, trunc, _ = env.step(a)
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            break
    return np.array(out), np.array(rewards)


def check_env(env, steps=30):
    """Raises AssertionError naming the first check that fails."""
    _check_space(env.action_space, "action_space")
    _check_space(env.observation_space, "observation_space")

    result = env.reset(seed=123)
    assert isinstance(result, tuple) and len(result) == 2, "reset() must return (obs, info)"
    obs, info = result
    _check_obs(env, obs, "reset")
    assert isinstance(info, dict), "reset(): info must be a dict"

    result = env.step(env.action_space.sample())
    assert isinstance(result, tuple) and len(result) == 5, "step() must return 5 values"
    obs, reward, terminated, truncated, info = result
    _check_obs(env, obs, "step")
    assert isinstance(reward, (float, np.floating)) and np.isfinite(reward), f"step(): reward {reward!r}"
    assert isinstance(terminated, (bool, np.bool_)) and isinstance(truncated, (bool, np.bool_)), "step(): flags"
    assert isinstance(info, dict), "step(): info must be a dict"

    _check_seeding(env)
    _check_step_determinism(env)

    # determinism: the same seed and actions give the same episode; another seed another one
    a1, r1 = rollout(env, 7, steps, 1)
    a2, r2 = rollout(env, 7, steps, 1)
    assert np.array_equal(a1, a2) and np.array_equal(r1, r2), "reset(seed=s) is not deterministic"
    b1, _ = rollout(env, 8, steps, 1)
    assert not np.array_equal(a1[0], b1[0]) or not np.array_equal(a1, b1), "the seed changes nothing"
    # reset(seed) then reset() continues the environment's random stream (not the same start again)
    env.reset(seed=5)
    o_a, _ = env.reset()
    o_b, _ = env.reset(seed=5)
    assert not np.array_equal(o_a, o_b), "reset() without a seed repeated the seeded start"

    # the episode ends (terminated or truncated), and reset() after it works
    env.reset(seed=3)
    ended = False
    for _ in range(100000):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        _check_obs(env, obs, "step")
        if terminated or truncated:
            ended = True
            break
    assert ended, "the episode never ended"
    obs, info = env.reset()
    _check_obs(env, obs, "reset after the end")
    obs, *_ = env.step(env.action_space.sample())
    _check_obs(env, obs, "step after reset")

    # rendering: an RGB array
    if getattr(env, "render_mode", None) == "rgb_array":
        img = env.render()
        assert isinstance(img, np.ndarray) and img.ndim == 3 and img.shape[2] == 3 and img.dtype == np.uint8, \
            "render() must give an (H, W, 3) uint8 array"
