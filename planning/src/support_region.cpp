#include "mcid/planning/support_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mcid {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

bool SupportRegion::add(const Eigen::Vector2d& point) {
  if (size_ >= kCapacity) return false;
  points_[static_cast<std::size_t>(size_++)] = point;
  return true;
}

void SupportRegion::makeHull() {
  if (size_ < 3) return;
  const auto first = points_.begin(), last = points_.begin() + size_;
  std::sort(first, last, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain into a scratch array (a non-left turn pops: collinear points go).
  std::array<Eigen::Vector2d, 2 * kCapacity> hull;
  int k = 0;
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d& p = points_[static_cast<std::size_t>(i)];
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[static_cast<std::size_t>(k++)] = p;
  }
  for (int i = size_ - 2, lower = k + 1; i >= 0; --i) {
    const Eigen::Vector2d& p = points_[static_cast<std::size_t>(i)];
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[static_cast<std::size_t>(k++)] = p;
  }
  size_ = std::max(0, k - 1);
  std::copy(hull.begin(), hull.begin() + size_, points_.begin());
}

double SupportRegion::signedDistance(const Eigen::Vector2d& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  double boundary = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d& a = vertex(i);
    const Eigen::Vector2d& b = vertex((i + 1) % size_);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    boundary = std::min(boundary, (a + s * ab - p).norm());
    if (cross(ab, p - a) < 0.0) inside = false;
  }
  return inside ? -boundary : boundary;
}

double SupportRegion::reach(const Eigen::Vector2d& from,
                            const Eigen::Vector2d& step,
                            double margin) const {
  if (empty()) return 1.0;
  double s = 1.0;
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d& a = vertex(i);
    const Eigen::Vector2d ab = vertex((i + 1) % size_) - a;
    const double length = ab.norm();
    if (length <= 0.0) continue;
    const Eigen::Vector2d inward(-ab.y() / length, ab.x() / length);
    const double outward_rate = -inward.dot(step);  // how fast the step leaves this edge
    if (outward_rate <= 0.0) continue;
    const double room = inward.dot(from - a) - margin;  // < 0: `from` is beyond it already
    s = std::min(s, std::max(0.0, room / outward_rate));
  }
  return s;
}

}  // namespace mcid
