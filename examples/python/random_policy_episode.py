#!/usr/bin/python3
"""One episode of leeway.gym's station keeping under a random policy, its track rendered and
saved as a PNG (render() gives the RGB array; matplotlib writes it).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_policy_episode.py --out track.png
"""

import argparse
import sys

import leeway.gym


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="Leeway/StationKeeping-v0")
    ap.add_argument("--boat", default="3dof", choices=["3dof", "4dof"])
    ap.add_argument("--duration", type=float, default=120.0, help="episode length (s)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="random_policy_track.png")
    args = ap.parse_args(argv)
    env = leeway.gym.make(args.env, boat=args.boat, duration_s=args.duration)
    obs, info = env.reset(seed=args.seed)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        steps += 1
        if terminated or truncated:
            break
    image = env.render()
    import matplotlib.image

    matplotlib.image.imsave(args.out, image)
    print(f"{args.env} on the {args.boat} boat, random policy: {steps} steps, return {total:.1f}, "
          f"{'terminated' if terminated else 'truncated'} at t = {info['t_s']:.1f} s; track in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
