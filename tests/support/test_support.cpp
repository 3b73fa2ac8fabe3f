// The test support itself must be trustworthy: the allocation counter sees allocations.
#include <memory>
#include <vector>

#include "alloc_counter.hpp"
#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace mcid::test {

namespace {
// Keeps the compiler from eliding a new/delete pair (allowed since C++14).
void* volatile g_escape = nullptr;
}  // namespace

TEST(AllocationCounter, SeesNewMallocAndEigen) {
  AllocationCounter count;
  auto p = std::make_unique<int>(3);
  g_escape = p.get();
  std::vector<double> v(100);
  Eigen::VectorXd x(50);
  void* raw = std::malloc(16);
  g_escape = raw;
  std::free(raw);
  EXPECT_GE(count.allocations(), 4u);
  EXPECT_EQ(*p + static_cast<int>(v.size() + x.size()), 153);
}

TEST(AllocationCounter, ZeroForFixedSizeWork) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  Eigen::VectorXd buffer = Eigen::VectorXd::Ones(64);
  AllocationCounter count;
  for (int i = 0; i < 100; ++i) {
    a = a * 1.01;
    buffer.noalias() = 2.0 * buffer;
  }
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_GT(a(0, 0), 1.0);
}

TEST(AllocationCounter, NestedGuardsCountIndependently) {
  AllocationCounter outer;
  {
    auto p = std::make_unique<double>(1.0);
    g_escape = p.get();
  }
  AllocationCounter inner;
  EXPECT_EQ(inner.allocations(), 0u);
  EXPECT_EQ(outer.allocations(), 1u);
}

}  // namespace mcid::test
