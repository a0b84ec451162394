#include "in_use.hpp"

#include <pybind11/pybind11.h>

#include <map>
#include <stdexcept>
#include <string>

namespace shipbs_py {

static std::map<const shipbs::Controller*, const char*>& users() {
    static std::map<const shipbs::Controller*, const char*> u;
    return u;
}

InUse::InUse(const shipbs::Controller* controller, const char* what) : controller_(controller) {
    const auto it = users().find(controller);
    if (it != users().end())
        throw std::runtime_error(std::string("this Controller is in use by ") + it->second +
                                 " (another thread): a Controller holds the loop's state, so " + what +
                                 " now would change both results; give each thread its own controller");
    users()[controller] = what;
}

InUse::~InUse() { users().erase(controller_); }

}  // namespace shipbs_py
