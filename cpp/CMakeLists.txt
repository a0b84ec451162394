# Before target_include_directories: its INSTALL_INTERFACE needs CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)

add_library(shipbs_core
  src/actuator_limits.cpp
  src/actuator_system.cpp
  src/checked.cpp
  src/controller.cpp
  src/cybership2_actuators.cpp
  src/disturbance.cpp
  src/disturbance_observer.cpp
  src/filter_compensator.cpp
  src/integrators.cpp
  src/l1_quadratic.cpp
  src/levant_differentiator.cpp
  src/parameter_error.cpp
  src/reference.cpp
  src/saturation_aware.cpp
  src/simulator.cpp
  src/thrust_allocation.cpp
  src/vessel_model.cpp
)
add_library(shipbs::core ALIAS shipbs_core)
set_target_properties(shipbs_core PROPERTIES EXPORT_NAME core OUTPUT_NAME shipbs POSITION_INDEPENDENT_CODE ON)
target_compile_features(shipbs_core PUBLIC cxx_std_17)
target_include_directories(shipbs_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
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
