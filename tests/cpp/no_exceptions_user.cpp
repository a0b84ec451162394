// Compiled with -fno-exceptions (tests/cpp/CMakeLists.txt): the public headers build
// without exceptions, and the try_make_* path constructs everything without a throw.
#include "no_exceptions_user.hpp"

#include <shipbs/shipbs.hpp>

namespace shipbs::test {

NoExceptionsRun run_without_exceptions(const ControllerParams& params, const SimulationConfig& config) {
    NoExceptionsRun r;
    Checked<VesselModel> model = try_make_vessel_model(cybership2());
    if (!model) {
        r.failed_parameter = model.check().parameter;
        return r;
    }
    Checked<std::unique_ptr<Controller>> controller = try_make_controller(ControllerKind::Nonsingular, *model, params);
    if (!controller) {
        r.failed_parameter = controller.check().parameter;
        return r;
    }
    const PaperReference reference;
    const PaperDisturbance disturbance;
    Checked<ClosedLoopSimulator> sim = try_make_simulator(**controller, *model, reference, disturbance, config);
    if (!sim) {
        r.failed_parameter = sim.check().parameter;
        return r;
    }
    sim->reset(VesselState{});
    ControllerOutput out;
    for (int k = 0; k < 100; ++k) r.last = sim->step(out);
    r.tau = out.tau;
    r.built = true;
    return r;
}

}  // namespace shipbs::test
