# The extension module shipbs._core. Built by scikit-build-core (pip install .),
# which sets SHIPBS_BUILD_PYTHON=ON and SKBUILD; a plain CMake build can also
# enable it (pybind11 located through the running Python).
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
if(NOT SKBUILD)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
    OUTPUT_VARIABLE _shipbs_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  list(APPEND CMAKE_PREFIX_PATH "${_shipbs_pybind11_dir}")
endif()
find_package(pybind11 CONFIG REQUIRED)

# pybind11 turns on link-time optimisation by default. It optimises only this glue (the library
# shipbs_core is compiled without it), costs most of a pip install's compile time, and does not
# pay: docs/benchmarks.md, "LTO". Asked for with -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=ON.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()

pybind11_add_module(_core MODULE
  module.cpp conversions.cpp status.cpp model.cpp references.cpp disturbances.cpp
  components.cpp controllers.cpp simulation.cpp params.cpp structs.cpp in_use.cpp init_guard.cpp
  noise.cpp missions.cpp sensing.cpp batch.cpp scores.cpp noise_generators.cpp actuators.cpp
  simulated_plant.cpp)
target_link_libraries(_core PRIVATE shipbs::core)
if(SHIPBS_UNITY_BUILD)
  set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
endif()
target_compile_options(_core PRIVATE -Wall -Wextra)

if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION shipbs COMPONENT python)
endif()
