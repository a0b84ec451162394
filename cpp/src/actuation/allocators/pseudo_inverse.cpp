#include "shipbs/actuation/allocators/pseudo_inverse.hpp"

namespace shipbs {

PseudoInverseAllocator::PseudoInverseAllocator(const AllocationParams& params)
    : params_((check(params).throw_if_invalid(), params)),
      P_(weighted_pseudo_inverse(params.B, params.effort_weight)) {}

Status PseudoInverseAllocator::allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                                        const WorkingSet*) const noexcept {
    out.iterations = 0;
    out.working_set.fill(0);
    if (const Status refused = refuse_invalid_sample(params_.B, tau, lower, upper, out); refused != Status::Ok)
        return refused;
    out.f = (P_ * tau).cwiseMax(lower).cwiseMin(upper);  // (11.38), then saturation
    out.tau = params_.B * out.f;
    out.status = delivers(params_.B, out.f, tau) ? Status::Ok : Status::Unattainable;
    return out.status;
}

}  // namespace shipbs
