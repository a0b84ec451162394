"""The simulated vessel of the plant node: a thin wrapper over the C++ SimulatedPlant
(cpp/include/shipbs/sim/simulated_plant.hpp), the plant the closed-loop simulator sails. It
holds the plant (1), the disturbance plus the environment's wave drift, the ocean current,
the wave motion on the measured pose, the velocity through the water and the sensor: at
control sample k the sensor samples the true state at t = k dt, then the plant is integrated
over [t, t + dt] with the wrench held. No physics is written here."""

from __future__ import annotations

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
        (default: SimulationConfig's), from which a sensor, wave or wave-drift seed left at
        DERIVED_SEED is derived as the simulator derives it (core/seeds.hpp)."""
        self.model, self.disturbance, self.dt, self.substeps = model, disturbance, float(dt), int(substeps)
        self.environment = environment if environment is not None else _core.Environment()
        changes: dict[str, Any] = {"dt": self.dt, "substeps": self.substeps, "environment": self.environment}
        if seed is not None:
            changes["seed"] = int(seed)
        self.plant = _core.SimulatedPlant(model, disturbance, sensing=sensing, **changes)
        self.plant.reset(eta0, nu0)
        self._sample: Optional[tuple[Optional[np.ndarray], Optional[np.ndarray], int]] = None

    @property
    def t(self) -> float:
        return self.plant.t

    @property
    def eta(self) -> np.ndarray:
        return self.plant.eta

    @property
    def nu(self) -> np.ndarray:
        return self.plant.nu

    def sample(self) -> tuple[Optional[np.ndarray], Optional[np.ndarray], int]:
        """The sensor's samples at the current time: (eta or None, nu or None, status). The
        plant measures once per sample; asked again, the same samples."""
        if self._sample is None:
            self._sample = self.plant.measure()
        return self._sample

    def advance(self, tau: Any) -> None:
        """The plant over one dt with tau held; ValueError if it failed (the state and the time
        are then unchanged)."""
        self.sample()  # a sample not asked for is still taken: the streams stay the simulator's
        status = self.plant.advance(tau)
        if status < 0:
            raise ValueError(f"the plant's integration rejected the sample: {_core.status_message(status)}")
        self._sample = None

    def disturbance_now(self) -> np.ndarray:
        """What the plant feels now: the disturbance plus the wave drift."""
        return np.asarray(self.plant.disturbance_at(self.t))
