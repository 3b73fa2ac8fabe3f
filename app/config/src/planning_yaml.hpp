#pragma once
// Pieces shared by the plan and stance loaders (internal to mcid::config).

#include <string>
#include <vector>

#include "yaml_node.hpp"
#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"

namespace mcid::config {

/// R = Rz(yaw) · Ry(pitch) · Rx(roll), the URDF convention.
inline Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline std::vector<Eigen::Vector2d> readVertices(const YamlNode& n) {
  if (!n.isSequence()) n.fail("expected a sequence of [x, y] vertices");
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.emplace_back(n.at(i).asVector(2));
  return v;
}

inline Eigen::Matrix3d readRpy(const YamlNode& parent) {
  return parent.has("rpy") ? rotationFromRpy(parent["rpy"].asVector(3))
                           : Eigen::Matrix3d::Identity();
}

/// Runs `check`, turning its InputError into a ConfigError prefixed with the file name.
template <class Check>
void checkAsConfig(const std::string& file, Check&& check) {
  try {
    check();
  } catch (const InputError& e) {
    throw ConfigError(file + ": " + e.what());
  }
}

}  // namespace mcid::config
