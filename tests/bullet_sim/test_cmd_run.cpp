// `mcid run`: outputs, exit statuses, --set/--push/--seed/--duration, bad input.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const char* const kStandHoldColumns[] = {"time",
                                         "base_z",
                                         "q_leg_left_4_joint",
                                         "qd_arm_left_1_joint",
                                         "tau_torso_1_joint",
                                         "tau_friction_head_2_joint",
                                         "left_ankle_ft_fz",
                                         "right_wrist_ft_tx",
                                         "contact_left_sole",
                                         "hold_tau_gravity_leg_right_3_joint"};

TEST(CmdRun, StandHoldWritesSummaryRunRecordAndHdf5Log) {
  const std::string dir = outDir("stand");
  const auto r = runMcid("run " + scenario("stand_hold.yaml") + " --duration 0.5 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["scenario"], "stand_hold");
  EXPECT_EQ(s["success"], true);
  EXPECT_EQ(s["fell"], false);
  EXPECT_TRUE(s["fall_time"].is_null());
  EXPECT_NEAR(s["sim_time"].get<double>(), 0.5, 1e-9);
  EXPECT_GT(s["wall_time"].get<double>(), 0.0);
  EXPECT_GT(s["metrics"]["real_time_factor"].get<double>(), 0.0);
  EXPECT_LT(s["metrics"]["max_base_drift"].get<double>(), 0.01);
  EXPECT_FALSE(std::filesystem::exists(dir + "/log.csv"));
  const LogTable log = readLog(dir + "/log.h5");
  ASSERT_EQ(log.rows(), 500);  // one row per 1 ms control tick
  for (const char* column : kStandHoldColumns) EXPECT_GE(log.find(column), 0) << column;
  EXPECT_NEAR(log.column("time")[499], 0.499, 1e-12);
  EXPECT_EQ(log.attribute("scenario"), "stand_hold");
  EXPECT_EQ(log.numericAttribute("log_hz"), 1000.0);
  std::ifstream record(dir + "/run.json");
  const auto run = nlohmann::json::parse(record);
  EXPECT_EQ(run["scenario_file"], scenario("stand_hold.yaml"));
  EXPECT_EQ(run["log"], "log.h5");
  EXPECT_EQ(r.err.find("\r"), std::string::npos) << "no progress bar when stderr is not a terminal";
}

TEST(CmdRun, CsvLogAtAReducedRateMatchesTheHdf5Log) {
  const std::string csv_dir = outDir("csv"), h5_dir = outDir("h5");
  const std::string run = "run " + scenario("stand_hold.yaml") + " --duration 0.3 --log-rate 100";
  ASSERT_EQ(runMcid(run + " --log-format csv --out " + csv_dir).exit_code, 0);
  ASSERT_EQ(runMcid(run + " --log-precision double --out " + h5_dir).exit_code, 0);
  const auto csv = lines(csv_dir + "/log.csv");
  ASSERT_EQ(csv.size(), 31u);  // header + 30 rows at 100 Hz
  for (const char* column : kStandHoldColumns)
    EXPECT_NE(("," + csv[0] + ",").find(std::string(",") + column + ","), std::string::npos)
        << column;
  EXPECT_FALSE(std::filesystem::exists(csv_dir + "/log.h5"));
  const LogTable a = readLog(csv_dir + "/log.csv"), b = readLog(h5_dir + "/log.h5");
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.rows(), 30);
  EXPECT_NEAR(a.column("time")[1], 0.01, 1e-12);
  // The same deterministic run, logged exactly twice.
  EXPECT_EQ((a.values - b.values).cwiseAbs().maxCoeff(), 0.0);
  // A later run into the same directory in the other format leaves one log.
  ASSERT_EQ(runMcid(run + " --out " + csv_dir).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(csv_dir + "/log.csv"));
  EXPECT_EQ(findRunLog(csv_dir), csv_dir + "/log.h5");
}

TEST(CmdRun, APushThatTopplesTheRobotExitsOne) {
  const std::string dir = outDir("push");
  const auto r = runMcid("run " + scenario("stand_hold.yaml") + " --duration 2 --out " + dir +
                         " --push torso_2_link,0.2,0.2,600,0,0");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["fell"], true);
  EXPECT_GT(s["fall_time"].get<double>(), 0.2);
  EXPECT_LT(s["sim_time"].get<double>(), 2.0);  // the run stops at the fall
}

TEST(CmdRun, MissedCriteriaExitOne) {
  const std::string dir = outDir("criteria");
  const auto r = runMcid("run " + scenario("stand_hold.yaml") + " --duration 0.5 --out " + dir +
                         " --set criteria.max_base_drift=1e-6");
  EXPECT_EQ(r.exit_code, 1);
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["fell"], false);
  EXPECT_EQ(s["criteria_met"], false);
  EXPECT_NE(s["criteria_failure"].get<std::string>().find("base drifted"), std::string::npos);
}

