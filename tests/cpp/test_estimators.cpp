// The estimator registry (sensing/estimators.hpp) is consistent: each registered kind is named
// by to_string, built by make_estimator as itself, and checked through the autopilot's config;
// an unregistered value is named "unknown" and refused as estimator.kind.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("every registered estimator is named, built and checked from its registration line") {
    const VesselModel model(cybership2());
    const PaperReference still;
    std::set<std::string> names;
    std::set<int> codes;
    for (const EstimatorKind kind : kEstimatorKinds) {
        const std::string name = to_string(kind);
        CAPTURE(name);
        CHECK(names.insert(name).second);  // names and codes unique
        CHECK(codes.insert(static_cast<int>(kind)).second);
        CHECK(name != "unknown");
        EstimatorConfig config;
        config.kind = kind;
        const auto made = make_estimator(config, model);
        REQUIRE(made != nullptr);
        CHECK(made->kind() == kind);
        AutopilotConfig autopilot;
        autopilot.reference = &still;
        autopilot.use_estimator = true;
        autopilot.estimator = config;
        CHECK(check(autopilot, model).ok());
    }
    // The two of docs/sensing.md are among them (a new estimator adds a line, no count).
    for (const char* known : {"ekf", "passive_observer"}) CHECK(names.count(known) == 1);
}

TEST_CASE("each kind's parameters are its own registration's member") {
    const VesselModel model(cybership2());
    EstimatorConfig config;
    config.kind = EstimatorKind::PassiveObserver;
    config.ekf.r_eta = Vec3::Constant(-1.0);  // invalid, but not the chosen estimator's
    CHECK_NOTHROW(make_estimator(config, model));
    config.kind = EstimatorKind::ExtendedKalmanFilter;
    CHECK_THROWS_AS(make_estimator(config, model), InvalidParameter);
}

TEST_CASE("an unregistered estimator kind is unknown and refused by name") {
    const VesselModel model(cybership2());
    const auto unregistered = static_cast<EstimatorKind>(99);
    CHECK(std::string(to_string(unregistered)) == "unknown");
    const PaperReference still;
    AutopilotConfig autopilot;
    autopilot.reference = &still;
    autopilot.use_estimator = true;
    autopilot.estimator.kind = unregistered;
    const ParameterCheck c = check(autopilot, model);
    REQUIRE_FALSE(c.ok());
    CHECK(c.parameter == "estimator.kind");
    EstimatorConfig config;
    config.kind = unregistered;
    CHECK_THROWS_AS(make_estimator(config, model), InvalidParameter);
}
