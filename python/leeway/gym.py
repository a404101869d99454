"""Gymnasium-compatible environments on Leeway's boats.

    env = leeway.gym.make("Leeway/StationKeeping-v0", boat="3dof")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    rgb = env.render()                       # (H, W, 3) uint8: the track so far

Tasks (`task=`): "course" (paper 1's run: hold a course), "station" (stay near paper 2's target
point, scored by the WRSC station-keeping rule), "waypoint" (reach a point). Boats (`boat=`): "4dof" (Wille et al., paper
1, in NORSOK gusts) or "3dof" (Viel et al., paper 2, in its scripted wind).

Action (float32, shape (2,), in [-1, 1]):
  a[0]: rudder setpoint as a fraction of the boat's limit (4dof: 35 deg, 3dof: 45 deg);
        + turns the boat to port, as Leeway's rudder convention.
  a[1]: sheet: -1 boom amidships, +1 boom out at 90 deg; the boom goes to leeward by itself
        (the sign is taken from the apparent wind), as a sheet would let it.
Observation (float32, shape (13,), each entry in [-1, 1]; clipped):
  0, 1   sin, cos of the error (target direction - heading); target direction is the course to
         hold (course) or the bearing to the target point (station, waypoint)
  2      distance to the target point / 100 m (clipped at 1; 0 for the course task)
  3      speed over ground / 5 m/s
  4, 5   surge and sway through the water / 5 m/s
  6      yaw rate / 1 rad/s
  7      heel / (pi/2)
  8, 9   sin, cos of the apparent wind angle (where it comes from, off the bow, + starboard)
  10     apparent wind speed / 20 m/s
  11     rudder position / rudder limit
  12     boom position / (pi/2) (+ to port)
Reward per step (dt_env = 0.2 s by default):
  course:   -(course error / pi)^2 - 0.01 a[0]^2 (the course over ground, as paper 1 scores it)
  station:  -distance / 15 m, scored as the missions' WRSC station keeping (docs/missions.md):
            its sum over the 300 s window from the first approach within 15 m is -(steps in the
            window) x (the WRSC mean distance) / 15 m. info["wrsc"] holds that score so far:
            window_start_s (None before the approach; NaN in the vector env's arrays),
            mean_distance_m, outside_share (the window's share farther than 15 m), window_done,
            completed (the window run, not outside more than half of it).
  waypoint: the metres gained toward the point; +100 and terminated within 5 m.
A run that goes bad (capsize, divergence) terminates with reward -100. Episodes end truncated at
the task's duration (course 60 s, station 360 s: the approach and the 300 s window, waypoint
150 s by default).

With Gymnasium importable, LeewayEnv subclasses gymnasium.Env, uses gymnasium.spaces.Box and the
ids Leeway/CourseKeeping-v0, Leeway/StationKeeping-v0, Leeway/Waypoint-v0 are registered; without
it, leeway.gym.make() builds them and the spaces are leeway.spaces.Box (same shape, dtype, low,
high, sample(), contains()). LeewayVectorEnv runs num_envs boats on the batch simulator, with
autoreset.
"""

import math

import numpy as np

from . import _leeway
from .spaces import make_box

try:  # pragma: no cover - Gymnasium is not installed here
    import gymnasium as _gymnasium

    _EnvBase = _gymnasium.Env
except ImportError:
    _gymnasium = None

    class _EnvBase:
        """Stands in for gymnasium.Env: the same attributes an agent looks for, and its seeding:
        reset(seed=s) makes np_random from s (numpy's default_rng, as gymnasium.utils.seeding),
        reset() keeps the generator; np_random is made from entropy when first needed."""

        metadata = {}
        render_mode = None
        spec = None
        _np_random = None
        _np_random_seed = None

        def reset(self, seed=None, options=None):
            if seed is not None:
                if not isinstance(seed, (int, np.integer)) or seed < 0:
                    raise ValueError(f"seed = {seed!r}: give an integer >= 0")
                self._np_random, self._np_random_seed = np.random.default_rng(int(seed)), int(seed)

        @property
        def np_random(self):
            if self._np_random is None:
                seq = np.random.SeedSequence()
                self._np_random, self._np_random_seed = np.random.default_rng(seq), seq.entropy
            return self._np_random

        @np_random.setter
        def np_random(self, value):
            self._np_random, self._np_random_seed = value, -1

        @property
        def np_random_seed(self):
            if self._np_random is None:
                _ = self.np_random
            return self._np_random_seed

        def close(self):
            pass

        @property
        def unwrapped(self):
            return self


