#pragma once
/// @file
/// Quantities written with a unit in a scenario file: "25 N/mm", "5 ms",
/// "30 deg", "0.5 kg*m^2". The unit is a product of symbols (SI, with the
/// prefixes of support/units.h) joined by '*' and '/', each with an
/// optional integer power '^n'; '/' applies to the one symbol after it.

#include <optional>
#include <string>
#include <string_view>

#include "support/units.h"

namespace bondc::closedloop {

/// The unit text's factor to SI and dimension; nullopt (with `error`) for
/// an unknown symbol or a malformed expression.
std::optional<ScaledUnit> parse_unit_text(std::string_view text, std::string& error);

/// Splits "<number> <unit>" into the number (`value`, as written) and the
/// unit; nullopt with `error` when either is missing or malformed.
std::optional<ScaledUnit> split_quantity(std::string_view text, double& value, std::string& error);

/// A quantity "<number> <unit>" in SI, checked against `expected`; nullopt
/// with `error` ("expected a quantity in N/m, not ...") otherwise.
std::optional<double> parse_quantity(std::string_view text, const Unit& expected, std::string& error);

}  // namespace bondc::closedloop
