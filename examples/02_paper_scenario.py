"""The paper's scenario (SPEC §9) with the three controllers, run in C++ by
shipbs.simulate, and a short comparison table; optionally a figure.

Usage: python examples/02_paper_scenario.py [duration_s=300] [--plot out.png]
"""

import sys
import time

import numpy as np
import shipbs


def main(argv: list) -> int:
    duration = float(argv[0]) if argv and not argv[0].startswith("-") else 300.0
    sc = shipbs.paper_scenario().replace(duration=duration)
    results = {}
    for name in ("traditional", "singular", "nonsingular"):
        start = time.perf_counter()
        results[name] = r = shipbs.simulate(sc, name)
        wall = time.perf_counter() - start
        m = r.metrics(after=min(20.0, duration / 2))
        print(
            f"{name:12s} max position error {m['max_position_error']:9.3g} m   "
            f"max heading error {m['max_heading_error']:9.3g} rad   "
            f"max RMS(d - d_hat) {m['rms_d_error']:8.3g}   ({wall:.2f} s)"
        )
    if "--plot" in argv:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for name, r in results.items():
            ax[0].plot(r.eta[:, 1], r.eta[:, 0], label=name)
            ax[1].semilogy(r.t, np.hypot(r.z1[:, 0], r.z1[:, 1]) + 1e-12, label=name)
        r = results["nonsingular"]
        ax[0].plot(r.eta_d[:, 1], r.eta_d[:, 0], "k--", label="reference (49)")
        ax[0].set(xlabel="$y$ (east) [m]", ylabel="$x$ (north) [m]", aspect="equal")
        ax[1].set(xlabel="$t$ [s]", ylabel=r"position error $|(x, y) - (x_d, y_d)|$ [m]")
        # One legend for both panels, below them: inside, it would cover the trajectory.
        fig.legend(*ax[0].get_legend_handles_labels(), loc="lower center", ncol=4, frameon=False)
        fig.tight_layout(rect=(0, 0.08, 1, 1))
        fig.savefig(argv[argv.index("--plot") + 1])
    ok = (
        results["nonsingular"].metrics(min(20.0, duration / 2))["max_position_error"]
        < results["traditional"].metrics(min(20.0, duration / 2))["max_position_error"]
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
