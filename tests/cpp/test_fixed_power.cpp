// FixedPower (the laws' sig^gamma) against long double powl, an independent evaluation with
// 11 more bits, over the whole normal range; and the values std::pow gives for the rest.
#include <doctest/doctest.h>

#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

// |got - truth| in ulps of the double nearest truth.
double ulps(double got, long double truth) {
    const double t = static_cast<double>(truth);
    const double ulp = std::nextafter(t, std::numeric_limits<double>::infinity()) - t;
    return static_cast<double>(std::abs(static_cast<long double>(got) - truth) / ulp);
}

}  // namespace

TEST_CASE("FixedPower is |x|^gamma to 4 ulp over the normal range, no worse at the ends" *
          doctest::test_suite("long_double")) {
    std::mt19937_64 rng(11);
    for (const double gamma : {0.6, 0.5, 0.1, 0.95, 1.0 / 3.0, 0.7316}) {
        const FixedPower power(gamma);
        double worst = 0.0, worst_pow = 0.0, worst_small = 0.0;
        for (int i = 0; i < 200000; ++i) {
            // log-uniform over the normal doubles, every 7th draw in the laws' range 1e-12..1e6
            const double x = i % 7 ? test::log_uniform(rng, 1e-307, 1e307) : test::log_uniform(rng, 1e-12, 1e6);
            const long double truth = std::pow(static_cast<long double>(x), static_cast<long double>(gamma));
            const double e = ulps(power.of_magnitude(x), truth);
            worst = std::max(worst, e);
            worst_pow = std::max(worst_pow, ulps(std::pow(x, gamma), truth));
            if (x < 1e-6) worst_small = std::max(worst_small, e);
        }
        MESSAGE("gamma " << gamma << ": FixedPower " << worst << " ulp (below 1e-6: " << worst_small << "), std::pow "
                         << worst_pow << " ulp");
        CHECK(worst <= 4.0);
    }
}

TEST_CASE("FixedPower is within 4 ulp at the interval edges and powers of two" * doctest::test_suite("long_double")) {
    const FixedPower power(0.6);
    double worst = 0.0;
    for (int e = -1020; e <= 1020; e += 7) {
        for (int j = 0; j <= 256; ++j) {  // m = 1 + j/256 and its neighbours: the table's edges
            const double edge = std::ldexp(1.0 + j / 256.0, e);
            for (const double x : {std::nextafter(edge, 0.0), edge, std::nextafter(edge, 1e308)}) {
                const long double truth = std::pow(static_cast<long double>(x), static_cast<long double>(0.6));
                worst = std::max(worst, ulps(power.of_magnitude(x), truth));
            }
        }
    }
    CHECK(worst <= 4.0);
}

TEST_CASE("FixedPower::sig is odd, 0 at 0, and std::pow's value off the normal range") {
    const FixedPower power(0.6);
    CHECK(power.gamma() == 0.6);
    CHECK(power.sig(0.0) == 0.0);
    CHECK(power.sig(-0.0) == 0.0);
    for (const double x : {1e-3, 0.37, 2.0, 1e5}) {
        CHECK(power.sig(-x) == -power.sig(x));
        CHECK(power.sig(x) == doctest::Approx(std::pow(x, 0.6)).epsilon(1e-15));
    }
    const double tiny = std::numeric_limits<double>::denorm_min() * 12345.0;  // subnormal
    CHECK(power.of_magnitude(tiny) == std::pow(tiny, 0.6));
    CHECK(power.of_magnitude(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
    CHECK(std::isnan(power.sig(std::numeric_limits<double>::quiet_NaN())));
    CHECK(power.sig(-std::numeric_limits<double>::infinity()) == -std::numeric_limits<double>::infinity());
    const Vec3 v = power.sig(Vec3(-8.0, 0.0, 1e-9));
    CHECK(v[0] == -power.of_magnitude(8.0));
    CHECK(v[1] == 0.0);
    CHECK(v[2] == power.of_magnitude(1e-9));
}
