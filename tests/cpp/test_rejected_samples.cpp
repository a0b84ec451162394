// A sample that fails changes no state (docs/reliability.md): a failing first sample,
// reset() after use, a period too large to integrate, component steps that cannot
// integrate, and the singular law at a set-point reached at rest.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const ControllerKind kKinds[] = {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                                 ControllerKind::NonsingularPaperLiteral};

template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Every state of a controller, bit for bit (the base State and, for (48), the law's).
bool same_state(const Controller& a, const Controller& b) {
    const Controller::State &x = a.state(), &y = b.state();
    bool same = same_bits(x.observer.p, y.observer.p) && same_bits(x.observer.d_hat, y.observer.d_hat) &&
                same_bits(x.observer.nu_prev, y.observer.nu_prev) &&
                same_bits(x.observer.coriolis_damping_prev, y.observer.coriolis_damping_prev) &&
                same_bits(x.tau_prev, y.tau_prev) && same_bits(x.d_hat0, y.d_hat0) && x.pending_dt == y.pending_dt &&
                x.first == y.first;
    const auto* n = dynamic_cast<const NonsingularFiniteTimeBackstepping*>(&a);
    const auto* m = dynamic_cast<const NonsingularFiniteTimeBackstepping*>(&b);
    if (n && m) {
        const auto &u = n->law_state(), &v = m->law_state();
        same = same && same_bits(u.filter.beta, v.filter.beta) && same_bits(u.filter.w, v.filter.w) &&
               same_bits(u.compensator.xi1, v.compensator.xi1) && same_bits(u.compensator.xi2, v.compensator.xi2) &&
               same_bits(u.R, v.R) && same_bits(u.filter_error, v.filter_error);
    }
    return same;
}

bool same_output(const ControllerOutput& a, const ControllerOutput& b) {
    return same_bits(a.tau, b.tau) && same_bits(a.tau_demand, b.tau_demand) && same_bits(a.d_hat, b.d_hat) &&
           same_bits(a.beta, b.beta) && same_bits(a.beta_dot, b.beta_dot) && same_bits(a.xi1, b.xi1) &&
           same_bits(a.xi2, b.xi2) && a.status == b.status;
}

// Measurements near the paper reference (as in test_status.cpp).
ControlInput sample(double t) {
    static const PaperReference reference;
    ControlInput in;
    in.reference = reference.at(t);
    in.eta = in.reference.eta + Vec3(0.3 * std::exp(-t), -0.2 * std::exp(-t), 0.1 * std::cos(t));
    in.nu = rotation(in.eta[2]).transpose() * in.reference.eta_dot + Vec3(0.05 * std::sin(3 * t), 0.02, -0.01 * t);
    return in;
}

// Finite, but the command overflows: z2 = nu - alpha ~ -1e308, k2 z2 = -inf.
ControlInput overflowing_sample(double t) {
    ControlInput in = sample(t);
    in.reference.eta_dot[0] = 1e308;
    return in;
}

// Runs `n` good samples from t0 on both controllers; true if every output matches bit for bit.
bool run_alike(Controller& a, Controller& b, int k0, int n, double h = 1e-3) {
    bool same = true;
    ControllerOutput x, y;
    for (int k = k0; k < k0 + n; ++k) {
        a.step(sample(k * h), h, x);
        b.step(sample(k * h), h, y);
        same &= same_output(x, y);
    }
    return same;
}

}  // namespace

