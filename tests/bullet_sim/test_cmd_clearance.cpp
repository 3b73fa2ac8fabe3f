// `mcid clearance`: the worlds of the collision walks are sized to TALOS as the paper sized its
// worlds to HRP-5P — 3.3 cm per side at the scaffold's guardrails (0.866 - 0.80 m), 2.5 cm per
// side through the entrance (0.62 - 0.57 m) — computed from the model's collision shapes at the
// walks' start postures, which the posture task holds.
#include <fstream>
#include <sstream>
#include <string>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace mcid::test {
namespace {

nlohmann::json clearance(const std::string& args) {
  const CliResult r = runMcid("clearance " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

/// A scenario file: `file`'s walk in another world file.
std::string inWorld(const std::string& scenario_file, const std::string& world_file) {
  std::ifstream in(scenario(scenario_file));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string root = sourceRoot() + "/config/";
  for (std::size_t at = yaml.find("../"); at != std::string::npos; at = yaml.find("../", at))
    yaml.replace(at, 3, root);
  const std::size_t world = yaml.find("world: ");
  yaml.replace(world, yaml.find('\n', world) - world, "world: " + root + "worlds/" + world_file);
  return writeTempFile("clearance_" + world_file, yaml);
}

TEST(CmdClearance, TheScaffoldLeavesTalosThePapersClearanceAtTheGuardrails) {
  const auto j = clearance(scenario("scaffold_walk.yaml"));
  ASSERT_EQ(j["passages"].size(), 1u);
  const auto& rails = j["passages"][0];
  EXPECT_EQ(rails["name"], "guardrails");
  EXPECT_NEAR(rails["robot"]["width"].get<double>(), 0.8323, 5e-4);  // docs/bullet_sim.md
  EXPECT_NEAR(rails["clearance_left"].get<double>(), 0.033, 1e-3);
  EXPECT_NEAR(rails["clearance_right"].get<double>(), 0.033, 1e-3);
  EXPECT_EQ(rails["robot"]["left_link"], "arm_left_3_link");  // the arms meet the guardrails
  // The paper's own 0.866 m scaffold leaves TALOS half of that.
  const auto paper = clearance(inWorld("scaffold_walk.yaml", "scaffold_paper.yaml"));
  EXPECT_NEAR(paper["passages"][0]["clearance_per_side"].get<double>(), 0.0168, 5e-4);
}

TEST(CmdClearance, TheEntranceLeavesTalosThePapersClearanceAtItsUpperArms) {
  const auto j = clearance(scenario("entrance_walk.yaml") + " --slab 1.25,1.45");
  const auto& door = j["passages"][0];
  EXPECT_EQ(door["name"], "entrance");
  EXPECT_NEAR(door["robot"]["width"].get<double>(), 0.7752, 5e-4);
  EXPECT_NEAR(door["clearance_per_side"].get<double>(), 0.025, 1e-3);
  EXPECT_EQ(door["robot"]["right_link"], "arm_right_3_link");
  // The shoulders (at z 1.25-1.45 m) are 1.25 cm per side narrower than the upper arms.
  const auto& shoulders = j["slabs"][0]["robot"];
  EXPECT_EQ(shoulders["left_link"], "arm_left_2_link");
  EXPECT_NEAR(shoulders["width"].get<double>(), 0.7504, 5e-4);
  // TALOS does not fit through the paper's own 0.62 m entrance.
  const auto paper = clearance(inWorld("entrance_walk.yaml", "entrance_paper.yaml"));
  EXPECT_LT(paper["passages"][0]["clearance_per_side"].get<double>(), -0.07);
}

TEST(CmdClearance, JvrcOnesWorldsLeaveItThePapersClearances) {
  // Sized from JVRC-1's mesh hulls as TALOS's from its boxes (docs/bullet_sim.md): its elbows at
  // the guardrails, its shoulders (arms hanging) through the entrance.
  const std::string jvrc1 = sourceRoot() + "/config/scenarios/jvrc1/";
  const auto rails = clearance(jvrc1 + "scaffold_walk.yaml")["passages"][0];
  EXPECT_NEAR(rails["robot"]["width"].get<double>(), 0.7053, 5e-4);
  EXPECT_NEAR(rails["clearance_per_side"].get<double>(), 0.033, 1e-3);
  EXPECT_EQ(rails["robot"]["left_link"], "L_ELBOW_P_S");
  const auto door = clearance(jvrc1 + "entrance_walk.yaml")["passages"][0];
  EXPECT_NEAR(door["robot"]["width"].get<double>(), 0.5950, 5e-4);
  EXPECT_NEAR(door["clearance_per_side"].get<double>(), 0.025, 1e-3);
  EXPECT_EQ(door["robot"]["left_link"], "L_SHOULDER_P_S");
}

TEST(CmdClearance, MeshCollidersCountAsThePlantsHulls) {
  // JVRC-1's colliders are meshes with ready convex hulls (config/robots/jvrc1.yaml): every one
  // counts, none is skipped, and the widest links at hip height are its thighs or hands.
  const auto j = clearance(sourceRoot() + "/config/scenarios/jvrc1/flat_walk.yaml --slab 0.7,0.8");
  EXPECT_EQ(j["skipped_meshes"].get<int>(), 0);
  const auto& robot = j["slabs"][0]["robot"];
  EXPECT_GT(robot["width"].get<double>(), 0.3);
  EXPECT_LT(robot["width"].get<double>(), 0.9);
  EXPECT_GT(robot["y_max"].get<double>(), 0.0);
  EXPECT_LT(robot["y_min"].get<double>(), 0.0);
}

TEST(CmdClearance, TextOutputAndBadInput) {
  const CliResult ok = runMcid("clearance " + scenario("flat_walk.yaml") + " --slab 1.025,1.075");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("slab z 1.025 to 1.075 m: robot 0.9538 m wide"), std::string::npos)
      << ok.out;
  const CliResult none = runMcid("clearance " + scenario("flat_walk.yaml"));
  EXPECT_NE(none.out.find("the world has no passage"), std::string::npos) << none.out;
  const CliResult bad_slab = runMcid("clearance " + scenario("flat_walk.yaml") + " --slab 2,1");
  EXPECT_EQ(bad_slab.exit_code, 2);
  EXPECT_NE(bad_slab.err.find("--slab 2,1"), std::string::npos) << bad_slab.err;
  const CliResult missing = runMcid("clearance nowhere.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.yaml"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace mcid::test
