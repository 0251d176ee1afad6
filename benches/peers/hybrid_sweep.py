"""Peer for the bench (`cargo bench --bench twistcar`): Section 5's frequency sweep of the hybrid friction model, event-driven
with SciPy's DOP853.

Section 5's robot, phi = 0.6 cos(omega t), mu = 0.3, d = 0.1 m, g = 9.81 m/s^2, normal forces
from the static balance (28) with the true positions. Each axle sticks (eq 9, |lambda| <= mu N)
or skids with lambda = -mu N s; the switches are terminal events of solve_ivp (a sticking axle's
mu N - |lambda| or a skidding axle's s sigma falling through zero), after which the next skid
state is the first consistent one, fewest skidding axles first. The Rust runtime differs in two
ways: it solves the Coulomb contact problem at a switch (the same state wherever exactly one is
consistent, tests/contact.rs), and it also finds zeros of an event function inside a step,
where solve_ivp sees only sign changes between steps. Each
frequency runs from rest until the body-frame velocities at two successive period boundaries
agree to 1e-7 (at most 400 periods); rtol 1e-10, atol 1e-12. Frequencies 0.3, 0.35, ..., 8.5
rad/s run on `--processes` worker processes (default 2, the cores of these machines).

Prints one JSON object: the wall time of the sweep (best of `--repeats`) and, per frequency, the
displacement per cycle S (m) or null where the run failed or did not converge, so that the caller
can check that both codes found the same motions.
"""

import argparse
import json
import math
import multiprocessing
import time

import numpy as np
from scipy.integrate import solve_ivp

from twistcar_model import initial_velocity, robot_hybrid

VEHICLE = robot_hybrid()
EPS, MU, D, G = 0.6, 0.3, 0.1, 9.81
RTOL, ATOL = 1e-10, 1e-12
PERIODIC_TOLERANCE, MAX_PERIODS, MAX_EVENTS_PER_PERIOD = 1e-7, 400, 1000
SAMPLES_PER_PERIOD = 512
STICK = 0


class Model:
    def __init__(self, omega):
        self.omega = omega

    def steering(self, t):
        w = self.omega
        s, c = math.sin(w * t), math.cos(w * t)
        return EPS * c, -EPS * w * s, -EPS * w * w * c

    def evaluate(self, t, y, mode):
        """Accelerations, lambda, sigma, sigma', axle normal forces in `mode` (s per axle, 0 = stick)."""
        ph, phd, phdd = self.steering(t)
        n = VEHICLE.normal_forces(ph, D, G)
        normals = (n[0] + n[1], n[2])
        forces = [None if s == STICK else -MU * normals[k] * s for k, s in enumerate(mode)]
        acc, lam, sigma, sigma_dot = VEHICLE.accelerations(
            (y[0], y[1], y[2], ph), (y[3], y[4], y[5], phd), phdd, forces
        )
        return acc, lam, sigma, sigma_dot, normals

    def rhs(self, mode):
        def f(t, y):
            acc, *_ = self.evaluate(t, y, mode)
            return [y[3], y[4], y[5], acc[0], acc[1], acc[2]]

        return f

    def event_values(self, t, y, mode):
        _, lam, sigma, _, normals = self.evaluate(t, y, mode)
        return [
            MU * normals[k] - abs(lam[k]) if s == STICK else s * sigma[k]
            for k, s in enumerate(mode)
        ]

    def events(self, mode):
        def make(k):
            def g(t, y):
                return self.event_values(t, y, mode)[k]

            g.terminal, g.direction = True, -1
            return g

        return [make(0), make(1)]

    def select_mode(self, t, y, old, fired):
        _, lam_old, _, _, _ = self.evaluate(t, y, old)

        def options(k):
            s = old[k]
            if s == STICK and fired[k]:
                return [-1 if lam_old[k] > 0 else 1]
            if s == STICK:
                return [STICK, 1, -1]
            if fired[k]:
                return [STICK, -s]
            return [s]

        candidates = [(a, b) for a in options(0) for b in options(1)]
        skids = lambda m: sum(1 for s in m if s != STICK)
        changes = lambda m: sum(1 for k in range(2) if m[k] != old[k])
        candidates.sort(key=lambda m: (skids(m), changes(m)))
        for m in candidates:
            try:
                _, lam, _, sigma_dot, normals = self.evaluate(t, y, m)
            except np.linalg.LinAlgError:
                continue
            ok = True
            for k in range(2):
                if m[k] == STICK:
                    ok &= abs(lam[k]) <= MU * normals[k] * (1.0 + 1e-9)
                elif old[k] == STICK and fired[k]:
                    pass
                elif old[k] == STICK or fired[k]:
                    ok &= m[k] * sigma_dot[k] > 0.0
            if ok:
                return m
        return None


