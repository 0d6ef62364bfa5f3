#include "rtcheck/tool.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include <clang/AST/ASTConsumer.h>
#include <clang/ASTMatchers/ASTMatchFinder.h>
#include <clang/ASTMatchers/ASTMatchers.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/FrontendAction.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <clang/Lex/Lexer.h>
#include <clang/Lex/Preprocessor.h>
#include <clang/Tooling/ArgumentsAdjusters.h>
#include <clang/Tooling/CompilationDatabase.h>
#include <clang/Tooling/Tooling.h>
#include <llvm/Support/VirtualFileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include "rtcheck/entry_pattern.h"
#include "rtcheck/graph_builder.h"
#include "support/install_layout.h"

namespace bondc::rtcheck {

namespace {

using namespace clang;
using namespace clang::ast_matchers;

// Comments that start with "rtcheck:", outside system headers.
class SuppressionCollector : public CommentHandler {
 public:
  explicit SuppressionCollector(Report& report) : report_(report) {}

  bool HandleComment(Preprocessor& pp, SourceRange range) override {
    SourceManager& sm = pp.getSourceManager();
    if (sm.isInSystemHeader(range.getBegin())) return false;
    StringRef text = Lexer::getSourceText(CharSourceRange::getCharRange(range), sm, pp.getLangOpts());
    if (!text.contains("rtcheck:")) return false;
    if (std::optional<SuppressionComment> c = parse_suppression(std::string_view(text.data(), text.size()))) {
      Locator locate(sm);
      report_.add_suppression(locate(range.getBegin()), *c);
    }
    return false;
  }

 private:
  Report& report_;
};

// The functions with bodies, outside system headers, that an entry pattern
// selects.
class EntryFinder : public MatchFinder::MatchCallback {
 public:
  explicit EntryFinder(const std::vector<std::string>& patterns) : patterns_(patterns) {}

  void run(const MatchFinder::MatchResult& result) override {
    const auto* f = result.Nodes.getNodeAs<FunctionDecl>("f");
    std::string name = plain_name(*f);
    bool selected = false;
    for (const std::string& p : patterns_) selected = selected || matches_entry(p, name);
    if (!selected) return;
    if (f->isDependentContext()) {
      Locator locate(*result.SourceManager);
      templates.push_back({locate(f->getLocation()), name});
      return;
    }
    entries.push_back(f);
  }

  std::vector<const FunctionDecl*> entries;
  std::vector<TemplateEntry> templates;  // patterns, never checked themselves

 private:
  const std::vector<std::string>& patterns_;
};

class Consumer : public ASTConsumer {
 public:
  Consumer(const Options& options, Report& report, RunStats& stats, std::string file)
      : options_(options), report_(report), stats_(stats), file_(std::move(file)) {}

  void HandleTranslationUnit(ASTContext& context) override {
    if (context.getDiagnostics().hasErrorOccurred()) {
      stats_.compile_errors = true;
      return;
    }
    EntryFinder finder(options_.entries);
    MatchFinder matcher;
    matcher.addMatcher(
        functionDecl(isDefinition(), unless(isImplicit()), unless(isExpansionInSystemHeader())).bind("f"), &finder);
    matcher.matchAST(context);
    if (finder.entries.empty()) {
      stats_.files_without_entries.push_back(file_);
      stats_.template_entries.insert(stats_.template_entries.end(), finder.templates.begin(), finder.templates.end());
      return;
    }
    Locator locate(context.getSourceManager());
    GraphBuilder builder(context, locate);
    for (const FunctionDecl* f : finder.entries) builder.add_entry(*f);
    CallGraph graph = builder.build();
    stats_.entries += static_cast<int>(graph.entries.size());
    stats_.functions += static_cast<int>(graph.functions.size());
    report_.add(graph);
  }

 private:
  const Options& options_;
  Report& report_;
  RunStats& stats_;
  std::string file_;
};

class Action : public ASTFrontendAction {
 public:
  Action(const Options& options, Report& report, RunStats& stats)
      : options_(options), report_(report), stats_(stats), comments_(report) {}

  std::unique_ptr<ASTConsumer> CreateASTConsumer(CompilerInstance&, StringRef file) override {
    return std::make_unique<Consumer>(options_, report_, stats_, file.str());
  }

