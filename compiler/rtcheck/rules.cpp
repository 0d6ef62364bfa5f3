#include "rtcheck/rules.h"

#include <algorithm>
#include <array>
#include <utility>

namespace bondc::rtcheck {

namespace {

struct Named {
  std::string_view name;
  Verdict verdict;
};

constexpr Verdict hazard(Category c, std::string_view reason) { return {Verdict::kHazard, c, reason}; }
constexpr Verdict kPure{Verdict::kPure, Category::kHeap, ""};

constexpr Verdict kCHeap = hazard(Category::kHeap, "C heap");
constexpr Verdict kWaits = hazard(Category::kBlocking, "waits");
constexpr Verdict kKernel = hazard(Category::kBlocking, "may enter the kernel");
constexpr Verdict kSleeps = hazard(Category::kBlocking, "sleeps");
constexpr Verdict kThread = hazard(Category::kBlocking, "thread management");
constexpr Verdict kSyscall = hazard(Category::kBlocking, "system call");
constexpr Verdict kFileIo = hazard(Category::kBlocking, "file I/O");
constexpr Verdict kFormatted = hazard(Category::kBlocking, "printf family");
constexpr Verdict kStreamIo = hazard(Category::kBlocking, "stream I/O");
constexpr Verdict kStringStream = hazard(Category::kHeap, "string stream");
constexpr Verdict kLock = hazard(Category::kBlocking, "lock");
constexpr Verdict kThrows = hazard(Category::kException, "throws");

// C and POSIX functions (looked up without a leading "std::", which only
// re-exports them).
constexpr std::array kCFunctions = std::to_array<Named>({
    {"malloc", kCHeap}, {"calloc", kCHeap}, {"realloc", kCHeap}, {"reallocarray", kCHeap},
    {"free", kCHeap}, {"aligned_alloc", kCHeap}, {"posix_memalign", kCHeap}, {"memalign", kCHeap},
    {"valloc", kCHeap}, {"pvalloc", kCHeap}, {"strdup", kCHeap}, {"strndup", kCHeap},

    {"pthread_mutex_lock", kWaits}, {"pthread_mutex_timedlock", kWaits}, {"pthread_mutex_clocklock", kWaits},
    {"pthread_rwlock_rdlock", kWaits}, {"pthread_rwlock_wrlock", kWaits},
    {"pthread_rwlock_timedrdlock", kWaits}, {"pthread_rwlock_timedwrlock", kWaits},
    {"pthread_rwlock_clockrdlock", kWaits}, {"pthread_rwlock_clockwrlock", kWaits},
    {"pthread_spin_lock", kWaits}, {"pthread_cond_wait", kWaits}, {"pthread_cond_timedwait", kWaits},
    {"pthread_cond_clockwait", kWaits}, {"sem_wait", kWaits}, {"sem_timedwait", kWaits},
    {"sem_clockwait", kWaits}, {"pthread_join", kWaits},
    {"pthread_mutex_unlock", kKernel}, {"pthread_rwlock_unlock", kKernel}, {"pthread_cond_signal", kKernel},
    {"pthread_cond_broadcast", kKernel}, {"sem_post", kKernel},
    {"pthread_create", kThread}, {"pthread_detach", kThread},
    {"sleep", kSleeps}, {"usleep", kSleeps}, {"nanosleep", kSleeps}, {"clock_nanosleep", kSleeps},
    {"sched_yield", kSleeps},

    {"open", kSyscall}, {"openat", kSyscall}, {"creat", kSyscall}, {"close", kSyscall}, {"read", kSyscall},
    {"write", kSyscall}, {"pread", kSyscall}, {"pwrite", kSyscall}, {"readv", kSyscall}, {"writev", kSyscall},
    {"lseek", kSyscall}, {"fsync", kSyscall}, {"fdatasync", kSyscall}, {"ioctl", kSyscall},
    {"select", kSyscall}, {"poll", kSyscall}, {"epoll_wait", kSyscall}, {"syscall", kSyscall},

    {"fopen", kFileIo}, {"fdopen", kFileIo}, {"freopen", kFileIo}, {"fclose", kFileIo}, {"fflush", kFileIo},
    {"fread", kFileIo}, {"fwrite", kFileIo}, {"fgetc", kFileIo}, {"fgets", kFileIo}, {"fputc", kFileIo},
    {"fputs", kFileIo}, {"getc", kFileIo}, {"getchar", kFileIo}, {"putc", kFileIo}, {"putchar", kFileIo},
    {"puts", kFileIo}, {"ungetc", kFileIo}, {"fseek", kFileIo}, {"ftell", kFileIo}, {"rewind", kFileIo},
    {"perror", kFileIo},

    {"printf", kFormatted}, {"fprintf", kFormatted}, {"dprintf", kFormatted}, {"sprintf", kFormatted},
    {"snprintf", kFormatted}, {"vprintf", kFormatted}, {"vfprintf", kFormatted}, {"vdprintf", kFormatted},
    {"vsprintf", kFormatted}, {"vsnprintf", kFormatted}, {"scanf", kFormatted}, {"fscanf", kFormatted},
    {"sscanf", kFormatted}, {"vscanf", kFormatted}, {"vfscanf", kFormatted}, {"vsscanf", kFormatted},

    // Pure: no allocation, no lock, no I/O, no throw. An assertion failure
    // stops the program; it is a bug, not a missed deadline.
    {"memcpy", kPure}, {"memmove", kPure}, {"memset", kPure}, {"memcmp", kPure}, {"memchr", kPure},
    {"strlen", kPure}, {"strcmp", kPure}, {"strncmp", kPure}, {"strchr", kPure}, {"strrchr", kPure},
    {"abs", kPure}, {"labs", kPure}, {"llabs", kPure}, {"div", kPure}, {"ldiv", kPure},
    {"__assert_fail", kPure}, {"__assert_perror_fail", kPure}, {"__assert", kPure},
    {"__errno_location", kPure},
});

// math.h: each also with the suffixes f and l.
constexpr std::array<std::string_view, 60> kMath = {
    "sin",   "cos",    "tan",      "asin",      "acos",  "atan",   "atan2",  "sinh",   "cosh",   "tanh",
    "asinh", "acosh",  "atanh",    "exp",       "exp2",  "expm1",  "log",    "log2",   "log10",  "log1p",
    "logb",  "ilogb",  "pow",      "sqrt",      "cbrt",  "hypot",  "fabs",   "fmod",   "remainder",
    "remquo", "fma",   "fmax",     "fmin",      "fdim",  "floor",  "ceil",   "trunc",  "round",  "lround",
    "llround", "nearbyint", "rint", "lrint",    "llrint", "copysign", "nan", "frexp",  "ldexp",  "modf",
    "scalbn", "scalbln", "nextafter", "nexttoward", "erf", "erfc", "tgamma", "lgamma", "sincos", "exp10",
};

// C++ standard library functions, by full name.
constexpr std::array kStdFunctions = std::to_array<Named>({
    {"std::rethrow_exception", kThrows}, {"std::rethrow_if_nested", kThrows},
    {"std::throw_with_nested", kThrows},
    {"std::this_thread::sleep_for", kSleeps}, {"std::this_thread::sleep_until", kSleeps},
    {"std::this_thread::__sleep_for", kSleeps}, {"std::this_thread::yield", kSleeps},
});

// Classes every member of which is a hazard, and the classes whose
// appearance among a std function's parameters makes it one.
constexpr std::array kStdClasses = std::to_array<Named>({
    {"std::basic_ostream", kStreamIo}, {"std::basic_istream", kStreamIo}, {"std::basic_iostream", kStreamIo},
    {"std::basic_ios", kStreamIo}, {"std::ios_base", kStreamIo}, {"std::basic_streambuf", kStreamIo},
    {"std::basic_filebuf", kStreamIo}, {"std::basic_ifstream", kStreamIo}, {"std::basic_ofstream", kStreamIo},
    {"std::basic_fstream", kStreamIo},
    {"std::basic_stringbuf", kStringStream}, {"std::basic_istringstream", kStringStream},
    {"std::basic_ostringstream", kStringStream}, {"std::basic_stringstream", kStringStream},
    {"std::condition_variable", kWaits}, {"std::condition_variable_any", kWaits},
    {"std::thread", kThread}, {"std::jthread", kThread},
});

// Mutex classes: their locking members (try_lock does not wait).
constexpr std::array<std::string_view, 6> kMutexes = {
    "std::mutex",       "std::recursive_mutex", "std::timed_mutex", "std::recursive_timed_mutex",
    "std::shared_mutex", "std::shared_timed_mutex"};
constexpr std::array<std::string_view, 8> kLockMembers = {
    "lock", "unlock", "lock_shared", "unlock_shared", "try_lock_for", "try_lock_until",
    "try_lock_shared_for", "try_lock_shared_until"};

// Classes that own heap memory.
constexpr std::array<std::string_view, 16> kAllocatingClasses = {
    "std::basic_string",  "std::vector",        "std::deque",         "std::list",
    "std::forward_list",  "std::map",           "std::multimap",      "std::set",
    "std::multiset",      "std::unordered_map", "std::unordered_multimap", "std::unordered_set",
    "std::unordered_multiset", "std::function", "std::shared_ptr",    "std::any"};

template <class Table>
std::optional<Verdict> lookup(const Table& table, std::string_view name) {
  for (const Named& n : table)
    if (n.name == name) return n.verdict;
  return std::nullopt;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

bool is_math(std::string_view name) {
  for (std::string_view m : kMath) {
    if (!starts_with(name, m)) continue;
    std::string_view rest = name.substr(m.size());
    if (rest.empty() || rest == "f" || rest == "l") return true;
  }
  return false;
}

// The C function a name stands for: libstdc++ calls pthread functions
// through weak aliases (`__gthrw_pthread_mutex_lock`), and _FORTIFY_SOURCE
// renames stdio (`__printf_chk`).
std::string_view c_name(std::string_view name) {
  if (starts_with(name, "std::")) name.remove_prefix(5);
  if (starts_with(name, "__gthrw_")) name.remove_prefix(8);
  if (starts_with(name, "__") && name.size() > 6 && name.substr(name.size() - 4) == "_chk")
    name = name.substr(2, name.size() - 6);
  return name;
}

}  // namespace

std::optional<Verdict> classify(const Callee& callee) {
  const std::string_view name = callee.name;
  if (starts_with(name, "std::__throw_")) return kThrows;
  if (auto v = lookup(kStdFunctions, name)) return v;
  if (auto v = lookup(kStdClasses, callee.record)) return v;
  if (std::find(kMutexes.begin(), kMutexes.end(), callee.record) != kMutexes.end()) {
    std::string_view member = name.substr(callee.record.size() + 2);
    if (std::find(kLockMembers.begin(), kLockMembers.end(), member) != kLockMembers.end()) return kLock;
    return std::nullopt;
  }
  if (starts_with(name, "std::")) {
    for (const std::string& r : callee.parameter_records)
      if (auto v = lookup(kStdClasses, r)) return v;
  }
  if (!callee.record.empty()) return std::nullopt;
  std::string_view c = c_name(name);
  if (auto v = lookup(kCFunctions, c)) return v;
  if (is_math(c)) return kPure;
  return std::nullopt;
}

std::optional<Verdict> classify_without_body(const Callee& callee) {
  if (std::find(kAllocatingClasses.begin(), kAllocatingClasses.end(), callee.record) != kAllocatingClasses.end())
    return hazard(Category::kHeap, "may allocate; its body is not visible");
  return std::nullopt;
}

}  // namespace bondc::rtcheck
