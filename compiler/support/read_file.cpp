#include "support/read_file.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bondc {
namespace {

// Closes the descriptor on every path out of read_regular_file().
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

FileText failure(std::string why) { return FileText{std::nullopt, std::move(why)}; }

std::string too_large(std::uintmax_t max_bytes) { return "the file is larger than " + byte_size_text(max_bytes); }

}  // namespace

std::string byte_size_text(std::uintmax_t bytes) {
  constexpr std::uintmax_t kKiB = 1024;
  if (bytes >= kKiB * kKiB && bytes % (kKiB * kKiB) == 0) return std::to_string(bytes / (kKiB * kKiB)) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

FileText read_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise block before
  // fstat() could tell that it is not a regular file.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) return failure(std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return failure(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return failure("it is a directory, not a file");
  if (!S_ISREG(st.st_mode)) return failure("not a regular file (a device, a FIFO or a socket)");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return failure(too_large(max_bytes));
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failure(std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) return failure(too_large(max_bytes));
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
  return FileText{std::move(text), {}};
}

}  // namespace bondc
