// The checks of chapter 2: Lambda^-1 does not depend on the joint coordinates
// (appendix A.2) while J J^T does; Lambda_eps^-1 does not depend on where the
// task frame sits on the body (appendix A.4) while Lambda_p^-1 does; singular
// configurations are reported with their degenerate directions, never as NaN.

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "bondc/dexterity/configuration_analysis.h"
#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mass_matrix.h"
#include "bondc/dexterity/mobility.h"
#include "files_helpers.h"
#include "test_robots.h"

namespace bondc::dexterity::test {
namespace {

// The thresholds.
constexpr double kInvariance = 1e-12;

// The coordinate sets of appendix A.2 as shipped.
std::string set2_file() { return read_text("models/analysis/planar_3r_set2.coords"); }
std::string set3_file() { return read_text("models/analysis/planar_3r_set3.coords"); }

ConfigurationAnalysis analyse(const robot::RobotModel& model, const std::string& frame,
                              const JointCoordinates& coords, const Eigen::VectorXd& q,
                              const AnalysisOptions& options = {}) {
  Data data(model);
  const robot::Frame* f = model.find_frame(frame);
  EXPECT_NE(f, nullptr);
  AnalysisOutcome out = analyse_configuration(model, data, *f, coords, q, options);
  EXPECT_TRUE(out.error.empty()) << out.error;
  return *out.analysis;
}

class AppendixA2 : public ::testing::Test {
 protected:
  robot::RobotModel model_ = load("models/robots/planar_3r.urdf");
  Eigen::VectorXd q_ = appendix_a2_configuration();
  JointCoordinates set1_{model_};
  JointCoordinates set2_ = *coordinates_from(model_, set2_file()).result;
  JointCoordinates set3_ = *coordinates_from(model_, set3_file()).result;
};

TEST_F(AppendixA2, CoordinateValuesAreThoseOfTheAppendix) {
  // p_i = l_i sin(theta_i) = 0.34, 0.71, 0.87 m (rounded as printed there).
  const ConfigurationAnalysis a2 = analyse(model_, "tip", set2_, q_);
  EXPECT_NEAR(a2.coordinates.p[0], 0.34, 0.005);
  EXPECT_NEAR(a2.coordinates.p[1], 0.71, 0.005);
  EXPECT_NEAR(a2.coordinates.p[2], 0.87, 0.005);
  EXPECT_FALSE(set1_.mixed_units());
  EXPECT_FALSE(set2_.mixed_units());
  EXPECT_TRUE(set3_.mixed_units());
}

TEST_F(AppendixA2, MobilityTensorIsTheSameInEverySet) {
  const ConfigurationAnalysis a1 = analyse(model_, "tip", set1_, q_);
  const ConfigurationAnalysis a2 = analyse(model_, "tip", set2_, q_);
  const ConfigurationAnalysis a3 = analyse(model_, "tip", set3_, q_);
  EXPECT_LE(relative_difference(a2.mobility.Lambda_inv, a1.mobility.Lambda_inv), kInvariance);
  EXPECT_LE(relative_difference(a3.mobility.Lambda_inv, a1.mobility.Lambda_inv), kInvariance);
  // ... while the Jacobian and the mass matrix themselves change.
  EXPECT_GT(relative_difference(a2.J_hybrid, a1.J_hybrid), 0.1);
  EXPECT_GT(relative_difference(a2.M, a1.M), 0.1);
}

TEST_F(AppendixA2, VelocityManipulabilityDependsOnTheSet) {
  const ConfigurationAnalysis a1 = analyse(model_, "tip", set1_, q_);
  const ConfigurationAnalysis a2 = analyse(model_, "tip", set2_, q_);
  EXPECT_GT(relative_difference(a2.JJt, a1.JJt), 0.1);
  // Set 1 in closed form: J J^T of the planar tip Jacobian, the x-y-wz block.
  const double c1 = std::cos(q_[0]), s1 = std::sin(q_[0]);
  const double c12 = std::cos(q_[0] + q_[1]), s12 = std::sin(q_[0] + q_[1]);
  const double c123 = std::cos(q_.sum()), s123 = std::sin(q_.sum());
  Eigen::Matrix3d J;
  J << -(s1 + s12 + s123), -(s12 + s123), -s123,  //
      c1 + c12 + c123, c12 + c123, c123,           //
      1.0, 1.0, 1.0;
  const Eigen::Matrix3d JJt = J * J.transpose();
  const int rows[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a1.JJt(rows[r], rows[c]), JJt(r, c), 1e-12);
    }
  }
}

