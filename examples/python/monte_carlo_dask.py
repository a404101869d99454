#!/usr/bin/python3
"""A Monte-Carlo study on Dask: paper 1's course-keeping run over gust records (seeds) and wind
directions, spread over a dask.distributed cluster with leeway.sweep. The table is the one
`leeway sweep` would write (sweep.csv); the statistics per wind direction are printed.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/monte_carlo_dask.py [--seeds 20] [--scheduler ADDRESS]

Without --scheduler a LocalCluster of --workers workers is started on this machine; with one,
the runs go to that cluster (its workers need the leeway package importable).
"""

import argparse
import sys

import leeway


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--directions", default="300,310,320", help="wind.from_deg values (deg)")
    ap.add_argument("--duration", type=float, default=100.0, help="run length (s)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--out", default=None, help="write the table here (sweep.csv format)")
    args = ap.parse_args(argv)
    from distributed import Client, LocalCluster

    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=False, dashboard_address=None)
        client = Client(cluster)
    try:
        result = leeway.sweep("course_control", {"wind.from_deg": args.directions, "run.seed": f"1:{args.seeds}:1"},
                              executor=client, overrides={"run.duration_s": args.duration})
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if args.out:
        result.write_csv(args.out)
    df = result.to_pandas()
    print(f"{len(df)} runs of {args.duration:g} s on {args.workers if not args.scheduler else 'remote'} Dask workers")
    stats = df.groupby("wind.from_deg")[["mean_speed_over_ground_mps", "mean_drift_leeward_deg", "max_heel_deg"]]
    print(stats.agg(["mean", "std"]).round(3).to_string())
    if not (df["status"] == "ok").all():
        print("some runs failed", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
