# The one place where YAML is read into the modules' plain parameter structs, split per module so
# that a build links only the loaders (and the libraries) it uses: a robot-side controller links
# mcid::control and mcid::control_config, and no Bullet.
#   mcid::model_config      the YAML reader, data paths, robot configuration   (model)
#   mcid::planning_config   contact plans, stances                             (planning)
#   mcid::control_config    controller presets                                 (control)
#   mcid::bullet_sim_config the robot's plant section, scenarios               (bullet_sim)
#   mcid::config            all four
# Headers: include/mcid/config/. The YAML reader (src/yaml_node.hpp) is internal: the loader
# libraries share it through mcid::model_config, and yaml-cpp stays private to each.
function(mcid_add_config_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS" ${ARGN})
  mcid_add_module(${name} SOURCES ${ARG_SOURCES} PUBLIC_DEPS ${ARG_PUBLIC_DEPS}
                  PRIVATE_DEPS PkgConfig::YAMLCPP)
  target_include_directories(mcid_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endfunction()

mcid_add_config_module(model_config
  SOURCES src/yaml_node.cpp src/paths.cpp src/robot_config_loader.cpp
  PUBLIC_DEPS mcid::model)
# Build-tree binaries read the source tree's data; installed ones find theirs relative to the
# installed library (paths.hpp, dataRoot()).
file(RELATIVE_PATH mcid_libdir_to_data "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/mcid")
target_compile_definitions(mcid_model_config PRIVATE
  MCID_SOURCE_ROOT="${MCID_SOURCE_DATA_DIR}"
  MCID_INSTALL_DATA_ROOT="${CMAKE_INSTALL_FULL_DATADIR}/mcid"
  MCID_LIBDIR_TO_DATA_ROOT="${mcid_libdir_to_data}")
target_link_libraries(mcid_model_config PRIVATE ${CMAKE_DL_LIBS})

mcid_add_config_module(planning_config
  SOURCES src/plan_loader.cpp src/stance_loader.cpp src/robot_stance_loader.cpp
  PUBLIC_DEPS mcid::model_config mcid::planning)

mcid_add_config_module(control_config
  SOURCES src/controller_params_loader.cpp
  PUBLIC_DEPS mcid::model_config mcid::control)

# Campaigns and the outcome table name scenarios: they sit with the scenario loader.
mcid_add_config_module(bullet_sim_config
  SOURCES src/plant_config_loader.cpp src/sensors_reader.cpp src/scenario_loader.cpp
          src/campaign_loader.cpp src/outcome_table_loader.cpp
  PUBLIC_DEPS mcid::planning_config mcid::control_config mcid::bullet_sim)

add_library(mcid_config INTERFACE)
add_library(mcid::config ALIAS mcid_config)
set_target_properties(mcid_config PROPERTIES EXPORT_NAME config)
target_link_libraries(mcid_config INTERFACE mcid::model_config mcid::planning_config
                                            mcid::control_config mcid::bullet_sim_config)
install(TARGETS mcid_config EXPORT mcid-targets)
