// Plan and stance loaders: shipped files load; bad files name the file and the key path.
#include "cli_runner.hpp"
#include "eigen_compare.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/config/stance_loader.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

const char* const kSole = "[[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]";

template <class Load>
std::string errorOf(Load load, const std::string& name, const std::string& yaml) {
  const std::string path = writeTempFile(name, yaml);
  try {
    load(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string stanceError(const std::string& yaml) {
  return errorOf(config::loadStance, "stance.yaml", yaml);
}
std::string planError(const std::string& yaml) {
  return errorOf(config::loadContactPlan, "plan.yaml", yaml);
}

std::string stance(const std::string& contacts) { return "mass: 90\ncontacts:\n" + contacts; }
std::string plan(const std::string& phases) {
  return std::string("name: p\ncom_height: 0.9\ncontacts:\n  - {name: l, vertices: ") + kSole +
         "}\n  - {name: r, vertices: " + kSole + "}\nphases:\n" + phases;
}

}  // namespace

TEST(StanceLoader, ShippedStancesLoad) {
  for (const std::string name :
       {"two_feet", "staggered_feet", "four_contacts", "four_contacts_capped"}) {
    const StaticStance s = config::loadStance(sourceRoot() + "/config/stances/" + name + ".yaml");
    EXPECT_NEAR(s.mass, 93.991, 1e-12) << name;
    EXPECT_GE(s.contacts.size(), 2u);
  }
  const StaticStance s =
      config::loadStance(sourceRoot() + "/config/stances/four_contacts_capped.yaml");
  ASSERT_EQ(s.max_normal_force.size(), 4u);
  EXPECT_EQ(s.max_normal_force[0], kLpInfinity);
  EXPECT_NEAR(s.max_normal_force[2], 138.3, 1e-12);
  // rpy (0, −45°, 0) puts the palm normal along (−sin45°, 0, cos45°).
  EXPECT_TRUE(nearAbs(s.contacts[2].R_WS.col(2),
                      Eigen::Vector3d(-std::sqrt(0.5), 0, std::sqrt(0.5)), 1e-12));
}

TEST(StanceLoader, BadStancesNameTheCulprit) {
  EXPECT_NE(stanceError("mass: 90\ncontacts: []\n")
                .find("stance.yaml: contacts: a stance needs at least one contact"),
            std::string::npos)
      << stanceError("mass: 90\ncontacts: []\n");
  std::string e = stanceError(
      stance(std::string("  - {name: a, position: [0, 0, 0], friction: -0.2, vertices: ") + kSole +
             "}\n"));
  EXPECT_NE(e.find("contacts[0].friction: friction coefficient must be >= 0"), std::string::npos)
      << e;
  e = stanceError(
      stance("  - {name: a, position: [0, 0, 0], vertices: [[0, 0], [1, 0], [2, 0]]}\n"));
  EXPECT_NE(e.find("contacts[0] (a): polygon must be counter-clockwise with non-zero area"),
            std::string::npos)
      << e;
  e = stanceError(
      stance(std::string("  - {name: a, position: [0, 0], vertices: ") + kSole + "}\n"));
  EXPECT_NE(e.find("contacts[0].position: expected 3 numbers, got 2"), std::string::npos) << e;
  e = stanceError(
      stance(std::string("  - {name: a, position: [0, 0, .nan], vertices: ") + kSole + "}\n"));
  EXPECT_NE(e.find("contacts[0].position[2]: expected a finite number"), std::string::npos) << e;
  e = stanceError(
      stance(std::string("  - {name: a, position: [0, 0, 0], normal: [0, 0, 1], vertices: ") +
             kSole + "}\n"));
  EXPECT_NE(e.find("contacts[0].normal: unknown key"), std::string::npos) << e;
  e = stanceError(stance(std::string("  - {name: a, position: [0, 0, 0], vertices: ") + kSole +
                         "}\n  - {name: a, position: [1, 0, 0], vertices: " + kSole + "}\n"));
  EXPECT_NE(e.find("contacts[1].name: duplicate contact name 'a'"), std::string::npos) << e;
  e = stanceError("mass: -1\ncontacts: []\n");
  EXPECT_NE(e.find("mass: mass must be > 0"), std::string::npos) << e;
  e = stanceError("mass: 90\ncontacts: [unclosed\n");
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(PlanLoader, ShippedPlansLoad) {
  const ContactPlan walk =
      config::loadContactPlan(sourceRoot() + "/config/plans/bipedal_walk.yaml");
  EXPECT_EQ(walk.name, "bipedal_walk");
  EXPECT_EQ(walk.contacts.size(), 2u);
  EXPECT_EQ(walk.phases.size(), 25u);
  EXPECT_NEAR(walk.contacts[0].swing.toe_lift_angle, 0.1, 1e-12);
  EXPECT_NEAR(walk.phases[3].com_height, 0.88, 1e-12);  // carried over from the plan default
  const ContactPlan multi =
      config::loadContactPlan(sourceRoot() + "/config/plans/multi_contact.yaml");
  EXPECT_EQ(multi.contacts.size(), 4u);
  EXPECT_EQ(multi.phases.size(), 28u);
}

TEST(PlanLoader, BadPlansNameTheCulprit) {
  std::string e =
      planError(plan("  - duration: 1\n    contacts:\n      - {name: x, position: [0, 0, 0], "
                     "ratio: [1, 1, 1]}\n"));
  EXPECT_NE(e.find("plan.yaml: phases[0].contacts[0].name: unknown contact 'x' (contacts: l, r)"),
            std::string::npos)
      << e;
  e =
      planError(plan("  - duration: 1\n    contacts:\n      - {name: l, position: [0, 0, 0], "
                     "ratio: [0.5, 0.5, 0.5]}\n"));
  EXPECT_NE(
      e.find(
          "plan.yaml: plan 'p': phases[0]: ratios must sum to 1 on each axis, got (0.5, 0.5, 0.5)"),
      std::string::npos)
      << e;
  e =
      planError(plan("  - duration: -1\n    contacts:\n      - {name: l, position: [0, 0, 0], "
                     "ratio: [1, 1, 1]}\n"));
  EXPECT_NE(e.find("phases[0].duration: duration must be > 0"), std::string::npos) << e;
  e =
      planError(plan("  - duration: 1\n    contacts:\n      - {name: l, position: [0, 0, 0], "
                     "ratio: [1, 1, 1], cop: [0, 0]}\n"));
  EXPECT_NE(e.find("phases[0].contacts[0].cop: unknown key"), std::string::npos) << e;
  e = planError(plan(
      "  - duration: 1\n    contacts:\n      - {name: l, position: [0, 0, 0], ratio: [1, 1, 1]}\n"
      "      - {name: l, position: [0, 0, 0], ratio: [0, 0, 0]}\n"));
  EXPECT_NE(e.find("phases[0].contacts[1].name: contact listed twice"), std::string::npos) << e;
  e = planError(plan("  - duration: 1\n    contacts:\n      - {name: l, position: [0, 0, 0]}\n"));
  EXPECT_NE(e.find("phases[0].contacts[0].ratio: missing required key"), std::string::npos) << e;
  e = planError("name: p\ncom_height: 0.9\ncontacts: []\nphases: []\n");
  EXPECT_NE(e.find("contacts: expected a list of contacts"), std::string::npos) << e;
}

}  // namespace mcid::test
