// References that need the measured pose every sample (guidance) or that run a
// reference model sample by sample. The simulator calls update() once per sample,
// before the controller, with the pose the controller is given (SPEC §13).
#pragma once

#include <vector>

#include "shipbs/los_guidance.hpp"
#include "shipbs/reference.hpp"
#include "shipbs/reference_model.hpp"

namespace shipbs {

class FeedbackReference {
public:
    virtual ~FeedbackReference() = default;
    virtual void reset(const Vec3& eta0) noexcept = 0;
    // eta_d, eta_d', eta_d'' for the sample at time t. Never throws or allocates;
    // on a non-finite measurement it returns the last reference and NonFiniteInput.
    virtual Status update(double t, const Vec3& eta_measured, ReferenceSample& out) noexcept = 0;
};

// A schedule of set-points through the third-order reference model: from time
// times[i] on, the input of the model is setpoints[i] (before times[0]: eta0).
class SetpointReference final : public FeedbackReference {
public:
    // Throws InvalidParameter (sizes differ, times not increasing, non-finite values).
    SetpointReference(std::vector<double> times, std::vector<Vec3> setpoints, const ReferenceModelParams& model,
                      double h);
    void reset(const Vec3& eta0) noexcept override;
    Status update(double t, const Vec3& eta_measured, ReferenceSample& out) noexcept override;

private:
    std::vector<double> times_;
    std::vector<Vec3> setpoints_;
    ThirdOrderReferenceModel model_;
    Vec3 eta0_{Vec3::Zero()};
};

// Path following: LOS / ILOS / ALOS heading and the leg speed, both through the
// reference model (axis 0 filters the speed U_d, axis 2 the heading psi_d; axis 1 is
// unused). The controller gets a heading-and-speed reference: the position part of
// eta_d is the measured position (no along-path timing to track), and
//   eta_d' = [U_d cos psi_d, U_d sin psi_d, r_d],
//   eta_d'' = [U_d' cos psi_d - U_d r_d sin psi_d, U_d' sin psi_d + U_d r_d cos psi_d, r_d'].
class PathFollowingReference final : public FeedbackReference {
public:
    PathFollowingReference(const LosGuidanceParams& guidance, const ReferenceModelParams& model, double h);
    void reset(const Vec3& eta0) noexcept override;
    Status update(double t, const Vec3& eta_measured, ReferenceSample& out) noexcept override;

    const GuidanceCommand& command() const noexcept { return command_; }
    const LosGuidance& guidance() const noexcept { return guidance_; }

private:
    LosGuidance guidance_;
    ThirdOrderReferenceModel model_;
    GuidanceCommand command_;
    ReferenceSample last_;
};

}  // namespace shipbs
