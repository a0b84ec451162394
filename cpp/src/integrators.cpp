#include "shipbs/integrators.hpp"

#include <cmath>

namespace shipbs {

static VesselState derivative(const VesselModel& model, const Vec3& d, const VesselState& x,
                              const Vec3& tau) noexcept {
    const StateDerivative dx = model.dynamics(x.eta, x.nu, tau, d);  // (1)
    return {dx.eta_dot, dx.nu_dot};
}

static VesselState axpy(const VesselState& x, double a, const VesselState& k) noexcept {
    return {x.eta + a * k.eta, x.nu + a * k.nu};
}

VesselState euler_step(const VesselModel& model, const Disturbance& disturbance, double t,
                       const VesselState& x, const Vec3& tau, double h) noexcept {
    return axpy(x, h, derivative(model, disturbance.at(t), x, tau));
}

VesselState rk4_step(const VesselModel& model, const Disturbance& disturbance, double t,
                     const VesselState& x, const Vec3& tau, double h) noexcept {
    // Stages 2 and 3 share the time t + h/2: evaluate d there once.
    const Vec3 d_mid = disturbance.at(t + 0.5 * h);
    const VesselState k1 = derivative(model, disturbance.at(t), x, tau);
    const VesselState k2 = derivative(model, d_mid, axpy(x, 0.5 * h, k1), tau);
    const VesselState k3 = derivative(model, d_mid, axpy(x, 0.5 * h, k2), tau);
    const VesselState k4 = derivative(model, disturbance.at(t + h), axpy(x, h, k3), tau);
    return {x.eta + (h / 6.0) * (k1.eta + 2.0 * k2.eta + 2.0 * k3.eta + k4.eta),
            x.nu + (h / 6.0) * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu)};
}

Status integrate(Integrator method, const VesselModel& model, const Disturbance& disturbance, double t,
                 VesselState& x, const Vec3& tau, double h, int substeps) noexcept {
    if (substeps < 1) return Status::InvalidArgument;
    if (!(std::isfinite(h) && h > 0.0)) return Status::InvalidTimeStep;
    if (!std::isfinite(t) || !x.eta.allFinite() || !x.nu.allFinite() || !tau.allFinite())
        return Status::NonFiniteInput;
    const double hs = h / substeps;
    VesselState y = x;
    for (int i = 0; i < substeps; ++i) {
        const double ti = t + i * hs;
        y = method == Integrator::RK4 ? rk4_step(model, disturbance, ti, y, tau, hs)
                                      : euler_step(model, disturbance, ti, y, tau, hs);
    }
    if (!y.eta.allFinite() || !y.nu.allFinite()) return Status::NonFiniteOutput;
    x = y;
    return Status::Ok;
}

}  // namespace shipbs
