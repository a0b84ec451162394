// Valid but extreme values and out-of-range arguments (docs/reliability.md): error
// statuses in decimated logs, vessel models at any magnitude, the l1 solver at any
// scale, the angle wrap at its boundary, and the checked integrator and limits.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The paper reference with a NaN at the given sample indices (dt = 1 ms).
class HoledReference final : public Reference {
public:
    explicit HoledReference(std::vector<long> holes) : holes_(std::move(holes)) {}
    ReferenceSample at(double t) const noexcept override {
        ReferenceSample s = paper_.at(t);
        for (long k : holes_)
            if (std::lround(t / 1e-3) == k) s.eta[0] = kNaN;
        return s;
    }

private:
    PaperReference paper_;
    std::vector<long> holes_;
};

struct StatusLog {
    std::vector<std::int32_t> status;
    SimulationSummary summary;
};

StatusLog run_decimated(const Reference& reference, double duration, int decimation, bool stop_on_error = false) {
    const VesselModel model;
    auto c = make_controller(ControllerKind::Nonsingular, model);
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = duration;
    config.decimation = decimation;
    config.stop_on_error = stop_on_error;
    ClosedLoopSimulator sim(*c, model, reference, disturbance, config);
    StatusLog log;
    log.status.assign(log_count(config), 99);
    SimulationLog buffers;
    buffers.capacity = log.status.size();
    buffers.status = log.status.data();
    log.summary = sim.run(test::paper_initial_state(), buffers);
    log.status.resize(log.summary.rows);
    return log;
}

long error_rows(const StatusLog& log) {
    long n = 0;
    for (std::int32_t s : log.status) n += is_error(static_cast<Status>(s));
    return n;
}

}  // namespace

TEST_CASE("decimated log: a row's status is the most severe since the previous row; the tail folds into the last row") {
    // 1.004 s at 1 ms, every 10th sample logged: rows at samples 0, 10, ..., 1000.
    const HoledReference holes({15, 1004});
    const StatusLog log = run_decimated(holes, 1.004, 10);
    REQUIRE(log.summary.rows == 101);
    CHECK(log.summary.non_finite_input == 2);
    CHECK(log.status[2] == static_cast<std::int32_t>(Status::NonFiniteInput));    // sample 15 -> row at 20
    CHECK(log.status[100] == static_cast<std::int32_t>(Status::NonFiniteInput));  // sample 1004: after the last row
    CHECK(error_rows(log) == 2);
    // A run stopped by an error on a sample that is not logged keeps that error too.
    const HoledReference one({37});
    const StatusLog stopped = run_decimated(one, 1.0, 10, true);
    CHECK(stopped.summary.stopped_early);
    REQUIRE(stopped.summary.rows == 4);  // samples 0, 10, 20, 30
    CHECK(stopped.status[3] == static_cast<std::int32_t>(Status::NonFiniteInput));
    // Without errors every row is Ok: nothing is invented.
    const PaperReference clean;
    CHECK(error_rows(run_decimated(clean, 1.004, 10)) == 0);
}

TEST_CASE("vessel model at extreme but valid magnitudes: M^-1 accurate, dynamics right; unusable M rejected by name") {
    const Mat3 M0 = cybership2().M;
    const Mat3 M0_inv = M0.inverse();
    for (double scale : {1e-140, 1e-103, 1e-60, 1.0, 1e60, 1e103, 1e140}) {
        CAPTURE(scale);
        VesselParams p = cybership2();
        p.M = M0 * scale;
        const VesselModel model(p);
        const Mat3 expected = M0_inv / scale;  // an independent inverse at unit scale
        CHECK((model.M_inv() - expected).cwiseAbs().maxCoeff() <= 1e-14 * expected.cwiseAbs().maxCoeff());
        // nu' = M^-1 tau at rest: a surge force of 25.8 * scale N gives 1 m/s^2.
        const StateDerivative dx = model.dynamics(Vec3::Zero(), Vec3::Zero(), Vec3(25.8 * scale, 0.0, 0.0),
                                                  Vec3::Zero());
        CHECK(dx.nu_dot[0] == doctest::Approx(1.0).epsilon(1e-14));
    }
    // Power-of-two scaling: the paper's M^-1 is bit for bit the plain inverse.
    CHECK(VesselModel(cybership2()).M_inv() == M0_inv);
    // Beyond the accepted range, or too ill-conditioned to invert accurately: rejected, naming M.
    for (double scale : {1e-200, 1e200}) {
        VesselParams p = cybership2();
        p.M = M0 * scale;
        const ParameterCheck c = check(p);
        CHECK(c.parameter == "M");
        CHECK(c.message.find("largest entry") != std::string::npos);
    }
    VesselParams ill = cybership2();
    ill.M = Vec3(1.0, 1.0, 1e-9).asDiagonal();
    const ParameterCheck c = check(ill);
    CHECK(c.parameter == "M");
    CHECK(c.message.find("condition number") != std::string::npos);
}

