"""Peer for `twistcar bench`: the no-skid DAE of Section 2 with SciPy's DOP853.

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

L1, L2, B1 = 0.36, 0.19, 0.206
B2 = 0.5 * L2
M1, M2 = 2.3, 0.23
J1, J2 = M1 * L1**2 / 12.0, M2 * L2**2 / 12.0
H1, H2 = L1 - B1, L2 - B2
PHI0, EPS, OMEGA = math.pi, 0.6, 1.0


def steering(t):
    s, c = math.sin(OMEGA * t), math.cos(OMEGA * t)
    return PHI0 + EPS * s, EPS * OMEGA * c, -EPS * OMEGA**2 * s


def rhs(t, y):
    x, yy, th, xd, yd, thd, _work, _int_v1 = y
    ph, phd, phdd = steering(t)
    s_t, c_t = math.sin(th), math.cos(th)
    s_tp, c_tp = math.sin(th + ph), math.cos(th + ph)
    s_p, c_p = math.sin(ph), math.cos(ph)
    m = M1 + M2
    m13 = M2 * (H2 * s_tp - H1 * s_t)
    m14 = M2 * H2 * s_tp
    m23 = M2 * (H1 * c_t - H2 * c_tp)
    m24 = -M2 * H2 * c_tp
    m33 = J1 + J2 + M2 * (H1 * H1 + H2 * H2 - 2.0 * H1 * H2 * c_p)
    m34 = J2 + M2 * (H2 * H2 - H1 * H2 * c_p)
    m44 = J2 + M2 * H2 * H2
    w = (thd + phd) ** 2
    b = (
        M2 * (H2 * w * c_tp - H1 * thd * thd * c_t),
        M2 * (H2 * w * s_tp - H1 * thd * thd * s_t),
        M2 * H1 * H2 * phd * (phd + 2.0 * thd) * s_p,
    )
    w1 = (-s_t, c_t, -B1, 0.0)
    w2 = (-s_tp, c_tp, H1 * c_p - L2, -L2)
    drift = (
        -c_t * thd * xd - s_t * thd * yd,
        -c_tp * (thd + phd) * xd - s_tp * (thd + phd) * yd - H1 * s_p * phd * thd,
    )
    a = np.array(
        [
            [m, 0.0, m13, -w1[0], -w2[0]],
            [0.0, m, m23, -w1[1], -w2[1]],
            [m13, m23, m33, -w1[2], -w2[2]],
            [w1[0], w1[1], w1[2], 0.0, 0.0],
            [w2[0], w2[1], w2[2], 0.0, 0.0],
        ]
    )
    r = np.array(
        [
            -b[0] - m14 * phdd,
            -b[1] - m24 * phdd,
            -b[2] - m34 * phdd,
            -drift[0] - w1[3] * phdd,
            -drift[1] - w2[3] * phdd,
        ]
    )
    sol = np.linalg.solve(a, r)
    xdd, ydd, thdd = sol[0], sol[1], sol[2]
    # row 4 of eq (7): tau = M4 . q'' + B4
    tau = m14 * xdd + m24 * ydd + m34 * thdd + m44 * phdd - M2 * H1 * H2 * thd * thd * s_p
    v1 = c_t * xd + s_t * yd  # p1' . e1 = c1' . e1: b1 e1' is normal to e1
    return [xd, yd, thd, xdd, ydd, thdd, tau * phd, v1]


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
    w = np.array([[1.0, -B1], [math.cos(ph), H1 * math.cos(ph) - L2]])
    y_dot, theta_dot = np.linalg.solve(w, np.array([0.0, L2 * phd]))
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
