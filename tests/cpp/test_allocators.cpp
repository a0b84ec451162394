// The allocator registry (actuation/allocators.hpp) is consistent: each registered kind is
// named by to_string, built by Allocator as itself and selected by ActuatorSystemParams; an
// unregistered value is "unknown" and refused as "allocator". And the "pseudo_inverse"
// allocator against its definition written out here by hand (Fossen 2021 (11.38) by normal
// equations on B W^-1 B', then the clip), independent of its code.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <random>
#include <set>
#include <string>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("every registered allocator is named, built and selected from its registration line") {
    const AllocationParams p = allocation_params(CyberShip2Actuators());
    std::set<std::string> names;
    std::set<int> codes;
    for (const AllocatorKind kind : kAllocatorKinds) {
        const std::string name = to_string(kind);
        CAPTURE(name);
        CHECK(names.insert(name).second);  // names and codes unique
        CHECK(codes.insert(static_cast<int>(kind)).second);
        CHECK(name != "unknown");
        CHECK(is_registered(kind));
        const Allocator a(kind, p);
        CHECK(a.kind() == kind);
        CHECK(a.params().B == p.B);
        ActuatorSystemParams sp;
        sp.allocator = kind;
        CHECK(check(sp).ok());
        CHECK(ActuatorSystem(sp).allocator().kind() == kind);
    }
    CHECK(names.size() == std::size(kAllocatorKinds));
    CHECK(ActuatorSystemParams{}.allocator == AllocatorKind::BoxQp);  // the default
    CHECK(Allocator(AllocatorKind::BoxQp, p).get_if<ThrustAllocator>() != nullptr);
    CHECK(Allocator(AllocatorKind::PseudoInverse, p).get_if<PseudoInverseAllocator>() != nullptr);

    const auto unknown = static_cast<AllocatorKind>(97);
    CHECK(std::string(to_string(unknown)) == "unknown");
    CHECK_FALSE(is_registered(unknown));
    ActuatorSystemParams bad;
    bad.allocator = unknown;
    CHECK(check(bad).parameter == "actuators.allocator");
    CHECK_THROWS_WITH_AS(Allocator(unknown, p), doctest::Contains("allocator"), InvalidParameter);
    CHECK_THROWS_AS(ActuatorSystem{bad}, InvalidParameter);
    AllocationParams rank2 = p;
    rank2.B.row(2) = rank2.B.row(1);
    for (const AllocatorKind kind : kAllocatorKinds)
        CHECK_THROWS_WITH_AS(Allocator(kind, rank2), doctest::Contains("B"), InvalidParameter);
}

TEST_CASE("pseudo_inverse: clamp(W^-1 B' (B W^-1 B')^-1 tau), Ok exactly when B f = tau") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> w(0.2, 5.0), t(-4.0, 4.0), b(0.3, 3.0);
    int ok = 0, short_of = 0;
    for (int n = 0; n < 500; ++n) {
        const AllocationParams p = allocation_params(CyberShip2Actuators(),
                                                     Vec5(w(rng), w(rng), w(rng), w(rng), w(rng)), Vec3::Ones());
        const PseudoInverseAllocator a(p);
        // The reference: solve (B W^-1 B') y = tau, f = W^-1 B' y, then clip.
        const Eigen::Matrix<double, 5, 5> w_inv = p.effort_weight.cwiseInverse().asDiagonal();
        const Eigen::Matrix3d normal = p.B * w_inv * p.B.transpose();
        const Vec3 tau(t(rng), t(rng), t(rng));
        const Vec5 unclipped = w_inv * p.B.transpose() * normal.ldlt().solve(tau);
        const Vec5 upper(b(rng), b(rng), b(rng), b(rng), b(rng)), lower = -upper;
        Vec5 clipped = unclipped;
        bool clipped_any = false;
        for (int i = 0; i < 5; ++i) {
            if (clipped[i] > upper[i]) clipped[i] = upper[i], clipped_any = true;
            if (clipped[i] < lower[i]) clipped[i] = lower[i], clipped_any = true;
        }
        AllocationResult r;
        const Status s = a.allocate(tau, lower, upper, r);
        CHECK((r.f - clipped).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + unclipped.cwiseAbs().maxCoeff()));
        CHECK((r.tau - p.B * clipped).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + tau.cwiseAbs().maxCoeff()));
        CHECK((a.pseudo_inverse(tau) - unclipped).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + unclipped.norm()));
        // Without a clip B f = tau; with one it falls short (the clip moves f off the solution
        // set of B f = tau in these draws: five forces, three equations, random bounds).
        CHECK(s == (clipped_any ? Status::Unattainable : Status::Ok));
        CHECK(r.iterations == 0);
        ok += s == Status::Ok;
        short_of += s == Status::Unattainable;
    }
    CHECK(ok > 50);  // both cases are exercised
    CHECK(short_of > 50);
}

TEST_CASE("pseudo_inverse: bad demand or bounds give the shared statuses, f = clamp(0)") {
    const PseudoInverseAllocator a(allocation_params(CyberShip2Actuators()));
    AllocationResult r;
    Vec5 lo = Vec5::Constant(0.5), hi = Vec5::Constant(2.0);
    CHECK(a.allocate(Vec3(0, std::nan(""), 0), lo, hi, r) == Status::NonFiniteInput);
    CHECK(r.f == lo);
    lo[1] = 3.0;
    CHECK(a.allocate(Vec3::Zero(), lo, hi, r) == Status::InvalidActuatorBounds);
    CHECK(r.f.isZero());
}
