// The box-constrained allocator "box_qp" (the default; SPEC §12), within lower <= f <= upper:
//      tau attainable (B f = tau for some f in the box):
//          f = argmin 1/2 f' W f  subject to  B f = tau, lower <= f <= upper;
//      otherwise:
//          f = argmin 1/2 (B f - tau)' Q (B f - tau) + mu/2 f' W f  over the box,
//    i.e. the weighted tau error first and effort (weight mu, small) as a tie-breaker.
// Solved exactly in bounded time, without allocation (docs/actuators.md): the attainable
// case as the projection of the origin onto a polygon in the two-dimensional null space of B
// (all 61 vertex/edge/interior candidates are checked), the unattainable one by a primal
// active-set method on the strictly convex box QP with a fixed iteration bound.
#pragma once

#include <array>

#include "shipbs/actuation/allocation.hpp"

namespace shipbs {

class ThrustAllocator {
public:
    // Throws InvalidParameter naming the field (B of rank < 3 included).
    explicit ThrustAllocator(const AllocationParams& params);

    // Unconstrained minimum-effort solution of B f = tau.
    Vec5 pseudo_inverse(const Vec3& tau) const noexcept { return P_ * tau; }

    // The documented optimum within lower <= f <= upper. Status:
    //  Ok - tau attainable, B f = tau;  Unattainable - the least-squares optimum;
    //  AllocationNotConverged - iteration bound hit (f feasible, not optimal; never
    //  observed); NonFiniteInput / InvalidActuatorBounds - out.f = clamp(0), nothing solved.
    // `warm_start`: the working set the active-set method starts from (the previous sample's,
    // which is usually the optimum's again: fewer iterations); any working set gives the same
    // optimum to round-off. nullptr: the clamped unconstrained minimiser's.
    Status allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                    const WorkingSet* warm_start = nullptr) const noexcept;

    const AllocationParams& params() const noexcept { return params_; }
    const Mat53& pseudo_inverse_matrix() const noexcept { return P_; }
    const Mat52& null_space() const noexcept { return N_; }  // B N = 0, N' W N = I

private:
    bool attainable(const Vec3& tau, const Vec5& lower, const Vec5& upper, Vec5& f) const noexcept;
    int least_squares(const Vec3& tau, const Vec5& lower, const Vec5& upper, const WorkingSet* warm_start, Vec5& f,
                      WorkingSet& working_set) const noexcept;

    // What every sample would otherwise recompute from the constant B, W, Q, mu: built once.
    struct Corner {             // the intersection of the boundary lines of f_i and f_j:
        double p0, q0, p1, q1;  // z = (b p0 - d q0, d p1 - b q1) for f_i at b and f_j at d
        bool ok;                // false: the lines are parallel
    };
    AllocationParams params_;
    Mat53 P_;                           // weighted pseudo-inverse
    Mat52 N_;                           // W-orthonormal null-space basis
    Mat5 H_;                            // B' Q B + mu W
    Mat53 G_;                           // B' Q
    Mat52 foot_;                        // row i: N_i / |N_i|^2, the foot of the perpendicular on f_i = b is b foot_i
    std::array<bool, 5> line_ok_{};     // false: f_i is fixed by tau (N_i = 0)
    std::array<Corner, 10> corners_{};  // pairs (i, j), i < j, in loop order
    // (H restricted to the free variables)^-1, zero elsewhere, for each of the 32 free sets
    // (bit i set: f_i free): the active set's subproblem solved by one product.
    std::array<Mat5, 32> h_free_inverse_{};
};

}  // namespace shipbs
