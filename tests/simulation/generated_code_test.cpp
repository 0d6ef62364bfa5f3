// The bundled models' generated code: up to date with the compiler, and free
// of heap allocation in every function a simulator or controller calls.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "bg_files.h"
#include "dc_motor.h"
#include "hierarchical.h"
#include "iiwa_free.h"
#include "mass_spring_damper.h"
#include "planar_3r_swing_slider.h"
#include "planar_mass.h"
#include "quarter_car.h"
#include "rc_circuit.h"
#include "resistor_network.h"
#include "rigid_inertias.h"
#include "rlc_series.h"
#include "tank_guarded_spring.h"
#include "two_tanks.h"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Regenerates model `stem` of `models` into a scratch directory and compares
// every file bondc writes (the model's own <stem>.h and .cpp, and for a
// controller the robot and kernel files it shares and its registry entry)
// against `committed`.
void expect_up_to_date(const fs::path& models, const std::string& stem, const fs::path& committed,
                       const std::string& target, const std::string& flags = "") {
  const fs::path scratch = fs::temp_directory_path() / ("bondc_generated_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string rel = (models / (stem + ".bg")).string();
  const std::string cmd = std::string(BONDC_EXE) + " generate " + flags + rel + " -o " + scratch.string() + " 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* ext : {".h", ".cpp"}) EXPECT_TRUE(fs::exists(scratch / (stem + ext))) << stem + ext;
  for (const fs::directory_entry& e : fs::directory_iterator(scratch)) {
    const fs::path name = e.path().filename();
    EXPECT_TRUE(slurp(e.path()) == slurp(committed / name))
        << (committed / name).string() << " is stale: run `cmake --build build --target " << target << "`";
  }
  fs::remove_all(scratch);
}

// generated/models must be what this compiler writes for models/bondgraphs.
TEST(GeneratedCode, IsUpToDate) {
  const std::vector<std::string> models = bondc::testing::bg_files_in("models/bondgraphs");
  EXPECT_GE(models.size(), 10u);
  for (const std::string& stem : models)
    expect_up_to_date("models/bondgraphs", stem, "generated/models", "bondc_regenerate_models");
}

// The same for the bundled controllers, one test each (the longest
// generations: ctest spreads them over the cores).
class GeneratedController : public ::testing::TestWithParam<std::string> {};

TEST_P(GeneratedController, IsUpToDate) {
  expect_up_to_date("models/bondgraphs/controllers", GetParam(), "generated/controllers",
                    "bondc_regenerate_controllers", "--registry-entry ");
}

// The glob above is not empty by accident.
TEST(GeneratedCode, ControllersAreBundled) {
  EXPECT_GE(bondc::testing::bg_files_in("models/bondgraphs/controllers").size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Controllers, GeneratedController,
                         ::testing::ValuesIn(bondc::testing::bg_files_in("models/bondgraphs/controllers")),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

volatile double g_sink = 0.0;

template <class Model>
long allocations_in_hot_path() {
  Model m;
  const typename Model::State x = Model::initial_state();
  typename Model::Input u = Model::Input::Constant(0.5);
  typename Model::Output y, e, f;
  typename Model::PortPowers p;
  const long before = bondc::testing::allocation_count();
  double s = m.hamiltonian(0.1, x, u);
  if constexpr (Model::kIsDae) {
    typename Model::Residual r;
    typename Model::Algebraic w = Model::Algebraic::Zero();
    const typename Model::State xdot = Model::State::Zero();
    m.residual(0.1, x, xdot, w, u, r);
    m.outputs(0.1, x, xdot, w, u, y);
    m.port_variables(0.1, x, xdot, w, u, e, f);
    m.port_powers(0.1, x, xdot, w, u, p);
    s += r.sum() + m.dissipated_power(0.1, x, xdot, w, u);
  } else {
    typename Model::State xdot;
    m.derivatives(0.1, x, u, xdot);
    m.outputs(0.1, x, u, y);
    m.port_variables(0.1, x, u, e, f);
    m.port_powers(0.1, x, u, p);
    s += xdot.sum() + m.dissipated_power(0.1, x, u);
  }
  g_sink = g_sink + s + y.sum() + e.sum() + f.sum() + p.sum();
  return bondc::testing::allocation_count() - before;
}

TEST(GeneratedCode, HotPathsDoNotAllocate) {
  using namespace bondc::models;
  EXPECT_EQ(allocations_in_hot_path<DcMotor>(), 0);
  // Robots: the generated dynamics and a Cholesky solve of M(q).
  EXPECT_EQ(allocations_in_hot_path<iiwa_free>(), 0);
  EXPECT_EQ(allocations_in_hot_path<planar_3r_swing_slider>(), 0);
  EXPECT_EQ(allocations_in_hot_path<TwoMassChain>(), 0);
  EXPECT_EQ(allocations_in_hot_path<MassSpringDamper>(), 0);
  EXPECT_EQ(allocations_in_hot_path<PlanarMass>(), 0);
  EXPECT_EQ(allocations_in_hot_path<QuarterCar>(), 0);
  EXPECT_EQ(allocations_in_hot_path<RcCircuit>(), 0);
  EXPECT_EQ(allocations_in_hot_path<ResistorNetwork>(), 0);
  EXPECT_EQ(allocations_in_hot_path<RigidInertias>(), 0);
  EXPECT_EQ(allocations_in_hot_path<RlcSeries>(), 0);
  EXPECT_EQ(allocations_in_hot_path<TwoTanks>(), 0);
  EXPECT_EQ(allocations_in_hot_path<TankGuardedSpring>(), 0);
}

TEST(GeneratedCode, AllocationCounterSeesAllocations) {
  const long before = bondc::testing::allocation_count();
  auto* p = new double(1.0);
  g_sink = g_sink + *p;
  delete p;
  EXPECT_EQ(bondc::testing::allocation_count() - before, 1);
}

}  // namespace
