#include "parse/module_loader.h"

#include <filesystem>
#include <map>
#include <system_error>

namespace bondc {
namespace {

namespace fs = std::filesystem;

std::string identity_of(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

class Loader {
 public:
  Loader(SourceManager& sources, DiagnosticEngine& diags, const ParseLimits& limits)
      : sources_(sources), diags_(diags), limits_(limits) {}

  // Parses an already loaded file and follows its imports depth-first.
  int visit(FileId file, const std::string& identity) {
    state_[identity] = kInProgress;
    stack_.push_back({identity, {}});
    ast::Module module = parse_module(sources_, file, diags_, limits_);
    fs::path dir = fs::path(sources_.path(file)).parent_path();
    for (const ast::Import& imp : module.imports) {
      if (diags_.limit_reached()) break;
      stack_.back().via = imp.range;
      std::string path = (dir / imp.path).lexically_normal().string();
      std::string id = identity_of(path);
      auto it = state_.find(id);
      if (it != state_.end() && it->second == kInProgress) {
        report_cycle(imp, id);
        continue;
      }
      if (it != state_.end()) continue;  // already loaded: imported twice is fine
      std::string error;
      std::optional<FileId> imported = sources_.load(path, error);
      if (!imported) {
        diags_.error("import-not-found", imp.range, "cannot open imported file '" + imp.path + "': " + error)
            .note("import paths are relative to the importing file, here '" + path + "'");
        state_[id] = kDone;
        continue;
      }
      visit(*imported, id);
    }
    stack_.pop_back();
    state_[identity] = kDone;
    program_.modules.push_back(std::move(module));
    return static_cast<int>(program_.modules.size() - 1);
  }

  LoadedProgram take() { return std::move(program_); }

 private:
  void report_cycle(const ast::Import& imp, const std::string& target) {
    auto diag = diags_.error("import-cycle", imp.range,
                             "circular import: '" + imp.path + "' is already being imported");
    bool in_cycle = false;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {  // the last frame is this import
      const Frame& f = stack_[i];
      if (f.identity == target) in_cycle = true;
      if (in_cycle) diag.note(f.via, "part of the cycle: imported here");
    }
    diag.note("break the cycle by moving the shared models into a file that both import");
  }

  enum State { kInProgress, kDone };
  struct Frame {
    std::string identity;
    SourceRange via;  // the import being followed from this file
  };
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  ParseLimits limits_;
  std::map<std::string, State> state_;
  std::vector<Frame> stack_;
  LoadedProgram program_;
};

}  // namespace

LoadedProgram load_program(const std::string& path, SourceManager& sources, DiagnosticEngine& diags,
                           const ParseLimits& limits) {
  std::string error;
  std::optional<FileId> file = sources.load(path, error);
  if (!file) {
    diags.error("file-not-found", {}, "cannot open '" + path + "': " + error);
    return {};
  }
  Loader loader(sources, diags, limits);
  int root = loader.visit(*file, identity_of(path));
  LoadedProgram program = loader.take();
  program.root = root;
  return program;
}

LoadedProgram load_program_from_text(const std::string& display_path, std::string text,
                                     SourceManager& sources, DiagnosticEngine& diags,
                                     const ParseLimits& limits) {
  FileId file = sources.add(display_path, std::move(text));
  Loader loader(sources, diags, limits);
  int root = loader.visit(file, identity_of(display_path));
  LoadedProgram program = loader.take();
  program.root = root;
  return program;
}

}  // namespace bondc