TEST_F(AppendixA2, MassMatrixTransformsAsATensor) {
  // M_p = (dtheta/dp)^T M dtheta/dp: the kinetic co-energy of one motion is
  // the same in both sets (eq. 2.14).
  const ConfigurationAnalysis a1 = analyse(model_, "tip", set1_, q_);
  const ConfigurationAnalysis a2 = analyse(model_, "tip", set2_, q_);
  const Eigen::Vector3d theta_dot(0.3, -0.2, 0.5);
  const Eigen::Vector3d p_dot = theta_dot.cwiseQuotient(a2.coordinates.dx_dp);
  EXPECT_NEAR(p_dot.dot(a2.M * p_dot), theta_dot.dot(a1.M * theta_dot), 1e-12);
}

// Random poses on one iiwa body: Lambda_eps^-1 of the hybrid Jacobian stays,
// Lambda_p^-1 moves with the frame's origin.
TEST(FrameInvariance, RotationalBlockIgnoresWhereTheFrameSitsOnTheBody) {
  robot::RobotModel model = load("models/robots/iiwa14.urdf");
  std::mt19937_64 rng(42u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const JointCoordinates coords(model);
  double worst_eps = 0.0, smallest_p_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 50; ++k) {
    const std::string body = "iiwa_link_" + std::to_string(3 + k % 5);
    const std::string name = "offset_" + std::to_string(k);
    const Eigen::Vector3d offset(0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng));
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized())
            .toRotationMatrix();
    ASSERT_EQ(model.add_frame(name, body, spatial::SE3{R, offset}), "");
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = 2.0 * unit(rng);
    const ConfigurationAnalysis on_link = analyse(model, body, coords, q);
    const ConfigurationAnalysis moved = analyse(model, name, coords, q);
    worst_eps = std::max(worst_eps, relative_difference(moved.mobility.Lambda_eps_inv,
                                                        on_link.mobility.Lambda_eps_inv));
    smallest_p_change = std::min(smallest_p_change, relative_difference(moved.mobility.Lambda_p_inv,
                                                                        on_link.mobility.Lambda_p_inv) /
                                                        offset.norm());
  }
  EXPECT_LE(worst_eps, kInvariance);
  // Lambda_p^-1 changes to first order in the offset: by more than 1 % per
  // metre of offset at every sample.
  EXPECT_GT(smallest_p_change, 0.01);
}

TEST(Rank, DoesNotDependOnTheTaskUnits) {
  const robot::RobotModel model = load("models/robots/iiwa14.urdf");
  Eigen::VectorXd q(7);
  q << 0.0, 0.4, 0.0, -1.2, 0.0, 0.0, 0.0;  // joints 1, 5 and 7 coaxial: wrist singular
  const ConfigurationAnalysis a = analyse(model, "iiwa_link_ee", JointCoordinates(model), q);
  // The same tensor with metres replaced by millimetres.
  spatial::Vector6 scale;
  scale << 1e3, 1e3, 1e3, 1.0, 1.0, 1.0;
  const Eigen::MatrixXd in_mm = scale.asDiagonal() * a.mobility.Lambda_inv * scale.asDiagonal();
  const RankReport m = analyse_rank(a.mobility.Lambda_inv, 7);
  const RankReport mm = analyse_rank(in_mm, 7);
  EXPECT_EQ(m.rank, mm.rank);
  EXPECT_EQ(m.degenerate_directions.size(), mm.degenerate_directions.size());
  EXPECT_LE((m.scaled_eigenvalues - mm.scaled_eigenvalues).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Singular, StretchedPlanarArmReportsTheDirectionAlongTheArm) {
  const robot::RobotModel model = load("models/robots/planar_3r.urdf");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);  // stretched along world x
  AnalysisOptions options;
  options.direction = Eigen::Vector3d::UnitX();
  const ConfigurationAnalysis a = analyse(model, "tip", JointCoordinates(model), q, options);
  EXPECT_TRUE(a.mobility.rank.singular());
  EXPECT_EQ(a.mobility.rank.rank, 2);
  EXPECT_EQ(a.mobility.rank.full_rank, 3);
  // f_x (along the arm) plus the three wrenches a planar robot never feels:
  // f_z, m_x, m_y.
  ASSERT_EQ(a.mobility.rank.degenerate_directions.size(), 4u);
  for (const Eigen::VectorXd& F : a.mobility.rank.degenerate_directions) {
    EXPECT_TRUE(F.allFinite());
    EXPECT_LE((a.mobility.Lambda_inv * F).cwiseAbs().maxCoeff(), 1e-12);
  }
  Eigen::Matrix<double, 6, 4> basis;
  for (int k = 0; k < 4; ++k) basis.col(k) = a.mobility.rank.degenerate_directions[static_cast<std::size_t>(k)];
  spatial::Vector6 f_x = spatial::Vector6::Unit(0);
  const spatial::Vector6 residual = f_x - basis * (basis.transpose() * f_x);
  EXPECT_LE(residual.norm(), 1e-12);  // f_x lies in the reported directions
  // The mass against a push along the arm is unbounded, not inf or NaN.
  ASSERT_TRUE(a.m_u.has_value());
  EXPECT_TRUE(a.m_u->unbounded);
  EXPECT_EQ(a.m_u->value, 0.0);
  EXPECT_TRUE(a.mobility.Lambda_inv.allFinite());
}

