#include "tape.h"

#include <charconv>
#include <cmath>
#include <utility>

namespace bondc::robot::detail {

std::string format_double(double v) {
  if (v == 0.0) {
    return "0.0";
  }
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), res.ptr);
  if (s.find_first_of(".e") == std::string::npos) {
    s += ".0";
  }
  return s;
}

Sym Tape::input(const std::string& name, const std::string& expr) {
  const int id = static_cast<int>(names_.size());
  names_.push_back(name);
  output_.push_back(false);
  lines_.push_back(Line{id, "const double " + name + " = " + expr + ";", {}});
  cse_.emplace(expr, id);
  return Sym{id, 1.0};
}

std::string Tape::ref(Sym s) {
  if (s.is_const()) {
    return s.value < 0.0 ? "(" + format_double(s.value) + ")" : format_double(s.value);
  }
  output_[static_cast<std::size_t>(s.id)] = true;
  const std::string& name = names_[static_cast<std::size_t>(s.id)];
  if (s.value == 1.0) {
    return name;
  }
  if (s.value == -1.0) {
    return "(-" + name + ")";
  }
  return "(" + format_double(s.value) + " * " + name + ")";
}

void Tape::comment(const std::string& text) { lines_.push_back(Line{-1, "// " + text, {}}); }

Sym Tape::lin(double constant_part, const std::vector<Term>& terms) {
  // Fold constants into coefficients, then merge terms on the same factors.
  struct Folded {
    double coef;
    int a;  // temporary ids, -1 for none; a <= b when both are set
    int b;
  };
  std::vector<Folded> folded;
  double c0 = constant_part;
  for (const Term& term : terms) {
    double coef = term.coef;
    int ids[2] = {-1, -1};
    int n = 0;
    for (const Sym& f : {term.a, term.b}) {
      coef *= f.value;
      if (!f.is_const()) {
        ids[n++] = f.id;
      }
    }
    if (coef == 0.0) {
      continue;
    }
    if (n == 0) {
      c0 += coef;
      continue;
    }
    if (n == 2 && ids[1] < ids[0]) {
      std::swap(ids[0], ids[1]);
    }
    bool merged = false;
    for (Folded& f : folded) {
      if (f.a == ids[0] && f.b == ids[1]) {
        f.coef += coef;
        merged = true;
        break;
      }
    }
    if (!merged) {
      folded.push_back(Folded{coef, ids[0], ids[1]});
    }
  }
  std::vector<Folded> live;
  for (const Folded& f : folded) {
    if (f.coef != 0.0) {
      live.push_back(f);
    }
  }
  if (live.empty()) {
    return constant(c0);
  }
  if (live.size() == 1 && c0 == 0.0 && live[0].b < 0) {
    return Sym{live[0].a, live[0].coef};
  }
  std::string expr;
  for (std::size_t k = 0; k < live.size(); ++k) {
    const Folded& f = live[k];
    double mag = f.coef;
    if (k == 0) {
      if (mag < 0.0) {
        expr += "-";
        mag = -mag;
      }
    } else {
      expr += mag < 0.0 ? " - " : " + ";
      mag = std::fabs(mag);
    }
    std::string product = names_[static_cast<std::size_t>(f.a)];
    if (f.b >= 0) {
      product += " * " + names_[static_cast<std::size_t>(f.b)];
    }
    expr += mag == 1.0 ? product : format_double(mag) + " * " + product;
  }
  if (c0 != 0.0) {
    expr += c0 < 0.0 ? " - " + format_double(-c0) : " + " + format_double(c0);
  }
  if (const auto it = cse_.find(expr); it != cse_.end()) {
    return Sym{it->second, 1.0};
  }
  const int id = static_cast<int>(names_.size());
  names_.push_back("x" + std::to_string(id));
  output_.push_back(false);
  std::vector<int> deps;
  for (const Folded& f : live) {
    deps.push_back(f.a);
    if (f.b >= 0) {
      deps.push_back(f.b);
    }
  }
  lines_.push_back(Line{id, "const double " + names_.back() + " = " + expr + ";", deps});
  cse_.emplace(expr, id);
  return Sym{id, 1.0};
}

