#include "mcid/planning/com_trajectory_problem.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace mcid {

namespace {

// Uniform cubic B-spline basis on a segment at local parameter u ∈ [0, 1] and its derivatives
// with respect to u.
struct Basis {
  Eigen::Vector4d b, d1, d2;
};
Basis cubicBasis(double u) {
  const double v = 1.0 - u, u2 = u * u, u3 = u2 * u;
  Basis out;
  out.b << v * v * v / 6.0, (3 * u3 - 6 * u2 + 4) / 6.0, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6.0,
      u3 / 6.0;
  out.d1 << -v * v / 2.0, (3 * u2 - 4 * u) / 2.0, (-3 * u2 + 2 * u + 1) / 2.0, u2 / 2.0;
  out.d2 << v, 3 * u - 2, 1 - 3 * u, u;
  return out;
}

// Half-planes n·p ≤ d of a counter-clockwise convex polygon.
std::vector<std::pair<Eigen::Vector2d, double>> halfPlanes(const Polygon2d& polygon) {
  std::vector<std::pair<Eigen::Vector2d, double>> out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    const Eigen::Vector2d e = b - a;
    if (e.norm() < 1e-12) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward (CCW)
    out.emplace_back(n, n.dot(a));
  }
  return out;
}

}  // namespace

ComTrajectoryProblem::ComTrajectoryProblem(const ContactPlan& plan,
                                           const ComTrajectorySettings& settings)
    : plan_(plan), settings_(settings) {
  validatePlan(plan_);
  const ComTrajectorySettings& s = settings_;
  MCID_THROW_UNLESS(s.sample_period > 0.0 && s.knot_spacing >= s.sample_period, InputError,
                    "CoM trajectory: expected 0 < sample_period <= knot_spacing, got ",
                    s.sample_period, " and ", s.knot_spacing);
  MCID_THROW_UNLESS(s.smoothing_weight >= 0.0 && s.max_evaluations > 0 && s.lbfgs_memory > 0,
                    InputError,
                    "CoM trajectory: smoothing_weight >= 0, max_evaluations > 0 and "
                    "lbfgs_memory > 0 expected");
  MCID_THROW_UNLESS(s.height_weight > 0.0 && s.constraint_period >= s.sample_period &&
                        s.zmp_margin >= 0.0 && s.min_pendulum_height > 0.0 &&
                        s.constraint_tolerance > 0.0 && s.max_constraint_rounds >= 0,
                    InputError,
                    "CoM trajectory: expected height_weight > 0, constraint_period >= "
                    "sample_period, zmp_margin >= 0, min_pendulum_height > 0, "
                    "constraint_tolerance > 0 and max_constraint_rounds >= 0");
  MCID_THROW_UNLESS(s.com_regions.empty() || s.com_regions.size() == plan_.phases.size(),
                    InputError, "CoM trajectory: com_regions: expected one region per phase (",
                    plan_.phases.size(), "), got ", s.com_regions.size());
  const double T = plan_.duration();
  segments_ = std::max(3, static_cast<int>(std::ceil(T / s.knot_spacing - 1e-9)));
  MCID_THROW_UNLESS(segments_ >= 6, InputError, "CoM trajectory: plan of ", T,
                    " s is too short for knots every ", s.knot_spacing, " s");
  knot_ = T / segments_;
  count_ = segments_ + 3;
  free_ = count_ - 6;
  axes_ = s.optimise_height ? 3 : 2;
  gravity_ = plan_.gravity;
  const int n_samples = static_cast<int>(std::lround(T / s.sample_period)) + 1;
  dt_ = T / (n_samples - 1);
  samples_.resize(static_cast<std::size_t>(n_samples));
  for (int i = 0; i < n_samples; ++i) {
    const double t = i * dt_;
    Sample& smp = samples_[static_cast<std::size_t>(i)];
    smp.segment = std::min(segments_ - 1, static_cast<int>(t / knot_));
    const Basis basis = cubicBasis(t / knot_ - smp.segment);
    smp.b = basis.b;
    smp.d2 = basis.d2 / (knot_ * knot_);
    const Profile z = comHeightAt(plan_, t);
    const ZmpSample zmp = desiredZmpAt(plan_, t);
    smp.zmp_desired = zmp.zmp;
    smp.virtual_height = zmp.virtual_height;
    smp.z_plan = z.value;
    smp.z_plan_acc = z.second;
  }
  // Fixed ends: at rest above the desired ZMP, at the plan's height.
  fixed_ = Eigen::VectorXd::Zero(axes_ * count_);
  for (int a = 0; a < axes_; ++a) {
    const double start = a < 2 ? samples_.front().zmp_desired[a] : samples_.front().z_plan;
    const double end = a < 2 ? samples_.back().zmp_desired[a] : samples_.back().z_plan;
    fixed_.segment(a * count_, 3).setConstant(start);
    fixed_.segment(a * count_ + count_ - 3, 3).setConstant(end);
  }

  // Constraints at every `constraint_period`, strictly inside a phase (at a boundary the
  // support region switches while the ZMP passes continuously).
  const int stride = std::max(1, static_cast<int>(std::lround(s.constraint_period / dt_)));
  std::vector<std::vector<std::pair<Eigen::Vector2d, double>>> support(plan_.phases.size()),
      region(plan_.phases.size());
  for (std::size_t k = 0; k < plan_.phases.size(); ++k) {
    std::vector<Eigen::Vector2d> corners;
    StaticStance stance;
    stance.gravity = plan_.gravity;
    for (int j = 0; j < static_cast<int>(plan_.phases[k].contacts.size()); ++j) {
      const ContactSurface c = plan_.surface(static_cast<int>(k), j);
      for (std::size_t v = 0; v < c.vertices.size(); ++v)
        corners.push_back(c.vertexInWorld(v).head<2>());
      stance.contacts.push_back(c);
    }
    support[k] = halfPlanes(convexHull(corners));
    if (s.com_region_margin >= 0.0) {
      Polygon2d r;
      if (!s.com_regions.empty()) {
        r = s.com_regions[k];
      } else {
        const FeasibleRegion fr = computeFeasibleRegion(stance);
        MCID_THROW_UNLESS(fr.status == RegionStatus::kOk, InputError, "CoM trajectory: phases[", k,
                          "]: no CoM feasible region (", toString(fr.status), ")");
        r = fr.vertices;
      }
      // Every edge moved inwards by the margin; an edge that a large margin would turn inside
      // out just stays redundant (shrinking the polygon's vertices instead would not be safe).
      region[k] = halfPlanes(r);
      MCID_THROW_UNLESS(region[k].size() >= 3, InputError, "CoM trajectory: phases[", k,
                        "]: the CoM region is degenerate");
      for (auto& [n, d] : region[k]) d -= s.com_region_margin;
    }
  }
  for (int i = stride; i + 1 < n_samples; i += stride) {
    const double t = i * dt_;
    const int k = plan_.phaseAt(t);
    const double start = plan_.phaseStart(k), end = start + plan_.phases[k].duration;
    if (t - start < 0.5 * dt_ || end - t < 0.5 * dt_) continue;
    for (const auto& [n, d] : support[k])
      constraints_.push_back({Kind::kZmp, i, n, d - s.zmp_margin, 0});
    for (const auto& [n, d] : region[k]) constraints_.push_back({Kind::kCom, i, n, d, 0});
    if (s.optimise_height)
      for (int a = 0; a < 2; ++a)
        constraints_.push_back({Kind::kPendulum, i, Eigen::Vector2d::Zero(), 0.0, a});
  }
}

