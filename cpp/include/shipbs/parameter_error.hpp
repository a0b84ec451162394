// Construction-time validation: the only place shipbs throws.
#pragma once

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

namespace detail {
// A double as the messages print it (17 significant digits).
std::string format_value(double v);
}  // namespace detail

}  // namespace shipbs
