// The data of a replay page (format "mcid-replay-1", read by viewer/src/data.js): the robot's
// shapes per body, the world's boxes, the contact surfaces' polygons, and per frame the pose of
// every body and surface (forward kinematics of the logged configuration, float32 base64) and
// the overlay signals the log has (CoM, ZMPs, contacts, contact forces, unexpected contacts).
#include "mcid/replay/replay_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "replay_template.hpp"
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/mesh.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/replay/run_record.hpp"

namespace mcid {

namespace {

using Json = nlohmann::json;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::string base64(const void* data, std::size_t size) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* in = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned v =
        (in[i] << 16) | (i + 1 < size ? in[i + 1] << 8 : 0) | (i + 2 < size ? in[i + 2] : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[v & 63] : '=';
  }
  return out;
}

template <class T>
std::string base64(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

Json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Json quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}

Json shapeJson(const CollisionShape& shape, const RobotConfig& robot) {
  Json j;
  j["position"] = vec(shape.placement.translation);
  j["quaternion"] = quat(shape.placement.rotation);
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      j["type"] = "box";
      j["size"] = vec(shape.box_size);
      break;
    case CollisionShape::Kind::kCylinder:
      j["type"] = "cylinder";
      j["radius"] = shape.radius;
      j["length"] = shape.length;
      break;
    case CollisionShape::Kind::kSphere:
      j["type"] = "sphere";
      j["radius"] = shape.radius;
      break;
    case CollisionShape::Kind::kMesh: {
      // The plant's collider: the convex hull of these points (scaled, in the shape's frame).
      j["type"] = "convex";
      std::vector<double> points;
      for (const Eigen::Vector3d& p : meshCollisionPoints(shape, robot.urdf_path, robot.meshes))
        points.insert(points.end(), {p.x(), p.y(), p.z()});
      j["points"] = points;
      break;
    }
  }
  return j;
}

/// Column indices of the signals `prefix` + suffix, or -1 each when any is missing.
std::vector<int> columns(const LogTable& log,
                         const std::string& prefix,
                         const std::vector<std::string>& suffixes) {
  std::vector<int> out;
  for (const auto& s : suffixes) out.push_back(log.find(prefix + s));
  if (std::find(out.begin(), out.end(), -1) != out.end()) return {};
  return out;
}

/// A per-frame series of the given columns (NaN where a column is absent).
Json series(const LogTable& log,
            const std::vector<Eigen::Index>& rows,
            const std::vector<int>& cols) {
  std::vector<float> values;
  values.reserve(rows.size() * cols.size());
  for (Eigen::Index r : rows)
    for (int c : cols) values.push_back(c >= 0 ? static_cast<float>(log.values(r, c)) : kNaN);
  return {{"dims", cols.size()}, {"data", base64(values)}};
}

void addSeries(Json& out,
               const char* name,
               const LogTable& log,
               const std::vector<Eigen::Index>& rows,
               const std::string& prefix,
               const std::vector<std::string>& suffixes) {
  const std::vector<int> cols = columns(log, prefix, suffixes);
  if (!cols.empty()) out[name] = series(log, rows, cols);
}

