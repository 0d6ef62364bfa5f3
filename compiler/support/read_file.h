#pragma once
/// @file
/// Reading an input file whole, bounded: every command that reads a file
/// (models, imports, URDFs, the files of `bondc analyze`) goes through
/// read_regular_file(), so that a directory, a device such as /dev/zero, a
/// FIFO or a huge file is an error message, never a hang or an abort.

#include <cstdint>
#include <optional>
#include <string>

namespace bondc {

/// The text of a file, or why it could not be read.
struct FileText {
  std::optional<std::string> text;
  /// Empty on success, else a reason such as "it is a directory, not a file".
  std::string error;
};

/// Reads `path` when it is a regular file of at most `max_bytes` bytes. The
/// check is made on the opened file (no race with a rename), and at most
/// `max_bytes + 1` bytes are read, so a file that grows while being read (or
/// that reports size 0, as /proc files do) is bounded too.
FileText read_regular_file(const std::string& path, std::uintmax_t max_bytes);

/// "64 MiB", "256 KiB" or "100 bytes": a limit as messages print it.
std::string byte_size_text(std::uintmax_t bytes);

}  // namespace bondc
