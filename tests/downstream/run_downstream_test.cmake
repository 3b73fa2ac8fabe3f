# Installs the build tree into a scratch prefix, then configures, builds and runs the downstream
# project against it. Invoked by CTest with -DMCID_BUILD_DIR, -DDOWNSTREAM_SOURCE_DIR, -DWORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${MCID_BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${DOWNSTREAM_SOURCE_DIR}" -B "${WORK_DIR}/build"
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the downstream project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the downstream project failed (${rc})")
endif()
foreach(exe downstream robot_side solver_only)
  execute_process(COMMAND "${WORK_DIR}/build/${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the downstream executable ${exe} failed (${rc})")
  endif()
endforeach()

# What the executables load (the whole shared-library closure): a robot-side controller loads no
# Bullet and no simulator, the solver library no rigid-body model.
function(expect_not_loaded exe)
  execute_process(COMMAND ldd "${WORK_DIR}/build/${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE libs)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${exe} failed (${rc})")
  endif()
  foreach(forbidden IN LISTS ARGN)
    if(libs MATCHES "${forbidden}")
      message(FATAL_ERROR "${exe} loads a library matching '${forbidden}':\n${libs}")
    endif()
  endforeach()
endfunction()
expect_not_loaded(robot_side "[Bb]ullet" "mcid_bullet_sim" "mcid_testing")
expect_not_loaded(solver_only "mcid_model" "urdfdom" "mcid_planning" "mcid_control")

# examples/ (issue 14.5): the numbered programs, built and run against the same install; the
# README's "Using mcid from CMake" snippets are example 04's code.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${EXAMPLES_SOURCE_DIR}" -B "${WORK_DIR}/examples"
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/ against the install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/examples" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/ against the install failed (${rc})")
endif()
foreach(example 01_robot_dynamics 02_solve_qp 03_feasible_region 04_stand_in_bullet)
  execute_process(COMMAND "${WORK_DIR}/examples/${example}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${example}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "example ${example} failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND "${PYTHON}" "${EXAMPLES_SOURCE_DIR}/../tests/downstream/check_readme_snippets.py"
                        "${EXAMPLES_SOURCE_DIR}/.."
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README's snippets are not example 04's code")
endif()

# The installed Python package (issue 14.2): `import mcid` from the prefix, reading the data.
file(GLOB python_packages "${prefix}/lib/python3*/*-packages/mcid/__init__.py")
if(python_packages)
  list(GET python_packages 0 init)
  get_filename_component(site "${init}" DIRECTORY)
  get_filename_component(site "${site}" DIRECTORY)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1
                          "${PYTHON}" -c "import mcid; m = mcid.Model(mcid.data_root() + '/data/robots/talos/talos_wbc.urdf'); print('installed mcid', mcid.__version__, mcid.__file__, m)"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${site}")
    message(FATAL_ERROR "import mcid from the install tree failed (${rc})")
  endif()
endif()
