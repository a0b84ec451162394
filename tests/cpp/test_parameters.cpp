// Construction-time validation: every bad parameter is rejected with
// InvalidParameter (a std::invalid_argument) naming the field and the value.
#include <doctest/doctest.h>

#include <functional>
#include <limits>
#include <string>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Runs `make`, expects InvalidParameter naming `parameter`, with `value` in the message.
void expect_rejected(const std::function<void()>& make, const std::string& parameter, const std::string& value = "",
                     bool name_in_message = true) {
    CAPTURE(parameter);
    bool thrown = false;
    try {
        make();
    } catch (const InvalidParameter& e) {
        thrown = true;
        CHECK(e.parameter() == parameter);
        const std::string what = e.what();
        CAPTURE(what);
        if (name_in_message) CHECK(what.find(parameter) != std::string::npos);
        if (!value.empty()) CHECK(what.find(value) != std::string::npos);
        // It is a std::invalid_argument (pybind11 maps it to ValueError).
        const std::invalid_argument& base = e;
        CHECK(std::string(base.what()) == what);
    }
    CHECK(thrown);
}

void expect_controller_rejected(const std::function<void(ControllerParams&)>& edit, const std::string& parameter,
                                const std::string& value = "") {
    const VesselModel model;
    for (ControllerKind kind : {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                                ControllerKind::NonsingularPaperLiteral}) {
        CAPTURE(std::string(to_string(kind)));
        ControllerParams p;
        edit(p);
        CHECK_FALSE(check(p).ok());
        expect_rejected([&] { make_controller(kind, model, p); }, parameter, value);
    }
}

}  // namespace

TEST_CASE("the defaults are valid") {
    CHECK(check(cybership2()).ok());
    CHECK(check(cybership2_skjetne2004()).ok());
    CHECK(check(ControllerParams{}).ok());
    CHECK(check(SimulationConfig{}).ok());
    CHECK(check(LevantDifferentiatorParams{}).ok());
    CHECK(check(DisturbanceObserverParams{}).ok());
    CHECK(check(FilterCompensatorParams{}).ok());
    CHECK(check(ActuatorLimits{}).ok());
}

TEST_CASE("M not symmetric positive definite is rejected") {
    auto with_M = [](const Mat3& M) {
        VesselParams p = cybership2();
        p.M = M;
        return p;
    };
    Mat3 non_symmetric = cybership2().M;
    non_symmetric(1, 2) += 0.5;
    Mat3 indefinite = Vec3(1.0, -1.0, 1.0).asDiagonal();
    Mat3 singular = Mat3::Zero();
    Mat3 negative = -cybership2().M;
    Mat3 non_finite = cybership2().M;
    non_finite(0, 0) = kNaN;
    for (const Mat3& M : {non_symmetric, indefinite, singular, negative, non_finite}) {
        CHECK_FALSE(check(with_M(M)).ok());
        expect_rejected([&] { VesselModel m(with_M(M)); }, "M");
    }
    VesselParams bad_damping = cybership2();
    bad_damping.damping.d23.abs_r = kInf;
    expect_rejected([&] { VesselModel m(bad_damping); }, "damping.d23", "inf");
}

TEST_CASE("bad controller gains are rejected, naming the field and value") {
    expect_controller_rejected([](ControllerParams& p) { p.k1[1] = -1.0; }, "k1[1]", "-1");
    expect_controller_rejected([](ControllerParams& p) { p.k2[0] = 0.0; }, "k2[0]", "0");
    expect_controller_rejected([](ControllerParams& p) { p.s1[2] = kNaN; }, "s1[2]", "nan");
    expect_controller_rejected([](ControllerParams& p) { p.s2[0] = kInf; }, "s2[0]", "inf");
    expect_controller_rejected([](ControllerParams& p) { p.rho1[1] = -3.0; }, "rho1[1]", "-3");
    expect_controller_rejected([](ControllerParams& p) { p.rho2[2] = 0.0; }, "rho2[2]");
    expect_controller_rejected([](ControllerParams& p) { p.observer.kappa1[0] = -1.0; }, "kappa1[0]", "-1");
    expect_controller_rejected([](ControllerParams& p) { p.observer.kappa2[1] = 0.0; }, "kappa2[1]");
    expect_controller_rejected([](ControllerParams& p) { p.filter.l1[2] = -200.0; }, "l1[2]", "-200");
    expect_controller_rejected([](ControllerParams& p) { p.filter.l2[0] = kNaN; }, "l2[0]");
    expect_controller_rejected([](ControllerParams& p) { p.limits.magnitude[2] = 0.0; }, "limits.magnitude[2]");
    expect_controller_rejected([](ControllerParams& p) { p.limits.rate[0] = -5.0; }, "limits.rate[0]", "-5");
}

