// The ziggurat normal generator: its tables close, its draws have the moments and tail
// mass of N(0, 1), and the stream is reproducible from the seed. (The Kolmogorov-Smirnov
// test against scipy's normal is in tests/test_run_metrics_batch.py.)
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include <shipbs/shipbs.hpp>

using namespace shipbs;

TEST_CASE("ziggurat tables: x[1] = r, every layer has the same area, the top layer closes at 0") {
    const auto& t = ZigguratNormal::tables();
    const auto f = [](double x) { return std::exp(-0.5 * x * x); };
    CHECK(t.x[1] == ZigguratNormal::kR);
    // base strip: rectangle r f(r) plus the tail integral of f beyond r
    const double tail = std::sqrt(kPi / 2.0) * std::erfc(ZigguratNormal::kR / std::sqrt(2.0));
    CHECK(ZigguratNormal::kR * f(ZigguratNormal::kR) + tail == doctest::Approx(ZigguratNormal::kArea).epsilon(1e-9));
    for (int i = 1; i < ZigguratNormal::kLayers - 1; ++i)
        CHECK(t.x[i] * (f(t.x[i + 1]) - f(t.x[i])) == doctest::Approx(ZigguratNormal::kArea).epsilon(1e-9));
    const double top = t.x[ZigguratNormal::kLayers - 1];
    CHECK(top * (1.0 - f(top)) == doctest::Approx(ZigguratNormal::kArea).epsilon(1e-6));
}

TEST_CASE("ziggurat draws: moments and tail mass of N(0, 1)") {
    Xoshiro256pp g(12345);
    ZigguratNormal normal;
    const long n = 2000000;
    double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
    long beyond_r = 0, beyond_1 = 0;
    for (long i = 0; i < n; ++i) {
        const double x = normal(g);
        s1 += x;
        s2 += x * x;
        s3 += x * x * x;
        s4 += x * x * x * x;
        beyond_r += std::abs(x) > ZigguratNormal::kR;
        beyond_1 += std::abs(x) > 1.0;
    }
    const double dn = static_cast<double>(n);
    // tolerances: 5 standard errors of each estimate under N(0, 1)
    CHECK(std::abs(s1 / dn) < 5.0 / std::sqrt(dn));
    CHECK(std::abs(s2 / dn - 1.0) < 5.0 * std::sqrt(2.0 / dn));
    CHECK(std::abs(s3 / dn) < 5.0 * std::sqrt(15.0 / dn));
    CHECK(std::abs(s4 / dn - 3.0) < 5.0 * std::sqrt(96.0 / dn));
    const double p_r = std::erfc(ZigguratNormal::kR / std::sqrt(2.0)), p_1 = std::erfc(1.0 / std::sqrt(2.0));
    CHECK(std::abs(static_cast<double>(beyond_r) / dn - p_r) <
          5.0 * std::sqrt(p_r / dn));  // the tail branch is exercised
    CHECK(std::abs(static_cast<double>(beyond_1) / dn - p_1) < 5.0 * std::sqrt(p_1 * (1 - p_1) / dn));
}

TEST_CASE("xoshiro256++: the same seed repeats the stream, another seed does not; reseeding restarts") {
    Xoshiro256pp a(7), b(7), c(8);
    std::vector<std::uint64_t> first;
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t x = a();
        first.push_back(x);
        CHECK(x == b());
        differs |= x != c();
    }
    CHECK(differs);
    a.seed(7);
    for (int i = 0; i < 1000; ++i) CHECK(a() == first[static_cast<std::size_t>(i)]);
    for (int i = 0; i < 1000; ++i) {
        const double u = a.uniform_open();
        CHECK(u > 0.0);
        CHECK(u < 1.0);
    }
}