TEST(CmdRun, UnexpectedContactsAreInTheSummaryAndCanBeRequired) {
  // TALOS stands with its left upper arm 3 mm into a wall (the arm is 0.5024 m out at y).
  const std::string yaml = "robot: " + sourceRoot() + "/config/robots/talos.yaml\n" +
                           "world: {type: flat, boxes: [{name: wall, size: [1, 0.1, 0.3], "
                           "position: [0, 0.5494, 1.1]}]}\n"
                           "controller: {type: hold, support_surfaces: [left_sole, right_sole]}\n"
                           "duration: 0.3\ncriteria: {min_metrics: {unexpected_contacts: 1}}\n";
  const std::string file = writeTempFile("wall.yaml", yaml);
  const std::string dir = outDir("wall");
  const auto r = runMcid("run " + file + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("unexpected contacts: arm_left_3_link"), std::string::npos) << r.out;
  const auto s = summaryOf(dir);
  ASSERT_GE(s["unexpected_contacts"].size(), 1u);
  const auto& arm = s["unexpected_contacts"][0];
  EXPECT_EQ(arm["link"], "arm_left_3_link");
  EXPECT_EQ(arm["obstacles"][0], "wall");
  EXPECT_GE(arm["episodes"].get<int>(), 1);
  EXPECT_GT(arm["impulse"].get<double>(), 0.0);
  EXPECT_GE(s["metrics"]["unexpected_contacts"].get<double>(), 1.0);
  EXPECT_LT(s["metrics"]["unexpected_contact_first_time"].get<double>(), 0.01);
  // The push of the wall on the arm turns the robot: the yaw deviation of section 5.1.
  EXPECT_GT(s["metrics"]["max_yaw_deviation_deg"].get<double>(), 1.0);
  // Without the wall, the required contact is missed: exit 1, and the summary says why.
  const std::string free_file =
      writeTempFile("no_wall.yaml", "robot: " + sourceRoot() + "/config/robots/talos.yaml\n" +
                                        "controller: {type: hold}\nduration: 0.3\n"
                                        "criteria: {min_metrics: {unexpected_contacts: 1}}\n");
  const std::string free_dir = outDir("no_wall");
  EXPECT_EQ(runMcid("run " + free_file + " --out " + free_dir).exit_code, 1);
  const auto f = summaryOf(free_dir);
  EXPECT_TRUE(f["unexpected_contacts"].empty());
  EXPECT_TRUE(f["metrics"]["unexpected_contact_first_time"].is_null());
  EXPECT_NE(f["criteria_failure"].get<std::string>().find("unexpected_contacts = 0"),
            std::string::npos)
      << f["criteria_failure"];
}

