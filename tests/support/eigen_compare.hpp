#pragma once
// gtest assertions for Eigen objects with an explicit absolute or relative tolerance.

#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace mcid::test {

/// max |a - b| <= tol
template <class A, class B>
::testing::AssertionResult nearAbs(const Eigen::MatrixBase<A>& a,
                                   const Eigen::MatrixBase<B>& b,
                                   double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size mismatch: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  Eigen::Index r = 0, c = 0;
  (a - b).cwiseAbs().maxCoeff(&r, &c);
  return ::testing::AssertionFailure() << "max abs error " << err << " > " << tol << " at (" << r
                                       << "," << c << "): " << a(r, c) << " vs " << b(r, c);
}

/// max |a - b| <= tol * max(1, max |b|)
template <class A, class B>
::testing::AssertionResult nearRel(const Eigen::MatrixBase<A>& a,
                                   const Eigen::MatrixBase<B>& b,
                                   double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  const double scale = std::max(1.0, b.size() > 0 ? b.cwiseAbs().maxCoeff() : 0.0);
  return nearAbs(a, b, tol * scale);
}

}  // namespace mcid::test
