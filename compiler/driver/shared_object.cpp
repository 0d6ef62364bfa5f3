#include "driver/shared_object.h"

#include <dlfcn.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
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

// Compiles each source to an object, as many at a time as there are cores
// (a controller's first build is half a dozen files), then links them.
bool compile_and_link(const std::vector<std::string>& flags, const std::vector<fs::path>& sources,
                      const fs::path& so) {
  const std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  std::vector<pid_t> running;
  std::vector<std::string> link = flags;
  bool ok = true;
  for (const fs::path& source : sources) {
    if (running.size() == jobs) {
      ok = succeeded(running.front()) && ok;
      running.erase(running.begin());
    }
    std::vector<std::string> argv = flags;
    const fs::path object = fs::path(source).replace_extension(".o");
    argv.insert(argv.end(), {"-c", source.string(), "-o", object.string()});
    running.push_back(spawn(argv));
    link.push_back(object.string());
  }
  for (pid_t pid : running) ok = succeeded(pid) && ok;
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
  for (const auto& [name, text] : request.files) sources += name + "\n" + text + "\n";
  const ModelCacheKey key = model_cache_key(
      sources, command,
      executable_identity(flags[0]) + "\n" + file_identity(runtime_include / "bondc") +
          file_identity(fs::path(BONDC_EIGEN_INCLUDE) / "Eigen" / "src" / "Core" / "util" / "Macros.h"));
  auto load = [&](const fs::path& so) -> std::unique_ptr<SharedLibrary> {
    auto lib = std::make_unique<SharedLibrary>(so);
    if (lib->valid()) return lib;
    error = "cannot load the compiled " + request.purpose + " object: " + lib->error();
    return nullptr;
  };
  const std::optional<fs::path> cache = request.no_cache ? std::nullopt : model_cache_dir();
  if (std::optional<fs::path> cached = cache ? find_cached_model(*cache, key) : std::nullopt) return load(*cached);
  const fs::path dir = fs::temp_directory_path() / ("bondc-" + request.purpose + "-" + std::to_string(::getpid()));
  fs::create_directories(dir, exists_ec);
  std::vector<std::string> argv = flags;
  argv.insert(argv.end(), {"-I", dir.string()});
  std::vector<fs::path> units;
  for (const auto& [name, text] : request.files) {
    std::ofstream(dir / name) << text;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".cpp") == 0) units.push_back(dir / name);
  }
  if (request.on_compile) request.on_compile();
  if (!compile_and_link(argv, units, dir / "model.so")) {
    error = "compiling the generated code failed (kept in " + dir.string() + ")";
    return nullptr;
  }
  const fs::path so = cache ? store_cached_model(*cache, key, dir / "model.so") : dir / "model.so";
  std::unique_ptr<SharedLibrary> lib = load(so);
  std::error_code removed;
  fs::remove_all(dir, removed);
  return lib;
}

}  // namespace bondc