TEST_CASE("L1QuadraticSolver3 at any scale of A: the soft-threshold solution of a diagonal problem") {
    for (double scale : {1e-120, 1e-60, 1.0, 1e60, 1e120}) {
        CAPTURE(scale);
        L1QuadraticSolver3 s;
        s.set_matrix(scale * Mat3::Identity());
        // A = a I: x_i = sign(c_i) max(|c_i| - lambda_i, 0) / a.
        const Vec3 c = scale * Vec3(3.0, -2.0, 0.5), lambda = scale * Vec3::Constant(0.1);
        const Vec3 x = s.solve(c, lambda);
        CHECK(x[0] == doctest::Approx(2.9).epsilon(1e-14));
        CHECK(x[1] == doctest::Approx(-1.9).epsilon(1e-14));
        CHECK(x[2] == doctest::Approx(0.4).epsilon(1e-14));
    }
}

TEST_CASE("ssa wraps into [-pi, pi) at the boundary too") {
    const double below = std::nextafter(-kPi, -std::numeric_limits<double>::infinity());
    for (double a : {below, -kPi, kPi, std::nextafter(kPi, 0.0), 3.0 * kPi, -3.0 * kPi, 1e-300, -1e-300}) {
        CAPTURE(a);
        const double w = ssa(a);
        CHECK(w >= -kPi);
        CHECK(w < kPi);
        CHECK(std::abs(std::remainder(w - a, 2.0 * kPi)) <= 1e-15);  // the same angle
    }
}

TEST_CASE("integrate with substeps < 1 and apply_limits with invalid limits are rejected, nothing changed") {
    const VesselModel model;
    const ConstantDisturbance calm;
    VesselState x;
    x.nu = Vec3(1.0, 0.0, 0.0);
    for (int substeps : {0, -3}) {
        CHECK(integrate(Integrator::RK4, model, calm, 0.0, x, Vec3(10.0, 0.0, 0.0), 0.1, substeps) ==
              Status::InvalidArgument);
        CHECK(x.nu == Vec3(1.0, 0.0, 0.0));
    }
    for (double bad : {-1.0, 0.0, kNaN}) {
        CAPTURE(bad);
        ActuatorLimits limits;
        limits.magnitude[1] = bad;
        Vec3 tau(5.0, 5.0, 5.0);
        CHECK(apply_limits(limits, Vec3::Zero(), 1e-3, tau) == Status::InvalidArgument);
        CHECK(tau == Vec3(5.0, 5.0, 5.0));
        ActuatorLimits rate;
        rate.rate[2] = bad;
        CHECK(apply_limits(rate, Vec3::Zero(), 1e-3, tau) == Status::InvalidArgument);
        CHECK(tau == Vec3(5.0, 5.0, 5.0));
        CHECK(check(limits).parameter == "limits.magnitude[1]");  // and the controllers reject them at construction
    }
    ActuatorLimits valid;
    valid.magnitude = Vec3::Constant(2.0);
    Vec3 tau(5.0, -1.0, -7.0);
    CHECK(apply_limits(valid, Vec3::Zero(), 1e-3, tau) == Status::Saturated);
    CHECK(tau == Vec3(2.0, -1.0, -2.0));
}
