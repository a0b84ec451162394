#include "shipbs/integrators.hpp"

namespace shipbs {

static VesselState derivative(const VesselModel& model, const Vec3& d, const VesselState& x,
                              const Vec3& tau) noexcept {
    const StateDerivative dx = model.dynamics(x.eta, x.nu, tau, d);  // (1)
    return {dx.eta_dot, dx.nu_dot};
}

static VesselState axpy(const VesselState& x, double a, const VesselState& k) noexcept {
    return {x.eta + a * k.eta, x.nu + a * k.nu};
}

static VesselState euler(const VesselModel& model, const Disturbance& disturbance, double t, const VesselState& x,
                         const Vec3& tau, double h, Vec3& d0) noexcept {
    d0 = disturbance.at(t);
    return axpy(x, h, derivative(model, d0, x, tau));
}

static VesselState rk4(const VesselModel& model, const Disturbance& disturbance, double t, const VesselState& x,
                       const Vec3& tau, double h, Vec3& d0) noexcept {
    // Stages 2 and 3 share the time t + h/2; the disturbance gives all three times at once.
    Vec3 d_mid, d1;
    disturbance.at_rk4(t, h, d0, d_mid, d1);
    const VesselState k1 = derivative(model, d0, x, tau);
    const VesselState k2 = derivative(model, d_mid, axpy(x, 0.5 * h, k1), tau);
    const VesselState k3 = derivative(model, d_mid, axpy(x, 0.5 * h, k2), tau);
    const VesselState k4 = derivative(model, d1, axpy(x, h, k3), tau);
    return {x.eta + (h / 6.0) * (k1.eta + 2.0 * k2.eta + 2.0 * k3.eta + k4.eta),
            x.nu + (h / 6.0) * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu)};
}

VesselState euler_step(const VesselModel& model, const Disturbance& disturbance, double t,
                       const VesselState& x, const Vec3& tau, double h) noexcept {
    Vec3 d0;
    return euler(model, disturbance, t, x, tau, h, d0);
}

VesselState rk4_step(const VesselModel& model, const Disturbance& disturbance, double t,
                     const VesselState& x, const Vec3& tau, double h) noexcept {
    Vec3 d0;
    return rk4(model, disturbance, t, x, tau, h, d0);
}

VesselState integrate(Integrator method, const VesselModel& model, const Disturbance& disturbance,
                      double t, const VesselState& x, const Vec3& tau, double h, int substeps,
                      Vec3* d_at_t) noexcept {
    const double hs = h / substeps;
    VesselState y = x;
    for (int i = 0; i < substeps; ++i) {
        const double ti = t + i * hs;
        Vec3 d0;
        y = method == Integrator::RK4 ? rk4(model, disturbance, ti, y, tau, hs, d0)
                                      : euler(model, disturbance, ti, y, tau, hs, d0);
        if (i == 0 && d_at_t) *d_at_t = d0;
    }
    return y;
}

}  // namespace shipbs
