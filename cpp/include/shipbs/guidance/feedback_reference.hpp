// References that need the measured pose every sample (guidance) or that run a
// reference model sample by sample. The simulator calls update() once per sample,
// before the controller, with the pose the controller is given (SPEC §13).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "shipbs/guidance/los_guidance.hpp"
#include "shipbs/guidance/reference_model.hpp"
#include "shipbs/model/reference.hpp"

namespace shipbs {

class FeedbackReference {
public:
    virtual ~FeedbackReference() = default;
    virtual void reset(const Vec3& eta0) noexcept = 0;
    // eta_d, eta_d', eta_d'' for the sample at time t from the pose (and body velocity) the
    // controller is given. Never throws or allocates; on a non-finite measurement it returns
    // the last reference and NonFiniteInput.
    virtual Status update(double t, const Vec3& eta_measured, const Vec3& nu_measured,
                          ReferenceSample& out) noexcept = 0;
    // The same without a velocity measurement (taken as 0).
    Status update(double t, const Vec3& eta_measured, ReferenceSample& out) noexcept {
        return update(t, eta_measured, Vec3::Zero(), out);
    }
    // A copy of this reference, configuration and state (run_batch gives each run its own,
    // so that runs share no state). Allocates: not for the real-time path.
    virtual std::unique_ptr<FeedbackReference> clone() const = 0;
    // The sample period h it was built for: update() must be called every h (a run's dt).
    virtual double period() const noexcept = 0;
};

// A schedule of set-points through the third-order reference model: from time
// times[i] on, the input of the model is setpoints[i] (before times[0]: eta0).
class SetpointReference final : public FeedbackReference {
public:
    // Throws InvalidParameter (sizes differ, times not increasing, non-finite values).
    SetpointReference(std::vector<double> times, std::vector<Vec3> setpoints, const ReferenceModelParams& model,
                      double h);
    void reset(const Vec3& eta0) noexcept override;
    using FeedbackReference::update;
    Status update(double t, const Vec3& eta_measured, const Vec3& nu_measured, ReferenceSample& out) noexcept override;
    std::unique_ptr<FeedbackReference> clone() const override { return std::make_unique<SetpointReference>(*this); }
    double period() const noexcept override { return model_.period(); }

private:
    std::vector<double> times_;
    std::vector<Vec3> setpoints_;
    ThirdOrderReferenceModel model_;
    Vec3 eta0_{Vec3::Zero()};
};

// Where the position part of eta_d comes from in path following (docs/missions.md).
enum class PathPosition : std::int32_t {
    // The measured position: a heading-and-speed reference, z1 = 0 in x and y. Guidance
    // alone decides the path (plain LOS shows its crab offset in a current).
    Measured = 0,
    // A virtual target ("carrot") that sails eta_d' from the initial position: eta_d is a
    // trajectory, z1 a tracking error (the singular law (47) needs z1 != 0 where z1' != 0).
    VirtualTarget = 1,
};

// Path following: LOS / ILOS / ALOS heading and the leg speed, both through the
// reference model (axis 0 filters the speed U_d, axis 2 the heading psi_d; axis 1 is
// unused), with the guidance at the measured position. The controller gets
//   eta_d' = [U_d cos psi_d, U_d sin psi_d, r_d],
//   eta_d'' = [U_d' cos psi_d - U_d r_d sin psi_d, U_d' sin psi_d + U_d r_d cos psi_d, r_d'],
// and as the position part of eta_d the measured position or, with VirtualTarget, the
// target's: it starts in the vessel's measured state, p_d(0) = the initial position with
// p_d'(0) = the measured planar velocity v0 = [R(psi) nu]_xy (so that z1 = z1' = 0 at the
// start: no jump for any law), and sails
//   p_d' = U_d [cos psi_d, sin psi_d] + v0 e^(-w0 t),   w0 = the speed axis' omega,
//   p_d+ = p_d + h/2 (p_d'(t) + p_d'(t + h))
// (trapezoidal, as the reference model integrates a limited velocity, SPEC §13).
class PathFollowingReference final : public FeedbackReference {
public:
    PathFollowingReference(const LosGuidanceParams& guidance, const ReferenceModelParams& model, double h,
                           PathPosition position = PathPosition::Measured);
    void reset(const Vec3& eta0) noexcept override;
    using FeedbackReference::update;
    Status update(double t, const Vec3& eta_measured, const Vec3& nu_measured, ReferenceSample& out) noexcept override;
    std::unique_ptr<FeedbackReference> clone() const override {
        return std::make_unique<PathFollowingReference>(*this);
    }
    double period() const noexcept override { return model_.period(); }

    const GuidanceCommand& command() const noexcept { return command_; }
    const LosGuidance& guidance() const noexcept { return guidance_; }
    const ThirdOrderReferenceModel& model() const noexcept { return model_; }
    PathPosition position() const noexcept { return position_; }

private:
    LosGuidance guidance_;
    ThirdOrderReferenceModel model_;
    PathPosition position_;
    GuidanceCommand command_;
    ReferenceSample last_;
    Eigen::Vector2d target_{Eigen::Vector2d::Zero()};          // the virtual target's position
    Eigen::Vector2d start_velocity_{Eigen::Vector2d::Zero()};  // v0 e^(-w0 t) of the current sample
    bool first_ = true;
    double decay_ = 1.0;  // e^(-w0 h)
};

}  // namespace shipbs
