"""Peer for the bench (`cargo bench --bench twistcar`): the no-skid DAE of Section 2 with SciPy's DOP853.

Section 2's robot (l1 = 0.36 m, l2 = 0.19 m, b1 = 0.206 m, b2 = l2/2, m1 = 2.3 kg, m2 = 0.23 kg,
J_i = m_i l_i^2 / 12), steered by phi = pi + 0.6 sin(t), from rest, over 200 periods at
rtol 1e-10, atol 1e-12. The equations are the paper's eqs (3) and (8) typed by hand (with
(phi' + theta')^2 in B1, B2): rows 1-3 of M q'' + B = W^T lambda with eq (9), W q'' + W' q' = 0,
solved for (x'', y'', theta'', lambda1, lambda2) at each right-hand-side call.

Prints one JSON object: the best wall time of `--repeats` runs, the number of right-hand-side
calls, and the final state, so that the caller can check that both codes computed the same motion.
"""

import argparse
import json
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

from twistcar_model import initial_velocity, robot

VEHICLE = robot()
PHI0, EPS, OMEGA = math.pi, 0.6, 1.0


def steering(t):
    s, c = math.sin(OMEGA * t), math.cos(OMEGA * t)
    return PHI0 + EPS * s, EPS * OMEGA * c, -EPS * OMEGA**2 * s


def rhs(t, y):
    x, yy, th, xd, yd, thd, _work, _int_v1 = y
    ph, phd, phdd = steering(t)
    mass, b, w, drift = VEHICLE.terms((x, yy, th, ph), (xd, yd, thd, phd))
    # rows 1-3 of eq (7) and eq (9), unknowns (x'', y'', theta'', lambda1, lambda2)
    a = np.zeros((5, 5))
    a[:3, :3] = mass[:3, :3]
    a[:3, 3:] = -w[:, :3].T
    a[3:, :3] = w[:, :3]
    r = np.concatenate((-b[:3] - mass[:3, 3] * phdd, -drift - w[:, 3] * phdd))
    sol = np.linalg.solve(a, r)
    # row 4 of eq (7): tau = M4 . q'' + B4
    tau = mass[3, :3] @ sol[:3] + mass[3, 3] * phdd + b[3]
    v1 = math.cos(th) * xd + math.sin(th) * yd  # p1' . e1 = c1' . e1: b1 e1' is normal to e1
    return [xd, yd, thd, sol[0], sol[1], sol[2], tau * phd, v1]


def run():
    t_end = 200 * 2.0 * math.pi / OMEGA
    y0 = initial_state()
    return solve_ivp(
        rhs,
        (0.0, t_end),
        y0,
        method="DOP853",
        rtol=1e-10,
        atol=1e-12,
        t_eval=np.linspace(0.0, t_end, 201),
    )


def initial_state():
    """As the Rust runtime starts: x = y = theta = 0, x' = 0, and (y', theta') from eq (9)."""
    ph, phd, _ = steering(0.0)
    y_dot, theta_dot = initial_velocity(VEHICLE, ph, phd)
    return [0.0, 0.0, 0.0, 0.0, y_dot, theta_dot, 0.0, 0.0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    best, sol = math.inf, None
    for _ in range(args.repeats):
        start = time.perf_counter()
        sol = run()
        best = min(best, time.perf_counter() - start)
    final = sol.y[:, -1]
    print(
        json.dumps(
            {
                "name": "no-skid DAE, 200 periods, rtol 1e-10 (SciPy DOP853)",
                "seconds": best,
                "rhs_calls": int(sol.nfev),
                "status": int(sol.status),
                "final": {"x": final[0], "y": final[1], "theta": final[2]},
            }
        )
    )


if __name__ == "__main__":
    main()
