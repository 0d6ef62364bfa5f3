#include "rtcheck/suppression.h"

namespace bondc::rtcheck {

namespace {

std::string_view trim(std::string_view s) {
  const char* const kSpace = " \t\r\n";
  std::size_t b = s.find_first_not_of(kSpace);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

bool consume(std::string_view& s, std::string_view word) {
  s = trim(s);
  if (s.substr(0, word.size()) != word) return false;
  s.remove_prefix(word.size());
  return true;
}

constexpr const char* kForm = "write 'rtcheck: allow(CATEGORY) reason: WHY IT IS SAFE'";

SuppressionComment error(std::string message) { return {std::nullopt, std::move(message)}; }

}  // namespace

std::optional<SuppressionComment> parse_suppression(std::string_view comment) {
  std::string_view s = comment;
  if (s.substr(0, 2) == "/*") {
    s.remove_prefix(2);
    if (s.size() >= 2 && s.substr(s.size() - 2) == "*/") s.remove_suffix(2);
  } else {
    while (!s.empty() && s.front() == '/') s.remove_prefix(1);
  }
  if (!consume(s, "rtcheck:")) return std::nullopt;
  if (!consume(s, "allow(")) return error(std::string("malformed suppression: ") + kForm);
  std::size_t close = s.find(')');
  if (close == std::string_view::npos) return error(std::string("malformed suppression: ") + kForm);
  Suppression result;
  std::string_view list = s.substr(0, close);
  s.remove_prefix(close + 1);
  while (true) {
    std::size_t comma = list.find(',');
    std::string_view item = trim(list.substr(0, comma));
    std::optional<Category> c = parse_category(item);
    if (!c || *c == Category::kSuppression)
      return error("unknown category '" + std::string(item) +
                   "' in suppression (known: heap, exception, blocking, recursion, virtual)");
    result.categories.push_back(*c);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  if (!consume(s, "reason:") || trim(s).empty())
    return error("suppression without a reason: add 'reason: ...' saying why this is safe in real time");
  result.reason = std::string(trim(s));
  return SuppressionComment{std::move(result), ""};
}

}  // namespace bondc::rtcheck