std::string Tape::code(int indent) const {
  // Liveness, backwards from the outputs: a line is kept when a kept line or
  // an output uses its temporary.
  std::vector<bool> live = output_;
  for (auto it = lines_.rbegin(); it != lines_.rend(); ++it) {
    if (it->id >= 0 && live[static_cast<std::size_t>(it->id)]) {
      for (const int d : it->deps) {
        live[static_cast<std::size_t>(d)] = true;
      }
    }
  }
  std::vector<const Line*> kept;
  for (const Line& line : lines_) {
    if (line.id < 0 || live[static_cast<std::size_t>(line.id)]) {
      kept.push_back(&line);
    }
  }
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string out;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const bool is_comment = kept[k]->id < 0;
    if (is_comment && (k + 1 == kept.size() || kept[k + 1]->id < 0)) {
      continue;  // a comment with no code under it
    }
    out += pad + kept[k]->text + "\n";
  }
  return out;
}

V3 cv3(double x, double y, double z) { return {constant(x), constant(y), constant(z)}; }

V3 v_add(Tape& t, const V3& a, const V3& b) {
  return {add(t, a[0], b[0]), add(t, a[1], b[1]), add(t, a[2], b[2])};
}

V3 v_sub(Tape& t, const V3& a, const V3& b) {
  return {sub(t, a[0], b[0]), sub(t, a[1], b[1]), sub(t, a[2], b[2])};
}

V3 v_scale(Tape& t, Sym s, const V3& a) {
  return {mul(t, s, a[0]), mul(t, s, a[1]), mul(t, s, a[2])};
}

V3 v_cross(Tape& t, const V3& a, const V3& b) {
  return {t.lin(0.0, {{1.0, a[1], b[2]}, {-1.0, a[2], b[1]}}),
          t.lin(0.0, {{1.0, a[2], b[0]}, {-1.0, a[0], b[2]}}),
          t.lin(0.0, {{1.0, a[0], b[1]}, {-1.0, a[1], b[0]}})};
}

Sym v_dot(Tape& t, const V3& a, const V3& b) {
  return t.lin(0.0, {{1.0, a[0], b[0]}, {1.0, a[1], b[1]}, {1.0, a[2], b[2]}});
}

V3 m_mul_v(Tape& t, const M3& m, const V3& v) {
  return {v_dot(t, m[0], v), v_dot(t, m[1], v), v_dot(t, m[2], v)};
}

V3 m_tmul_v(Tape& t, const M3& m, const V3& v) {
  V3 out;
  for (int c = 0; c < 3; ++c) {
    out[static_cast<std::size_t>(c)] =
        t.lin(0.0, {{1.0, m[0][static_cast<std::size_t>(c)], v[0]},
                    {1.0, m[1][static_cast<std::size_t>(c)], v[1]},
                    {1.0, m[2][static_cast<std::size_t>(c)], v[2]}});
  }
  return out;
}

M3 m_mul_m(Tape& t, const M3& a, const M3& b) {
  M3 out;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      out[r][c] = t.lin(0.0, {{1.0, a[r][0], b[0][c]}, {1.0, a[r][1], b[1][c]},
                              {1.0, a[r][2], b[2][c]}});
    }
  }
  return out;
}

SE3S se3_mul(Tape& t, const SE3S& a, const SE3S& b) {
  SE3S out;
  out.R = m_mul_m(t, a.R, b.R);
  for (std::size_t r = 0; r < 3; ++r) {
    out.p[r] = t.lin(0.0, {{1.0, a.R[r][0], b.p[0]}, {1.0, a.R[r][1], b.p[1]},
                           {1.0, a.R[r][2], b.p[2]}, {1.0, a.p[r]}});
  }
  return out;
}

}  // namespace bondc::robot::detail
