#include "shipbs/sensing/estimators/kalman_filter.hpp"

#include <cmath>

#include "core/parameter_checks.hpp"
#include "shipbs/core/math.hpp"

namespace shipbs {

ParameterCheck check(const ExtendedKalmanFilterParams& p) {
    ParameterCheck c;
    detail::require_nonnegative(c, "q_eta", p.q_eta);
    detail::require_finite(c, "q_eta", p.q_eta);
    detail::require_nonnegative(c, "q_nu", p.q_nu);
    detail::require_finite(c, "q_nu", p.q_nu);
    detail::require_nonnegative(c, "q_b", p.q_b);
    detail::require_finite(c, "q_b", p.q_b);
    detail::require_positive(c, "r_eta", p.r_eta);
    detail::require_positive(c, "r_nu", p.r_nu);
    detail::require_positive(c, "p0_eta", p.p0_eta);
    detail::require_positive(c, "p0_nu", p.p0_nu);
    detail::require_positive(c, "p0_b", p.p0_b);
    detail::require_nonnegative(c, "disturbance_rate", p.disturbance_rate);
    detail::require_finite(c, "disturbance_rate", p.disturbance_rate);
    if (c.ok() && !(p.nis_bound > 0.0)) {  // inf allowed: no consistency check
        c.parameter = "nis_bound";
        c.message = "nis_bound must be > 0 (inf: no check), got " + detail::format_value(p.nis_bound);
    }
    if (p.wave_filter) {
        check_wave_model(c, "wave_frequency", p.wave_frequency, "wave_damping", p.wave_damping);
        detail::require_nonnegative(c, "wave_std", p.wave_std);
        detail::require_finite(c, "wave_std", p.wave_std);
    } else {  // unused without the wave filter, but a NaN is never silent
        detail::require_finite(c, "wave_frequency", p.wave_frequency);
        detail::require_finite(c, "wave_damping", p.wave_damping);
        detail::require_finite(c, "wave_std", p.wave_std);
    }
    return c;
}

static double damping_entry(const DampingEntry& e, const Vec3& nu) noexcept {
    return e.c0 + e.abs_u * std::abs(nu[0]) + e.u2 * nu[0] * nu[0] + e.abs_v * std::abs(nu[1]) +
           e.abs_r * std::abs(nu[2]);
}

static Vec3 damping_gradient(const DampingEntry& e, const Vec3& nu) noexcept {
    return Vec3(e.abs_u * sign(nu[0]) + 2.0 * e.u2 * nu[0], e.abs_v * sign(nu[1]), e.abs_r * sign(nu[2]));
}

Mat3 coriolis_damping_jacobian(const VesselModel& model, const Vec3& nu) noexcept {
    // C(nu) nu = [-a r, b r, a u - b v] with a = M.row(1) nu, b = M.row(0) nu (SPEC §2).
    const Mat3& M = model.M();
    const double u = nu[0], v = nu[1], r = nu[2];
    const double a = M.row(1).dot(nu), b = M.row(0).dot(nu);
    const Eigen::RowVector3d da = M.row(1), db = M.row(0);
    Mat3 J;
    J.row(0) = -r * da;
    J(0, 2) -= a;
    J.row(1) = r * db;
    J(1, 2) += b;
    J.row(2) = u * da - v * db;
    J(2, 0) += a;
    J(2, 1) -= b;
    // D(nu) nu = [d11 u, d22 v + d23 r, d32 v + d33 r].
    const DampingCoefficients& dc = model.params().damping;
    J.row(0) += u * damping_gradient(dc.d11, nu).transpose();
    J(0, 0) += damping_entry(dc.d11, nu);
    J.row(1) += (v * damping_gradient(dc.d22, nu) + r * damping_gradient(dc.d23, nu)).transpose();
    J(1, 1) += damping_entry(dc.d22, nu);
    J(1, 2) += damping_entry(dc.d23, nu);
    J.row(2) += (v * damping_gradient(dc.d32, nu) + r * damping_gradient(dc.d33, nu)).transpose();
    J(2, 1) += damping_entry(dc.d32, nu);
    J(2, 2) += damping_entry(dc.d33, nu);
    return J;
}

Vec3 sized_disturbance_noise(const VesselModel& model, const Vec3& rate_bound, const Vec3& r_eta,
                             double pose_period) noexcept {
    // (S-17): per body axis the filter is a triple-integrator loop (eta, m nu, b) of bandwidth
    // w = (q / (m^2 R))^(1/6), R = r T the pose noise density. A disturbance rate c leaves the
    // quasi-static lag nu~ = 2 c / (m w^2), the noise gives Var nu~ = 3 w^3 R; their sum is
    // least at w^7 = 16 c^2 / (9 m^2 R), i.e. q = (16/9)^(6/7) c^(12/7) (m^2 R)^(1/7), with c
    // the RMS rate, taken as that of a sinusoid of the declared bound: c = rate_bound / sqrt(2).
    const Mat3& M = model.M();
    const Vec3 r(0.5 * (r_eta[0] + r_eta[1]), 0.5 * (r_eta[0] + r_eta[1]), r_eta[2]);  // body axes see x and y
    Vec3 q;
    for (int i = 0; i < 3; ++i) {
        const double c = rate_bound[i] / std::sqrt(2.0);
        q[i] = std::pow(16.0 / 9.0, 6.0 / 7.0) * std::pow(c, 12.0 / 7.0) *
               std::pow(M(i, i) * M(i, i) * r[i] * pose_period, 1.0 / 7.0);
    }
    return q;
}

ExtendedKalmanFilter::ExtendedKalmanFilter(const VesselModel& model, const ExtendedKalmanFilterParams& params)
    : StateEstimator(model),
      params_((check(params).throw_if_invalid(), params)),
      sized_((params.disturbance_rate.array() > 0.0).any()),
      waves_(params.wave_frequency, params.wave_damping,
             // q = 4 lambda w0 std^2: std is the stationary std of xi2 (S-15)
             4.0 * params.wave_damping.cwiseProduct(params.wave_frequency).cwiseProduct(params.wave_std.cwiseAbs2())),
      q_b_(params.q_b) {}

Vec3 ExtendedKalmanFilter::disturbance_noise_for(double pose_period) const noexcept {
    const Vec3 sized = sized_disturbance_noise(model_, params_.disturbance_rate, params_.r_eta, pose_period);
    return (params_.disturbance_rate.array() > 0.0).select(sized, params_.q_b);
}

void ExtendedKalmanFilter::initialize(const Measurement& m) noexcept {
    x_.setZero();
    x_.segment<3>(0) = m.eta;
    if (m.has_velocity) x_.segment<3>(3) = m.nu;
    P_.setZero();
    P_.diagonal() << params_.p0_eta, params_.p0_nu, params_.p0_b;
    since_pose_ = 0.0;
    pose_interval_ = std::numeric_limits<double>::infinity();
    nis_ = 0.0;
    q_b_ = params_.q_b;
    q_b_period_ = -1.0;
    if (!params_.wave_filter) return;
    // The pose sample is eta + xi2 with xi stationary: eta_hat = y, xi_hat = 0, and given y
    // Var eta = p0_eta + Var xi2, Cov(eta, xi2) = -Var xi2.
    xa_.setZero();
    xa_.head<9>() = x_;
    Pa_.setZero();
    Pa_.topLeftCorner<9, 9>() = P_;
    for (int i = 0; i < 3; ++i) {
        const Eigen::Matrix2d S = waves_.stationary_covariance(i);
        const int j = 9 + 2 * i;
        Pa_.block<2, 2>(j, j) = S;
        Pa_(i, i) += S(1, 1);
        Pa_(i, j + 1) = Pa_(j + 1, i) = -S(1, 1);
    }
    P_ = Pa_.topLeftCorner<9, 9>();
}

namespace {

// The blocks of F = I + h A of [eta, nu, b] that are not 0 or I:
// F11 = I + a e3' (a = h dR/dpsi nu), F12 = h R, F22 = I - h M^-1 J(nu), F23 = h M^-1.
struct LowFrequencyJacobian {
    Vec3 a;
    Mat3 F12, F22, F23;
};

// Mean: forward Euler of the model; P <- F P F' + h Q, formed block by block (about a
// quarter of the dense 9x9 products' work; the tests check it against the dense form).
LowFrequencyJacobian predict_low_frequency(const VesselModel& model, const ExtendedKalmanFilterParams& params,
                                           const Vec3& q_b, const Vec9& x_in, const Mat9& P_in, const Vec3& tau,
                                           double h, Vec9& x, Mat9& P) noexcept {
    const Mat3& M_inv = model.M_inv();
    const Vec3 eta = x_in.segment<3>(0), nu = x_in.segment<3>(3), b = x_in.segment<3>(6);
    const Mat3 R = rotation(eta[2]);
    x.segment<3>(0) = eta + h * (R * nu);
    x.segment<3>(3) = nu + h * (M_inv * (tau + b - model.coriolis_damping_force(nu)));
    x.segment<3>(6) = b;
    LowFrequencyJacobian J;
    J.a = h * Vec3(-std::sin(eta[2]) * nu[0] - std::cos(eta[2]) * nu[1],
                   std::cos(eta[2]) * nu[0] - std::sin(eta[2]) * nu[1], 0.0);
    J.F12 = h * R;
    J.F22 = Mat3::Identity() - h * (M_inv * coriolis_damping_jacobian(model, nu));
    J.F23 = h * M_inv;
    using Rows = Eigen::Matrix<double, 3, 9>;
    Rows G1 = P_in.middleRows<3>(0);  // G = F P, by row blocks
    G1 += J.a * P_in.row(2);
    G1.noalias() += J.F12 * P_in.middleRows<3>(3);
    Rows G2;
    G2.noalias() = J.F22 * P_in.middleRows<3>(3);
    G2.noalias() += J.F23 * P_in.middleRows<3>(6);
    // P = G F', upper blocks, then mirrored
    Mat3 P11 = G1.leftCols<3>() + G1.col(2) * J.a.transpose();
    P11.noalias() += G1.middleCols<3>(3) * J.F12.transpose();
    Mat3 P12, P22;
    P12.noalias() = G1.middleCols<3>(3) * J.F22.transpose();
    P12.noalias() += G1.rightCols<3>() * J.F23.transpose();
    P22.noalias() = G2.middleCols<3>(3) * J.F22.transpose();
    P22.noalias() += G2.rightCols<3>() * J.F23.transpose();
    P.block<3, 3>(0, 0) = P11;
    P.block<3, 3>(0, 3) = P12;
    P.block<3, 3>(0, 6) = G1.rightCols<3>();
    P.block<3, 3>(3, 3) = P22;
    P.block<3, 3>(3, 6) = G2.rightCols<3>();
    P.block<3, 3>(6, 6) = P_in.block<3, 3>(6, 6);
    P.block<3, 3>(3, 0) = P12.transpose();
    P.block<3, 3>(6, 0) = P.block<3, 3>(0, 6).transpose();
    P.block<3, 3>(6, 3) = P.block<3, 3>(3, 6).transpose();
    P.diagonal().segment<3>(0) += h * params.q_eta;
    P.diagonal().segment<3>(3) += h * params.q_nu;
    P.diagonal().segment<3>(6) += h * q_b;
    return J;
}

// F X for the low-frequency rows of a 9 x K block X (the cross-covariance with the wave states).
template <int K>
Eigen::Matrix<double, 9, K> low_frequency_transition(const LowFrequencyJacobian& J,
                                                     const Eigen::Matrix<double, 9, K>& X) noexcept {
    Eigen::Matrix<double, 9, K> G;
    G.template topRows<3>() = X.template topRows<3>() + J.a * X.row(2);
    G.template topRows<3>().noalias() += J.F12 * X.template middleRows<3>(3);
    G.template middleRows<3>(3).noalias() = J.F22 * X.template middleRows<3>(3);
    G.template middleRows<3>(3).noalias() += J.F23 * X.template bottomRows<3>();
    G.template bottomRows<3>() = X.template bottomRows<3>();
    return G;
}

// Kalman correction with one scalar sample y of x_i (+ x_j, the wave state, when j >= 0) of
// variance r: with h = e_i (+ e_j), Ph = P h, s = h' P h + r, k = Ph / s, x += k (y - h' x),
// and the Joseph form (S-16) P <- (I - k h') P (I - k h')' + r k k' = P - k Ph' - Ph k' + s k k',
// formed on the upper triangle and mirrored: symmetric and positive semidefinite to round-off
// whatever the spread of P's entries. With a diagonal R, three of these in turn equal the
// batch update (Brown & Hwang 2012, sequential processing) without a matrix inverse.
// `wrap`: heading innovation by ssa. Returns this component's innovation^2 / s.
template <int N>
double correct_scalar(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& P, int i, int j, double y, double r,
                      bool wrap) noexcept {
    Eigen::Matrix<double, N, 1> Ph = P.col(i);  // a copy: P changes below
    if (j >= 0) Ph += P.col(j);
    const double predicted = j >= 0 ? x[i] + x[j] : x[i];
    const double innovation = wrap ? ssa(y - predicted) : y - predicted;
    const double s = (j >= 0 ? Ph[i] + Ph[j] : Ph[i]) + r;
    const Eigen::Matrix<double, N, 1> k = Ph / s;
    x.noalias() += k * innovation;
    for (int c = 0; c < N; ++c) {
        for (int row = 0; row <= c; ++row) {
            const double v = P(row, c) - k[row] * Ph[c] - Ph[row] * k[c] + s * k[row] * k[c];
            P(row, c) = v;
            P(c, row) = v;
        }
    }
    return innovation * innovation / s;
}

// The pose (wave state of axis i at 9 + 2 i + 1 with the wave filter) and velocity corrections;
// status EstimatorInconsistent when a channel's NIS exceeds the bound (S-16).
template <int N>
Status correct(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& P, const Measurement& m,
               const ExtendedKalmanFilterParams& params, double& pose_nis) noexcept {
    const bool waves = N > 9;
    double nis_eta = 0.0, nis_nu = 0.0;
    // A compass's wrapped heading is compared with the continuous estimate through ssa.
    for (int i = 0; i < 3 && m.has_pose; ++i)
        nis_eta += correct_scalar<N>(x, P, i, waves ? 9 + 2 * i + 1 : -1, m.eta[i], params.r_eta[i], i == 2);
    for (int i = 0; i < 3 && m.has_velocity; ++i)
        nis_nu += correct_scalar<N>(x, P, 3 + i, -1, m.nu[i], params.r_nu[i], false);
    if (m.has_pose) pose_nis = nis_eta;
    return (nis_eta > params.nis_bound || nis_nu > params.nis_bound) ? Status::EstimatorInconsistent : Status::Ok;
}

}  // namespace

void ExtendedKalmanFilter::track_pose_interval(const Measurement& m, double h, double& since_pose,
                                               double& interval) const noexcept {
    since_pose = since_pose_ + h;
    interval = pose_interval_;
    if (m.has_pose) {
        interval = std::min(interval, since_pose);
        since_pose = 0.0;
    }
}

Status ExtendedKalmanFilter::update(const Measurement& m, const Vec3& tau, double h, double) noexcept {
    // The q_b this prediction uses: sized (S-17) from the shortest pose interval seen, or
    // from h before the second pose sample; recomputed only when that period changes.
    const double period = std::isfinite(pose_interval_) ? pose_interval_ : h;
    const Vec3 q_b = !sized_ ? params_.q_b : (period == q_b_period_ ? q_b_ : disturbance_noise_for(period));
    const Status s = params_.wave_filter ? update_with_waves(m, tau, h, q_b) : update_low_frequency(m, tau, h, q_b);
    if (s != Status::EstimatorNonFinite) {
        q_b_ = q_b;
        q_b_period_ = period;
    }
    return s;
}

Status ExtendedKalmanFilter::update_low_frequency(const Measurement& m, const Vec3& tau, double h,
                                                  const Vec3& q_b) noexcept {
    Vec9 x;
    Mat9 P;
    predict_low_frequency(model_, params_, q_b, x_, P_, tau, h, x, P);
    double nis = nis_, since_pose, interval;
    const Status s = correct<9>(x, P, m, params_, nis);
    if (!x.allFinite() || !P.allFinite()) return Status::EstimatorNonFinite;
    track_pose_interval(m, h, since_pose, interval);
    x_ = x;
    P_ = P;
    nis_ = nis;
    since_pose_ = since_pose;
    pose_interval_ = interval;
    return s;
}

Status ExtendedKalmanFilter::update_with_waves(const Measurement& m, const Vec3& tau, double h,
                                               const Vec3& q_b) noexcept {
    waves_.discretize(h);  // exact Phi(h), Qd(h) of (S-14), cached for the usual h
    Vec9 x9;
    Mat9 P9;
    const LowFrequencyJacobian J = predict_low_frequency(model_, params_, q_b, xa_.head<9>(), Pa_.topLeftCorner<9, 9>(),
                                                         tau, h, x9, P9);
    // The wave states do not depend on the low-frequency ones: F = diag(F_lf, Phi), so
    // P_lw <- F_lf P_lw Phi' and P_ww <- Phi P_ww Phi' + Qd.
    const Eigen::Matrix<double, 9, 6> G = low_frequency_transition<6>(J, Pa_.topRightCorner<9, 6>());
    Vec15 x;
    Mat15 P;
    x.head<9>() = x9;
    P.topLeftCorner<9, 9>() = P9;
    for (int i = 0; i < 3; ++i) {
        const int wi = 9 + 2 * i;
        const Eigen::Matrix2d& Phi_i = waves_.transition(i);
        x.segment<2>(wi) = Phi_i * xa_.segment<2>(wi);
        P.block<9, 2>(0, wi).noalias() = G.middleCols<2>(2 * i) * Phi_i.transpose();
        for (int j = 0; j <= i; ++j) {
            const int wj = 9 + 2 * j;
            Eigen::Matrix2d B = Phi_i * Pa_.block<2, 2>(wi, wj) * waves_.transition(j).transpose();
            if (i == j) {
                const Eigen::Matrix2d S = 0.5 * (B + B.transpose());  // a copy: B = f(B') would alias
                B = S + waves_.noise(i);
            }
            P.block<2, 2>(wi, wj) = B;
            P.block<2, 2>(wj, wi) = B.transpose();
        }
    }
    P.bottomLeftCorner<6, 9>() = P.topRightCorner<9, 6>().transpose();
    double nis = nis_, since_pose, interval;
    const Status s = correct<15>(x, P, m, params_, nis);
    if (!x.allFinite() || !P.allFinite()) return Status::EstimatorNonFinite;
    track_pose_interval(m, h, since_pose, interval);
    xa_ = x;
    Pa_ = P;
    x_ = x.head<9>();
    P_ = P.topLeftCorner<9, 9>();
    nis_ = nis;
    since_pose_ = since_pose;
    pose_interval_ = interval;
    return s;
}

void ExtendedKalmanFilter::write(EstimatorOutput& out) const noexcept {
    out.eta_hat = x_.segment<3>(0);
    out.nu_hat = x_.segment<3>(3);
    out.d_hat = x_.segment<3>(6);
}

}  // namespace shipbs
