cmake_minimum_required(VERSION 3.18)
project(shipbs VERSION 0.1.0 LANGUAGES CXX)

option(SHIPBS_BUILD_PYTHON "Build the Python extension module shipbs._core" OFF)
option(SHIPBS_BUILD_TESTS "Build the C++ tests (doctest)" OFF)
option(SHIPBS_BUILD_BENCH "Build the C++ latency benchmarks" OFF)
option(SHIPBS_BUILD_EXAMPLES "Build the C++ examples" OFF)
option(SHIPBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Compiles the library in batches of 10 files: a build from scratch takes ~25 % less time
# (scripts/test.sh, which builds it three times); an edit recompiles its whole batch.
option(SHIPBS_UNITY_BUILD "Compile the library as a unity build" OFF)

# On for development builds; off for pip installs, where another compiler's new warning
# must not fail a user's build.
if(SKBUILD)
  option(SHIPBS_WERROR "Treat warnings as errors in the library and its tests" OFF)
else()
  option(SHIPBS_WERROR "Treat warnings as errors in the library and its tests" ON)
endif()

# The warning gate of the library and its C++ tests (the bindings and third-party
# headers are not held to it: Eigen and pybind11 are included as system headers).
set(SHIPBS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
if(SHIPBS_WERROR)
  list(APPEND SHIPBS_WARNINGS -Werror)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/FindEigenWithCmeel.cmake)
shipbs_find_eigen()

if(SHIPBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cpp)

if(SHIPBS_BUILD_PYTHON)
  add_subdirectory(python_bindings)
endif()

if(SHIPBS_BUILD_TESTS OR SHIPBS_BUILD_EXAMPLES)
  enable_testing()  # the examples register themselves as smoke tests
endif()

if(SHIPBS_BUILD_TESTS)
  add_subdirectory(tests/cpp)
endif()

if(SHIPBS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SHIPBS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
