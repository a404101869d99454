#!/usr/bin/python3
"""A matplotlib figure of one run: paper 1's course-keeping run as NumPy arrays (leeway's run()
returns trajectory.csv's columns), its track, course and heading, heel and rudder.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_run.py --out run.png
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import leeway  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="course_control")
    ap.add_argument("--duration", type=float, default=200.0, help="run length (s)")
    ap.add_argument("--out", default="run.png")
    args = ap.parse_args(argv)
    sim = leeway.Simulator(args.scenario, {"run.duration_s": args.duration})
    tr = sim.run()
    t = tr["t_s"]
    signed = lambda deg: (deg + 180.0) % 360.0 - 180.0  # noqa: E731  compass to (-180, 180]
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    ax[0, 0].plot(tr["east_m"], tr["north_m"])
    ax[0, 0].set_xlabel("east (m)")
    ax[0, 0].set_ylabel("north (m)")
    ax[0, 0].set_title("track")
    ax[0, 0].set_aspect("equal", adjustable="datalim")
    ax[0, 1].plot(t, signed(tr["course_deg"]), label="course over ground")
    ax[0, 1].plot(t, signed(tr["heading_deg"]), label="heading")
    ax[0, 1].set_xlabel("time (s)")
    ax[0, 1].set_ylabel("angle (deg)")
    ax[0, 1].set_title("course and heading")
    ax[0, 1].legend()
    ax[1, 0].plot(t, tr["roll_deg"])
    ax[1, 0].set_xlabel("time (s)")
    ax[1, 0].set_ylabel("heel (deg, + starboard)")
    ax[1, 0].set_title("heel")
    ax[1, 1].plot(t, tr["rudder_deg"], label="rudder")
    ax[1, 1].plot(t, tr["sail_deg"], label="boom")
    ax[1, 1].set_xlabel("time (s)")
    ax[1, 1].set_ylabel("angle (deg, + to port)")
    ax[1, 1].set_title("actuators")
    ax[1, 1].legend()
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle(f"{args.scenario}: {args.duration:g} s, {tr.n_rows} rows")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}: {tr.n_rows} rows, final position north {tr['north_m'][-1]:.1f} m, "
          f"east {tr['east_m'][-1]:.1f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
