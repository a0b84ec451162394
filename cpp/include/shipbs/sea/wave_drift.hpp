// Slowly varying wave-drift loads as a body-frame disturbance (SPEC §13): per axis a
// mean plus a first-order Gauss-Markov process b' = -b / T + w with stationary standard
// deviation `std`, generated once at construction (seeded, exact discretization on a
// grid of `grid_dt`) and linearly interpolated, held after `duration`.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/seeds.hpp"
#include "shipbs/model/disturbance.hpp"

namespace shipbs {

struct WaveDriftParams {
    Vec3 mean{Vec3::Zero()};      // [N, N, N m]
    Vec3 std{Vec3::Zero()};       // stationary standard deviation of the slow part
    double time_constant = 60.0;  // T [s]
    double duration = 600.0;      // [s] generated
    double grid_dt = 0.5;         // [s]
    // kDerivedSeed: derived from the run's seed (core/seeds.hpp).
    std::uint64_t seed = kDerivedSeed;

    // Any load at all: a mean or a slow part (else the plant adds nothing).
    bool active() const noexcept { return (mean.array() != 0.0).any() || (std.array() != 0.0).any(); }
};

ParameterCheck check(const WaveDriftParams& p);

class WaveDriftDisturbance final : public Disturbance {
public:
    explicit WaveDriftDisturbance(const WaveDriftParams& params);  // throws InvalidParameter
    Vec3 at(double t) const noexcept override { return samples_->at(t); }

private:
    std::unique_ptr<SampledDisturbance> samples_;
};

// The sum of two disturbances (both must outlive it).
class SumDisturbance final : public Disturbance {
public:
    SumDisturbance(const Disturbance& a, const Disturbance& b) : a_(a), b_(b) {}
    Vec3 at(double t) const noexcept override { return a_.at(t) + b_.at(t); }

private:
    const Disturbance& a_;
    const Disturbance& b_;
};

}  // namespace shipbs
