#include "bondc/dexterity/tasks_file.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "line_lexer.h"
#include "support/spelling.h"

namespace bondc::dexterity {

namespace {

using detail::Token;

// `a = NUMBER` or `b = NUMBER`.
void parse_threshold(const std::vector<Token>& line, TaskHierarchy& out, DiagnosticEngine& diags) {
  const Token& key = line.front();
  if (line.size() != 3 || !line[1].is("=") || line[2].kind != Token::Kind::kNumber) {
    diags.error("syntax-error", line.size() > 1 ? line[1].range : detail::end_of(line),
                "expected '" + key.text + " = NUMBER'");
    return;
  }
  const double v = line[2].number;
  if (key.text == "a") {
    if (!(v > 0.0) || !std::isfinite(v)) {
      diags.error("bad-value", line[2].range, "the mass ratio a must be positive (eq. 3.22)");
      return;
    }
    out.a = v;
  } else {
    if (!(v > 1.0) || !std::isfinite(v)) {
      diags.error("bad-value", line[2].range, "the eccentricity b must be greater than 1 (eq. 3.29)");
      return;
    }
    out.b = v;
  }
}

// `task NAME key=value...`; returns whether the task is complete.
bool parse_task(const robot::RobotModel& model, const std::vector<Token>& line, Task& task,
                DiagnosticEngine& diags) {
  if (line.size() < 2 || line[1].kind != Token::Kind::kIdentifier) {
    diags.error("syntax-error", line.size() < 2 ? detail::end_of(line) : line[1].range,
                "expected the task's name after 'task'");
    return false;
  }
  task.name = line[1].text;
  bool has_frame = false, has_priority = false, ok = true;
  for (std::size_t i = 2; i < line.size(); i += 3) {
    const Token& key = line[i];
    if (key.kind != Token::Kind::kIdentifier || i + 2 >= line.size() || !line[i + 1].is("=")) {
      diags.error("syntax-error", key.range, "expected 'KEY=VALUE' (keys: frame, parts, priority)");
      return false;
    }
    const Token& value = line[i + 2];
    if (key.text == "frame") {
      std::vector<std::string> names =
          detail::names_of(model.frames(), [](const robot::Frame& f) { return f.name; });
      const auto it = std::find(names.begin(), names.end(), value.text);
      if (value.kind != Token::Kind::kIdentifier || it == names.end()) {
        auto d = diags.error("unknown-frame", value.range,
                             "robot '" + model.name() + "' has no link or frame '" + value.text + "'");
        if (auto s = closest_spelling(value.text, names)) d.note("did you mean '" + *s + "'?");
        ok = false;
      } else {
        task.frame = static_cast<int>(it - names.begin());
      }
      has_frame = true;
    } else if (key.text == "parts") {
      if (value.text == "translation") {
        task.parts = TaskParts::kTranslation;
      } else if (value.text == "rotation") {
        task.parts = TaskParts::kRotation;
      } else if (value.text == "both") {
        task.parts = TaskParts::kBoth;
      } else {
        diags.error("bad-value", value.range, "parts is translation, rotation or both, not '" +
                                                  value.text + "'");
        ok = false;
      }
    } else if (key.text == "priority") {
      const double p = value.number;
      if (value.kind != Token::Kind::kNumber || !(p >= 1.0) || p != std::floor(p) || p > 1e6) {
        diags.error("bad-value", value.range, "priority is a positive integer, not '" + value.text + "'");
        ok = false;
      } else {
        task.priority = static_cast<int>(p);
      }
      has_priority = true;
    } else {
      diags.error("unknown-field", key.range, "unknown key '" + key.text + "'")
          .note("keys: frame, parts, priority");
      ok = false;
    }
  }
  for (const auto& [has, key] : {std::pair{has_frame, "frame"}, std::pair{has_priority, "priority"}}) {
    if (!has) {
      diags.error("missing-field", line[1].range, "task '" + task.name + "' has no " + key + "=");
      ok = false;
    }
  }
  return ok;
}

}  // namespace

std::optional<TaskHierarchy> parse_tasks(const robot::RobotModel& model, const SourceManager& sources,
                                         FileId file, DiagnosticEngine& diags) {
  const std::size_t errors_before = diags.error_count();
  TaskHierarchy out;
  std::map<std::string, SourceRange> names;
  std::map<int, SourceRange> priorities;
  for (const std::vector<Token>& line : detail::lex_lines(sources, file, diags)) {
    const Token& head = line.front();
    if (head.kind == Token::Kind::kIdentifier && (head.text == "a" || head.text == "b")) {
      parse_threshold(line, out, diags);
      continue;
    }
    if (head.kind != Token::Kind::kIdentifier || head.text != "task") {
      diags.error("syntax-error", head.range, "expected 'task', 'a' or 'b'");
      continue;
    }
    Task task;
    if (!parse_task(model, line, task, diags)) continue;
    const SourceRange where = line[1].range;
    if (auto [it, fresh] = names.emplace(task.name, where); !fresh) {
      diags.error("duplicate-task", where, "task '" + task.name + "' is defined twice")
          .note(it->second, "first defined here");
      continue;
    }
    if (auto [it, fresh] = priorities.emplace(task.priority, where); !fresh) {
      diags.error("duplicate-priority", where,
                  "two tasks with priority " + std::to_string(task.priority))
          .note(it->second, "the other one");
      continue;
    }
    out.tasks.push_back(task);
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  if (out.tasks.empty()) {
    diags.error("missing-field", SourceRange{SourceLocation{file, 0}, 0}, "the file defines no task");
    return std::nullopt;
  }
  std::stable_sort(out.tasks.begin(), out.tasks.end(),
                   [](const Task& x, const Task& y) { return x.priority < y.priority; });
  return out;
}

}  // namespace bondc::dexterity
