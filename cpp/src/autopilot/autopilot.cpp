#include "shipbs/autopilot/autopilot.hpp"

#include <limits>
#include <string>
#include <utility>

#include "core/parameter_checks.hpp"

namespace shipbs {

std::unique_ptr<StateEstimator> make_estimator(const EstimatorConfig& config, const VesselModel& model) {
    switch (config.kind) {
#define SHIPBS_ESTIMATOR_MAKE(Kind, code, name, Params, member, Class) \
    case EstimatorKind::Kind: return std::make_unique<Class>(model, config.member);
        SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_MAKE)
#undef SHIPBS_ESTIMATOR_MAKE
    }
    throw InvalidParameter("estimator", "unknown estimator kind " + std::to_string(static_cast<int>(config.kind)));
}

// The parameters of the chosen estimator: a switch over the registered ones, like
// make_estimator's.
static ParameterCheck check(const EstimatorConfig& e, const VesselModel& model) {
    switch (e.kind) {
#define SHIPBS_ESTIMATOR_CHECK(Kind, code, name, Params, member, Class) \
    case EstimatorKind::Kind: return check_estimator_params(e.member, model);
        SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_CHECK)
#undef SHIPBS_ESTIMATOR_CHECK
    }
    ParameterCheck unknown;
    unknown.parameter = "kind";
    unknown.message = "kind: unknown estimator kind " + std::to_string(static_cast<int>(e.kind));
    return unknown;
}

ParameterCheck check(const AutopilotConfig& c, const VesselModel& model) {
    ParameterCheck r;
    detail::require_positive(r, "dt", c.dt);
    if (r.ok() && (c.reference == nullptr) == (c.guidance == nullptr)) {
        r.parameter = c.reference ? "reference" : "guidance";
        r.message = c.reference ? "reference and guidance are both given: an autopilot tracks one of them"
                                : "guidance: an autopilot needs a reference or a guidance, got neither";
    }
    if (r.ok() && c.use_actuators) r = check(c.actuators);
    if (r.ok() && c.use_estimator) {
        const ParameterCheck e = check(c.estimator, model);
        if (!e.ok()) {
            r.parameter = "estimator." + e.parameter;
            r.message = "estimator." + e.message;
        }
    }
    return r;
}

// Validates before the members that need a valid config are built.
static const AutopilotConfig& checked(const AutopilotConfig& c, const VesselModel& model) {
    check(c, model).throw_if_invalid();
    return c;
}

Autopilot::Autopilot(const VesselModel& model, const AutopilotConfig& config)
    : Autopilot(make_controller(config.law, model, config.controller), nullptr, checked(config, model)) {}

Autopilot::Autopilot(Controller& law, const AutopilotConfig& config)
    : Autopilot(nullptr, &law, checked(config, law.model())) {}

Autopilot::Autopilot(std::unique_ptr<Controller> owned, Controller* law, const AutopilotConfig& config)
    : config_(config),
      owned_law_(std::move(owned)),
      law_(law ? *law : *owned_law_),
      estimator_(config.use_estimator ? make_estimator(config.estimator, law_.model()) : nullptr),
      actuators_(config.actuators) {}

void Autopilot::reset(const Vec3& eta0) noexcept {
    if (estimator_) estimator_->reset();
    law_.reset();
    actuators_.reset();
    if (config_.guidance) config_.guidance->reset(eta0);
    input_ = ControlInput{};
}

Status Autopilot::step(double t, const Measurement& m, AutopilotOutput& out, const Vec3& d_true) noexcept {
    const double h = config_.dt;
    // 1. What the law measures: the estimate, or the samples themselves.
    Status status = Status::Ok;
    if (estimator_) {
        status = estimator_->step(m, law_.last_delivered(), h, out.estimate);
        if (is_error(status)) {
            // No estimate: a non-finite input makes the law hold tau and add h to its next good
            // sample, exactly as for a dropped measurement.
            input_.eta.setConstant(std::numeric_limits<double>::quiet_NaN());
        } else {
            input_.eta = out.estimate.eta_hat;
            input_.nu = out.estimate.nu_hat;
        }
    } else {
        if (m.has_pose && m.has_velocity) {
            input_.eta = m.eta;
            input_.nu = m.nu;
        } else {  // a missing sample holds tau (the law's dropped-measurement rule)
            input_.eta.setConstant(std::numeric_limits<double>::quiet_NaN());
        }
        out.estimate.eta_hat = input_.eta;
        out.estimate.nu_hat = input_.nu;
        out.estimate.corrected = m.has_pose && m.has_velocity;
    }
    // 2. The reference: a trajectory at t, or guidance from the pose the law is given.
    if (config_.guidance)
        config_.guidance->update(t, input_.eta, input_.nu, input_.reference);
    else
        input_.reference = config_.reference->at(t);
    out.reference = input_.reference;
    // 3. The law, with its limits and command filter.
    input_.d_true = d_true;
    status = sample_status(status, law_.step(input_, h, out.control));
    // 4. Allocation onto the actuators, at the velocity the law was given; what they deliver is
    // fed back to the law (its FTDO and the saturation-aware deficit, SPEC §12).
    out.tau_delivered = out.control.tau;
    if (config_.use_actuators) {
        actuators_.step(out.control.tau, input_.nu, h, actuator_output_);
        out.command = actuator_output_.command;
        out.tau_delivered = actuator_output_.tau;
        law_.report_delivered(out.tau_delivered);
    }
    out.status = status;
    return status;
}

}  // namespace shipbs
