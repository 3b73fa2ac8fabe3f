#pragma once
// The support region of a contact phase in the world's horizontal plane: the convex hull of the
// horizontal contacts' polygons (the stance sole in single support, the hull of both soles in
// double support). The centroidal re-plan (centroidal_replanner.hpp) keeps the ZMP it asks for
// inside it: a reference ZMP outside the support is not one any contact wrench realises.
// Fixed capacity, so that building and querying it every tick allocates nothing.

#include <array>

#include <Eigen/Core>

namespace mcid {

class SupportRegion {
 public:
  static constexpr int kCapacity = 32;  ///< points before the hull (e.g. 8 contacts × 4)

  void clear() { size_ = 0; }
  /// Adds a point (world xy). Returns false, leaving the region unchanged, when full.
  bool add(const Eigen::Vector2d& point);
  /// Replaces the points by their convex hull, counter-clockwise (collinear points dropped).
  void makeHull();

  int size() const { return size_; }
  /// Fewer than three hull vertices: no region (nothing bounds a ZMP).
  bool empty() const { return size_ < 3; }
  const Eigen::Vector2d& vertex(int i) const { return points_[static_cast<std::size_t>(i)]; }

  /// Signed distance from `p` to the hull's boundary, negative inside (+inf if empty).
  double signedDistance(const Eigen::Vector2d& p) const;
  /// The largest s in [0, 1] for which `from + s step` lies inside the hull shrunk by `margin`;
  /// an edge `from` already violates stops the step only where it moves further out (s = 0 then),
  /// so a zero step is never cut and `from` itself never has to move. 1 if empty.
  double reach(const Eigen::Vector2d& from, const Eigen::Vector2d& step, double margin) const;

 private:
  std::array<Eigen::Vector2d, kCapacity> points_;
  int size_ = 0;
};

}  // namespace mcid
