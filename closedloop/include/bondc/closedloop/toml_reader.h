#pragma once
/// @file
/// Reading a TOML document (a scenario, a campaign) into typed values with
/// clang-style diagnostics: every problem is reported at its file:line:col
/// (TOML syntax, wrong types, wrong units, non-finite numbers, missing
/// files, unknown keys with the closest known one). Values may be patched
/// in from other documents (scenario_loader.h's ScenarioPatch); they are
/// then reported at their place there.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <toml++/toml.h>

#include "bondc/closedloop/scenario.h"
#include "support/diagnostics.h"
#include "support/units.h"

namespace bondc::closedloop {

class TomlReader;

/// One TOML table being read: every get() names a key this table knows (so
/// that an unknown key can be reported with the closest known one), and
/// finish() reports the keys nobody asked for.
class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string section, TomlReader& reader)
      : table_(table), section_(std::move(section)), reader_(reader) {}
  const toml::node* get(const std::string& key) {
    known_.push_back(key);
    return table_.get(key);
  }
  void finish();
  const toml::table& table() const { return table_; }

 private:
  const toml::table& table_;
  std::string section_;
  TomlReader& reader_;
  std::vector<std::string> known_;
};

/// The typed reads of one document. `kind` ("scenario", "campaign") names
/// the diagnostics' codes (`scenario-wrong-type`) and the document in
/// messages; `origins` are the other files patched values come from.
class TomlReader {
 public:
  TomlReader(FileId file, SourceManager& sources, DiagnosticEngine& diags, std::string kind,
             const std::vector<FileId>& origins = {});

  /// The document, or nullopt after reporting its syntax error.
  std::optional<toml::table> parse();

  /// A position of TOML's in the file it names (the document or an origin).
  SourceRange range(const toml::source_region& r);
  /// A node of the document, or a patched value at its `where`.
  SourceRange range(const toml::node& n);
  void error(const std::string& code, SourceRange where, const std::string& message, const std::string& note = {});
  /// `kind`-what, e.g. "scenario-bad-value".
  std::string code(const char* what) const { return kind_ + "-" + what; }

  // Typed reads: each reports a wrong type or value at the value and
  // leaves `out` alone then.
  bool number(TomlTable& r, const std::string& key, const Unit& u, double& out, bool positive = false);
  bool number_node(const toml::node& n, const std::string& key, const Unit& u, double& out, bool positive = false);
  /// A number (SI) or a string quantity in any unit, converted to SI, with
  /// the string's unit; `what` names it in a message.
  bool any_quantity(const toml::node& n, const std::string& key, const std::string& what, double& out,
                    std::optional<Unit>& unit);
  bool boolean(TomlTable& r, const std::string& key, bool& out);
  bool string(TomlTable& r, const std::string& key, Located<std::string>& out);
  /// A file relative to the directory of the file that names it (the
  /// document's, or an origin's), which must exist.
  bool file(TomlTable& r, const std::string& key, Located<std::filesystem::path>& out);
  bool vec3(TomlTable& r, const std::string& key, const Unit& u, Eigen::Vector3d& out);
  /// A direction: three numbers, not all zero, normalised.
  void direction(TomlTable& r, const std::string& key, Eigen::Vector3d& out);
  /// A sub-table or array of tables by key; reports a wrong type.
  const toml::table* table(TomlTable& r, const std::string& key);
  std::vector<const toml::table*> tables(TomlTable& r, const std::string& key);
  void unknown_key(const std::string& section, const toml::key& key, const std::vector<std::string>& known);

  /// A file's directory as the command line named it (relative paths stay
  /// relative to the working directory, so messages stay short).
  std::filesystem::path dir(FileId file) const { return std::filesystem::path(sources_.path(file)).parent_path(); }
  FileId file() const { return file_; }
  SourceManager& sources() { return sources_; }

 protected:
  /// Maps `copy` and its descendants to `where` (the value's own nodes when
  /// the shapes agree, else `where` itself), for range().
  void remember(const toml::node& copy, const toml::node& where);

 private:
  const std::vector<std::uint32_t>& line_starts(FileId file);

  FileId file_;
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::string kind_;
  std::map<std::string, FileId> files_;
  std::map<FileId, std::vector<std::uint32_t>> line_starts_;
  std::map<const toml::node*, const toml::node*> patched_;
};

}  // namespace bondc::closedloop
