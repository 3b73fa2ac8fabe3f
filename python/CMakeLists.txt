# The Python bindings: `import mcid` (python/mcid/__init__.py over the pybind11 module _mcid).
# Built into <build>/python/mcid; `PYTHONPATH=<build>/python /usr/bin/python3 -c "import mcid"`,
# or installed into <prefix>/${MCID_PYTHON_INSTALL_DIR}/mcid.
#
# The interpreter is Debian's /usr/bin/python3 (numpy, h5py, pandas, pytest come as Debian
# packages) unless Python3_EXECUTABLE says otherwise: a pyenv python3 first on PATH has none.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "mcid Python bindings: pybind11 and the Python 3 headers are needed "
                      "(bash scripts/setup.sh installs pybind11-dev python3-dev), or configure "
                      "with -DMCID_BUILD_PYTHON=OFF")
endif()

# NO_EXTRAS: no link-time optimisation (it would double the build of this module for nothing:
# the work is in mcid's libraries).
pybind11_add_module(mcid_python NO_EXTRAS
  src/module.cpp src/model_bindings.cpp src/solver_bindings.cpp src/run_bindings.cpp)
set_target_properties(mcid_python PROPERTIES OUTPUT_NAME _mcid
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mcid")
target_link_libraries(mcid_python PRIVATE mcid::runner mcid::config ${mcid_umbrella_deps}
                                          mcid::testing)  # mcid.bench_tick: the tick benchmark
target_compile_options(mcid_python PRIVATE -Wall -Wextra)
configure_file(mcid/__init__.py "${CMAKE_CURRENT_BINARY_DIR}/mcid/__init__.py" COPYONLY)

# Where Debian's python3 looks: /usr/lib/python3/dist-packages, /usr/local/lib/python3.X/
# dist-packages; under any other prefix the standard site-packages (~/.local: the user site).
set(python_x "python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_python_dir "lib/python3/dist-packages")
elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr/local")
  set(default_python_dir "lib/${python_x}/dist-packages")
else()
  set(default_python_dir "lib/${python_x}/site-packages")
endif()
set(MCID_PYTHON_INSTALL_DIR "${default_python_dir}" CACHE STRING
    "Where `mcid` (the Python package) is installed, relative to the prefix")
file(RELATIVE_PATH python_to_lib "${CMAKE_INSTALL_PREFIX}/${MCID_PYTHON_INSTALL_DIR}/mcid"
     "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(mcid_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_lib}")
install(TARGETS mcid_python LIBRARY DESTINATION "${MCID_PYTHON_INSTALL_DIR}/mcid")
install(FILES mcid/__init__.py DESTINATION "${MCID_PYTHON_INSTALL_DIR}/mcid")

# The pytest suite (Debian python3-pytest), part of the default test set. Not in a sanitizer build
# (MCID_SANITIZE): an ASan-instrumented extension cannot load into an uninstrumented python3.
if(MCID_BUILD_TESTS AND NOT MCID_SANITIZE)
  add_test(NAME python_bindings
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_bindings PROPERTIES LABELS "python" TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MCID_EXECUTABLE=$<TARGET_FILE:mcid>;MCID_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
