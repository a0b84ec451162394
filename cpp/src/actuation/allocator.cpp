#include "shipbs/actuation/allocator.hpp"

#include <string>

#include "shipbs/core/parameter_error.hpp"

namespace shipbs {

const char* to_string(AllocatorKind kind) noexcept {
    switch (kind) {
#define SHIPBS_ALLOCATOR_NAME(Kind, code, name, Class) \
    case AllocatorKind::Kind: return name;
        SHIPBS_ALLOCATORS(SHIPBS_ALLOCATOR_NAME)
#undef SHIPBS_ALLOCATOR_NAME
    }
    return "unknown";
}

bool is_registered(AllocatorKind kind) noexcept {
    for (const AllocatorKind k : kAllocatorKinds)
        if (k == kind) return true;
    return false;
}

namespace {

AllocatorKind registered(AllocatorKind kind) {
    if (!is_registered(kind)) {
        std::string names;
        for (const AllocatorKind k : kAllocatorKinds)
            names += std::string(names.empty() ? "'" : ", '") + to_string(k) + "'";
        ParameterCheck c;
        c.parameter = "allocator";
        c.message = "allocator must be one of " + names + ", got code " +
                    std::to_string(static_cast<std::int32_t>(kind));
        c.throw_if_invalid();
    }
    return kind;
}

}  // namespace

Allocator::Variant Allocator::make(AllocatorKind kind, const AllocationParams& params) {
    switch (kind) {
#define SHIPBS_ALLOCATOR_MAKE(Kind, code, name, Class) \
    case AllocatorKind::Kind: return Variant(std::in_place_type<Class>, params);
        SHIPBS_ALLOCATORS(SHIPBS_ALLOCATOR_MAKE)
#undef SHIPBS_ALLOCATOR_MAKE
    }
    return Variant(std::in_place_index<0>, params);  // not reached: the kind was checked
}

Allocator::Allocator(AllocatorKind kind, const AllocationParams& params)
    : kind_(registered(kind)), allocator_(make(kind, params)) {}

// std::visit: the variant is never valueless (an allocator's copy and move do not throw).
Status Allocator::allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                           const WorkingSet* warm_start) const noexcept {
    return std::visit([&](const auto& a) noexcept { return a.allocate(tau, lower, upper, out, warm_start); },
                      allocator_);
}

const AllocationParams& Allocator::params() const noexcept {
    return std::visit([](const auto& a) noexcept -> const AllocationParams& { return a.params(); }, allocator_);
}

}  // namespace shipbs