// A simulated run does not let the wall clock change its physics: the preset's QP time budget
// (here 1 µs, which the first, cold solve cannot meet) applies only with wall_clock_qp_budget,
// as on the robot.
TEST(CmdRun, TheQpTimeBudgetLeavesASimulatedRunAloneUnlessAsked) {
  const std::string yaml = "robot: " + sourceRoot() + "/config/robots/talos.yaml\n" +
                           "controller: {type: wbc, preset: bipedal, plan: hold, "
                           "support_surfaces: [left_sole, right_sole]}\n"
                           "duration: 0.3\nwall_clock_qp_budget: false\n"
                           // Ideal plant: with the robot's realistic sensing the 1 µs budget
                           // cut no solve here (not yet explained: open, campaign's report).
                           "sensors: ideal\n"
                           "plant: {actuation_latency_ticks: 0, "
                           "model_error: {mass: 0, com: 0, inertia: 0}}\n";
  const std::string run = "run " + writeTempFile("budget.yaml", yaml);
  const std::string none = outDir("budget_none"), tiny = outDir("budget_tiny"),
                    wall = outDir("budget_wall");
  ASSERT_EQ(runMcid(run + " --out " + none + " --set controller.params.qp.time_limit_us=0 " +
                    "--set controller.params.qp.time_limit_fraction=0")
                .exit_code,
            0);
  const std::string tiny_budget = " --set controller.params.qp.time_limit_us=1";
  ASSERT_EQ(runMcid(run + " --out " + tiny + tiny_budget).exit_code, 0);
  runMcid(run + " --out " + wall + tiny_budget + " --set wall_clock_qp_budget=true");
  const auto s_tiny = summaryOf(tiny), s_wall = summaryOf(wall);
  EXPECT_EQ(s_tiny["metrics"]["qp_time_limits"], 0.0);
  EXPECT_EQ(s_tiny["metrics"]["safe_command_ticks"], 0.0);
  EXPECT_GT(s_wall["metrics"]["qp_time_limits"].get<double>(), 0.0) << "the wall-clock budget";
  EXPECT_GT(s_wall["metrics"]["safe_command_ticks"].get<double>(), 0.0);
  // Every logged signal but the wall-clock ones is the same as without a budget.
  const LogTable a = readLog(none + "/log.h5"), b = readLog(tiny + "/log.h5");
  ASSERT_EQ(a.names, b.names);
  int compared = 0;
  for (std::size_t c = 0; c < a.names.size(); ++c) {
    const std::string& n = a.names[c];
    if (n.find("_us") != std::string::npos || n == "deadline_miss") continue;
    const auto col = static_cast<Eigen::Index>(c);
    EXPECT_EQ((a.values.col(col) - b.values.col(col)).cwiseAbs().maxCoeff(), 0.0) << n;
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

TEST(CmdRun, BadInputExitsTwoNamingTheCulprit) {
  const std::string hold = scenario("stand_hold.yaml");
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"", "missing SCENARIO.yaml"},
      {"/nonexistent/scenario.yaml", "cannot open file"},
      {hold + " --frobnicate", "unknown option --frobnicate"},
      {hold + " --duration -1", "--duration: expected a positive number"},
      {hold + " --duration abc", "--duration: expected a number, got 'abc'"},
      {hold + " --seed -3", "--seed: expected an integer >= 0"},
      {hold + " --set nothing.here=1", "nothing: no such key"},
      {hold + " --set duration", "--set duration: expected key.path=value"},
      {hold + " --set duration=abc", "duration: expected a number, got 'abc'"},
      {hold + " --push torso_9_link,0,1,1,1,1",
       "--push torso_9_link,0,1,1,1,1: unknown link 'torso_9_link'"},
      {hold + " --push base_link,0,1,1,1", "expected LINK,T0,DT,FX,FY,FZ"},
      {hold + " --push base_link,0,-1,1,1,1", "expected T0 >= 0 and DT > 0"},
      {hold + " --log-format parquet", "--log-format: expected h5 or csv, got 'parquet'"},
      {hold + " --log-rate 300",
       "--log-rate: expected a rate that divides the control rate (1000 Hz), got 300"},
      {hold + " --log-rate 0", "--log-rate: expected a rate that divides the control rate"},
      {hold + " --log-precision half", "--log-precision: expected single or double, got 'half'"},
      {hold + " --log-format csv --log-precision double", "--log-precision applies to the h5"},
  };
  for (const auto& c : cases) {
    const auto r = runMcid("run " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(CmdRun, ABadScenarioFileNamesTheKeyPath) {
  const std::string path = writeTempFile(
      "bad_link.yaml",
      "robot: " + sourceRoot() +
          "/config/robots/talos.yaml\ncontroller: {type: hold}\n"
          "disturbances: [{link: torso_3_link, start: 0, duration: 1, force: [1, 2, 3]}]\n");
  const auto r = runMcid("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad_link.yaml: disturbances[0].link: unknown frame 'torso_3_link'"),
            std::string::npos)
      << r.err;
}

TEST(CmdRun, AnUnreadableCollisionMeshExitsTwoNamingTheFile) {
  // JVRC-1 with one collision mesh renamed to a file that does not exist, hulls computed from
  // the meshes (no ready hull files).
  std::ifstream in(sourceRoot() + "/data/robots/jvrc1/urdf/jvrc1_wbc.urdf");
  std::stringstream urdf;
  urdf << in.rdbuf();
  std::string text = urdf.str();
  const std::string mesh = "<mesh filename=\"package://jvrc_description/meshes/L_KNEE_S.dae\"";
  const auto collision = text.find(mesh, text.find("<collision>", text.find("\"L_KNEE_S\"")));
  ASSERT_NE(collision, std::string::npos);
  text.replace(collision, mesh.size(),
               "<mesh filename=\"package://jvrc_description/meshes/L_KNEE_gone.dae\"");
  const std::string urdf_path = writeTempFile("jvrc1_gone.urdf", text);
  const std::string robot = writeTempFile(
      "jvrc1_gone.yaml", "name: jvrc1\nurdf: " + urdf_path +
                             "\nmeshes: {packages: {jvrc_description: " + sourceRoot() +
                             "/data/robots/jvrc1}}\nsurfaces:\n  - {name: left_sole, frame: "
                             "l_sole, vertices: [[0.1, 0.04], [-0.1, 0.04], [-0.1, -0.04]]}\n");
  const std::string path = writeTempFile(
      "gone_mesh.yaml", "robot: " + robot + "\ncontroller: {type: hold}\nduration: 0.1\n");
  const auto r = runMcid("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("link 'L_KNEE_S': collision mesh "
                       "'package://jvrc_description/meshes/L_KNEE_gone.dae': file not found: " +
                       sourceRoot() + "/data/robots/jvrc1/meshes/L_KNEE_gone.dae"),
            std::string::npos)
      << r.err;
}

TEST(CmdRun, PlotsArePngFiles) {
  const std::string dir = outDir("plot");
  const auto r =
      runMcid("run " + scenario("stand_hold.yaml") + " --duration 0.2 --plot --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png :
       {"base_pose.png", "ft_forces.png", "joint_torques.png", "friction_torques.png"}) {
    std::ifstream in(dir + "/" + png, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
  }
}

}  // namespace
}  // namespace mcid::test
