// Forward kinematics, flange Jacobian, M(q), g(q) and inverse dynamics of the
// iiwa 14: the generated header against Orocos KDL and the Simbody plant, on
// the same 1000 random configurations within the joint limits.
// Run from the repository root: build/bench/robot/bench_robot

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "bondc/robot/urdf_loader.h"
#include "bondc/validation/simbody_plant.h"
#include "robots/iiwa14.h"

namespace {

namespace iiwa = bondc::robots::iiwa14;
constexpr const char* kUrdf = "models/robots/iiwa14.urdf";
constexpr int kSamples = 1000;

struct Samples {
  std::vector<iiwa::Vector> q, qd, qdd;
  std::vector<KDL::JntArray> kq, kqd, kqdd;
  std::vector<Eigen::VectorXd> dq, dqd, dqdd;
};

const Samples& samples() {
  static const Samples s = [] {
    Samples out;
    std::mt19937_64 rng(20261214u);
    for (int k = 0; k < kSamples; ++k) {
      iiwa::Vector q, qd, qdd;
      for (int i = 0; i < iiwa::kDof; ++i) {
        const auto u = static_cast<std::size_t>(i);
        q[i] = std::uniform_real_distribution<double>(iiwa::kLowerLimits[u], iiwa::kUpperLimits[u])(rng);
        qd[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
        qdd[i] = std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
      }
      out.q.push_back(q);
      out.qd.push_back(qd);
      out.qdd.push_back(qdd);
      KDL::JntArray a(iiwa::kDof), b(iiwa::kDof), c(iiwa::kDof);
      a.data = q;
      b.data = qd;
      c.data = qdd;
      out.kq.push_back(a);
      out.kqd.push_back(b);
      out.kqdd.push_back(c);
      out.dq.emplace_back(q);
      out.dqd.emplace_back(qd);
      out.dqdd.emplace_back(qdd);
    }
    return out;
  }();
  return s;
}

// The KDL chain of the same URDF, built from bondc's RobotModel the way
// kdl_parser does it: one segment per joint with the joint placement as tip
// frame, then the fixed flange offset.
KDL::Chain make_kdl_chain() {
  const bondc::robot::UrdfLoadResult r = bondc::robot::load_urdf(kUrdf);
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    std::exit(1);
  }
  const auto frame = [](const bondc::spatial::SE3& h) {
    return KDL::Frame(KDL::Rotation(h.R(0, 0), h.R(0, 1), h.R(0, 2), h.R(1, 0), h.R(1, 1), h.R(1, 2),
                                    h.R(2, 0), h.R(2, 1), h.R(2, 2)),
                      KDL::Vector(h.p.x(), h.p.y(), h.p.z()));
  };
  KDL::Chain chain;
  for (const bondc::robot::Joint& j : r.model->joints()) {
    const KDL::Frame placement = frame(j.placement);
    const KDL::Vector axis = placement.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    const Eigen::Matrix3d& I = j.inertia.inertia_com;
    const KDL::RigidBodyInertia inertia(
        j.inertia.mass, KDL::Vector(j.inertia.com.x(), j.inertia.com.y(), j.inertia.com.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(j.link, KDL::Joint(j.name, placement.p, axis, KDL::Joint::RotAxis),
                                  placement, inertia));
  }
  const bondc::robot::Frame* ee = r.model->find_frame("iiwa_link_ee");
  chain.addSegment(KDL::Segment("iiwa_link_ee", KDL::Joint(KDL::Joint::None), frame(ee->placement)));
  return chain;
}

struct Kdl {
  KDL::Chain chain = make_kdl_chain();
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainJntToJacSolver jac{chain};
  KDL::ChainDynParam dyn{chain, KDL::Vector(0.0, 0.0, -9.81)};
  KDL::ChainIdSolver_RNE id{chain, KDL::Vector(0.0, 0.0, -9.81)};
};

Kdl& kdl() {
  static Kdl k;
  return k;
}

bondc::validation::SimbodyPlant& simbody() {
  static const std::unique_ptr<bondc::validation::SimbodyPlant> plant = [] {
    std::string error;
    auto p = bondc::validation::SimbodyPlant::create(kUrdf, {}, error);
    if (!p) {
      std::fprintf(stderr, "%s\n", error.c_str());
      std::exit(1);
    }
    return p;
  }();
  return *plant;
}

const bondc::validation::FrameSpec kFlange{"iiwa_link_ee", {}};

// KDL must compute the same quantities, or the comparison means nothing.
void check_kdl_agrees() {
  const Samples& s = samples();
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    KDL::JntSpaceInertiaMatrix M(iiwa::kDof);
    kdl().dyn.JntToMass(s.kq[static_cast<std::size_t>(k)], M);
    worst = std::max(worst, (M.data - iiwa::mass_matrix(s.q[static_cast<std::size_t>(k)])).cwiseAbs().maxCoeff());
    KDL::JntArray g(iiwa::kDof), tau(iiwa::kDof);
    kdl().dyn.JntToGravity(s.kq[static_cast<std::size_t>(k)], g);
    worst = std::max(worst, (g.data - iiwa::gravity_torques(s.q[static_cast<std::size_t>(k)])).cwiseAbs().maxCoeff());
    KDL::Wrenches f(kdl().chain.getNrOfSegments(), KDL::Wrench::Zero());
    kdl().id.CartToJnt(s.kq[static_cast<std::size_t>(k)], s.kqd[static_cast<std::size_t>(k)],
                       s.kqdd[static_cast<std::size_t>(k)], f, tau);
    worst = std::max(worst, (tau.data - iiwa::inverse_dynamics(s.q[static_cast<std::size_t>(k)],
                                                               s.qd[static_cast<std::size_t>(k)],
                                                               s.qdd[static_cast<std::size_t>(k)]))
                                .cwiseAbs()
                                .maxCoeff());
    KDL::Jacobian J(iiwa::kDof);
    kdl().jac.JntToJac(s.kq[static_cast<std::size_t>(k)], J);
    worst = std::max(worst, (J.data - iiwa::hybrid_jacobian_iiwa_link_ee(s.q[static_cast<std::size_t>(k)])).cwiseAbs().maxCoeff());
  }
  std::printf("KDL vs generated: max abs difference %.2e over M, g, ID, J\n", worst);
  if (!(worst < 1e-9)) {
    std::fprintf(stderr, "KDL chain disagrees with the generated model\n");
    std::exit(1);
  }
}

// Generated.
void Generated_FK(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::pose_iiwa_link_ee(s.q[i]));
    i = (i + 1) % kSamples;
  }
}
void Generated_Jacobian(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::hybrid_jacobian_iiwa_link_ee(s.q[i]));
    i = (i + 1) % kSamples;
  }
}
void Generated_BodyJacobian(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::body_jacobian_iiwa_link_ee(s.q[i]));
    i = (i + 1) % kSamples;
  }
}
void Generated_MassMatrix(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::mass_matrix(s.q[i]));
    i = (i + 1) % kSamples;
  }
}
void Generated_Gravity(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::gravity_torques(s.q[i]));
    i = (i + 1) % kSamples;
  }
}
void Generated_InverseDynamics(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(iiwa::inverse_dynamics(s.q[i], s.qd[i], s.qdd[i]));
    i = (i + 1) % kSamples;
  }
}

