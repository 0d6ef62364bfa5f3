#pragma once
// Parses joint-coordinates and tasks files held in strings and renders the
// diagnostics as `bondc analyze` prints them.

#include <optional>
#include <sstream>
#include <string>

#include "bondc/dexterity/joint_coordinates_file.h"
#include "bondc/dexterity/tasks_file.h"
#include "support/diagnostics.h"
#include "support/source_manager.h"

namespace bondc::dexterity::test {

template <class Result>
struct Parsed {
  std::optional<Result> result;
  std::string diagnostics;  // as printed
};

inline Parsed<JointCoordinates> coordinates_from(const robot::RobotModel& model, const std::string& text,
                                                 const std::string& name = "coords.txt") {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const FileId file = sources.add(name, text);
  Parsed<JointCoordinates> p{parse_joint_coordinates(model, sources, file, diags), {}};
  std::ostringstream s;
  diags.print(s);
  p.diagnostics = s.str();
  return p;
}

inline Parsed<TaskHierarchy> tasks_from(const robot::RobotModel& model, const std::string& text,
                                        const std::string& name = "tasks.txt") {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const FileId file = sources.add(name, text);
  Parsed<TaskHierarchy> p{parse_tasks(model, sources, file, diags), {}};
  std::ostringstream s;
  diags.print(s);
  p.diagnostics = s.str();
  return p;
}

}  // namespace bondc::dexterity::test
