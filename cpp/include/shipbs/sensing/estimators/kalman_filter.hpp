// Extended Kalman filter on x = [eta, nu, b] with the vessel model (1) and the known tau
// (docs/sensing.md; Fossen 2021, Handbook of Marine Craft Hydrodynamics and Motion Control,
// 2nd ed., ch. 13; Brown & Hwang 2012, Introduction to Random Signals and Applied Kalman
// Filtering, 4th ed.):
//   eta' = R(psi) nu,  M nu' = tau + b - (C(nu) + D(nu)) nu + w_nu,  b' = w_b,
// b the lumped disturbance d of (1) as a random walk. Discrete: forward Euler of the mean,
// P <- F P F' + h Q with F = I + h A(x), A the Jacobian; corrections with the pose (and
// velocity) samples, heading innovation wrapped by ssa, in Joseph form (S-16).
// With `wave_filter` the state is augmented with the first-order wave states xi of (S-14)
// (x = [eta, nu, b, xi], 15 states) and a pose sample is eta + xi2: eta_hat, nu_hat are the
// low-frequency motion only.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "shipbs/core/fields_of.hpp"
#include "shipbs/sensing/state_estimator.hpp"
#include "shipbs/sensing/wave_filter.hpp"

namespace shipbs {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec15 = Eigen::Matrix<double, 15, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;

// Diagonal noise densities and variances; defaults tuned for the paper's scenario with a
// pose sensor of sigma = 1e-3 (docs/sensing.md, tuning rules).
struct ExtendedKalmanFilterParams {
    Vec3 q_eta{Vec3::Constant(1e-9)};   // [m^2/s, rad^2/s] pose process noise
    Vec3 q_nu{Vec3::Constant(1e-6)};    // [(m/s)^2/s] unmodelled acceleration (white in nu')
    Vec3 q_b{Vec3::Constant(1.0)};      // [N^2/s] disturbance random walk
    Vec3 r_eta{Vec3::Constant(1e-6)};   // [m^2, rad^2] pose sample variance
    Vec3 r_nu{Vec3::Constant(1e-4)};    // [(m/s)^2] velocity sample variance
    Vec3 p0_eta{Vec3::Constant(1e-6)};  // initial covariance diagonal
    Vec3 p0_nu{Vec3::Constant(1e-2)};
    Vec3 p0_b{Vec3::Constant(1e3)};
    // q_b sized from a rate bound of d per body axis [N/s, N/s, N m/s] by (S-17); an axis
    // with 0 (the default) keeps its q_b.
    Vec3 disturbance_rate{Vec3::Zero()};
    // A corrected sample whose normalized innovation squared (per channel, 3 components)
    // exceeds this returns EstimatorInconsistent (S-16). Default 1e3, a ~30 sigma innovation:
    // a lost filter or a gross glitch, not a mistuned r (44.84 is the chi-square(3) quantile
    // of probability 1e-9, the statistical test); inf: never.
    double nis_bound = 1e3;
    // Wave filter (S-14), off by default. Frequencies at the vessel's (model) scale.
    bool wave_filter = false;
    Vec3 wave_frequency{Vec3::Constant(6.6932802122726045)};  // w0 [rad/s]: 0.8 rad/s at 1:70
    Vec3 wave_damping{Vec3::Constant(0.1)};                   // lambda (JONSWAP's)
    Vec3 wave_std{0.0088, 0.0088, 0.0};                       // [m, m, rad] stationary std of the wave motion (S-15)
};

ParameterCheck check(const ExtendedKalmanFilterParams& p);

// The field list (core/fields_of.hpp): the Python class, the sweep and TOML names; kDoc is the
// class's docstring and its EstimatorConfig field's.
template <>
struct FieldsOf<ExtendedKalmanFilterParams> {
    static constexpr const char* kDoc = "Noise densities and initial covariance of the EKF (docs/sensing.md).";
    template <class F>
    static void visit(F&& f) {
        using P = ExtendedKalmanFilterParams;
        f("q_eta", &P::q_eta, "pose process noise density [m^2/s, rad^2/s]");
        f("q_nu", &P::q_nu, "unmodelled acceleration density [(m/s)^2/s]");
        f("q_b", &P::q_b, "disturbance random-walk density [N^2/s]");
        f("r_eta", &P::r_eta, "pose sample variance [m^2, rad^2]");
        f("r_nu", &P::r_nu, "velocity sample variance [(m/s)^2]");
        f("p0_eta", &P::p0_eta, "initial pose covariance diagonal");
        f("p0_nu", &P::p0_nu, "initial velocity covariance diagonal");
        f("p0_b", &P::p0_b, "initial disturbance covariance diagonal");
        f("disturbance_rate", &P::disturbance_rate,
          "rate bound of d per body axis [N/s, N/s, N m/s]: q_b sized by (S-17); 0: q_b as given");
        f("nis_bound", &P::nis_bound, "NIS above which a correction returns EstimatorInconsistent (S-16); inf: never");
        f("wave_filter", &P::wave_filter, "carry the first-order wave states (S-14): the estimate is low-frequency");
        f("wave_frequency", &P::wave_frequency, "wave peak frequency w0 per earth axis, model scale [rad/s] (S-14)");
        f("wave_damping", &P::wave_damping, "wave model relative damping lambda per axis, in (0, 1) (S-14)");
        f("wave_std", &P::wave_std, "stationary std of the wave motion on the pose [m, m, rad] (S-15)");
    }
};

// d/dnu of (C(nu) + D(nu)) nu (SPEC §2), analytic; d|x|/dx = sign(x) with sign(0) = 0.
Mat3 coriolis_damping_jacobian(const VesselModel& model, const Vec3& nu) noexcept;

// q_b of (S-17) for a disturbance whose rate is bounded by rate_bound (per body axis),
// pose samples of variance r_eta every pose_period seconds: the density that minimizes the
// quasi-static nu_hat error (lag + noise) of the filter's per-axis triple-integrator loop.
Vec3 sized_disturbance_noise(const VesselModel& model, const Vec3& rate_bound, const Vec3& r_eta,
                             double pose_period) noexcept;

class ExtendedKalmanFilter final : public StateEstimator {
public:
    // Throws InvalidParameter.
    ExtendedKalmanFilter(const VesselModel& model, const ExtendedKalmanFilterParams& params = {});

