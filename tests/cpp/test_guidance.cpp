// LOS / ILOS / ALOS guidance and the feedback references (SPEC §13), against hand
// computations of the guidance laws.
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace shipbs;

static LosGuidanceParams diagonal_leg(LosMethod method) {
    LosGuidanceParams p;
    p.waypoints = {{0.0, 0.0, 0.15}, {10.0, 10.0, 0.15}, {10.0, 20.0, 0.1}};
    p.method = method;
    p.lookahead = 2.0;
    p.kappa = 0.5;
    p.gamma = 0.01;
    p.acceptance_radius = 0.5;
    return p;
}

TEST_CASE("LOS: heading from the cross-track error and the path angle, by hand") {
    LosGuidance g(diagonal_leg(LosMethod::Los));
    GuidanceCommand c;
    // A point 1 m to starboard (right, looking along the leg) of the 45-degree leg.
    const double x = 3.0 + std::sqrt(0.5), y = 3.0 - std::sqrt(0.5);
    REQUIRE(g.step(x, y, 0.1, c) == Status::Ok);
    CHECK(c.path_angle == doctest::Approx(kPi / 4.0));
    CHECK(c.cross_track == doctest::Approx(-1.0));
    CHECK(c.along_track == doctest::Approx(3.0 * std::sqrt(2.0)));
    CHECK(c.heading == doctest::Approx(kPi / 4.0 - std::atan(-1.0 / 2.0)));
    CHECK(c.speed == 0.15);
    CHECK(c.leg == 0);
}

TEST_CASE("ILOS and ALOS integrate their states as the laws say") {
    const double h = 0.1, e = 0.4, D = 2.0;
    GuidanceCommand c;
    {
        LosGuidance g(diagonal_leg(LosMethod::Ilos));
        double y_int = 0.0;
        for (int k = 0; k < 5; ++k) {
            // (x, y) = s t + e n with t = (1, 1)/sqrt2, n = (-1, 1)/sqrt2 (cross-track +e).
            const double s = 2.0 + k;
            g.step((s - e) / std::sqrt(2.0), (s + e) / std::sqrt(2.0), h, c);
            const double ei = e + 0.5 * y_int;
            CHECK(c.cross_track == doctest::Approx(e));
            CHECK(c.heading == doctest::Approx(kPi / 4.0 - std::atan(ei / D)));
            y_int += h * D * e / (D * D + ei * ei);
        }
        CHECK(g.integral_state() == doctest::Approx(y_int));
    }
    {
        LosGuidance g(diagonal_leg(LosMethod::Alos));
        double beta = 0.0;
        for (int k = 0; k < 5; ++k) {
            const double s = 2.0 + k;
            g.step((s - e) / std::sqrt(2.0), (s + e) / std::sqrt(2.0), h, c);
            CHECK(c.heading == doctest::Approx(kPi / 4.0 - beta - std::atan(e / D)));
            beta += h * 0.01 * D * e / std::sqrt(D * D + e * e);
        }
        CHECK(g.integral_state() == doctest::Approx(beta));
    }
}

TEST_CASE("waypoint switching: circle of acceptance, along-track, and the end of the route") {
    LosGuidanceParams p = diagonal_leg(LosMethod::Los);
    p.along_track_switching = false;
    LosGuidance g(p);
    GuidanceCommand c;
    g.step(9.0, 9.0, 0.1, c);  // 1.41 m from waypoint 1: still leg 0
    CHECK(c.leg == 0);
    g.step(9.8, 9.9, 0.1, c);  // inside 0.5 m
    CHECK(c.leg == 1);
    CHECK(c.path_angle == doctest::Approx(kPi / 2.0));
    p.along_track_switching = true;
    LosGuidance g2(p);
    g2.step(11.0, 9.0, 0.1, c);  // 1.4 m off the waypoint but past it along the leg
    CHECK(c.leg == 1);
    g2.step(10.0, 19.8, 0.1, c);
    CHECK(c.finished);
    CHECK(c.speed == 0.0);
    const GuidanceCommand before = c;
    CHECK(g2.step(std::nan(""), 1.0, 0.1, c) == Status::NonFiniteInput);
    CHECK(c.heading == before.heading);
    CHECK(g2.step(1.0, 1.0, 0.0, c) == Status::InvalidTimeStep);
    p.lookahead = 0.0;
    CHECK(check(p).parameter == "lookahead");
}

