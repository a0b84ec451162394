// CyberShip II's actuator model against hand-computed values (SPEC §12) and the
// consistency of its inverse with its forward map.
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("forward map: thrust, lift and tau by hand") {
    const CyberShip2Actuators a;
    const Vec3 nu(0.2, 0.0, 0.0);
    ActuatorCommand u;
    u << 20.0, -10.0, 0.2, -0.1, 50.0;
    const Vec5 f = a.forces(u, nu);
    CHECK(f[0] == doctest::Approx(3.65034e-3 * 400.0));
    CHECK(f[1] == doctest::Approx(-5.10256e-3 * 100.0));
    const double q1 = 0.04 + 0.1 * f[0], q2 = 0.04;  // reverse thrust: no wash
    CHECK(f[2] == doctest::Approx((6.43306 * 0.2 - 5.83594 * 0.04) * q1));
    CHECK(f[3] == doctest::Approx((6.43306 * -0.1 + 5.83594 * 0.01) * q2));
    CHECK(f[4] == doctest::Approx(1.56822e-4 * 2500.0));
    const Vec3 tau = a.tau(u, nu);
    CHECK(tau[0] == doctest::Approx(f[0] + f[1]));
    CHECK(tau[1] == doctest::Approx(f[2] + f[3] + f[4]));
    CHECK(tau[2] == doctest::Approx(0.078 * f[0] - 0.078 * f[1] - 0.549 * (f[2] + f[3]) + 0.466 * f[4]));
}

TEST_CASE("inverse map: commands reproduce any reachable force, limits respected") {
    const CyberShip2Actuators a;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 500; ++k) {
        const Vec3 nu(0.4 * (u01(rng) - 0.3), 0.0, 0.0);
        ActuatorCommand u0;
        u0 << 30.0 * (u01(rng) - 0.5), 30.0 * (u01(rng) - 0.5), 0.5 * (u01(rng) - 0.5), 0.5 * (u01(rng) - 0.5),
            100.0 * (u01(rng) - 0.5);
        const double h = 0.01;
        // A target inside the propeller/tunnel bounds, with the rudders' target for its own inflow.
        const ForceBounds b = a.force_bounds(u0, nu, h);
        Vec5 target;
        for (int i = 0; i < 5; ++i) target[i] = b.lower[i] + u01(rng) * (b.upper[i] - b.lower[i]);
        const ActuatorCommand u = a.commands(target, nu, u0, h);
        const Vec5 f = a.forces(u, nu);
        CHECK(f[0] == doctest::Approx(target[0]).epsilon(1e-9));
        CHECK(f[1] == doctest::Approx(target[1]).epsilon(1e-9));
        CHECK(f[4] == doctest::Approx(target[4]).epsilon(1e-9));
        for (int i = 0; i < 5; ++i) {
            const double rate = i < 2 ? a.params().propeller_acceleration_max
                                      : (i < 4 ? a.params().rudder_rate_max : a.params().tunnel_acceleration_max);
            CHECK(std::abs(u[i] - u0[i]) <= rate * h * (1 + 1e-12));
        }
        CHECK(std::abs(u[2]) <= a.rudder_angle_effective_max());
        CHECK(std::abs(u[0]) <= a.params().propeller_speed_max);
        CHECK(std::abs(u[4]) <= a.params().tunnel_speed_max);
    }
}

TEST_CASE("rudder inverse: lift at the inflow of the new thrust is reproduced") {
    const CyberShip2Actuators a;
    const Vec3 nu(0.3, 0.0, 0.0);
    ActuatorCommand u0 = ActuatorCommand::Zero();
    u0[0] = u0[1] = 20.0;
    Vec5 target = a.forces(u0, nu);
    target[2] = 0.05, target[3] = -0.03;
    const ActuatorCommand u = a.commands(target, nu, u0, 1.0);  // h large: no rate limit
    const Vec5 f = a.forces(u, nu);
    CHECK(f[2] == doctest::Approx(0.05).epsilon(1e-12));
    CHECK(f[3] == doctest::Approx(-0.03).epsilon(1e-12));
}

TEST_CASE("published and derived limits give the documented envelope") {
    const CyberShip2Actuators a;
    const double n = 2000.0 / 60.0;
    CHECK(3.65034e-3 * n * n == doctest::Approx(4.056).epsilon(1e-3));                  // +4.1 N per propeller
    CHECK(5.10256e-3 * n * n == doctest::Approx(5.670).epsilon(1e-3));                  // -5.7 N
    CHECK(a.rudder_angle_effective_max() == doctest::Approx(6.43306 / (2 * 5.83594)));  // 31.6 deg < 35 deg
    CyberShip2ActuatorParams p;
    p.tunnel_speed_max = -1.0;
    CHECK(check(p).parameter == "tunnel_speed_max");
}
