# Eigen 3.4 from the system (find_package(Eigen3), e.g. Debian's libeigen3-dev) or,
# failing that, from the PyPI package cmeel-eigen, whose CMake config lives under
# site-packages/cmeel.prefix/ where CMake does not look by itself.
macro(shipbs_find_eigen)
  find_package(Eigen3 3.4 CONFIG QUIET)
  if(NOT Eigen3_FOUND)
    find_package(Python COMPONENTS Interpreter QUIET)
    if(Python_EXECUTABLE)
      execute_process(
        COMMAND "${Python_EXECUTABLE}" -c
          "import sys, pathlib; print(';'.join(str(p / 'cmeel.prefix') for p in map(pathlib.Path, sys.path) if (p / 'cmeel.prefix').is_dir()))"
        OUTPUT_VARIABLE _shipbs_cmeel_prefixes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      list(APPEND CMAKE_PREFIX_PATH ${_shipbs_cmeel_prefixes})
    endif()
    find_package(Eigen3 3.4 CONFIG REQUIRED)
  endif()
  message(STATUS "shipbs: Eigen3 ${Eigen3_VERSION} from ${Eigen3_DIR}")
endmacro()
