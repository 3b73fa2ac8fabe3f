include(GoogleTest)

# Shared test support: allocation counting (interposes malloc/new, so it is an OBJECT library
# linked into each test executable), seeded RNG, Eigen comparisons, CLI runner.
add_library(mcid_test_alloc OBJECT support/alloc_counter.cpp)
add_library(mcid_test_support STATIC support/cli_runner.cpp)
target_include_directories(mcid_test_support PUBLIC support)
target_link_libraries(mcid_test_support PUBLIC GTest::gtest Eigen3::Eigen mcid::model)
target_compile_definitions(mcid_test_support PUBLIC
  MCID_EXE="$<TARGET_FILE:mcid>"
  MCID_SOURCE_ROOT="${PROJECT_SOURCE_DIR}"
  MCID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# mcid_add_test(<name> SOURCES ... LIBS ... [LABELS unit|cli|slow])
# One gtest executable; each TEST becomes a CTest case carrying the labels.
# Default label: unit. Tests labelled `slow` are excluded from the default run (scripts/test.sh).
function(mcid_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:mcid_test_alloc>)
  target_link_libraries(${name} PRIVATE mcid_test_support GTest::gtest_main ${ARG_LIBS})
  add_dependencies(${name} mcid)
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    # gtest_discover_tests splits a list given in PROPERTIES, which would lose labels silently.
    message(FATAL_ERROR "mcid_add_test(${name}): give one label (unit, cli or slow), got ${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

mcid_add_test(test_support SOURCES support/test_support.cpp)
mcid_add_test(test_cli_basics SOURCES app/test_cli_basics.cpp LABELS cli)
# mcid campaign / mcid reproduce: expansion, merge and reports (cli), real runs (slow).
mcid_add_test(test_campaign_cli SOURCES app/test_campaign_cli.cpp
              LIBS nlohmann_json::nlohmann_json mcid::config LABELS cli)
mcid_add_test(test_campaign_slow SOURCES app/test_campaign_slow.cpp LIBS nlohmann_json::nlohmann_json
              LABELS slow TIMEOUT 1800)
mcid_add_test(test_cli_bench SOURCES app/test_cli_bench.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
mcid_add_test(test_config_loader SOURCES app/test_config_loader.cpp app/test_controller_params_loader.cpp
              app/test_wbc_scenario_loader.cpp LIBS mcid::config)

foreach(module core model optimization planning control bullet_sim)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(replay)  # app/replay: the page's data, and the page in headless chromium

# The module graph (tests/architecture/check_layering.py): checked by the build, so that a forbidden
# include (e.g. control including a planning optimiser) fails it, and by CTest, with a self-test
# proving that the check catches planted violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(mcid_layering_check ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layering.py)
file(GLOB_RECURSE mcid_layered_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.?pp ${PROJECT_SOURCE_DIR}/model/*.?pp
     ${PROJECT_SOURCE_DIR}/optimization/*.?pp ${PROJECT_SOURCE_DIR}/planning/*.?pp
     ${PROJECT_SOURCE_DIR}/control/*.?pp ${PROJECT_SOURCE_DIR}/testing/*.?pp
     ${PROJECT_SOURCE_DIR}/bullet_sim/*.?pp ${PROJECT_SOURCE_DIR}/app/config/*.?pp)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp
                   COMMAND Python3::Interpreter ${mcid_layering_check} ${PROJECT_SOURCE_DIR}
                   COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp
                   DEPENDS ${mcid_layering_check} ${mcid_layered_sources}
                           ${PROJECT_SOURCE_DIR}/app/config/CMakeLists.txt
                   COMMENT "Checking the includes against the module graph" VERBATIM)
add_custom_target(mcid_layering ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp)
add_test(NAME layering COMMAND Python3::Interpreter ${mcid_layering_check} ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
         COMMAND Python3::Interpreter ${mcid_layering_check} ${PROJECT_SOURCE_DIR} --self-test)
# No robot named in the libraries (issue 16.3): the names come from the shipped configs and URDFs.
set(mcid_robot_names_check ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_robot_names.py)
add_test(NAME no_robot_names_in_libraries
         COMMAND Python3::Interpreter ${mcid_robot_names_check} ${PROJECT_SOURCE_DIR})
add_test(NAME no_robot_names_self_test
         COMMAND Python3::Interpreter ${mcid_robot_names_check} ${PROJECT_SOURCE_DIR} --self-test)
# One enumerator style and one toString (issue 15.4): kCamelCase enumerators, a MCID_ENUM_NAMES table.
set(mcid_enums_check ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_enums.py)
add_test(NAME enums_kcamelcase_with_names
         COMMAND Python3::Interpreter ${mcid_enums_check} ${PROJECT_SOURCE_DIR})
add_test(NAME enums_self_test
         COMMAND Python3::Interpreter ${mcid_enums_check} ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(layering layering_self_test no_robot_names_in_libraries
                     no_robot_names_self_test enums_kcamelcase_with_names enums_self_test
                     PROPERTIES LABELS unit TIMEOUT 120)

# find_package(mcid) from a downstream project against the install tree.
add_test(NAME downstream_find_package
         COMMAND ${CMAKE_COMMAND}
           -DMCID_BUILD_DIR=${PROJECT_BINARY_DIR}
           -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
           -DEXAMPLES_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples
           -DPYTHON=/usr/bin/python3
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream_work
           -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.cmake)
set_tests_properties(downstream_find_package PROPERTIES LABELS "unit;install" TIMEOUT 1500)
