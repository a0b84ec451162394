// The non-throwing construction path (checked.hpp): every try_make_* gives the object
// the constructor gives, or the check the constructor would have thrown.
#include <doctest/doctest.h>

#include "no_exceptions_user.hpp"
#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("try_make_* returns the object on valid parameters, the failed check naming the field otherwise") {
    VesselParams bad_model = cybership2();
    bad_model.M(0, 0) = -1.0;
    CHECK(try_make_vessel_model(cybership2()).ok());
    const Checked<VesselModel> m = try_make_vessel_model(bad_model);
    CHECK_FALSE(m.ok());
    CHECK(m.check().parameter == "M");
    CHECK(m.check().message == check(bad_model).message);

    const VesselModel model;
    DisturbanceObserverParams op;
    op.kappa2[1] = 0.0;
    CHECK(try_make_observer(model).ok());
    CHECK(try_make_observer(model, op).check().parameter == "kappa2[1]");
    LevantDifferentiatorParams fp;
    fp.l1[2] = -3.0;
    CHECK(try_make_filter().ok());
    CHECK(try_make_filter(fp).check().parameter == "l1[2]");
    FilterCompensatorParams cp;
    cp.rho2[0] = std::numeric_limits<double>::quiet_NaN();
    CHECK(try_make_compensator(model).ok());
    CHECK(try_make_compensator(model, cp).check().parameter == "rho2[0]");

    ControllerParams p;
    p.gamma = 1.5;
    for (ControllerKind kind : {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                                ControllerKind::NonsingularPaperLiteral}) {
        Checked<std::unique_ptr<Controller>> c = try_make_controller(kind, model);
        REQUIRE(c.ok());
        CHECK((*c)->kind() == kind);
        CHECK(try_make_controller(kind, model, p).check().parameter == "gamma");
    }
    const Checked<std::unique_ptr<Controller>> unknown = try_make_controller(static_cast<ControllerKind>(7), model);
    CHECK(unknown.check().parameter == "kind");
    CHECK_THROWS_AS(make_controller(static_cast<ControllerKind>(7), model), InvalidParameter);
}

TEST_CASE("a user built with -fno-exceptions constructs and runs through try_make_*, and sees failures by name") {
    const test::NoExceptionsRun ok = test::run_without_exceptions(ControllerParams{}, SimulationConfig{});
    CHECK(ok.built);
    CHECK_FALSE(is_error(ok.last));
    // The same run through the throwing constructors gives the same command, bit for bit.
    const VesselModel model;
    NonsingularFiniteTimeBackstepping controller(model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    ClosedLoopSimulator sim(controller, model, reference, disturbance, SimulationConfig{});
    sim.reset(VesselState{});
    ControllerOutput out;
    for (int k = 0; k < 100; ++k) sim.step(out);
    CHECK(out.tau == ok.tau);

    ControllerParams bad;
    bad.k1[0] = 0.0;
    CHECK(test::run_without_exceptions(bad, SimulationConfig{}).failed_parameter == "k1[0]");
    SimulationConfig slow;
    slow.dt = 2.0;  // above the default max_period of 1 s
    CHECK(test::run_without_exceptions(ControllerParams{}, slow).failed_parameter == "dt");
    CHECK_THROWS_AS(ClosedLoopSimulator(controller, model, reference, disturbance, slow), InvalidParameter);
}
