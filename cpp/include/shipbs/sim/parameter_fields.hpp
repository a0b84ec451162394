// The field lists of the parameter and configuration structs (FieldsOf, core/fields_of.hpp):
// name, member and meaning, in one place; an estimator's parameters have theirs beside the
// struct (sensing/estimators/), and EstimatorConfig's follows the registered estimators. The
// Python bindings build their classes from these lists (attributes, repr, equality, pickling,
// replace), so a field added here appears in Python, in sweeps and in the TOML schema without
// another edit. Defaults stay in the structs themselves.
#pragma once

#include "shipbs/actuation/thrust_allocation.hpp"
#include "shipbs/autopilot/autopilot.hpp"
#include "shipbs/control/controller.hpp"
#include "shipbs/control/filter_compensator.hpp"
#include "shipbs/control/noise_level.hpp"
#include "shipbs/core/fields_of.hpp"
#include "shipbs/guidance/los_guidance.hpp"
#include "shipbs/guidance/reference_model.hpp"
#include "shipbs/guidance/waypoint_trajectory.hpp"
#include "shipbs/model/vessel_model.hpp"
#include "shipbs/sea/wave_drift.hpp"
#include "shipbs/sim/run_metrics.hpp"
#include "shipbs/sim/simulator.hpp"

namespace shipbs {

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
        f("bandwidth", &P::bandwidth, "first-order command filter on tau, bandwidth [rad/s] (S-10; inf: none)");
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
struct FieldsOf<ReferenceModelParams> {
    template <class F>
    static void visit(F&& f) {
        using P = ReferenceModelParams;
        f("omega", &P::omega, "natural frequency per axis [rad/s] (Fossen 2021 eq. 12.10, SPEC §13)");
        f("zeta", &P::zeta, "relative damping per axis (1: critically damped)");
        f("max_velocity", &P::max_velocity, "|eta_d'| limit per axis (inf: none)");
        f("max_acceleration", &P::max_acceleration, "|eta_d''| limit per axis (inf: none)");
        f("shortest_turn", &P::shortest_turn, "the heading axis turns the shortest way");
    }
};

template <>
struct FieldsOf<WaypointTrajectoryParams> {
    template <class F>
    static void visit(F&& f) {
        using P = WaypointTrajectoryParams;
        f("waypoints", &P::waypoints, "the route: rows [x, y, speed of the leg that starts there] (SPEC §13)");
        f("turn_distance", &P::turn_distance, "where a turn leaves / joins the legs [m] (shortened on short legs)");
        f("ramp_time", &P::ramp_time, "from rest to the first speed, and from the last to rest [s]");
    }
};

template <>
struct FieldsOf<LosGuidanceParams> {
    template <class F>
    static void visit(F&& f) {
        using P = LosGuidanceParams;
        f("waypoints", &P::waypoints, "the route: rows [x, y, speed of the leg that starts there] (SPEC §13)");
        f("method", &P::method, "'los', 'ilos' or 'alos' (SPEC §13)");
        f("lookahead", &P::lookahead, "lookahead distance Delta [m], a few ship lengths");
        f("kappa", &P::kappa, "ILOS integral gain (> 0)");
        f("gamma", &P::gamma, "ALOS adaptation gain (> 0)");
        f("acceptance_radius", &P::acceptance_radius, "circle of acceptance around each waypoint [m]");
        f("along_track_switching", &P::along_track_switching,
          "also switch legs when past (leg length - acceptance_radius) along track");
    }
};

template <>
struct FieldsOf<OceanCurrentParams> {
    template <class F>
    static void visit(F&& f) {
        using P = OceanCurrentParams;
        f("speed", &P::speed, "mean current speed V_c [m/s] (SPEC §13)");
        f("direction", &P::direction, "mean direction beta_c [rad] the current flows to (from north, x)");
        f("speed_amplitude", &P::speed_amplitude, "amplitude of the slow sinusoidal speed variation [m/s]");
        f("direction_amplitude", &P::direction_amplitude, "amplitude of the slow direction variation [rad]");
        f("period", &P::period, "period of the slow variation [s]");
    }
};

template <>
struct FieldsOf<WaveMotionParams> {
    template <class F>
    static void visit(F&& f) {
        using P = WaveMotionParams;
        f("spectrum", &P::spectrum, "'pierson_moskowitz' or 'jonswap' (SPEC §13)");
        f("significant_height", &P::significant_height, "H_s [m], full scale; 0: no wave motion");
        f("peak_frequency", &P::peak_frequency, "w0 [rad/s], full scale");
        f("scale", &P::scale, "Froude scale 1:scale to the model (1: none)");
        f("relative_damping", &P::lambda,
          "lambda of the wave model; 0: 0.26 (PM) or fitted to gamma (JONSWAP, (S-11))");
        f("jonswap_gamma", &P::jonswap_gamma, "JONSWAP peak enhancement gamma");
        f("rao", &P::rao, "response per metre of wave elevation [m/m, m/m, rad/m]");
        f("seed", &P::seed, "seed of the wave noise");
    }
};

template <>
struct FieldsOf<WaveDriftParams> {
    template <class F>
    static void visit(F&& f) {
        using P = WaveDriftParams;
        f("mean", &P::mean, "mean wave-drift load, body frame [N, N, N m] (SPEC §13)");
        f("std", &P::std, "stationary std of the slowly varying part [N, N, N m]");
        f("time_constant", &P::time_constant, "Gauss-Markov time constant T [s]");
        f("duration", &P::duration, "time generated [s]; held after it");
        f("grid_dt", &P::grid_dt, "spacing of the generated samples [s] (linearly interpolated)");
        f("seed", &P::seed, "seed of the slow load");
    }
};

template <>
struct FieldsOf<EnvironmentParams> {
    template <class F>
    static void visit(F&& f) {
        using P = EnvironmentParams;
        f("current", &P::current, "ocean current in the plant (relative velocity, SPEC §13)");
        f("wave", &P::waves, "first-order wave motion added to the measured pose (SPEC §13)");
        f("wave_drift", &P::wave_drift, "slowly varying wave-drift loads added to the plant's disturbance (SPEC §13)");
        f("velocity_through_water", &P::velocity_through_water,
          "the controller gets nu - nu_c (a speed log), not nu over ground");
    }
};

template <>
struct FieldsOf<DropoutParams> {
    template <class F>
    static void visit(F&& f) {
        using P = DropoutParams;
        f("period", &P::period, "a scheduled burst of missing samples every ... [s]; 0: none");
        f("start", &P::start, "first scheduled burst [s]");
        f("duration", &P::duration, "length of each burst, scheduled and random [s]");
        f("rate", &P::rate, "random bursts per second (Poisson starts); 0: none");
    }
};

template <>
struct FieldsOf<SensorChannelParams> {
    template <class F>
    static void visit(F&& f) {
        using P = SensorChannelParams;
        f("enabled", &P::enabled, "the channel samples");
        f("rate", &P::rate, "sample rate [Hz]; 0: every control sample; must divide the control rate");
        f("noise_std", &P::noise_std, "Gaussian noise std per component");
        f("bias", &P::bias, "constant bias added to every sample");
        f("delay", &P::delay, "constant delay [control samples], 0 .. 255");
        f("dropout", &P::dropout, "bursts of missing samples");
    }
};

template <>
struct FieldsOf<SensorParams> {
    template <class F>
    static void visit(F&& f) {
        using P = SensorParams;
#define SHIPBS_SENSOR_CHANNEL_FIELD(member, value, measured, on, wrapped, dropped, doc, unit) \
    f(#member, &P::member, doc);
        SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_FIELD)  // sensing/sensor_channels.hpp
#undef SHIPBS_SENSOR_CHANNEL_FIELD
        f("wrap_heading", &P::wrap_heading, "report ssa(psi), as a compass does");
        f("seed", &P::seed, "seed of the sensor noise and random dropouts");
    }
};

template <>
struct FieldsOf<EstimatorConfig> {
    template <class F>
    static void visit(F&& f) {
        using P = EstimatorConfig;
#define SHIPBS_ESTIMATOR_NAME(Kind, code, name, Params, member, Class) " '" name "'"
        f("kind", &P::kind,
          "the estimator that runs, registered (sensing/estimators.hpp):" SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_NAME));
#undef SHIPBS_ESTIMATOR_NAME
        // One field per registered estimator, named as its member (sensing/estimators.hpp).
#define SHIPBS_ESTIMATOR_FIELD(Kind, code, name, Params, member, Class) f(#member, &P::member, FieldsOf<Params>::kDoc);
        SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_FIELD)
#undef SHIPBS_ESTIMATOR_FIELD
    }
};

