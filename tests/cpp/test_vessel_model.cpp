// Vessel model (1), SPEC §2: C(nu) properties, the derivative against a hand
// computation, and the presets' values.
#include <doctest/doctest.h>

#include <Eigen/LU>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("C(nu) is skew-symmetric and nu'C(nu)nu = 0 for random nu (SPEC §2)") {
    std::mt19937_64 rng(1);
    for (const VesselParams& p : {cybership2(), cybership2_skjetne2004()}) {
        const VesselModel model(p);
        for (int trial = 0; trial < 1000; ++trial) {
            const Vec3 nu = test::uniform3(rng, -3.0, 3.0);
            const Mat3 C = model.C(nu);
            CHECK((C + C.transpose()).cwiseAbs().maxCoeff() == 0.0);
            CHECK(std::abs(nu.dot(C * nu)) <= 1e-12 * (1.0 + nu.squaredNorm() * p.M.norm()));
        }
    }
    // A general SPD M (nonzero m12, m13): C stays skew-symmetric and power-free.
    for (int trial = 0; trial < 200; ++trial) {
        VesselParams p;
        p.M = test::random_spd(rng, 1.0, 50.0);
        const VesselModel model(p);
        const Vec3 nu = test::uniform3(rng, -3.0, 3.0);
        const Mat3 C = model.C(nu);
        CHECK((C + C.transpose()).cwiseAbs().maxCoeff() == 0.0);
        CHECK(std::abs(nu.dot(C * nu)) <= 1e-12 * (1.0 + nu.squaredNorm() * p.M.norm()));
    }
}

TEST_CASE("C(nu) has the SPEC §2 entries for CyberShip II") {
    const VesselModel model(cybership2());
    const double u = 0.7, v = -0.3, r = 0.2;
    const Mat3 C = model.C(Vec3(u, v, r));
    const double a = 33.8 * v + 1.0115 * r, b = 25.8 * u;  // m22 v + m23 r, m11 u
    Mat3 expected;
    expected << 0, 0, -a, 0, 0, b, a, -b, 0;
    CHECK((C - expected).cwiseAbs().maxCoeff() <= 1e-14);
}

TEST_CASE("dynamics (1) against a hand computation") {
    const VesselModel model(cybership2());
    const double u = 0.5, v = -0.2, r = 0.1, psi = 0.3;
    const Vec3 eta(1.0, 2.0, psi), nu(u, v, r), tau(4.0, -1.5, 0.8), d(1.0, 0.5, -0.25);

    // D entries from the SPEC §2 table, evaluated by hand: |u| = 0.5, |v| = 0.2, |r| = 0.1.
    const double d11 = 0.72253 + 1.32742 * 0.5 + 5.86643 * 0.25;
    const double d22 = 0.88965 + 36.47287 * 0.2 + 0.805 * 0.1;
    const double d23 = 7.250 + 0.845 * 0.2 + 3.450 * 0.1;
    const double d32 = -0.03130 - 3.95645 * 0.2 - 0.130 * 0.1;
    const double d33 = 1.900 - 0.080 * 0.2 + 0.750 * 0.1;
    // C nu: [-(m22 v + m23 r) r, m11 u r, (m22 v + m23 r) u - m11 u v].
    const double a = 33.8 * v + 1.0115 * r;
    const Vec3 c_nu(-a * r, 25.8 * u * r, a * u - 25.8 * u * v);
    const Vec3 d_nu(d11 * u, d22 * v + d23 * r, d32 * v + d33 * r);
    const Vec3 rhs = tau + d - c_nu - d_nu;
    // Solve M nu_dot = rhs by Cramer's rule on the sway-yaw block (M is block diagonal).
    const double m22 = 33.8, m23 = 1.0115, m33 = 2.76, det = m22 * m33 - m23 * m23;
    const Vec3 nu_dot_expected(rhs[0] / 25.8, (m33 * rhs[1] - m23 * rhs[2]) / det, (m22 * rhs[2] - m23 * rhs[1]) / det);
    const Vec3 eta_dot_expected(u * std::cos(psi) - v * std::sin(psi), u * std::sin(psi) + v * std::cos(psi), r);

    const StateDerivative x_dot = model.dynamics(eta, nu, tau, d);
    CHECK((x_dot.eta_dot - eta_dot_expected).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK((x_dot.nu_dot - nu_dot_expected).cwiseAbs().maxCoeff() <= 1e-13);
    CHECK((model.D(nu) * nu - d_nu).cwiseAbs().maxCoeff() <= 1e-13);
    CHECK((model.coriolis_damping_force(nu) - (c_nu + d_nu)).cwiseAbs().maxCoeff() <= 1e-13);
}

TEST_CASE("presets carry the SPEC §2 values") {
    const VesselParams p = cybership2();
    Mat3 M;
    M << 25.8, 0, 0, 0, 33.8, 1.0115, 0, 1.0115, 2.76;
    CHECK(p.M == M);
    // m = 23.8, Iz = 1.76, added mass Xu' = -2, Yv' = -10, Nr' = -1.
    CHECK(p.M(0, 0) == doctest::Approx(23.8 + 2.0));
    CHECK(p.M(1, 1) == doctest::Approx(23.8 + 10.0));
    CHECK(p.M(2, 2) == doctest::Approx(1.76 + 1.0));
    CHECK(p.damping.d11.c0 == 0.72253);
    CHECK(p.damping.d11.abs_u == 1.32742);
    CHECK(p.damping.d11.u2 == 5.86643);
    CHECK(p.damping.d22.c0 == 0.88965);
    CHECK(p.damping.d22.abs_v == 36.47287);
    CHECK(p.damping.d22.abs_r == 0.805);
    CHECK(p.damping.d23.c0 == 7.250);
    CHECK(p.damping.d23.abs_v == 0.845);
    CHECK(p.damping.d23.abs_r == 3.450);
    CHECK(p.damping.d32.c0 == -0.03130);
    CHECK(p.damping.d32.abs_v == -3.95645);
    CHECK(p.damping.d32.abs_r == -0.130);
    CHECK(p.damping.d33.c0 == 1.900);
    CHECK(p.damping.d33.abs_v == -0.080);
    CHECK(p.damping.d33.abs_r == 0.750);

    const VesselParams s = cybership2_skjetne2004();
    CHECK(s.M(1, 2) == doctest::Approx(23.8 * 0.046));
    CHECK(s.M(2, 1) == s.M(1, 2));
    CHECK(s.M(0, 0) == 25.8);
    CHECK(s.damping.d22.abs_v == p.damping.d22.abs_v);

    const VesselModel model(p);
    CHECK((model.M_inv() * p.M - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-14);
    Mat3 D0;  // D(0) holds only the constant terms
    D0 << 0.72253, 0, 0, 0, 0.88965, 7.250, 0, -0.03130, 1.900;
    CHECK((model.D(Vec3::Zero()) - D0).cwiseAbs().maxCoeff() == 0.0);
}
