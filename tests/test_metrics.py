"""shipbs.metrics against values computed by hand on tiny signals, and its run scores (the
C++ RunMetrics) against the plain-NumPy oracle tests/metrics_numpy.py on real runs."""

import math
from types import SimpleNamespace

import metrics_numpy
import numpy as np
import pytest
import shipbs
from shipbs import metrics


def test_ssa_wraps_to_half_open_interval():
    got = metrics.ssa([0.0, math.pi, -math.pi, 3 * math.pi / 2, -3 * math.pi / 2, 2 * math.pi + 0.1])
    np.testing.assert_allclose(got, [0.0, -math.pi, -math.pi, -math.pi / 2, math.pi / 2, 0.1], atol=1e-12)


def test_tracking_error_wraps_only_heading():
    eta = np.array([[1.0, 2.0, math.pi - 0.1]])
    eta_d = np.array([[0.0, 0.0, -math.pi + 0.1]])
    # heading difference 2 pi - 0.2 wraps to -0.2; positions are not wrapped
    np.testing.assert_allclose(metrics.tracking_error(eta, eta_d), [[1.0, 2.0, -0.2]], atol=1e-12)


def test_position_and_heading_error():
    eta = np.array([[3.0, 4.0, 0.5], [0.0, 0.0, -0.25]])
    eta_d = np.zeros((2, 3))
    np.testing.assert_allclose(metrics.position_error(eta, eta_d), [5.0, 0.0])
    np.testing.assert_allclose(metrics.heading_error(eta, eta_d), [0.5, 0.25])


def test_rms_and_max_with_and_without_window():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    x = np.array([4.0, -3.0, 3.0, -1.0])
    assert metrics.rms(x) == pytest.approx(math.sqrt((16 + 9 + 9 + 1) / 4))
    assert metrics.rms(x, t, after=1.0) == pytest.approx(math.sqrt((9 + 9 + 1) / 3))
    assert metrics.max_abs(x) == 4.0
    assert metrics.max_abs(x, t, after=2.0) == 3.0
    assert math.isnan(metrics.rms(x, t, after=10.0))


def test_rms_per_column():
    x = np.array([[1.0, 0.0, 2.0], [1.0, 2.0, -2.0]])
    np.testing.assert_allclose(metrics.rms(x), [1.0, math.sqrt(2.0), 2.0])


def test_settling_time():
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    err = np.array([1.0, 0.001, 0.5, 0.001, 0.0001])
    assert metrics.settling_time(t, err, 1e-2) == 3.0  # 0.5 at t = 2 is the last excursion
    assert metrics.settling_time(t, err, 1e-3) == 4.0  # 0.001 is not < 0.001
    assert metrics.settling_time(t, err, 2.0) == 0.0  # always below
    assert metrics.settling_time(t, err, 1e-4) == math.inf  # last sample not below
    assert metrics.settling_time(t, np.array([1, 0, 0, math.nan, 0.0]), 0.5) == 4.0


def test_settling_time_rejects_bad_threshold():
    with pytest.raises(ValueError, match="threshold"):
        metrics.settling_time([0.0, 1.0], [0.0, 0.0], 0.0)


def test_high_frequency_rms_against_the_moving_average_gain():
    h = 1e-3
    t = np.arange(0.0, 100.0, h)
    slow = np.sin(2 * np.pi * 0.01 * t)  # a 100 s period, like the paper's reference
    alternating = (-1.0) ** np.arange(t.size)  # +-1 at every sample: chattering
    x = np.column_stack([slow, 5 * alternating, 3 * slow + 2 * alternating])
    got = metrics.high_frequency_rms(t, x, window=1.0)
    # A centred average over w = 1001 samples passes a sine of frequency f with gain
    # sin(pi f w h) / (w sin(pi f h)); the residual of an alternating sequence is A (1 - 1/w).
    w = 1001
    f = 0.01
    gain = np.sin(np.pi * f * w * h) / (w * np.sin(np.pi * f * h))
    np.testing.assert_allclose(got[0], (1 - gain) / np.sqrt(2), rtol=0.02)
    np.testing.assert_allclose(got[1], 5 * (1 - 1 / w), rtol=1e-9)
    np.testing.assert_allclose(got[2], np.hypot(3 * (1 - gain) / np.sqrt(2), 2 * (1 - 1 / w)), rtol=1e-6)
    # after: only t >= after counts; too short a log is NaN, not a number
    np.testing.assert_allclose(metrics.high_frequency_rms(t, x, 1.0, after=50.0)[1], 5 * (1 - 1 / w), rtol=1e-9)
    assert np.all(np.isnan(metrics.high_frequency_rms(t[:1500], x[:1500], 1.0)))


def test_total_variation_rate():
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    tau = np.array([[0.0, 1.0, 5.0], [2.0, 1.0, 5.0], [0.0, 1.0, 5.0], [2.0, 1.0, 5.0], [0.0, 1.0, 6.0]])
    # axis 1 alternates 0, 2: variation 8 over 2 s; axis 2 constant; axis 3 one step of 1
    np.testing.assert_allclose(metrics.total_variation_rate(t, tau), [4.0, 0.0, 0.5])


def test_control_energy_zero_order_hold():
    t = np.array([0.0, 1.0, 3.0])
    tau = np.array([[1.0, 2.0, 0.0], [0.0, 0.0, 3.0], [100.0, 100.0, 100.0]])
    # |tau0|^2 = 5 held for 1 s, |tau1|^2 = 9 held for 2 s; the last sample holds for no time
    assert metrics.control_energy(t, tau) == pytest.approx(5.0 * 1.0 + 9.0 * 2.0)