TEST(Singular, IiwaStretchedUpright) {
  const robot::RobotModel model = load("models/robots/iiwa14.urdf");
  const ConfigurationAnalysis a =
      analyse(model, "iiwa_link_ee", JointCoordinates(model), Eigen::VectorXd::Zero(7));
  // Upright, joints 1, 3, 5, 7 turn about the vertical axis (one direction,
  // w_z) and joints 2, 4, 6 about parallel horizontal axes (v_x, w_y): rank 3
  // of 6, and no force along y or z, nor a moment about x, moves the tip.
  EXPECT_TRUE(a.mobility.rank.singular());
  EXPECT_EQ(a.mobility.rank.rank, 3);
  EXPECT_EQ(a.mobility.rank.degenerate_directions.size(), 3u);
  for (const Eigen::VectorXd& F : a.mobility.rank.degenerate_directions) {
    EXPECT_TRUE(F.allFinite());
    EXPECT_LE((a.mobility.Lambda_inv * F).cwiseAbs().maxCoeff(), 1e-12);
  }
  // A push along z meets no mobility: unbounded reflected mass.
  EXPECT_TRUE(reflected_mass(a.mobility.Lambda_p_inv, Eigen::Vector3d::UnitZ()).unbounded);
}

TEST(ReflectedMass, IsTheInverseMobilityAlongAPrincipalDirection) {
  const robot::RobotModel model = load("models/robots/planar_3r.urdf");
  const ConfigurationAnalysis a =
      analyse(model, "tip", JointCoordinates(model), appendix_a2_configuration());
  const SymmetricEigen3& e = a.mobility.translational;
  const ReflectedMass m = reflected_mass(a.mobility.Lambda_p_inv, 2.0 * e.vectors.col(2));
  EXPECT_FALSE(m.unbounded);
  EXPECT_NEAR(m.value * e.values[2], 1.0, 1e-12);
  // Out of the plane of motion the planar robot cannot move at all.
  EXPECT_TRUE(reflected_mass(a.mobility.Lambda_p_inv, Eigen::Vector3d::UnitZ()).unbounded);
}

TEST(JointCharts, SingularChartIsAnErrorNotANumber) {
  const robot::RobotModel model = load("models/robots/planar_3r.urdf");
  const JointCoordinates set2 = *coordinates_from(model, set2_file()).result;
  Eigen::VectorXd q = appendix_a2_configuration();
  q[2] = M_PI / 2.0;  // p3 = sin(theta3) has dp/dtheta = 0 here
  Data data(model);
  const AnalysisOutcome out =
      analyse_configuration(model, data, *model.find_frame("tip"), set2, q, {});
  EXPECT_FALSE(out.analysis.has_value());
  EXPECT_EQ(out.error.substr(0, 63), "the coordinate '1.0 * sin(theta)' of joint 'joint3' is singular");
  EXPECT_TRUE(out.where.valid());
}

}  // namespace
}  // namespace bondc::dexterity::test
