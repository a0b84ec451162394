"""simulate_many against simulate + the NumPy scores (tests/metrics_numpy.py) run alone, and the fast noise
generator against scipy's normal."""

import math

import metrics_numpy
import numpy as np
import pytest
import shipbs
from scipy import stats

SC = shipbs.paper_scenario()


def assert_same_metrics(got: dict, want: dict) -> None:
    """Same keys in the same order; values equal to round-off (NaN and inf exactly)."""
    assert list(got) == list(want)
    for k, w in want.items():
        g = got[k]
        if isinstance(w, float) and (math.isnan(w) or math.isinf(w)):
            assert g == w or (math.isnan(g) and math.isnan(w)), k
        else:
            assert g == pytest.approx(w, rel=1e-11, abs=1e-300), k


CASES = [
    ("clean", {}),
    ("noise standard", dict(noise_std=1e-3, seed=4)),
    ("noise ziggurat", dict(noise_std={"eta": [1e-3, 0.0, 1e-4], "nu": 1e-3}, seed=9, noise_generator="ziggurat")),
    ("decimated", dict(decimation=7, noise_std=1e-4)),
    ("traditional, 2 substeps", dict(controller="traditional", substeps=2)),
    ("saturated", dict(limits={"magnitude": [5.0, 5.0, 2.0]})),
    ("singular non-finite", dict(controller="singular")),
]


@pytest.mark.parametrize("threads", [1, 3])
def test_metrics_equal_summarize_of_each_run_alone(threads):
    runs = [
        (
            SC.replace(eta0=np.array([0.0, 0.6, math.pi / 4])) if name.startswith("singular") else SC,
            dict(duration=24.0, **kw),
        )
        for name, kw in CASES
    ]
    many = shipbs.simulate_many(runs, threads=threads)
    assert len(many) == len(CASES)
    for (name, _), (sc, kw), got in zip(CASES, runs, many):
        r = shipbs.simulate(sc, **kw)
        assert_same_metrics(got.metrics, metrics_numpy.summarize(r))
        assert dict(got.summary) == dict(r.summary), name
        assert got.trace is None
        assert got.last_t == r.t[-1]
    by_name = {name: m for (name, _), m in zip(CASES, many)}
    assert by_name["saturated"].metrics["n_saturated"] > 0
    assert by_name["singular non-finite"].metrics["n_non_finite_output"] > 0
    assert by_name["noise standard"].metrics["rms_pos_m"] != by_name["clean"].metrics["rms_pos_m"]


def test_other_after_and_thresholds_and_traces():
    kw = dict(duration=12.0, noise_std=1e-4, seed=2)
    [got] = shipbs.simulate_many([(SC, kw)], after=5.0, thresholds=(0.05, 1e-2, 1e-4), traces=True)
    r = shipbs.simulate(SC, **kw)
    assert_same_metrics(got.metrics, metrics_numpy.summarize(r, after=5.0, thresholds=(0.05, 1e-2, 1e-4)))
    for f in ("t", "eta", "tau", "d_hat", "status"):
        np.testing.assert_array_equal(getattr(got.trace, f), getattr(r, f))  # the run is bit-identical
    # a fields list limits the trace as in simulate
    [few] = shipbs.simulate_many([(SC, dict(kw, fields=["eta"]))], traces=True)
    assert few.trace.fields == ("t", "eta", "status")


def test_common_options_and_per_run_overrides():
    many = shipbs.simulate_many([SC, (SC, {"seed": 5})], duration=3.0, noise_std=1e-3, seed=1)
    a, b = (shipbs.simulate(SC, duration=3.0, noise_std=1e-3, seed=s) for s in (1, 5))
    assert many[0].metrics["rms_pos_m"] == pytest.approx(metrics_numpy.summarize(a)["rms_pos_m"], rel=1e-12)
    assert many[1].metrics["rms_pos_m"] == pytest.approx(metrics_numpy.summarize(b)["rms_pos_m"], rel=1e-12)


