"""An autopilot loop at a fixed rate against the simulated CyberShip II (the Python twin
of 01_autopilot_loop.cpp): read the sensors, read the guidance (49), one controller step,
check its status, hold tau over the tick while the plant is integrated with RK4 substeps.

This is the step-by-step API; each step is one C++ call (a few microseconds plus Python
overhead). For whole runs use shipbs.simulate (02_paper_scenario.py), which runs the
same loop in C++.

Usage: python examples/01_autopilot_loop.py [rate_hz=100] [duration_s=60]
Exit code 0 when the loop tracked the reference (a smoke test).
"""

import math
import sys

import numpy as np
import shipbs


def main(rate_hz: float = 100.0, duration: float = 60.0) -> int:
    h = 1.0 / rate_hz
    model = shipbs.cybership2()
    controller = shipbs.make_controller("nonsingular", model, limits={"magnitude": [200.0, 200.0, 100.0]})
    guidance = shipbs.PaperReference()
    environment = shipbs.PaperDisturbance()  # (50): unknown to the controller

    controller.reset()
    eta, nu = np.array([-0.5, 0.6, math.pi / 4]), np.zeros(3)
    counts = {"ok": 0, "saturated": 0, "error": 0}
    max_pos_err = max_yaw_err = 0.0
    ticks = round(duration * rate_hz)
    for k in range(ticks + 1):
        t = k * h
        eta_d, eta_d_dot, eta_d_ddot = guidance.at(t)
        out = controller.step(eta, nu, eta_d, eta_d_dot, eta_d_ddot, h)
        status = shipbs.Status(int(out.status))
        counts[
            "ok" if status == shipbs.Status.Ok else "saturated" if status == shipbs.Status.Saturated else "error"
        ] += 1
        if t >= 20.0:
            max_pos_err = max(max_pos_err, math.hypot(out.z1[0], out.z1[1]))
            max_yaw_err = max(max_yaw_err, abs(out.z1[2]))
        eta, nu = shipbs.integrate(model, environment, t, eta, nu, out.tau, h, substeps=10)

    print(f"shipbs autopilot loop (Python): {controller.kind} at {rate_hz:g} Hz for {duration:g} s")
    print(f"  statuses: {counts}")
    print(f"  after 20 s: max position error {max_pos_err:.3g} m, max heading error {max_yaw_err:.3g} rad")
    print(f"  final d_hat = {np.round(out.d_hat, 3)}, true d = {np.round(environment.at(duration), 3)}")
    tracked = counts["error"] == 0 and max_pos_err < 0.05 and max_yaw_err < 0.05
    return 0 if duration <= 20.0 or tracked else 1


if __name__ == "__main__":
    args = [float(a) for a in sys.argv[1:3]]
    sys.exit(main(*args))
