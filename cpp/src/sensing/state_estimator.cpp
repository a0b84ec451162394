#include "shipbs/sensing/state_estimator.hpp"

#include <cmath>

namespace shipbs {

const char* to_string(EstimatorKind kind) noexcept {
    switch (kind) {
#define SHIPBS_ESTIMATOR_NAME(Kind, code, name, Params, member, Class) \
    case EstimatorKind::Kind: return name;
        SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_NAME)
#undef SHIPBS_ESTIMATOR_NAME
    }
    return "unknown";
}

void StateEstimator::reset() noexcept {
    last_ = EstimatorOutput{};
    pending_dt_ = since_correction_ = 0.0;
    initialized_ = false;
    first_ = true;
}

Status StateEstimator::step(const Measurement& m, const Vec3& tau_held, double h, EstimatorOutput& out) noexcept {
    const bool h_ok = first_ || (std::isfinite(h) && h > 0.0);
    const bool finite = (!m.has_pose || m.eta.allFinite()) && (!m.has_velocity || m.nu.allFinite()) &&
                        tau_held.allFinite();
    if (!h_ok || !finite) {
        if (h_ok && !first_) pending_dt_ += h;
        out = last_;
        out.corrected = false;
        out.status = h_ok ? Status::NonFiniteInput : Status::InvalidTimeStep;
        return out.status;
    }
    const double h_eff = first_ ? 0.0 : h + pending_dt_;
    first_ = false;
    pending_dt_ = 0.0;
    if (!initialized_) {
        if (!m.has_pose) {  // nothing to start from: wait for the first pose
            out = last_;
            out.status = Status::EstimatorNoPose;
            return out.status;
        }
        initialize(m);
        initialized_ = true;
        since_correction_ = 0.0;
        write(last_);
        last_.corrected = true;
        last_.status = Status::Ok;
        out = last_;
        return out.status;
    }
    const bool corrects = m.has_pose || m.has_velocity;
    const double since = since_correction_ + h_eff;
    const Status su = update(m, tau_held, h_eff, since);
    if (su == Status::EstimatorNonFinite) {
        pending_dt_ = h_eff;  // the next sample predicts over this one too
        out = last_;
        out.corrected = false;
        out.status = Status::EstimatorNonFinite;
        return out.status;
    }
    since_correction_ = corrects ? 0.0 : since;
    write(last_);
    last_.corrected = corrects;
    last_.status = su;
    out = last_;
    return out.status;
}

}  // namespace shipbs
