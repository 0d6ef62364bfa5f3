#pragma once
// A generated model simulated by bondc's simulator, its CSV read back as
// rows of numbers (t, the states, ..., as simulate() writes them), for tests
// that compare trajectories.

#include <sstream>
#include <string>
#include <vector>

#include "bondc/simulate/simulator.h"

namespace bondc::testing {

/// Runs `model` with `options` (no inputs) and returns the data rows; `error`
/// gets the simulator's message when it fails (the rows up to then are kept).
inline std::vector<std::vector<double>> simulated_rows(const bondc_model_abi& model,
                                                       const simulate::SimulationOptions& options,
                                                       std::string& error) {
  std::ostringstream csv;
  const simulate::SimulationResult result = simulate::simulate(model, options, {}, csv);
  error = result.ok ? std::string() : result.error;
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace bondc::testing