__all__ = ["LeewayEnv", "LeewayVectorEnv", "make", "ENV_IDS", "OBS_SIZE"]

OBS_SIZE = 13
_F = {name: i for i, name in enumerate(_leeway.OBSERVATION_FIELDS)}

_BOATS = {
    # scenario per task, rudder limit (rad), target radius d_T and d_M (m)
    "4dof": {"course": "course_control", "station": "station_keeping_4dof", "waypoint": "course_control",
             "rudder_max": math.radians(35.0), "d_T": 13.0, "d_M": 26.0},
    "3dof": {"course": "position_keeping", "station": "position_keeping", "waypoint": "position_keeping",
             "rudder_max": math.radians(45.0), "d_T": 7.0, "d_M": 14.0},
}
_DURATION = {"course": 60.0, "station": 360.0, "waypoint": 150.0}
# WRSC 2019 station keeping, as mission/referee scores it: the window opens the first time the boat
# is this close (m) and lasts this long (s)
WRSC_RADIUS_M = 15.0
WRSC_WINDOW_S = 300.0
SAIL_MAX = math.pi / 2
ENV_IDS = {"Leeway/CourseKeeping-v0": "course", "Leeway/StationKeeping-v0": "station",
           "Leeway/Waypoint-v0": "waypoint"}


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


