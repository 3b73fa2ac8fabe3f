// The replay page's data: what replayPage() embeds for the viewer, checked against the log it
// came from and against rigid-body invariants; mesh robots (JVRC-1's hulls); bad logs named.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/replay/replay_page.hpp"

namespace mcid::test {
namespace {

std::vector<unsigned char> unbase64(const std::string& text) {
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = 0;
  for (char c : text) {
    const char* p =
        std::strchr("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/", c);
    if (c == '=' || p == nullptr) break;
    value =
        (value << 6) | static_cast<unsigned>(
                           p - "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/");
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xff));
    }
  }
  return out;
}

template <class T>
std::vector<T> decode(const nlohmann::json& text) {
  const std::vector<unsigned char> bytes = unbase64(text.get<std::string>());
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

nlohmann::json pageData(const std::string& page) {
  const std::string open = "<script id=\"mcid-replay-data\" type=\"application/json\">";
  const auto begin = page.find(open);
  const auto end = page.find("</script>", begin);
  EXPECT_NE(begin, std::string::npos);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

/// A log of `rows` ticks at 1 kHz: the robot at its standing posture, one knee bending.
struct Rig {
  explicit Rig(const std::string& robot_name, int rows = 2001)
      : robot(config::loadRobotConfig(sourceRoot() + "/config/robots/" + robot_name + ".yaml")),
        model(buildRobotModel(robot)) {
    const Eigen::VectorXd q0 = defaultStandingConfiguration(model, robot);
    log.names = {"time", "base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw"};
    for (const auto& j : model.jointNames()) log.names.push_back("q_" + j);
    for (const auto& s : robot.surfaces) log.names.push_back("contact_" + s.name);
    log.names.insert(log.names.end(), {"true_com_x", "true_com_y", "true_com_z"});
    log.values.resize(rows, static_cast<Eigen::Index>(log.names.size()));
    for (int r = 0; r < rows; ++r) {
      Eigen::VectorXd q = q0;
      q[0] += 0.0005 * r;  // the base walks forward 1 m in 2 s
      q[7] += 0.3 * std::sin(0.003 * r);
      log.values(r, 0) = 0.001 * r;
      log.values.row(r).segment(1, model.nq()) = q.transpose();
      for (std::size_t s = 0; s < robot.surfaces.size(); ++s)
        log.values(r, 1 + model.nq() + static_cast<Eigen::Index>(s)) = s < 2 ? 1.0 : 0.0;
      log.values.row(r).tail<3>() << q[0], q[1], 0.9;
    }
    log.numeric_attributes = {{"log_hz", 1000.0}};
    input.model = &model;
    input.robot = &robot;
    input.world = buildWorld(WorldConfig{}, 0);
    input.log = &log;
    input.title = "rig </script> title";
    input.summary_json = R"({"success": true, "fell": false})";
  }
  RobotConfig robot;
  Model model;
  LogTable log;
  ReplayInput input;
};

TEST(ReplayPage, FramesHoldEveryBodyPoseOfTheLoggedMotion) {
  ASSERT_TRUE(replayViewerAvailable());
  Rig rig("talos");
  const std::string page = replayPage(rig.input);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  const nlohmann::json d = pageData(page);  // the title's "</script>" did not end the element
  EXPECT_EQ(d["format"], "mcid-replay-1");
  EXPECT_EQ(d["title"], "rig </script> title");
  EXPECT_EQ(d["summary"]["success"], true);
  const int bodies = rig.model.bodyCount();
  ASSERT_EQ(d["robot"]["bodies"].size(), static_cast<std::size_t>(bodies));
  EXPECT_EQ(d["robot"]["bodies"][0]["name"], rig.model.body(0).name);
  const int frames = d["frames"]["count"];
  EXPECT_EQ(frames, 101);  // 2 s at 1 kHz shown at 50 Hz, both ends included
  const auto time = decode<double>(d["frames"]["time"]);
  const auto poses = decode<float>(d["frames"]["bodies"]);
  ASSERT_EQ(time.size(), 101u);
  ASSERT_EQ(poses.size(), 101u * static_cast<std::size_t>(bodies) * 7u);
  EXPECT_DOUBLE_EQ(time[1], 0.02);
  EXPECT_DOUBLE_EQ(time[100], 2.0);
  for (int f : {0, 37, 100}) {
    // Body 0 is the floating base: its pose is the logged one.
    const float* base = &poses[static_cast<std::size_t>(f * bodies) * 7];
    const Eigen::Index row = 20 * f;
    for (int k = 0; k < 7; ++k)
      EXPECT_NEAR(base[k], rig.log.values(row, 1 + k), 1e-6) << f << " " << k;
  }
  // Rigid links: the distance between every body and its parent's origin is the same in every
  // frame, while the knee and the base move.
  for (int b = 1; b < bodies; ++b) {
    const int parent = rig.model.body(b).parent;
    double first = -1.0;
    for (int f = 0; f < frames; f += 10) {
      const float* p = &poses[static_cast<std::size_t>(f * bodies + b) * 7];
      const float* q = &poses[static_cast<std::size_t>(f * bodies + parent) * 7];
      const double distance = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (first < 0) first = distance;
      EXPECT_NEAR(distance, first, 1e-5) << rig.model.body(b).name;
    }
  }
  // TALOS's collision shapes are boxes and cylinders.
  int boxes = 0, cylinders = 0;
  for (const auto& body : d["robot"]["bodies"])
    for (const auto& shape : body["shapes"]) {
      boxes += shape["type"] == "box";
      cylinders += shape["type"] == "cylinder";
      EXPECT_EQ(shape["quaternion"].size(), 4u);
    }
  EXPECT_GT(boxes, 20);
  EXPECT_GT(cylinders, 0);
  // The world, the surfaces and the signals the log has (and only those).
  EXPECT_EQ(d["world"]["boxes"][0]["name"], "floor");
  EXPECT_EQ(d["surfaces"].size(), rig.robot.surfaces.size());
  EXPECT_EQ(d["surfaces"][0]["polygon"].size(), rig.robot.surfaces[0].vertices.size());
  EXPECT_TRUE(d["series"].contains("com"));
  EXPECT_TRUE(d["series"].contains("contact"));
  EXPECT_FALSE(d["series"].contains("zmp_des"));
  EXPECT_FALSE(d["series"].contains("unexpected_link"));
  const auto contact = decode<float>(d["series"]["contact"]["data"]);
  EXPECT_EQ(contact[0], 1.0f);
  EXPECT_EQ(contact[2], 0.0f);
}

TEST(ReplayPage, UnexpectedContactsAppearWhenTheLogHasThem) {
  Rig rig("talos", 101);
  rig.log.names.insert(rig.log.names.end(),
                       {"unexpected_link", "unexpected_force", "unexpected_point_x",
                        "unexpected_point_y", "unexpected_point_z"});
  rig.log.values.conservativeResize(Eigen::NoChange, rig.log.values.cols() + 5);
  rig.log.values.rightCols<5>().setZero();
  rig.log.values.rightCols<5>().col(0).setConstant(-1.0);
  rig.log.values(50, rig.log.values.cols() - 5) = 7.0;  // body 7 touched something at 50 ms
  const nlohmann::json d = pageData(replayPage(rig.input, {.frame_hz = 1000.0}));
  ASSERT_TRUE(d["series"].contains("unexpected_link"));
  EXPECT_TRUE(d["series"].contains("unexpected_point"));
  EXPECT_EQ(d["series"]["unexpected_point"]["dims"], 3);
  const auto link = decode<float>(d["series"]["unexpected_link"]["data"]);
  ASSERT_EQ(link.size(), 101u);
  EXPECT_EQ(link[49], -1.0f);
  EXPECT_EQ(link[50], 7.0f);
}

TEST(ReplayPage, MeshRobotsShowTheirCollisionHulls) {
  Rig rig("jvrc1", 11);
  const nlohmann::json d = pageData(replayPage(rig.input));
  int convex = 0;
  for (const auto& body : d["robot"]["bodies"])
    for (const auto& shape : body["shapes"])
      if (shape["type"] == "convex") {
        ++convex;
        EXPECT_GE(shape["points"].size(), 12u);  // at least 4 points, x y z each
        EXPECT_EQ(shape["points"].size() % 3, 0u);
      }
  EXPECT_GT(convex, 10);
}

TEST(ReplayPage, ALogThatDoesNotFitTheRobotIsNamed) {
  Rig rig("talos", 11);
  rig.log.names[8] = "q_not_a_joint";
  try {
    replayPage(rig.input);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the log has no column 'q_" + rig.model.jointNames()[0] +
                                         "' (was it made with robot 'talos'?)"),
              std::string::npos)
        << e.what();
  }
  LogTable empty;
  rig.input.log = &empty;
  EXPECT_THROW(replayPage(rig.input), InputError);
  EXPECT_THROW(writeReplay("/nonexistent", "/tmp/x.html"), InputError);
}

}  // namespace
}  // namespace mcid::test
