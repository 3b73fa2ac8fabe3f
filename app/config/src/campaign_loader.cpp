#include "mcid/config/campaign_loader.hpp"

#include <cctype>
#include <filesystem>

#include "yaml_node.hpp"

#include "mcid/config/paths.hpp"

namespace mcid::config {

namespace {

/// A number or [lo, hi].
DrawRange readRange(const YamlNode& n) {
  DrawRange r;
  if (n.isScalar()) {
    r.lo = r.hi = n.asDouble();
  } else {
    const Eigen::VectorXd v = n.asVector(2);
    r.lo = v[0], r.hi = v[1];
    if (r.hi < r.lo) n.fail("expected [lo, hi] with lo <= hi");
  }
  return r;
}

PushSpec readPush(const YamlNode& n) {
  n.allowOnly({"link", "time", "duration", "direction_deg", "magnitude"});
  PushSpec p;
  const YamlNode link = n["link"];
  if (link.isSequence()) {
    for (std::size_t i = 0; i < link.size(); ++i) p.links.push_back(link.at(i).asString());
    if (p.links.empty()) link.fail("expected at least one link");
  } else {
    p.links.push_back(link.asString());
  }
  p.time = readRange(n["time"]);
  p.duration = readRange(n["duration"]);
  p.direction_deg = readRange(n["direction_deg"]);
  p.magnitude = readRange(n["magnitude"]);
  if (p.time.lo < 0.0) n["time"].fail("expected times >= 0");
  if (p.duration.lo <= 0.0) n["duration"].fail("expected durations > 0");
  if (p.magnitude.lo < 0.0) n["magnitude"].fail("expected magnitudes >= 0");
  return p;
}

std::string text(const YamlNode& n) {
  if (!n.isScalar()) n.fail("expected a scalar value");
  return n.raw().Scalar();
}

/// `values` of one axis: a sequence of scalars.
std::vector<std::string> readValues(const YamlNode& n) {
  if (!n.isSequence() || n.size() == 0) n.fail("expected a non-empty list of values");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(text(n.at(i)));
  return out;
}

void readStudy(const YamlNode& n, CampaignStudy& s) {
  n.allowOnly({"name", "scenario", "seeds", "duration", "sets", "grid", "pushes", "noise",
               "latency", "model_error", "recovery_curve", "goal"});
  s.scenario = resolveRelativeTo(n["scenario"].asString(), n.file());
  if (!std::filesystem::exists(s.scenario))
    n["scenario"].fail("scenario file not found: " + s.scenario);
  if (s.name.empty())
    s.name =
        n.has("name") ? n["name"].asString() : std::filesystem::path(s.scenario).stem().string();
  for (const char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      n["name"].fail("expected letters, digits, '_' or '-' (it names a directory)");
  const YamlNode seeds = n["seeds"];
  if (seeds.isScalar()) {
    const int count = seeds.asInt();
    if (count < 1) seeds.fail("expected a count >= 1 or a list of seeds");
    for (int i = 1; i <= count; ++i) s.seeds.push_back(static_cast<std::uint64_t>(i));
  } else {
    if (!seeds.isSequence() || seeds.size() == 0) seeds.fail("expected a count or a list of seeds");
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const int seed = seeds.at(i).asInt();
      if (seed < 0) seeds.at(i).fail("expected a seed >= 0");
      s.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
  }
  if (n.has("duration")) {
    s.duration = n["duration"].asDouble();
    if (!(*s.duration > 0.0)) n["duration"].fail("expected a positive number");
  }
  if (n.has("sets")) {
    const YamlNode sets = n["sets"];
    if (!sets.isSequence()) sets.fail("expected a list of key.path=value overrides");
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const std::string set = sets.at(i).asString();
      if (set.find('=') == std::string::npos || set.front() == '=')
        sets.at(i).fail("expected key.path=value, got '" + set + "'");
      s.sets.push_back(set);
    }
  }
  if (n.has("grid")) {
    const YamlNode grid = n["grid"];
    if (!grid.isMap()) grid.fail("expected a map dotted.key -> list of values");
    for (const auto& key : grid.keys()) {
      GridAxis axis{key, {}};
      for (const auto& v : readValues(grid[key]))
        axis.values.push_back({key + "=" + v, {key + "=" + v}});
      s.grid.push_back(axis);
    }
  }
  // Shorthands for the realism levels: grid axes over the robot configuration's keys.
  if (n.has("noise")) {
    GridAxis axis{"noise", {}};
    for (const auto& v : readValues(n["noise"]))
      axis.values.push_back({"noise=" + v, {"sensors.noise_scale=" + v}});
    s.grid.push_back(axis);
  }
  if (n.has("latency")) {
    GridAxis axis{"latency", {}};
    for (const auto& v : readValues(n["latency"]))
      axis.values.push_back({"latency=" + v, {"plant.actuation_latency_ticks=" + v}});
    s.grid.push_back(axis);
  }
  if (n.has("model_error")) {
    GridAxis axis{"model_error", {}};
    for (const auto& v : readValues(n["model_error"]))
      axis.values.push_back({"model_error=" + v,
                             {"plant.model_error.mass=" + v, "plant.model_error.com=" + v,
                              "plant.model_error.inertia=" + v}});
    s.grid.push_back(axis);
  }
  if (n.has("pushes")) {
    const YamlNode pushes = n["pushes"];
    if (pushes.isMap()) {
      s.pushes.push_back(readPush(pushes));
    } else {
      if (!pushes.isSequence()) pushes.fail("expected a push or a list of pushes");
      for (std::size_t i = 0; i < pushes.size(); ++i) s.pushes.push_back(readPush(pushes.at(i)));
    }
  }
  s.recovery_curve = n.getBool("recovery_curve", false);
  if (n.has("goal")) {
    const YamlNode goal = n["goal"];
    goal.allowOnly({"max_fall_rate"});
    s.max_fall_rate = goal["max_fall_rate"].asDouble();
    if (!(s.max_fall_rate >= 0.0 && s.max_fall_rate <= 1.0))
      goal["max_fall_rate"].fail("expected a fraction in [0, 1]");
  }
  if (s.recovery_curve && s.pushes.size() != 1)
    n["recovery_curve"].fail("a recovery curve needs exactly one push per run");
}

}  // namespace

Campaign loadCampaign(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  Campaign c;
  c.file = std::filesystem::absolute(path).lexically_normal().string();
  c.name = root.has("name") ? root["name"].asString() : std::filesystem::path(path).stem().string();
  if (root.has("studies")) {
    root.allowOnly({"name", "studies"});
    const YamlNode studies = root["studies"];
    if (!studies.isSequence() || studies.size() == 0) studies.fail("expected a list of studies");
    for (std::size_t i = 0; i < studies.size(); ++i) {
      CampaignStudy s;
      readStudy(studies.at(i), s);
      for (const auto& other : c.studies)
        if (other.name == s.name) studies.at(i).fail("duplicate study name '" + s.name + "'");
      c.studies.push_back(std::move(s));
    }
  } else {
    CampaignStudy s;
    readStudy(root, s);
    c.studies.push_back(std::move(s));
  }
  return c;
}

}  // namespace mcid::config