Eigen::VectorXd ComTrajectoryProblem::initialGuess() const {
  Eigen::VectorXd x(variableCount());
  const double T = plan_.duration();
  for (int a = 0; a < axes_; ++a)
    for (int j = 3; j < count_ - 3; ++j) {
      const double t = std::clamp((j - 1) * knot_, 0.0, T);
      x[a * free_ + j - 3] = a < 2 ? desiredZmpAt(plan_, t).zmp[a] : comHeightAt(plan_, t).value;
    }
  return x;
}

void ComTrajectoryProblem::fullControl(const Eigen::VectorXd& x, Eigen::VectorXd& control) const {
  control = fixed_;
  for (int a = 0; a < axes_; ++a)
    control.segment(a * count_ + 3, free_) = x.segment(a * free_, free_);
}

ComTrajectoryProblem::Point ComTrajectoryProblem::evaluate(const Eigen::VectorXd& control,
                                                           const Sample& s) const {
  Point p;
  for (int a = 0; a < axes_; ++a) {
    const Eigen::Vector4d P = control.segment<4>(a * count_ + s.segment);
    p.c[a] = s.b.dot(P);
    p.acc[a] = s.d2.dot(P);
  }
  if (axes_ == 2) {
    p.c.z() = s.z_plan;
    p.acc.z() = s.z_plan_acc;
  }
  for (int a = 0; a < 2; ++a) {
    p.k[a] = (p.c.z() - s.virtual_height[a]) / (gravity_ + p.acc.z());
    p.zmp[a] = p.c[a] - p.k[a] * p.acc[a];
  }
  return p;
}

