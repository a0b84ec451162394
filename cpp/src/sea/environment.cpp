#include "shipbs/sea/environment.hpp"

namespace shipbs {

static ParameterCheck prefixed(ParameterCheck c, const std::string& prefix) {
    if (!c.ok()) {
        c.parameter = prefix + c.parameter;
        c.message = prefix + c.message;
    }
    return c;
}

ParameterCheck check(const EnvironmentParams& p) {
    ParameterCheck c = prefixed(check(p.current), "current.");
    if (c.ok()) c = prefixed(check(p.waves), "wave.");  // its name in the field list
    if (c.ok()) c = prefixed(check(p.wave_drift), "wave_drift.");
    return c;
}

}  // namespace shipbs