// KDL.
void Kdl_FK(benchmark::State& st) {
  const Samples& s = samples();
  KDL::Frame f;
  std::size_t i = 0;
  for (auto _ : st) {
    kdl().fk.JntToCart(s.kq[i], f);
    benchmark::DoNotOptimize(f);
    i = (i + 1) % kSamples;
  }
}
void Kdl_Jacobian(benchmark::State& st) {
  const Samples& s = samples();
  KDL::Jacobian J(iiwa::kDof);
  std::size_t i = 0;
  for (auto _ : st) {
    kdl().jac.JntToJac(s.kq[i], J);
    benchmark::DoNotOptimize(J.data.data());
    i = (i + 1) % kSamples;
  }
}
void Kdl_MassMatrix(benchmark::State& st) {
  const Samples& s = samples();
  KDL::JntSpaceInertiaMatrix M(iiwa::kDof);
  std::size_t i = 0;
  for (auto _ : st) {
    kdl().dyn.JntToMass(s.kq[i], M);
    benchmark::DoNotOptimize(M.data.data());
    i = (i + 1) % kSamples;
  }
}
void Kdl_Gravity(benchmark::State& st) {
  const Samples& s = samples();
  KDL::JntArray g(iiwa::kDof);
  std::size_t i = 0;
  for (auto _ : st) {
    kdl().dyn.JntToGravity(s.kq[i], g);
    benchmark::DoNotOptimize(g.data.data());
    i = (i + 1) % kSamples;
  }
}
void Kdl_InverseDynamics(benchmark::State& st) {
  const Samples& s = samples();
  KDL::JntArray tau(iiwa::kDof);
  KDL::Wrenches f(kdl().chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::size_t i = 0;
  for (auto _ : st) {
    kdl().id.CartToJnt(s.kq[i], s.kqd[i], s.kqdd[i], f, tau);
    benchmark::DoNotOptimize(tau.data.data());
    i = (i + 1) % kSamples;
  }
}

// Simbody (each call sets the configuration and realizes the needed stage).
void Simbody_FK(benchmark::State& st) {
  const Samples& s = samples();
  bondc::spatial::SE3 pose;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(simbody().frame_pose(s.dq[i], kFlange, pose));
    i = (i + 1) % kSamples;
  }
}
void Simbody_Jacobian(benchmark::State& st) {
  const Samples& s = samples();
  Eigen::MatrixXd J;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(simbody().hybrid_jacobian(s.dq[i], kFlange, J));
    i = (i + 1) % kSamples;
  }
}
void Simbody_MassMatrix(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(simbody().mass_matrix(s.dq[i]));
    i = (i + 1) % kSamples;
  }
}
void Simbody_Gravity(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(simbody().gravity_torques(s.dq[i]));
    i = (i + 1) % kSamples;
  }
}
void Simbody_InverseDynamics(benchmark::State& st) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(simbody().inverse_dynamics(s.dq[i], s.dqd[i], s.dqdd[i]));
    i = (i + 1) % kSamples;
  }
}

BENCHMARK(Generated_FK);
BENCHMARK(Kdl_FK);
BENCHMARK(Simbody_FK);
BENCHMARK(Generated_Jacobian);
BENCHMARK(Generated_BodyJacobian);
BENCHMARK(Kdl_Jacobian);
BENCHMARK(Simbody_Jacobian);
BENCHMARK(Generated_MassMatrix);
BENCHMARK(Kdl_MassMatrix);
BENCHMARK(Simbody_MassMatrix);
BENCHMARK(Generated_Gravity);
BENCHMARK(Kdl_Gravity);
BENCHMARK(Simbody_Gravity);
BENCHMARK(Generated_InverseDynamics);
BENCHMARK(Kdl_InverseDynamics);
BENCHMARK(Simbody_InverseDynamics);

}  // namespace

int main(int argc, char** argv) {
  check_kdl_agrees();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
