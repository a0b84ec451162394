// The allocator "pseudo_inverse": the weighted pseudo-inverse followed by clipping to the box,
//      f = clamp(P tau, lower, upper),  P = W^-1 B' (B W^-1 B')^-1   (Fossen 2021 (11.38)),
// the textbook baseline of Fossen 2021 §11.2.2 (MSS allocPseudoinverse, then saturation as
// a driver applies it). It solves no optimisation over the box: once a force is clipped, the
// others are not re-distributed, so it delivers less tau than "box_qp" can (and another
// direction), for one 5 x 3 product per sample. Status Ok only when B f = tau (nothing
// clipped, or the clipping happened to cost nothing), else Unattainable with what f delivers.
#pragma once

#include "shipbs/actuation/allocation.hpp"

namespace shipbs {

class PseudoInverseAllocator {
public:
    // Throws InvalidParameter naming the field (B of rank < 3 included).
    explicit PseudoInverseAllocator(const AllocationParams& params);

    // f = clamp(P tau): Ok when B f = tau, else Unattainable; NonFiniteInput /
    // InvalidActuatorBounds as every allocator (out.f = clamp(0), nothing solved). The warm
    // start is not used (nothing iterates).
    Status allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                    const WorkingSet* warm_start = nullptr) const noexcept;

    // The unclipped f = P tau.
    Vec5 pseudo_inverse(const Vec3& tau) const noexcept { return P_ * tau; }
    const AllocationParams& params() const noexcept { return params_; }
    const Mat53& pseudo_inverse_matrix() const noexcept { return P_; }

private:
    AllocationParams params_;
    Mat53 P_;
};

}  // namespace shipbs
