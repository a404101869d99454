#!/usr/bin/python3
"""Your own course controller, written in Python, against paper 1's course controller (heading
control with the drift correction of eqs 52-59) on the same runs: paper 1's scenario with 100
gust records (seeds). Prints the mean absolute course error and rudder use of each, and checks
that both hold the course.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/own_controller_vs_paper1.py [--seeds 100]
"""

import argparse
import math
import sys

import numpy as np

import leeway

RUDDER_MAX = math.radians(35.0)  # the boat's rudder saturation (paper 1's sigma_sat)


class PdCourse:
    """A PD law on the course over ground: rudder + turns to port, so a course to starboard of
    the boat's (error > 0) asks for a negative rudder; the yaw rate damps the turn. The boom is
    let out to half the apparent wind angle, to leeward."""

    def __init__(self, course_rad=0.0, k_p=1.2, k_d=1.5):
        self.course, self.k_p, self.k_d = course_rad, k_p, k_d

    def update(self, obs, dt_s):
        err = math.remainder(self.course - obs.course_rad, 2 * math.pi)
        rudder = max(-RUDDER_MAX, min(RUDDER_MAX, -self.k_p * err + self.k_d * obs.yaw_rate_rps))
        awa = obs.apparent_wind_angle_rad
        sail = math.copysign(min(abs(awa) / 2, math.pi / 2), awa)
        return rudder, sail


def score(traj, from_s):
    """Mean |course error| (deg) and mean |rudder| (deg) from `from_s` on."""
    keep = traj["t_s"] >= from_s
    err = (traj["course_deg"][keep] + 180.0) % 360.0 - 180.0  # the course to hold is 0 deg
    return float(np.mean(np.abs(err))), float(np.mean(np.abs(traj["rudder_deg"][keep])))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--duration", type=float, default=200.0, help="run length (s)")
    args = ap.parse_args(argv)
    overrides = {"run.duration_s": args.duration}
    from_s = min(50.0, args.duration / 2)
    paper = leeway.Simulator("course_control", overrides)
    mine = leeway.Simulator("course_control", overrides, controller=PdCourse())
    results = {"paper 1": [], "own PD": []}
    for seed in range(1, args.seeds + 1):
        for name, sim in (("paper 1", paper), ("own PD", mine)):
            sim.reset(seed=seed)
            results[name].append(score(sim.run(), from_s))
    print(f"{args.seeds} seeds, {args.duration:g} s each, scored from {from_s:g} s")
    print(f"{'controller':<10} {'mean |course err| (deg)':>24} {'worst seed (deg)':>17} {'mean |rudder| (deg)':>20}")
    ok = True
    for name, rows in results.items():
        a = np.array(rows)
        print(f"{name:<10} {a[:, 0].mean():>24.2f} {a[:, 0].max():>17.2f} {a[:, 1].mean():>20.2f}")
        ok &= a[:, 0].max() < 10.0  # both hold the course to within 10 deg on every seed
    if not ok:
        print("a controller lost the course", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