  bool BeginSourceFileAction(CompilerInstance& ci) override {
    ci.getPreprocessor().addCommentHandler(&comments_);
    return true;
  }

  void EndSourceFileAction() override { getCompilerInstance().getPreprocessor().removeCommentHandler(&comments_); }

 private:
  const Options& options_;
  Report& report_;
  RunStats& stats_;
  SuppressionCollector comments_;
};

class Factory : public tooling::FrontendActionFactory {
 public:
  Factory(const Options& options, Report& report, RunStats& stats) : options_(options), report_(report), stats_(stats) {}
  std::unique_ptr<FrontendAction> create() override { return std::make_unique<Action>(options_, report_, stats_); }

 private:
  const Options& options_;
  Report& report_;
  RunStats& stats_;
};

// Without a compilation database: C++20, bondc's runtime headers (found
// from this executable's location, support/install_layout.h), and Eigen as
// a system library (findings inside it are reported at the user's call).
std::vector<std::string> default_arguments() {
  return {"-xc++", "-std=c++20", "-isystem", BONDC_RTCHECK_EIGEN_DIR, "-I", runtime_include_dir().string()};
}

// One file: its own tool, file system view (so that no thread changes the
// process's working directory) and compiler output.
void check_file(const tooling::CompilationDatabase& database, const Options& options, const std::string& file,
                Report& report, RunStats& stats) {
  tooling::ClangTool tool(database, {file}, std::make_shared<PCHContainerOperations>(),
                          llvm::vfs::createPhysicalFileSystem());
  // Clang's own headers (stddef.h, ...) are found from the resource
  // directory, which the tool cannot infer from its own location.
  tool.appendArgumentsAdjuster(tooling::getInsertArgumentAdjuster(
      {"-resource-dir", BONDC_RTCHECK_RESOURCE_DIR}, tooling::ArgumentInsertPosition::BEGIN));
  if (!options.database_dir.empty())
    tool.appendArgumentsAdjuster(
        tooling::getInsertArgumentAdjuster(options.compiler_args, tooling::ArgumentInsertPosition::END));
  // Compiler warnings are not rtcheck's business; errors still stop a file.
  tool.appendArgumentsAdjuster(tooling::getInsertArgumentAdjuster("-w"));
  llvm::raw_string_ostream diagnostics(stats.compiler_output);
  auto diagnostic_options = llvm::makeIntrusiveRefCnt<DiagnosticOptions>();
  TextDiagnosticPrinter printer(diagnostics, diagnostic_options.get());
  tool.setDiagnosticConsumer(&printer);
  Factory factory(options, report, stats);
  if (tool.run(&factory) != 0) stats.compile_errors = true;
  diagnostics.flush();
}

}  // namespace

RunStats check_files(const Options& options, Report& report) {
  RunStats stats;
  std::unique_ptr<tooling::CompilationDatabase> database;
  if (!options.database_dir.empty()) {
    std::string error;
    database = tooling::CompilationDatabase::loadFromDirectory(options.database_dir, error);
    if (!database) {
      stats.database_error = error;
      return stats;
    }
    database = tooling::inferMissingCompileCommands(std::move(database));
  } else {
    std::vector<std::string> args = default_arguments();
    args.insert(args.end(), options.compiler_args.begin(), options.compiler_args.end());
    database = std::make_unique<tooling::FixedCompilationDatabase>(".", args);
  }
  const std::size_t n = options.files.size();
  std::vector<Report> reports(n);
  std::vector<RunStats> per_file(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < n;) check_file(*database, options, options.files[i], reports[i], per_file[i]);
  };
  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads(std::min<std::size_t>(jobs, n) - 1);
  for (std::thread& t : threads) t = std::thread(work);
  work();
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < n; ++i) {
    report.merge(std::move(reports[i]));
    RunStats& s = per_file[i];
    stats.entries += s.entries;
    stats.functions += s.functions;
    stats.files_without_entries.insert(stats.files_without_entries.end(), s.files_without_entries.begin(),
                                       s.files_without_entries.end());
    stats.template_entries.insert(stats.template_entries.end(), s.template_entries.begin(), s.template_entries.end());
    stats.compile_errors = stats.compile_errors || s.compile_errors;
    stats.compiler_output += s.compiler_output;
  }
  return stats;
}

}  // namespace bondc::rtcheck
