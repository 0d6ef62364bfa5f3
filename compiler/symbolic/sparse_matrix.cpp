#include "symbolic/sparse_matrix.h"

#include <algorithm>
#include <limits>

namespace bondc::symbolic {

using GiNaC::ex;

SparseMatrix::SparseMatrix(const GiNaC::matrix& dense) : cols_(dense.cols()), rows_(dense.rows()) {
  for (unsigned r = 0; r < dense.rows(); ++r)
    for (unsigned c = 0; c < dense.cols(); ++c) set(r, c, dense(r, c));
}

SparseMatrix SparseMatrix::identity(unsigned n) {
  SparseMatrix m(n, n);
  for (unsigned k = 0; k < n; ++k) m.set(k, k, 1);
  return m;
}

ex SparseMatrix::operator()(unsigned r, unsigned c) const {
  auto it = rows_[r].find(c);
  return it == rows_[r].end() ? ex(0) : it->second;
}

void SparseMatrix::set(unsigned r, unsigned c, const ex& v) {
  if (v.is_zero())
    rows_[r].erase(c);
  else
    rows_[r][c] = v;
}

void SparseMatrix::add_to(unsigned r, unsigned c, const ex& v) {
  if (v.is_zero()) return;
  auto [it, inserted] = rows_[r].emplace(c, v);
  if (!inserted) it->second += v;
}

std::size_t SparseMatrix::nonzeros() const {
  std::size_t n = 0;
  for (const Row& row : rows_) n += row.size();
  return n;
}

bool SparseMatrix::has(const ex& pattern) const {
  for (const Row& row : rows_)
    for (const auto& [c, v] : row)
      if (v.has(pattern)) return true;
  return false;
}

SparseMatrix SparseMatrix::transpose() const {
  SparseMatrix t(cols_, rows());
  for (unsigned r = 0; r < rows(); ++r)
    for (const auto& [c, v] : rows_[r]) t.rows_[c].emplace(r, v);
  return t;
}

SparseMatrix SparseMatrix::add(const SparseMatrix& other) const {
  SparseMatrix s = *this;
  for (unsigned r = 0; r < other.rows(); ++r)
    for (const auto& [c, v] : other.rows_[r]) s.add_to(r, c, v);
  return s;
}

SparseMatrix SparseMatrix::sub(const SparseMatrix& other) const { return add(other.scaled(-1)); }

SparseMatrix SparseMatrix::mul(const SparseMatrix& other) const {
  SparseMatrix p(rows(), other.cols());
  for (unsigned r = 0; r < rows(); ++r)
    for (const auto& [k, a] : rows_[r])
      for (const auto& [c, b] : other.rows_[k]) p.add_to(r, c, a * b);
  return p;
}

SparseMatrix SparseMatrix::scaled(const ex& factor) const {
  SparseMatrix s(rows(), cols_);
  for (unsigned r = 0; r < rows(); ++r)
    for (const auto& [c, v] : rows_[r]) s.set(r, c, factor * v);
  return s;
}

SparseMatrix SparseMatrix::expanded() const {
  SparseMatrix s(rows(), cols_);
  for (unsigned r = 0; r < rows(); ++r)
    for (const auto& [c, v] : rows_[r]) s.set(r, c, v.expand());
  return s;
}

GiNaC::matrix SparseMatrix::dense() const {
  GiNaC::matrix d(rows(), cols_);
  for (unsigned r = 0; r < rows(); ++r)
    for (const auto& [c, v] : rows_[r]) d(r, c) = v;
  return d;
}

std::vector<std::vector<unsigned>> coupled_blocks(const SparseMatrix& m) {
  unsigned n = m.rows();
  // Neighbours both ways: m(i, j) != 0 couples j to i as well.
  std::vector<std::vector<unsigned>> next(n);
  for (unsigned r = 0; r < n; ++r)
    for (const auto& [c, v] : m.row(r))
      if (c != r) {
        next[r].push_back(c);
        next[c].push_back(r);
      }
  std::vector<bool> seen(n, false);
  std::vector<std::vector<unsigned>> out;
  for (unsigned start = 0; start < n; ++start) {
    if (seen[start]) continue;
    seen[start] = true;
    std::vector<unsigned> members{start};
    for (std::size_t k = 0; k < members.size(); ++k)
      for (unsigned j : next[members[k]])
        if (!seen[j]) {
          seen[j] = true;
          members.push_back(j);
        }
    std::sort(members.begin(), members.end());
    out.push_back(std::move(members));
  }
  return out;
}

std::optional<SparseMatrix> inverse(const SparseMatrix& m, unsigned max_block, std::string& why) {
  SparseMatrix inv(m.rows(), m.cols());
  for (const std::vector<unsigned>& block : coupled_blocks(m)) {
    auto n = static_cast<unsigned>(block.size());
    if (n > max_block) {
      why = "a coupled block of " + std::to_string(n) + " rows exceeds the " + std::to_string(max_block) +
            " that are inverted symbolically";
      return std::nullopt;
    }
    GiNaC::matrix sub(n, n);
    for (unsigned r = 0; r < n; ++r)
      for (unsigned c = 0; c < n; ++c) sub(r, c) = m(block[r], block[c]);
    GiNaC::matrix sub_inv;
    try {
      sub_inv = sub.inverse();
    } catch (const std::exception&) {
      why = "it is singular";
      return std::nullopt;
    }
    for (unsigned r = 0; r < n; ++r)
      for (unsigned c = 0; c < n; ++c) inv.set(block[r], block[c], sub_inv(r, c));
  }
  return inv;
}

namespace {

void add_scaled(SparseMatrix::Row& out, const SparseMatrix::Row& g, const ex& factor) {
  // Entries that are one shared expression (every d(x_0 + ... + x_n)/dx_k
  // is 1) share one product: GiNaC distributes a number over a sum, O(n)
  // per product, O(n^2) in all for the n entries of a dense energy.
  ex last_d, last_product;
  for (const auto& [c, d] : g) {
    if (!GiNaC::are_ex_trivially_equal(d, last_d)) {
      last_d = d;
      last_product = factor * d;
    }
    auto [it, inserted] = out.emplace(c, last_product);
    if (!inserted) it->second += last_product;
  }
}

// The gradient by the rules of sums, products and constant powers, which
// keep it sparse: a sum of n terms in one symbol each has n entries, each
// from one term. Anything else (a function of several symbols) is
// differentiated as a whole by each of the symbols it holds.
SparseMatrix::Row gradient(const ex& e, const SymbolColumns& index) {
  SparseMatrix::Row out;
  if (!holds_any(e, index)) return out;
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out.emplace(index.at(e), 1);
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k) add_scaled(out, gradient(e.op(k), index), 1);
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k) {
      SparseMatrix::Row g = gradient(e.op(k), index);
      if (g.empty()) continue;
      ex rest = 1;
      for (std::size_t j = 0; j < e.nops(); ++j)
        if (j != k) rest *= e.op(j);
      add_scaled(out, g, rest);
    }
  } else if (GiNaC::is_a<GiNaC::power>(e) && !holds_any(e.op(1), index)) {
    add_scaled(out, gradient(e.op(0), index), e.op(1) * GiNaC::pow(e.op(0), e.op(1) - 1));
  } else {
    GiNaC::exset seen;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) && index.count(*it) && seen.insert(*it).second)
        out.emplace(index.at(*it), e.diff(GiNaC::ex_to<GiNaC::symbol>(*it)));
  }
  return out;
}

}  // namespace

std::optional<SparseMatrix::Row> sparse_gradient(const ex& e, const SymbolColumns& index, std::size_t max_terms) {
  SparseMatrix::Row out;
  std::size_t terms = 0;
  for (auto& [c, d] : gradient(e, index)) {
    ex expanded = d.expand();
    terms += GiNaC::is_a<GiNaC::add>(expanded) ? expanded.nops() : 1;
    if (terms > max_terms) return std::nullopt;
    if (!expanded.is_zero()) out.emplace(c, expanded);
  }
  return out;
}

SparseMatrix::Row sparse_gradient(const ex& e, const SymbolColumns& index) {
  return *sparse_gradient(e, index, std::numeric_limits<std::size_t>::max());
}

bool holds_any(const ex& e, const SymbolColumns& index) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && index.count(*it)) return true;
  return false;
}

}  // namespace bondc::symbolic
