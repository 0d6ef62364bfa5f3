// The URDF loader rejects documents that are no tree of rigid bodies: every
// message names the element and points at it (file:line:column).

#include <gtest/gtest.h>

#include <string>

#include "bondc/robot/urdf_loader.h"

namespace bondc::robot {
namespace {

// A one-joint robot whose moving link has the given <inertial> body.
std::string arm_with(const std::string& inertial) {
  return "<robot name='r'>\n"
         "  <link name='base'/>\n"
         "  <link name='arm'>\n"
         "    <inertial>" + inertial + "</inertial>\n"
         "  </link>\n"
         "  <joint name='j1' type='continuous'>\n"
         "    <parent link='base'/><child link='arm'/><axis xyz='0 0 1'/>\n"
         "  </joint>\n"
         "</robot>\n";
}

std::string inertia(const std::string& mass, const std::string& ixx, const std::string& iyy, const std::string& izz,
                    const std::string& ixy = "0") {
  return "<mass value='" + mass + "'/><inertia ixx='" + ixx + "' ixy='" + ixy + "' ixz='0' iyy='" + iyy +
         "' iyz='0' izz='" + izz + "'/>";
}

std::string error_of(const std::string& xml) {
  const UrdfLoadResult r = load_urdf_string(xml, "r.urdf");
  EXPECT_FALSE(r) << "accepted:\n" << xml;
  return r.error;
}

TEST(UrdfValidation, IndefiniteInertiaIsRejected) {
  // The diagonal is positive; about x + y the body would have -4 kg m^2.
  EXPECT_EQ(error_of(arm_with(inertia("1", "1", "1", "1", "-5"))),
            "r.urdf:4:5: error: link 'arm' has an inertia that is not positive semi-definite: its principal "
            "moments are -4, 1 and 6 kg m^2");
}

TEST(UrdfValidation, TriangleInequalityIsRequired) {
  EXPECT_EQ(error_of(arm_with(inertia("1", "1", "1", "3"))),
            "r.urdf:4:5: error: link 'arm' has principal moments of inertia 1, 1 and 3 kg m^2, which violate the "
            "triangle inequality I1 + I2 >= I3 of a rigid body");
}

TEST(UrdfValidation, MassMustBeNonNegative) {
  EXPECT_EQ(error_of(arm_with(inertia("-1", "1", "1", "1"))),
            "r.urdf:4:5: error: link 'arm' has mass -1 kg; a mass must be finite and >= 0");
}

TEST(UrdfValidation, PhysicalBoundaryCasesLoad) {
  // A lamina (I1 + I2 = I3), a thin rod (I1 = 0) and a massless link.
  for (const std::string& in : {inertia("1", "0.25", "0.25", "0.5"), inertia("1", "0", "0.1", "0.1"),
                                inertia("0", "0", "0", "0")}) {
    const UrdfLoadResult r = load_urdf_string(arm_with(in), "r.urdf");
    EXPECT_TRUE(r) << r.error;
  }
}

TEST(UrdfValidation, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(error_of(arm_with(inertia("1", "nan", "1", "1"))),
            "r.urdf:4:32: error: link 'arm': <inertia ixx=\"nan\">: 'nan' is not a finite number");
  EXPECT_EQ(error_of("<robot name='r'><link name='a'/><link name='b'/>\n"
                     "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>\n"
                     "  <origin xyz='0 1e999 0'/><axis xyz='0 0 1'/><limit effort='inf' velocity='1'/></joint>\n"
                     "</robot>"),
            "r.urdf:3:3: error: joint 'j': <origin xyz=\"0 1e999 0\">: '1e999' is not a finite number");
  EXPECT_EQ(error_of("<robot name='r'><link name='a'/><link name='b'/>\n"
                     "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>\n"
                     "  <axis xyz='0 0 1'/><limit lower='-inf' upper='1' effort='1' velocity='1'/></joint>\n"
                     "</robot>"),
            "r.urdf:3:22: error: joint 'j': <limit lower=\"-inf\">: '-inf' is not a finite number");
}

// Two links and the joints between them; `joints` are <joint> elements.
std::string links_abc(const std::string& joints) {
  return "<robot name='r'>\n<link name='a'/>\n<link name='b'/>\n<link name='c'/>\n" + joints + "</robot>\n";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name='" + name + "' type='continuous'><parent link='" + parent + "'/><child link='" + child +
         "'/></joint>\n";
}

TEST(UrdfValidation, LinkWithTwoParentsIsRejected) {
  // c hangs off a and b: a loop that urdfdom would list under both.
  EXPECT_EQ(error_of(links_abc(joint("ab", "a", "b") + joint("ac", "a", "c") + joint("bc", "b", "c"))),
            "r.urdf:7:54: error: link 'c' is the child of two joints, 'ac' (line 6) and 'bc': a kinematic loop; "
            "bondc supports kinematic trees only");
}

TEST(UrdfValidation, CycleIsRejected) {
  // a is the root; b and c form a cycle of their own.
  EXPECT_EQ(error_of(links_abc(joint("bc", "b", "c") + joint("cb", "c", "b"))),
            "r.urdf:5:1: error: joints 'bc' and 'cb' form a cycle; bondc supports kinematic trees only");
  EXPECT_EQ(error_of(links_abc(joint("ab", "a", "b") + joint("cc", "c", "c"))),
            "r.urdf:6:1: error: joint 'cc' connects link 'c' to itself");
}

TEST(UrdfValidation, SeveralRootsAreRejected) {
  EXPECT_EQ(error_of(links_abc(joint("ab", "a", "b"))),
            "r.urdf:4:1: error: the robot has 2 root links, 'a' and 'c' (links that are no joint's child); "
            "connect them into one tree");
}

TEST(UrdfValidation, UndefinedLinksAndDuplicateNamesAreRejected) {
  EXPECT_EQ(error_of(links_abc(joint("ab", "a", "b") + joint("bx", "b", "x"))),
            "r.urdf:6:54: error: joint 'bx' names child link 'x', which is not defined");
  EXPECT_EQ(error_of(links_abc(joint("ab", "x", "b"))),
            "r.urdf:5:36: error: joint 'ab' names parent link 'x', which is not defined");
  EXPECT_EQ(error_of(links_abc("<link name='b'/>\n" + joint("ab", "a", "b") + joint("bc", "b", "c"))),
            "r.urdf:5:1: error: link 'b' is defined twice (first at line 3)");
  EXPECT_EQ(error_of(links_abc(joint("j", "a", "b") + joint("j", "b", "c"))),
            "r.urdf:6:1: error: joint 'j' is defined twice (first at line 5)");
  EXPECT_EQ(error_of(links_abc("<joint name='ab' type='fixed'><child link='b'/></joint>\n")),
            "r.urdf:5:1: error: joint 'ab' has no <parent link=\"...\">");
}

}  // namespace
}  // namespace bondc::robot
