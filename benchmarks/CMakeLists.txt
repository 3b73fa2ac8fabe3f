# Google Benchmark executables, one per bench_<topic>.cpp, each linked against all of mcid;
# timings are measured here, never in unit tests.
function(mcid_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE MCID_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  mcid_add_benchmark(${name} SOURCES ${source} LIBS mcid_all mcid::testing mcid_deps::suitesparse)
endforeach()
