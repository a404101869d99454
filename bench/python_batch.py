#!/usr/bin/python3
"""Throughput of leeway's batch simulator from Python, and the binding's overhead on a single
boat's step(). Timed with time.perf_counter (pytest-benchmark is not available); the best of
--repeats is reported. Run on an otherwise idle core:

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [--n 1024] [--steps 200]

Each boat-step is one RK4 integration step (the scenarios' control period is dt = 0.01 s, so
one step() call is one integration step per boat). "4-DOF" is paper 1's course_control scenario
(NORSOK gusts); "3-DOF" is paper 2's boat in NORSOK gusts (the same wind model).
"""

import argparse
import json
import time

import numpy as np

import leeway

GUSTY_3DOF = """
[run]
duration_s = 200.0
dt_s = 0.01
control_dt_s = 0.01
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


def scenario(kind, duration_s, control_dt_s=0.01):
    # A short run: each boat synthesises its gust record for the whole run when it is made, and
    # 1024 records of 200 s take minutes to draw and more memory than the caches hold.
    o = {"run.duration_s": duration_s, "run.control_dt_s": control_dt_s}
    if kind == "4dof":
        return leeway.load_scenario("course_control", o)
    return leeway.parse_scenario(GUSTY_3DOF, o)


CPU = {}  # the process's CPU time of the same timings, for a machine shared with other work


def best(fn, repeats, label):
    times, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    CPU[label] = min(cpu)
    return min(times)


def batch_rate(kind, n, steps, repeats, with_obs, duration_s):
    b = leeway.BatchSimulator(scenario(kind, duration_s), n=n)
    cmd = np.zeros((n, 2))
    cmd[:, 1] = 0.5
    out = np.empty((n, len(leeway.OBSERVATION_FIELDS)))

    def go():
        b.reset()
        for _ in range(steps):
            b.step(cmd)
            if with_obs:
                b.observations(out)

    return n * steps / best(go, repeats, (kind, "batch", n, with_obs))


def single_step_time(kind, steps, repeats, per_call=1):
    """Seconds per step(rudder, sail) call that integrates `per_call` RK4 steps."""
    s = leeway.Simulator(scenario(kind, 200.0, 0.01 * per_call))
    calls = min(steps, int(200.0 / (0.01 * per_call)) - 1)

    def go():
        s.reset()
        for _ in range(calls):
            s.step(rudder=0.0, sail=0.5)

    return best(go, repeats, (kind, "single", per_call)) / calls


def attribute_time(steps, repeats):
    """A bound C++ property read (sim.time): the floor of any call through the binding."""
    s = leeway.Simulator("course_control")

    def go():
        for _ in range(steps):
            s.time

    return best(go, repeats, "property") / steps


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1024, help="boats in the batch")
    ap.add_argument("--steps", type=int, default=200, help="batch steps per timing")
    ap.add_argument("--single-steps", type=int, default=20000, help="single-boat steps per timing")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--duration", type=float, default=10.0, help="the batch scenarios' run length (s)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON too")
    args = ap.parse_args()
    res = {}
    for kind in ("4dof", "3dof"):
        if args.steps * 0.01 > args.duration:
            ap.error("--steps must fit in --duration at dt = 0.01 s")
        r = batch_rate(kind, args.n, args.steps, args.repeats, False, args.duration)
        r_obs = batch_rate(kind, args.n, args.steps, args.repeats, True, args.duration)
        small = batch_rate(kind, 16, args.steps, args.repeats, False, args.duration)
        per_boat_step_us = 1e6 / r  # C++ work per boat-step (the batch call's overhead spread over N)
        # The single boat's C++ step from calls of 1 and of 10 RK4 steps: the difference is 9
        # steps of C++; what the 1-step call costs beyond one C++ step is Python and pybind11.
        one_us = 1e6 * single_step_time(kind, args.single_steps, args.repeats, 1)
        ten_us = 1e6 * single_step_time(kind, args.single_steps // 4, args.repeats, 10)
        cpp_us = (ten_us - one_us) / 9
        res[kind] = {"batch_boat_steps_per_s": r, "batch_with_observations_boat_steps_per_s": r_obs,
                     "batch16_boat_steps_per_s": small, "batch_us_per_boat_step": per_boat_step_us,
                     "single_step_us": one_us, "single_10_steps_us": ten_us, "single_cpp_step_us": cpp_us,
                     "single_step_python_overhead_us": one_us - cpp_us}
        print(f"{kind}: N={args.n} batch: {r / 1e6:.3f} M boat-steps/s ({per_boat_step_us:.3f} us per boat-step); "
              f"with observations() each step: {r_obs / 1e6:.3f} M/s; N=16: {small / 1e6:.3f} M/s")
        print(f"{kind}: single Simulator.step(rudder, sail): {one_us:.3f} us a call of 1 step, {ten_us:.3f} us of 10: "
              f"C++ step {cpp_us:.3f} us, Python and binding {one_us - cpp_us:.3f} us a call")
    floor = 1e6 * attribute_time(args.single_steps, args.repeats)
    res["property_read_us"] = floor
    print(f"a bound property read (sim.time): {floor:.3f} us")
    # wall time above; CPU time of the same timings below (they differ when the core is shared)
    for kind in ("4dof", "3dof"):
        c = CPU[(kind, "batch", args.n, False)]
        res[kind]["batch_boat_steps_per_cpu_s"] = args.n * args.steps / c
        res[kind]["single_step_cpu_us"] = 1e6 * CPU[(kind, "single", 1)] / min(args.single_steps, 19999)
        print(f"{kind} (CPU time): batch {args.n * args.steps / c / 1e6:.3f} M boat-steps per CPU-second, "
              f"single step {res[kind]['single_step_cpu_us']:.3f} us")
    if args.json:
        print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