    EstimatorKind kind() const noexcept override { return EstimatorKind::ExtendedKalmanFilter; }
    const ExtendedKalmanFilterParams& params() const noexcept { return params_; }
    // The low-frequency state [eta, nu, b] and its covariance (with the wave filter: the
    // leading block of the augmented ones).
    const Vec9& state() const noexcept { return x_; }
    const Mat9& covariance() const noexcept { return P_; }
    // [eta, nu, b, xi] and its covariance; xi = [xi1_x, xi2_x, xi1_y, xi2_y, xi1_psi, xi2_psi].
    // Only with wave_filter (zero otherwise).
    const Vec15& augmented_state() const noexcept { return xa_; }
    const Mat15& augmented_covariance() const noexcept { return Pa_; }
    // The q_b in use (q_b, or sized by (S-17) from the shortest pose interval seen).
    const Vec3& disturbance_noise() const noexcept { return q_b_; }
    // NIS of the last pose correction (0 before one).
    double last_nis() const noexcept { return nis_; }

protected:
    void initialize(const Measurement& m) noexcept override;
    Status update(const Measurement& m, const Vec3& tau, double h, double since_correction) noexcept override;
    void write(EstimatorOutput& out) const noexcept override;

private:
    Vec3 disturbance_noise_for(double pose_period) const noexcept;
    Status update_low_frequency(const Measurement& m, const Vec3& tau, double h, const Vec3& q_b) noexcept;
    Status update_with_waves(const Measurement& m, const Vec3& tau, double h, const Vec3& q_b) noexcept;
    // Time since the previous pose sample after this step, and the q_b for what follows.
    void track_pose_interval(const Measurement& m, double h, double& since_pose, double& interval) const noexcept;

    ExtendedKalmanFilterParams params_;
    bool sized_;  // any disturbance_rate > 0
    Vec9 x_{Vec9::Zero()};
    Mat9 P_{Mat9::Zero()};
    Vec15 xa_{Vec15::Zero()};
    Mat15 Pa_{Mat15::Zero()};
    WaveModel waves_;
    Vec3 q_b_;
    double q_b_period_ = -1.0;  // the pose period q_b_ was sized for
    double since_pose_ = 0.0;
    double pose_interval_ = std::numeric_limits<double>::infinity();  // shortest so far
    double nis_ = 0.0;
};

}  // namespace shipbs