def test_peak_abs_per_axis():
    tau = np.array([[1.0, -7.0, 0.0], [-3.0, 2.0, 0.5]])
    np.testing.assert_allclose(metrics.peak_abs(tau), [3.0, 7.0, 0.5])


def test_status_counts_leaves_out_ok():
    assert metrics.status_counts([0, 1, 1, -2, 0, -3]) == {
        "saturated": 2,
        "non_finite_output": 1,
        "invalid_time_step": 1,
    }
    assert metrics.status_counts([0, 0]) == {}


def _synthetic_run():
    # 0 .. 40 s at 10 s spacing: error 1 m until 10 s, then 1e-4 m; heading error 0.02 rad then 0
    t = np.array([0.0, 10.0, 20.0, 30.0, 40.0])
    eta_d = np.zeros((5, 3))
    eta = np.zeros((5, 3))
    eta[:2, 0] = 1.0
    eta[2:, 1] = 1e-4
    eta[0, 2] = 0.02
    tau = np.zeros((5, 3))
    tau[:, 0] = [0.0, 10.0, 0.0, 0.0, 0.0]
    d = np.ones((5, 3))
    d_hat = np.ones((5, 3))
    d_hat[:, 2] = [0.0, 0.0, 0.5, 1.5, 1.0]
    status = np.array([0, 0, -2, 1, 0])
    return SimpleNamespace(t=t, eta=eta, eta_d=eta_d, tau=tau, d=d, d_hat=d_hat, status=status)


def test_summarize_on_a_synthetic_run():
    s = metrics.summarize(_synthetic_run(), after=20.0)
    assert s["rms_pos_m"] == pytest.approx(math.sqrt((1 + 1 + 3e-8) / 5))
    assert s["max_pos_m"] == 1.0
    assert s["rms_pos_after20s_m"] == pytest.approx(1e-4)
    assert s["max_pos_after20s_m"] == pytest.approx(1e-4)
    assert s["settle_pos_0.01_s"] == 20.0
    assert s["settle_pos_0.001_s"] == 20.0
    assert s["settle_psi_0.01_s"] == 10.0
    assert s["max_psi_rad"] == pytest.approx(0.02)
    assert s["peak_tau1"] == 10.0 and s["peak_tau2"] == 0.0
    assert s["tv_tau1_per_s"] == pytest.approx(20.0 / 40.0)
    assert s["energy_N2s"] == pytest.approx(100.0 * 10.0)
    assert s["rms_d_err1_after20s"] == 0.0
    assert s["rms_d_err3_after20s"] == pytest.approx(math.sqrt((0.25 + 0.25 + 0.0) / 3))
    assert s["n_non_finite_output"] == 1 and s["n_saturated"] == 1 and s["n_non_finite_input"] == 0


def test_ssa_is_the_core_ssa_bit_for_bit_at_the_edges():
    """One ssa: the NumPy one equals the C++ one everywhere, the -pi edge included (the
    largest double below -pi wraps to -pi, not to +pi outside [-pi, pi))."""
    import shipbs

    below = np.nextafter(-math.pi, -math.inf)
    assert metrics.ssa(below) == -math.pi
    rng = np.random.default_rng(3)
    edges = [k * math.pi for k in range(-7, 8)]
    edges += [np.nextafter(e, d) for e in edges for d in (-math.inf, math.inf)]
    values = np.concatenate([edges, rng.uniform(-1e3, 1e3, 2000), rng.normal(0, 1e-300, 10), [1e17, -1e17]])
    got = metrics.ssa(values)
    expected = np.array([shipbs._core.ssa(float(v)) for v in values])
    assert np.array_equal(got, expected)
    assert np.all((got >= -math.pi) & (got < math.pi))


def _same(got: dict, want: dict) -> None:
    assert list(got) == list(want)
    for k, w in want.items():
        if isinstance(w, float) and not math.isfinite(w):
            assert got[k] == w or (math.isnan(got[k]) and math.isnan(w)), k
        else:
            assert got[k] == pytest.approx(w, rel=1e-11, abs=1e-300), k


@pytest.mark.parametrize(
    "kw",
    [
        {},
        {"noise_std": 1e-3, "seed": 3},
        {"limits": {"magnitude": [5.0, 5.0, 2.0]}},
    ],
    ids=["clean", "noisy", "saturated"],
)
def test_run_scores_are_the_numpy_definitions(kw):
    r = shipbs.simulate(duration=25.0, decimation=7, **kw)
    _same(metrics.summarize(r), metrics_numpy.summarize(r))
    _same(
        metrics.summarize(r, after=3.0, thresholds=(0.3, 1e-2, 1e-5)),
        metrics_numpy.summarize(r, after=3.0, thresholds=(0.3, 1e-2, 1e-5)),
    )
    arrays = {k: getattr(r, k) for k in ("t", "eta", "eta_d", "tau", "d", "d_hat")}
    for after in (0.0, 20.0, 24.99):
        _same(metrics.headline(arrays, after), metrics_numpy.headline(arrays, after))


def test_scores_of_a_synthetic_run_match_the_oracle_and_refuse_bad_rows():
    run = _synthetic_run()
    _same(metrics.summarize(run, after=20.0), metrics_numpy.summarize(run, after=20.0))
    short = {k: getattr(run, k)[:1] for k in ("t", "eta", "eta_d", "tau", "d", "d_hat")}
    _same(metrics.headline(short, 20.0), metrics_numpy.headline(short, 20.0))  # no row after: NaN
    with pytest.raises(ValueError, match=r"eta_d must have shape \(5, 3\)"):
        shipbs._core.score_log(run.t, run.eta, run.eta_d[:4], run.tau, run.d, run.d_hat, run.status)
    with pytest.raises(ValueError, match=r"thresholds\[0\]"):
        metrics.summarize(run, thresholds=(0.0,))
