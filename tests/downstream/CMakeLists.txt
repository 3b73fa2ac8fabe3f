# A downstream project: find_package(mcid) against an install tree.
# - downstream: links the umbrella mcid::mcid, runs the model, a solver and reads the installed data;
# - robot_side: the README's controller snippet, linking mcid::control and its loaders only (a
#   robot-side build: no Bullet, no simulator);
# - solver_only: mcid::optimization alone (the solver library without the rigid-body model).
# The link graphs of the installed targets are checked here; run_downstream_test.cmake checks the
# shared libraries the executables actually load.
cmake_minimum_required(VERSION 3.22)
project(mcid_downstream CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mcid REQUIRED)

# Every target `target` reaches through INTERFACE_LINK_LIBRARIES, into `out`.
function(link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    if(TARGET ${current})
      get_target_property(deps ${current} INTERFACE_LINK_LIBRARIES)
      if(deps)
        foreach(dep IN LISTS deps)
          string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
          list(APPEND todo ${dep})
        endforeach()
      endif()
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(expect_not_linked target)
  link_closure(${target} closure)
  foreach(forbidden IN LISTS ARGN)
    foreach(item IN LISTS closure)
      if(item MATCHES "${forbidden}")
        message(FATAL_ERROR "${target} links ${item} (matches '${forbidden}'): ${closure}")
      endif()
    endforeach()
  endforeach()
  message(STATUS "${target} links: ${closure}")
endfunction()

expect_not_linked(mcid::optimization "mcid::model$" "mcid::planning" "mcid::control")
expect_not_linked(mcid::control "mcid::bullet_sim" "[Bb]ullet" "mcid::testing")
expect_not_linked(mcid::control_config "mcid::bullet_sim" "[Bb]ullet" "mcid::testing")
expect_not_linked(mcid::planning_config "mcid::bullet_sim" "[Bb]ullet" "mcid::control")

add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE mcid::mcid)
target_compile_definitions(downstream PRIVATE MCID_DATA_DIR="${mcid_DATA_DIR}")

add_executable(robot_side robot_side.cpp)
target_link_libraries(robot_side PRIVATE mcid::control mcid::control_config mcid::planning_config)
target_compile_definitions(robot_side PRIVATE MCID_DATA_DIR="${mcid_DATA_DIR}")

add_executable(solver_only solver_only.cpp)
target_link_libraries(solver_only PRIVATE mcid::optimization)
