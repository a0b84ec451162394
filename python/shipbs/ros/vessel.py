"""The simulated vessel of the plant node: the plant (1), the sea (a disturbance, an ocean
current, wave motion) and the sensor, stepped as the closed-loop simulator steps them
(cpp/src/sim/simulator.cpp): at control sample k the sensor samples the true state at
t = k dt, with the wave motion on the pose and (``velocity_through_water``) the velocity
through the water; then the plant is integrated over [t, t + dt] with the wrench held and
the current in it. The current and the waves are the bound C++ OceanCurrent and WaveMotion,
the integration the bound C++ integrate: no physics is written again here."""

from __future__ import annotations

import copy
from typing import Any, Optional

import numpy as np

from .. import _core


class SimulatedVessel:
    def __init__(
        self,
        model: _core.VesselModel,
        disturbance: _core.Disturbance,
        sensing: _core.SensingConfig,
        dt: float,
        eta0: Any,
        nu0: Any = (0.0, 0.0, 0.0),
        substeps: int = 1,
        environment: Optional[_core.Environment] = None,
        seed: Optional[int] = None,
    ) -> None:
        """``environment`` is the run's sea (default: calm water); ``seed`` the run's seed
        (default: SimulationConfig's), from which a sensor or wave seed left at DERIVED_SEED is
        derived as the simulator derives it (core/seeds.hpp)."""
        self.model, self.disturbance, self.dt, self.substeps = model, disturbance, float(dt), int(substeps)
        env = environment if environment is not None else _core.Environment()
        self.environment = env
        run_seed = _core.SimulationConfig().seed if seed is None else int(seed)
        sensing = copy.copy(sensing)  # the caller's config is not changed
        sensing.sensor.seed = _core.resolve_seed(sensing.sensor.seed, run_seed, "sensor_noise")
        self.sensor = _core.Sensor(sensing, self.dt)
        waves = env.wave.replace(seed=_core.resolve_seed(env.wave.seed, run_seed, "waves"))
        self.current = _core.OceanCurrent(env.current)
        self.waves = _core.WaveMotion(self.dt, waves)
        self.waves.reset()  # the simulator's reset(): the state drawn from the stationary law (S-12)
        self.through_water = bool(env.velocity_through_water)
        self.eta, self.nu = np.array(eta0, dtype=float), np.array(nu0, dtype=float)
        self.k = 0
        self._wave = self._next_wave()

    @property
    def t(self) -> float:
        return self.k * self.dt

    def _next_wave(self) -> Optional[np.ndarray]:
        # one wave sample per control sample, drawn whether the sensor samples or not (as measure())
        return self.waves.sample(1)[0] if self.waves.active else None

    def measured_state(self) -> tuple[np.ndarray, np.ndarray]:
        """What the sensor sees now: the pose with the wave motion, the velocity over ground or
        through the water (SPEC §13)."""
        eta = self.eta + self._wave if self._wave is not None else self.eta
        nu = self.nu - np.asarray(self.current.body_velocity(self.t, self.eta[2])) if self.through_water else self.nu
        return eta, nu

    def sample(self) -> tuple[Optional[np.ndarray], Optional[np.ndarray], int]:
        """The sensor's samples at the current time: (eta or None, nu or None, status)."""
        eta, nu = self.measured_state()
        return self.sensor.sample(self.k, eta, nu)

    def advance(self, tau: Any) -> None:
        """The plant over one dt with tau held (RK4, d at the stage times, the current in the
        plant); ValueError if it failed."""
        self.eta, self.nu = _core.integrate(
            self.model, self.disturbance, self.t, self.eta, self.nu, tau, self.dt, self.substeps, current=self.current
        )
        self.k += 1
        self._wave = self._next_wave()

    def disturbance_now(self) -> np.ndarray:
        return np.asarray(self.disturbance.at(self.t))
