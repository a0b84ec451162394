// doctest runner with one extra option: --property-cases=N (or the environment
// variable SHIPBS_PROPERTY_CASES) sets how many random cases the property test runs.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "test_support.hpp"

namespace shipbs::test {
long g_property_cases = 0;
}

int main(int argc, char** argv) {
    if (const char* env = std::getenv("SHIPBS_PROPERTY_CASES")) shipbs::test::g_property_cases = std::atol(env);
    std::vector<char*> rest;
    const char* flag = "--property-cases=";
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], flag, std::strlen(flag)) == 0)
            shipbs::test::g_property_cases = std::atol(argv[i] + std::strlen(flag));
        else
            rest.push_back(argv[i]);
    }
    doctest::Context context(static_cast<int>(rest.size()), rest.data());
    return context.run();
}
