#include "bondc/experiments/table.h"

#include <charconv>
#include <cmath>
#include <fstream>

namespace bondc::experiments {

int Table::index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::vector<double> Table::column(std::string_view name) const {
  std::vector<double> out;
  const int i = index(name);
  if (i < 0) {
    return out;
  }
  out.reserve(rows.size());
  for (const std::vector<double>& row : rows) {
    out.push_back(row[static_cast<std::size_t>(i)]);
  }
  return out;
}

std::string format_number(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  if (std::isinf(value)) {
    return value > 0.0 ? "inf" : "-inf";
  }
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string Table::write_csv(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    return path + ": error: cannot write the file";
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    out << (i ? "," : "") << columns[i];
  }
  out << '\n';
  for (const std::vector<double>& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "") << format_number(row[i]);
    }
    out << '\n';
  }
  out.close();
  return out ? std::string() : path + ": error: writing the file failed";
}

}  // namespace bondc::experiments