TEST_CASE("path-following reference: heading and speed through the model, position as measured") {
    ReferenceModelParams m;
    const double h = 0.05;
    PathFollowingReference ref(diagonal_leg(LosMethod::Los), m, h);
    ref.reset(Vec3(0.0, 0.0, 0.0));
    ThirdOrderReferenceModel model(m, h);  // the same model, fed by hand
    model.reset(Vec3::Zero());
    ReferenceSample s;
    LosGuidance g(diagonal_leg(LosMethod::Los));
    GuidanceCommand c;
    for (int k = 0; k < 400; ++k) {
        const Vec3 eta(0.01 * k, 0.02 * k, 0.3);
        REQUIRE(ref.update(k * h, eta, s) == Status::Ok);
        g.step(eta[0], eta[1], h, c);
        const ReferenceSample& o = model.output();
        CHECK(s.eta[0] == eta[0]);
        CHECK(s.eta[1] == eta[1]);
        CHECK(s.eta[2] == doctest::Approx(o.eta[2]));
        CHECK(s.eta_dot[0] == doctest::Approx(o.eta[0] * std::cos(o.eta[2])));
        CHECK(s.eta_dot[1] == doctest::Approx(o.eta[0] * std::sin(o.eta[2])));
        CHECK(s.eta_ddot[2] == doctest::Approx(o.eta_ddot[2]));
        model.step(Vec3(c.speed, 0.0, c.heading));
    }
    CHECK(s.eta_dot.head<2>().norm() == doctest::Approx(0.15).epsilon(0.02));  // the leg speed reached
}

TEST_CASE("path-following reference, virtual target: starts in the vessel's state and integrates eta_d'") {
    ReferenceModelParams m;
    const double h = 0.05;
    PathFollowingReference ref(diagonal_leg(LosMethod::Los), m, h, PathPosition::VirtualTarget);
    const Vec3 eta0(0.3, -0.2, 0.4), nu0(0.05, -0.02, 0.0);
    ref.reset(eta0);
    ReferenceSample s, prev;
    REQUIRE(ref.update(0.0, eta0, nu0, s) == Status::Ok);
    // z1 = 0 and z1' = R nu - eta_d' = 0 in x, y at the start (by hand: R(0.4) nu0)
    CHECK(s.eta.head<2>() == eta0.head<2>());
    CHECK(s.eta_dot[0] == doctest::Approx(std::cos(0.4) * 0.05 + std::sin(0.4) * 0.02).epsilon(1e-12));
    CHECK(s.eta_dot[1] == doctest::Approx(std::sin(0.4) * 0.05 - std::cos(0.4) * 0.02).epsilon(1e-12));
    CHECK(s.eta_ddot[0] == doctest::Approx(-m.omega[0] * s.eta_dot[0]).epsilon(1e-12));  // U_d' = 0 at rest
    Vec3 sum = eta0;  // trapezoidal sum of eta_d', by hand
    double worst_derivative = 0.0;
    for (int k = 1; k < 2000; ++k) {
        prev = s;
        // The "vessel" sails exactly on the target (perfect tracking): the guidance then steers
        // the target itself onto the path.
        REQUIRE(ref.update(k * h, s.eta, Vec3::Zero(), s) == Status::Ok);
        sum.head<2>() += 0.5 * h * (prev.eta_dot.head<2>() + s.eta_dot.head<2>());
        CHECK(s.eta[0] == doctest::Approx(sum[0]).epsilon(1e-12));
        CHECK(s.eta[1] == doctest::Approx(sum[1]).epsilon(1e-12));
        // central difference of eta_d' against eta_d'' (O(h^2))
        worst_derivative = std::max(
            worst_derivative,
            ((s.eta_dot - prev.eta_dot) / h - 0.5 * (s.eta_ddot + prev.eta_ddot)).head<2>().cwiseAbs().maxCoeff());
    }
    CHECK(worst_derivative < 1e-3);
    // On the diagonal leg (y = x) after 100 s: the target is on the path, at the leg speed.
    CHECK(std::abs(s.eta[1] - s.eta[0]) / std::sqrt(2.0) < 1e-3);
    CHECK(s.eta_dot.head<2>().norm() == doctest::Approx(0.15).epsilon(0.01));
    // A measured velocity that is not finite: the last reference, NonFiniteInput, no state change.
    const ReferenceSample before = s;
    CHECK(ref.update(2000 * h, s.eta, Vec3(std::nan(""), 0.0, 0.0), s) == Status::NonFiniteInput);
    CHECK(s.eta == before.eta);
    CHECK_THROWS_AS(PathFollowingReference(diagonal_leg(LosMethod::Los), m, h, static_cast<PathPosition>(7)),
                    InvalidParameter);
}

TEST_CASE("set-point reference: the schedule switches the model input at the given times") {
    ReferenceModelParams m;
    const double h = 0.1;
    SetpointReference ref({10.0, 50.0}, {Vec3(1.0, 2.0, 0.5), Vec3(0.0, 0.0, 0.0)}, m, h);
    ref.reset(Vec3(0.5, 0.5, 0.0));
    ReferenceSample s;
    for (int k = 0; k <= 100; ++k) ref.update(k * h, Vec3::Zero(), s);
    CHECK(s.eta == Vec3(0.5, 0.5, 0.0));  // before 10 s: held at eta0
    for (int k = 101; k < 500; ++k) ref.update(k * h, Vec3::Zero(), s);
    CHECK(s.eta[0] == doctest::Approx(1.0).epsilon(2e-3));
    CHECK_THROWS_AS(SetpointReference({1.0, 1.0}, {Vec3::Zero(), Vec3::Zero()}, m, h), InvalidParameter);
}