TEST_CASE("a first sample that fails leaves the controller exactly as before it: it stays first") {
    const VesselModel model;
    for (ControllerKind kind : kKinds) {
        CAPTURE(std::string(to_string(kind)));
        auto faulty = make_controller(kind, model);
        auto clean = make_controller(kind, model);  // never sees the bad sample
        faulty->reset(Vec3(1.0, -1.0, 0.5), Vec3(3.0, 2.0, 1.0));
        clean->reset(Vec3(1.0, -1.0, 0.5), Vec3(3.0, 2.0, 1.0));
        ControllerOutput out;
        CHECK(faulty->step(overflowing_sample(0.0), 1e-3, out) == Status::NonFiniteOutput);
        CHECK(out.tau == Vec3(3.0, 2.0, 1.0));  // tau0 held
        CHECK(faulty->state().first);
        CHECK(same_state(*faulty, *clean));
        CHECK(run_alike(*faulty, *clean, 0, 200));
    }
}

TEST_CASE("reset() after use returns every state, the command filter's included, to its initial value") {
    const VesselModel model;
    for (ControllerKind kind : kKinds) {
        CAPTURE(std::string(to_string(kind)));
        auto used = make_controller(kind, model);
        auto fresh = make_controller(kind, model);
        used->reset();
        fresh->reset();
        REQUIRE(run_alike(*used, *fresh, 0, 300));
        used->reset();
        auto never_used = make_controller(kind, model);
        never_used->reset();
        CHECK(same_state(*used, *never_used));
        // A failing first sample after that must not bring back the old filter state either.
        ControllerOutput out;
        CHECK(used->step(overflowing_sample(0.0), 1e-3, out) == Status::NonFiniteOutput);
        CHECK(run_alike(*used, *never_used, 0, 200));
        // reset() refuses a non-finite d_hat0 or tau0 and changes nothing.
        const Controller::State before = used->state();
        CHECK(used->reset(Vec3(kNaN, 0.0, 0.0)) == Status::NonFiniteInput);
        CHECK(used->reset(Vec3::Zero(), Vec3(0.0, kInf, 0.0)) == Status::NonFiniteInput);
        CHECK(same_bits(used->state().observer.d_hat, before.observer.d_hat));
        CHECK(used->state().first == before.first);
    }
}

TEST_CASE("a period above max_period is TimeStepTooLarge; a period that overflows the observer is rejected too") {
    const VesselModel model;
    const double h = 1e-3;
    for (ControllerKind kind : kKinds) {
        CAPTURE(std::string(to_string(kind)));
        auto faulty = make_controller(kind, model);
        auto clean = make_controller(kind, model);
        faulty->reset();
        clean->reset();
        REQUIRE(run_alike(*faulty, *clean, 0, 150));
        ControllerOutput out;
        const Vec3 held = faulty->last_tau();
        for (double huge : {1e308, 1.5, std::nextafter(1.0, 2.0)}) {
            CHECK(faulty->step(sample(0.15), huge, out) == Status::TimeStepTooLarge);
            CHECK(out.tau == held);
            CHECK(same_state(*faulty, *clean));
        }
        // Every later good sample is Ok and the same as if the bad ones never came.
        CHECK(run_alike(*faulty, *clean, 150, 200));
        CHECK(out.d_hat.allFinite());
        // Exactly max_period is accepted.
        CHECK_FALSE(is_error(faulty->step(sample(0.35), 1.0, out)));
    }
    // With max_period raised to 1e308 the observer itself refuses to integrate 1e308:
    // NonFiniteOutput, no state changed, and the controller keeps commanding.
    ControllerParams p;
    p.max_period = 1e308;
    auto c = make_controller(ControllerKind::Nonsingular, model, p);
    c->reset();
    ControllerOutput out;
    for (int k = 0; k < 100; ++k) REQUIRE_FALSE(is_error(c->step(sample(k * h), h, out)));
    const Controller::State before = c->state();
    CHECK(c->step(sample(0.1), 1e308, out) == Status::NonFiniteOutput);
    CHECK(same_bits(c->state().observer.p, before.observer.p));
    CHECK(same_bits(c->state().observer.d_hat, before.observer.d_hat));
    // max_period itself is validated.
    for (double bad : {0.0, -1.0, kInf, kNaN}) {
        ControllerParams q;
        q.max_period = bad;
        CHECK(check(q).parameter == "max_period");
    }
}

