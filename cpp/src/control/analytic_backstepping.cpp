#include "control/analytic_backstepping.hpp"

#include <cmath>
#include <limits>

#include "shipbs/core/math.hpp"

namespace shipbs {

// Traditional backstepping (46) is (47) without its finite-time terms; `power` (sig^g)
// adds -s1 sig^g(z1) to alpha (15), its analytic derivative, and -s2 sig^g(z2) to tau (47).
void analytic_backstepping(const VesselModel& model, const ControllerParams& p, const FixedPower* power,
                           const ControlInput& in, const Vec3& d, const Vec3& coriolis_damping,
                           ControllerOutput& out) noexcept {
    const bool finite_time = power != nullptr;
    const ReferenceSample& ref = in.reference;
    const Mat3 R = rotation(in.eta[2]);
    const Mat3 Rt = R.transpose();
    out.z1 = pose_error(in.eta, ref.eta);
    const Vec3 z1_dot = R * in.nu - ref.eta_dot;
    Vec3 virtual_rate = -p.k1.cwiseProduct(out.z1) + ref.eta_dot;       // R alpha
    Vec3 virtual_rate_dot = -p.k1.cwiseProduct(z1_dot) + ref.eta_ddot;  // d/dt of it
    if (finite_time) {
        virtual_rate -= p.s1.cwiseProduct(power->sig(out.z1));
        for (int i = 0; i < 3; ++i) {
            // s1 gamma |z1|^(gamma-1) z1': unbounded at z1_i = 0 with z1_i' != 0 (reported as
            // NonFiniteOutput). At z1_i = z1_i' = 0 (a set-point reached at rest) it is 0 * inf:
            // the term is |z1|^(gamma-1) z1' = d/dt sig^gamma(z1) / gamma, and sig^gamma(z1_i)
            // stays 0 along such a trajectory, so its limit 0 is used.
            if (out.z1[i] == 0.0 && z1_dot[i] == 0.0) continue;
            const double magnitude = std::abs(out.z1[i]);  // |z1|^(gamma-1) = |z1|^gamma / |z1|
            const double slope = magnitude > 0.0 ? power->of_magnitude(magnitude) / magnitude
                                                 : std::numeric_limits<double>::infinity();
            virtual_rate_dot[i] -= p.s1[i] * p.gamma * slope * z1_dot[i];
        }
    }
    out.alpha = Rt * virtual_rate;
    out.beta_dot = -skew_yaw(in.nu[2]) * out.alpha + Rt * virtual_rate_dot;  // analytic alpha'
    out.beta = out.alpha;
    out.z2 = in.nu - out.alpha;
    out.omega1 = out.z1;
    out.omega2 = out.z2;
    out.xi1.setZero();
    out.xi2.setZero();
    out.tau_demand = coriolis_damping + model.M() * out.beta_dot - Rt * out.z1 - p.k2.cwiseProduct(out.z2) - d;
    if (finite_time) out.tau_demand -= p.s2.cwiseProduct(power->sig(out.z2));
}

}  // namespace shipbs
