"""RunSpec: one closed-loop run as data, what every entry point compiles to.

``shipbs.simulate``, ``simulate_many``, the sweeps (a row's fields) and mission files each build
a RunSpec and hand it to the one runner (``shipbs.simulation``), rather than passing keyword
lists of their own. Its fields are simulate()'s arguments, with simulate()'s defaults (a test
checks they agree); ``RunSpec.of`` checks the names and the combinations of fields that make no
sense together once, naming both fields. Values are checked by the C++ ``check()`` when the
run is compiled (``shipbs.simulation.prepare``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Union

from . import _core
from .scenario import Scenario


@dataclass(frozen=True, eq=False)
class RunSpec:
    """One run: a scenario, a controller (a name, or a Controller of its own) and the options of
    shipbs.simulate (None / the default: the scenario's or the C++ default)."""

    scenario: Scenario = dataclasses.field(default_factory=Scenario)
    controller: Union[str, _core.Controller] = "nonsingular"
    dt: Optional[float] = None
    substeps: Optional[int] = None
    integrator: Optional[str] = None
    discretization: Union[str, Mapping[str, str]] = "implicit"
    noise_std: Any = None
    seed: Optional[int] = None
    decimation: Optional[int] = None
    duration: Optional[float] = None
    plant: Optional[_core.VesselModel] = None
    limits: Optional[Mapping[str, Any]] = None
    use_true_disturbance: bool = False
    wrap_heading: Optional[bool] = None
    stop_on_error: Optional[bool] = None
    fields: Optional[Sequence[str]] = None
    divergence_bound: Optional[float] = None
    config: Optional[_core.SimulationConfig] = None
    gains: Union[None, str, Any] = None
    sensor: Optional[Mapping[str, Any]] = None
    estimator: Union[str, Mapping[str, Any], None] = None
    noise_generator: Optional[str] = None
    saturation_aware: Union[None, bool, Mapping[str, Any]] = None
    actuators: Union[None, bool, _core.ActuatorSystemParams] = None
    environment: Optional[_core.Environment] = None

    @classmethod
    def of(
        cls,
        scenario: Optional[Scenario] = None,
        controller: Union[str, _core.Controller] = "nonsingular",
        **options: Any,
    ) -> "RunSpec":
        """A checked RunSpec from simulate()'s arguments: TypeError naming an unknown option or a
        wrong type, ValueError naming both fields of a combination that makes no sense."""
        unknown = sorted(set(options) - set(OPTIONS))
        if unknown:
            raise TypeError(f"unknown run option(s) {', '.join(unknown)}; known: {', '.join(OPTIONS)}")
        spec = cls(scenario=scenario if scenario is not None else Scenario(), controller=controller, **options)
        spec.check()
        return spec

    def replace(self, **changes: Any) -> "RunSpec":
        """A copy with fields changed, checked again."""
        spec = dataclasses.replace(self, **changes)
        spec.check()
        return spec

    def options(self) -> dict[str, Any]:
        """The options that differ from simulate()'s defaults (what a caller would have passed)."""
        return {k: getattr(self, k) for k, default in OPTIONS.items() if getattr(self, k) is not default}

    @property
    def has_sensor(self) -> bool:
        return self.sensor is not None or self.estimator is not None

    def check(self) -> None:
        """The types of the scenario, controller and objects, and the combinations of fields."""
        if not isinstance(self.scenario, Scenario):
            raise TypeError(f"scenario must be a shipbs.Scenario, got {type(self.scenario).__name__}")
        for name, kind, what in (
            ("config", _core.SimulationConfig, "shipbs.SimulationConfig"),
            ("plant", _core.VesselModel, "VesselModel"),
            ("environment", _core.Environment, "shipbs.Environment"),
        ):
            value = getattr(self, name)
            if value is not None and not isinstance(value, kind):
                raise TypeError(f"{name} must be a {what}, got {type(value).__name__}")
        act = self.actuators
        if act is not None and not isinstance(act, (bool, _core.ActuatorSystemParams)):
            raise TypeError(f"actuators must be a bool or a shipbs.ActuatorSystemParams, got {type(act).__name__}")
        if self.has_sensor and (self.noise_std is not None or self.wrap_heading):
            raise ValueError(
                "noise_std and wrap_heading configure the full-state measurement; with a sensor, "
                "give its noise_std and wrap_heading in sensor=..."
            )
        if isinstance(self.controller, _core.Controller):
            built_here = {
                "discretization": self.discretization != "implicit",
                "limits": self.limits is not None,
                "use_true_disturbance": bool(self.use_true_disturbance),
                "gains": self.gains is not None,
                "saturation_aware": self.saturation_aware is not None,
            }
            if any(built_here.values()):
                raise ValueError(
                    "discretization, limits, use_true_disturbance, gains and saturation_aware configure a "
                    "controller built by simulate; pass them to make_controller when giving a Controller"
                )
        elif not isinstance(self.controller, str):
            raise TypeError(f"controller must be a str, got {type(self.controller).__name__}")
        if self.has_sensor and self.noise_generator is not None:
            raise ValueError(
                "noise_generator picks the generator of the full-state measurement noise, which a run with "
                "sensor=... / estimator=... does not have (the sensor draws its own, docs/sensing.md): leave "
                "noise_generator unset with a sensor"
            )


# simulate()'s options and their defaults: the one list (simulate's signature is checked against it).
OPTIONS: dict[str, Any] = {
    f.name: (f.default if f.default is not dataclasses.MISSING else None)
    for f in dataclasses.fields(RunSpec)
    if f.name not in ("scenario", "controller")
}
