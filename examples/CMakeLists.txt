# mcid's examples: small numbered programs, built against an installed mcid (tests/downstream
# builds and runs them):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
#   01_robot_dynamics   load a robot and print its dynamics
#   02_solve_qp         solve a QP (in-house active set, and Ipopt)
#   03_feasible_region  a CoM feasible region
#   04_stand_in_bullet  stand with the whole-body controller in Bullet (the README's snippet)
cmake_minimum_required(VERSION 3.22)
project(mcid_examples CXX)
set(CMAKE_CXX_STANDARD 20)

add_executable(my_controller 04_stand_in_bullet.cpp)
# --- README snippet ---
find_package(mcid REQUIRED)          # after: cmake --install build --prefix <prefix>
target_link_libraries(my_controller PRIVATE mcid::mcid)   # everything, or only what you use:
# target_link_libraries(my_controller PRIVATE mcid::control mcid::control_config mcid::planning_config)
# ${mcid_DATA_DIR} holds config/ and data/ (the shipped TALOS, presets, plans, scenarios); an
# installed mcid reads them from there (mcid::config::dataRoot(); $MCID_DATA_DIR overrides)
# --- end of the README snippet ---
set_target_properties(my_controller PROPERTIES OUTPUT_NAME 04_stand_in_bullet)

foreach(example 01_robot_dynamics 02_solve_qp 03_feasible_region)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE mcid::mcid)
endforeach()
