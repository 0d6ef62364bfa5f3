#include "bondc/closedloop/quantity.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace bondc::closedloop {

std::optional<ScaledUnit> parse_unit_text(std::string_view text, std::string& error) {
  ScaledUnit out;
  bool divide = false, expect_symbol = true;
  std::size_t i = 0;
  auto skip_space = [&] {
    while (i < text.size() && text[i] == ' ') ++i;
  };
  // "1/s": a reciprocal unit's numerator is the number 1.
  if (const std::size_t next = text.find_first_not_of(' ', 1);
      text.starts_with('1') && next != std::string_view::npos && text[next] == '/') {
    i = 1;
    expect_symbol = false;
  }
  while (true) {
    skip_space();
    if (expect_symbol) {
      const std::size_t b = i;
      while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
      if (b == i) {
        error = "expected a unit symbol in '" + std::string(text) + "'";
        return std::nullopt;
      }
      const std::string_view symbol = text.substr(b, i - b);
      std::optional<ScaledUnit> s = lookup_unit_symbol(symbol);
      if (!s) {
        error = "unknown unit '" + std::string(symbol) + "'";
        return std::nullopt;
      }
      long power = 1;
      if (i < text.size() && text[i] == '^') {
        char* end = nullptr;
        const std::string digits(text.substr(i + 1));
        power = std::strtol(digits.c_str(), &end, 10);
        if (end == digits.c_str() || power == 0 || std::labs(power) > 12) {
          error = "expected a power from -12 to 12 after '^' in '" + std::string(text) + "'";
          return std::nullopt;
        }
        i += 1 + static_cast<std::size_t>(end - digits.c_str());
      }
      if (divide) power = -power;
      out.scale *= std::pow(s->scale, static_cast<double>(power));
      out.unit = out.unit * s->unit.pow(Rational::of(power));
      expect_symbol = false;
      continue;
    }
    if (i == text.size()) return out;
    if (text[i] != '*' && text[i] != '/') {
      error = "expected '*' or '/' in '" + std::string(text) + "'";
      return std::nullopt;
    }
    divide = text[i] == '/';
    ++i;
    expect_symbol = true;
  }
}

std::optional<ScaledUnit> split_quantity(std::string_view text, double& value, std::string& error) {
  const std::string s(text);
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) {
    error = "expected a number with a unit, e.g. \"1.5 N/m\"";
    return std::nullopt;
  }
  std::string_view rest = text.substr(static_cast<std::size_t>(end - s.c_str()));
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  if (rest.empty()) {
    error = "a quantity in a string needs its unit; write a plain number for SI";
    return std::nullopt;
  }
  return parse_unit_text(rest, error);
}

std::optional<double> parse_quantity(std::string_view text, const Unit& expected, std::string& error) {
  double value = 0.0;
  std::optional<ScaledUnit> unit = split_quantity(text, value, error);
  if (!unit) {
    error += " (in " + expected.str() + ")";
    return std::nullopt;
  }
  if (!(unit->unit == expected)) {
    error = "wrong unit: '" + std::string(text) + "' is in " + unit->unit.str() + ", expected " + expected.str();
    return std::nullopt;
  }
  const double si = value * unit->scale;
  if (!std::isfinite(si)) {
    error = "the value must be finite";
    return std::nullopt;
  }
  return si;
}

}  // namespace bondc::closedloop
