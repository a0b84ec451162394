// The law registry (control/laws.hpp) is consistent: each registered kind is named by
// to_string, built by the factory as itself, and refused the saturation-aware options exactly
// when it has no command filter; an unregistered value is named "unknown" and refused.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("every registered law is named, built and checked from its registration line") {
    const VesselModel model(cybership2());
    std::set<std::string> names;
    std::set<int> codes;
    for (const ControlLaw& law : kControlLaws) {
        const std::string name = law.name;
        CAPTURE(name);
        CHECK(names.insert(name).second);  // names and codes unique
        CHECK(codes.insert(static_cast<int>(law.kind)).second);
        CHECK(name == to_string(law.kind));
        auto made = try_make_controller(law.kind, model);
        REQUIRE(made.ok());
        CHECK(made.value()->kind() == law.kind);
        ControllerParams saturation_aware;
        saturation_aware.saturation.enabled = true;
        saturation_aware.saturation.beta_rate_max = Vec3::Constant(1.0);  // required with it
        CHECK(check(law.kind, saturation_aware).ok() == law.command_filter);
        CHECK(try_make_controller(law.kind, model, saturation_aware).ok() == law.command_filter);
    }
    // The paper's three laws and (38) as printed are among them (a new law adds a line, no count).
    for (const char* paper : {"traditional", "singular", "nonsingular", "paper_literal"})
        CHECK(names.count(paper) == 1);
}

TEST_CASE("an unregistered kind is unknown and refused by name") {
    const VesselModel model(cybership2());
    const auto unregistered = static_cast<ControllerKind>(99);
    CHECK(std::string(to_string(unregistered)) == "unknown");
    const auto made = try_make_controller(unregistered, model);
    REQUIRE_FALSE(made.ok());
    CHECK(made.check().parameter == "kind");
}
