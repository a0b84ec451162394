"""The bound OceanCurrent and integrate(current=...): the pieces the ROS plant node steps its
vessel with (shipbs/ros/vessel.py), against the closed-loop simulator and the closed form."""

import math

import numpy as np
import pytest
import shipbs
from shipbs import _core


def test_body_velocity_is_the_rotated_current():
    # nu_c = R(psi)' [V cos beta, V sin beta, 0] (SPEC §13), written out here
    V, beta, psi = 0.07, 2.0, 0.4
    c = _core.OceanCurrent(speed=V, direction=beta)
    assert c.active and not _core.OceanCurrent().active
    north, east = V * math.cos(beta), V * math.sin(beta)
    expected = [math.cos(psi) * north + math.sin(psi) * east, -math.sin(psi) * north + math.cos(psi) * east, 0.0]
    np.testing.assert_allclose(c.body_velocity(3.0, psi), expected, rtol=0, atol=1e-15)


def test_integrate_with_the_current_is_the_simulators_plant():
    env = shipbs.Environment(current_speed=0.05, current_direction=2.0)
    sc = shipbs.paper_scenario()
    r = shipbs.simulate(sc, duration=1.0, environment=env, dt=0.01, substeps=2)
    current = _core.OceanCurrent(env.current)
    disturbance = _core.PaperDisturbance()
    eta, nu = np.array(sc.eta0, dtype=float), np.array(sc.nu0, dtype=float)
    for k in range(len(r.t)):
        assert eta.tobytes() == r.eta[k].tobytes() and nu.tobytes() == r.nu[k].tobytes(), k
        eta, nu = _core.integrate(sc.vessel, disturbance, r.t[k], eta, nu, r.tau_applied[k], 0.01, 2, current=current)
    calm = _core.integrate(sc.vessel, disturbance, 0.0, sc.eta0, sc.nu0, r.tau_applied[0], 0.01, 2)
    assert not np.array_equal(calm[0], r.eta[1])  # the current moved the plant


def test_a_current_of_the_wrong_type_is_a_type_error():
    with pytest.raises(TypeError, match="current must be a shipbs._core.OceanCurrent or None, got int"):
        _core.integrate(
            shipbs.cybership2(), _core.ConstantDisturbance(0.0), 0.0, [0, 0, 0], [0, 0, 0], [0, 0, 0], 0.01, current=3
        )
    with pytest.raises(ValueError, match="speed"):
        _core.OceanCurrent(speed=-1.0)
