#include "mcid/planning/feasible_region.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/LU>

#include "mcid/core/errors.hpp"

namespace mcid {

void validateStance(const StaticStance& s) {
  MCID_THROW_UNLESS(!s.contacts.empty(), InputError,
                    "stance: expected at least one contact, got 0");
  MCID_THROW_UNLESS(std::isfinite(s.mass) && s.mass > 0.0, InputError,
                    "stance: mass must be > 0, got ", s.mass);
  MCID_THROW_UNLESS(std::isfinite(s.gravity) && s.gravity > 0.0, InputError,
                    "stance: gravity must be > 0, got ", s.gravity);
  for (std::size_t l = 0; l < s.contacts.size(); ++l)
    validateContactSurface(
        s.contacts[l], "stance: contact " + std::to_string(l) + " '" + s.contacts[l].name + "'");
  if (!s.max_normal_force.empty()) {
    MCID_CHECK_SIZE("stance: max_normal_force", s.max_normal_force.size(), s.contacts.size());
    for (std::size_t l = 0; l < s.max_normal_force.size(); ++l)
      MCID_THROW_UNLESS(s.max_normal_force[l] >= 0.0, InputError, "stance: contact ", l, " '",
                        s.contacts[l].name, "': max normal force must be >= 0, got ",
                        s.max_normal_force[l]);
  }
  const WrenchLimits& w = s.wrench_limits;
  if (!w.empty()) {
    MCID_CHECK_SIZE("stance: wrench_limits.A columns", w.A.cols(), 6 * s.contacts.size());
    MCID_CHECK_SIZE("stance: wrench_limits.lower", w.lower.size(), w.A.rows());
    MCID_CHECK_SIZE("stance: wrench_limits.upper", w.upper.size(), w.A.rows());
    MCID_THROW_UNLESS(w.A.allFinite(), InputError, "stance: wrench_limits.A must be finite");
    for (Eigen::Index i = 0; i < w.A.rows(); ++i)
      MCID_THROW_UNLESS(w.lower[i] <= w.upper[i], InputError, "stance: wrench_limits row ", i,
                        ": expected lower <= upper, got [", w.lower[i], ", ", w.upper[i], "]");
  }
}

namespace {

// Static equilibrium as an LP in x = [λ (generator intensities, in units of m·g); c'_x; c'_y],
// with c' = c − o the CoM relative to the contacts' centroid o (keeps moment arms small):
//   Σ f(λ) = (0, 0, 1),   Σ (v − o) × f(λ) = c' × ẑ = (c'_y, −c'_x, 0),   λ ≥ 0,
// plus the optional normal-force caps and wrench rows. c_z drops out: the region is a prism.
class StaticEquilibriumLp {
 public:
  StaticEquilibriumLp(const StaticStance& stance,
                      double max_extent,
                      LpBackend backend,
                      const LpSettings& settings)
      : solver_(makeLpSolver(backend, settings)) {
    validateStance(stance);
    const std::size_t L = stance.contacts.size();
    int n_lambda = 0;
    origin_.setZero();
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(kLpInfinity), hi = -lo;
    for (const auto& c : stance.contacts) {
      n_lambda += c.generatorCount();
      origin_ += c.p_WS / static_cast<double>(L);
      for (std::size_t k = 0; k < c.vertices.size(); ++k) {
        lo = lo.cwiseMin(c.vertexInWorld(k).head<2>());
        hi = hi.cwiseMax(c.vertexInWorld(k).head<2>());
      }
    }
    const double mg = stance.mass * stance.gravity;
    int n_caps = 0;
    for (double cap : stance.max_normal_force)
      if (std::isfinite(cap)) ++n_caps;
    const int n_wrench = static_cast<int>(stance.wrench_limits.A.rows());
    cols_ = n_lambda + 2;
    LpProblem p;
    p.A = Eigen::MatrixXd::Zero(6 + n_caps + n_wrench, cols_);
    p.row_lower = Eigen::VectorXd::Zero(p.A.rows());
    p.row_upper = Eigen::VectorXd::Zero(p.A.rows());
    p.row_lower[2] = p.row_upper[2] = 1.0;  // Σ f_z = m g (scaled to 1)
    int col = 0, cap_row = 6;
    Eigen::MatrixXd stacked_wrench = Eigen::MatrixXd::Zero(6 * L, n_lambda);  // F / (m g)
    for (std::size_t l = 0; l < L; ++l) {
      const ContactSurface& c = stance.contacts[l];
      const int n = c.generatorCount();
      p.A.block(0, col, 6, n) = contactWrenchMatrix(c, origin_);
      stacked_wrench.block(6 * l, col, 6, n) = contactWrenchMatrix(c, c.p_WS);
      if (!stance.max_normal_force.empty() && std::isfinite(stance.max_normal_force[l])) {
        // Each unit generator carries a normal force 1/√(1+μ²).
        p.A.block(cap_row, col, 1, n).setConstant(1.0 / std::sqrt(1.0 + c.friction * c.friction));
        p.row_lower[cap_row] = -kLpInfinity;
        p.row_upper[cap_row] = stance.max_normal_force[l] / mg;
        ++cap_row;
      }
      col += n;
    }
    if (n_wrench > 0) {
      p.A.block(6 + n_caps, 0, n_wrench, n_lambda) = mg * stance.wrench_limits.A * stacked_wrench;
      p.row_lower.tail(n_wrench) = stance.wrench_limits.lower;
      p.row_upper.tail(n_wrench) = stance.wrench_limits.upper;
    }
    // Moment rows: Σ m(λ) − (c'_y, −c'_x, 0) = 0.
    p.A(3, n_lambda + 1) = -1.0;
    p.A(4, n_lambda) = 1.0;
    p.col_lower = Eigen::VectorXd::Zero(cols_);
    p.col_upper = Eigen::VectorXd::Constant(cols_, kLpInfinity);
    box_lo_ = lo - origin_.head<2>() - Eigen::Vector2d::Constant(max_extent);
    box_hi_ = hi - origin_.head<2>() + Eigen::Vector2d::Constant(max_extent);
    p.col_lower.tail<2>() = box_lo_;
    p.col_upper.tail<2>() = box_hi_;
    p.objective = Eigen::VectorXd::Zero(cols_);
    solver_->setup(p);
    objective_ = Eigen::VectorXd::Zero(cols_);
  }

