#pragma once
/// @file
/// The GiNaC symbols of one model: a real symbol per parameter, input,
/// state component and the time, with the C++-friendly name the equations
/// and the generated code use ("front.spring.x" -> "front_spring_x",
/// component k of a vector state -> "mass_p_k").

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "ir/graph.h"

namespace bondc::symbolic {

/// A dotted IR name as an identifier: dots become underscores.
std::string identifier(const std::string& qualified);

class Symbols {
 public:
  explicit Symbols(const ir::Graph& graph);

  const GiNaC::realsymbol& time() const { return t_; }
  const GiNaC::realsymbol& param(int index) const { return params_[std::size_t(index)]; }
  const GiNaC::realsymbol& input(int index) const { return inputs_[std::size_t(index)]; }
  /// Component `k` of the state of storage element `element`.
  const GiNaC::realsymbol& state(int element, int k) const {
    return states_[std::size_t(state_offset_[std::size_t(element)] + k)];
  }
  /// Index of the first state component of `element` in state order, -1 if
  /// it has no state. States are numbered in element declaration order.
  int state_offset(int element) const { return state_offset_[std::size_t(element)]; }
  int state_count() const { return static_cast<int>(states_.size()); }
  const GiNaC::realsymbol& state_at(int i) const { return states_[std::size_t(i)]; }
  /// Element owning state component `i`, and the component within it.
  int state_element(int i) const { return state_element_[std::size_t(i)]; }

 private:
  GiNaC::realsymbol t_{"t"};
  std::vector<GiNaC::realsymbol> params_;
  std::vector<GiNaC::realsymbol> inputs_;
  std::vector<GiNaC::realsymbol> states_;
  std::vector<int> state_offset_;
  std::vector<int> state_element_;
};

}  // namespace bondc::symbolic
