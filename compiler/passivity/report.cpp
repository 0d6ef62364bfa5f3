#include "passivity/report.h"

#include <algorithm>

namespace bondc::passivity {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kPassive: return "passive";
    case Verdict::kPassiveWithGuard: return "passive-with-guard";
    case Verdict::kNotProved: return "not-proved";
  }
  return "not-proved";
}

const char* status_name(Status s) {
  switch (s) {
    case Status::kProved: return "proved";
    case Status::kGuarded: return "guarded";
    case Status::kImplied: return "implied";
    case Status::kNotProved: return "not-proved";
    case Status::kNotApplicable: return "n/a";
  }
  return "not-proved";
}

const char* subject_name(Check::Subject s) {
  switch (s) {
    case Check::Subject::kPowerContinuity: return "power-continuity";
    case Check::Subject::kPhForm: return "ph-form";
    case Check::Subject::kSource: return "source";
    case Check::Subject::kStorage: return "storage";
    case Check::Subject::kResistor: return "resistor";
  }
  return "check";
}

Diagnostic& Report::obstacle(std::string code, SourceRange range, std::string message) {
  findings.push_back({Severity::Warning, std::move(code), range, std::move(message), {}});
  return findings.back();
}

Diagnostic& Report::remark(std::string code, SourceRange range, std::string message) {
  findings.push_back({Severity::Note, std::move(code), range, std::move(message), {}});
  return findings.back();
}

std::size_t Report::obstacle_count() const {
  return static_cast<std::size_t>(std::count_if(findings.begin(), findings.end(),
                                                [](const Diagnostic& d) { return d.severity == Severity::Warning; }));
}

void add_note(Diagnostic& d, SourceRange range, std::string message) { d.notes.push_back({range, std::move(message)}); }

}  // namespace bondc::passivity