  /// Support point of the region in direction d (world xy), or the LP status on failure.
  LpStatus support(const Eigen::Vector2d& d, Eigen::Vector2d& point) {
    objective_.tail<2>() = d;
    solver_->setObjective(objective_, LpSense::kMaximize);
    const LpResult& r = solver_->solve();
    if (r.status == LpStatus::kOptimal) point = r.x.tail<2>() + origin_.head<2>();
    return r.status;
  }

  bool feasibleAt(const Eigen::Vector2d& com_xy) {
    const Eigen::Vector2d c = com_xy - origin_.head<2>();
    if ((c.array() < box_lo_.array()).any() || (c.array() > box_hi_.array()).any()) return false;
    solver_->setColumnBounds(cols_ - 2, c.x(), c.x());
    solver_->setColumnBounds(cols_ - 1, c.y(), c.y());
    solver_->setObjective(objective_.setZero(), LpSense::kMinimize);
    return solver_->solve().status == LpStatus::kOptimal;
  }

  /// True if a region point lies on the search box (the region is unbounded there).
  bool onBox(const Eigen::Vector2d& point, double tol) const {
    const Eigen::Vector2d c = point - origin_.head<2>();
    return (c.array() <= box_lo_.array() + tol).any() || (c.array() >= box_hi_.array() - tol).any();
  }

 private:
  std::unique_ptr<LpSolver> solver_;
  Eigen::Vector3d origin_;
  Eigen::Vector2d box_lo_, box_hi_;
  Eigen::VectorXd objective_;
  int cols_ = 0;
};

struct Node {
  Eigen::Vector2d point;
  Eigen::Vector2d direction;  // the support direction that found it
  bool edge_final = false;    // the edge from this node to the next one is a true edge
};

Eigen::Vector2d outwardNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  return Eigen::Vector2d(e.y(), -e.x()).normalized();
}

// Area of the triangle between an inner edge and the intersection of its two support lines:
// the part of the region that is still uncertain beyond that edge.
double uncertaintyArea(const Node& a, const Node& b, Eigen::Vector2d& outer_vertex) {
  Eigen::Matrix2d D;
  D << a.direction.transpose(), b.direction.transpose();
  const Eigen::Vector2d rhs(a.direction.dot(a.point), b.direction.dot(b.point));
  if (std::abs(D.determinant()) < 1e-14) {
    outer_vertex = 0.5 * (a.point + b.point);
    return 0.0;
  }
  outer_vertex = D.partialPivLu().solve(rhs);
  const Eigen::Vector2d e = b.point - a.point, f = outer_vertex - a.point;
  return 0.5 * std::abs(e.x() * f.y() - e.y() * f.x());
}

}  // namespace

