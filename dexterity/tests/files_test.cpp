// The joint-coordinates and tasks files: what they define, and the exact
// messages for bad input.

#include <gtest/gtest.h>

#include "files_helpers.h"
#include "test_robots.h"

namespace bondc::dexterity::test {
namespace {

class Files : public ::testing::Test {
 protected:
  robot::RobotModel planar_ = load("models/robots/planar_3r.urdf");
  robot::RobotModel iiwa_ = load("models/robots/iiwa14.urdf");
};

TEST_F(Files, JointCoordinatesDefineCharts) {
  const auto p = coordinates_from(planar_,
                                  "# set 3\n"
                                  "joint3: 2 * sin(theta / 2) - (-0.5) * cos(pi) [m]  # chord\n"
                                  "\"joint1\": theta * 180 / pi [deg]\n");
  ASSERT_TRUE(p.result) << p.diagnostics;
  EXPECT_EQ(p.diagnostics, "");
  const JointCoordinates& c = *p.result;
  EXPECT_EQ(c.charts()[0].unit, "deg");
  EXPECT_EQ(c.charts()[1].text, "theta");
  EXPECT_EQ(c.charts()[2].text, "2 * sin(theta / 2) - (-0.5) * cos(pi)");
  EXPECT_EQ(c.charts()[2].kind, CoordinateKind::kLength);
  const auto [p3, dp3] = c.charts()[2].f.evaluate(0.6);
  EXPECT_DOUBLE_EQ(p3, 2.0 * std::sin(0.3) - 0.5);
  EXPECT_DOUBLE_EQ(dp3, std::cos(0.3));
  const auto [p1, dp1] = c.charts()[0].f.evaluate(std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(p1, 45.0);
  EXPECT_DOUBLE_EQ(dp1, 180.0 / std::numbers::pi);
}

TEST_F(Files, JointCoordinateErrors) {
  EXPECT_EQ(coordinates_from(planar_, "joint4: theta [rad]\n").diagnostics,
            "coords.txt:1:1: error: robot 'planar_3r' has no joint 'joint4' [unknown-joint]\n"
            "joint4: theta [rad]\n"
            "^~~~~~\n"
            "note: did you mean 'joint1'?\n"
            "1 error generated.\n");
  EXPECT_EQ(coordinates_from(planar_, "joint1: sin(d) [m]\n").diagnostics,
            "coords.txt:1:13: error: unknown name 'd' [unknown-variable]\n"
            "joint1: sin(d) [m]\n"
            "            ^\n"
            "note: joint 'joint1' is revolute: its URDF coordinate is 'theta'\n"
            "1 error generated.\n");
  EXPECT_EQ(coordinates_from(planar_, "joint1: theta [furlong]\n").diagnostics,
            "coords.txt:1:16: error: unknown unit 'furlong' [unknown-unit]\n"
            "joint1: theta [furlong]\n"
            "               ^~~~~~~\n"
            "note: units: rad, deg, m, cm, mm\n"
            "1 error generated.\n");
  EXPECT_EQ(coordinates_from(planar_, "joint1: theta\n").diagnostics,
            "coords.txt:1:14: error: expected '[' and the unit of the coordinate [syntax-error]\n"
            "joint1: theta\n"
            "             ^\n"
            "note: units: rad, deg, m, cm, mm\n"
            "1 error generated.\n");
  EXPECT_EQ(coordinates_from(planar_, "joint1: tan(theta) [rad]\njoint2: (theta [rad]\n").diagnostics,
            "coords.txt:1:9: error: unknown function 'tan' [undefined-function]\n"
            "joint1: tan(theta) [rad]\n"
            "        ^~~\n"
            "note: the functions are sin and cos\n"
            "coords.txt:2:16: error: expected ')' [syntax-error]\n"
            "joint2: (theta [rad]\n"
            "               ^\n"
            "2 errors generated.\n");
  EXPECT_EQ(coordinates_from(planar_, "joint1: theta [rad]\njoint1: 2 * theta [rad] $\n").diagnostics,
            "coords.txt:2:25: error: unexpected character '$' [invalid-character]\n"
            "joint1: 2 * theta [rad] $\n"
            "                        ^\n"
            "coords.txt:2:1: error: joint 'joint1' is given twice [duplicate-joint]\n"
            "joint1: 2 * theta [rad] $\n"
            "^~~~~~\n"
            "coords.txt:1:1: note: first given here\n"
            "joint1: theta [rad]\n"
            "^~~~~~\n"
            "2 errors generated.\n");
}

TEST_F(Files, TasksDefineAHierarchy) {
  const auto p = tasks_from(iiwa_,
                            "b = 50\n"
                            "task orient frame=iiwa_link_ee parts=rotation priority=3\n"
                            "task ee frame=iiwa_link_ee priority=1   # both parts\n"
                            "a = 0.2\n");
  ASSERT_TRUE(p.result) << p.diagnostics;
  const TaskHierarchy& h = *p.result;
  EXPECT_EQ(h.a, 0.2);
  EXPECT_EQ(h.b, 50.0);
  ASSERT_EQ(h.tasks.size(), 2u);
  EXPECT_EQ(h.tasks[0].name, "ee");  // sorted by priority
  EXPECT_EQ(h.tasks[0].parts, TaskParts::kBoth);
  EXPECT_EQ(h.tasks[1].parts, TaskParts::kRotation);
  EXPECT_EQ(iiwa_.frames()[static_cast<std::size_t>(h.tasks[1].frame)].name, "iiwa_link_ee");
}

TEST_F(Files, TaskErrors) {
  EXPECT_EQ(tasks_from(iiwa_, "task ee frame=iiwa_link_e priority=1\n").diagnostics,
            "tasks.txt:1:15: error: robot 'iiwa14' has no link or frame 'iiwa_link_e' [unknown-frame]\n"
            "task ee frame=iiwa_link_e priority=1\n"
            "              ^~~~~~~~~~~\n"
            "note: did you mean 'iiwa_link_0'?\n"
            "1 error generated.\n");
  EXPECT_EQ(tasks_from(iiwa_,
                       "task ee frame=iiwa_link_ee priority=1\n"
                       "task elbow frame=iiwa_link_4 priority=1 parts=position\n"
                       "b = 0.5\n")
                .diagnostics,
            "tasks.txt:2:47: error: parts is translation, rotation or both, not 'position' [bad-value]\n"
            "task elbow frame=iiwa_link_4 priority=1 parts=position\n"
            "                                              ^~~~~~~~\n"
            "tasks.txt:3:5: error: the eccentricity b must be greater than 1 (eq. 3.29) [bad-value]\n"
            "b = 0.5\n"
            "    ^~~\n"
            "2 errors generated.\n");
  EXPECT_EQ(tasks_from(iiwa_,
                       "task ee frame=iiwa_link_ee priority=1\n"
                       "task elbow frame=iiwa_link_4 priority=1\n"
                       "task wrist frame=iiwa_link_6\n")
                .diagnostics,
            "tasks.txt:2:6: error: two tasks with priority 1 [duplicate-priority]\n"
            "task elbow frame=iiwa_link_4 priority=1\n"
            "     ^~~~~\n"
            "tasks.txt:1:6: note: the other one\n"
            "task ee frame=iiwa_link_ee priority=1\n"
            "     ^~\n"
            "tasks.txt:3:6: error: task 'wrist' has no priority= [missing-field]\n"
            "task wrist frame=iiwa_link_6\n"
            "     ^~~~~\n"
            "2 errors generated.\n");
  EXPECT_EQ(tasks_from(iiwa_, "# nothing\n").diagnostics,
            "tasks.txt:1:1: error: the file defines no task [missing-field]\n"
            "# nothing\n"
            "^\n"
            "1 error generated.\n");
}

}  // namespace
}  // namespace bondc::dexterity::test