TEST_CASE("component steps reject what they cannot integrate and keep their state") {
    const VesselModel model;
    FiniteTimeDisturbanceObserver observer(model);
    REQUIRE(observer.reset(Vec3(0.1, 0.0, 0.0)) == Status::Ok);
    REQUIRE(observer.step(Vec3(0.1, 0.01, 0.0), Vec3(1.0, 2.0, 3.0), 1e-3) == Status::Ok);
    const FiniteTimeDisturbanceObserver::State o = observer.state();
    CHECK(observer.step(Vec3(0.1, 0.0, 0.0), Vec3(1.0, 2.0, 3.0), 1e308) == Status::NonFiniteOutput);
    CHECK(observer.step(Vec3(0.1, 0.0, 0.0), Vec3(1.0, 2.0, 3.0), kInf) == Status::InvalidTimeStep);
    CHECK(observer.step(Vec3(0.1, 0.0, 0.0), Vec3(1.0, 2.0, 3.0), -1e-3) == Status::InvalidTimeStep);
    CHECK(observer.step(Vec3(kNaN, 0.0, 0.0), Vec3(1.0, 2.0, 3.0), 1e-3) == Status::NonFiniteInput);
    CHECK(observer.step(Vec3(0.1, 0.0, 0.0), Vec3(kNaN, 2.0, 3.0), 1e-3) == Status::NonFiniteInput);
    CHECK(observer.reset(Vec3(1e308, 0.0, 0.0)) == Status::NonFiniteOutput);  // M nu0 overflows
    CHECK(same_bits(observer.state().p, o.p));
    CHECK(same_bits(observer.state().d_hat, o.d_hat));
    CHECK(same_bits(observer.state().nu_prev, o.nu_prev));
    CHECK(observer.d_hat().allFinite());

    for (Discretization disc : {Discretization::Implicit, Discretization::Explicit}) {
        LevantDifferentiatorParams fp;
        fp.discretization = disc;
        LevantDifferentiator filter(fp);
        REQUIRE(filter.reset(Vec3(1.0, 2.0, 3.0)) == Status::Ok);
        FilterOutput f, kept;
        kept.beta = Vec3::Constant(7.0);
        f = kept;
        // Forward Euler over 1e308 overflows; backward Euler is stable and slides onto alpha.
        const Status huge = filter.step(Vec3(2.0, 2.0, 3.0), 1e308, f);
        CHECK(huge == (disc == Discretization::Explicit ? Status::NonFiniteOutput : Status::Ok));
        if (huge == Status::Ok) {
            CHECK(filter.beta() == Vec3(2.0, 2.0, 3.0));
            REQUIRE(filter.reset(Vec3(1.0, 2.0, 3.0)) == Status::Ok);
            f = kept;
        }
        CHECK(filter.step(Vec3(1.0, 2.0, 3.0), 0.0, f) == Status::InvalidTimeStep);
        CHECK(filter.step(Vec3(kInf, 2.0, 3.0), 1e-3, f) == Status::NonFiniteInput);
        CHECK(filter.reset(Vec3(kNaN, 0.0, 0.0)) == Status::NonFiniteInput);
        CHECK(f.beta == kept.beta);
        CHECK(filter.beta() == Vec3(1.0, 2.0, 3.0));
        CHECK(filter.w() == Vec3::Zero());
        // A finite alpha near the largest double is integrated, not turned into inf or garbage.
        if (disc == Discretization::Implicit) {
            CHECK(filter.step(Vec3(1e308, 2.0, 3.0), 1e-3, f) == Status::Ok);
            CHECK(filter.beta().allFinite());
            CHECK(filter.beta()[0] > 1e150);  // s ~ sqrt(|b|) = 1e154 per step: it moves toward alpha
        }

        FilterCompensatorParams cp;
        cp.discretization = disc;
        FilterErrorCompensator comp(model, cp);
        REQUIRE(comp.step(rotation(0.3), Vec3(0.5, -0.5, 0.1), 1e-3) == Status::Ok);
        const FilterErrorCompensator::State x = comp.state();
        CHECK(comp.step(rotation(0.3), Vec3(1e308, -1e308, 0.1), 1e308) == Status::NonFiniteOutput);
        CHECK(comp.step(rotation(0.3), Vec3(kNaN, 0.0, 0.0), 1e-3) == Status::NonFiniteInput);
        CHECK(comp.step(rotation(0.3), Vec3::Zero(), kNaN) == Status::InvalidTimeStep);
        CHECK(same_bits(comp.xi1(), x.xi1));
        CHECK(same_bits(comp.xi2(), x.xi2));
    }

    // The plant integrator: an overflowing result leaves the state as it was.
    const ConstantDisturbance calm;
    VesselState s;
    s.nu = Vec3(0.1, 0.0, 0.0);
    const VesselState s0 = s;
    CHECK(integrate(Integrator::RK4, model, calm, 0.0, s, Vec3(1e308, 0.0, 0.0), 1e300, 1) == Status::NonFiniteOutput);
    CHECK(integrate(Integrator::RK4, model, calm, 0.0, s, Vec3::Zero(), kNaN, 1) == Status::InvalidTimeStep);
    CHECK(integrate(Integrator::Euler, model, calm, kNaN, s, Vec3::Zero(), 1e-3, 1) == Status::NonFiniteInput);
    CHECK(same_bits(s.eta, s0.eta));
    CHECK(same_bits(s.nu, s0.nu));
}

