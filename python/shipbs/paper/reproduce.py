"""`shipbs paper --out DIR`: reproduce the paper's simulation study (SPEC §9).

Writes to DIR the figures of the paper's Fig. 3-9, a discretization study and a
singularity study (figures + tables), metrics.csv / metrics.md, summary.md whose
verdicts are computed from the metrics (shipbs.paper.claims), and index.html, all of
it in one self-contained page (shipbs.paper.html).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Dict, List, Mapping

from ..files import atomic_open, check_writable_dir
from ..markdown import table as markdown_table
from ..scenario import paper_scenario
from ..simulation import CONTROLLERS, simulate
from . import claims, html, runs

FIGURES = {
    "fig3_trajectory_singular_nonsingular.png": "Fig. 3: path in the plane, singular vs nonsingular",
    "fig4_tau_singular.png": "Fig. 4: singular controller's tau1-tau3",
    "fig5_tau_nonsingular.png": "Fig. 5: nonsingular controller's tau1-tau3",
    "fig6_trajectory_nonsingular_traditional.png": "Fig. 6: path in the plane, nonsingular vs traditional",
    "fig7_disturbance_estimate.png": "Fig. 7: d and the FTDO's d_hat",
    "fig8_position_error.png": "Fig. 8: tracking errors, nonsingular vs traditional",
    "fig9_ftdo_noise.png": "Fig. 9: FTDO with and without measurement noise",
    "discretization.png": "explicit vs implicit observer + filter, no noise",
    "discretization_noise.png": "explicit vs implicit observer + filter, noise std 1e-3",
    "singularity.png": "peak |tau| against the sample period h",
}
TABLES = (
    "metrics.csv",
    "metrics.md",
    "discretization.md",
    "singularity.csv",
    "singularity.md",
    "summary.md",
    "index.html",
)
# The Markdown reports, in the order index.html shows them (the summary with its verdicts first).
REPORTS = ("summary.md", "metrics.md", "discretization.md", "singularity.md")

# Columns of metrics.md, grouped; "{a}" is the after-time of the run.
MD_GROUPS = {
    "Tracking (position error in m, heading error in rad, times in s)": [
        ("RMS pos", "rms_pos_m"),
        ("max pos", "max_pos_m"),
        ("RMS pos >{a}s", "rms_pos_after{a}s_m"),
        ("max pos >{a}s", "max_pos_after{a}s_m"),
        ("RMS ψ", "rms_psi_rad"),
        ("max ψ", "max_psi_rad"),
        ("RMS ψ >{a}s", "rms_psi_after{a}s_rad"),
        ("max ψ >{a}s", "max_psi_after{a}s_rad"),
        ("pos <1e-2 from", "settle_pos_0.01_s"),
        ("pos <1e-3 from", "settle_pos_0.001_s"),
        ("ψ <1e-2 from", "settle_psi_0.01_s"),
        ("ψ <1e-3 from", "settle_psi_0.001_s"),
    ],
    "Control input (N, N·m; total variation per second; energy ∫|τ|²dt in N²s)": [
        ("peak τ1", "peak_tau1"),
        ("peak τ2", "peak_tau2"),
        ("peak τ3", "peak_tau3"),
        ("TV τ1 /s", "tv_tau1_per_s"),
        ("TV τ2 /s", "tv_tau2_per_s"),
        ("TV τ3 /s", "tv_tau3_per_s"),
        ("energy", "energy_N2s"),
    ],
    "Estimation (N, N·m) and statuses (samples)": [
        ("RMS d1−d̂1 >{a}s", "rms_d_err1_after{a}s"),
        ("RMS d2−d̂2 >{a}s", "rms_d_err2_after{a}s"),
        ("RMS d3−d̂3 >{a}s", "rms_d_err3_after{a}s"),
        ("saturated", "n_saturated"),
        ("non-finite in", "n_non_finite_input"),
        ("non-finite out", "n_non_finite_output"),
        ("bad h", "n_invalid_time_step"),
    ],
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        "Reproduce the paper's simulation study: the figures of Fig. 3-9, a discretization "
        "and a singularity study, metrics tables and summary.md with every claim's verdict "
        "computed from the numbers; index.html shows it all in a browser."
    )
    parser.epilog = "example: shipbs paper --out paper-output   (about a minute on 2 cores)"
    parser.add_argument("--out", default="paper-output", metavar="DIR", help="output directory (created)")
    parser.add_argument(
        "--duration",
        type=float,
        default=300.0,
        metavar="S",
        help=f"simulated time of each run in s (paper: 300; at least {MIN_DURATION:g})",
    )
    parser.add_argument(
        "--sweep-duration",
        type=float,
        default=20.0,
        metavar="S",
        help="simulated time of each run of the h sweep in s (capped by --duration)",
    )
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, metavar="N", help="parallel runs")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")
    parser.add_argument(
        "--beyond",
        choices=("quick", "full"),
        default=None,
        help="also run the beyond-the-paper studies (noise, sensing, actuators, missions) into "
        "DIR/beyond/ and DIR/beyond.md: 'quick' (about 2 min) or 'full' (their documented size)",
    )


# The shortest run whose metrics are all defined: 10 samples of the coarsest (10 ms) run.
MIN_DURATION = 0.1


def _check_args(args) -> None:
    for name in ("duration", "sweep_duration"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v >= MIN_DURATION):
            raise ValueError(f"--{name.replace('_', '-')} must be a number of seconds >= {MIN_DURATION:g}, got {v!r}")
    if isinstance(args.jobs, bool) or not isinstance(args.jobs, int) or args.jobs < 1:
        raise ValueError(f"--jobs must be an integer >= 1, got {args.jobs!r}")
    check_writable_dir(args.out, "--out")


def main(args: argparse.Namespace) -> int:
    """Run everything and write DIR; 2 (with a message on stderr) for bad arguments."""
    try:
        _check_args(args)
        from . import figures  # noqa: F401  (needs matplotlib: fail before the runs, not after)
    except ValueError as e:
        print(f"shipbs paper: error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"shipbs paper: error: needs matplotlib ({e}); pip install 'shipbs[plot]'", file=sys.stderr)
        return 2
    say = (lambda msg: None) if args.quiet else runs.stderr_progress
    t0 = time.perf_counter()
    os.makedirs(args.out, exist_ok=True)
    after = min(20.0, args.duration / 2)  # "after 20 s", shortened for short test runs
    specs = runs.build_specs(args.duration, args.sweep_duration)
    say(
        f"shipbs paper: {len(specs)} runs on {args.jobs} threads "
        f"({args.duration:g} s each, h sweep {min(args.sweep_duration, args.duration):g} s)"
    )
    bar = None if args.quiet else _bar(len(specs))

    def tick(msg: str) -> None:
        assert bar is not None
        bar.set_postfix_str(msg, refresh=False)
        bar.update()

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        traces: Mapping[str, runs.Trace] = runs.Runs(
            pool, simulate, paper_scenario(), specs, after, say if bar is None else tick
        )
        # Figures first: each waits only for its own runs, so drawing overlaps the simulations.
        sweep_t = min(args.sweep_duration, args.duration)
        draw_figures(args.out, traces, sweep_t)
        traces = dict(traces.items())
    if bar is not None:
        bar.close()
    t_sim = time.perf_counter() - t0

    main_runs = [traces[s.key] for s in specs_order(specs)]
    sweep = sweep_rows(traces)
    write_metrics_csv(os.path.join(args.out, "metrics.csv"), main_runs)
    write_metrics_md(os.path.join(args.out, "metrics.md"), main_runs, after)
    write_discretization_md(os.path.join(args.out, "discretization.md"), traces, after)
    write_singularity(args.out, sweep, sweep_t)
    m = {tr.spec.key: tr.metrics for tr in main_runs}
    extra = {tr.spec.key: tr.extra for tr in main_runs}
    verdicts = claims.evaluate(m, extra, sweep, after)
    write_summary(os.path.join(args.out, "summary.md"), verdicts, claims.findings(m, extra, sweep, after), args, after)
    reports = list(REPORTS)
    if args.beyond:
        from . import beyond

        beyond.run(args.out, args.beyond == "quick", say)
        reports.append(beyond.REPORT)
    html.write_index(args.out, FIGURES, reports, "shipbs: reproduction of the paper's simulation study")
    total = time.perf_counter() - t0
    say(f"shipbs paper: done in {total:.1f} s (runs and figures {t_sim:.1f} s) -> {args.out}")
    return 0


def _bar(total: int):
    """A tqdm progress bar on stderr if tqdm is installed, else None (one line per run)."""
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, file=sys.stderr, unit="run", leave=False)


def specs_order(specs: List[runs.RunSpec]) -> List[runs.RunSpec]:
    """Table order: the main comparison, then noise, then the discretization study."""
    rank = {name: i for i, name in enumerate(CONTROLLERS)}  # the C++ ControllerKind order
    return sorted(
        (s for s in specs if not s.sweep),
        key=lambda s: (
            s.key.startswith("disc_"),
            s.noise > 0,
            s.dt,
            s.discretization != "implicit",
            s.s,
            rank[s.controller],
        ),
    )


def sweep_rows(traces) -> List[Dict]:
    rows = []
    for tr in traces.values():
        if tr.spec.sweep:
            rows.append(
                dict(
                    controller=tr.spec.controller,
                    s=tr.spec.s,
                    h_s=tr.spec.dt,
                    duration_s=tr.spec.duration,
                    **tr.metrics,
                )
            )
    rows.sort(key=lambda r: (r["s"], r["controller"], -r["h_s"]))
    return rows


def _spec_cols(tr: runs.Trace) -> Dict:
    s = tr.spec
    return dict(
        run=s.key,
        controller=s.controller,
        s1_s2=s.s,
        discretization=s.discretization,
        h_s=s.dt,
        noise_std=s.noise,
        duration_s=s.duration,
    )


def write_metrics_csv(path: str, traces: List[runs.Trace]) -> None:
    rows = [dict(_spec_cols(tr), **tr.metrics) for tr in traces]
    with atomic_open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def write_metrics_md(path: str, traces: List[runs.Trace], after: float) -> None:
    a = f"{after:g}"
    parts = [
        f"# Metrics of the paper scenario\n\nPer run: controller, s1 = s2, discretization of the "
        f"observer and command filter, sample period h, measurement-noise std. '>{a}s' = samples "
        f"with t >= {a} s; 'from' = first time after which the error stays below the threshold "
        f"('never' = not by the end). Definitions: `shipbs.metrics`.\n"
    ]
    for title, cols in MD_GROUPS.items():
        header = ["run"] + [c[0].format(a=a) for c in cols]
        rows = [[tr.spec.label] + [claims.g(tr.metrics[c[1].format(a=a)]) for c in cols] for tr in traces]
        parts.append(f"## {title}\n\n" + markdown_table(header, rows) + "\n")
    with atomic_open(path, "w") as f:
        f.write("\n".join(parts))


def write_discretization_md(path: str, traces: Mapping[str, runs.Trace], after: float) -> None:
    a = f"{after:g}"
    keys = []
    for noise in ("", "_noise"):
        for h in ("1", "10"):
            for disc in ("implicit", "explicit"):
                k = f"disc_{disc}_h{h}ms{noise}"
                if disc == "implicit" and h == "1":
                    k = "nonsingular_s1" + noise
                keys.append(k)
    keys.append("nonsingular_s1_all_explicit")
    header = [
        "observer + filter",
        "h [ms]",
        "noise std",
        "peak |τ| after 5 s [N]",
        "TV τ1 [N/s]",
        f"RMS pos >{a}s [m]",
        f"RMS ψ >{a}s [rad]",
        f"RMS d1−d̂1 >{a}s [N]",
        "non-finite out",
    ]
    rows = []
    for k in keys:
        tr = traces[k]
        m = tr.metrics
        rows.append(
            [
                tr.spec.discretization,
                f"{tr.spec.dt * 1e3:g}",
                f"{tr.spec.noise:g}",
                claims.g(float(max(tr.extra["peak_tau_after5"]))),
                claims.g(m["tv_tau1_per_s"]),
                claims.g(m[f"rms_pos_after{a}s_m"]),
                claims.g(m[f"rms_psi_after{a}s_rad"]),
                claims.g(m[f"rms_d_err1_after{a}s"]),
                claims.g(m["n_non_finite_output"]),
            ]
        )
    with atomic_open(path, "w") as f:
        f.write(
            "# Discretization study (nonsingular controller, s1 = s2 = 1)\n\n"
            "explicit = forward Euler of the FTDO (S-1) and the command filter (S-2); implicit = the "
            "closed-form backward Euler of SPEC §8. The compensator (S-3, S-4) is implicit in both; "
            "the last row (all_explicit) makes it explicit too, as a naive port would.\n\n"
        )
        f.write(markdown_table(header, rows) + "\n")


def write_singularity(out: str, rows: List[Dict], duration: float) -> None:
    cols = [
        "controller",
        "s",
        "h_s",
        "duration_s",
        "peak_tau1",
        "peak_tau2",
        "peak_tau3",
        "peak_tau_norm_inf",
        "t_peak_s",
        "peak_beta_dot",
        "n_non_finite_output",
    ]
    with atomic_open(os.path.join(out, "singularity.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore", restval=0)
        w.writeheader()
        w.writerows(rows)
    header = [
        "controller",
        "s1 = s2",
        "h [ms]",
        "peak |τ1| [N]",
        "peak |τ2| [N]",
        "peak |τ3| [N·m]",
        "peak maxᵢ |τᵢ|",
        "t of that peak [s]",
        "peak |α̇ or β̇|",
        "non-finite out",
    ]
    body = [
        [
            r["controller"],
            f"{r['s']:g}",
            f"{r['h_s'] * 1e3:g}",
            claims.g(r["peak_tau1"]),
            claims.g(r["peak_tau2"]),
            claims.g(r["peak_tau3"]),
            claims.g(r["peak_tau_norm_inf"]),
            claims.g(r["t_peak_s"]),
            claims.g(r["peak_beta_dot"]),
            str(r.get("n_non_finite_output", 0)),
        ]
        for r in rows
    ]
    with atomic_open(os.path.join(out, "singularity.md"), "w") as f:
        f.write(f"# Singularity study: peak |τ| over {duration:g} s runs against the sample period h\n\n")
        f.write(
            "A truly singular law's peak has no limit as h shrinks: it depends on how close a sample "
            "lands to a zero crossing of z1, where |z1|^(gamma-1) is unbounded, and grows on average "
            "like h^(gamma-1); a nonsingular law's peak converges. 'peak |α̇ or β̇|' is the derivative "
            "the law uses: the analytic alpha' of (47) for the singular law, the filter's beta_dot for "
            "the nonsingular one.\n\n"
        )
        f.write(
            markdown_table(
                [
                    "controller",
                    "s1 = s2",
                    "log-log slope of peak |α̇ or β̇| vs h",
                    "spread of peak |τ| over the 3 finest h",
                ],
                [
                    [
                        c,
                        f"{s:g}",
                        claims.g(claims.loglog_slope(rows, c, s, "peak_beta_dot")),
                        claims.g(claims.sweep_limit(rows, c, s)[1]),
                    ]
                    for s in (1.0, 10.0)
                    for c in ("singular", "nonsingular")
                ],
            )
            + "\n\n"
        )
        f.write(markdown_table(header, body) + "\n")


def write_summary(path: str, verdicts: List[Dict], found: List[str], args, after: float) -> None:
    lines = [
        "# Summary: the paper's claims (SPEC §9) against our runs\n",
        f"Runs of {args.duration:g} s at h = 1 ms (RK4 plant, implicit discretization unless "
        f"stated), h sweep of {min(args.sweep_duration, args.duration):g} s. Every verdict below "
        "is computed from metrics.csv / singularity.csv by `shipbs.paper.claims`; the "
        "thresholds are stated with the numbers.\n",
    ]
    header = ["claim", "paper", "s1 = s2", "verdict", "numbers"]
    rows = [[v["claim"], v["figure"], str(v["s"]), f"**{v['verdict']}**", v["evidence"]] for v in verdicts]
    lines.append(markdown_table(header, rows) + "\n")
    lines.append("\n## What the paper does not say\n")
    lines += [f"- {x}" for x in found]
    with atomic_open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def draw_figures(out: str, traces, sweep_t: float) -> None:
    """Every figure; ``traces`` maps run keys to Traces (a runs.Runs waits for each)."""
    from . import figures

    p = lambda name: os.path.join(out, name)  # noqa: E731
    figures.trajectory(
        traces,
        ["singular_s{s}", "nonsingular_s{s}"],
        p("fig3_trajectory_singular_nonsingular.png"),
        "Fig. 3: singular vs nonsingular finite-time backstepping",
    )
    figures.control_input(
        traces, "singular", p("fig4_tau_singular.png"), "Fig. 4: singular finite-time backstepping, control input"
    )
    figures.control_input(
        traces,
        "nonsingular",
        p("fig5_tau_nonsingular.png"),
        "Fig. 5: nonsingular finite-time backstepping, control input",
    )
    figures.trajectory(
        traces,
        ["traditional", "nonsingular_s{s}"],
        p("fig6_trajectory_nonsingular_traditional.png"),
        "Fig. 6: nonsingular finite-time vs traditional backstepping",
    )
    figures.disturbance(
        traces,
        [
            ("nonsingular_s10", "s = 10", dict(color="tab:red", alpha=0.6)),
            ("nonsingular_s1", "s = 1", dict(color="tab:blue")),
        ],
        p("fig7_disturbance_estimate.png"),
        "Fig. 7: disturbance (50) and FTDO estimate",
    )
    figures.position_error(
        traces,
        [
            ("traditional", dict(color="tab:green")),
            ("nonsingular_s10", dict(color="tab:red", alpha=0.7)),
            ("nonsingular_s1", dict(color="tab:blue")),
        ],
        p("fig8_position_error.png"),
        "Fig. 8: tracking errors, nonsingular vs traditional (h = 1 ms)",
    )
    figures.disturbance(
        traces,
        [
            ("nonsingular_s1_noise", "noise std 1e-3", dict(color="tab:orange", alpha=0.8)),
            ("nonsingular_s1", "no noise", dict(color="tab:blue")),
        ],
        p("fig9_ftdo_noise.png"),
        "Fig. 9: FTDO with and without measurement noise (nonsingular, s = 1)",
    )
    for noise, name in (("", "discretization.png"), ("_noise", "discretization_noise.png")):
        keys = {
            h: {
                d: (f"nonsingular_s1{noise}" if (h, d) == ("1", "implicit") else f"disc_{d}_h{h}ms{noise}")
                for d in ("implicit", "explicit")
            }
            for h in ("1", "10")
        }
        what = "no noise" if not noise else f"noise std {runs.NOISE_STD:g} on every measured component"
        figures.discretization(traces, keys, p(name), f"Observer + filter discretization, nonsingular s = 1, {what}")
    sweep = sweep_rows(traces)  # needs every sweep run: drawn last
    figures.singularity(
        sweep, p("singularity.png"), f"Peak |τ| against h (runs of {sweep_t:g} s, implicit discretization)"
    )


def run(argv=None) -> int:
    """Standalone entry (the CLI normally dispatches to add_arguments/main)."""
    parser = argparse.ArgumentParser(prog="shipbs paper", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return main(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(run())
