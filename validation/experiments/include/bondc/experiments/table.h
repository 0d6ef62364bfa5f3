#pragma once
/// @file
/// A numeric table with named columns, written as CSV with shortest
/// round-trip number formatting (std::to_chars), so that equal runs give
/// byte-identical files.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bondc::experiments {

/// Rows of doubles under named columns.
struct Table {
  /// Column names.
  std::vector<std::string> columns;
  /// Rows, each columns.size() long.
  std::vector<std::vector<double>> rows;

  /// Index of column `name`, or -1.
  [[nodiscard]] int index(std::string_view name) const noexcept;
  /// The values of column `name` (empty when there is none).
  [[nodiscard]] std::vector<double> column(std::string_view name) const;
  /// Writes the CSV. Returns an empty string or an error naming the file.
  [[nodiscard]] std::string write_csv(const std::string& path) const;
};

/// Shortest text that reads back as `value` ("nan", "inf", "-inf" for the
/// non-finite values).
[[nodiscard]] std::string format_number(double value);

}  // namespace bondc::experiments
