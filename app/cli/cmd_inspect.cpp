// mcid inspect URDF [--json] [--fixed-base]: what mcid makes of a robot description — degrees of
// freedom, joints in model order with their limits, bodies (after merging fixed links), frames,
// total mass and height.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/mesh.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::cli {

const char* const kInspectUsage =
    "usage: mcid inspect URDF [--json] [--fixed-base]\n"
    "  Prints the model mcid builds from URDF: nq, nv, the joints in model order (the order of\n"
    "  q and α after the floating base) with their limits, the bodies (URDF links joined by fixed\n"
    "  joints are merged), the frames, the total mass and the height at the zero pose (from the\n"
    "  collision shapes; meshes are read, package:// paths resolved from the URDF's folder up).\n"
    "  --json        one JSON object (joint_names, nq, nv, total_mass, height, joints, bodies,\n"
    "                frames) instead of text\n"
    "  --fixed-base  weld the root link to the world instead of a 6-DoF floating base\n";

namespace {

/// Vertical extent of the collision shapes at the zero configuration (of the frame origins if
/// the model has no collision shapes). Mesh shapes count by their vertices (package:// paths
/// resolved from the URDF's folder); a mesh that cannot be read throws ModelError naming it.
double modelHeight(const Model& model, const std::string& urdf_path) {
  Data data(model);
  forwardKinematics(model, data, neutralConfiguration(model));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    for (const CollisionShape& s : model.body(b).collisions) {
      const Transform X = data.body_pose[b] * s.placement;
      const Eigen::Vector3d row = X.rotation.row(2).transpose().cwiseAbs();  // |z of each axis|
      double half = 0.0;
      switch (s.kind) {
        case CollisionShape::Kind::kBox:
          half = 0.5 * row.dot(s.box_size);
          break;
        case CollisionShape::Kind::kCylinder:
          half = 0.5 * s.length * row.z() +
                 s.radius * std::sqrt(std::max(0.0, 1.0 - row.z() * row.z()));
          break;
        case CollisionShape::Kind::kSphere:
          half = s.radius;
          break;
        case CollisionShape::Kind::kMesh:
          for (const Eigen::Vector3d& p : meshCollisionPoints(s, urdf_path, {})) {
            lo = std::min(lo, X.apply(p).z());
            hi = std::max(hi, X.apply(p).z());
          }
          continue;
      }
      lo = std::min(lo, X.translation.z() - half);
      hi = std::max(hi, X.translation.z() + half);
    }
  }
  if (!std::isfinite(lo)) {
    for (FrameIndex f = 0; f < model.frameCount(); ++f) {
      const double z = framePose(model, data, f).translation.z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  return hi - lo;
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json rows(const Eigen::Matrix3d& R) {
  return {vec(R.row(0).transpose()), vec(R.row(1).transpose()), vec(R.row(2).transpose())};
}

std::string limit(double x) {
  if (!std::isfinite(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

void printJson(const Model& model, const std::string& path, double height) {
  nlohmann::json j;
  j["robot"] = model.name();
  j["urdf"] = path;
  j["nq"] = model.nq();
  j["nv"] = model.nv();
  j["floating_base"] = model.hasFloatingBase();
  j["total_mass"] = model.totalMass();
  j["height"] = height;
  j["gravity"] = vec(model.gravity());
  j["joint_names"] = model.jointNames();
  j["joints"] = nlohmann::json::array();
  for (JointIndex k = 0; k < model.jointCount(); ++k) {
    const Joint& jt = model.joint(k);
    const Body& body = model.body(k + 1);
    j["joints"].push_back({{"name", jt.name},
                           {"type", jt.continuous ? "continuous" : toString(jt.type)},
                           {"q_index", jt.q_index},
                           {"v_index", jt.v_index},
                           {"axis", vec(jt.axis)},
                           {"lower", number(jt.lower)},
                           {"upper", number(jt.upper)},
                           {"velocity_limit", number(jt.velocity_limit)},
                           {"effort_limit", number(jt.effort_limit)},
                           {"parent_body", model.body(body.parent).name},
                           {"body", body.name}});
  }
  j["bodies"] = nlohmann::json::array();
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    j["bodies"].push_back(
        {{"name", body.name},
         {"parent", b == 0 ? nlohmann::json() : nlohmann::json(model.body(body.parent).name)},
         {"joint", body.joint.name},
         {"mass", body.inertia.mass},
         {"com", vec(body.inertia.com)},
         {"merged_links", body.merged_links},
         {"collision_shapes", body.collisions.size()}});
  }
  j["frames"] = nlohmann::json::array();
  for (const Frame& f : model.frames())
    j["frames"].push_back({{"name", f.name},
                           {"body", model.body(f.body).name},
                           {"translation", vec(f.placement.translation)},
                           {"rotation", rows(f.placement.rotation)}});
  std::cout << j.dump(2) << "\n";
}

template <class Rows, class Cell>
void printTable(const std::vector<std::string>& header, const Rows& rows_count, Cell cell) {
  std::vector<std::vector<std::string>> table{header};
  for (int r = 0; r < rows_count; ++r) {
    std::vector<std::string> row;
    for (std::size_t c = 0; c < header.size(); ++c) row.push_back(cell(r, c));
    table.push_back(row);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : table)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : table) {
    std::string line = " ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += " " + row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size(), ' ');
    }
    std::cout << line << "\n";
  }
}

void printText(const Model& model, const std::string& path, double height) {
  char buf[160];
  std::cout << "robot '" << model.name() << "' (" << path << ")\n";
  std::snprintf(buf, sizeof buf, "  nq %d, nv %d: %s + %d joints\n", model.nq(), model.nv(),
                model.hasFloatingBase()
                    ? "floating base (q: p_B, quaternion x y z w; α: v_B, ω_B world)"
                    : "fixed base",
                model.jointCount());
  std::cout << buf;
  std::snprintf(buf, sizeof buf,
                "  total mass %.4f kg, height %.4f m (zero pose, collision shapes)\n",
                model.totalMass(), height);
  std::cout << buf << "\njoints, in model order (limits: rad or m, rad/s or m/s, N·m or N):\n";
  printTable({"#", "name", "type", "q", "v", "lower", "upper", "velocity", "effort"},
             model.jointCount(), [&](int r, std::size_t c) -> std::string {
               const Joint& j = model.joint(r);
               switch (c) {
                 case 0:
                   return std::to_string(r);
                 case 1:
                   return j.name;
                 case 2:
                   return std::string(j.continuous ? "continuous" : toString(j.type));
                 case 3:
                   return std::to_string(j.q_index);
                 case 4:
                   return std::to_string(j.v_index);
                 case 5:
                   return limit(j.lower);
                 case 6:
                   return limit(j.upper);
                 case 7:
                   return limit(j.velocity_limit);
                 default:
                   return limit(j.effort_limit);
               }
             });
  std::cout << "\nbodies (URDF links joined by fixed joints are merged):\n";
  printTable({"#", "name", "parent", "joint", "mass", "merged links"}, model.bodyCount(),
             [&](int r, std::size_t c) -> std::string {
               const Body& b = model.body(r);
               switch (c) {
                 case 0:
                   return std::to_string(r);
                 case 1:
                   return b.name;
                 case 2:
                   return r == 0 ? "(world)" : model.body(b.parent).name;
                 case 3:
                   return b.joint.name;
                 case 4:
                   return limit(b.inertia.mass);
                 default: {
                   std::string s;
                   for (const auto& l : b.merged_links) s += (s.empty() ? "" : " ") + l;
                   return s.empty() ? "-" : s;
                 }
               }
             });
  std::cout << "\nframes (" << model.frameCount() << "):\n";
  printTable({"#", "name", "body", "x", "y", "z"}, model.frameCount(),
             [&](int r, std::size_t c) -> std::string {
               const Frame& f = model.frame(r);
               switch (c) {
                 case 0:
                   return std::to_string(r);
                 case 1:
                   return f.name;
                 case 2:
                   return model.body(f.body).name;
                 default:
                   return limit(f.placement.translation[static_cast<int>(c) - 3]);
               }
             });
}

}  // namespace

Job declareInspect(CLI::App& app) {
  struct Line {
    std::vector<std::string> positionals;
    bool json = false, fixed_base = false;
  };
  auto line = std::make_shared<Line>();
  addPositionals(app, line->positionals);
  addFlag(app, "json", line->json);
  addFlag(app, "fixed-base", line->fixed_base);
  return [line] {
    const std::string& path = onlyPositional(line->positionals, "URDF file");
    UrdfOptions options;
    options.floating_base = !line->fixed_base;
    const Model model = buildModelFromUrdf(path, options);
    const double height = modelHeight(model, path);
    if (line->json)
      printJson(model, path, height);
    else
      printText(model, path, height);
    return 0;
  };
}

}  // namespace mcid::cli
