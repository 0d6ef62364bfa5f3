#include "driver/shared_object.h"

#include <dlfcn.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "driver/model_cache.h"
#include "support/install_layout.h"

extern char** environ;

namespace bondc {
namespace fs = std::filesystem;

namespace {

// Starts the compiler; the pid, or -1.
pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  return posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) == 0 ? pid : -1;
}

bool succeeded(pid_t pid) {
  int status = 0;
  return pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// One translation unit of a request: compiled into `object` unless the
// cache already holds it (`compile` false, `object` then in the cache).
struct Unit {
  fs::path source, object;
  ModelCacheKey key;
  bool compile = true;
};

// The request's files that `text` includes (`#include "NAME"`), directly or
// through each other, as "name\ntext\n" in name order: what an object
// depends on besides the runtime headers, which are in the identities.
// Generated code includes by literal quoted names only.
std::string included_files(const std::string& text, const std::map<std::string, const std::string*>& files) {
  std::set<std::string> seen;
  std::vector<const std::string*> pending{&text};
  while (!pending.empty()) {
    const std::string& t = *pending.back();
    pending.pop_back();
    for (std::size_t at = t.find("#include \""); at != std::string::npos; at = t.find("#include \"", at + 1)) {
      const std::size_t open = at + 10, close = t.find('"', open);
      if (close == std::string::npos) break;
      const std::string name = t.substr(open, close - open);
      const auto it = files.find(name);
      if (it != files.end() && seen.insert(name).second) pending.push_back(it->second);
    }
  }
  std::string out;
  for (const std::string& name : seen) out += name + "\n" + *files.at(name) + "\n";
  return out;
}

// Compiles the units that need it, as many at a time as there are cores (a
// controller's first build is half a dozen files), storing each object
// that compiled in the cache as soon as it has (a failure elsewhere loses
// none of them), then links them all.
bool compile_and_link(const std::vector<std::string>& flags, std::vector<Unit>& units, const fs::path& so,
                      const std::optional<fs::path>& cache) {
  const std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::pair<pid_t, Unit*>> running;
  bool ok = true;
  auto finish = [&](std::pair<pid_t, Unit*> job) {
    if (!succeeded(job.first)) {
      ok = false;
      return;
    }
    if (cache) job.second->object = store_cached(*cache, job.second->key, job.second->object);
  };
  for (Unit& unit : units) {
    if (!unit.compile) continue;
    if (running.size() == jobs) {
      finish(running.front());
      running.erase(running.begin());
    }
    std::vector<std::string> argv = flags;
    argv.insert(argv.end(), {"-c", unit.source.string(), "-o", unit.object.string()});
    running.emplace_back(spawn(argv), &unit);
  }
  for (const auto& job : running) finish(job);
  std::vector<std::string> link = flags;
  for (const Unit& unit : units) link.push_back(unit.object.string());
  link.insert(link.end(), {"-o", so.string()});
  return ok && succeeded(spawn(link));
}

}  // namespace

SharedLibrary::SharedLibrary(const fs::path& path) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    error_ = why ? why : "dlopen failed";
  }
}

SharedLibrary::~SharedLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* SharedLibrary::symbol(const std::string& name) const {
  return handle_ != nullptr ? dlsym(handle_, name.c_str()) : nullptr;
}

std::unique_ptr<SharedLibrary> load_compiled(const SharedObjectRequest& request, std::string& error) {
  const fs::path runtime_include = runtime_include_dir();
  std::error_code exists_ec;
  if (!fs::is_regular_file(runtime_include / "bondc" / "sim" / "model_abi.h", exists_ec)) {
    error = "no runtime headers at '" + runtime_include.string() +
            "' (bondc finds them in ../include from its own directory, as installed)";
    return nullptr;
  }
  const char* cxx = std::getenv("CXX");
  const std::vector<std::string> flags = {cxx && *cxx ? cxx : "c++", "-std=c++17", "-O2", "-shared", "-fPIC", "-w",
                                          "-isystem", BONDC_EIGEN_INCLUDE, "-I", runtime_include.string()};
  std::string command, sources;
  for (const std::string& f : flags) command += f + " ";
  std::map<std::string, const std::string*> texts;
  for (const auto& [name, text] : request.files) {
    sources += name + "\n" + text + "\n";
    texts[name] = &text;
  }
  const std::string identities =
      executable_identity(flags[0]) + "\n" + file_identity(runtime_include / "bondc") +
      file_identity(fs::path(BONDC_EIGEN_INCLUDE) / "Eigen" / "src" / "Core" / "util" / "Macros.h");
  const ModelCacheKey key = model_cache_key(sources, command, identities);
  auto load = [&](const fs::path& so) -> std::unique_ptr<SharedLibrary> {
    auto lib = std::make_unique<SharedLibrary>(so);
    if (lib->valid()) return lib;
    error = "cannot load the compiled " + request.purpose + " object: " + lib->error();
    return nullptr;
  };
  const std::optional<fs::path> cache = request.no_cache ? std::nullopt : model_cache_dir();
  if (std::optional<fs::path> cached = cache ? find_cached(*cache, key, "model.so") : std::nullopt)
    return load(*cached);
  const fs::path dir = fs::temp_directory_path() / ("bondc-" + request.purpose + "-" + std::to_string(::getpid()));
  fs::create_directories(dir, exists_ec);
  std::vector<std::string> argv = flags;
  argv.insert(argv.end(), {"-I", dir.string()});
  std::vector<Unit> units;
  for (const auto& [name, text] : request.files) {
    std::ofstream(dir / name) << text;
    if (name.size() <= 4 || name.compare(name.size() - 4, 4, ".cpp") != 0) continue;
    Unit unit;
    unit.source = dir / name;
    unit.object = fs::path(unit.source).replace_extension(".o");
    // The object's own key: its text and the request's headers it includes,
    // so a robot's shared code is compiled once for all its controllers.
    unit.key = model_cache_key(name + "\n" + text + "\n" + included_files(text, texts), command + "-c", identities);
    if (std::optional<fs::path> cached = cache ? find_cached(*cache, unit.key, unit.object.filename().string())
                                               : std::nullopt) {
      unit.object = *cached;
      unit.compile = false;
    }
    units.push_back(std::move(unit));
  }
  if (request.on_compile) request.on_compile();
  if (!compile_and_link(argv, units, dir / "model.so", cache)) {
    error = "compiling the generated code failed (kept in " + dir.string() + ")";
    return nullptr;
  }
  const fs::path so = cache ? store_cached(*cache, key, dir / "model.so") : dir / "model.so";
  std::unique_ptr<SharedLibrary> lib = load(so);
  std::error_code removed;
  fs::remove_all(dir, removed);
  return lib;
}

}  // namespace bondc
