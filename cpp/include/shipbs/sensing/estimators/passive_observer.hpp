// Nonlinear passive observer of Fossen & Strand (1999, Automatica 35(1), 3-16), with the
// measured pose y (docs/sensing.md):
//   xi_hat'  = A_w xi_hat + K1 y~                      (with wave_filter only, (S-14), (S-18))
//   eta_hat' = R(y) nu_hat + K2 y~,                    y~ = y - eta_hat - C_w xi_hat (heading by ssa)
//   b_hat'   = -T^-1 b_hat + K3 y~                     (earth-frame bias)
//   M nu_hat' = tau - (C + D)(nu_hat) nu_hat + R(y)' b_hat + R(y)' K4 y~.
// Without the wave filter xi_hat is absent (C_w xi_hat = 0). (The paper has the linear D; the
// full (C + D)(nu_hat) of SPEC §2 is used here.) Between pose samples the injection is off,
// R(y) is R(psi_hat) and xi_hat moves by the exact transition of its linear model; at a
// sample the injection acts over the time since the previous one: a zero-order hold of y~,
// capped at the interval before that one (after a dropout, the usual sensor period, not the
// gap) and at 1 / (the largest gain of y~ onto the output eta_hat + C_w xi_hat).
#pragma once

#include "shipbs/core/fields_of.hpp"
#include "shipbs/sensing/state_estimator.hpp"
#include "shipbs/sensing/wave_filter.hpp"

namespace shipbs {

// Tuning rule (derived, docs/sensing.md): per axis, the linearized error dynamics
// m e''' + (d + m k2) e'' + (d k2 + k4) e' + k3 e = 0 get a triple pole at -bandwidth,
// k2 = 3w - d/m, k4 = 3 m w^2 - d k2, k3 = m w^3, with m, d the axis' mass and linear
// damping (x and y: the mean of surge and sway, since the earth axes see both as psi turns).
// With the wave filter the gains are Fossen & Strand's (S-18) instead: K2 = w_c =
// cutoff_ratio * w0, K1 their notch gains, K4 = m w_lf w_c (w_lf = low_frequency_bandwidth,
// the velocity loop's crossover, below the waves) and K3 = K4 w0 / 10 (1/T << K3/K4 << w0).
struct PassiveObserverParams {
    Vec3 bandwidth{6.0, 6.0, 10.0};                  // [rad/s] w per earth axis (x, y, psi)
    Vec3 bias_time_constant{Vec3::Constant(1e300)};  // [s] T; huge: a pure integrator
    // Wave filter (S-14), off by default. Frequencies at the vessel's (model) scale.
    bool wave_filter = false;
    Vec3 wave_frequency{Vec3::Constant(6.6932802122726045)};  // w0 [rad/s]: 0.8 rad/s at 1:70
    Vec3 wave_damping{Vec3::Constant(0.1)};                   // lambda (JONSWAP's)
    Vec3 notch_damping{Vec3::Constant(1.0)};                  // zeta_n > lambda (S-18)
    Vec3 cutoff_ratio{Vec3::Constant(1.225)};                 // w_c / w0 > 1 (S-18; MSS ExPassiveObs's)
    Vec3 low_frequency_bandwidth{Vec3::Constant(1.0)};        // w_lf [rad/s] < w0 / 2 (S-18)
};

ParameterCheck check(const PassiveObserverParams& p, const VesselModel& model);

// The field list (core/fields_of.hpp): the Python class, the sweep and TOML names; kDoc is the
// class's docstring and its EstimatorConfig field's.
template <>
struct FieldsOf<PassiveObserverParams> {
    static constexpr const char* kDoc = "Bandwidth and bias time constant of the passive observer (docs/sensing.md).";
    template <class F>
    static void visit(F&& f) {
        using P = PassiveObserverParams;
        f("bandwidth", &P::bandwidth, "triple-pole bandwidth per earth axis [rad/s] (docs/sensing.md)");
        f("bias_time_constant", &P::bias_time_constant, "bias time constant T [s]; huge: a pure integrator");
        f("wave_filter", &P::wave_filter,
          "Fossen & Strand's wave filter (S-14), (S-18): the estimate is low-frequency");
        f("wave_frequency", &P::wave_frequency, "wave peak frequency w0 per earth axis, model scale [rad/s] (S-14)");
        f("wave_damping", &P::wave_damping, "wave model relative damping lambda per axis, in (0, 1) (S-14)");
        f("notch_damping", &P::notch_damping, "notch damping zeta_n per axis, > wave_damping (S-18)");
        f("cutoff_ratio", &P::cutoff_ratio, "with the wave filter: K2 = w_c = this * w0, > 1 (S-18)");
        f("low_frequency_bandwidth", &P::low_frequency_bandwidth,
          "with the wave filter: velocity-loop crossover w_lf [rad/s] < w0 / 2, K4 = m w_lf w_c (S-18)");
    }
};

struct PassiveObserverGains {
    Vec3 k2, k3, k4;
    // K1 of (S-18): the gains of y~ onto xi1_hat and xi2_hat per axis (zero without waves).
    Vec3 k1_xi1{Vec3::Zero()}, k1_xi2{Vec3::Zero()};
};

PassiveObserverGains passive_observer_gains(const VesselModel& model, const Vec3& bandwidth) noexcept;
// The gains in use: the rule above, or with the wave filter Fossen & Strand's (S-18).
PassiveObserverGains passive_observer_gains(const VesselModel& model, const PassiveObserverParams& params) noexcept;

class PassiveObserver final : public StateEstimator {
public:
    // Throws InvalidParameter (also when a derived k2 is not > 0, or a passivity condition fails).
    PassiveObserver(const VesselModel& model, const PassiveObserverParams& params = {});

    EstimatorKind kind() const noexcept override { return EstimatorKind::PassiveObserver; }
    const PassiveObserverParams& params() const noexcept { return params_; }
    const PassiveObserverGains& gains() const noexcept { return gains_; }
    const Vec3& bias_earth() const noexcept { return b_; }
    // [xi1_x, xi2_x, xi1_y, xi2_y, xi1_psi, xi2_psi] (zero without the wave filter).
    const Vec6& wave_state() const noexcept { return xi_; }

protected:
    void initialize(const Measurement& m) noexcept override;
    Status update(const Measurement& m, const Vec3& tau, double h, double since_correction) noexcept override;
    void write(EstimatorOutput& out) const noexcept override;

private:
    PassiveObserverParams params_;
    PassiveObserverGains gains_;
    double max_hold_;                   // [s] the injection's hold time cap: no overshoot after a gap
    double previous_interval_ = 1e300;  // [s] between the last two pose samples (none yet: no cap)
    Vec3 eta_{Vec3::Zero()}, nu_{Vec3::Zero()}, b_{Vec3::Zero()};
    Vec6 xi_{Vec6::Zero()};
    WaveModel waves_;
};

}  // namespace shipbs
