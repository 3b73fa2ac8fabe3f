# mcid::runner — a scenario file made ready to run in Bullet (model, plant, controller, loop) and
# its summary.json: what `mcid run` and the Python bindings' mcid.run() share.
mcid_add_module(runner
  SOURCES src/scenario_run.cpp
  PUBLIC_DEPS mcid::config
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