void ComTrajectoryProblem::addZmpGradient(const Sample& s,
                                          const Point& pt,
                                          const Eigen::Vector2d& w,
                                          Eigen::Ref<Eigen::VectorXd> grad) const {
  for (int a = 0; a < 2; ++a)
    grad.segment<4>(a * count_ + s.segment) += w[a] * (s.b - pt.k[a] * s.d2);
  if (axes_ == 3) {
    // ∂p_a/∂z_j = −c̈_a ∂k_a/∂z_j,  ∂k_a/∂z_j = b_j/(g + z̈) − (z − z_v,a) d2_j/(g + z̈)².
    const double inv = 1.0 / (gravity_ + pt.acc.z());
    for (int a = 0; a < 2; ++a)
      grad.segment<4>(2 * count_ + s.segment) +=
          -w[a] * pt.acc[a] * (s.b * inv - pt.k[a] * inv * s.d2);
  }
}

double ComTrajectoryProblem::cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  Eigen::VectorXd control;
  fullControl(x, control);
  Eigen::VectorXd grad_full;
  if (gradient != nullptr) grad_full = Eigen::VectorXd::Zero(control.size());
  double cost = 0.0;
  for (const Sample& s : samples_) {
    const Point pt = evaluate(control, s);
    const Eigen::Vector2d r = pt.zmp - s.zmp_desired;
    cost += 0.5 * dt_ * r.squaredNorm();
    if (gradient != nullptr) addZmpGradient(s, pt, dt_ * r, grad_full);
    if (axes_ == 3) {
      const double e = pt.c.z() - s.z_plan;
      cost += 0.5 * dt_ * settings_.height_weight * e * e;
      if (gradient != nullptr)
        grad_full.segment<4>(2 * count_ + s.segment) += dt_ * settings_.height_weight * e * s.b;
    }
  }
  // Jerk: constant per segment, (−P0 + 3P1 − 3P2 + P3)/h³; ∫ over the segment = h · jerk².
  const double k3 = 1.0 / (knot_ * knot_ * knot_);
  const Eigen::Vector4d jerk_row(-k3, 3 * k3, -3 * k3, k3);
  const double smoothing = settings_.smoothing_weight * knot_;
  for (int a = 0; a < axes_; ++a)
    for (int s = 0; s < segments_; ++s) {
      const double jerk = jerk_row.dot(control.segment<4>(a * count_ + s));
      cost += 0.5 * smoothing * jerk * jerk;
      if (gradient != nullptr) grad_full.segment<4>(a * count_ + s) += smoothing * jerk * jerk_row;
    }
  if (gradient != nullptr) {
    gradient->resize(variableCount());
    for (int a = 0; a < axes_; ++a)
      gradient->segment(a * free_, free_) = grad_full.segment(a * count_ + 3, free_);
  }
  return cost;
}

void ComTrajectoryProblem::constraints(const Eigen::VectorXd& x,
                                       const std::vector<int>& which,
                                       Eigen::VectorXd& values,
                                       double* jacobian) const {
  Eigen::VectorXd control;
  fullControl(x, control);
  const int m = which.empty() ? constraintCount() : static_cast<int>(which.size());
  values.resize(m);
  const int n = variableCount();
  Eigen::VectorXd row(control.size());
  for (int r = 0; r < m; ++r) {
    const Constraint& c = constraints_[static_cast<std::size_t>(which.empty() ? r : which[r])];
    const Sample& s = samples_[static_cast<std::size_t>(c.sample)];
    const Point pt = evaluate(control, s);
    if (jacobian != nullptr) row.setZero();
    switch (c.kind) {
      case Kind::kZmp:
        values[r] = c.normal.dot(pt.zmp) - c.offset;
        if (jacobian != nullptr) addZmpGradient(s, pt, c.normal, row);
        break;
      case Kind::kCom:
        values[r] = c.normal.dot(pt.c.head<2>()) - c.offset;
        if (jacobian != nullptr)
          for (int a = 0; a < 2; ++a) row.segment<4>(a * count_ + s.segment) += c.normal[a] * s.b;
        break;
      case Kind::kPendulum:  // h_min − (z − z_v,a) ≤ 0
        values[r] = settings_.min_pendulum_height - (pt.c.z() - s.virtual_height[c.axis]);
        if (jacobian != nullptr) row.segment<4>(2 * count_ + s.segment) -= s.b;
        break;
    }
    if (jacobian != nullptr)
      for (int a = 0; a < axes_; ++a)
        Eigen::Map<Eigen::RowVectorXd>(jacobian + static_cast<std::size_t>(r) * n + a * free_,
                                       free_) = row.segment(a * count_ + 3, free_).transpose();
  }
}

