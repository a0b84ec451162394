// An irrotational ocean current in the plant (SPEC §13, Fossen 2021 §10.3): earth-frame
// velocity V_c [cos beta_c, sin beta_c], slowly varying as
//   V_c(t) = speed + speed_amplitude sin(2 pi t / period),
//   beta_c(t) = direction + direction_amplitude sin(2 pi t / period).
// The plant state stays (eta, nu) over ground; the hydrodynamics see the relative
// velocity nu_r = nu - nu_c with nu_c = R(psi)' [V_cx, V_cy, 0]:
//   M nu_r' + C(nu_r) nu_r + D(nu_r) nu_r = tau + d,   nu' = nu_r' + nu_c',
//   nu_c' = -S(r) nu_c + R(psi)' [V_cx', V_cy', 0],      eta' = R(psi) nu.
#pragma once

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"
#include "shipbs/model/vessel_model.hpp"

namespace shipbs {

struct OceanCurrentParams {
    double speed = 0.0;                // V_c [m/s] (0 and no amplitude: no current)
    double direction = 0.0;            // beta_c [rad], the direction the current flows to
    double speed_amplitude = 0.0;      // [m/s]
    double direction_amplitude = 0.0;  // [rad]
    double period = 600.0;             // [s] of the slow variation
};

ParameterCheck check(const OceanCurrentParams& p);

class OceanCurrent {
public:
    explicit OceanCurrent(const OceanCurrentParams& params = {});  // throws InvalidParameter
    bool active() const noexcept { return active_; }
    // Earth-frame velocity [V_cx, V_cy] and its time derivative.
    Eigen::Vector2d velocity(double t) const noexcept;
    Eigen::Vector2d acceleration(double t) const noexcept;
    // nu_c = R(psi)' [V_cx, V_cy, 0].
    Vec3 body_velocity(double t, double psi) const noexcept;
    // (eta', nu') of the plant with the current (the equations above).
    StateDerivative dynamics(const VesselModel& model, double t, const Vec3& eta, const Vec3& nu, const Vec3& tau,
                             const Vec3& d) const noexcept;
    // The same with cos and sin of eta[2] given (the integrators compute them once per step).
    StateDerivative dynamics(const VesselModel& model, double t, const Vec3& eta, const Vec3& nu, const Vec3& tau,
                             const Vec3& d, double cos_psi, double sin_psi) const noexcept;
    const OceanCurrentParams& params() const noexcept { return params_; }

private:
    // velocity(t) and acceleration(t) together, each sine and cosine computed once; a steady
    // current (no amplitude) from the constants below, without any.
    void kinematics(double t, Eigen::Vector2d& v, Eigen::Vector2d& a) const noexcept;

    OceanCurrentParams params_;
    bool active_;
    bool steady_;                                               // speed_amplitude = direction_amplitude = 0
    Eigen::Vector2d steady_velocity_{Eigen::Vector2d::Zero()};  // speed [cos direction, sin direction]
};

}  // namespace shipbs
