// Seeded randomized property test: random parameters (valid or not),
// states, references, inputs and sample periods, including NaN, +-inf and huge
// values. Property: construction either succeeds or throws InvalidParameter;
// every step returns a known status with a finite tau within the magnitude limits,
// and tau_demand is finite whenever the status is not an error. Never a crash.
// Case count: --property-cases=N or SHIPBS_PROPERTY_CASES=N (default 300).
#include <doctest/doctest.h>

#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Mostly ordinary values of the given size, sometimes a garbage value.
double value(std::mt19937_64& rng, double size) {
    const int pick = std::uniform_int_distribution<int>(0, 299)(rng);  // ~2 % garbage
    switch (pick) {
        case 0: return kNaN;
        case 1: return kInf;
        case 2: return -kInf;
        case 3: return 1e300;
        case 4: return -1e300;
        case 5: return 0.0;
        case 6: return 1e-300;
        default: return test::uniform(rng, -size, size);
    }
}
Vec3 value3(std::mt19937_64& rng, double size) { return Vec3(value(rng, size), value(rng, size), value(rng, size)); }

// A gain: usually valid (log-uniform), sometimes invalid.
Vec3 gain(std::mt19937_64& rng, double lo, double hi) {
    Vec3 g = test::log_uniform3(rng, lo, hi);
    if (std::uniform_int_distribution<int>(0, 29)(rng) == 0) g[rng() % 3] = value(rng, 1.0) - 2.0;
    return g;
}

Discretization disc(std::mt19937_64& rng) { return (rng() % 2) ? Discretization::Implicit : Discretization::Explicit; }

}  // namespace

TEST_CASE("property: random parameters, states and inputs give a status and a finite tau, never a crash") {
    const long cases = test::property_cases(300);
    std::mt19937_64 rng(20240601);
    long constructed = 0, rejected = 0, steps = 0, errors = 0, bad = 0;
    long counts[7] = {0, 0, 0, 0, 0, 0, 0};
    for (long c = 0; c < cases; ++c) {
        ControllerParams p;
        p.k1 = gain(rng, 1e-3, 10.0);
        p.k2 = gain(rng, 1e-1, 1e3);
        p.s1 = gain(rng, 1e-2, 100.0);
        p.s2 = gain(rng, 1e-2, 100.0);
        p.gamma = (rng() % 30) ? test::uniform(rng, 0.01, 0.99) : value(rng, 2.0);
        p.rho1 = gain(rng, 1e-2, 100.0);
        p.rho2 = gain(rng, 1e-2, 100.0);
        p.observer.kappa1 = gain(rng, 1.0, 100.0);
        p.observer.kappa2 = gain(rng, 0.1, 100.0);
        p.observer.discretization = disc(rng);
        p.filter.l1 = gain(rng, 1.0, 1e3);
        p.filter.l2 = gain(rng, 1.0, 1e5);
        p.filter.discretization = disc(rng);
        p.compensator_discretization = disc(rng);
        if (rng() % 2) p.limits.magnitude = gain(rng, 1.0, 500.0);
        if (rng() % 3 == 0) p.limits.rate = gain(rng, 1.0, 1e4);
        p.use_true_disturbance = rng() % 5 == 0;
        VesselParams vp = cybership2();
        if (rng() % 4 == 0) vp.M = test::random_spd(rng, 0.5, 50.0);
        if (rng() % 20 == 0) vp.M(0, 1) = value(rng, 5.0);  // likely non-symmetric

        const ControllerKind kind = static_cast<ControllerKind>(rng() % 4);
        std::unique_ptr<Controller> controller;
        try {
            const VesselModel model(vp);
            controller = make_controller(kind, model, p);
            ++constructed;
        } catch (const InvalidParameter& e) {
            ++rejected;
            CHECK_FALSE(e.parameter().empty());
            continue;
        }
        controller->reset(rng() % 2 ? Vec3::Zero() : test::uniform3(rng, -10.0, 10.0));
        const double h0 = test::log_uniform(rng, 1e-4, 1e-1);
        ControllerOutput out;
        for (int k = 0; k < 30; ++k) {
            ControlInput in;
            in.eta = value3(rng, 10.0);
            in.nu = value3(rng, 3.0);
            in.reference.eta = value3(rng, 10.0);
            in.reference.eta_dot = value3(rng, 1.0);
            in.reference.eta_ddot = value3(rng, 0.1);
            in.d_true = value3(rng, 50.0);
            const double h = (rng() % 20) ? h0 : value(rng, 0.1);
            const Status s = controller->step(in, h, out);
            ++steps;
            const int code = static_cast<int>(s);
            const bool known = code >= -5 && code <= 1;
            if (known) ++counts[code + 5];
            const bool tau_ok = out.tau.allFinite() && out.status == s && out.tau == controller->last_tau() &&
                                (out.tau.cwiseAbs() - p.limits.magnitude).maxCoeff() <= 0.0;
            const bool demand_ok = is_error(s) || out.tau_demand.allFinite();
            errors += is_error(s);
            if (!(known && tau_ok && demand_ok)) {
                ++bad;
                CAPTURE(c);
                CAPTURE(k);
                CAPTURE(code);
                FAIL_CHECK("property violated");
            }
        }
    }
    MESSAGE("property: ", cases, " cases, ", constructed, " constructed, ", rejected, " rejected, ", steps, " steps (",
            errors, " with an error status); statuses InvalidArgument ", counts[0], ", TimeStepTooLarge ", counts[1],
            ", InvalidTimeStep ", counts[2], ", NonFiniteOutput ", counts[3], ", NonFiniteInput ", counts[4], ", Ok ",
            counts[5], ", Saturated ", counts[6]);
    CHECK(bad == 0);
    CHECK(constructed > 0);
}
