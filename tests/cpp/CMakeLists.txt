# C++ tests (doctest from Debian's doctest-dev). Three ctest entries per build:
#   unit        - every fast test (all but suite "scenario"), seconds even under ASan/UBSan
#   scenario    - the paper's 300 s closed-loop scenarios (suite "scenario")
#   allocations - its own binary, because it replaces global operator new/delete
# plus, when valgrind is found and SHIPBS_SANITIZE is off, unit_memcheck: the unit
# suite under valgrind memcheck with a reduced property-test case count, without the
# long closed-loop cases (suite "closed_loop" and the measurement-burst scenario; ASan
# covers them, and shorter simulator runs remain under valgrind), and without the accuracy
# cases whose truth is long double (suite "long_double": valgrind computes long double as double).
find_package(doctest REQUIRED)

add_executable(shipbs_tests
  main.cpp
  test_vessel_model.cpp
  test_parameters.cpp
  test_levant_differentiator.cpp
  test_noise_filters.cpp
  test_disturbance_observer.cpp
  test_closed_forms.cpp
  test_fixed_power.cpp
  test_integrators.cpp
  test_status.cpp
  test_property.cpp
  test_reliability.cpp
  test_scenario.cpp
  test_rejected_samples.cpp
  test_edge_cases.cpp
  test_run_metrics.cpp
  test_normal_generator.cpp
  test_batch.cpp

  test_simulator_monitor.cpp
  test_checked.cpp
  no_exceptions_user.cpp
  test_reference_model.cpp
  test_waypoint_trajectory.cpp
  test_guidance.cpp
  test_environment.cpp
  test_sensor.cpp
  test_state_estimators.cpp
  test_thrust_allocation.cpp
  test_cybership2_actuators.cpp
  test_saturation_aware.cpp
  test_pipeline.cpp
  test_field_lists.cpp
  test_laws.cpp
  test_estimators.cpp
  test_allocators.cpp)
# A user translation unit built without exceptions: the public headers must compile so.
set_source_files_properties(no_exceptions_user.cpp PROPERTIES COMPILE_OPTIONS -fno-exceptions)
find_package(Threads REQUIRED)  # test_reliability.cpp runs simulations on std::thread
target_link_libraries(shipbs_tests PRIVATE shipbs::core doctest::doctest Threads::Threads)
target_include_directories(shipbs_tests PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)  # white-box tests of internal kernels
target_compile_options(shipbs_tests PRIVATE ${SHIPBS_WARNINGS})

add_executable(shipbs_allocation_test test_allocations.cpp test_contract.cpp)
target_link_libraries(shipbs_allocation_test PRIVATE shipbs::core doctest::doctest)
# the composed sample the latency benchmark times (bench/composed_sample.hpp)
target_include_directories(shipbs_allocation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../bench)
target_compile_options(shipbs_allocation_test PRIVATE ${SHIPBS_WARNINGS})

# Under ASan/UBSan the test sources (not the library) compile at -O1 with line tables
# only: about half the compile time of -O2 -g, reports keep file:line.
if(SHIPBS_SANITIZE)
  target_compile_options(shipbs_tests PRIVATE -O1 -g1)
  target_compile_options(shipbs_allocation_test PRIVATE -O1 -g1)
endif()

add_test(NAME unit COMMAND shipbs_tests --test-suite-exclude=scenario)
add_test(NAME scenario COMMAND shipbs_tests --test-suite=scenario)
add_test(NAME allocations COMMAND shipbs_allocation_test)
set_tests_properties(unit PROPERTIES LABELS "unit")
set_tests_properties(scenario PROPERTIES LABELS "scenario;long")
set_tests_properties(allocations PROPERTIES LABELS "unit")

if(NOT SHIPBS_SANITIZE)
  find_program(SHIPBS_VALGRIND valgrind)
  if(SHIPBS_VALGRIND)
    # --fair-sched=yes: valgrind runs one thread at a time, and its default lock can starve one
    # for a whole batch (run_batch's calling thread then never polls its monitor).
    add_test(NAME unit_memcheck
      COMMAND ${SHIPBS_VALGRIND} --tool=memcheck --fair-sched=yes --error-exitcode=1 --leak-check=full
              --errors-for-leak-kinds=definite,indirect --quiet
              $<TARGET_FILE:shipbs_tests> --test-suite-exclude=scenario,closed_loop,long_double
              "--test-case-exclude=measurement bursts*")
    set_tests_properties(unit_memcheck PROPERTIES LABELS "memcheck" ENVIRONMENT "SHIPBS_PROPERTY_CASES=20")
  endif()
endif()
