// Nonsingular finite-time backstepping, (26), (38), (48) corrected (SPEC §7):
//   omega1 = z1 - xi1,  alpha = R'(-k1 z1 + eta_d' - s1 sig^g(omega1)),
//   (beta, beta') = command filter (S-2) fed with alpha,  z2 = nu - beta,  omega2 = z2 - xi2,
//   tau = (C+D)nu + M beta' - R' z1 - k2 z2 - d_hat - s2 sig^g(omega2)       (S-5)
// with the compensator (S-3), (S-4). The paper-literal variant uses -R' omega1.
#pragma once

#include "shipbs/controller.hpp"
#include "shipbs/filter_compensator.hpp"
#include "shipbs/levant_differentiator.hpp"

namespace shipbs {

class NonsingularFiniteTimeBackstepping final : public Controller {
public:
    explicit NonsingularFiniteTimeBackstepping(const VesselModel& model,
                                               const ControllerParams& params = {},
                                               bool paper_literal = false);
    ControllerKind kind() const noexcept override {
        return paper_literal_ ? ControllerKind::NonsingularPaperLiteral : ControllerKind::Nonsingular;
    }
    const LevantDifferentiator& filter() const noexcept { return filter_; }
    const FilterErrorCompensator& compensator() const noexcept { return compensator_; }

protected:
    void compute(const ControlInput& in, double h, const Vec3& d, bool first,
                 ControllerOutput& out) noexcept override;
    void commit() noexcept override;
    void reset_law() noexcept override;

private:
    bool paper_literal_;
    LevantDifferentiator filter_, filter_staged_;  // staged: committed only if tau is finite
    FilterErrorCompensator compensator_;
    // Compensator inputs of the last committed sample (they drive (S-3), (S-4) over
    // the next period) and of the current one, applied by commit().
    Mat3 R_{Mat3::Identity()}, staged_R_{Mat3::Identity()};
    Vec3 filter_error_{Vec3::Zero()}, staged_filter_error_{Vec3::Zero()};
    // Saturation-aware mode: the limited filter output and the law's demand of the last
    // committed sample (the deficit tau - tau_demand drives (S-4) over the next period).
    Vec3 beta_limited_{Vec3::Zero()}, staged_beta_limited_{Vec3::Zero()};
    Vec3 tau_demand_{Vec3::Zero()}, staged_tau_demand_{Vec3::Zero()};
};

}  // namespace shipbs
