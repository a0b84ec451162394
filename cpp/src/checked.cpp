#include "shipbs/checked.hpp"

#include <string>
#include <utility>

#include "shipbs/nonsingular_backstepping.hpp"
#include "shipbs/singular_backstepping.hpp"
#include "shipbs/traditional_backstepping.hpp"

namespace shipbs {

// Each factory runs the check its constructor runs, so the constructor cannot throw.
template <class T, class... Args>
static Checked<T> checked(const ParameterCheck& c, Args&&... args) {
    if (!c.ok()) return c;
    return Checked<T>(std::in_place, std::forward<Args>(args)...);
}

Checked<VesselModel> try_make_vessel_model(const VesselParams& params) {
    return checked<VesselModel>(check(params), params);
}

Checked<FiniteTimeDisturbanceObserver> try_make_observer(const VesselModel& model,
                                                         const DisturbanceObserverParams& params) {
    return checked<FiniteTimeDisturbanceObserver>(check(params), model, params);
}

Checked<LevantDifferentiator> try_make_filter(const LevantDifferentiatorParams& params) {
    return checked<LevantDifferentiator>(check(params), params);
}

Checked<FilterErrorCompensator> try_make_compensator(const VesselModel& model, const FilterCompensatorParams& params) {
    return checked<FilterErrorCompensator>(check(params), model, params);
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
    return checked<ClosedLoopSimulator>(check(config, controller), controller, plant, reference, disturbance, config);
}

}  // namespace shipbs
