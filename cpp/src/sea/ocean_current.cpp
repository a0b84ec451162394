#include "shipbs/sea/ocean_current.hpp"

#include <cmath>
#include "core/parameter_checks.hpp"

#include "shipbs/core/math.hpp"

namespace shipbs {

ParameterCheck check(const OceanCurrentParams& p) {
    ParameterCheck c;
    detail::require_finite(c, "speed", p.speed);
    detail::require_finite(c, "direction", p.direction);
    detail::require_finite(c, "speed_amplitude", p.speed_amplitude);
    detail::require_finite(c, "direction_amplitude", p.direction_amplitude);
    detail::require_positive(c, "period", p.period);
    if (c.ok() && !(p.speed >= 0.0 && std::abs(p.speed_amplitude) <= p.speed)) {
        c.parameter = "speed";
        c.message = "speed must be >= |speed_amplitude| (a current speed never negative), got " +
                    detail::format_value(p.speed);
    }
    return c;
}

OceanCurrent::OceanCurrent(const OceanCurrentParams& params) : params_(params) {
    check(params).throw_if_invalid();
    active_ = params.speed != 0.0;
    steady_ = params.speed_amplitude == 0.0 && params.direction_amplitude == 0.0;
    steady_velocity_ = {params.speed * std::cos(params.direction), params.speed * std::sin(params.direction)};
}

void OceanCurrent::kinematics(double t, Eigen::Vector2d& v, Eigen::Vector2d& a) const noexcept {
    if (steady_) {  // the formulas below with both amplitudes 0
        v = steady_velocity_;
        a.setZero();
        return;
    }
    const double w = 2.0 * kPi / params_.period, phase = 2.0 * kPi * t / params_.period;
    const double sp = std::sin(phase), cp = std::cos(phase);
    const double V = params_.speed + params_.speed_amplitude * sp;
    const double b = params_.direction + params_.direction_amplitude * sp;
    const double cb = std::cos(b), sb = std::sin(b);
    const double Vd = params_.speed_amplitude * w * cp;
    const double bd = params_.direction_amplitude * w * cp;
    v = {V * cb, V * sb};
    a = {Vd * cb - V * bd * sb, Vd * sb + V * bd * cb};
}

Eigen::Vector2d OceanCurrent::velocity(double t) const noexcept {
    Eigen::Vector2d v, a;
    kinematics(t, v, a);
    return v;
}

Eigen::Vector2d OceanCurrent::acceleration(double t) const noexcept {
    Eigen::Vector2d v, a;
    kinematics(t, v, a);
    return a;
}

// R(psi)' [v, 0] from cos psi and sin psi.
static Vec3 to_body(const Eigen::Vector2d& v, double c, double s) noexcept {
    return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), 0.0};
}

Vec3 OceanCurrent::body_velocity(double t, double psi) const noexcept {
    return to_body(velocity(t), std::cos(psi), std::sin(psi));
}

StateDerivative OceanCurrent::dynamics(const VesselModel& model, double t, const Vec3& eta, const Vec3& nu,
                                       const Vec3& tau, const Vec3& d) const noexcept {
    return dynamics(model, t, eta, nu, tau, d, std::cos(eta[2]), std::sin(eta[2]));
}

StateDerivative OceanCurrent::dynamics(const VesselModel& model, double t, const Vec3&, const Vec3& nu, const Vec3& tau,
                                       const Vec3& d, double c, double s) const noexcept {
    const double r = nu[2];
    Eigen::Vector2d v, a;
    kinematics(t, v, a);
    const Vec3 nu_c = to_body(v, c, s);
    const Vec3 nu_r = nu - nu_c;
    // nu_c' = -S(r) nu_c + R' v_c' (SPEC §13: irrotational current).
    const Vec3 nu_c_dot(r * nu_c[1] + c * a.x() + s * a.y(), -r * nu_c[0] - s * a.x() + c * a.y(), 0.0);
    const Vec3 eta_dot(c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], nu[2]);
    return {eta_dot, model.M_inv() * (tau + d - model.coriolis_damping_force(nu_r)) + nu_c_dot};
}

}  // namespace shipbs
