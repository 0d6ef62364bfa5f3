#pragma once
/// @file
/// A campaign's results on disk, written so that nothing is lost: each
/// rank appends every finished run's row to its own file
/// (rows/rank-R.csv) with one write() as soon as the run ends, so a killed
/// campaign keeps every row it finished and `--resume` redoes only the
/// others. At the end rank 0 merges the rows by run index into
/// results.csv (identical whatever the number of ranks: the wall times and
/// ranks go to timing.csv), and writes summary.md: the aggregates per
/// dimension value, the limits, and the worst runs with the command that
/// reruns one alone.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bondc/campaign/campaign.h"

namespace bondc::campaign {

/// One finished run.
struct RunRow {
  std::size_t index = 0;
  std::string status;                 ///< "ok" or "failed"
  std::string reason;                 ///< why it failed
  std::vector<std::string> columns;   ///< the dimension columns' texts
  std::vector<double> metrics;        ///< kMetrics order
  std::vector<double> params;         ///< the limits' scale_by parameters, in limit order
  int rank = 0;
  double wall_seconds = 0.0;
};

/// The rows file's header for `c`.
std::string rows_header(const Campaign& c);

/// The columns of results.csv and the rows files that are no dimension's
/// nor a limit's parameter (param_NAME): the run index and status, the
/// metrics, the rows files' rank and wall time, and the reason. No
/// dimension may take one of these names.
std::vector<std::string> own_columns();

/// Appends rows to dir/rows/rank-<rank>.csv, one write() per row.
class RowWriter {
 public:
  RowWriter(const Campaign& c, const std::filesystem::path& dir, int rank);
  ~RowWriter();
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;
  /// False (and error() set) when the file cannot be written.
  bool append(const RunRow& row);
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string path_, error_;
};

/// Every complete row under dir/rows (a line cut off by a kill is
/// ignored), by run index; the first of two rows of one index wins.
std::map<std::size_t, RunRow> read_rows(const Campaign& c, const std::filesystem::path& dir);

/// Writes results.csv, timing.csv and summary.md into `dir` from `rows`
/// (every run of the campaign); `rerun` is the command line that reruns
/// one run alone, without the index ("bondc campaign FILE --run").
/// Returns the exit status: 0 when every run finished and every limit
/// holds, 1 otherwise; `report` gets the lines for the terminal, `error` a
/// file that could not be written.
int write_results(const Campaign& c, const std::filesystem::path& dir, const std::map<std::size_t, RunRow>& rows,
                  int ranks, const std::string& rerun, std::string& report, std::string& error);

}  // namespace bondc::campaign