def body_velocity(y):
    s, c = math.sin(y[2]), math.cos(y[2])
    return np.array([c * y[3] + s * y[4], -s * y[3] + c * y[4], y[5]])


def run_period(model, t0, y0, mode, sample):
    """One period from (t0, y0) in `mode`: the end state and mode, and theta sampled on the
    period's grid when `sample`."""
    tp = 2.0 * math.pi / model.omega
    t_end = t0 + tp
    t, y = t0, np.asarray(y0, dtype=float)
    thetas, events = [], 0
    grid = t0 + tp * np.arange(SAMPLES_PER_PERIOD + 1) / SAMPLES_PER_PERIOD
    while t < t_end:
        t_eval = grid[(grid >= t) & (grid <= t_end)] if sample else None
        sol = solve_ivp(
            model.rhs(mode), (t, t_end), y, method="DOP853", rtol=RTOL, atol=ATOL,
            events=model.events(mode), t_eval=t_eval,
        )
        if sample:
            thetas.extend(sol.y[2])
        if sol.status == 1:
            fired = [len(sol.t_events[k]) > 0 for k in range(2)]
            t = max(sol.t_events[k][0] for k in range(2) if fired[k])
            y = sol.y_events[[k for k in range(2) if fired[k]][0]][0]
            mode = model.select_mode(t, y, mode, fired)
            events += 1
            if mode is None or events > MAX_EVENTS_PER_PERIOD:
                raise RuntimeError("no consistent skid state or chattering")
        elif sol.status == 0:
            t, y = t_end, sol.y[:, -1]
        else:
            raise RuntimeError(sol.message)
    return y, mode, thetas


def steady_displacement(omega):
    """S per cycle at the steady motion (None if it fails or is not reached)."""
    model = Model(omega)
    ph, phd, _ = model.steering(0.0)
    y_dot, theta_dot = initial_velocity(VEHICLE, ph, phd)
    y = np.array([0.0, 0.0, 0.0, 0.0, y_dot, theta_dot])
    try:
        mode = model.select_mode(0.0, y, (STICK, STICK), (False, False))
        t, tp = 0.0, 2.0 * math.pi / omega
        previous = (body_velocity(y), mode)
        for _ in range(MAX_PERIODS):
            y_next, mode_next, _ = run_period(model, t, y, mode, False)
            v = body_velocity(y_next)
            scale = max(1e-3, np.max(np.abs(v)))
            converged = mode_next == previous[1] and np.max(np.abs(v - previous[0])) / scale < PERIODIC_TOLERANCE
            t, y, mode, previous = t + tp, y_next, mode_next, (v, mode_next)
            if converged:
                # the next period, sampled: the one the Rust runtime measures too
                y_end, _, thetas = run_period(model, t, y, mode, True)
                mean_theta = float(np.mean(thetas))
                return (y_end[0] - y[0]) * math.cos(mean_theta) + (y_end[1] - y[1]) * math.sin(mean_theta)
        return None
    except (RuntimeError, np.linalg.LinAlgError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args()
    omegas = [0.3 + 0.05 * i for i in range(165)]
    best, rows = math.inf, None
    for _ in range(args.repeats):
        start = time.perf_counter()
        with multiprocessing.Pool(args.processes) as pool:
            rows = pool.map(steady_displacement, omegas)
        best = min(best, time.perf_counter() - start)
    print(
        json.dumps(
            {
                "name": "hybrid sweep, 165 frequencies to steady state (SciPy DOP853, events)",
                "seconds": best,
                "processes": args.processes,
                "rows": [{"omega": w, "S": s} for w, s in zip(omegas, rows)],
            }
        )
    )


if __name__ == "__main__":
    main()