template <>
struct FieldsOf<SensingConfig> {
    template <class F>
    static void visit(F&& f) {
        using P = SensingConfig;
        f("enabled", &P::enabled, "a sensor and an estimator in front of the controller");
        f("sensor", &P::sensor, "the pose (and velocity) sensor");
        f("estimator", &P::estimator, "the state estimator");
    }
};

template <>
struct FieldsOf<CyberShip2ActuatorParams> {
    template <class F>
    static void visit(F&& f) {
        using P = CyberShip2ActuatorParams;
        f("propeller_x", &P::propeller_x, "propeller x position [m] (published, SPEC §12)");
        f("propeller_y", &P::propeller_y, "propellers and rudders at y = -/+ this [m] (published)");
        f("rudder_x", &P::rudder_x, "rudder x position [m] (published)");
        f("tunnel_x", &P::tunnel_x, "tunnel thruster x position [m] (published)");
        f("thrust_forward", &P::thrust_forward, "T+ [N/(rev/s)^2], n >= 0 (published)");
        f("thrust_reverse", &P::thrust_reverse, "T- [N/(rev/s)^2], n < 0 (published)");
        f("tunnel_coefficient", &P::tunnel_coefficient, "tunnel thrust coefficient [N/(rev/s)^2] (published)");
        f("lift_forward", &P::lift_forward, "L_delta+ of the rudder lift (published)");
        f("lift_forward_quadratic", &P::lift_forward_quadratic, "L_deltadelta+ (published)");
        f("lift_reverse", &P::lift_reverse, "L_delta-, inflow from behind (published)");
        f("lift_reverse_quadratic", &P::lift_reverse_quadratic, "L_deltadelta- (published)");
        f("propeller_speed_max", &P::propeller_speed_max, "[rev/s] (derived: highest towing-test speed)");
        f("tunnel_speed_max", &P::tunnel_speed_max, "[rev/s] (chosen)");
        f("rudder_angle_max", &P::rudder_angle_max, "[rad] (a choice of one public model)");
        f("propeller_acceleration_max", &P::propeller_acceleration_max, "[rev/s^2] (chosen)");
        f("tunnel_acceleration_max", &P::tunnel_acceleration_max, "[rev/s^2] (chosen)");
        f("rudder_rate_max", &P::rudder_rate_max, "[rad/s] (chosen)");
        f("wash_coefficient", &P::wash_coefficient, "rudder inflow from the propeller wash [(m/s)^2/N] (chosen)");
    }
};

