#include "tree_mass_inverse.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid::detail {

TreeMassInverse::TreeMassInverse(const std::vector<int>& parent, int first_column)
    : n_(static_cast<int>(parent.size())), first_(first_column) {
  // first_ == n_: no columns (a robot without joints).
  MCID_THROW_UNLESS(first_ >= 0 && first_ <= n_, InputError, "TreeMassInverse: first column ",
                    first_, " out of range for ", n_, " dofs");
  for (int k = 0; k < n_; ++k) {
    MCID_THROW_UNLESS(parent[k] < k, InputError, "TreeMassInverse: dof ", k, " has parent ",
                      parent[k]);
    start_.push_back(static_cast<int>(ancestors_.size()));
    for (int i = parent[k]; i != -1; i = parent[i]) ancestors_.push_back(i);
  }
  start_.push_back(static_cast<int>(ancestors_.size()));
  // Subtrees are index ranges in depth-first order; row i of L⁻ᵀ E is non-zero only there.
  subtree_end_.assign(static_cast<std::size_t>(n_), 0);
  for (int k = n_ - 1; k >= 0; --k) {
    subtree_end_[k] = std::max(subtree_end_[k], k + 1);
    if (parent[k] >= 0)
      subtree_end_[parent[k]] = std::max(subtree_end_[parent[k]], subtree_end_[k]);
  }
  for (int k = 0; k < n_; ++k)
    for (int d = k + 1; d < subtree_end_[k]; ++d) {
      bool descends = false;
      for (int i = parent[d]; i != -1 && !descends; i = parent[i]) descends = i == k;
      MCID_THROW_UNLESS(descends, InputError, "TreeMassInverse: dofs are not in depth-first order");
    }
  L_.setZero(n_, n_);
  X_.setZero(n_, n_ - first_);
}

void TreeMassInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  // LTL factorisation, leaves first (RBDA table 6.3), on the tree's pattern only.
  for (int k = 0; k < n_; ++k) {
    L_(k, k) = M(k, k);
    for (int a = start_[k]; a < start_[k + 1]; ++a) L_(k, ancestors_[a]) = M(k, ancestors_[a]);
  }
  for (int k = n_ - 1; k >= 0; --k) {
    L_(k, k) = std::sqrt(L_(k, k));
    for (int a = start_[k]; a < start_[k + 1]; ++a) L_(k, ancestors_[a]) /= L_(k, k);
    for (int a = start_[k]; a < start_[k + 1]; ++a) {
      const int i = ancestors_[a];
      L_(i, i) -= L_(k, i) * L_(k, i);
      for (int b = a + 1; b < start_[k + 1]; ++b)
        L_(i, ancestors_[b]) -= L_(k, i) * L_(k, ancestors_[b]);
    }
  }
  // Lᵀ Y = E (E = the requested identity columns), from the leaves up, then L X = Y from the
  // root down, each step on whole rows (plain loops: Eigen's per-expression overhead dominates
  // at 30 columns).
  const int m = n_ - first_;
  double* X = X_.data();
  X_.setZero();
  for (int c = first_; c < n_; ++c) X[c * m + (c - first_)] = 1.0;
  for (int i = n_ - 1; i >= 0; --i) {
    double* xi = X + i * m;
    const int c0 = std::max(i, first_) - first_, c1 = subtree_end_[i] - first_;
    const double inv = 1.0 / L_(i, i);
    for (int c = c0; c < c1; ++c) xi[c] *= inv;
    for (int a = start_[i]; a < start_[i + 1]; ++a) {
      const int j = ancestors_[a];
      const double l = L_(i, j);
      double* xj = X + j * m;
      for (int c = c0; c < c1; ++c) xj[c] -= l * xi[c];
    }
  }
  for (int i = 0; i < n_; ++i) {
    double* xi = X + i * m;
    for (int a = start_[i]; a < start_[i + 1]; ++a) {
      const int j = ancestors_[a];
      const double l = L_(i, j);
      const double* xj = X + j * m;
      for (int c = 0; c < m; ++c) xi[c] -= l * xj[c];
    }
    const double inv = 1.0 / L_(i, i);
    for (int c = 0; c < m; ++c) xi[c] *= inv;
  }
}

}  // namespace mcid::detail
