cmake_minimum_required(VERSION 3.22)
project(mcid VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Inverse-dynamics whole-body control without joint torque feedback")

# Release by default: the per-tick budgets in the README are measured in Release.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_SHARED_LIBS "Build mcid's libraries as shared libraries" ON)
option(MCID_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MCID_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(MCID_BUILD_PYTHON "Build the Python bindings (import mcid; needs pybind11-dev)" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(McidDependencies)
include(McidModule)
include(McidCompileOptions)

# Where the shipped robot and configuration live, for tools and tests run from the build tree.
set(MCID_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Modules in dependency order: core -> {model, optimization} -> planning -> control -> bullet_sim
# -> app. The solver library (optimization) does not depend on the rigid-body model.
set(MCID_MODULES core model optimization planning control testing bullet_sim)
set(mcid_umbrella_deps "")
foreach(module IN LISTS MCID_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
    if(NOT module STREQUAL "testing")  # the test rig is not part of the umbrella
      list(APPEND mcid_umbrella_deps mcid::${module})
    endif()
  endif()
endforeach()
add_subdirectory(app)  # mcid::config (the one YAML reader) and the `mcid` executable

# Umbrella target: everything a downstream controller needs.
add_library(mcid_all INTERFACE)
set_target_properties(mcid_all PROPERTIES EXPORT_NAME mcid)
target_link_libraries(mcid_all INTERFACE ${mcid_umbrella_deps} mcid::config)
add_library(mcid::mcid ALIAS mcid_all)
install(TARGETS mcid_all EXPORT mcid-targets)

if(MCID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MCID_BUILD_PYTHON)
  add_subdirectory(python)  # `import mcid`
endif()
if(MCID_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Package export: find_package(mcid) gives mcid::model ... mcid::mcid.
include(CMakePackageConfigHelpers)
install(EXPORT mcid-targets NAMESPACE mcid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcid)
configure_package_config_file(cmake/mcid-config.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/mcid-config.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcid)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/mcid-config-version.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mcid-config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/mcid-config-version.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mcid)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mcid/data)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mcid/config)