template <>
struct FieldsOf<ActuatorSystemParams> {
    template <class F>
    static void visit(F&& f) {
        using P = ActuatorSystemParams;
        f("actuators", &P::actuators, "CyberShip II's actuator parameters");
        f("effort_weight", &P::effort_weight, "W of the allocation, per generalised force (5)");
        f("error_weight", &P::error_weight, "Q of the allocation, per axis of tau");
        f("allocator", &P::allocator, "a registered allocator (ALLOCATORS): 'box_qp' (default) or 'pseudo_inverse'");
    }
};

template <>
struct FieldsOf<AllocationParams> {
    template <class F>
    static void visit(F&& f) {
        using P = AllocationParams;
        f("B", &P::B, "configuration matrix: tau = B f, rank 3 (5)");
        f("effort_weight", &P::effort_weight, "W (diagonal) > 0, per generalised force (5)");
        f("error_weight", &P::error_weight, "Q (diagonal) > 0, per axis of tau [N, N, N m]");
        f("tie_break", &P::tie_break, "mu > 0: effort weight when tau is unattainable");
        f("max_iterations", &P::max_iterations, "active-set iteration bound (>= 5)");
    }
};

template <>
struct FieldsOf<RunMetricsParams> {
    template <class F>
    static void visit(F&& f) {
        using P = RunMetricsParams;
        f("after", &P::after, "start of the 'after' window [s] (SPEC §9)");
        f("n_thresholds", &P::n_thresholds, "settling thresholds in use, 0 .. kMaxThresholds");
        f("thresholds", &P::thresholds, "settling thresholds (> 0), the first n_thresholds");
    }
};

template <>
struct FieldsOf<AutopilotConfig> {
    template <class F>
    static void visit(F&& f) {
        using P = AutopilotConfig;
        f("dt", &P::dt, "control period h [s]");
        f("law", &P::law, "the control law (control/laws.hpp)");
        f("controller", &P::controller, "gains, limits and command filter");
        f("use_estimator", &P::use_estimator, "a state estimator between the samples and the law");
        f("estimator", &P::estimator, "the state estimator");
        f("use_actuators", &P::use_actuators, "allocate tau onto CyberShip II's actuators (SPEC §12)");
        f("actuators", &P::actuators, "the actuators and allocation weights");
        f("reference", &P::reference, "a trajectory to track (not owned), or");
        f("guidance", &P::guidance, "a reference that needs the estimated pose (not owned)");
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
        f("noise_generator", &P::noise_generator, "'ziggurat' (default) or 'standard' (std::normal_distribution)");
        f("decimation", &P::decimation, "log every decimation-th sample");
        f("wrap_measured_heading", &P::wrap_measured_heading, "feed the controller ssa(psi), as a compass does");
        f("stop_on_error", &P::stop_on_error, "stop at the first error status");
        f("divergence_bound", &P::divergence_bound, "stop as diverged once any |eta_i| or |nu_i| exceeds this");
        f("drive_through_actuators", &P::drive_through_actuators,
          "the plant receives what CyberShip II's actuators deliver (default actuator parameters; SPEC §12)");
        f("environment", &P::environment,
          "current, wave motion, wave drift and velocity log of the sea (SPEC §13); calm by default");
        f("sensing", &P::sensing,
          "sensor + state estimator in front of the controller (docs/sensing.md); off by default");
        f("actuators", &P::actuators, "CyberShip II's actuators and allocation weights, with drive_through_actuators");
    }
};

}  // namespace shipbs
