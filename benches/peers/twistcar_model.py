"""The Twistcar's equations typed from the paper, for the SciPy peers of the bench (`cargo bench --bench twistcar`).

Eqs (3) and (8) (with (phi' + theta')^2 in B1, B2), dimensional, q = (x, y, theta, phi) with
(x, y) the centre of mass of link 1. Geometry: p1 = c1 - b1 e1, joint = c1 + h1 e1,
c2 = joint - h2 e2, p2 = joint - l2 e2, h_i = l_i - b_i.
"""

import math

import numpy as np


class Vehicle:
    def __init__(self, l1, l2, b1, b2, m1, m2, j1, j2):
        self.l1, self.l2, self.b1, self.b2 = l1, l2, b1, b2
        self.m1, self.m2, self.j1, self.j2 = m1, m2, j1, j2
        self.h1, self.h2 = l1 - b1, l2 - b2

    def terms(self, q, qd):
        """M (4x4), B (4), W (2x4), W' q' (2) at (q, q')."""
        _, _, th, ph = q
        xd, yd, thd, phd = qd
        h1, h2, m1, m2 = self.h1, self.h2, self.m1, self.m2
        s_t, c_t = math.sin(th), math.cos(th)
        s_tp, c_tp = math.sin(th + ph), math.cos(th + ph)
        s_p, c_p = math.sin(ph), math.cos(ph)
        m = m1 + m2
        m13 = m2 * (h2 * s_tp - h1 * s_t)
        m14 = m2 * h2 * s_tp
        m23 = m2 * (h1 * c_t - h2 * c_tp)
        m24 = -m2 * h2 * c_tp
        m33 = self.j1 + self.j2 + m2 * (h1 * h1 + h2 * h2 - 2.0 * h1 * h2 * c_p)
        m34 = self.j2 + m2 * (h2 * h2 - h1 * h2 * c_p)
        m44 = self.j2 + m2 * h2 * h2
        mass = np.array(
            [[m, 0.0, m13, m14], [0.0, m, m23, m24], [m13, m23, m33, m34], [m14, m24, m34, m44]]
        )
        w2 = (thd + phd) ** 2
        b = np.array(
            [
                m2 * (h2 * w2 * c_tp - h1 * thd * thd * c_t),
                m2 * (h2 * w2 * s_tp - h1 * thd * thd * s_t),
                m2 * h1 * h2 * phd * (phd + 2.0 * thd) * s_p,
                -m2 * h1 * h2 * thd * thd * s_p,
            ]
        )
        w = np.array([[-s_t, c_t, -self.b1, 0.0], [-s_tp, c_tp, h1 * c_p - self.l2, -self.l2]])
        drift = np.array(
            [
                -c_t * thd * xd - s_t * thd * yd,
                -c_tp * (thd + phd) * xd - s_tp * (thd + phd) * yd - h1 * s_p * phd * thd,
            ]
        )
        return mass, b, w, drift

    def accelerations(self, q, qd, phidd, forces):
        """(x'', y'', theta'') and the lateral forces lambda from rows 1-3 of eq (7) with
        phi'' prescribed. `forces[k]` is None for a sticking axle (eq 9 holds) or the skid
        force it carries."""
        mass, b, w, drift = self.terms(q, qd)
        sticking = [k for k in range(2) if forces[k] is None]
        n = 3 + len(sticking)
        a = np.zeros((n, n))
        r = np.zeros(n)
        a[:3, :3] = mass[:3, :3]
        r[:3] = -b[:3] - mass[:3, 3] * phidd
        for k in range(2):
            if forces[k] is not None:
                r[:3] += w[k, :3] * forces[k]
        for i, k in enumerate(sticking):
            a[:3, 3 + i] = -w[k, :3]
            a[3 + i, :3] = w[k, :3]
            r[3 + i] = -drift[k] - w[k, 3] * phidd
        sol = np.linalg.solve(a, r)
        lam = [0.0, 0.0]
        for k in range(2):
            lam[k] = forces[k] if forces[k] is not None else sol[3 + sticking.index(k)]
        qdd = np.array([sol[0], sol[1], sol[2], phidd])
        sigma = w @ np.asarray(qd)
        sigma_dot = w @ qdd + drift
        return sol[:3], lam, sigma, sigma_dot

    def normal_forces(self, phi, d, g):
        """(N1a, N1b, N2): vertical balance and moments about c1 (body frame, origin c1)."""
        s, c = math.sin(phi), math.cos(phi)
        wheels = [(-self.b1, d), (-self.b1, -d), (self.h1 - self.l2 * c, -self.l2 * s)]
        c2 = (self.h1 - self.h2 * c, -self.h2 * s)
        a = np.array([[1.0, 1.0, 1.0], [w[1] for w in wheels], [w[0] for w in wheels]])
        r = g * np.array([self.m1 + self.m2, self.m2 * c2[1], self.m2 * c2[0]])
        return np.linalg.solve(a, r)


def robot():
    """Section 2's robot."""
    l1, l2, m1, m2 = 0.36, 0.19, 2.3, 0.23
    return Vehicle(l1, l2, 0.206, 0.5 * l2, m1, m2, m1 * l1**2 / 12.0, m2 * l2**2 / 12.0)


def robot_hybrid():
    """Section 5's robot."""
    l1, l2, m1, m2 = 0.362, 0.19, 2.29, 0.229
    return Vehicle(l1, l2, 0.1249, 0.5 * l2, m1, m2, m1 * l1**2 / 12.0, m2 * l2**2 / 12.0)


def initial_velocity(v, phi, phid):
    """At rest with x' = 0 and theta = 0: (y', theta') from eq (9), as the Rust runtime starts."""
    w = np.array([[1.0, -v.b1], [math.cos(phi), v.h1 * math.cos(phi) - v.l2]])
    y_dot, theta_dot = np.linalg.solve(w, np.array([0.0, v.l2 * phid]))
    return y_dot, theta_dot
