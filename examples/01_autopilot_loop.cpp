// An autopilot loop at a fixed rate against the simulated CyberShip II.
//
// Each tick does what an embedded autopilot does: read the sensors (here the
// simulated plant state), read the guidance (the paper's reference (49)), run one
// controller step, check its status and send tau to the thrusters, which hold it
// until the next tick (the plant is integrated over the tick with RK4 substeps).
//
// Built with -fno-exceptions, as many autopilot code bases are: the set-up uses the
// checked factories (try_make_*), which return the object or the failed check.
//
// Usage: shipbs_example_autopilot_loop [rate_hz=100] [duration_s=300]
// Exit code 0 when the loop tracked the reference (a smoke test for ctest).
#include <shipbs/shipbs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

int main(int argc, char** argv) {
    using namespace shipbs;
    const double rate_hz = argc > 1 ? std::atof(argv[1]) : 100.0;
    const double duration = argc > 2 ? std::atof(argv[2]) : 300.0;
    if (!(rate_hz > 0.0) || !(duration > 0.0)) {
        std::fprintf(stderr, "rate_hz and duration_s must be > 0\n");
        return 2;
    }
    const double h = 1.0 / rate_hz;

    // Set-up (may allocate, never throws): model, gains, controller, environment.
    const Checked<VesselModel> vessel = try_make_vessel_model(cybership2());
    if (!vessel) {
        std::fprintf(stderr, "vessel model: %s\n", vessel.check().message.c_str());
        return 2;
    }
    const VesselModel& model = vessel.value();
    ControllerParams params;                              // the paper's gains, s1 = s2 = 1, implicit discretizations
    params.limits.magnitude = Vec3(200.0, 200.0, 100.0);  // thruster limits [N, N, N m]
    params.max_period = std::max(params.max_period, h);   // accept this loop's period
    Checked<std::unique_ptr<Controller>> made = try_make_controller(ControllerKind::Nonsingular, model, params);
    if (!made) {
        std::fprintf(stderr, "controller: %s\n", made.check().message.c_str());
        return 2;
    }
    Controller* controller = made.value().get();
    const PaperReference guidance;       // finite literal parameters: these constructors cannot throw
    const PaperDisturbance environment;  // (50): unknown to the controller

    // The real-time loop: no allocation, no exception.
    controller->reset();
    VesselState ship;
    ship.eta = Vec3(-0.5, 0.6, kPi / 4.0);  // the paper's initial pose, at rest
    ControlInput in;
    ControllerOutput out;
    const long ticks = std::lround(duration * rate_hz);
    long n_ok = 0, n_saturated = 0, n_error = 0;
    double max_pos_err = 0.0, max_yaw_err = 0.0, max_tau = 0.0;
    for (long k = 0; k <= ticks; ++k) {
        const double t = k * h;
        in.eta = ship.eta;  // sensors
        in.nu = ship.nu;
        in.reference = guidance.at(t);
        const Status s = controller->step(in, h, out);
        if (s == Status::Ok)
            ++n_ok;
        else if (s == Status::Saturated)
            ++n_saturated;
        else
            ++n_error;    // out.tau holds the last finite command; a real autopilot would also alarm
        if (t >= 20.0) {  // after the transient
            max_pos_err = std::max(max_pos_err, std::hypot(out.z1[0], out.z1[1]));
            max_yaw_err = std::max(max_yaw_err, std::abs(out.z1[2]));
            max_tau = std::max(max_tau, out.tau.cwiseAbs().maxCoeff());
        }
        if (integrate(Integrator::RK4, model, environment, t, ship, out.tau, h, 10) !=
            Status::Ok) {  // thrusters hold tau
            std::printf("plant simulation failed at t = %.3f s\n", t);
            return 1;
        }
    }

    std::printf("shipbs autopilot loop: %s controller at %.0f Hz for %.0f s (%ld ticks)\n",
                to_string(controller->kind()), rate_hz, duration, ticks + 1);
    std::printf("  statuses: ok %ld, saturated %ld, errors %ld\n", n_ok, n_saturated, n_error);
    std::printf("  after 20 s: max position error %.3g m, max heading error %.3g rad, max |tau| %.3g\n", max_pos_err,
                max_yaw_err, max_tau);
    std::printf("  final d_hat = [%.3f, %.3f, %.3f], true d = [%.3f, %.3f, %.3f]\n", out.d_hat[0], out.d_hat[1],
                out.d_hat[2], environment.at(duration)[0], environment.at(duration)[1], environment.at(duration)[2]);
    const bool tracked = n_error == 0 && std::isfinite(max_pos_err) && max_pos_err < 0.05 && max_yaw_err < 0.05;
    return (duration <= 20.0 || tracked) ? 0 : 1;
}