FeasibleRegion computeFeasibleRegion(const StaticStance& stance,
                                     const FeasibleRegionSettings& settings) {
  StaticEquilibriumLp lp(stance, settings.max_extent, settings.lp_backend, settings.lp);
  FeasibleRegion region;
  std::vector<Node> nodes;
  // Three initial directions 120° apart; the offset avoids starting exactly normal to the
  // axis-aligned edges that stances often have.
  const double theta0 = 0.3;
  for (int i = 0; i < 3; ++i) {
    const double th = theta0 + 2.0 * M_PI * i / 3.0;
    Node node;
    node.direction = Eigen::Vector2d(std::cos(th), std::sin(th));
    const LpStatus st = lp.support(node.direction, node.point);
    ++region.lp_count;
    if (st == LpStatus::kInfeasible) {
      region.status = RegionStatus::kEmpty;
      return region;
    }
    if (st != LpStatus::kOptimal) {
      region.status = RegionStatus::kLpFailure;
      return region;
    }
    nodes.push_back(node);
  }
  region.status = RegionStatus::kOk;
  // Sweeping the edges in angular order gives each LP a direction next to the previous one, so
  // the warm-started engine starts from a neighbouring vertex: about 2 pivots per LP instead of
  // 15 on a humanoid's torque-limited region (30 joint-torque rows).
  const bool sweep =
      settings.edge_order == EdgeOrder::kAngularSweep ||
      (settings.edge_order == EdgeOrder::kAutomatic && settings.area_tolerance <= 0.0);
  std::size_t cursor = 0;
  while (true) {
    double total_area = 0.0, best_area = -1.0;
    std::size_t best = nodes.size();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Node& a = nodes[i];
      const Node& b = nodes[(i + 1) % nodes.size()];
      if (a.edge_final) continue;
      if ((b.point - a.point).norm() <= settings.tolerance) {
        // One point supports every direction between a and b: nothing lies beyond.
        a.edge_final = true;
        continue;
      }
      if (std::abs(a.direction.dot(b.point - a.point)) <= settings.tolerance ||
          std::abs(b.direction.dot(a.point - b.point)) <= settings.tolerance) {
        // The edge lies on a support line already found (a tie: the LP for that direction
        // answered with a point of a whole supporting edge): it is a true edge, no LP needed.
        a.edge_final = true;
        continue;
      }
      Eigen::Vector2d outer;
      const double area = uncertaintyArea(a, b, outer);
      total_area += area;
      if (area > best_area) {
        best_area = area;
        best = i;
      }
    }
    if (sweep && best != nodes.size()) {
      // The first open edge from the cursor on.
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const std::size_t i = (cursor + k) % nodes.size();
        if (!nodes[i].edge_final) {
          best = i;
          break;
        }
      }
      cursor = best;
    }
    if (best == nodes.size()) break;
    if (settings.area_tolerance > 0.0 && total_area <= settings.area_tolerance) break;
    if (region.lp_count >= settings.max_lps) {
      region.status = RegionStatus::kLpLimit;
      break;
    }
    Node& a = nodes[best];
    const Node& b = nodes[(best + 1) % nodes.size()];
    Node z;
    z.direction = outwardNormal(a.point, b.point);
    const LpStatus st = lp.support(z.direction, z.point);
    ++region.lp_count;
    if (st != LpStatus::kOptimal) {
      region.status = RegionStatus::kLpFailure;
      break;
    }
    if (z.direction.dot(z.point - a.point) <= settings.tolerance) {
      a.edge_final = true;
    } else {
      nodes.insert(nodes.begin() + static_cast<std::ptrdiff_t>(best) + 1, z);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    region.vertices.push_back(nodes[i].point);
    Eigen::Vector2d outer;
    const Node& a = nodes[i];
    const Node& b = nodes[(i + 1) % nodes.size()];
    if (a.edge_final || uncertaintyArea(a, b, outer) == 0.0) {
      region.outer.push_back(a.point);
    } else {
      region.outer.push_back(a.point);
      region.outer.push_back(outer);
    }
  }
  region.vertices = removeCollinear(region.vertices, settings.tolerance);
  region.outer = removeCollinear(region.outer, settings.tolerance);
  if (region.status == RegionStatus::kOk) {
    for (const auto& v : region.vertices)
      if (lp.onBox(v, 1e-6)) region.status = RegionStatus::kUnbounded;
  }
  if (region.status == RegionStatus::kOk && std::abs(region.area()) < 1e-10)
    region.status = RegionStatus::kDegenerate;
  return region;
}

bool isStaticallyFeasible(const StaticStance& stance,
                          const Eigen::Vector2d& com_xy,
                          const LpSettings& settings,
                          LpBackend backend) {
  MCID_THROW_UNLESS(com_xy.allFinite(), InputError, "isStaticallyFeasible: CoM must be finite");
  StaticEquilibriumLp lp(stance, FeasibleRegionSettings{}.max_extent, backend, settings);
  return lp.feasibleAt(com_xy);
}

}  // namespace mcid
