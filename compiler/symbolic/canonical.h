#pragma once
/// @file
/// A deterministic text form of GiNaC expressions. GiNaC orders the terms
/// of sums and products by hash values that depend on where the symbols'
/// type information sits in memory, which changes from run to run; bondc's
/// outputs (equation listings, generated code) must not. This printer sorts
/// the operands of every sum and product by their own canonical text.

#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace bondc::symbolic {

/// Infix text with sorted operands: "-c*p/m + F", "1/2*k*x^2".
std::string canonical_string(const GiNaC::ex& e);

/// The operands of a sum or product in canonical order.
std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e);

}  // namespace bondc::symbolic
