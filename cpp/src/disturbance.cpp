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

void Disturbance::at_stages(double t, double h, Vec3& d0, Vec3& d_mid, Vec3& d1) const noexcept {
    d0 = at(t);
    d_mid = at(t + 0.5 * h);
    d1 = at(t + h);
}

namespace {

// (50), stray labels removed (SPEC §10), from its six sines sin(0.02 t), sin(0.1 t),
// sin(0.02 t - pi/6), sin(0.3 t), sin(0.09 t + pi/3), sin(0.01 t).
Vec3 paper_disturbance(const double (&s)[6], double scale) noexcept {
    const Vec3 d(13.0 + 20.0 * s[0] + 15.0 * s[1], -9.0 + 20.0 * s[2] + 15.0 * s[3], -10.0 * s[4] - 40.0 * s[5]);
    return scale * d;
}

// The six sines of (50) at one time from sin and cos of 0.01 t and 0.1 t, by the identities
// 0.02 t = 2 (0.01 t), 0.3 t = 3 (0.1 t), 0.09 t = 0.1 t - 0.01 t and the constant phase
// shifts (fl(0.02) = 2 fl(0.01) exactly): equal to sin() of each phase to a few ulp.
void paper_sines(const SinCos& a, const SinCos& b, double (&s)[6]) noexcept {
    const double sin60 = 0.86602540378443864676, cos60 = 0.5;  // sin(pi/3) = cos(pi/6)
    const double s2 = 2.0 * a.s * a.c, c2 = (a.c - a.s) * (a.c + a.s);  // 0.02 t
    const double s9 = b.s * a.c - b.c * a.s, c9 = b.c * a.c + b.s * a.s;  // 0.09 t
    s[0] = s2;
    s[1] = b.s;
    s[2] = s2 * sin60 - c2 * cos60;                    // sin(0.02 t - pi/6)
    s[3] = b.s * (3.0 - 4.0 * b.s * b.s);              // sin(0.3 t)
    s[4] = s9 * cos60 + c9 * sin60;                    // sin(0.09 t + pi/3)
    s[5] = a.s;
}

}  // namespace

Vec3 PaperDisturbance::at(double t) const noexcept {
    double s[6];
    paper_sines(sin_cos(0.01 * t), sin_cos(0.1 * t), s);  // two sincos for the six sines of (50)
    return paper_disturbance(s, scale_);
}

void PaperDisturbance::at_stages(double t, double h, Vec3& d0, Vec3& d_mid, Vec3& d1) const noexcept {
    // As at(t); the later stage times by angle addition (math.hpp), then the identities.
    const SinCos a = sin_cos(0.01 * t), b = sin_cos(0.1 * t);
    double s[6];
    paper_sines(a, b, s);
    d0 = paper_disturbance(s, scale_);
    paper_sines(sin_cos_shifted(a, 0.01 * (0.5 * h)), sin_cos_shifted(b, 0.1 * (0.5 * h)), s);
    d_mid = paper_disturbance(s, scale_);
    paper_sines(sin_cos_shifted(a, 0.01 * h), sin_cos_shifted(b, 0.1 * h), s);
    d1 = paper_disturbance(s, scale_);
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
