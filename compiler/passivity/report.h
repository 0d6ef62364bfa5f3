#pragma once
/// @file
/// The result of passivity verification: a verdict with respect to the
/// model's external ports, one line per check, and the findings, which are
/// diagnostics (severity, code, source range, message, notes) printed the
/// way the compiler's own are.
///
/// Finding codes (every one has a golden test under tests/passivity/):
///   warnings, each an obstacle that makes the verdict not-proved:
///     passivity-power-continuity      Psi + Psi^T != 0 (the Dirac structure)
///     passivity-ph-form               J not skew, or [R P; P^T S] not PSD
///                                     although every resistor is dissipative
///     passivity-negative-resistance   a resistor shown to supply energy (a
///                                     counterexample: a parameter value or a
///                                     trial value of its port variable)
///     passivity-unproved-dissipation  a resistor's e*f >= 0 not shown
///     passivity-indefinite-storage    a quadratic energy can be indefinite
///     passivity-unbounded-storage     an energy not shown bounded below
///     passivity-modulated-storage     H depends on a signal, no guard
///     passivity-state-modulated-source a source computed from states
///   notes, which do not block:
///     passivity-guarded-storage       a modulation paid from an energy tank
///     passivity-unneeded-guard        a tank on a storage nothing modulates
///     passivity-energy-budget         the energy bound an EnergyBudget states

#include <string>
#include <vector>

#include "passivity/modulation.h"
#include "support/diagnostics.h"

namespace bondc::passivity {

enum class Verdict {
  kPassive,           ///< proved
  kPassiveWithGuard,  ///< proved, given the energy tanks the generated code contains
  kNotProved,
};
const char* verdict_name(Verdict v);  ///< "passive", "passive-with-guard", "not-proved"

enum class Status {
  kProved,
  kGuarded,   ///< holds with an energy tank
  kImplied,   ///< follows from the other checks (the pH matrix test)
  kNotProved,
  kNotApplicable,  ///< no pH matrix form (a nonlinear resistor, derivative causality)
};
const char* status_name(Status s);  ///< "proved", "guarded", "implied", "not-proved", "n/a"

struct Check {
  enum class Subject { kPowerContinuity, kPhForm, kSource, kStorage, kResistor };
  Subject subject;
  int element = -1;  ///< the source, storage or resistor; -1 for the structure
  Status status = Status::kProved;
  std::string detail;  ///< how it was shown, or what is missing
};
const char* subject_name(Check::Subject s);  ///< "power-continuity", "ph-form", "source", ...

/// A modulated storage paid for by an energy tank.
struct GuardedStorage {
  int element = -1;
  int guard = -1;  ///< index into Graph::guards
  std::vector<Modulation> modulations;
};

struct Report {
  Verdict verdict = Verdict::kPassive;
  /// The environment's ports, as indices into Equations::ports: top-level
  /// ports and the sources that read no state.
  std::vector<int> ports;
  std::vector<Check> checks;
  std::vector<Diagnostic> findings;
  std::vector<GuardedStorage> guarded;

  /// Adds an obstacle (a warning) or a remark (a note) and returns it for
  /// notes to be attached.
  Diagnostic& obstacle(std::string code, SourceRange range, std::string message);
  Diagnostic& remark(std::string code, SourceRange range, std::string message);
  std::size_t obstacle_count() const;
};

/// Appends a note to a finding.
void add_note(Diagnostic& d, SourceRange range, std::string message);
inline void add_note(Diagnostic& d, std::string message) { add_note(d, SourceRange{}, std::move(message)); }

}  // namespace bondc::passivity
