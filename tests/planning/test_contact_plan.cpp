// Contact plans: the shipped plans hold the paper's numbers; ratios, CoM height and desired ZMP
// are continuous, sum to one and match their derivatives; bad plans get clear errors.
#include <cmath>
#include <map>

#include "alloc_counter.hpp"
#include "cli_runner.hpp"
#include "eigen_compare.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/planning/contact_plan.hpp"

namespace mcid::test {
namespace {

ContactPlan shippedPlan(const std::string& name) {
  return config::loadContactPlan(sourceRoot() + "/config/plans/" + name + ".yaml");
}

std::string activeNames(const ContactPlan& plan, int k) {
  std::string s;
  for (const auto& pc : plan.phases[k].contacts)
    s += (s.empty() ? "" : " ") + plan.contacts[pc.contact].name;
  return s;
}

std::string validationError(const ContactPlan& plan) {
  try {
    validatePlan(plan);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ContactPlan, BipedalPlanIsThePapers) {
  const ContactPlan plan = shippedPlan("bipedal_walk");
  const int L = plan.contactIndex("left_sole"), R = plan.contactIndex("right_sole");
  ASSERT_GE(L, 0);
  ASSERT_GE(R, 0);
  int single = 0;
  double last_x = 0.0;
  std::vector<double> footholds;
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& ph = plan.phases[k];
    if (ph.contacts.size() == 1) {
      ++single;
      EXPECT_DOUBLE_EQ(ph.duration, 0.7);
      EXPECT_TRUE(nearAbs(ph.contacts[0].ratio, Eigen::Vector3d::Ones(), 0.0));
      // The next phase lands the swing foot 0.25 m ahead of the previous foothold.
      const ContactPhase& next = plan.phases[k + 1];
      const int swing = ph.contacts[0].contact == L ? R : L;
      const double x = next.contacts[next.find(swing)].p_WS.x();
      footholds.push_back(x);
      EXPECT_NEAR(x - last_x, 0.25, 1e-12) << "step " << single;
      last_x = x;
      if (single < 11) {
        EXPECT_DOUBLE_EQ(next.duration, 0.35) << "double support after step " << single;
      }
    }
    for (const auto& pc : ph.contacts) EXPECT_NEAR(std::abs(pc.p_WS.y()), 0.085, 1e-12);
  }
  EXPECT_EQ(single, 11);
  for (int k : {0, static_cast<int>(plan.phases.size()) - 1})
    for (const auto& pc : plan.phases[k].contacts)
      EXPECT_TRUE(nearAbs(pc.ratio, Eigen::Vector3d::Constant(0.5), 0.0));
  EXPECT_NEAR(footholds.back(), 2.75, 1e-12);  // 11 footholds, 0.25 m apart
}

TEST(ContactPlan, MultiContactPlanIsThePapers) {
  const ContactPlan plan = shippedPlan("multi_contact");
  const Eigen::Vector3d plate_normal(-std::sin(M_PI / 4), 0, std::cos(M_PI / 4));
  // Table 3: ratios of the triple supports, keyed by the support.
  const std::map<std::string, std::map<std::string, Eigen::Vector3d>> table3 = {
      {"right_sole left_palm right_palm",
       {{"right_sole", {1, 1, 0.7}}, {"right_palm", {0, 0, 0.15}}, {"left_palm", {0, 0, 0.15}}}},
      {"left_sole right_sole right_palm",
       {{"right_sole", {0.5, 0.5, 0.35}},
        {"left_sole", {0.5, 0.5, 0.35}},
        {"right_palm", {0, 0, 0.3}}}},
      {"left_sole right_sole left_palm",
       {{"right_sole", {0.5, 0.5, 0.35}},
        {"left_sole", {0.5, 0.5, 0.35}},
        {"left_palm", {0, 0, 0.3}}}},
      {"left_sole left_palm right_palm",
       {{"left_sole", {1, 1, 0.7}}, {"right_palm", {0, 0, 0.15}}, {"left_palm", {0, 0, 0.15}}}}};
  std::vector<std::string> movers;
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& ph = plan.phases[k];
    for (const auto& pc : ph.contacts)
      if (plan.contacts[pc.contact].name.find("palm") != std::string::npos) {
        EXPECT_TRUE(nearAbs(pc.R_WS.col(2), plate_normal, 1e-12));
        EXPECT_NEAR(pc.p_WS.x(), 0.45, 1e-12);
        EXPECT_NEAR(pc.p_WS.z(), 1.25, 1e-12);
      }
    if (ph.contacts.size() != 3) continue;
    EXPECT_DOUBLE_EQ(ph.duration, 1.5);
    EXPECT_DOUBLE_EQ(plan.phases[k - 1].duration, 1.0);  // quadruple support before
    const auto it = table3.find(activeNames(plan, k));
    ASSERT_NE(it, table3.end()) << activeNames(plan, k);
    for (const auto& pc : ph.contacts)
      EXPECT_TRUE(nearAbs(pc.ratio, it->second.at(plan.contacts[pc.contact].name), 0.0));
    for (int c = 0; c < 4; ++c)
      if (ph.find(c) < 0) movers.push_back(plan.contacts[c].name);
  }
  const std::vector<std::string> cycle = {"left_sole", "left_palm", "right_palm", "right_sole"};
  ASSERT_EQ(movers.size(), 12u);
  for (std::size_t i = 0; i < movers.size(); ++i) EXPECT_EQ(movers[i], cycle[i % 4]);
  // Initial hand placement: feet (0.5, 0.5, 0.4), hands (0, 0, 0.1); hands at y = ±0.25.
  const ContactPhase& placed = plan.phases[1];
  ASSERT_EQ(placed.contacts.size(), 4u);
  for (const auto& pc : placed.contacts) {
    const bool hand = plan.contacts[pc.contact].name.find("palm") != std::string::npos;
    EXPECT_TRUE(
        nearAbs(pc.ratio, hand ? Eigen::Vector3d(0, 0, 0.1) : Eigen::Vector3d(0.5, 0.5, 0.4), 0.0));
    if (hand) {
      EXPECT_NEAR(std::abs(pc.p_WS.y()), 0.25, 1e-12);
    }
  }
}

// Ratios sum to one on every axis at every time, stay in [0, 1], are continuous across phase
// boundaries and their rates match finite differences; same for the CoM height and the ZMP.
TEST(ContactPlan, SignalsAreSmoothAndNormalised) {
  for (const std::string name : {"bipedal_walk", "multi_contact"}) {
    const ContactPlan plan = shippedPlan(name);
    Eigen::Matrix3Xd sigma(3, plan.contacts.size());
    const double h = 1e-6;
    for (double t = 0.0; t <= plan.duration(); t += 0.001) {
      ratiosAt(plan, t, sigma);
      EXPECT_TRUE(nearAbs(sigma.rowwise().sum(), Eigen::Vector3d::Ones(), 1e-12))
          << name << " t " << t;
      EXPECT_GE(sigma.minCoeff(), -1e-15);
      EXPECT_LE(sigma.maxCoeff(), 1.0 + 1e-15);
      const int k = plan.phaseAt(t);
      const double t0 = plan.phaseStart(k), t1 = t0 + plan.phases[k].duration;
      if (t - h < t0 || t + h >= t1) continue;
      for (int j = 0; j < static_cast<int>(plan.phases[k].contacts.size()); ++j) {
        const RatioSample r = ratioAt(plan, k, j, t);
        const RatioSample a = ratioAt(plan, k, j, t - h), b = ratioAt(plan, k, j, t + h);
        EXPECT_TRUE(nearAbs((b.value - a.value) / (2 * h), r.rate, 1e-6));
        EXPECT_TRUE(nearAbs((b.rate - a.rate) / (2 * h), r.acceleration, 1e-5));
      }
    }
    // Continuity across every phase boundary (C0 of the signals, C1 of the height).
    for (int k = 1; k < static_cast<int>(plan.phases.size()); ++k) {
      const double tb = plan.phaseStart(k);
      Eigen::Matrix3Xd before(3, plan.contacts.size()), after(3, plan.contacts.size());
      ratiosAt(plan, tb - 1e-9, before);
      ratiosAt(plan, tb, after);
      EXPECT_TRUE(nearAbs(before, after, 1e-7)) << name << " boundary " << k;
      EXPECT_TRUE(nearAbs(desiredZmpAt(plan, tb - 1e-9).zmp, desiredZmpAt(plan, tb).zmp, 1e-7));
      EXPECT_NEAR(comHeightAt(plan, tb - 1e-9).value, comHeightAt(plan, tb).value, 1e-7);
      EXPECT_NEAR(comHeightAt(plan, tb - 1e-9).first, comHeightAt(plan, tb).first, 1e-6);
    }
  }
}

TEST(ContactPlan, DesiredZmpFollowsTheRatios) {
  const ContactPlan plan = shippedPlan("bipedal_walk");
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& ph = plan.phases[k];
    const double mid = plan.phaseStart(k) + 0.5 * ph.duration;
    const ZmpSample z = desiredZmpAt(plan, mid);
    EXPECT_TRUE(nearAbs(z.virtual_height, Eigen::Vector2d::Zero(), 0.0));  // flat floor
    if (ph.contacts.size() == 1) {  // single support: on the stance sole's centre
      EXPECT_TRUE(nearAbs(z.zmp, ph.contacts[0].p_WS.head<2>(), 1e-12));
    }
  }
  EXPECT_TRUE(nearAbs(desiredZmpAt(plan, 0.0).zmp, Eigen::Vector2d::Zero(), 1e-12));
  // Multi-contact: the hands pull the ZMP forward, in front of the feet (paper Figure 13).
  const ContactPlan multi = shippedPlan("multi_contact");
  const int k = 3;  // RF-RH-LH triple support
  const ZmpSample z = desiredZmpAt(multi, multi.phaseStart(k) + 0.5);
  EXPECT_NEAR(z.zmp.x(), 0.3 * 0.45, 1e-12);
  EXPECT_NEAR(z.zmp.y(), 0.7 * -0.085, 1e-12);    // hands cancel in y
  EXPECT_NEAR(z.virtual_height.x(), 0.0, 1e-12);  // hands carry no σ_x
}

