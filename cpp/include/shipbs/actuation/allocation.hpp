// What every thrust allocator shares (SPEC §12): five generalised actuator forces f with
// tau = B f, B a constant 3 x 5 configuration matrix of rank 3; the parameters, the result
// of one allocation and the checks of a sample's inputs. The allocators themselves are
// slots (actuation/allocators.hpp, one registration line each).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"

namespace shipbs {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat35 = Eigen::Matrix<double, 3, 5>;
using Mat53 = Eigen::Matrix<double, 5, 3>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

struct AllocationParams {
    Mat35 B{Mat35::Zero()};            // tau = B f; must have rank 3
    Vec5 effort_weight{Vec5::Ones()};  // W (diagonal) > 0
    Vec3 error_weight{Vec3::Ones()};   // Q (diagonal) > 0, on [N, N, N m]
    double tie_break = 1e-6;           // mu > 0: effort weight when tau is unattainable
    int max_iterations = 20;           // active-set iteration bound (>= 5)
};

ParameterCheck check(const AllocationParams& p);

// Which bound each f_i is held at by the active-set method: -1 lower, +1 upper, 0 free.
using WorkingSet = std::array<std::int8_t, 5>;

struct AllocationResult {
    Vec5 f{Vec5::Zero()};    // generalised actuator forces, within the box
    Vec3 tau{Vec3::Zero()};  // B f: what they deliver
    int iterations = 0;      // active-set iterations (0 when tau is attainable)
    Status status = Status::Ok;
    WorkingSet working_set{};  // the least-squares optimum's (Unattainable); all free otherwise
};

// The weighted pseudo-inverse W^-1 B' (B W^-1 B')^-1 (Fossen 2021 (11.38)): f = P tau is
// the least-effort f' W f solution of B f = tau without bounds.
Mat53 weighted_pseudo_inverse(const Mat35& B, const Vec5& effort_weight);

// The inputs every allocator refuses the same way: a non-finite tau (NonFiniteInput) or
// bounds that are not finite with lower <= upper (InvalidActuatorBounds). Returns Ok when the
// sample can be solved; otherwise the status, with out.f = 0 clamped to the box (0 when the
// box is invalid), out.tau = B out.f, nothing solved.
Status refuse_invalid_sample(const Mat35& B, const Vec3& tau, const Vec5& lower, const Vec5& upper,
                             AllocationResult& out) noexcept;

// B f = tau to the round-off of the sizes involved (1e-11 of them).
bool delivers(const Mat35& B, const Vec5& f, const Vec3& tau) noexcept;

}  // namespace shipbs
