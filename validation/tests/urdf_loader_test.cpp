// URDF import: the model's structure, fixed-joint merging, and the exact
// messages for bad input.

#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "bondc/robot/codegen.h"
#include "bondc/robot/urdf_loader.h"

namespace bondc::robot {
namespace {

TEST(UrdfLoader, LoadsIiwa14) {
  const UrdfLoadResult r = load_urdf("models/robots/iiwa14.urdf");
  ASSERT_TRUE(r) << r.error;
  const RobotModel& m = *r.model;
  EXPECT_EQ(m.name(), "iiwa14");
  EXPECT_EQ(m.base_link(), "iiwa_link_0");
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.joints()[0].name, "iiwa_joint_1");
  EXPECT_EQ(m.joints()[6].link, "iiwa_link_7");
  for (int i = 0; i < 7; ++i) {
    const Joint& j = m.joints()[static_cast<std::size_t>(i)];
    EXPECT_EQ(j.parent, i - 1);
    EXPECT_EQ(j.type, JointType::kRevolute);
    EXPECT_TRUE(j.has_position_limits);
    EXPECT_EQ(j.damping, 0.5);
    EXPECT_EQ(j.axis, Eigen::Vector3d::UnitZ());
  }
  EXPECT_EQ(m.joints()[3].upper, 2.09439510239);
  EXPECT_EQ(m.joints()[0].effort_limit, 320.0);
  // The massless end-effector link is a frame of link 7, 45 mm along z.
  const Frame* ee = m.find_frame("iiwa_link_ee");
  ASSERT_NE(ee, nullptr);
  EXPECT_EQ(ee->body, 6);
  EXPECT_TRUE(ee->placement.p.isApprox(Eigen::Vector3d(0, 0, 0.045)));
  EXPECT_TRUE(ee->placement.R.isIdentity());
  EXPECT_EQ(m.joints()[6].inertia.mass, 1.2);
  EXPECT_EQ(m.find_frame("iiwa_link_0")->body, -1);
}

// planar_2link merges a 0.3 kg tool (COM 0.42 m along the forearm, izz
// 1e-4 kg m^2) into the 1.5 kg forearm (COM 0.2 m, izz 0.02 kg m^2):
//   m = 1.8 kg, c = (1.5 * 0.2 + 0.3 * 0.42) / 1.8 = 0.23666... m,
//   izz = 0.02 + 1.5 (c - 0.2)^2 + 1e-4 + 0.3 (0.42 - c)^2.
TEST(UrdfLoader, MergesFixedJointsWithParallelAxisTheorem) {
  const UrdfLoadResult r = load_urdf("models/robots/planar_2link.urdf");
  ASSERT_TRUE(r) << r.error;
  const RobotModel& m = *r.model;
  ASSERT_EQ(m.dof(), 2);
  const Inertia& in = m.joints()[1].inertia;
  const double c = (1.5 * 0.2 + 0.3 * 0.42) / 1.8;
  EXPECT_DOUBLE_EQ(in.mass, 1.8);
  EXPECT_DOUBLE_EQ(in.com.x(), c);
  EXPECT_DOUBLE_EQ(in.inertia_com(2, 2),
                   0.02 + 1.5 * (c - 0.2) * (c - 0.2) + 1e-4 + 0.3 * (0.42 - c) * (0.42 - c));
  EXPECT_DOUBLE_EQ(in.inertia_com(0, 0), 0.001 + 1e-4);  // both COMs lie on the x axis
  EXPECT_FALSE(m.joints()[1].has_position_limits);     // continuous
  EXPECT_EQ(m.joints()[1].axis, Eigen::Vector3d::UnitY());
  EXPECT_EQ(m.find_frame("tool")->body, 1);
  EXPECT_TRUE(m.find_frame("tool")->placement.p.isApprox(Eigen::Vector3d(0.4, 0, 0)));
}

TEST(UrdfLoader, DeclaredFrameWithOffset) {
  UrdfLoadResult r = load_urdf("models/robots/iiwa14.urdf");
  ASSERT_TRUE(r) << r.error;
  spatial::SE3 offset;
  offset.p = Eigen::Vector3d(0.0, 0.0, 0.1);
  EXPECT_EQ(r.model->add_frame("tcp", "iiwa_link_ee", offset), "");
  const Frame* tcp = r.model->find_frame("tcp");
  ASSERT_NE(tcp, nullptr);
  EXPECT_FALSE(tcp->is_link);
  EXPECT_EQ(tcp->body, 6);
  EXPECT_TRUE(tcp->placement.p.isApprox(Eigen::Vector3d(0, 0, 0.145)));
  EXPECT_EQ(r.model->add_frame("tcp", "iiwa_link_7"),
            "models/robots/iiwa14.urdf: error: frame 'tcp' is already defined");
}

struct BadInput {
  const char* path;
  const char* message;
};

// gtest prints parameters in test listings; show the file, not raw bytes.
void PrintTo(const BadInput& input, std::ostream* os) { *os << input.path; }

class UrdfLoaderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(UrdfLoaderBadInput, GivesOneClearMessage) {
  const UrdfLoadResult r = load_urdf(GetParam().path);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.error, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Messages, UrdfLoaderBadInput,
    ::testing::Values(
        BadInput{"validation/tests/data/malformed.urdf",
                 "validation/tests/data/malformed.urdf:4:1: error: malformed XML: Error reading "
                 "end tag."},
        BadInput{"validation/tests/data/floating_joint.urdf",
                 "validation/tests/data/floating_joint.urdf: error: joint 'j3' has type "
                 "'floating'; bondc supports revolute, continuous, prismatic and fixed joints"},
        BadInput{"validation/tests/data/planar_joint.urdf",
                 "validation/tests/data/planar_joint.urdf: error: joint 'table' has type "
                 "'planar'; bondc supports revolute, continuous, prismatic and fixed joints"},
        BadInput{"validation/tests/data/unknown_joint_type.urdf",
                 "validation/tests/data/unknown_joint_type.urdf: error: joint 'hinge' has type "
                 "'ball'; bondc supports revolute, continuous, prismatic and fixed joints"},
        BadInput{"validation/tests/data/zero_axis.urdf",
                 "validation/tests/data/zero_axis.urdf: error: joint 'j1' has a zero axis; give "
                 "<axis xyz> a non-zero direction"},
        BadInput{"validation/tests/data/mimic_joint.urdf",
                 "validation/tests/data/mimic_joint.urdf: error: joint 'right_finger' mimics "
                 "joint 'left_finger'; bondc does not support mimic joints"},
        BadInput{"models/robots/no_such_robot.urdf",
                 "models/robots/no_such_robot.urdf: error: cannot read the URDF file: No such file or "
                 "directory"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
      // The file's stem, e.g. "floating_joint".
      std::string name = param_info.param.path;
      name = name.substr(name.rfind('/') + 1);
      return name.substr(0, name.find('.'));
    });

TEST(UrdfLoader, UnknownLinkOrFrame) {
  UrdfLoadResult r = load_urdf("models/robots/iiwa14.urdf");
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r.model->add_frame("tcp", "iiwa_link_8"),
            "models/robots/iiwa14.urdf: error: unknown link or frame 'iiwa_link_8' in robot "
            "'iiwa14'");
  CodegenOptions options;
  options.frames = {"iiwa_flange"};
  const CodegenResult g = generate_robot_header(*r.model, options);
  EXPECT_EQ(g.header, "");
  EXPECT_EQ(g.error,
            "models/robots/iiwa14.urdf: error: unknown link or frame 'iiwa_flange' in robot "
            "'iiwa14'");
}

TEST(UrdfLoader, FromString) {
  const UrdfLoadResult r = load_urdf_string("<robot name='x'><link name='a'/></robot>", "inline");
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r.model->dof(), 0);
  EXPECT_EQ(load_urdf_string("<robot name='x'>", "inline").error,
            "inline: error: malformed XML: Error reading Element value.");
}

}  // namespace
}  // namespace bondc::robot
