// Section 5.1's contact detection per contact: each contact registers its F/T sensor's contact
// when the measured normal force exceeds its own touchdown_force_threshold, so hands can detect
// at a lower force than feet (transitions.hand_contact_force_threshold, issue 10.5: a palm that
// lands at σ = 0 rests on its plate with 10-30 N and never reaches the feet's 50 N).
#include "two_soles_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/control/controller_params.hpp"
#include "mcid/control/robot_measurements.hpp"

namespace mcid::test {
namespace {

class TouchdownThresholdTest : public TwoSolesFixture {
 protected:
  TouchdownThresholdTest() : TwoSolesFixture(7, 1.0) {}

  /// The two soles, each sensed in its own frame, detecting at `left` and `right` N.
  ContactSet solesDetectingAt(double left, double right) const {
    ContactDescription l{"left_sole", model_.frameIndex("left_sole_link"), solePolygon(), 0.7,
                         0,           model_.frameIndex("left_sole_link")};
    ContactDescription r{"right_sole",
                         model_.frameIndex("right_sole_link"),
                         solePolygon(),
                         0.7,
                         1,
                         model_.frameIndex("right_sole_link")};
    l.touchdown_force_threshold = left;
    r.touchdown_force_threshold = right;
    ContactSet set(model_, {l, r});
    set.setFrameSlots(0);
    set.updateKinematics(model_, *data_);
    return set;
  }

  /// Both sensors read `normal` N along their sole's normal (the sensor frame is the sole's).
  RobotMeasurements pressedWith(double normal) const {
    RobotMeasurements m(model_.jointCount(), 2);
    for (auto& w : m.wrenches) w.force = Eigen::Vector3d(0.0, 0.0, normal);
    return m;
  }
};

TEST_F(TouchdownThresholdTest, EachContactDetectsAtItsOwnThreshold) {
  ContactSet set = solesDetectingAt(10.0, 50.0);
  set.updateMeasuredWrenches(model_, *data_, pressedWith(30.0));
  EXPECT_NEAR(set.state(0).measured_normal_force, 30.0, 1e-9);
  EXPECT_NEAR(set.state(1).measured_normal_force, 30.0, 1e-9);
  EXPECT_TRUE(set.state(0).force_sensor_in_contact);
  EXPECT_FALSE(set.state(1).force_sensor_in_contact);
  set.updateMeasuredWrenches(model_, *data_, pressedWith(60.0));
  EXPECT_TRUE(set.state(1).force_sensor_in_contact);
  set.updateMeasuredWrenches(model_, *data_, pressedWith(5.0));
  EXPECT_FALSE(set.state(0).force_sensor_in_contact);
  EXPECT_FALSE(set.state(1).force_sensor_in_contact);
}

TEST_F(TouchdownThresholdTest, TheDefaultIsTheFeetsFiftyNewtons) {
  EXPECT_EQ(ContactDescription{}.touchdown_force_threshold, 50.0);
  EXPECT_EQ(ContactTransitionParams{}.contact_force_threshold, 50.0);
  EXPECT_EQ(ContactTransitionParams{}.hand_contact_force_threshold, 50.0);
}

}  // namespace
}  // namespace mcid::test
