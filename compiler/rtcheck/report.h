#pragma once
/// @file
/// What rtcheck prints: the findings of every translation unit, minus the
/// suppressed ones, clang style, then the unverified calls and a summary.

#include <map>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rtcheck/analysis.h"
#include "rtcheck/suppression.h"

namespace bondc::rtcheck {

/// Counts for the summary line and the exit code.
struct Summary {
  int errors = 0;
  int warnings = 0;
  int unverified = 0;
  int suppressed = 0;
};

/// Collects results over translation units; a header seen by several of
/// them reports each finding once.
class Report {
 public:
  /// The analysed graph of one translation unit: its findings and its
  /// unverified calls.
  void add(const CallGraph& graph);

  /// Adds what `other` collected (another file's report), after this one's.
  void merge(Report&& other);

  /// A comment that starts with "rtcheck:" at `where`.
  void add_suppression(const Location& where, const SuppressionComment& comment);

  /// Prints everything to `out`; `functions` and `entries` go into the
  /// summary line.
  Summary print(std::ostream& out, int entries, int functions) const;

 private:
  bool suppressed(const Finding& f) const;

  std::vector<Finding> findings_;
  std::set<std::pair<Location, Category>> finding_sites_;
  std::vector<Unverified> unverified_;
  std::set<std::string> unverified_keys_;
  std::map<std::pair<std::string, unsigned>, Suppression> suppressions_;  // (file, line)
  std::map<Location, std::string> malformed_;
};

}  // namespace bondc::rtcheck
