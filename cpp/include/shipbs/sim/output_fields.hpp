// The field list of every output struct (a summary, a command, scores, an estimate), as
// parameter_fields.hpp has for the inputs: FieldsOf<T>::visit(f) calls f(name, &T::member,
// doc) for each field, in order. The Python bindings build each struct's dict from it, so a
// field added here appears in Python without another edit; a test checks that every member
// of each struct is listed (tests/cpp/test_field_lists.cpp).
#pragma once

#include "shipbs/actuation/thrust_allocation.hpp"
#include "shipbs/guidance/los_guidance.hpp"
#include "shipbs/sea/wave_motion.hpp"
#include "shipbs/sensing/state_estimator.hpp"
#include "shipbs/sim/parameter_fields.hpp"
#include "shipbs/sim/run_metrics.hpp"
#include "shipbs/sim/simulator.hpp"

namespace shipbs {

template <>
struct FieldsOf<SimulationSummary> {
    template <class F>
    static void visit(F&& f) {
        using P = SimulationSummary;
        f("samples", &P::samples, "samples run");
        f("rows", &P::rows, "log rows written");
        f("ok", &P::ok, "samples with status Ok");
        f("saturated", &P::saturated, "samples with status Saturated");
        f("non_finite_input", &P::non_finite_input, "samples with status NonFiniteInput");
        f("non_finite_output", &P::non_finite_output, "samples with status NonFiniteOutput");
        f("invalid_time_step", &P::invalid_time_step, "samples with status InvalidTimeStep");
        f("pose_dropout", &P::pose_dropout, "samples without a pose measurement");
        f("estimator_error", &P::estimator_error, "samples with an estimator error status");
        f("estimator_inconsistent", &P::estimator_inconsistent,
          "samples with EstimatorInconsistent (EKF innovation beyond its NIS bound, S-16)");
        f("stopped_early", &P::stopped_early, "stop_on_error, a full log, or a diverged plant");
        f("plant_diverged", &P::plant_diverged, "plant state non-finite or beyond divergence_bound");
        f("interrupted", &P::interrupted, "a RunMonitor (Ctrl-C) asked to stop");
    }
};

template <>
struct FieldsOf<GuidanceCommand> {
    template <class F>
    static void visit(F&& f) {
        using P = GuidanceCommand;
        f("heading", &P::heading, "psi_d [rad], unwrapped near the leg tangent");
        f("speed", &P::speed, "U_d [m/s]: the leg's speed, 0 once the route is done");
        f("cross_track", &P::cross_track, "y_e [m]");
        f("along_track", &P::along_track, "[m] from the leg's start");
        f("path_angle", &P::path_angle, "pi_h [rad]");
        f("leg", &P::leg, "index of the leg being followed");
        f("finished", &P::finished, "inside the acceptance circle of the last waypoint");
    }
};

// "{}" is the name of the member holding it (RunScores: pos, psi): rms_pos, rms_pos_after.
template <>
struct FieldsOf<ErrorScores> {
    template <class F>
    static void visit(F&& f) {
        using P = ErrorScores;
        f("rms_{}", &P::rms, "RMS over all rows");
        f("max_{}", &P::max, "max over all rows");
        f("rms_{}_after", &P::rms_after, "RMS over the rows with t >= after");
        f("max_{}_after", &P::max_after, "max over the rows with t >= after");
        f("settle_{}", &P::settle, "settling time per threshold [s]");
    }
};

template <>
struct FieldsOf<RunScores> {
    template <class F>
    static void visit(F&& f) {
        using P = RunScores;
        f("rows", &P::rows, "rows scored");
        f("t_first", &P::t_first, "time of the first row [s]");
        f("t_last", &P::t_last, "time of the last row [s]");
        f("pos", &P::pos, "position error |(x, y) - (x_d, y_d)| [m]");
        f("psi", &P::psi, "heading error |ssa(psi - psi_d)| [rad]");
        f("peak_tau", &P::peak_tau, "peak |tau_i|");
        f("tv_tau_per_s", &P::tv_tau_per_s, "total variation of tau per second");
        f("energy", &P::energy, "control energy, left rectangle rule of |tau|^2 [N^2 s]");
        f("rms_d_err_after", &P::rms_d_err_after, "RMS of d - d_hat per axis after `after`");
        f("status_rows", &P::status_rows, "rows per logged status code (codes with rows)");
        f("other_status_rows", &P::other_status, "rows with a code outside [-31, 31]");
    }
};

template <>
struct FieldsOf<AllocationResult> {
    template <class F>
    static void visit(F&& f) {
        using P = AllocationResult;
        f("f", &P::f, "generalised actuator forces, within the box");
        f("tau", &P::tau, "B f: what they deliver");
        f("iterations", &P::iterations, "active-set iterations (0 when tau is attainable)");
        f("status", &P::status, "status code");
        f("working_set", &P::working_set, "bound each f_i is held at by the optimum: -1 lower, +1 upper, 0 free");
    }
};

template <>
struct FieldsOf<EstimatorOutput> {
    template <class F>
    static void visit(F&& f) {
        using P = EstimatorOutput;
        f("eta_hat", &P::eta_hat, "estimated pose");
        f("nu_hat", &P::nu_hat, "estimated velocity");
        f("d_hat", &P::d_hat, "the estimator's own disturbance (bias) estimate, body frame");
        f("corrected", &P::corrected, "a measurement was used in this sample");
        f("status", &P::status, "status code");
    }
};

template <>
struct FieldsOf<WaveModelScale> {
    template <class F>
    static void visit(F&& f) {
        using P = WaveModelScale;
        f("significant_height", &P::significant_height, "H_s at model scale [m]");
        f("peak_frequency", &P::peak_frequency, "w0 at model scale [rad/s]");
        f("lambda", &P::lambda, "relative damping of the wave model");
        f("sigma", &P::sigma, "sqrt(S_max) of the spectrum actually used");
    }
};

}  // namespace shipbs
