#pragma once
// A closed-loop scenario made ready to run: the scenario file with its overrides, pushes,
// duration and seed; the model, the plant in its world (with the scenario's sensing, actuation
// latency and model error), the controller and the loop. What `mcid run` (and so `mcid reproduce`
// and `mcid campaign`, which run it) and the Python bindings' mcid.run() share, so all run
// exactly the same thing.
//
//   ScenarioRun run(request);                 // throws ConfigError / InputError / ModelError
//   RunSummary s = run.loop().run(progress, [&](const LogBuffer& rows) { ... });
//   std::string json = runSummaryJson(run.scenario().name, s);   // summary.json's text

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/scenario.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

struct RunRequest {
  std::string scenario_file;
  std::vector<std::string> sets;    ///< "key.path=value" overrides of the scenario's scalars
  std::vector<std::string> pushes;  ///< "LINK,T0,DT,FX,FY,FZ" (world-frame force, N)
  std::optional<double> duration;   ///< s; replaces the scenario's (must be > 0)
  std::optional<std::uint64_t> seed;
};

class ScenarioRun {
 public:
  /// Loads the scenario and builds the plant, the controller and the loop (started). Throws
  /// ConfigError naming the scenario file for names the model lacks, InputError for a bad push
  /// ("--push L,…: unknown link 'L'") or duration.
  explicit ScenarioRun(const RunRequest& request);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const Model& model() const { return *model_; }
  ClosedLoop& loop() { return *loop_; }

 private:
  Scenario scenario_;
  std::unique_ptr<const Model> model_;        ///< the controller's (the URDF's)
  std::unique_ptr<const Model> plant_model_;  ///< the plant's: model_ with the model error
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<ClosedLoop> loop_;
};

/// The contents of summary.json: {"scenario", "success", "fell", "fall_time", "fall_reason",
/// "criteria_met", "criteria_failure", "sim_time", "wall_time", "metrics": {...},
/// "unexpected_contacts": [...]} (non-finite metrics as null).
std::string runSummaryJson(const std::string& scenario, const RunSummary& summary);

}  // namespace mcid
