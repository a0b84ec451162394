// Nonsingular finite-time backstepping, (26), (38), (48) corrected (SPEC §7):
//   omega1 = z1 - xi1,  alpha = R'(-k1 z1 + eta_d' - s1 sig^g(omega1)),
//   (beta, beta') = command filter (S-2) fed with alpha,  z2 = nu - beta,  omega2 = z2 - xi2,
//   tau = (C+D)nu + M beta' - R' z1 - k2 z2 - d_hat - s2 sig^g(omega2)       (S-5)
// with the compensator (S-3), (S-4). The paper-literal variant uses -R' omega1.
#pragma once

#include "shipbs/control/controller.hpp"
#include "shipbs/control/filter_compensator.hpp"
#include "shipbs/control/levant_differentiator.hpp"
#include "shipbs/control/noise_level.hpp"
#include "shipbs/detail/fixed_power.hpp"

namespace shipbs {

class NonsingularFiniteTimeBackstepping final : public Controller {
public:
    explicit NonsingularFiniteTimeBackstepping(const VesselModel& model, const ControllerParams& params = {},
                                               bool paper_literal = false);
    ControllerKind kind() const noexcept override {
        return paper_literal_ ? ControllerKind::NonsingularPaperLiteral : ControllerKind::Nonsingular;
    }
    // The law's state: one value, replaced by the candidate of a sample only when the
    // whole sample succeeded (Controller::step).
    struct State {
        LevantDifferentiator::State filter{};
        FilterErrorCompensator::State compensator{};
        // Compensator inputs of the last committed sample: they drive (S-3), (S-4) over the next period.
        Mat3 R{Mat3::Identity()};
        Vec3 filter_error{Vec3::Zero()};
        NoiseLevelEstimator noise{};  // for the adaptive linear zone of sig^gamma(omega1)
        // Saturation-aware (SPEC §12): the limited filter output and the law's demand; the
        // deficit tau - tau_demand drives (S-4') over the next period.
        Vec3 beta_limited{Vec3::Zero()};
        Vec3 tau_demand{Vec3::Zero()};
    };
    const State& law_state() const noexcept { return law_states_[law_current_]; }

protected:
    Status compute(const ControlInput& in, double h, const Vec3& d, const Vec3& coriolis_damping, bool first,
                   ControllerOutput& out) noexcept override;
    void commit() noexcept override;
    void reset_law() noexcept override;

private:
    bool paper_literal_;
    LevantDifferentiator filter_;  // kernels: their states live in law_states_
    FilterErrorCompensator compensator_;
    bool adaptive_zone_ = params_.adaptive_zone.gain.maxCoeff() > 0.0 ||
                          params_.adaptive_zone.filter_gain.maxCoeff() > 0.0;
    FixedPower power_{params_.gamma};  // sig^gamma (params_ is checked by then)
    // The law's state and the candidate of the sample being computed; commit() makes the
    // candidate current by flipping the index, not by a copy.
    State law_states_[2];
    int law_current_ = 0;
};

}  // namespace shipbs
