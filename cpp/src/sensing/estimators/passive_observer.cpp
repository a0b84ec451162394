#include "shipbs/sensing/estimators/passive_observer.hpp"

#include <algorithm>
#include <cmath>

#include "core/parameter_checks.hpp"
#include "shipbs/core/math.hpp"

namespace shipbs {

PassiveObserverGains passive_observer_gains(const VesselModel& model, const Vec3& w) noexcept {
    const Mat3& M = model.M();
    const Mat3 D0 = model.D(Vec3::Zero());  // linear damping
    const double m_xy = 0.5 * (M(0, 0) + M(1, 1)), d_xy = 0.5 * (D0(0, 0) + D0(1, 1));
    const Vec3 m(m_xy, m_xy, M(2, 2)), d(d_xy, d_xy, D0(2, 2));
    PassiveObserverGains g;
    for (int i = 0; i < 3; ++i) {
        g.k2[i] = 3.0 * w[i] - d[i] / m[i];
        g.k4[i] = 3.0 * m[i] * w[i] * w[i] - d[i] * g.k2[i];
        g.k3[i] = m[i] * w[i] * w[i] * w[i];
    }
    return g;
}

PassiveObserverGains passive_observer_gains(const VesselModel& model, const PassiveObserverParams& p) noexcept {
    PassiveObserverGains g = passive_observer_gains(model, p.bandwidth);
    if (!p.wave_filter) return g;
    // Fossen & Strand (1999) (S-18): K1 and K2 = w_c make the wave-and-pose error subsystem
    // h0(s) = (s^2 + 2 lambda w0 s + w0^2) / ((s^2 + 2 zeta_n w0 s + w0^2)(s + w_c)), a notch
    // at w0 in series with a low-pass at w_c; hB(s) = K4 + K3 / (s + 1/T) with K3/K4 = w0/10.
    const Mat3& M = model.M();
    const double m_xy = 0.5 * (M(0, 0) + M(1, 1));
    const Vec3 m(m_xy, m_xy, M(2, 2));
    for (int i = 0; i < 3; ++i) {
        const double w0 = p.wave_frequency[i], gap = p.notch_damping[i] - p.wave_damping[i];
        const double wc = p.cutoff_ratio[i] * w0;
        g.k2[i] = wc;
        g.k1_xi1[i] = -2.0 * gap * wc / w0;
        g.k1_xi2[i] = 2.0 * w0 * gap;
        g.k4[i] = m[i] * p.low_frequency_bandwidth[i] * wc;
        g.k3[i] = g.k4[i] * w0 / 10.0;
    }
    return g;
}

ParameterCheck check(const PassiveObserverParams& p, const VesselModel& model) {
    ParameterCheck c;
    detail::require_positive(c, "bandwidth", p.bandwidth);
    for (int i = 0; i < 3 && c.ok(); ++i) {
        if (!(p.bias_time_constant[i] > 0.0)) {  // inf allowed: no leak
            c.parameter = "bias_time_constant[" + std::to_string(i) + "]";
            c.message = c.parameter + " must be > 0, got " + detail::format_value(p.bias_time_constant[i]);
        }
    }
    if (c.ok()) {
        const PassiveObserverGains g = passive_observer_gains(model, p.bandwidth);
        for (int i = 0; i < 3 && c.ok(); ++i) {
            if (!(g.k2[i] > 0.0 && g.k4[i] > 0.0)) {
                c.parameter = "bandwidth[" + std::to_string(i) + "]";
                c.message = c.parameter + " is below the axis' damping time constant (k2 or k4 <= 0), got " +
                            detail::format_value(p.bandwidth[i]);
            }
        }
    }
    if (!p.wave_filter) {  // unused without the wave filter, but a NaN is never silent
        detail::require_finite(c, "wave_frequency", p.wave_frequency);
        detail::require_finite(c, "wave_damping", p.wave_damping);
        detail::require_finite(c, "notch_damping", p.notch_damping);
        detail::require_finite(c, "cutoff_ratio", p.cutoff_ratio);
        detail::require_finite(c, "low_frequency_bandwidth", p.low_frequency_bandwidth);
    }
    if (c.ok() && p.wave_filter) {
        check_wave_model(c, "wave_frequency", p.wave_frequency, "wave_damping", p.wave_damping);
        const PassiveObserverGains g = passive_observer_gains(model, p);
        for (int i = 0; i < 3 && c.ok(); ++i) {
            const std::string axis = "[" + std::to_string(i) + "]";
            const double w0 = p.wave_frequency[i];
            // Fossen & Strand's conditions (S-18): zeta_n > lambda, 1/T << K3/K4 < w0 < w_c,
            // and the velocity loop's crossover w_lf below the notch.
            if (!(p.notch_damping[i] > p.wave_damping[i] && std::isfinite(p.notch_damping[i]))) {
                c.parameter = "notch_damping" + axis;
                c.message = c.parameter + " must be > wave_damping" + axis + " (" +
                            detail::format_value(p.wave_damping[i]) + ") and finite, got " +
                            detail::format_value(p.notch_damping[i]);
            } else if (!(p.cutoff_ratio[i] > 1.0 && std::isfinite(p.cutoff_ratio[i]))) {
                c.parameter = "cutoff_ratio" + axis;
                c.message = c.parameter + " must be > 1 and finite (w_c > w0, Fossen & Strand 1999), got " +
                            detail::format_value(p.cutoff_ratio[i]);
            } else if (!(p.low_frequency_bandwidth[i] > 0.0 && p.low_frequency_bandwidth[i] < 0.5 * w0)) {
                c.parameter = "low_frequency_bandwidth" + axis;
                c.message = c.parameter + " must be in (0, wave_frequency" + axis +
                            " / 2 = " + detail::format_value(0.5 * w0) + "), got " +
                            detail::format_value(p.low_frequency_bandwidth[i]);
            } else if (!(1.0 / p.bias_time_constant[i] < 0.1 * g.k3[i] / g.k4[i])) {
                c.parameter = "bias_time_constant" + axis;
                c.message = c.parameter + " must be well above K4/K3 = " + detail::format_value(g.k4[i] / g.k3[i]) +
                            " s (1/T < 0.1 K3/K4, Fossen & Strand 1999), got " +
                            detail::format_value(p.bias_time_constant[i]);
            }
        }
    }
    return c;
}

// The largest gain of y~ onto the output eta_hat + xi2_hat: the hold cap keeps h times it <= 1.
static double largest_output_gain(const PassiveObserverGains& g) noexcept { return (g.k2 + g.k1_xi2).maxCoeff(); }

PassiveObserver::PassiveObserver(const VesselModel& model, const PassiveObserverParams& params)
    : StateEstimator(model),
      params_(params),
      gains_((check(params, model).throw_if_invalid(), passive_observer_gains(model, params))),
      max_hold_(1.0 / largest_output_gain(gains_)),
      waves_(params.wave_frequency, params.wave_damping, Vec3::Zero()) {}

void PassiveObserver::initialize(const Measurement& m) noexcept {
    eta_ = m.eta;
    nu_ = m.has_velocity ? m.nu : Vec3::Zero();
    b_.setZero();
    xi_.setZero();
    previous_interval_ = 1e300;
}

Status PassiveObserver::update(const Measurement& m, const Vec3& tau, double h, double since_correction) noexcept {
    // Prediction: forward Euler with the injection off, R(psi_hat) in place of R(y).
    const Mat3 R_hat = rotation(eta_[2]);
    Vec3 eta = eta_ + h * (R_hat * nu_);
    Vec3 nu = nu_ + h * (model_.M_inv() * (tau - model_.coriolis_damping_force(nu_) + R_hat.transpose() * b_));
    Vec3 b = b_ - h * b_.cwiseQuotient(params_.bias_time_constant);
    Vec6 xi = xi_;
    if (params_.wave_filter) {
        waves_.discretize(h);  // exact transition of the linear wave model (S-14)
        for (int i = 0; i < 3; ++i) xi.segment<2>(2 * i) = waves_.transition(i) * xi_.segment<2>(2 * i);
    }
    if (m.has_pose) {
        Vec3 y_err = m.eta - eta;
        if (params_.wave_filter) y_err -= Vec3(xi[1], xi[3], xi[5]);  // y~ = y - eta_hat - C_w xi_hat
        y_err[2] = ssa(y_err[2]);
        // After a gap the first sample corrects as much as a usual one, not as if y~ had been
        // known throughout the gap.
        const double hold = std::min({since_correction, previous_interval_, max_hold_});
        const Mat3 Ry_t = rotation(m.eta[2]).transpose();
        eta += hold * gains_.k2.cwiseProduct(y_err);
        nu += hold * (model_.M_inv() * (Ry_t * gains_.k4.cwiseProduct(y_err)));
        b += hold * gains_.k3.cwiseProduct(y_err);
        if (params_.wave_filter) {
            for (int i = 0; i < 3; ++i) {
                xi[2 * i] += hold * gains_.k1_xi1[i] * y_err[i];
                xi[2 * i + 1] += hold * gains_.k1_xi2[i] * y_err[i];
            }
        }
    }
    if (m.has_velocity) nu = m.nu;  // a velocity sensor, when there is one, is taken as it is
    if (!eta.allFinite() || !nu.allFinite() || !b.allFinite() || !xi.allFinite()) return Status::EstimatorNonFinite;
    eta_ = eta;
    nu_ = nu;
    b_ = b;
    xi_ = xi;
    if (m.has_pose) previous_interval_ = since_correction;
    return Status::Ok;
}

void PassiveObserver::write(EstimatorOutput& out) const noexcept {
    out.eta_hat = eta_;
    out.nu_hat = nu_;
    out.d_hat = rotation(eta_[2]).transpose() * b_;  // body frame, as d in (1)
}

}  // namespace shipbs
