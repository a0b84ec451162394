"""One specification of measurement noise (shipbs.sensing.MeasurementNoise): every spelling
simulate, the sweep fields, the robust preset, the mission file and a sensor use is read into
it, and the spellings of the same noise give the same run bit for bit."""

import numpy as np
import pytest
import shipbs
from shipbs.sensing import MeasurementNoise, robust_noise, sensing_config

SIGMA = {"position": 2e-3, "heading": 5e-4, "velocity": 1e-3, "yaw_rate": 3e-4}
ETA, NU = [2e-3, 2e-3, 5e-4], [1e-3, 1e-3, 3e-4]


def test_every_spelling_is_one_specification():
    forms = [
        SIGMA,
        {"eta": ETA, "nu": NU},
        MeasurementNoise(ETA, NU),
        MeasurementNoise.parse(SIGMA),
    ]
    for form in forms:
        n = MeasurementNoise.parse(form)
        np.testing.assert_array_equal(np.broadcast_to(n.eta, 3), ETA)
        np.testing.assert_array_equal(np.broadcast_to(n.nu, 3), NU)
        assert n.sigma() == SIGMA
        assert n.per_signal() == {"position": (2e-3, 2e-3), "heading": 5e-4, "velocity": (1e-3, 1e-3), "yaw_rate": 3e-4}
    assert MeasurementNoise.parse(1e-3).sigma() == dict.fromkeys(SIGMA, 1e-3)
    assert MeasurementNoise.parse(None).sigma() == dict.fromkeys(SIGMA, 0.0)
    assert MeasurementNoise.parse({"heading": 1e-3}).sigma() == {**dict.fromkeys(SIGMA, 0.0), "heading": 1e-3}


def test_the_spellings_of_one_noise_give_the_same_run_bit_for_bit():
    runs = [shipbs.simulate(duration=0.5, noise_std=form, seed=5) for form in (SIGMA, {"eta": ETA, "nu": NU})]
    runs.append(shipbs.simulate(duration=0.5, noise_std=MeasurementNoise(ETA, NU), seed=5))
    for r in runs[1:]:
        assert np.array_equal(r.eta, runs[0].eta) and np.array_equal(r.tau, runs[0].tau)
    # the robust preset sized from each spelling is the same
    assert shipbs.Gains.robust(SIGMA) == shipbs.Gains.robust({"eta": ETA, "nu": NU})


def test_a_sensor_is_read_into_the_same_specification():
    model = shipbs.cybership2()
    c = sensing_config({"pose": {"noise_std": ETA}}, "ekf", 1e-3, model)
    assert MeasurementNoise.of_sensor(c).sigma() == {**SIGMA, "velocity": 0.0, "yaw_rate": 0.0}  # no velocity log
    c = sensing_config({"pose": {"noise_std": ETA, "rate": 50}, "velocity": {"noise_std": NU}}, "ekf", 1e-3, model)
    sigma, period = robust_noise(c, 1e-3)
    assert sigma == SIGMA and period == pytest.approx(0.02)


def test_bad_spellings_are_refused_by_name():
    with pytest.raises(ValueError, match=r"noise_std has unknown or mixed key\(s\) \['eta', 'heading'\]"):
        MeasurementNoise.parse({"eta": 1e-3, "heading": 1e-3})
    with pytest.raises(ValueError, match="unknown or mixed"):
        shipbs.simulate(duration=0.01, noise_std={"psi": 1e-3})
    with pytest.raises(TypeError, match=r"noise_std\['heading'\] must be a number, got str"):
        MeasurementNoise.parse({"heading": "1e-3"})
    with pytest.raises(ValueError, match=r"noise_std\['yaw_rate'\] must be >= 0 and finite"):
        MeasurementNoise.parse({"yaw_rate": -1.0})
    with pytest.raises(ValueError, match=r"noise_eta_std\[0\]"):  # eta / nu values: the C++ check
        shipbs.simulate(duration=0.01, noise_std=MeasurementNoise(float("nan"), 0.0))