def test_a_diverging_run_stops_and_is_reported():
    [bad, good] = shipbs.simulate_many([(SC, {"dt": 0.1}), SC], duration=20.0)
    assert bad.summary["plant_diverged"] and bad.last_t < 10.0
    assert not good.summary["plant_diverged"]


def test_bad_input_names_the_run():
    with pytest.raises(ValueError, match=r"runs\[1\]: substeps must be >= 1"):
        shipbs.simulate_many([SC, (SC, {"substeps": 0})])
    with pytest.raises(ValueError, match=r"runs\[0\]: noise_generator must be 'standard' or 'ziggurat'"):
        shipbs.simulate_many([(SC, {"noise_generator": "fast"})])
    with pytest.raises(TypeError, match=r"runs\[0\]"):
        shipbs.simulate_many([(SC, ["not a dict"])])
    with pytest.raises(ValueError, match="threads must be an int >= 1"):
        shipbs.simulate_many([SC], threads=0)
    ctrl = shipbs.make_controller()
    with pytest.raises(ValueError, match="controller of an earlier run"):
        shipbs.simulate_many([SC, SC], controller=ctrl, duration=1.0)
    assert shipbs.simulate_many([]) == []


def test_ziggurat_draws_pass_ks_against_scipy_normal():
    x = shipbs._core.normal_draws(1_000_000, seed=3, generator="ziggurat")
    assert stats.kstest(x, "norm").pvalue > 1e-3
    # the tails as well: |x| > 3 has probability 2.7e-3
    tail = np.abs(x) > 3.0
    assert tail.mean() == pytest.approx(2 * stats.norm.sf(3.0), rel=0.05)
    assert stats.kstest(np.abs(x[tail]), stats.truncnorm(3.0, np.inf).cdf).pvalue > 1e-3
    # reproducible from the seed, another seed another stream
    np.testing.assert_array_equal(x[:100], shipbs._core.normal_draws(100, seed=3, generator="ziggurat"))
    assert not np.array_equal(x[:100], shipbs._core.normal_draws(100, seed=4, generator="ziggurat"))
    # a broken generator fails this test: the standard one passes, a uniform does not
    assert stats.kstest(shipbs._core.normal_draws(100_000, seed=3, generator="standard"), "norm").pvalue > 1e-3
    assert stats.kstest(np.random.default_rng(0).uniform(-2, 2, 100_000), "norm").pvalue < 1e-6


def test_ziggurat_is_the_default_and_standard_stays_bit_identical():
    """The default generator is the ziggurat; "standard" is the path earlier runs used:
    std::normal_distribution on mt19937_64, the draws the simulator makes in the order
    eta_i, nu_i per axis."""
    assert shipbs.simulate(SC, duration=0.002).config["noise_generator"] == "ziggurat"
    assert shipbs.SimulationConfig().noise_generator == "ziggurat"
    r = shipbs.simulate(SC, duration=0.002, noise_std=1.0, seed=7, noise_generator="standard")
    z = shipbs._core.normal_draws(6, seed=7, generator="standard")
    assert r.config["noise_generator"] == "standard"
    # the measurement of sample 0 is x0 + noise: the controller's z1 shows it
    eta_measured = SC.eta0 + z[[0, 2, 4]]
    np.testing.assert_allclose(r.z1[0][:2], (eta_measured - r.eta_d[0])[:2], rtol=1e-12)
    # and a run without the option draws the ziggurat's stream, in the same order
    r = shipbs.simulate(SC, duration=0.002, noise_std=1.0, seed=7)
    z = shipbs._core.normal_draws(6, seed=7, generator="ziggurat")
    np.testing.assert_allclose(r.z1[0][:2], (SC.eta0 + z[[0, 2, 4]] - r.eta_d[0])[:2], rtol=1e-12)


def test_traces_keep_exactly_the_fields_asked_for():
    [none] = shipbs.simulate_many([(SC, {"duration": 0.5, "fields": []})], traces=True)
    assert none.trace.fields == ("t", "status")
    assert none.trace.fields == shipbs.simulate(SC, duration=0.5, fields=[]).fields