TEST_CASE("gamma outside (0, 1) is rejected") {
    for (double g : {0.0, 1.0, -0.5, 1.5, kNaN, kInf}) {
        CAPTURE(g);
        expect_controller_rejected([g](ControllerParams& p) { p.gamma = g; }, "gamma");
    }
    for (double g : {1e-6, 0.5, 0.999999}) {
        ControllerParams p;
        p.gamma = g;
        CHECK(check(p).ok());
    }
}

TEST_CASE("simulation config: dt <= 0, substeps < 1 and friends are rejected") {
    const VesselModel model;
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    auto expect_config_rejected = [&](const std::function<void(SimulationConfig&)>& edit, const std::string& parameter,
                                      const std::string& value = "") {
        SimulationConfig c;
        edit(c);
        CHECK_FALSE(check(c).ok());
        expect_rejected([&] { ClosedLoopSimulator sim(*controller, model, reference, disturbance, c); }, parameter,
                        value);
    };
    expect_config_rejected([](SimulationConfig& c) { c.dt = 0.0; }, "dt", "0");
    expect_config_rejected([](SimulationConfig& c) { c.dt = -1e-3; }, "dt", "-0.001");
    expect_config_rejected([](SimulationConfig& c) { c.dt = kNaN; }, "dt", "nan");
    expect_config_rejected([](SimulationConfig& c) { c.dt = kInf; }, "dt", "inf");
    expect_config_rejected([](SimulationConfig& c) { c.substeps = 0; }, "substeps", "0");
    expect_config_rejected([](SimulationConfig& c) { c.substeps = -4; }, "substeps", "-4");
    expect_config_rejected([](SimulationConfig& c) { c.decimation = 0; }, "decimation");
    expect_config_rejected([](SimulationConfig& c) { c.duration = -1.0; }, "duration");
    expect_config_rejected([](SimulationConfig& c) { c.duration = 1e300; }, "duration");
    expect_config_rejected([](SimulationConfig& c) { c.noise_eta_std[1] = -0.1; }, "noise_eta_std[1]");
    expect_config_rejected([](SimulationConfig& c) { c.noise_nu_std[2] = kNaN; }, "noise_nu_std[2]");
}

TEST_CASE("components and sampled signals validate their own parameters") {
    const VesselModel model;
    LevantDifferentiatorParams f;
    f.l1[0] = 0.0;
    expect_rejected([&] { LevantDifferentiator x(f); }, "l1[0]");
    DisturbanceObserverParams o;
    o.kappa2[2] = -6.0;
    expect_rejected([&] { FiniteTimeDisturbanceObserver x(model, o); }, "kappa2[2]", "-6");
    FilterCompensatorParams c;
    c.rho2[1] = kNaN;
    expect_rejected([&] { FilterErrorCompensator x(model, c); }, "rho2[1]");
    expect_rejected([&] { SampledReference r(0.0, 0.0, {ReferenceSample{}}); }, "dt");
    expect_rejected([&] { SampledReference r(0.0, 0.1, {}); }, "samples");
    expect_rejected([&] { SampledDisturbance d(0.0, -1.0, {Vec3::Zero()}); }, "dt", "-1");
    // The message names the bad sample ("disturbance sample 0 is not finite").
    expect_rejected([&] { SampledDisturbance d(0.0, 0.1, {Vec3(kNaN, 0, 0)}); }, "samples", "sample 0", false);
    expect_rejected([&] { make_controller(static_cast<ControllerKind>(42), model); }, "kind", "42");
}
