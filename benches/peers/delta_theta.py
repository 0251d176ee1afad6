"""Delta theta = max theta - min theta over the steady period of Section 5's robot at omega = 2.5
and 6 rad/s (Figures 6, 7), computed by the SciPy peer of hybrid_sweep.py: the independent
values that tests/section5.rs pins the Rust model to. Run: python delta_theta.py"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
import hybrid_sweep as h
def delta_theta(omega):
    """Delta theta (deg) of the steady period from rest, sampled as the Rust runtime does."""
    model = h.Model(omega)
    ph, phd, _ = model.steering(0.0)
    y_dot, theta_dot = h.initial_velocity(h.VEHICLE, ph, phd)
    y = np.array([0.0, 0.0, 0.0, 0.0, y_dot, theta_dot])
    mode = model.select_mode(0.0, y, (h.STICK, h.STICK), (False, False))
    t, tp = 0.0, 2.0 * math.pi / omega
    previous = (h.body_velocity(y), mode)
    for _ in range(h.MAX_PERIODS):
        y_next, mode_next, _ = h.run_period(model, t, y, mode, False)
        v = h.body_velocity(y_next)
        scale = max(1e-3, np.max(np.abs(v)))
        converged = mode_next == previous[1] and np.max(np.abs(v - previous[0])) / scale < h.PERIODIC_TOLERANCE
        t, y, mode, previous = t + tp, y_next, mode_next, (v, mode_next)
        if converged:
            y_end, _, thetas = h.run_period(model, t, y, mode, True)
            return math.degrees(max(thetas) - min(thetas))

if __name__ == "__main__":
    for w in (2.5, 6.0):
        print(w, repr(delta_theta(w)))
