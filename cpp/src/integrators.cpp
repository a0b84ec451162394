#include "shipbs/integrators.hpp"

#include <cmath>

#include "shipbs/math.hpp"

namespace shipbs {

// (1) with R(psi) given by c = cos(psi), s = sin(psi): VesselModel::dynamics term for term.
static VesselState derivative(const VesselModel& model, const Vec3& d, const VesselState& x, const Vec3& tau,
                              double c, double s) noexcept {
    const Vec3& nu = x.nu;
    return {Vec3(c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], nu[2]),
            model.M_inv() * (tau + d - model.coriolis_damping_force(nu))};
}

// cos and sin of psi + delta from those of psi, for the small heading increments of the RK4
// stages (|delta| = h |r| / 2 or h |r|): the angle-addition formulas in place of a sincos.
static void advance(double& c, double& s, double delta) noexcept {
    double sd, cd;
    small_sincos(delta, sd, cd);
    const double c_new = c * cd - s * sd;
    s = s * cd + c * sd;
    c = c_new;
}

static VesselState axpy(const VesselState& x, double a, const VesselState& k) noexcept {
    return {x.eta + a * k.eta, x.nu + a * k.nu};
}

static VesselState euler(const VesselModel& model, const Disturbance& disturbance, double t, const VesselState& x,
                         const Vec3& tau, double h, Vec3& d0) noexcept {
    d0 = disturbance.at(t);
    return axpy(x, h, derivative(model, d0, x, tau, std::cos(x.eta[2]), std::sin(x.eta[2])));
}

// Classical RK4, every stage on its own: d and R(psi) evaluated at each stage time.
static VesselState rk4(const VesselModel& model, const Disturbance& disturbance, double t, const VesselState& x,
                       const Vec3& tau, double h, Vec3& d0) noexcept {
    // Stages 2 and 3 share the time t + h/2: evaluate d there once.
    d0 = disturbance.at(t);
    const Vec3 d_mid = disturbance.at(t + 0.5 * h);
    const auto f = [&](const Vec3& d, const VesselState& y) {
        return derivative(model, d, y, tau, std::cos(y.eta[2]), std::sin(y.eta[2]));
    };
    const VesselState k1 = f(d0, x);
    const VesselState k2 = f(d_mid, axpy(x, 0.5 * h, k1));
    const VesselState k3 = f(d_mid, axpy(x, 0.5 * h, k2));
    const VesselState k4 = f(disturbance.at(t + h), axpy(x, h, k3));
    return {x.eta + (h / 6.0) * (k1.eta + 2.0 * k2.eta + 2.0 * k3.eta + k4.eta),
            x.nu + (h / 6.0) * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu)};
}

// The same RK4 with the stages sharing trigonometric work: the disturbance gives its three
// stage times at once (Disturbance::at_rk4), and R(psi) is one sincos per step, the later
// stages' headings (psi plus a small increment) by angle addition. Round-off-level
// differences from rk4(); about 8 % faster closed loop (docs/benchmarks.md).
static VesselState rk4_shared_trig(const VesselModel& model, const Disturbance& disturbance, double t,
                                   const VesselState& x, const Vec3& tau, double h, Vec3& d0) noexcept {
    Vec3 d_mid, d1;
    disturbance.at_rk4(t, h, d0, d_mid, d1);
    // One sincos of the heading per step: the later stages' headings are psi plus a small
    // increment (round-off-level difference from evaluating cos/sin at each stage).
    const double c = std::cos(x.eta[2]), s = std::sin(x.eta[2]);
    double c2 = c, s2 = s, c3 = c, s3 = s, c4 = c, s4 = s;
    const VesselState k1 = derivative(model, d0, x, tau, c, s);
    advance(c2, s2, 0.5 * h * k1.eta[2]);
    const VesselState k2 = derivative(model, d_mid, axpy(x, 0.5 * h, k1), tau, c2, s2);
    advance(c3, s3, 0.5 * h * k2.eta[2]);
    const VesselState k3 = derivative(model, d_mid, axpy(x, 0.5 * h, k2), tau, c3, s3);
    advance(c4, s4, h * k3.eta[2]);
    const VesselState k4 = derivative(model, d1, axpy(x, h, k3), tau, c4, s4);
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

Status integrate(Integrator method, const VesselModel& model, const Disturbance& disturbance, double t,
                 VesselState& x, const Vec3& tau, double h, int substeps, Vec3* d_at_t) noexcept {
    const bool valid_input = std::isfinite(t) && x.eta.allFinite() && x.nu.allFinite() && tau.allFinite();
    if (d_at_t && !(substeps >= 1 && std::isfinite(h) && h > 0.0 && valid_input))
        *d_at_t = disturbance.at(t);  // no stage ran: a logging caller still gets d(t)
    if (substeps < 1) return Status::InvalidArgument;
    if (!(std::isfinite(h) && h > 0.0)) return Status::InvalidTimeStep;
    if (!valid_input) return Status::NonFiniteInput;
    const double hs = h / substeps;
    VesselState y = x;
    for (int i = 0; i < substeps; ++i) {
        const double ti = t + i * hs;
        Vec3 d0;
        switch (method) {
            case Integrator::RK4: y = rk4(model, disturbance, ti, y, tau, hs, d0); break;
            case Integrator::Euler: y = euler(model, disturbance, ti, y, tau, hs, d0); break;
            case Integrator::RK4SharedTrig: y = rk4_shared_trig(model, disturbance, ti, y, tau, hs, d0); break;
        }
        if (i == 0 && d_at_t) *d_at_t = d0;
    }
    if (!y.eta.allFinite() || !y.nu.allFinite()) return Status::NonFiniteOutput;
    x = y;
    return Status::Ok;
}

}  // namespace shipbs
