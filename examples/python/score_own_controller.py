#!/usr/bin/python3
"""Your own controller, written in Python, scored on a competition task by the referee that
`leeway run` uses: the upwind beat (a mark 1 km dead upwind, paper 1's boat in NORSOK gusts),
against Leeway's mission follower (Jaulin and Le Bars' line follower) on the same gust records.
Prints each run's score as summary.json has it: completed or not, the time, tacks, the mean VMG
and the longest stretch in the no-go zone.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/score_own_controller.py [--seeds 3]
"""

import argparse
import math
import sys

import leeway

RUDDER_MAX = math.radians(35.0)  # the boat's rudder saturation (paper 1's sigma_sat)


def wrap(a):
    return math.remainder(a, 2 * math.pi)


class Beater:
    """Heads for the mark when it can; when the mark lies within `close_hauled` of the wind, sails
    close hauled and tacks each time the boat is more than half the corridor off the straight
    line from where it started to the mark. A PD law on the heading (rudder + turns to port); the
    boom to leeward at half the apparent wind angle."""

    def __init__(self, mark, close_hauled_deg=50.0, corridor_m=100.0, k_p=1.0, k_d=1.5):
        self.mark = mark
        self.close_hauled = math.radians(close_hauled_deg)
        self.corridor = corridor_m
        self.k_p, self.k_d = k_p, k_d
        self.start = None
        self.q = 0  # +1: heading to the right of the wind, -1: to its left

    def reset(self):
        self.start, self.q = None, 0

    def update(self, obs, dt_s):
        if self.start is None:
            self.start = (obs.north_m, obs.east_m)
        wind = obs.true_wind_from_rad
        dn, de = self.mark[0] - obs.north_m, self.mark[1] - obs.east_m
        to_mark = math.atan2(de, dn)
        if abs(wrap(to_mark - wind)) > self.close_hauled:
            heading = to_mark
        else:
            # distance to the right of the line from the start to the mark (m)
            ln, le = self.mark[0] - self.start[0], self.mark[1] - self.start[1]
            e = ((obs.east_m - self.start[1]) * ln - (obs.north_m - self.start[0]) * le) / math.hypot(ln, le)
            if self.q == 0:
                self.q = 1 if wrap(obs.heading_rad - wind) >= 0 else -1
            if e > self.corridor / 2:
                self.q = -1
            elif e < -self.corridor / 2:
                self.q = 1
            heading = wind + self.q * self.close_hauled
        err = wrap(heading - obs.heading_rad)
        rudder = max(-RUDDER_MAX, min(RUDDER_MAX, -self.k_p * err + self.k_d * obs.yaw_rate_rps))
        awa = obs.apparent_wind_angle_rad
        return rudder, math.copysign(min(abs(awa) / 2, math.pi / 2), awa)


def judged(scenario, controller):
    """The run, one record period at a time, the referee watching each row as `leeway run` does."""
    sim = leeway.Simulator(scenario, controller=controller)
    ref = leeway.Referee(scenario)
    ref.add(sim.observation)
    k = 0
    while not ref.done:
        k += 1
        status = sim.advance_to(k * sim.record_dt_s)
        ref.add(sim.observation)
        if status != "running":
            break
    return ref.score()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--duration", type=float, default=1500.0, help="time allowed (s)")
    args = ap.parse_args(argv)
    print(f"{'seed':>4} {'controller':<16} {'completed':>9} {'time (s)':>9} {'tacks':>6} {'VMG (m/s)':>10} "
          f"{'no-go (s)':>10}")
    builtin_completed = 0
    for seed in range(1, args.seeds + 1):
        sc = leeway.load_scenario("upwind_beat", {"run.seed": seed, "run.duration_s": args.duration})
        mark = leeway.Referee(sc).mission["legs"][0]["at"]
        for name, controller in (("mission_follower", None),
                                 ("own Beater", Beater((mark["north_m"], mark["east_m"])))):
            s = judged(sc, controller)
            t = f"{s['elapsed_s']:.0f}" if s["completed"] else "-"
            vmg = f"{s['mean_vmg_mps']:.2f}" if s["completed"] else "-"
            print(f"{seed:>4} {name:<16} {str(s['completed']):>9} {t:>9} {s['tacks']:>6} {vmg:>10} "
                  f"{s['longest_no_go_s']:>10.1f}")
            if controller is None:
                builtin_completed += s["completed"]
    if builtin_completed != args.seeds:
        print("the built-in mission follower did not finish every beat", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
