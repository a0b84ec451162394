#include "shipbs/kalman_filter.hpp"

#include <Eigen/LU>

#include "shipbs/math.hpp"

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

ExtendedKalmanFilter::ExtendedKalmanFilter(const VesselModel& model, const ExtendedKalmanFilterParams& params)
    : StateEstimator(model), params_(params) {
    check(params).throw_if_invalid();
}

void ExtendedKalmanFilter::initialize(const Measurement& m) noexcept {
    x_.setZero();
    x_.segment<3>(0) = m.eta;
    if (m.has_velocity) x_.segment<3>(3) = m.nu;
    P_.setZero();
    P_.diagonal() << params_.p0_eta, params_.p0_nu, params_.p0_b;
}

// One Kalman correction with a 3-component sample of the block at `offset` (H = [0 I 0]).
static void correct(Vec9& x, Mat9& P, int offset, const Vec3& innovation, const Vec3& variance) noexcept {
    Mat3 S = P.block<3, 3>(offset, offset);
    S.diagonal() += variance;
    const Eigen::Matrix<double, 9, 3> PHt = P.middleCols<3>(offset);
    const Eigen::Matrix<double, 9, 3> K = PHt * S.inverse();  // 3x3 inverse: closed form in Eigen
    x.noalias() += K * innovation;
    P.noalias() -= K * PHt.transpose();
    P = 0.5 * (P + P.transpose()).eval();  // keep it symmetric against rounding
}

bool ExtendedKalmanFilter::update(const Measurement& m, const Vec3& tau, double h, double) noexcept {
    const Mat3& M_inv = model_.M_inv();
    const Vec3 eta = x_.segment<3>(0), nu = x_.segment<3>(3), b = x_.segment<3>(6);
    const Mat3 R = rotation(eta[2]);
    // Mean: forward Euler of the model.
    Vec9 x;
    x.segment<3>(0) = eta + h * (R * nu);
    x.segment<3>(3) = nu + h * (M_inv * (tau + b - model_.coriolis_damping_force(nu)));
    x.segment<3>(6) = b;
    // F = I + h A:  A = [[0, dR/dpsi nu e3', R], [0, -M^-1 J, M^-1], [0, 0, 0]].
    Mat9 F = Mat9::Identity();
    const Vec3 dR_nu(-std::sin(eta[2]) * nu[0] - std::cos(eta[2]) * nu[1],
                     std::cos(eta[2]) * nu[0] - std::sin(eta[2]) * nu[1], 0.0);
    F.block<3, 1>(0, 2) += h * dR_nu;
    F.block<3, 3>(0, 3) = h * R;
    F.block<3, 3>(3, 3) -= h * (M_inv * coriolis_damping_jacobian(model_, nu));
    F.block<3, 3>(3, 6) = h * M_inv;
    Mat9 P;
    P.noalias() = F * P_ * F.transpose();
    P.diagonal().segment<3>(0) += h * params_.q_eta;
    P.diagonal().segment<3>(3) += h * params_.q_nu;
    P.diagonal().segment<3>(6) += h * params_.q_b;
    if (m.has_pose) {
        Vec3 e = m.eta - x.segment<3>(0);
        e[2] = ssa(e[2]);  // a compass's wrapped heading against the continuous estimate
        correct(x, P, 0, e, params_.r_eta);
    }
    if (m.has_velocity) correct(x, P, 3, m.nu - x.segment<3>(3), params_.r_nu);
    if (!x.allFinite() || !P.allFinite()) return false;
    x_ = x;
    P_ = P;
    return true;
}

void ExtendedKalmanFilter::write(EstimatorOutput& out) const noexcept {
    out.eta_hat = x_.segment<3>(0);
    out.nu_hat = x_.segment<3>(3);
    out.d_hat = x_.segment<3>(6);
}

}  // namespace shipbs