/// Rows of the log shown as frames: every stride-th, and the last.
std::vector<Eigen::Index> frameRows(const LogTable& log, double frame_hz) {
  const Eigen::Index n = log.rows();
  double log_hz = log.numericAttribute("log_hz");
  const int time = log.find("time");
  if (!(log_hz > 0.0) && time >= 0 && n > 1)
    log_hz = (n - 1) / std::max(1e-9, log.values(n - 1, time) - log.values(0, time));
  const Eigen::Index stride =
      std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::lround(log_hz / frame_hz)));
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < n; r += stride) rows.push_back(r);
  if (n > 0 && rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

/// Escapes "</" so that the JSON cannot end its <script> element.
std::string scriptSafe(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += "\\";
  }
  return out;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

bool replayViewerAvailable() { return detail::kReplayViewerAvailable; }

std::string replayPage(const ReplayInput& in, const ReplayOptions& options) {
  MCID_THROW_UNLESS(in.model != nullptr && in.robot != nullptr && in.log != nullptr, InputError,
                    "replay: model, robot and log are required");
  MCID_THROW_UNLESS(
      replayViewerAvailable(), InputError,
      "replay: this mcid was built without the replay viewer (MCID_REPLAY_VIEWER=OFF)");
  MCID_THROW_UNLESS(options.frame_hz > 0.0, InputError, "replay: frame_hz must be > 0");
  const Model& model = *in.model;
  const RobotConfig& robot = *in.robot;
  const LogTable& log = *in.log;
  MCID_THROW_UNLESS(log.rows() > 0, InputError, "replay: the log has no rows");

  // The configuration columns, in q's order.
  std::vector<int> q_columns;
  if (model.hasFloatingBase()) {
    q_columns = columns(log, "base_", {"x", "y", "z", "qx", "qy", "qz", "qw"});
    MCID_THROW_UNLESS(!q_columns.empty(), InputError,
                      "replay: the log has no base pose (base_x … base_qw) for a floating base");
  }
  for (const std::string& joint : model.jointNames()) {
    const int c = log.find("q_" + joint);
    MCID_THROW_UNLESS(c >= 0, InputError, "replay: the log has no column 'q_", joint,
                      "' (was it made with robot '", robot.name, "'?)");
    q_columns.push_back(c);
  }
  MCID_THROW_UNLESS(static_cast<int>(q_columns.size()) == model.nq(), InputError,
                    "replay: the log's configuration has ", q_columns.size(),
                    " columns, the model nq ", model.nq());
  std::vector<FrameIndex> surface_frames;
  for (const auto& s : robot.surfaces) surface_frames.push_back(model.frameIndex(s.frame));

  const std::vector<Eigen::Index> rows = frameRows(log, options.frame_hz);
  const int bodies = model.bodyCount(), surfaces = static_cast<int>(robot.surfaces.size());
  std::vector<double> time;
  std::vector<float> body_poses, surface_poses;
  body_poses.reserve(rows.size() * static_cast<std::size_t>(bodies) * 7);
  surface_poses.reserve(rows.size() * static_cast<std::size_t>(surfaces) * 7);
  Data data(model);
  Eigen::VectorXd q(model.nq());
  const int time_column = log.find("time");
  const auto push = [](std::vector<float>& out, const Transform& X) {
    const Eigen::Quaterniond r(X.rotation);
    for (double v :
         {X.translation.x(), X.translation.y(), X.translation.z(), r.x(), r.y(), r.z(), r.w()})
      out.push_back(static_cast<float>(v));
  };
  for (Eigen::Index r : rows) {
    for (int i = 0; i < model.nq(); ++i)
      q[i] = log.values(r, q_columns[static_cast<std::size_t>(i)]);
    if (model.hasFloatingBase()) q.segment<4>(3).normalize();
    forwardKinematics(model, data, q);
    time.push_back(time_column >= 0 ? log.values(r, time_column) : static_cast<double>(r));
    for (int b = 0; b < bodies; ++b) push(body_poses, data.body_pose[static_cast<std::size_t>(b)]);
    for (FrameIndex f : surface_frames) push(surface_poses, framePose(model, data, f));
  }

  Json doc;
  doc["format"] = "mcid-replay-1";
  doc["title"] = in.title;
  doc["summary"] = nullptr;
  if (!in.summary_json.empty()) {
    try {
      doc["summary"] = Json::parse(in.summary_json);
    } catch (const Json::exception&) {
    }
  }
  Json body_list = Json::array();
  for (int b = 0; b < bodies; ++b) {
    Json shapes = Json::array();
    for (const CollisionShape& s : model.body(b).collisions) shapes.push_back(shapeJson(s, robot));
    body_list.push_back({{"name", model.body(b).name}, {"shapes", shapes}});
  }
  doc["robot"] = {{"name", robot.name}, {"bodies", body_list}};
  Json boxes = Json::array();
  for (const StaticBox& box : in.world.boxes)
    boxes.push_back({{"name", box.name},
                     {"size", vec(box.size)},
                     {"position", vec(box.pose.translation())},
                     {"quaternion", quat(box.pose.rotation())},
                     {"ground", box.ground}});
  doc["world"] = {{"boxes", boxes}};
  Json surface_list = Json::array();
  for (const auto& s : robot.surfaces) {
    Json polygon = Json::array();
    for (const Eigen::Vector2d& v : s.vertices) polygon.push_back({v.x(), v.y()});
    surface_list.push_back({{"name", s.name}, {"polygon", polygon}});
  }
  doc["surfaces"] = surface_list;
  doc["frames"] = {{"count", rows.size()},
                   {"time", base64(time)},
                   {"bodies", base64(body_poses)},
                   {"surfaces", base64(surface_poses)}};

  Json s = Json::object();
  addSeries(s, "com", log, rows, "true_com_", {"x", "y", "z"});
  addSeries(s, "com_des", log, rows, "com_des_", {"x", "y"});
  for (const char* zmp : {"zmp_des", "zmp_ref", "zmp_est"})
    addSeries(s, zmp, log, rows, std::string(zmp) + "_", {"x", "y"});
  if (surfaces > 0) {
    std::vector<int> contact, force;
    for (const auto& surface : robot.surfaces) {
      contact.push_back(log.find("contact_" + surface.name));
      // The plant's contact force (world axes); older logs: the controller's measured one.
      std::vector<int> f = columns(log, "true_" + surface.name + "_", {"fx", "fy", "fz"});
      if (f.empty()) f = columns(log, surface.name + "_wrench_meas_", {"fx", "fy", "fz"});
      if (f.empty()) f = {-1, -1, -1};
      force.insert(force.end(), f.begin(), f.end());
    }
    if (std::any_of(contact.begin(), contact.end(), [](int c) { return c >= 0; }))
      s["contact"] = series(log, rows, contact);
    if (std::any_of(force.begin(), force.end(), [](int c) { return c >= 0; }))
      s["force"] = series(log, rows, force);
  }
  // Unexpected-contact reporting (bullet_sim's UnexpectedContactMonitor), when the run logged it.
  if (const int link = log.find("unexpected_link"); link >= 0) {
    s["unexpected_link"] = series(log, rows, {link});
    addSeries(s, "unexpected_point", log, rows, "unexpected_point_", {"x", "y", "z"});
    addSeries(s, "unexpected_force", log, rows, "unexpected_", {"force"});
  }
  doc["series"] = s;

  return detail::replayPageHead() + "<script id=\"mcid-replay-data\" type=\"application/json\">" +
         scriptSafe(doc.dump()) + "</script>" + detail::replayPageTail();
}

void writeReplay(const std::string& run_dir,
                 const std::string& html_path,
                 const ReplayOptions& options) {
  namespace fs = std::filesystem;
  const RunRecord record = readRunRecord(run_dir);
  Scenario scenario = config::loadScenario(record.scenario_file, record.sets);
  const Model model = buildRobotModel(scenario.robot);
  const LogTable log = readLog((fs::path(run_dir) / record.log).string());
  ReplayInput in;
  in.model = &model;
  in.robot = &scenario.robot;
  in.world = buildWorld(scenario.world, record.seed);
  in.log = &log;
  in.title = scenario.name;
  const fs::path summary = fs::path(run_dir) / "summary.json";
  if (fs::exists(summary)) in.summary_json = readText(summary.string());
  const std::string page = replayPage(in, options);
  std::ofstream out(html_path, std::ios::binary);
  MCID_THROW_UNLESS(out.good(), InputError, html_path, ": cannot create the file");
  out << page;
  MCID_THROW_UNLESS(out.good(), InputError, html_path, ": write failed");
}

}  // namespace mcid
