// A runtime witness of every `passive` verdict on the bundled models: the
// model is simulated (`bondc simulate`: generated code and SUNDIALS) with
// random bounded inputs, and at every output row the energy it stores has
// grown by no more than the energy supplied at its ports,
//
//   H(t) - H(0) <= integral over [0, t] of P_in + 1e-9 of the energy scale
//
// (the scale: the largest |H|, supplied or dissipated energy of the run).
// The solver runs at rtol 1e-12 so that its own error stays below that (at
// 1e-10 the undamped planar_3r_swing drifts by 1.2e-9 of its energy in 2 s).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "test_support.h"

namespace bondc::testing {
namespace {

std::string run(const std::string& args) {
  std::string cmd = std::string("cd '") + BONDC_SOURCE_DIR + "' && '" + BONDC_EXE + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  if (!p) return out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

std::vector<std::string> all_models() {
  std::vector<std::string> out;
  for (const std::string& m : bundled_models()) out.push_back("models/bondgraphs/" + m + ".bg");
  for (const std::string& m : bg_files_in("tests/passivity")) out.push_back("tests/passivity/" + m + ".bg");
  return out;
}

// A fixed seed per model (FNV-1a of its path), so that the run is reproducible.
std::uint64_t seed_of(const std::string& path) {
  std::uint64_t h = 1469598103934665603ull;
  for (char ch : path) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  return h;
}

class PassiveModelWitness : public ::testing::TestWithParam<std::string> {};

TEST_P(PassiveModelWitness, StoredEnergyGrowsByNoMoreThanTheSupply) {
  const std::string path = GetParam();
  std::ifstream in(std::string(BONDC_SOURCE_DIR) + "/" + path);
  std::stringstream text;
  text << in.rdbuf();
  auto c = compile(text.str(), Stage::kPassivity, std::string(BONDC_SOURCE_DIR) + "/" + path);
  if (!c->ok() || !c->passivity || c->passivity->verdict != passivity::Verdict::kPassive)
    GTEST_SKIP() << "verdict not `passive`: only those are witnessed here";
  for (const ir::Element& el : c->graph->elements)
    if (el.controller != ir::ControllerKind::kNone)
      GTEST_SKIP() << "controller elements: `bondc simulate` does not run them (they run in closed loop on the "
                      "Simbody robot, `bondc experiment`)";

  // Two sines per input, amplitude up to 1 (SI), 0.5 to 10 rad/s.
  std::mt19937_64 rng(seed_of(path));
  std::uniform_real_distribution<double> amplitude(-1.0, 1.0), omega(0.5, 10.0), phase(0.0, 6.28);
  std::string args = "simulate '" + path + "' --t-end 2 --dt-out 0.01 --rtol 1e-12 --atol 1e-14";
  for (const ir::Input& u : c->graph->inputs) {
    char expr[256];
    std::snprintf(expr, sizeof expr, "%.6g*sin(%.6g*t+%.6g)+%.6g*sin(%.6g*t)", amplitude(rng), omega(rng),
                  phase(rng), amplitude(rng), omega(rng));
    args += " --input '" + u.name + "=" + expr + "'";
  }
  const std::string csv = (std::filesystem::temp_directory_path() / ("witness-" + test_name(path) + ".csv")).string();
  std::string out = run(args + " --out '" + csv + "'");
  ASSERT_NE(out.find("energy balance"), std::string::npos) << args << "\n" << out;

  std::ifstream rows(csv);
  std::string header;
  std::getline(rows, header);
  std::vector<std::string> names;
  for (std::stringstream s(header); std::getline(s, names.emplace_back(), ',');) {
  }
  names.pop_back();
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t H = column("H"), supplied = column("E_supplied"), dissipated = column("E_dissipated");
  ASSERT_LT(std::max({H, supplied, dissipated}), names.size()) << header;
  std::vector<std::array<double, 3>> table;
  for (std::string line; std::getline(rows, line);) {
    std::vector<double> v;
    for (std::stringstream s(line); std::getline(s, header, ',');) v.push_back(std::stod(header));
    ASSERT_EQ(v.size(), names.size()) << line;
    table.push_back({v[H], v[supplied], v[dissipated]});
  }
  std::filesystem::remove(csv);
  ASSERT_GT(table.size(), 100u) << out;
  double scale = 0.0;
  for (const auto& r : table) scale = std::max({scale, std::abs(r[0]), std::abs(r[1]), std::abs(r[2])});
  for (std::size_t k = 0; k < table.size(); ++k)
    ASSERT_LE(table[k][0] - table[0][0], table[k][1] + 1e-9 * scale)
        << "row " << k << ": H - H(0) exceeds the supplied energy (scale " << scale << " J)\n" << args;
}

INSTANTIATE_TEST_SUITE_P(Models, PassiveModelWitness, ::testing::ValuesIn(all_models()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string name = p.param.substr(0, p.param.size() - 3);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace bondc::testing
