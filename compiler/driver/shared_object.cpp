#include "driver/shared_object.h"

#include <dlfcn.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "driver/model_cache.h"
#include "support/install_layout.h"

extern char** environ;

namespace bondc {
namespace fs = std::filesystem;

namespace {

int run_compiler(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
  const std::optional<fs::path> cache = request.no_cache ? std::nullopt : model_cache_dir();
  if (std::optional<fs::path> cached = cache ? find_cached_model(*cache, key) : std::nullopt) {
    auto lib = std::make_unique<SharedLibrary>(*cached);
    if (!lib->valid()) error = "cannot load the compiled " + request.purpose + " object: " + lib->error();
    return lib->valid() ? std::move(lib) : nullptr;
  }
  const fs::path dir = fs::temp_directory_path() / ("bondc-" + request.purpose + "-" + std::to_string(::getpid()));
  fs::create_directories(dir, exists_ec);
  std::vector<std::string> argv = flags;
  argv.insert(argv.end(), {"-I", dir.string()});
  for (const auto& [name, text] : request.files) {
    std::ofstream(dir / name) << text;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".cpp") == 0) argv.push_back((dir / name).string());
  }
  argv.insert(argv.end(), {"-o", (dir / "model.so").string()});
  if (request.on_compile) request.on_compile();
  if (run_compiler(argv) != 0) {
    error = "compiling the generated code failed (kept in " + dir.string() + ")";
    return nullptr;
  }
  const fs::path so = cache ? store_cached_model(*cache, key, dir / "model.so") : dir / "model.so";
  auto lib = std::make_unique<SharedLibrary>(so);
  std::error_code removed;
  fs::remove_all(dir, removed);
  if (!lib->valid()) error = "cannot load the compiled " + request.purpose + " object: " + lib->error();
  return lib->valid() ? std::move(lib) : nullptr;
}

}  // namespace bondc
