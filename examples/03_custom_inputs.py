"""User-defined reference and disturbance from Python: a figure-eight reference as a
vectorized callable, a gusty disturbance as a scalar-only callable, plus measurement
noise, actuator limits and a plant that differs from the controller's model.

Callables are evaluated once, before the run, on every plant stage time (spacing
dt / (2 substeps)); a vectorized one (accepting a NumPy array of times) costs one call.

Usage: python examples/03_custom_inputs.py [duration_s=120]
"""

import math
import sys

import numpy as np
import shipbs


def figure_eight(t):
    """(eta_d, eta_d', eta_d''), each of shape (3,) for a scalar t or (3, N) for an array:
    x = 3 sin(w t), y = 1.5 sin(2 w t), psi = 0.3 sin(w t), analytic derivatives."""
    w = 0.03
    t = np.asarray(t, dtype=float)
    s1, c1, s2, c2 = np.sin(w * t), np.cos(w * t), np.sin(2 * w * t), np.cos(2 * w * t)
    return (
        np.array([3 * s1, 1.5 * s2, 0.3 * s1]),
        np.array([3 * w * c1, 3 * w * c2, 0.3 * w * c1]),
        np.array([-3 * w * w * s1, -6 * w * w * s2, -0.3 * w * w * s1]),
    )


def gusts(t):
    """Scalar-only (math module): evaluated point by point."""
    return [
        2.0 + 3.0 * math.sin(0.5 * t) * math.exp(-(((t % 40.0) - 20.0) ** 2) / 50.0),
        -1.0 + math.cos(0.2 * t),
        0.5 * math.sin(0.1 * t),
    ]


def main(duration: float = 120.0) -> int:
    eta_d0 = figure_eight(0.0)[0]
    sc = shipbs.paper_scenario().replace(
        reference=figure_eight, disturbance=gusts, eta0=eta_d0 + [0.3, -0.2, 0.1], duration=duration
    )
    r = shipbs.simulate(
        sc,
        "nonsingular",
        dt=0.01,
        substeps=2,
        noise_std={"eta": [1e-3, 1e-3, 1e-3], "nu": 0.0},
        seed=1,
        limits={"magnitude": 150.0},
        plant=shipbs.cybership2_skjetne2004(),
    )
    print(r.summary())
    m = r.metrics(after=30.0)
    print(f"figure eight, noisy sensors, model error: max position error after 30 s {m['max_position_error']:.3g} m")
    return 0 if m["max_position_error"] < 0.1 and not r.summary["plant_diverged"] else 1


if __name__ == "__main__":
    sys.exit(main(*[float(a) for a in sys.argv[1:2]]))
