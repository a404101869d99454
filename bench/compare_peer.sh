#!/usr/bin/env bash
# Leeway against a Python simulator written the way its peers are (bench/peer_melin3dof.py: a
# NumPy state, a derivative function returning an array, one Euler step per call), on the same
# run: paper 2's 3-DOF boat, 200 s in open loop (rudder amidships, sheet 45 deg) in a steady
# 10 m/s wind from 270 deg, dt = 0.01 s, a trajectory row every 0.1 s (bench/peer_open_loop.toml).
# Whole process against whole process (start-up, imports, loading, the run, writing the CSV), CPU
# time (user + system) of the child processes, measured by getrusage; the faster one is repeated
# so its time is well above the clock's resolution. Issue 10's target: Leeway >= 100 x faster.
#
# The two must be the same run: their final positions agree within 0.5 m (the Euler steps' own
# error; RK4 at the same dt is exact to far less). Exits non-zero when they do not.
#
#   bench/compare_peer.sh [path/to/leeway]      (default: build/leeway)
set -euo pipefail
cd "$(dirname "$0")/.."
leeway="$(realpath "${1:-build/leeway}")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$leeway" "$tmp" <<'PY'
import csv, resource, subprocess, sys
leeway, tmp = sys.argv[1], sys.argv[2]

def cpu_of(cmd, repeat):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    for _ in range(repeat):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)) / repeat

leeway_cmd = [leeway, "run", "bench/peer_open_loop.toml", "--out", f"{tmp}/leeway"]
python_cmd = ["/usr/bin/python3", "bench/peer_melin3dof.py", f"{tmp}/python.csv"]
t_leeway = cpu_of(leeway_cmd, 30)
t_python = cpu_of(python_cmd, 3)
with open(f"{tmp}/leeway/trajectory.csv") as f:
    last = list(csv.DictReader(f))[-1]
with open(f"{tmp}/python.csv") as f:
    plast = list(csv.DictReader(f))[-1]
ln, le = float(last["north_m"]), float(last["east_m"])
pn, pe = float(plast["north_m"]), float(plast["east_m"])
gap = ((ln - pn) ** 2 + (le - pe) ** 2) ** 0.5
print(f"final position: Leeway ({ln:.3f}, {le:.3f}) m, Python ({pn:.3f}, {pe:.3f}) m, gap {gap:.3f} m")
print(f"CPU per run: Leeway {t_leeway * 1e3:.2f} ms, Python {t_python * 1e3:.1f} ms, "
      f"ratio {t_python / t_leeway:.0f}x (target >= 100x)")
sys.exit(0 if gap < 0.5 else 1)
PY
