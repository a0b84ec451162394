// Construction without exceptions: each try_make_* validates first and returns either
// the object or the failed ParameterCheck (naming the field and the value), like
// std::optional with a reason. For code built with -fno-exceptions (docs/cpp.md); the
// constructors themselves throw InvalidParameter on the same checks.
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include "shipbs/controller.hpp"
#include "shipbs/disturbance_observer.hpp"
#include "shipbs/filter_compensator.hpp"
#include "shipbs/levant_differentiator.hpp"
#include "shipbs/parameter_error.hpp"
#include "shipbs/simulator.hpp"
#include "shipbs/vessel_model.hpp"

namespace shipbs {

template <class T>
class Checked {
public:
    // The failure (check.ok() must be false).
    Checked(ParameterCheck failed) : check_(std::move(failed)) {}  // NOLINT: implicit on purpose
    // The object, built in place from `args` (their check has passed).
    template <class... Args>
    explicit Checked(std::in_place_t, Args&&... args) : value_(std::in_place, std::forward<Args>(args)...) {}

    bool ok() const noexcept { return value_.has_value(); }
    explicit operator bool() const noexcept { return ok(); }
    // The failed check when !ok(); empty (ok) otherwise.
    const ParameterCheck& check() const noexcept { return check_; }

    // Only when ok().
    T& value() noexcept { return *value_; }
    const T& value() const noexcept { return *value_; }
    T& operator*() noexcept { return *value_; }
    T* operator->() noexcept { return &*value_; }
    const T* operator->() const noexcept { return &*value_; }

private:
    std::optional<T> value_;
    ParameterCheck check_;
};

Checked<VesselModel> try_make_vessel_model(const VesselParams& params = cybership2());
Checked<FiniteTimeDisturbanceObserver> try_make_observer(const VesselModel& model,
                                                         const DisturbanceObserverParams& params = {});
Checked<LevantDifferentiator> try_make_filter(const LevantDifferentiatorParams& params = {});
Checked<FilterErrorCompensator> try_make_compensator(const VesselModel& model,
                                                     const FilterCompensatorParams& params = {});
// Any kind; an unknown kind fails with parameter "kind".
Checked<std::unique_ptr<Controller>> try_make_controller(ControllerKind kind, const VesselModel& model,
                                                         const ControllerParams& params = {});
// Keeps references to its arguments, as the constructor does.
Checked<ClosedLoopSimulator> try_make_simulator(Controller& controller, const VesselModel& plant,
                                                const Reference& reference, const Disturbance& disturbance,
                                                const SimulationConfig& config);

}  // namespace shipbs
