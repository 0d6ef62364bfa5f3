// bondc-simulate-robot: runs a joint-torque controller in closed loop with the
// Simbody plant of a bundled robot and writes the log as CSV.
//
//   bondc-simulate-robot ROBOT --controller pd-gravity|zero [--duration S]
//       [--period S] [--q0 a,b,...] [--target a,b,...] [--damping]
//       [--csv FILE]
//
// ROBOT is iiwa14, planar_3r or planar_2link (URDFs under models/robots, run
// from the repository root). pd-gravity is JointPdGravity with the generated
// g(q) and gains Kp_i = w^2 M_ii, Kd_i = 2 w M_ii at the target, w chosen so
// that the fastest linearised mode stays at 0.7 / T (see simulation_test.cpp).

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "bondc/control/joint_pd_gravity.h"
#include "bondc/validation/closed_loop.h"
#include "robots/iiwa14.h"
#include "robots/planar_2link.h"
#include "robots/planar_3r.h"

namespace {

struct Args {
  std::string robot;
  std::string controller;
  double duration = 2.0;
  double period = 0.005;
  std::vector<double> q0, target;
  bool damping = false;
  std::string csv = "simulation.csv";
};

constexpr const char* kUsage =
    "usage: bondc-simulate-robot iiwa14|planar_3r|planar_2link --controller pd-gravity|zero\n"
    "       [--duration S] [--period S] [--q0 a,b,...] [--target a,b,...] [--damping]\n"
    "       [--csv FILE]\n";

bool parse_list(const std::string& text, std::vector<double>& out) {
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    out.push_back(std::strtod(item.c_str(), &end));
    if (item.empty() || end != item.c_str() + item.size()) {
      return false;
    }
  }
  return true;
}

struct Zero {
  void step(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& q_dot,
            Eigen::VectorXd& tau) const {
    tau = Eigen::VectorXd::Zero(q_dot.size());
  }
};

template <int N, class Vector, class MassMatrix>
int run(const Args& a, const char* urdf, Vector (*gravity)(const Vector&) noexcept,
        MassMatrix (*mass)(const Vector&) noexcept) {
  Vector q0 = Vector::Zero();
  Vector target;
  if (!a.q0.empty()) {
    if (static_cast<int>(a.q0.size()) != N) {
      std::cerr << "bondc-simulate-robot: error: --q0 needs " << N << " values\n";
      return 1;
    }
    q0 = Eigen::Map<const Vector>(a.q0.data());
  }
  target = q0;
  if (!a.target.empty()) {
    if (static_cast<int>(a.target.size()) != N) {
      std::cerr << "bondc-simulate-robot: error: --target needs " << N << " values\n";
      return 1;
    }
    target = Eigen::Map<const Vector>(a.target.data());
  }
  bondc::validation::PlantOptions options;
  options.joint_damping = a.damping;
  std::string error;
  const auto plant = bondc::validation::SimbodyPlant::create(urdf, options, error);
  if (!plant) {
    std::cerr << error << "\n";
    return 1;
  }
  plant->reset(Eigen::VectorXd(q0), Eigen::VectorXd::Zero(N));
  bondc::validation::SimulationLog log;
  if (a.controller == "zero") {
    Zero zero;
    log = bondc::validation::run_closed_loop(*plant, zero, {a.duration, a.period});
  } else {
    const MassMatrix M = mass(target);
    const Vector m = M.diagonal();
    const MassMatrix S = m.cwiseSqrt().asDiagonal() * M.inverse() * m.cwiseSqrt().asDiagonal();
    const double l_max = Eigen::SelfAdjointEigenSolver<MassMatrix>(S).eigenvalues().maxCoeff();
    const double w = 0.35 / (l_max * a.period);
    bondc::control::JointPdGravity<N> pd(gravity, w * w * m, 2.0 * w * m, target);
    log = bondc::validation::run_closed_loop(*plant, pd, {a.duration, a.period});
  }
  if (std::string err = log.write_csv(a.csv); !err.empty()) {
    std::cerr << err << "\n";
    return 1;
  }
  std::cout << "wrote " << log.samples.size() << " samples to " << a.csv << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bondc-simulate-robot: error: " << arg << " needs a value\n" << kUsage;
        std::exit(1);
      }
      return argv[++i];
    };
    if (arg == "--controller") {
      a.controller = value();
    } else if (arg == "--duration") {
      a.duration = std::atof(value().c_str());
    } else if (arg == "--period") {
      a.period = std::atof(value().c_str());
    } else if (arg == "--q0" || arg == "--target") {
      const std::string text = value();
      if (!parse_list(text, arg == "--q0" ? a.q0 : a.target)) {
        std::cerr << "bondc-simulate-robot: error: " << arg << " expects numbers, got '" << text
                  << "'\n";
        return 1;
      }
    } else if (arg == "--damping") {
      a.damping = true;
    } else if (arg == "--csv") {
      a.csv = value();
    } else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a.robot.empty() && arg[0] != '-') {
      a.robot = arg;
    } else {
      std::cerr << "bondc-simulate-robot: error: unexpected argument '" << arg << "'\n" << kUsage;
      return 1;
    }
  }
  if (a.controller != "pd-gravity" && a.controller != "zero") {
    std::cerr << "bondc-simulate-robot: error: --controller must be pd-gravity or zero\n" << kUsage;
    return 1;
  }
  if (!(a.duration > 0.0) || !(a.period > 0.0)) {
    std::cerr << "bondc-simulate-robot: error: --duration and --period must be positive\n";
    return 1;
  }
  namespace r = bondc::robots;
  if (a.robot == "iiwa14") {
    return run<r::iiwa14::kDof>(a, "models/robots/iiwa14.urdf", &r::iiwa14::gravity_torques,
                                &r::iiwa14::mass_matrix);
  }
  if (a.robot == "planar_3r") {
    return run<r::planar_3r::kDof>(a, "models/robots/planar_3r.urdf",
                                   &r::planar_3r::gravity_torques, &r::planar_3r::mass_matrix);
  }
  if (a.robot == "planar_2link") {
    return run<r::planar_2link::kDof>(a, "models/robots/planar_2link.urdf",
                                      &r::planar_2link::gravity_torques,
                                      &r::planar_2link::mass_matrix);
  }
  std::cerr << "bondc-simulate-robot: error: unknown robot '" << a.robot << "'\n" << kUsage;
  return 1;
}
