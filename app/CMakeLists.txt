add_subdirectory(config)
add_subdirectory(replay)  # mcid::replay: run.json and the browser replay
add_subdirectory(runner)  # mcid::runner: a scenario ready to run (mcid run, the Python bindings)

# The `mcid` command-line tool: one executable, one file per subcommand.
add_executable(mcid
  cli/main.cpp
  cli/options.cpp
  cli/cmd_inspect.cpp
  cli/cmd_dynamics.cpp
  cli/cmd_qp.cpp
  cli/cmd_bench.cpp
  cli/cmd_cfr.cpp
  cli/cmd_run.cpp
  cli/cmd_replay.cpp
  cli/cmd_clearance.cpp)
target_include_directories(mcid PRIVATE cli)
# YAML is read only through mcid::config; JSON (CLI input/output) only here.
# mcid::testing: the benchmark rigs behind `mcid qp bench` and `mcid bench tick`.
target_link_libraries(mcid PRIVATE mcid::config mcid::replay mcid::runner ${mcid_umbrella_deps}
                                   mcid::testing nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(mcid PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(mcid PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS mcid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_sources(mcid PRIVATE cli/run_output.cpp)
# mcid reproduce / mcid campaign: runs expanded into `mcid run` command lines for GNU parallel.
target_sources(mcid PRIVATE cli/cmd_campaign.cpp cli/cmd_reproduce.cpp cli/campaign/run_plan.cpp
  cli/campaign/parallel_runner.cpp cli/campaign/campaign_report.cpp cli/campaign/reproduce_table.cpp)
install(PROGRAMS plots/plot_campaign.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mcid/plots)
install(PROGRAMS plots/plot_run.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mcid/plots)
