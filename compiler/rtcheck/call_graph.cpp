#include "rtcheck/call_graph.h"

namespace bondc::rtcheck {

std::string to_string(const Location& where) {
  return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

}  // namespace bondc::rtcheck