class _Task:
    """One task on one boat, vectorised over N boats (arrays of shape (N, ...))."""

    def __init__(self, task, boat, dt_env, duration_s):
        if task not in _DURATION:
            raise ValueError(f"task = {task!r}: give one of 'course', 'station', 'waypoint'")
        if boat not in _BOATS:
            raise ValueError(f"boat = {boat!r}: give '4dof' or '3dof'")
        if not (dt_env > 0 and math.isfinite(dt_env)):
            raise ValueError(f"dt_env = {dt_env}: give a positive period (s), a multiple of 0.01 s")
        self.task, self.boat = task, boat
        b = _BOATS[boat]
        self.scenario = b[task]
        self.rudder_max, self.d_T, self.d_M = b["rudder_max"], b["d_T"], b["d_M"]
        self.duration_s = float(duration_s if duration_s is not None else _DURATION[task])
        # A period given in single precision (np.float32(0.2) is 0.20000000298 s) is taken as the
        # whole number of 0.01 s steps it stands for; anything further off goes to the loader,
        # which refuses it with its message.
        dt = float(dt_env)
        steps = round(dt / 0.01)
        if steps >= 1 and abs(dt - steps * 0.01) <= 1e-6 * dt:
            dt = steps / 100
        self.overrides = {"run.duration_s": self.duration_s, "run.control_dt_s": dt, "run.record_dt_s": dt}

    def sample(self, rng, n):
        """Per-episode draws: the simulator seeds, start offsets and targets."""
        p = {"seed": rng.integers(0, 2**31 - 1, size=n), "course": np.zeros(n), "target": np.zeros((n, 2)),
             "d_north": np.zeros(n), "d_east": np.zeros(n), "d_heading": rng.uniform(-0.2, 0.2, size=n)}
        if self.task == "station":
            # start 20 to 60 m from the target in any direction
            r, a = rng.uniform(20.0, 60.0, size=n), rng.uniform(-np.pi, np.pi, size=n)
            p["abs_north"], p["abs_east"] = r * np.cos(a), r * np.sin(a)  # the target is (0, 0)
            p["wrsc_start"] = np.full(n, np.nan)
            p["wrsc_sum"], p["wrsc_rows"], p["wrsc_out"] = np.zeros(n), np.zeros(n), np.zeros(n)
        elif self.task == "waypoint":
            # a point 80 to 120 m away, on a reach (60 to 120 deg off the wind, either side)
            r, off = rng.uniform(80.0, 120.0, size=n), rng.uniform(np.pi / 3, 2 * np.pi / 3, size=n)
            p["waypoint_off_wind"] = off * rng.choice([-1.0, 1.0], size=n)
            p["waypoint_range"] = r
        return p

    def place_targets(self, p, obs0):
        """Targets that depend on the start (the waypoint, set off the wind from the start)."""
        if self.task == "station":
            p["target"][:] = 0.0  # paper 2's target, the scenario's (0, 0)
        elif self.task == "waypoint":
            bearing = obs0[:, _F["true_wind_from_rad"]] + p["waypoint_off_wind"]
            p["target"][:, 0] = obs0[:, _F["north_m"]] + p["waypoint_range"] * np.cos(bearing)
            p["target"][:, 1] = obs0[:, _F["east_m"]] + p["waypoint_range"] * np.sin(bearing)
        elif self.task == "course":
            p["course"][:] = 0.0  # paper 1's course 0 deg

    def start_state(self, base_state, fields, p, k):
        s = np.array(base_state, dtype=np.float64)
        if "abs_north" in p:
            s[fields.index("north_m")], s[fields.index("east_m")] = p["abs_north"][k], p["abs_east"][k]
        s[fields.index("north_m")] += p["d_north"][k]
        s[fields.index("east_m")] += p["d_east"][k]
        s[fields.index("heading_rad")] += p["d_heading"][k]
        return s

    def judge_station(self, o, p):
        """The WRSC rule on the rows seen so far (as mission/referee: every step's observation)."""
        d, _ = self.distance(o, p)
        t = o[:, _F["t_s"]]
        opens = np.isnan(p["wrsc_start"]) & (d <= WRSC_RADIUS_M)
        p["wrsc_start"][opens] = t[opens]
        inside = ~np.isnan(p["wrsc_start"]) & (t - p["wrsc_start"] <= WRSC_WINDOW_S + 1e-9)
        p["wrsc_sum"] += np.where(inside, d, 0.0)
        p["wrsc_rows"] += inside
        p["wrsc_out"] += inside & (d > WRSC_RADIUS_M)

    def station_score(self, p, t):
        """info["wrsc"]: arrays, one entry a boat."""
        rows = np.maximum(p["wrsc_rows"], 1.0)
        seen = p["wrsc_rows"] > 0
        done = ~np.isnan(p["wrsc_start"]) & (t - p["wrsc_start"] >= WRSC_WINDOW_S - 1e-9)
        share = np.where(seen, p["wrsc_out"] / rows, np.nan)
        return {"window_start_s": p["wrsc_start"].copy(),
                "mean_distance_m": np.where(seen, p["wrsc_sum"] / rows, np.nan),
                "outside_share": share, "window_done": done, "completed": done & (share <= 0.5)}

    def distance(self, o, p):
        dn, de = p["target"][:, 0] - o[:, _F["north_m"]], p["target"][:, 1] - o[:, _F["east_m"]]
        return np.hypot(dn, de), np.arctan2(de, dn)

    def observe(self, o, p):
        if self.task == "course":
            err = _wrap(p["course"] - o[:, _F["heading_rad"]])
            dist = np.zeros(len(o))
        else:
            dist, bearing = self.distance(o, p)
            err = _wrap(bearing - o[:, _F["heading_rad"]])
        out = np.empty((len(o), OBS_SIZE), dtype=np.float64)
        out[:, 0], out[:, 1] = np.sin(err), np.cos(err)
        out[:, 2] = dist / 100.0
        out[:, 3] = o[:, _F["speed_over_ground_mps"]] / 5.0
        out[:, 4] = o[:, _F["surge_water_mps"]] / 5.0
        out[:, 5] = o[:, _F["sway_water_mps"]] / 5.0
        out[:, 6] = o[:, _F["yaw_rate_rps"]]
        out[:, 7] = o[:, _F["roll_rad"]] / (np.pi / 2)
        awa = o[:, _F["apparent_wind_angle_rad"]]
        out[:, 8], out[:, 9] = np.sin(awa), np.cos(awa)
        out[:, 10] = o[:, _F["apparent_wind_speed_mps"]] / 20.0
        out[:, 11] = o[:, _F["rudder_rad"]] / self.rudder_max
        out[:, 12] = o[:, _F["sail_rad"]] / SAIL_MAX
        return np.clip(np.nan_to_num(out, nan=0.0), -1.0, 1.0).astype(np.float32)

    def commands(self, actions, o):
        a = np.asarray(actions, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != 2:
            raise ValueError(f"action: shape {a.shape[1:] if a.ndim == 2 else a.shape} given, (2,) needed")
        if not np.all(np.isfinite(a)):
            raise ValueError("action: NaN or infinite values; give numbers in [-1, 1]")
        a = np.clip(a, -1.0, 1.0)
        # the boom to leeward: + to port with the wind from starboard (apparent wind angle > 0)
        leeward = np.where(o[:, _F["apparent_wind_angle_rad"]] >= 0.0, 1.0, -1.0)
        c = np.empty_like(a)
        c[:, 0] = a[:, 0] * self.rudder_max
        c[:, 1] = leeward * (a[:, 1] + 1.0) / 2.0 * SAIL_MAX
        return c, a

    def reward(self, o_prev, o, p, a):
        n = len(o)
        terminated = np.zeros(n, dtype=bool)
        if self.task == "course":
            err = _wrap(p["course"] - o[:, _F["course_rad"]])
            r = -(err / np.pi) ** 2 - 0.01 * a[:, 0] ** 2
        elif self.task == "station":
            d, _ = self.distance(o, p)
            r = -d / WRSC_RADIUS_M
        else:
            d0, _ = self.distance(o_prev, p)
            d, _ = self.distance(o, p)
            r = d0 - d
            reached = d <= 5.0
            r = np.where(reached, r + 100.0, r)
            terminated |= reached
        return r, terminated


class _Renderer:
    """The track (north up, east right, metres) as an RGB array, through matplotlib's Agg."""

    def __init__(self, size_px=(480, 480)):
        self.size_px = size_px

    def __call__(self, north, east, target, task, d_T, title):
        import matplotlib

        matplotlib.use("Agg", force=False)
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        w, h = self.size_px
        fig = Figure(figsize=(w / 96, h / 96), dpi=96)
        canvas = FigureCanvasAgg(fig)
        ax = fig.add_subplot(1, 1, 1)
        ax.plot(east, north, "-", color="tab:blue", lw=1.5, label="track")
        if len(north):
            ax.plot(east[-1:], north[-1:], "o", color="tab:blue")
        if task != "course":
            ax.plot([target[1]], [target[0]], "x", color="tab:red", ms=9, label="target")
            if task == "station":
                t = np.linspace(0, 2 * np.pi, 100)
                ax.plot(target[1] + d_T * np.sin(t), target[0] + d_T * np.cos(t), "--", color="tab:red", lw=1)
        ax.set_xlabel("east (m)")
        ax.set_ylabel("north (m)")
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        canvas.draw()
        rgba = np.asarray(canvas.buffer_rgba())
        return rgba[:, :, :3].copy()


class LeewayEnv(_EnvBase):
    """One boat, one task (see the module's documentation for the spaces and rewards).

    LeewayEnv(task="station", boat="3dof", dt_env=0.2, duration_s=None, render_mode="rgb_array")
        task:       "course", "station" or "waypoint"
        boat:       "4dof" (paper 1's boat, NORSOK gusts) or "3dof" (paper 2's, scripted wind)
        dt_env:     seconds of simulation per step (a multiple of the scenario's dt, 0.01 s)
        duration_s: episode length (s); the task's default when None
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}

    def __init__(self, task="station", boat="3dof", dt_env=0.2, duration_s=None, render_mode="rgb_array"):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode = {render_mode!r}: give one of {self.metadata['render_modes']} or None")
        self._task = _Task(task, boat, dt_env, duration_s)
        self.render_mode = render_mode
        self.sim = _leeway.Simulator(self._task.scenario, self._task.overrides)
        self._base_state = self.sim.state.copy()
        self._fields = self.sim.state_fields
        self.action_space = make_box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.observation_space = make_box(-1.0, 1.0, shape=(OBS_SIZE,), dtype=np.float32)
        self._p = None
        self._o = None
        self._track = []
        self._renderer = _Renderer()
        self._done = True

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)  # np_random from the seed, Gymnasium's way (its checker asks for it)
        if seed is not None:
            self.action_space.seed(int(seed))
        p = self._task.sample(self.np_random, 1)
        self.sim.reset(seed=int(p["seed"][0]), state=self._task.start_state(self._base_state, self._fields, p, 0))
        self._o = self.sim.observation_array[None, :]
        self._task.place_targets(p, self._o)
        self._p = p
        if self._task.task == "station":
            self._task.judge_station(self._o, p)
        self._track = [(self._o[0, _F["north_m"]], self._o[0, _F["east_m"]])]
        self._done = False
        return self._task.observe(self._o, p)[0], self._info()

    def _info(self):
        o = self._o[0]
        info = {"t_s": float(o[_F["t_s"]]), "north_m": float(o[_F["north_m"]]), "east_m": float(o[_F["east_m"]]),
                "target_north_m": float(self._p["target"][0, 0]), "target_east_m": float(self._p["target"][0, 1])}
        if self._task.task != "course":
            info["distance_m"] = float(self._task.distance(self._o, self._p)[0][0])
        if self._task.task == "station":
            score = self._task.station_score(self._p, self._o[:, _F["t_s"]])
            # None where the score is not defined yet (before the approach): NaN would make two
            # identical episodes' infos compare unequal (NaN != NaN), as Gymnasium's checker finds.
            info["wrsc"] = {k: (bool(v[0]) if v.dtype == bool else None if np.isnan(v[0]) else float(v[0]))
                            for k, v in score.items()}
        return info

    def step(self, action):
        if self._done:
            raise RuntimeError("step() after the episode ended: call reset() first")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (2,):
            raise ValueError(f"action: shape {a.shape} given, (2,) needed (rudder, sheet) in [-1, 1]")
        c, a2 = self._task.commands(a[None, :], self._o)
        status = self.sim.step(rudder=float(c[0, 0]), sail=float(c[0, 1]))
        o_prev, self._o = self._o, self.sim.observation_array[None, :]
        if self._task.task == "station":
            self._task.judge_station(self._o, self._p)
        r, term = self._task.reward(o_prev, self._o, self._p, a2)
        reward, terminated = float(r[0]), bool(term[0])
        truncated = False
        info = self._info()
        if status == "failed":
            reward, terminated = -100.0, True
            info["failure"] = self.sim.failure
        elif status == "finished" or self.sim.time >= self.sim.end_time - 1e-9:
            truncated = not terminated
        self._track.append((self._o[0, _F["north_m"]], self._o[0, _F["east_m"]]))
        self._done = terminated or truncated
        return self._task.observe(self._o, self._p)[0], reward, terminated, truncated, info

    def render(self):
        if self.render_mode is None:  # Gymnasium's convention: no render mode, no frame
            return None
        tr = np.asarray(self._track if self._track else [(0.0, 0.0)])
        target = self._p["target"][0] if self._p is not None else np.zeros(2)
        title = f"Leeway {self._task.task}, {self._task.boat} boat, t = {self.sim.time:.1f} s"
        return self._renderer(tr[:, 0], tr[:, 1], target, self._task.task, self._task.d_T, title)


class LeewayVectorEnv:
    """num_envs boats of one task on the batch simulator (one C++ call steps them all), autoreset.

    reset(seed=None) -> (obs (num_envs, 13) float32, info dict of arrays)
    step(actions (num_envs, 2)) -> (obs, rewards (num_envs,), terminated, truncated, infos)
    A boat whose episode ends is reset at once: the returned observation is its new episode's
    first, the last one is in infos["final_observation"][k] (with infos["_final_observation"][k]
    True), as Gymnasium's vector environments have it.
    """

    metadata = LeewayEnv.metadata

    def __init__(self, num_envs=8, task="station", boat="3dof", dt_env=0.2, duration_s=None):
        if not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r}: give a whole number >= 1")
        self.num_envs = int(num_envs)
        self._task = _Task(task, boat, dt_env, duration_s)
        self.batch = _leeway.BatchSimulator(self._task.scenario, self._task.overrides, n=self.num_envs)
        self._base_state = self.batch.states()[0].copy()
        self._fields = self.batch.state_fields
        self.single_action_space = make_box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.single_observation_space = make_box(-1.0, 1.0, shape=(OBS_SIZE,), dtype=np.float32)
        self.action_space = make_box(-1.0, 1.0, shape=(self.num_envs, 2), dtype=np.float32)
        self.observation_space = make_box(-1.0, 1.0, shape=(self.num_envs, OBS_SIZE), dtype=np.float32)
        self._rng = np.random.default_rng()
        self._obs_buf = np.empty((self.num_envs, len(_leeway.OBSERVATION_FIELDS)))
        self._p = None

    def _reset_boats(self, ks):
        p1 = self._task.sample(self._rng, len(ks))
        for i, k in enumerate(ks):
            self.batch.reset_boat(int(k), seed=int(p1["seed"][i]),
                                  state=self._task.start_state(self._base_state, self._fields, p1, i))
        o = self.batch.observations()
        sub = {key: (v.copy() if isinstance(v, np.ndarray) else v) for key, v in p1.items()}
        self._task.place_targets(sub, o[ks])
        if self._task.task == "station":
            self._task.judge_station(o[ks], sub)
        for key, v in sub.items():
            if isinstance(v, np.ndarray):
                self._p[key][ks] = v
        return o

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self.action_space.seed(int(seed))
        self._p = self._task.sample(self._rng, self.num_envs)
        for k in range(self.num_envs):
            self.batch.reset_boat(k, seed=int(self._p["seed"][k]),
                                  state=self._task.start_state(self._base_state, self._fields, self._p, k))
        o = self.batch.observations(self._obs_buf)
        self._task.place_targets(self._p, o)
        self._o = o.copy()
        info = {"t_s": self._o[:, _F["t_s"]].copy()}
        if self._task.task == "station":
            self._task.judge_station(self._o, self._p)
            info["wrsc"] = self._task.station_score(self._p, self._o[:, _F["t_s"]])  # as step()'s infos
        return self._task.observe(self._o, self._p), info

    def step(self, actions):
        if self._p is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, 2):
            raise ValueError(f"actions: shape {a.shape} given, ({self.num_envs}, 2) needed")
        c, a2 = self._task.commands(a, self._o)
        self.batch.step(c)
        o_prev, o = self._o, self.batch.observations(self._obs_buf).copy()
        if self._task.task == "station":
            self._task.judge_station(o, self._p)
        r, terminated = self._task.reward(o_prev, o, self._p, a2)
        status = self.batch.statuses()
        failed = status == 2
        r = np.where(failed, -100.0, r)
        terminated = terminated | failed
        truncated = (status == 1) & ~terminated
        end_t = self.batch.duration_s - 1e-9
        truncated |= (o[:, _F["t_s"]] >= end_t) & ~terminated
        obs = self._task.observe(o, self._p)
        infos = {"t_s": o[:, _F["t_s"]].copy()}
        if np.any(failed):  # why, as the single env's info["failure"]; "" for the boats that sail on
            infos["failure"] = np.array([self.batch.failure(int(k)) if failed[k] else "" for k in range(self.num_envs)],
                                        dtype=object)
            infos["_failure"] = failed.copy()
        if self._task.task == "station":
            # the score so far; for a boat whose episode ends here, its episode's (before the reset)
            infos["wrsc"] = self._task.station_score(self._p, o[:, _F["t_s"]])
        done = terminated | truncated
        if np.any(done):
            ks = np.flatnonzero(done)
            final = np.zeros_like(obs)
            final[ks] = obs[ks]
            infos["final_observation"] = final
            infos["_final_observation"] = done.copy()
            o = self._reset_boats(ks).copy()
            obs = self._task.observe(o, self._p)
        self._o = o
        return obs, r.astype(np.float64), terminated, truncated, infos

    def close(self):
        pass


def make(env_id="Leeway/StationKeeping-v0", **kwargs):
    """LeewayEnv for an id of ENV_IDS (keyword arguments: boat, dt_env, duration_s, render_mode)."""
    if env_id not in ENV_IDS:
        raise ValueError(f"make: unknown id {env_id!r} (known: {', '.join(ENV_IDS)})")
    return LeewayEnv(task=ENV_IDS[env_id], **kwargs)


if _gymnasium is not None:  # pragma: no cover - Gymnasium is not installed here
    for _id, _task_name in ENV_IDS.items():
        if _id not in _gymnasium.registry:
            _gymnasium.register(id=_id, entry_point="leeway.gym:LeewayEnv", kwargs={"task": _task_name})