TEST_CASE("singular law at a set-point reached at rest: the 0 * inf term takes its limit 0") {
    // Reference constant [1, 0, 0], vessel at rest at the origin: z1 = [-1, 0, 0], z1' = 0.
    const VesselModel model;
    auto c = make_controller(ControllerKind::Singular, model);
    c->reset();
    ControlInput in;
    in.reference.eta = Vec3(1.0, 0.0, 0.0);
    ControllerOutput out;
    REQUIRE(c->step(in, 1e-3, out) == Status::Ok);
    // By hand, (15), (47) with z1' = 0, nu = 0, d_hat = 0, psi = 0 and the paper's gains:
    // alpha = -k1 z1 - s1 sig^g(z1) = [0.05 + 1, 0, 0], alpha' = 0, z2 = -alpha,
    // tau = -z1 - k2 z2 - s2 sig^g(z2) = [1 + 120 * 1.05 + 1.05^0.6, 0, 0].
    CHECK(out.tau[0] == doctest::Approx(1.0 + 120.0 * 1.05 + std::pow(1.05, 0.6)).epsilon(1e-14));
    CHECK(out.tau[1] == 0.0);
    CHECK(out.tau[2] == 0.0);
    // Closed loop: the ship goes to the set-point, every sample Ok or Saturated.
    const PaperDisturbance no_disturbance(0.0);
    VesselState x;
    long errors = 0;
    for (int k = 0; k < 20000; ++k) {  // 20 s
        in.eta = x.eta;
        in.nu = x.nu;
        errors += is_error(c->step(in, 1e-3, out));
        REQUIRE(integrate(Integrator::RK4, model, no_disturbance, k * 1e-3, x, out.tau, 1e-3, 1) == Status::Ok);
    }
    CHECK(errors == 0);
    CHECK(std::abs(x.eta[0] - 1.0) < 1e-3);
    CHECK(x.eta[1] == 0.0);
    // The genuine singularity, z1_i = 0 with a nonzero rate, stays reported.
    in.eta = Vec3(0.5, 0.0, 0.0);
    in.nu = Vec3(0.0, 0.1, 0.0);  // z1_y = 0, z1_y' = 0.1
    CHECK(c->step(in, 1e-3, out) == Status::NonFiniteOutput);
}
