#!/usr/bin/python3
"""Paper 2's 3-DOF sailboat (Viel et al., after Melin) simulated the way its peers are written
(the paper 2 authors' own script, Fossen's Python vehicle simulator): the state is a NumPy array,
a derivative function returns a new array, and each call advances one explicit Euler step. Written
from paper 2's equations 1-12 for bench/compare_peer.sh; it is the baseline Leeway is timed
against, not part of Leeway.

State x = [x, y, theta, v, u, omega] (north, east, heading clockwise from north, forward and
lateral speed through the water, yaw rate); the wind blows toward psi_tw at a_tw (m/s); no current.
Usage: peer_melin3dof.py OUT.csv [duration_s] [rudder_deg] [sheet_deg]
"""
import sys

import numpy as np

# Paper 2, Table 1 (data/boats/viel2018.toml)
P = dict(p1=0.03, p2=40.0, p3=6000.0, p4=200.0, p5=1500.0, p6=0.5, p7=0.5, p8=2.0, p9=300.0,
         p10=400.0, p11=0.2, rudder_max=np.pi / 4, sail_max=np.pi / 2)


def sail_angle(sheet, psi_aw):
    # the wind sets the sail within the sheet (paper 2, section 3.2)
    opening = min(abs(sheet), P["sail_max"], abs(np.pi - abs(psi_aw)))
    return -opening if psi_aw > 0.0 else opening


def f(x, u_cmd, wind):
    """dx/dt of paper 2's eqs 1-9."""
    _, _, theta, v, u, omega = x
    a_tw, psi_tw = wind
    delta_r = np.clip(u_cmd[0], -P["rudder_max"], P["rudder_max"])
    # apparent wind in the boat's frame (section 2.3)
    W = np.array([a_tw * np.cos(psi_tw - theta) - abs(v), a_tw * np.sin(psi_tw - theta)])
    a_aw = np.linalg.norm(W)
    psi_aw = np.arctan2(W[1], W[0])
    delta_s = sail_angle(u_cmd[1], psi_aw)
    g_rv = P["p5"] * v * v * np.sin(delta_r)          # eq 7
    g_ru = P["p5"] * u * abs(u) * np.cos(delta_r)     # eq 8
    g_s = P["p4"] * a_aw * np.sin(delta_s - psi_aw)   # eq 9
    wind_force = P["p1"] * a_tw ** 2
    return np.array([
        v * np.cos(theta) - u * np.sin(theta),                                        # eq 1
        v * np.sin(theta) + u * np.cos(theta),                                        # eq 2
        omega,                                                                        # eq 3
        (g_s * np.sin(delta_s) - g_rv * P["p11"] * np.sin(delta_r) - P["p2"] * v * abs(v)
         + wind_force * np.cos(psi_tw - theta)) / P["p9"],                            # eq 4
        (-g_ru * P["p11"] * np.cos(delta_r) - P["p2"] * u * abs(u)
         + wind_force * np.sin(psi_tw - theta)) / P["p9"],                            # eq 5
        (g_s * (P["p6"] - P["p7"] * np.cos(delta_s)) - g_rv * P["p8"] * np.cos(delta_r)
         - P["p3"] * omega * abs(v)) / P["p10"],                                      # eq 6
    ])


def step(x, u_cmd, wind, dt):
    """One explicit Euler step, as the peers advance their vehicles."""
    return x + dt * f(x, u_cmd, wind)


def main():
    out = sys.argv[1]
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 200.0
    rudder = np.radians(float(sys.argv[3]) if len(sys.argv) > 3 else 0.0)
    sheet = np.radians(float(sys.argv[4]) if len(sys.argv) > 4 else 45.0)
    dt, record_every = 0.01, 10          # 0.01 s steps, a row every 0.1 s
    wind = (10.0, np.pi / 2)             # 10 m/s toward east (from 270 deg)
    x = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    n = int(round(duration / dt))
    rows = []
    for k in range(n + 1):
        if k % record_every == 0:
            rows.append(np.concatenate(([k * dt], x)))
        if k < n:
            x = step(x, (rudder, sheet), wind, dt)
    np.savetxt(out, np.array(rows), delimiter=",", fmt="%.6f",
               header="t_s,north_m,east_m,heading_rad,v_mps,u_mps,omega_rps", comments="")
    print(f"final north {x[0]:.4f} m east {x[1]:.4f} m heading {np.degrees(x[2]) % 360:.4f} deg")


if __name__ == "__main__":
    main()