TEST(ContactPlan, QueriesDoNotAllocate) {
  const ContactPlan plan = shippedPlan("multi_contact");
  Eigen::Matrix3Xd sigma(3, plan.contacts.size());
  double checksum = 0.0;
  AllocationCounter count;
  for (double t = 0.0; t < plan.duration(); t += 0.001) {
    ratiosAt(plan, t, sigma);
    checksum +=
        sigma.sum() + desiredZmpAt(plan, t).zmp.x() + comHeightAt(plan, t).value + plan.phaseAt(t);
  }
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(ContactPlan, InconsistentPlansGetClearErrors) {
  const ContactPlan good = shippedPlan("bipedal_walk");
  ASSERT_EQ(validationError(good), "no error");
  ContactPlan p = good;
  p.phases[0].contacts[0].ratio = {0.6, 0.5, 0.5};
  EXPECT_NE(
      validationError(p).find("phases[0]: ratios must sum to 1 on each axis, got (1.1, 1, 1)"),
      std::string::npos)
      << validationError(p);
  p = good;
  p.phases[1].contacts[1].ratio = {0.1, 0.1, 0.1};  // right sole released in phase 2
  p.phases[1].contacts[0].ratio = {0.9, 0.9, 0.9};
  EXPECT_NE(validationError(p).find("phases[1].contacts[1] (right_sole): the contact is released "
                                    "in phases[2], so its ratio must end at (0, 0, 0)"),
            std::string::npos)
      << validationError(p);
  p = good;
  p.phases[1].contacts[0].p_WS.x() += 0.01;
  EXPECT_NE(validationError(p).find("phases[1].contacts[0] (left_sole): an active contact cannot "
                                    "move"),
            std::string::npos)
      << validationError(p);
  p = good;
  p.phases[2].duration = 0.0;
  EXPECT_NE(validationError(p).find("phases[2]: duration must be > 0"), std::string::npos);
  p = good;
  p.phases[2].contacts[0].contact = 7;
  EXPECT_NE(validationError(p).find("contact index must be in 0..1, got 7"), std::string::npos);
  p = good;
  p.phases[0].contacts.clear();
  EXPECT_NE(validationError(p).find("phases[0]: expected at least one active contact"),
            std::string::npos);
  p = good;
  p.phases[0].contacts[0].ratio.x() = std::nan("");
  EXPECT_NE(validationError(p).find("must be finite"), std::string::npos);
  p = good;
  p.contacts[0].friction = -1.0;
  EXPECT_NE(validationError(p).find("contacts[0] (left_sole): friction coefficient must be finite "
                                    "and >= 0"),
            std::string::npos)
      << validationError(p);
  p = good;
  p.phases.clear();
  EXPECT_NE(validationError(p).find("expected at least one phase"), std::string::npos);
}

}  // namespace mcid::test