Eigen::SparseMatrix<double> ComTrajectoryProblem::gaussNewtonHessian(
    const Eigen::VectorXd& x) const {
  Eigen::VectorXd control;
  fullControl(x, control);
  // Dense 4 × 4 blocks per segment accumulated into a banded matrix over the full control
  // points of each axis, then restricted to the free ones.
  std::vector<Eigen::Matrix4d> blocks(static_cast<std::size_t>(axes_ * segments_),
                                      Eigen::Matrix4d::Zero());
  auto block = [&](int axis, int segment) -> Eigen::Matrix4d& {
    return blocks[static_cast<std::size_t>(axis * segments_ + segment)];
  };
  for (const Sample& s : samples_) {
    const Point pt = evaluate(control, s);
    for (int a = 0; a < 2; ++a) {
      const Eigen::Vector4d row = s.b - pt.k[a] * s.d2;
      block(a, s.segment) += dt_ * row * row.transpose();
    }
    if (axes_ == 3) {
      const double inv = 1.0 / (gravity_ + pt.acc.z());
      Eigen::Matrix4d zz = dt_ * settings_.height_weight * s.b * s.b.transpose();
      for (int a = 0; a < 2; ++a) {
        const Eigen::Vector4d row = -pt.acc[a] * (s.b * inv - pt.k[a] * inv * s.d2);
        zz += dt_ * row * row.transpose();
      }
      block(2, s.segment) += zz;
    }
  }
  const double k3 = 1.0 / (knot_ * knot_ * knot_);
  const Eigen::Vector4d jerk_row(-k3, 3 * k3, -3 * k3, k3);
  const Eigen::Matrix4d jerk = settings_.smoothing_weight * knot_ * jerk_row * jerk_row.transpose();
  std::vector<Eigen::Triplet<double>> triplets;
  for (int a = 0; a < axes_; ++a)
    for (int seg = 0; seg < segments_; ++seg) {
      const Eigen::Matrix4d B = block(a, seg) + jerk;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const int ci = seg + i - 3, cj = seg + j - 3;  // free index within the axis
          if (ci < 0 || cj < 0 || ci >= free_ || cj >= free_) continue;
          triplets.emplace_back(a * free_ + ci, a * free_ + cj, B(i, j));
        }
    }
  Eigen::SparseMatrix<double> H(variableCount(), variableCount());
  H.setFromTriplets(triplets.begin(), triplets.end());
  return H;
}

CentroidalReference ComTrajectoryProblem::reference(const Eigen::VectorXd& x,
                                                    double* max_zmp_error,
                                                    double* rms_zmp_error) const {
  Eigen::VectorXd control;
  fullControl(x, control);
  const int n = static_cast<int>(samples_.size());
  std::vector<CentroidalState> out(static_cast<std::size_t>(n));
  double worst = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const Sample& s = samples_[static_cast<std::size_t>(i)];
    CentroidalState& st = out[static_cast<std::size_t>(i)];
    st.time = i * dt_;
    const Point pt = evaluate(control, s);
    const Basis basis = cubicBasis(st.time / knot_ - s.segment);
    for (int a = 0; a < 3; ++a) {
      if (a == 2 && axes_ == 2) {
        const Profile z = comHeightAt(plan_, st.time);
        st.com_velocity.z() = z.first;
        continue;
      }
      st.com_velocity[a] = basis.d1.dot(control.segment<4>(a * count_ + s.segment)) / knot_;
    }
    st.com = pt.c;
    st.com_acceleration = pt.acc;
    st.zmp = s.zmp_desired;
    st.virtual_height = s.virtual_height;
    for (int a = 0; a < 2; ++a) {
      st.omega[a] = std::sqrt((gravity_ + pt.acc.z()) / (pt.c.z() - s.virtual_height[a]));
      st.dcm[a] = st.com[a] + st.com_velocity[a] / st.omega[a];
    }
    const double err = (pt.zmp - s.zmp_desired).norm();
    worst = std::max(worst, err);
    sum_sq += err * err;
  }
  for (int i = 0; i < n; ++i) {  // ξ̇ by central differences (one-sided at the ends)
    const int lo = std::max(0, i - 1), hi = std::min(n - 1, i + 1);
    out[static_cast<std::size_t>(i)].dcm_velocity =
        (out[static_cast<std::size_t>(hi)].dcm - out[static_cast<std::size_t>(lo)].dcm) /
        ((hi - lo) * dt_);
  }
  if (max_zmp_error != nullptr) *max_zmp_error = worst;
  if (rms_zmp_error != nullptr) *rms_zmp_error = std::sqrt(sum_sq / n);
  return CentroidalReference(dt_, std::move(out));
}

}  // namespace mcid
