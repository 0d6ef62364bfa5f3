#include "symbolic/canonical.h"

#include <algorithm>
#include <sstream>

namespace bondc::symbolic {
namespace {

bool negative_term(const GiNaC::ex& t) {
  if (GiNaC::is_a<GiNaC::numeric>(t)) return GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
  if (!GiNaC::is_a<GiNaC::mul>(t)) return false;
  for (std::size_t i = 0; i < t.nops(); ++i)
    if (GiNaC::is_a<GiNaC::numeric>(t.op(i))) return GiNaC::ex_to<GiNaC::numeric>(t.op(i)).is_negative();
  return false;
}

std::string wrapped(const GiNaC::ex& e) {
  std::string s = canonical_string(e);
  bool compound = GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e) ||
                  (GiNaC::is_a<GiNaC::numeric>(e) && !GiNaC::ex_to<GiNaC::numeric>(e).is_pos_integer());
  return compound ? "(" + s + ")" : s;
}

}  // namespace

std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e) {
  std::vector<std::pair<std::string, GiNaC::ex>> keyed;
  for (std::size_t i = 0; i < e.nops(); ++i) keyed.emplace_back(canonical_string(e.op(i)), e.op(i));
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<GiNaC::ex> out;
  for (auto& [key, op] : keyed) out.push_back(op);
  return out;
}

std::string canonical_string(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return GiNaC::ex_to<GiNaC::symbol>(e).get_name();
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
    std::ostringstream s;
    s << e;
    return s.str();
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::string s;
    for (const GiNaC::ex& t : sorted_operands(e)) {
      bool neg = negative_term(t);
      std::string text = canonical_string(neg ? GiNaC::ex(-t) : t);
      s += s.empty() ? (neg ? "-" + text : text) : (neg ? " - " : " + ") + text;
    }
    return s;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    std::string num, den;
    bool negate = false;
    for (const GiNaC::ex& f : sorted_operands(e)) {
      if (GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_equal(-1)) {
        negate = true;
        continue;
      }
      bool inverse = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                     GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
      std::string& side = inverse ? den : num;
      side += (side.empty() ? "" : "*") + wrapped(inverse ? GiNaC::pow(f.op(0), -f.op(1)) : f);
    }
    std::string s = (negate ? "-" : "") + (num.empty() ? "1" : num);
    return den.empty() ? s : s + "/" + (den.find('*') == std::string::npos ? den : "(" + den + ")");
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return wrapped(e.op(0)) + "^" + wrapped(e.op(1));
  if (GiNaC::is_a<GiNaC::function>(e)) {
    std::string s = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
    for (std::size_t i = 0; i < e.nops(); ++i) s += (i ? ", " : "") + canonical_string(e.op(i));
    return s + ")";
  }
  std::ostringstream s;
  s << e;
  return s.str();
}

}  // namespace bondc::symbolic
