// Thrust allocation (SPEC §12): the shared types (allocation.hpp), every registered allocator
// (actuation/allocators.hpp: "box_qp", the exact box-constrained ThrustAllocator, the default;
// "pseudo_inverse", Fossen's weighted pseudo-inverse clipped to the box) and Allocator, which
// holds any of them (allocator.hpp). docs/actuators.md says how to choose.
#pragma once

#include "shipbs/actuation/allocation.hpp"
#include "shipbs/actuation/allocator.hpp"
