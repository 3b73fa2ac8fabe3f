#pragma once
// Fixed-size Eigen aliases shared by every mcid module. The index types and the forward
// declarations of each module's types live in that module's fwd.hpp (e.g. mcid/model/fwd.hpp).

#include <Eigen/Core>

namespace mcid {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// 6 × n, e.g. a frame Jacobian (linear rows first).
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// 3 × n, e.g. the CoM Jacobian.
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

}  // namespace mcid
