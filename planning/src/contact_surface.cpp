#include "mcid/planning/contact_surface.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"

namespace mcid {

Eigen::Vector3d ContactSurface::vertexInWorld(std::size_t k) const {
  return p_WS + R_WS.leftCols<2>() * vertices[k];
}

void validateContactSurface(const ContactSurface& s, const std::string& what) {
  MCID_THROW_UNLESS(s.p_WS.allFinite() && s.R_WS.allFinite(), InputError, what,
                    ": pose must be finite");
  const double orth =
      (s.R_WS.transpose() * s.R_WS - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  MCID_THROW_UNLESS(orth < 1e-9 && s.R_WS.determinant() > 0.0, InputError, what,
                    ": orientation must be a rotation matrix (orthonormal, det +1)");
  MCID_THROW_UNLESS(std::isfinite(s.friction) && s.friction >= 0.0, InputError, what,
                    ": friction coefficient must be finite and >= 0, got ", s.friction);
  const std::size_t n = s.vertices.size();
  MCID_THROW_UNLESS(n >= 3, InputError, what, ": a contact polygon needs at least 3 vertices, got ",
                    n);
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    MCID_THROW_UNLESS(s.vertices[i].allFinite(), InputError, what, ": vertex ", i,
                      " must be finite");
    const Eigen::Vector2d& a = s.vertices[i];
    const Eigen::Vector2d& b = s.vertices[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  MCID_THROW_UNLESS(area2 > 1e-10, InputError, what,
                    ": polygon must be counter-clockwise with non-zero area (twice the signed "
                    "area is ",
                    area2, ")");
  // Convex: every turn is a left turn (collinear corners are tolerated).
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = s.vertices[(i + 1) % n] - s.vertices[i];
    const Eigen::Vector2d e2 = s.vertices[(i + 2) % n] - s.vertices[(i + 1) % n];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    MCID_THROW_UNLESS(cross >= -1e-12 * (1.0 + e1.squaredNorm() + e2.squaredNorm()), InputError,
                      what, ": polygon must be convex, vertex ", (i + 1) % n, " is a right turn");
  }
}

Eigen::Matrix<double, 3, 4> frictionPyramidGenerators(const Eigen::Matrix3d& R_WS, double mu) {
  const Eigen::Vector3d t_x = R_WS.col(0);
  const Eigen::Vector3d t_y = R_WS.col(1);
  const Eigen::Vector3d n = R_WS.col(2);
  Eigen::Matrix<double, 3, 4> beta;
  beta.col(0) = (n + mu * t_x).normalized();
  beta.col(1) = (n - mu * t_x).normalized();
  beta.col(2) = (n + mu * t_y).normalized();
  beta.col(3) = (n - mu * t_y).normalized();
  return beta;
}

void contactWrenchMatrix(const ContactSurface& surface,
                         const Eigen::Vector3d& about,
                         Eigen::Ref<Eigen::MatrixXd> W) {
  MCID_CHECK_SIZE("contactWrenchMatrix: W rows", W.rows(), 6);
  MCID_CHECK_SIZE("contactWrenchMatrix: W columns", W.cols(), surface.generatorCount());
  const Eigen::Matrix<double, 3, 4> beta =
      frictionPyramidGenerators(surface.R_WS, surface.friction);
  for (std::size_t k = 0; k < surface.vertices.size(); ++k) {
    const Eigen::Vector3d r = surface.vertexInWorld(k) - about;
    for (int j = 0; j < 4; ++j) {
      const Eigen::Index col = 4 * static_cast<Eigen::Index>(k) + j;
      W.block<3, 1>(0, col) = beta.col(j);
      W.block<3, 1>(3, col) = r.cross(beta.col(j));
    }
  }
}

Eigen::MatrixXd contactWrenchMatrix(const ContactSurface& surface, const Eigen::Vector3d& about) {
  Eigen::MatrixXd W(6, surface.generatorCount());
  contactWrenchMatrix(surface, about, W);
  return W;
}

}  // namespace mcid
