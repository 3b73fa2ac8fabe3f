// mcid dynamics URDF --state STATE.json [--frames f1,f2,...] [--gravity gx,gy,gz] [--fixed-base]:
// every model quantity at one state, as one JSON object (matrices as arrays of rows).
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/core/errors.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::cli {

const char* const kDynamicsUsage =
    "usage: mcid dynamics URDF --state STATE.json [--frames f1,f2,...] [--gravity gx,gy,gz]\n"
    "                     [--fixed-base]\n"
    "  Prints one JSON object with nq, nv, joint_names, M, h, g, C, com, com_velocity, J_com,\n"
    "  Jdot_com_v, A_c, Adot_c_v, centroidal_momentum, com_inertia, total_mass and\n"
    "  frames: {name: {position, rotation, velocity, J, Jdot_v}}; matrices are arrays of rows.\n"
    "  STATE.json  {\"q\": [...], \"v\": [...]}: q = [p_B; quaternion x y z w; joints],\n"
    "              v = α = [v_B; ω_B (world frame); joint velocities], joints in the order of\n"
    "              `mcid inspect`\n"
    "  --frames    frames whose pose, velocity, Jacobian J (6 x nv, linear rows first,\n"
    "              world-aligned, at the frame origin) and J̇α to print\n"
    "  --gravity   gravity in the world frame, m/s² (default 0,0,-9.81)\n"
    "  --fixed-base  weld the root link to the world (q = joints, α = q̇)\n";

namespace {

/// Reads STATE.json; every error names the file and the key or index.
void readState(const std::string& path, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file (" + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    const bool non_finite = text.str().find("NaN") != std::string::npos ||
                            text.str().find("nan") != std::string::npos ||
                            text.str().find("Infinity") != std::string::npos ||
                            e.id == 406;  // number overflow
    throw InputError(path + ": invalid JSON" +
                     (non_finite ? " (NaN and infinite values are not JSON numbers)" : "") + ": " +
                     e.what());
  }
  MCID_THROW_UNLESS(j.is_object(), InputError, path,
                    ": expected an object {\"q\": [...], \"v\": [...]}, got ", j.type_name());
  for (const auto& [key, value] : j.items())
    MCID_THROW_UNLESS(key == "q" || key == "v", InputError, path, ": unknown key '", key,
                      "' (expected q and v)");
  const auto vector = [&](const char* key) {
    MCID_THROW_UNLESS(j.contains(key), InputError, path, ": missing key '", key, "'");
    const nlohmann::json& a = j[key];
    MCID_THROW_UNLESS(a.is_array(), InputError, path, ": ", key,
                      ": expected an array of numbers, got ", a.type_name());
    Eigen::VectorXd out(static_cast<Eigen::Index>(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      MCID_THROW_UNLESS(a[i].is_number(), InputError, path, ": ", key, "[", i,
                        "]: expected a number, got ", a[i].dump());
      out[static_cast<Eigen::Index>(i)] = a[i].get<double>();
    }
    return out;
  };
  q = vector("q");
  v = vector("v");
}

nlohmann::json matrixRows(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}
nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

namespace {

struct DynamicsLine {
  std::vector<std::string> positionals;
  std::optional<std::string> state, frames, gravity;
  bool fixed_base = false;
};

int dynamics(const DynamicsLine& line) {
  const std::string& urdf = onlyPositional(line.positionals, "URDF file");
  const auto& state_path = line.state;
  if (!state_path) throw UsageError("missing --state STATE.json");

  UrdfOptions options;
  options.floating_base = !line.fixed_base;
  if (const auto& g = line.gravity) {
    const std::vector<double> values = parseNumberList(*g, "--gravity");
    if (values.size() != 3)
      throw UsageError("--gravity: expected 3 numbers gx,gy,gz, got " +
                       std::to_string(values.size()));
    options.gravity = Eigen::Vector3d(values[0], values[1], values[2]);
  }
  const Model model = buildModelFromUrdf(urdf, options);

  std::vector<FrameIndex> frames;
  if (const auto& list = line.frames) {
    for (const std::string& name : splitComma(*list))
      frames.push_back(model.frameIndex(name, "--frames"));
  }

  Eigen::VectorXd q, v;
  readState(*state_path, q, v);
  checkConfiguration(model, q, *state_path + ": q");
  checkVelocity(model, v, *state_path + ": v");

  Data data(model, frames);
  computeAllTerms(model, data, q, v);

  nlohmann::json out;
  out["nq"] = model.nq();
  out["nv"] = model.nv();
  out["joint_names"] = model.jointNames();
  out["gravity"] = vectorJson(model.gravity());
  out["total_mass"] = model.totalMass();
  out["M"] = matrixRows(data.M);
  out["h"] = vectorJson(data.h);
  out["g"] = vectorJson(data.g);
  out["C"] = matrixRows(data.C);
  out["com"] = vectorJson(data.com_position);
  out["com_velocity"] = vectorJson(data.com_velocity);
  out["J_com"] = matrixRows(data.J_com);
  out["Jdot_com_v"] = vectorJson(data.Jdot_com_v);
  out["A_c"] = matrixRows(data.A_c);
  out["Adot_c_v"] = vectorJson(data.Adot_c_v);
  out["centroidal_momentum"] = vectorJson(data.centroidal_momentum);
  out["com_inertia"] = matrixRows(data.com_inertia);
  out["frames"] = nlohmann::json::object();
  for (const FrameKinematics& f : data.frames) {
    out["frames"][model.frame(f.frame).name] = {{"position", vectorJson(f.pose.translation)},
                                                {"rotation", matrixRows(f.pose.rotation)},
                                                {"velocity", vectorJson(f.velocity)},
                                                {"J", matrixRows(f.J)},
                                                {"Jdot_v", vectorJson(f.Jdot_v)}};
  }
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

Job declareDynamics(CLI::App& app) {
  auto line = std::make_shared<DynamicsLine>();
  addPositionals(app, line->positionals);
  addText(app, "state", line->state);
  addText(app, "frames", line->frames);
  addText(app, "gravity", line->gravity);
  addFlag(app, "fixed-base", line->fixed_base);
  return [line] { return dynamics(*line); };
}

}  // namespace mcid::cli
