// `mcid cfr` end to end: JSON output of a stance, the plan mode, and exit status 2 with a one-line
// message for bad input.
#include <algorithm>
#include <filesystem>

#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace mcid::test {
namespace {
std::string shipped(const std::string& rel) { return sourceRoot() + "/config/" + rel; }
}  // namespace

TEST(CliCfr, StanceJsonHasTheCounterClockwiseRegion) {
  const CliResult r = runMcid("cfr " + shipped("stances/two_feet.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["vertices"].size(), 4u);
  EXPECT_EQ(doc["lps"].get<int>(), 8);
  EXPECT_GT(doc["time_us"].get<double>(), 0.0);
  EXPECT_NEAR(doc["area"].get<double>(), 0.2 * 0.27, 1e-9);  // hull of the soles
  double area2 = 0.0;
  const auto& v = doc["vertices"];
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    area2 += a[0].get<double>() * b[1].get<double>() - a[1].get<double>() * b[0].get<double>();
  }
  EXPECT_GT(area2, 0.0);
}

TEST(CliCfr, PlanModeGivesEveryPhaseAndThePaths) {
  const CliResult r = runMcid("cfr --plan " + shipped("plans/multi_contact.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["phases"].size(), 28u);
  EXPECT_GT(doc["com"].size(), 1000u);
  EXPECT_EQ(doc["com"].size(), doc["zmp"].size());
  EXPECT_LE(doc["com_report"]["max_zmp_error"].get<double>(), 5e-3);
  for (const auto& p : doc["phases"]) EXPECT_EQ(p["status"], "ok");
}

TEST(CliCfr, PngIsWritten) {
  const std::string png = writeTempFile("cfr.png", "");
  std::filesystem::remove(png);
  const CliResult r = runMcid("cfr " + shipped("stances/four_contacts.yaml") + " --png " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

TEST(CliCfr, BadInputExitsWithTwoAndNamesTheCulprit) {
  CliResult r = runMcid("cfr /nonexistent/stance.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/stance.yaml: cannot open file"), std::string::npos) << r.err;
  const std::string negative_mu = writeTempFile(
      "neg_mu.yaml",
      "mass: 90\ncontacts:\n  - {name: foot, position: [0, 0, 0], friction: -0.5, vertices: "
      "[[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]}\n");
  r = runMcid("cfr " + negative_mu);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("contacts[0].friction: friction coefficient must be >= 0"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = runMcid("cfr " + writeTempFile("none.yaml", "mass: 90\ncontacts: []\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a stance needs at least one contact"), std::string::npos) << r.err;
  r = runMcid("cfr " + shipped("stances/two_feet.yaml") + " --plan " +
              shipped("plans/bipedal_walk.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  r = runMcid("cfr --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option --bogus"), std::string::npos);
  r = runMcid("cfr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing STANCE.yaml"), std::string::npos);
}

TEST(CliCfr, ImpossibleStanceExitsWithOne) {
  const std::string ceiling = writeTempFile(
      "ceiling.yaml",
      "mass: 90\ncontacts:\n  - {name: hand, position: [0, 0, 2], rpy: [3.141592653589793, 0, 0], "
      "vertices: [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]}\n");
  const CliResult r = runMcid("cfr " + ceiling);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("region is empty"), std::string::npos) << r.err;
}

// The robot-posture form: TALOS's own surfaces where its posture puts them, with the joint-torque
// rows of that posture. Asking for less of every joint's torque can only shrink the region, and
// at a small enough share it cuts into the hull of the soles, then empties it.
TEST(CliCfr, RobotStanceTorqueLimitsShrinkTheRegion) {
  const auto area = [](const std::string& file) {
    const CliResult r = runMcid("cfr " + file + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out)["area"].get<double>() : -1.0;
  };
  const std::string robot = shipped("robots/talos.yaml");
  const auto feet = [&](const std::string& extra) {
    return "robot: " + robot + "\ncontacts: [{surface: left_sole}, {surface: right_sole}]\n" +
           extra;
  };
  const double full = area(shipped("stances/talos_two_feet.yaml"));
  EXPECT_NEAR(full, 0.2 * 0.27, 2e-3);  // the soles' hull: the rated torques do not bind
  const double none = area(writeTempFile("free.yaml", feet("torque_limits: false\n")));
  EXPECT_NEAR(none, full, 1e-6);
  const double quarter = area(writeTempFile("quarter.yaml", feet("effort_fraction: 0.25\n")));
  EXPECT_GT(quarter, 0.0);
  EXPECT_LT(quarter, 0.9 * full);
  const CliResult weak =
      runMcid("cfr " + writeTempFile("tenth.yaml", feet("effort_fraction: 0.1\n")));
  EXPECT_EQ(weak.exit_code, 1);  // 10 % of the knee torque cannot carry TALOS anywhere
  EXPECT_NE(weak.err.find("region is empty"), std::string::npos) << weak.err;

  const double plates = area(shipped("stances/talos_plates.yaml"));
  const std::string plates_free =
      writeTempFile("plates_free.yaml",
                    "robot: " + robot +
                        "\ncontacts:\n  - {surface: left_sole}\n  - {surface: right_sole}\n"
                        "  - {surface: left_palm, position: [0.45, 0.25, 1.25], rpy: [0, "
                        "-0.785398163397, 0]}\n  - {surface: right_palm, position: [0.45, "
                        "-0.25, 1.25], rpy: [0, -0.785398163397, 0]}\ntorque_limits: false\n");
  const double free = area(plates_free);
  EXPECT_GT(plates, full);         // the palms widen it even with the arms' torque limits
  EXPECT_LT(plates, 0.95 * free);  // and those limits bind
}

TEST(CliCfr, RobotStanceBadInputNamesTheKey) {
  const std::string robot = shipped("robots/talos.yaml");
  CliResult r =
      runMcid("cfr " +
              writeTempFile("unknown.yaml", "robot: " + robot + "\ncontacts: [{surface: tail}]\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("contacts[0].surface: unknown surface 'tail'"), std::string::npos) << r.err;
  r = runMcid("cfr " + writeTempFile("far.yaml", "robot: " + robot +
                                                     "\ncontacts: [{surface: left_sole}, {surface: "
                                                     "right_palm, position: [3, 0, 1]}]\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("contacts: the robot cannot reach these contact poses"), std::string::npos)
      << r.err;
  r = runMcid("cfr " + writeTempFile("frac.yaml", "robot: " + robot +
                                                      "\ncontacts: [{surface: left_sole}]\n"
                                                      "effort_fraction: 0\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("effort_fraction: effort_fraction must be in (0, 1]"), std::string::npos)
      << r.err;
  r = runMcid("cfr " + writeTempFile("norobot.yaml",
                                     "robot: /nonexistent/robot.yaml\n"
                                     "contacts: [{surface: left_sole}]\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/robot.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace mcid::test
