# Before target_include_directories: its INSTALL_INTERFACE needs CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)

add_library(shipbs_core
  src/actuator_limits.cpp
  src/actuator_system.cpp
  src/autopilot.cpp
  src/batch.cpp
  src/checked.cpp
  src/controller.cpp
  src/cybership2_actuators.cpp
  src/disturbance.cpp
  src/disturbance_observer.cpp
  src/environment.cpp
  src/feedback_reference.cpp
  src/filter_compensator.cpp
  src/fixed_power.cpp
  src/integrators.cpp
  src/kalman_filter.cpp
  src/l1_quadratic.cpp
  src/levant_differentiator.cpp
  src/los_guidance.cpp
  src/noise_level.cpp
  src/normal_generator.cpp
  src/ocean_current.cpp
  src/parameter_error.cpp
  src/passive_observer.cpp
  src/reference.cpp
  src/reference_model.cpp
  src/robust_gains.cpp
  src/route.cpp
  src/run_metrics.cpp
  src/saturation_aware.cpp
  src/second_order_differentiator.cpp
  src/sensor.cpp
  src/simulator.cpp
  src/state_estimator.cpp
  src/thrust_allocation.cpp
  src/vessel_model.cpp
  src/wave_drift.cpp
  src/wave_motion.cpp
  src/waypoint_trajectory.cpp
)
add_library(shipbs::core ALIAS shipbs_core)
set_target_properties(shipbs_core PROPERTIES EXPORT_NAME core OUTPUT_NAME shipbs POSITION_INDEPENDENT_CODE ON)
if(SHIPBS_UNITY_BUILD)
  set_target_properties(shipbs_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
endif()
target_compile_features(shipbs_core PUBLIC cxx_std_17)
target_include_directories(shipbs_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)  # run_batch's worker threads
target_link_libraries(shipbs_core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(shipbs_core PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shipbs_core PUBLIC Eigen3::Eigen)
target_compile_options(shipbs_core PRIVATE ${SHIPBS_WARNINGS})

# Install tree with a package config: find_package(shipbs) pulls in Eigen3.
# The Python wheel does not install these (component "dev").
if(NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  install(TARGETS shipbs_core EXPORT shipbsTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/shipbs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT shipbsTargets NAMESPACE shipbs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipbs)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shipbsConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/shipbsConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipbs)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shipbsConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shipbsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/shipbsConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipbs)
endif()
