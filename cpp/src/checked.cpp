#include "shipbs/checked.hpp"

#include <string>

#include "shipbs/nonsingular_backstepping.hpp"
#include "shipbs/singular_backstepping.hpp"
#include "shipbs/traditional_backstepping.hpp"

namespace shipbs {

// Each factory runs the check its constructor runs, so the constructor cannot throw.

Checked<VesselModel> try_make_vessel_model(const VesselParams& params) {
    ParameterCheck c = check(params);
    if (!c.ok()) return c;
    return Checked<VesselModel>(std::in_place, params);
}

Checked<FiniteTimeDisturbanceObserver> try_make_observer(const VesselModel& model,
                                                        const DisturbanceObserverParams& params) {
    ParameterCheck c = check(params);
    if (!c.ok()) return c;
    return Checked<FiniteTimeDisturbanceObserver>(std::in_place, model, params);
}

Checked<LevantDifferentiator> try_make_filter(const LevantDifferentiatorParams& params) {
    ParameterCheck c = check(params);
    if (!c.ok()) return c;
    return Checked<LevantDifferentiator>(std::in_place, params);
}

Checked<FilterErrorCompensator> try_make_compensator(const VesselModel& model,
                                                     const FilterCompensatorParams& params) {
    ParameterCheck c = check(params);
    if (!c.ok()) return c;
    return Checked<FilterErrorCompensator>(std::in_place, model, params);
}

Checked<std::unique_ptr<Controller>> try_make_controller(ControllerKind kind, const VesselModel& model,
                                                         const ControllerParams& params) {
    ParameterCheck c = check(params);
    if (!c.ok()) return c;
    switch (kind) {
        case ControllerKind::Traditional:
            return Checked<std::unique_ptr<Controller>>(std::in_place,
                                                        std::make_unique<TraditionalBackstepping>(model, params));
        case ControllerKind::Singular:
            return Checked<std::unique_ptr<Controller>>(
                std::in_place, std::make_unique<SingularFiniteTimeBackstepping>(model, params));
        case ControllerKind::Nonsingular:
        case ControllerKind::NonsingularPaperLiteral:
            return Checked<std::unique_ptr<Controller>>(
                std::in_place, std::make_unique<NonsingularFiniteTimeBackstepping>(
                                   model, params, kind == ControllerKind::NonsingularPaperLiteral));
    }
    c.parameter = "kind";
    c.message = "unknown controller kind " + std::to_string(static_cast<int>(kind));
    return c;
}

Checked<ClosedLoopSimulator> try_make_simulator(Controller& controller, const VesselModel& plant,
                                                const Reference& reference, const Disturbance& disturbance,
                                                const SimulationConfig& config) {
    ParameterCheck c = check(config, controller);
    if (!c.ok()) return c;
    return Checked<ClosedLoopSimulator>(std::in_place, controller, plant, reference, disturbance, config);
}

}  // namespace shipbs
