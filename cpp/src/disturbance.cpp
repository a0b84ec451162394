#include "shipbs/disturbance.hpp"

#include <cmath>

#include "parameter_checks.hpp"
#include "shipbs/math.hpp"
#include "shipbs/parameter_error.hpp"
#include "uniform_grid.hpp"

namespace shipbs {

PaperDisturbance::PaperDisturbance(double scale) : scale_(scale) {
    ParameterCheck c;
    detail::require_finite(c, "scale", scale);
    c.throw_if_invalid();
}

ConstantDisturbance::ConstantDisturbance(const Vec3& d) : d_(d) {
    ParameterCheck c;
    detail::require_finite(c, "d", d);
    c.throw_if_invalid();
}

SinusoidalDisturbance::SinusoidalDisturbance(const Vec3& offset, const Vec3& amplitude, const Vec3& omega,
                                             const Vec3& phase)
    : offset_(offset), amplitude_(amplitude), omega_(omega), phase_(phase) {
    ParameterCheck c;
    detail::require_finite(c, "offset", offset);
    detail::require_finite(c, "amplitude", amplitude);
    detail::require_finite(c, "omega", omega);
    detail::require_finite(c, "phase", phase);
    c.throw_if_invalid();
}

Vec3 PaperDisturbance::at(double t) const noexcept {
    // (50), stray labels removed (SPEC §10).
    const Vec3 d(13.0 + 20.0 * std::sin(0.02 * t) + 15.0 * std::sin(0.1 * t),
                 -9.0 + 20.0 * std::sin(0.02 * t - kPi / 6.0) + 15.0 * std::sin(0.3 * t),
                 -10.0 * std::sin(0.09 * t + kPi / 3.0) - 40.0 * std::sin(0.01 * t));
    return scale_ * d;
}

Vec3 SinusoidalDisturbance::at(double t) const noexcept {
    Vec3 d;
    for (int i = 0; i < 3; ++i) d[i] = offset_[i] + amplitude_[i] * std::sin(omega_[i] * t + phase_[i]);
    return d;
}

SampledDisturbance::SampledDisturbance(double t0, double dt, std::vector<Vec3> samples)
    : t0_(t0), dt_(dt), samples_(std::move(samples)) {
    detail::check_uniform_grid(t0, dt, samples_.size(), "disturbance");
    for (std::size_t i = 0; i < samples_.size(); ++i)
        if (!samples_[i].allFinite())
            throw InvalidParameter("samples", "disturbance sample " + std::to_string(i) + " is not finite");
}

Vec3 SampledDisturbance::at(double t) const noexcept {
    if (samples_.size() == 1) return samples_[0];
    const auto g = detail::locate(t, t0_, dt_, samples_.size());
    return (1.0 - g.w) * samples_[g.i] + g.w * samples_[g.i + 1];
}

}  // namespace shipbs
