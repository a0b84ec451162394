// The field list of every parameter and configuration struct: name, member and meaning, in
// one place. FieldsOf<T>::visit(f) calls f(name, &T::member, doc) for each field of T, in
// order. The Python bindings build their classes from these lists (attributes, repr,
// equality, pickling, replace), so a field added here appears in Python, in sweeps and in
// the TOML schema without another edit. Defaults stay in the structs themselves.
#pragma once

#include "shipbs/controller.hpp"
#include "shipbs/filter_compensator.hpp"
#include "shipbs/noise_level.hpp"
#include "shipbs/simulator.hpp"
#include "shipbs/vessel_model.hpp"

namespace shipbs {

template <class T>
struct FieldsOf;  // specialized below for each struct that has a field list

template <>
struct FieldsOf<DampingEntry> {
    template <class F>
    static void visit(F&& f) {
        using P = DampingEntry;
        f("c0", &P::c0, "constant (linear) damping coefficient");
        f("abs_u", &P::abs_u, "coefficient of |u|");
        f("u2", &P::u2, "coefficient of u^2");
        f("abs_v", &P::abs_v, "coefficient of |v|");
        f("abs_r", &P::abs_r, "coefficient of |r|");
    }
};

template <>
struct FieldsOf<DampingCoefficients> {
    template <class F>
    static void visit(F&& f) {
        using P = DampingCoefficients;
        f("d11", &P::d11, "D(nu)[0, 0]");
        f("d22", &P::d22, "D(nu)[1, 1]");
        f("d23", &P::d23, "D(nu)[1, 2]");
        f("d32", &P::d32, "D(nu)[2, 1]");
        f("d33", &P::d33, "D(nu)[2, 2]");
    }
};

template <>
struct FieldsOf<VesselParams> {
    template <class F>
    static void visit(F&& f) {
        using P = VesselParams;
        f("M", &P::M, "inertia matrix, symmetric positive definite (rigid body + added mass)");
        f("damping", &P::damping, "the damping entries of D(nu) (SPEC §2)");
    }
};

template <>
struct FieldsOf<DisturbanceObserverParams> {
    template <class F>
    static void visit(F&& f) {
        using P = DisturbanceObserverParams;
        f("kappa1", &P::kappa1, "FTDO gain on sig^(1/2) of the momentum error, per axis (9)-(11)");
        f("kappa2", &P::kappa2, "FTDO gain on sign of the momentum error, per axis (9)-(11)");
        f("discretization", &P::discretization, "'implicit' (default) or 'explicit' (SPEC §8)");
    }
};

template <>
struct FieldsOf<LevantDifferentiatorParams> {
    template <class F>
    static void visit(F&& f) {
        using P = LevantDifferentiatorParams;
        f("l1", &P::l1, "command-filter gain l1, per axis (27)");
        f("l2", &P::l2, "command-filter gain l2, per axis (27)");
        f("discretization", &P::discretization, "'implicit' (default) or 'explicit' (SPEC §8)");
        f("filter_kind", &P::kind,
          "'levant' (S-2, the paper's), 'second_order', 'filtering' (S-6) or 'linear' (S-7) (docs/noise.md)");
        f("derivative", &P::derivative, "Levant's beta': 'sliding' (z, the paper's) or 'integral' (w)");
        f("l1_initial", &P::l1_initial, "Levant gain schedule: l1 at reset, per axis (docs/noise.md)");
        f("l2_initial", &P::l2_initial, "Levant gain schedule: l2 at reset, per axis");
        f("schedule_time", &P::schedule_time, "Levant gains go from the initial ones to l1, l2 over this [s] (0: off)");
        f("lipschitz", &P::lipschitz, "L of 'second_order' and 'filtering' (S-6), per axis");
        f("omega", &P::omega, "'linear' filter natural frequency [rad/s] (S-7), per axis");
        f("zeta", &P::zeta, "'linear' filter damping ratio (S-7)");
    }
};

template <>
struct FieldsOf<AdaptiveZoneParams> {
    template <class F>
    static void visit(F&& f) {
        using P = AdaptiveZoneParams;
        f("adaptive_zone_gain", &P::gain, "linear_zone1 widened to this * the measured noise (S-8); 0: off");
        f("adaptive_zone_max_sigma", &P::max_sigma,
          "the declared noise std: the zone never opens wider than gain * this");
        f("noise_time_constant", &P::time_constant, "time constant of the noise estimate [s] (S-8)");
        f("adaptive_zone_filter_gain", &P::filter_gain,
          "linear zone of the Levant filter: this * the noise std of alpha (S-9); 0: off");
    }
};

template <>
struct FieldsOf<ActuatorLimits> {
    template <class F>
    static void visit(F&& f) {
        using P = ActuatorLimits;
        f("magnitude", &P::magnitude, "|tau_i| limit [N, N, N m] (inf: none)");
        f("rate", &P::rate, "|dtau_i/dt| limit [N/s, N/s, N m/s] (inf: none)");
    }
};

template <>
struct FieldsOf<SaturationAwareParams> {
    template <class F>
    static void visit(F&& f) {
        using P = SaturationAwareParams;
        f("enabled", &P::enabled, "saturation-aware filter and compensator (S-4') of the nonsingular laws (SPEC §12)");
        f("beta_max", &P::beta_max, "|beta_i| limit of the command filter [m/s, m/s, rad/s] (inf: none)");
        f("beta_rate_max", &P::beta_rate_max, "|beta_i'| limit of the command filter [m/s2, m/s2, rad/s2] (inf: none)");
    }
};

template <>
struct FieldsOf<FilterCompensatorParams> {
    template <class F>
    static void visit(F&& f) {
        using P = FilterCompensatorParams;
        f("k1", &P::k1, "compensator gain k1, per axis (S-3)");
        f("k2", &P::k2, "compensator gain k2, per axis (S-4)");
        f("rho1", &P::rho1, "compensator sign gain rho1, per axis (S-3)");
        f("rho2", &P::rho2, "compensator sign gain rho2, per axis (S-4)");
        f("discretization", &P::discretization, "'implicit' (default) or 'explicit' (SPEC §8)");
    }
};

template <>
struct FieldsOf<ControllerParams> {
    template <class F>
    static void visit(F&& f) {
        using P = ControllerParams;
        f("k1", &P::k1, "position-error gain k1, per axis (26), (S-3)");
        f("k2", &P::k2, "velocity-error gain k2, per axis (38), (S-4)");
        f("s1", &P::s1, "nonsingular term gain s1 on sig^gamma(omega1), per axis (26)");
        f("s2", &P::s2, "nonsingular term gain s2 on sig^gamma(omega2), per axis (38)");
        f("gamma", &P::gamma, "finite-time exponent, 0 < gamma < 1 (26), (38)");
        f("rho1", &P::rho1, "compensator sign gain rho1, per axis (S-3)");
        f("rho2", &P::rho2, "compensator sign gain rho2, per axis (S-4)");
        f("observer", &P::observer, "the finite-time disturbance observer (9)-(11)");
        f("filter", &P::filter, "the Levant command filter (27)");
        f("compensator_discretization", &P::compensator_discretization,
          "'implicit' (default) or 'explicit' for the compensator (SPEC §8)");
        f("limits", &P::limits, "actuator magnitude and rate limits");
        f("saturation", &P::saturation, "saturation-aware command filter and compensator (SPEC §12)");
        f("use_true_disturbance", &P::use_true_disturbance, "diagnostic: feed forward the true d instead of d_hat");
        f("linear_zone1", &P::linear_zone1,
          "linear zone of sig^gamma(omega1) in alpha, per axis (SPEC §11); 0: the paper's");
        f("linear_zone2", &P::linear_zone2,
          "linear zone of sig^gamma(omega2) in tau, per axis (SPEC §11); 0: the paper's");
        f("adaptive_zone", &P::adaptive_zone, "linear_zone1 sized online from the measured noise (S-8)");
        f("max_period", &P::max_period, "largest accepted sample period h [s]; longer: TimeStepTooLarge");
    }
};

template <>
struct FieldsOf<SimulationConfig> {
    template <class F>
    static void visit(F&& f) {
        using P = SimulationConfig;
        f("dt", &P::dt, "controller sample period h [s]");
        f("substeps", &P::substeps, "plant integration steps per sample");
        f("integrator", &P::integrator, "'rk4' (default) or 'euler'");
        f("duration", &P::duration, "simulated time [s]; samples at t = k dt, k = 0 .. round(duration / dt)");
        f("noise_eta_std", &P::noise_eta_std, "measurement noise std on [x, y, psi]");
        f("noise_nu_std", &P::noise_nu_std, "measurement noise std on [u, v, r]");
        f("seed", &P::seed, "seed of the measurement noise");
        f("noise_generator", &P::noise_generator, "'standard' (default, std::normal_distribution) or 'ziggurat'");
        f("decimation", &P::decimation, "log every decimation-th sample");
        f("wrap_measured_heading", &P::wrap_measured_heading, "feed the controller ssa(psi), as a compass does");
        f("stop_on_error", &P::stop_on_error, "stop at the first error status");
        f("divergence_bound", &P::divergence_bound, "stop as diverged once any |eta_i| or |nu_i| exceeds this");
        f("drive_through_actuators", &P::drive_through_actuators,
          "the plant receives what CyberShip II's actuators deliver (default actuator parameters; SPEC §12)");
    }
};

}  // namespace shipbs
