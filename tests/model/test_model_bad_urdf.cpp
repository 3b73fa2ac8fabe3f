// Bad URDFs through the API: a ModelError whose single line starts with the file name and names
// the element. (The same cases run through the CLI in test_model_cli.cpp.)
#include "bad_urdf_cases.hpp"
#include "cli_runner.hpp"
#include "model_test_utils.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

TEST(BadUrdf, EveryCaseGivesOneLineNamingFileAndElement) {
  for (const BadUrdfCase& c : badUrdfCases()) {
    const std::string path = writeTempFile(c.name + ".urdf", c.xml);
    try {
      buildModelFromUrdf(path);
      ADD_FAILURE() << c.name << ": no exception";
    } catch (const ModelError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << c.name << ": " << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": " << message;
    }
  }
}

TEST(BadUrdf, MissingFileAndDirectory) {
  try {
    buildModelFromUrdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/robot.urdf: cannot read the file (No such file or directory)");
  }
  EXPECT_THROW(buildModelFromUrdf(MCID_TEST_DATA_DIR), ModelError);
}

TEST(BadUrdf, FixedFramesMayBeMasslessButNotHalfDefined) {
  // A fixed link with an all-zero <inertial> is a pure frame: accepted.
  const std::string frame_link =
      "<robot name=\"r\"><link name=\"a\">" + inertialXml("1", kGoodInertia) +
      "</link><link name=\"f\">" +
      inertialXml("0", "ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"") +
      "</link><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child "
      "link=\"f\"/></joint></robot>";
  const Model m = buildModelFromUrdfString(frame_link, "frame.urdf");
  EXPECT_TRUE(m.hasFrame("f"));
  EXPECT_DOUBLE_EQ(m.totalMass(), 1.0);
  // The root needs mass too.
  const std::string massless_root = "<robot name=\"r\"><link name=\"a\"/></robot>";
  EXPECT_THROW(buildModelFromUrdfString(massless_root, "root.urdf"), ModelError);
}

}  // namespace
}  // namespace mcid::test
