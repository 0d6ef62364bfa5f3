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

// Runs `parse(model, sources, file, diags)` on `text` held as file `name`.
template <class Result, class Parser>
Parsed<Result> parse_text(const robot::RobotModel& model, const std::string& text, const std::string& name,
                          Parser parse) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const FileId file = sources.add(name, text);
  Parsed<Result> p{parse(model, sources, file, diags), {}};
  std::ostringstream s;
  diags.print(s);
  p.diagnostics = s.str();
  return p;
}

inline Parsed<JointCoordinates> coordinates_from(const robot::RobotModel& model, const std::string& text,
                                                 const std::string& name = "coords.txt") {
  return parse_text<JointCoordinates>(model, text, name, parse_joint_coordinates);
}

inline Parsed<TaskHierarchy> tasks_from(const robot::RobotModel& model, const std::string& text,
                                        const std::string& name = "tasks.txt") {
  return parse_text<TaskHierarchy>(model, text, name, parse_tasks);
}

}  // namespace bondc::dexterity::test
