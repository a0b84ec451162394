// Construction-time validation: the only place shipbs throws.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "shipbs/types.hpp"

namespace shipbs {

// Thrown by constructors when a parameter is invalid; the message names the
// parameter and its value, e.g. "kappa1[2] must be > 0 and finite, got -1".
// Users building with -fno-exceptions call the matching `check(params)` first.
class InvalidParameter : public std::invalid_argument {
public:
    InvalidParameter(std::string parameter, const std::string& message)
        : std::invalid_argument(message), parameter_(std::move(parameter)) {}
    const std::string& parameter() const noexcept { return parameter_; }

private:
    std::string parameter_;
};

// Outcome of validating a parameter set: empty `parameter` means valid.
struct ParameterCheck {
    std::string parameter;
    std::string message;
    bool ok() const noexcept { return parameter.empty(); }
    void throw_if_invalid() const {
        if (!ok()) throw InvalidParameter(parameter, message);
    }
};

// Helpers that build the checks; each returns true when the value is bad.
namespace detail {
std::string format_value(double v);
bool require_positive(ParameterCheck& c, const std::string& name, double v);
bool require_positive(ParameterCheck& c, const std::string& name, const Vec3& v);
bool require_nonnegative(ParameterCheck& c, const std::string& name, const Vec3& v);
bool require_finite(ParameterCheck& c, const std::string& name, double v);
bool require_finite(ParameterCheck& c, const std::string& name, const Vec3& v);
bool require_open_unit(ParameterCheck& c, const std::string& name, double v);
// Throws InvalidParameter unless n > 0 samples on a grid t0 + i*dt with finite t0 and dt > 0.
void check_uniform_grid(double t0, double dt, std::size_t n, const std::string& what);
}  // namespace detail

}  // namespace shipbs
